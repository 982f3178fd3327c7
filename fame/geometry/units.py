"""How many metres one unit of a shape is (library shapes are made in metres; imports
record their unit, or take the typical size of their category from
``data/category_sizes.yaml``)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np

#: The typical sizes of the categories (metres of box diagonal).
SIZES = Path(__file__).resolve().parents[2] / "data" / "category_sizes.yaml"


@lru_cache(maxsize=1)
def category_sizes() -> dict:
    """Category -> its typical box diagonal in metres (``data/category_sizes.yaml``)."""
    import yaml

    return {str(k): float(v) for k, v in yaml.safe_load(SIZES.read_text()).items()}


def size_of(shape) -> dict:
    """How many metres one unit of a shape is, and where that comes from.

    Returns
    -------
    dict
        ``metres_per_unit`` and ``from``: ``recorded`` (``meta["size"]``, which
        imports with manifest units and offspring carry), ``library`` (no
        normalisation: made in metres), or ``size of a CATEGORY`` (the typical
        size of the shape's first category, else its predicted one, over its box
        diagonal), or ``size of the median category`` where it has neither.
    """
    recorded = shape.meta.get("size")
    if recorded and recorded.get("metres_per_unit"):
        return {"metres_per_unit": float(recorded["metres_per_unit"]),
                "from": recorded.get("from", "recorded")}
    if "normalisation" not in shape.meta:
        return {"metres_per_unit": 1.0, "from": "library"}
    sizes = category_sizes()
    known = [c for c in [*shape.categories, shape.meta.get("predicted_category")] if c in sizes]
    typical = sizes[known[0]] if known else float(np.median(list(sizes.values())))
    diagonal = float(np.linalg.norm(np.ptp(shape.vertices, axis=0))) or 1.0
    return {"metres_per_unit": typical / diagonal,
            "from": f"size of a {known[0]}" if known else "size of the median category"}


def metres_per_unit(shape) -> float:
    """Metres of one unit of ``shape`` (:func:`size_of`)."""
    return size_of(shape)["metres_per_unit"]
