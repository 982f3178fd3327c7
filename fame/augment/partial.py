"""Partial test shapes: standard shapes with random parts removed (seed section 6.2).

A shape's removable units (:func:`fame.functionality.search_space.shape_units`)
are its symmetry groups (all the parts sharing a
symmetry, such as four legs or two arms) and its parts without symmetry. A
partial shape drops between 1 and :data:`MAX_REMOVED` units at random, never
all of them, so a chair may lose its back, its arms or its legs.
"""

from __future__ import annotations

import numpy as np

#: Most units a partial shape loses.
MAX_REMOVED = 2


def partial_shape(shape, seed: int, max_removed: int = MAX_REMOVED, shape_id=None):
    """``shape`` with 1 to ``max_removed`` random units removed (the same for the same seed).

    The partial shape's id is ``shape_id``, by default ``ID_partial``;
    ``meta.removed`` lists the removed part ids. A shape of one unit is
    returned whole.
    """
    from ..functionality.search_space import shape_units

    rng = np.random.default_rng(seed)
    units = shape_units(shape)
    count = int(rng.integers(1, min(max_removed, len(units) - 1) + 1)) if len(units) > 1 else 0
    drop = {pid for i in rng.choice(len(units), size=count, replace=False) for pid in units[i]}
    kept = [pid for pid in shape.part_ids if pid not in drop]
    part = shape.subset(kept, shape_id=shape_id or f"{shape.id}_partial")
    part.meta = {**part.meta, "removed": sorted(drop), "source": shape.id}
    return part


def partial_copies(shapes, copies: int, seed: int, max_removed: int = MAX_REMOVED) -> list:
    """``copies`` partial shapes of each of ``shapes``, ids ``ID_partialK``.

    Copy ``k`` of shape ``i`` loses its parts with seed ``seed + k * 100000 + i``,
    so every copy differs; the list is ordered copy by copy.
    """
    return [partial_shape(s, seed + k * 100000 + i, max_removed, f"{s.id}_partial{k}")
            for k in range(copies) for i, s in enumerate(shapes)]
