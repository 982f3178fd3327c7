"""Validity of a shape or of any subset of its parts (seed 4.2).

* **Part-wise connectivity:** the relation graph restricted to the kept parts
  is connected.
* **Physical stability:** the centre of mass, the mean of the kept parts'
  bounding-box-diagonal midpoints, projects inside the convex hull of the
  ground-touching vertices (those below ``z_min + 1%`` of the kept parts'
  height).

The functional-space check needs a category model and lives in
:meth:`fame.functionality.model.CategoryModel.space_free`.

Subsets are bitmasks over the positions of the parts in :attr:`Validity.ids`,
so the searches of :mod:`fame.functionality.matching` can test thousands of
subsets quickly.
"""

from __future__ import annotations

import numpy as np

#: Ground-touching vertices lie below ``z_min`` plus this share of the height.
GROUND_SHARE = 0.01
#: Tolerance (share of the box diagonal) of the centre-of-mass-in-hull test.
HULL_TOLERANCE = 1e-6


def inside_hull(point, hull_points, tolerance) -> bool:
    """Whether a 2-D point lies in the convex hull of ``hull_points`` (within ``tolerance``).

    Degenerate hulls (one point, or points on a line) count: the point must lie
    on them within the tolerance.
    """
    from scipy.spatial import ConvexHull, QhullError

    pts = np.unique(np.round(hull_points, 12), axis=0)
    if len(pts) >= 3:
        try:
            hull = ConvexHull(pts)
        except QhullError:  # collinear: fall through to the segment test
            pass
        else:
            # hull.equations: n . x + c <= 0 inside
            return bool((hull.equations[:, :2] @ point + hull.equations[:, 2] <= tolerance).all())
    if len(pts) == 1:
        return bool(np.linalg.norm(point - pts[0]) <= tolerance)
    # a segment through the extreme points along the principal direction
    centre = pts.mean(axis=0)
    direction = np.linalg.svd(pts - centre)[2][0]
    t = (pts - centre) @ direction
    a, b = centre + t.min() * direction, centre + t.max() * direction
    ab = b - a
    s = np.clip((point - a) @ ab / max(ab @ ab, 1e-300), 0, 1)
    return bool(np.linalg.norm(point - (a + s * ab)) <= tolerance)


class Validity:
    """Connectivity and stability tests for subsets of a shape's parts.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
    graph : networkx.Graph
        The relation graph over part ids (see :func:`fame.geometry.contacts.relation_graph`).
    """

    def __init__(self, shape, graph):
        self.ids = list(shape.part_ids)
        index = {pid: k for k, pid in enumerate(self.ids)}
        self.adjacent = [0] * len(self.ids)
        for a, b in graph.edges:
            if a in index and b in index and a != b:
                self.adjacent[index[a]] |= 1 << index[b]
                self.adjacent[index[b]] |= 1 << index[a]
        self.vertices, self.centres = [], np.zeros((len(self.ids), 3))
        for k, pid in enumerate(self.ids):
            used = np.unique(shape.faces[shape.face_part == pid])
            v = shape.vertices[used] if len(used) else np.zeros((0, 3))
            self.vertices.append(v)
            if len(v):
                self.centres[k] = (v.min(axis=0) + v.max(axis=0)) / 2
        self.full = (1 << len(self.ids)) - 1

    def mask(self, part_ids) -> int:
        """Bitmask of a collection of part ids."""
        index = {pid: k for k, pid in enumerate(self.ids)}
        out = 0
        for pid in part_ids:
            out |= 1 << index[pid]
        return out

    def parts(self, mask: int) -> list:
        """Part ids of a bitmask, in the shape's order."""
        return [pid for k, pid in enumerate(self.ids) if mask >> k & 1]

    def connected(self, mask: int) -> bool:
        """Whether the relation graph restricted to the parts of ``mask`` is connected."""
        if mask == 0:
            return False
        seen = frontier = mask & -mask  # the lowest part
        while frontier:
            k = frontier.bit_length() - 1
            frontier &= ~(1 << k)
            new = self.adjacent[k] & mask & ~seen
            seen |= new
            frontier |= new
        return seen == mask

    def stable(self, mask: int) -> bool:
        """Whether the parts of ``mask`` stand: centre of mass over the ground hull."""
        keep = [k for k in range(len(self.ids)) if mask >> k & 1 and len(self.vertices[k])]
        if not keep:
            return False
        v = np.concatenate([self.vertices[k] for k in keep])
        lo, hi = v.min(axis=0), v.max(axis=0)
        ground = v[v[:, 2] <= lo[2] + GROUND_SHARE * (hi[2] - lo[2])]
        centre = self.centres[keep].mean(axis=0)
        tolerance = HULL_TOLERANCE * float(np.linalg.norm(hi - lo))
        return inside_hull(centre[:2], ground[:, :2], tolerance)

    def report(self, mask: int | None = None) -> dict:
        """``{"connected": ..., "stable": ...}`` of a subset (the whole shape by default)."""
        mask = self.full if mask is None else mask
        return {"connected": self.connected(mask), "stable": self.stable(mask)}
