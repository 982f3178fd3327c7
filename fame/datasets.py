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


#: The real data sets beside the project, in the order reports list them.
REAL_SETS = ("ikea", "ikea_manuals", "coseg_chairs")


def real_set_models(name, root=None) -> list:
    """Model folders (with a ``manifest.json``) of real data set ``name``, sorted.

    Parameters
    ----------
    name : str
        One of :data:`REAL_SETS`.
    root : path, optional
        The real-data folder (default :func:`realdata_dir`).
    """
    root = Path(root) if root is not None else realdata_dir()
    if root is None or not (root / name).is_dir():
        return []
    return sorted(p.parent for p in (root / name).glob("*/manifest.json"))


def product_of(model_dir) -> str:
    """The group a real model is kept with in cross-validation.

    An IKEA model is named ``WORD_PRODUCT[_MORE]`` in both IKEA sets (``WORD`` its
    manifest's category word, e.g. ``table_lack_0825`` and ``table_lack``): its
    group is ``ikea:PRODUCT``, the first token after the word that is not a number
    (where none is, the whole name), so that one product modelled in both sets, or
    a product line's table and shelf, fall in one fold. A model of any other set
    is a group of its own (``SET:NAME``).
    """
    model_dir = Path(model_dir)
    source = model_dir.parent.name
    name = model_dir.name
    if not source.startswith("ikea"):
        return f"{source}:{name}"
    word = json.loads((model_dir / "manifest.json").read_text()).get("category", "")
    rest = name[len(word) + 1:] if word and name.startswith(word + "_") else name
    tokens = [t for t in rest.split("_") if t and not t.isdigit()]
    return f"ikea:{tokens[0] if tokens else name}"


def grouped_folds(groups, folds: int, seed: int = 0) -> list:
    """A fold number per item such that items of one group share a fold.

    Groups are dealt, largest first (ties in an order drawn with ``seed``), to the
    fold holding the fewest items so far.

    Parameters
    ----------
    groups : list of str
        Each item's group.
    folds : int
        Number of folds (at least 2).
    seed : int
        Seed of the order among groups of equal size.

    Returns
    -------
    list of int
        Each item's fold, ``0 .. folds - 1``.
    """
    import numpy as np

    if folds < 2:
        raise ValueError(f"folds is {folds}; expected at least 2")
    sizes = {}
    for g in groups:
        sizes[g] = sizes.get(g, 0) + 1
    names = sorted(sizes)
    order = np.random.default_rng(seed).permutation(len(names))
    ranked = sorted(range(len(names)), key=lambda i: (-sizes[names[i]], order[i]))
    load, fold_of = [0] * folds, {}
    for i in ranked:
        f = min(range(folds), key=lambda k: (load[k], k))
        fold_of[names[i]] = f
        load[f] += sizes[names[i]]
    return [fold_of[g] for g in groups]
