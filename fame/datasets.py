"""Where real segmented data lives, and the IKEA manifests' ground truth.

Real data is not part of the project: it is looked for in ``$FAME_REALDATA``,
else in ``shared/realdata`` beside the repository. Functions return ``None``
when it is absent so that benchmarks and tests can skip.
"""

from __future__ import annotations

import json
import os
from pathlib import Path


def realdata_dir() -> Path | None:
    """The real-data folder, or ``None`` if there is none."""
    env = os.environ.get("FAME_REALDATA")
    path = Path(env) if env else Path(__file__).resolve().parents[2] / "shared" / "realdata"
    return path if path.is_dir() else None


def ikea_dir() -> Path | None:
    """The IKEA models folder, or ``None``."""
    root = realdata_dir()
    return root / "ikea" if root is not None and (root / "ikea").is_dir() else None


def ikea_models(root=None) -> list:
    """Model folders (those with a ``manifest.json``) under ``root`` or the IKEA folder."""
    root = Path(root) if root is not None else ikea_dir()
    if root is None:
        return []
    return sorted(p.parent for p in root.glob("*/manifest.json"))


def manifest_connections(model_dir) -> set:
    """Part-index pairs ``(i, j)``, ``i < j``, that a model's manifest joins."""
    manifest = json.loads((Path(model_dir) / "manifest.json").read_text())
    index = {p["body"]: p["index"] for p in manifest["parts"]}
    pairs = set()
    for conn in manifest.get("connections", []):
        a, b = (index.get(body) for body in conn["bodies"])
        if a is not None and b is not None and a != b:
            pairs.add((min(a, b), max(a, b)))
    return pairs
