"""Interpenetration: how far a part of one original shape sinks into a part of another.

Every part is a :class:`fame.geometry.solids.Solid` (exact for closed convex parts, else
voxels at 1/:data:`VOXELS` of the shape's longest box side).
:func:`worst_overlap` gives, over the pairs of parts of different original
shapes (``meta.source``), the largest share of the smaller part's volume
inside the other. Contacts touch, they do not overlap.
"""

from __future__ import annotations

import numpy as np

from ..geometry.solids import Solid

#: Voxels along the longest side of a shape's box (parts that are not closed and convex).
VOXELS = 64
#: Default largest share of a part's volume that may lie inside a part of another original
#: shape (config ``evolution.checks.interpenetration``); beyond, an offspring is dropped.
INTERPENETRATION = 0.25


def _boxes(shape) -> dict:
    out = {}
    for pid in shape.part_ids:
        faces = shape.faces[shape.face_part == pid]
        if len(faces):
            v = shape.vertices[np.unique(faces)]
            out[pid] = (v.min(axis=0), v.max(axis=0))
    return out


def worst_overlap(shape, parts: dict | None = None) -> dict:
    """The pair of parts of different original shapes that overlap most.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
    parts : dict, optional
        Part id -> :class:`Solid`; the missing ones of the parts whose boxes meet a part
        of another origin are made here (at 1/:data:`VOXELS` of the shape's longest box
        side) and added, so that another check can use them.

    Returns
    -------
    dict
        ``share`` (of the smaller part's volume inside the other), ``parts``
        ``[smaller, larger]`` and their ``origins``; ``share`` 0 and ``parts``
        ``None`` where no such parts meet.
    """
    from ..geometry.compose import source

    origins = {p.id: source(p, shape.id)["shape"] for p in shape.parts}
    boxes = _boxes(shape)
    ids = sorted(boxes)
    pairs = [(a, b) for i, a in enumerate(ids) for b in ids[i + 1:]
             if origins[a] != origins[b] and np.all(boxes[a][0] <= boxes[b][1])
             and np.all(boxes[b][0] <= boxes[a][1])]
    parts = {} if parts is None else parts
    pitch = float(np.ptp(shape.vertices, axis=0).max()) / VOXELS
    for pid in sorted({*sum(pairs, ())} - set(parts)):
        parts[pid] = Solid(shape.part_mesh(pid), pitch)
    worst = {"share": 0.0, "parts": None}
    for a, b in pairs:
        if a not in parts or b not in parts or not len(parts[a].points) \
                or not len(parts[b].points):
            continue
        small, big = (a, b) if parts[a].volume <= parts[b].volume else (b, a)
        share = float(parts[big].contains(parts[small].points).mean())
        if share > worst["share"]:
            worst = {"share": round(share, 4), "parts": [small, big],
                     "origins": [origins[small], origins[big]]}
    return worst
