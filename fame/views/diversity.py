"""Diversity selection (seed 3.2.2): farthest point sampling on LFD distances.

Of a set of shapes, evolution keeps the most distinct part: the first shape is
drawn with the seed, then each next one is the shape farthest (largest LFD
distance) from all those already kept, until the configured fraction is kept.
The ``diverse.json`` artefact records the order of selection, each kept
shape's distance to the shapes kept before it, and the whole distance matrix.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import FameError

#: Default share of a set that is kept.
KEEP_FRACTION = 0.5


def keep_count(n: int, fraction: float) -> int:
    """Shapes kept of ``n``: ``ceil(fraction * n)``, at least one; a small set stays whole."""
    if not 0 < fraction <= 1:
        raise FameError(f"keep fraction must be in (0, 1], got {fraction}")
    return n if n <= 1 else max(1, math.ceil(fraction * n))


def farthest_point_order(distance, count: int, seed: int = 0):
    """Farthest point sampling on a distance matrix.

    Parameters
    ----------
    distance : (n, n) float
        Symmetric, zero diagonal.
    count : int
        Shapes to select.
    seed : int
        Draws the first shape.

    Returns
    -------
    order : list of int
        Indices in the order of selection.
    gaps : list of float
        Each selected shape's distance to the nearest shape selected before it
        (``None`` for the first).
    """
    d = np.asarray(distance, float)
    n = len(d)
    if d.shape != (n, n):
        raise FameError(f"distance matrix must be square, got shape {d.shape}")
    if n == 0:
        return [], []
    first = int(np.random.default_rng(seed).integers(n))
    order, gaps = [first], [None]
    nearest = d[first].copy()
    nearest[first] = -np.inf
    for _ in range(min(count, n) - 1):
        pick = int(np.argmax(nearest))  # ties: the lowest index
        order.append(pick)
        gaps.append(float(nearest[pick]))
        nearest = np.minimum(nearest, d[pick])
        nearest[order] = -np.inf
    return order, gaps


def diverse_artefact(ids, distance, fraction: float = KEEP_FRACTION, seed: int = 0) -> dict:
    """The ``diverse.json`` artefact of a set (``schemas/diverse.schema.json``)."""
    ids = list(ids)
    d = np.asarray(distance, float)
    if len(ids) != len(d):
        raise FameError(f"{len(ids)} ids for a {len(d)} x {len(d)} distance matrix")
    order, gaps = farthest_point_order(d, keep_count(len(ids), fraction), seed)
    return {"format": "fame-diverse/1", "fraction": fraction, "seed": seed,
            "ids": ids, "kept": [ids[i] for i in order],
            "gaps": [None if g is None else round(g, 5) for g in gaps],
            "dropped": [i for k, i in enumerate(ids) if k not in set(order)],
            "distance": np.round(d, 5).tolist()}


def library_selection(shape_dirs, lfd_dirs, fraction, seed, output, shown: int = 24) -> dict:
    """Retrieval check and diversity selection on folders of shapes and their descriptors.

    Parameters
    ----------
    shape_dirs, lfd_dirs : list of path
        Per kind (the folder's name is the label), the shapes ``ID.json`` and
        their descriptors ``ID.npy``, in the same order.
    output : object
        With paths ``diverse`` (``diverse.json``), ``retrieval`` (precision at
        1 overall, over the categories only, and per kind) and ``sheet`` (the
        first ``shown`` kept shapes, in the order of selection).
    """
    from pathlib import Path

    from . import lfd
    from ..atomic import write_json
    from .render import render_sheet
    from ..schemas import validate
    from ..geometry.shape import load_shape
    from ..vocab import CATEGORIES

    ids, labels, descs, where = [], [], [], {}
    for sdir, ldir in zip(shape_dirs, lfd_dirs, strict=True):
        for path in sorted(Path(ldir).glob("*.npy")):
            ids.append(path.stem)
            labels.append(Path(sdir).name)
            descs.append(lfd.load_descriptor(path))
            where[path.stem] = Path(sdir) / f"{path.stem}.json"
    if not ids:
        raise FameError("no descriptors (ID.npy) in the folders", lfd_dirs[0] if lfd_dirs else None)
    distance = lfd.pairwise(descs)
    data = diverse_artefact(ids, distance, fraction, seed)
    validate(data, "diverse")
    write_json(output.diverse, data)
    in_category = np.array([lab in CATEGORIES for lab in labels])
    sub = distance[np.ix_(in_category, in_category)]
    retrieval = {"format": "fame-retrieval/1", "shapes": len(ids),
                 **lfd.precision_at_1(distance, labels),
                 "precision_at_1_categories": lfd.precision_at_1(
                     sub, [lab for lab, k in zip(labels, in_category) if k])["precision_at_1"]}
    write_json(output.retrieval, retrieval)
    kept = data["kept"][:shown]
    gaps = data["gaps"][:shown]
    render_sheet([load_shape(where[i]) for i in kept], output.sheet,
                 title=f"Most distinct {len(data['kept'])} of {len(ids)} (first {len(kept)} shown)",
                 captions=[f"kept #{k + 1}" + ("" if g is None else f"  gap {g:.1f}")
                           for k, g in enumerate(gaps)])
    return {"ids": ids, "kept": data["kept"], "retrieval": retrieval}
