"""Geometric checks shared by the library tests: parts touch, none pierce deeply.

:class:`Library` draws the shapes of the test library once and keeps them, with
their touch graphs, for every test module (see the ``library`` fixture in
``conftest.py``).
"""

from __future__ import annotations

import itertools

import networkx as nx
import numpy as np
from scipy.spatial import cKDTree

TOUCH = 0.003  # metres: parts closer than this touch
DEEP = 0.003  # metres: points of A inside B deeper than this are a deep overlap


def dense_points(mesh, count=3000, seed=0):
    """Area-uniform surface samples of ``mesh`` plus its vertices, ``(n, 3) float``."""
    import trimesh

    pts, _ = trimesh.sample.sample_surface(mesh, count, seed=seed)
    return np.concatenate([pts, mesh.vertices])


def _near_box(points, mesh, margin):
    """Points inside ``mesh``'s bounding box grown by ``margin``."""
    lo, hi = mesh.bounds[0] - margin, mesh.bounds[1] + margin
    return points[((points >= lo) & (points <= hi)).all(axis=1)]


def _min_distance(points, tree, mesh, count=300):
    """Exact least distance from ``points`` to ``mesh``, refining the closest samples."""
    import trimesh

    if len(points) == 0:
        return np.inf
    d, _ = tree.query(points)
    near = points[np.argsort(d)[:count]]
    return float(trimesh.proximity.closest_point(mesh, near)[1].min())


def touch_graph(shape):
    """Graph of parts whose surfaces come within :data:`TOUCH` of each other.

    Exact point-to-surface distances, in both directions, so that a small part
    on the middle of a big face is seen touching it.
    """
    meshes = {pid: shape.part_mesh(pid) for pid in shape.part_ids}
    pts = {pid: dense_points(m) for pid, m in meshes.items()}
    trees = {pid: cKDTree(p) for pid, p in pts.items()}

    def reaches(a, b):
        """Whether samples of part a come within TOUCH of part b's surface."""
        return _min_distance(_near_box(pts[a], meshes[b], TOUCH), trees[b], meshes[b]) < TOUCH

    g = nx.Graph()
    g.add_nodes_from(shape.part_ids)
    for a, b in itertools.combinations(shape.part_ids, 2):
        lo = np.maximum(meshes[a].bounds[0], meshes[b].bounds[0]) - TOUCH
        hi = np.minimum(meshes[a].bounds[1], meshes[b].bounds[1]) + TOUCH
        if (lo > hi).any():
            continue
        if reaches(a, b) or reaches(b, a):  # b to a is measured only when a misses b
            g.add_edge(a, b)
    return g


def deep_overlaps(shape):
    """Pairs ``(a, b, depth)`` where samples of part a lie deeper than DEEP inside part b."""
    import trimesh

    meshes = {pid: shape.part_mesh(pid) for pid in shape.part_ids}
    samples = {}  # the samples of a part, drawn once (with a fixed seed they are the same)
    bad = []
    for a, b in itertools.permutations(shape.part_ids, 2):
        lo = np.maximum(meshes[a].bounds[0], meshes[b].bounds[0])
        hi = np.minimum(meshes[a].bounds[1], meshes[b].bounds[1])
        if (lo >= hi).any():
            continue
        if a not in samples:
            samples[a] = dense_points(meshes[a], 1500)
        pts = samples[a]
        pts = pts[((pts > lo) & (pts < hi)).all(axis=1)]
        if len(pts) == 0:
            continue
        inside = pts[meshes[b].contains(pts)]
        if len(inside):
            _, dist, _ = trimesh.proximity.closest_point(meshes[b], inside)
            if dist.max() > DEEP:
                bad.append((a, b, float(dist.max())))
    return bad


class Library(dict):
    """The shapes ``generate(kind, 0, index)`` keyed by ``(kind, index)``, each drawn once.

    A shape is drawn on first look-up and kept; so is its :func:`touch_graph`.
    The tests only read the shapes and graphs they are given.
    """

    def __init__(self):
        super().__init__()
        self._graphs = {}

    def __missing__(self, key):
        from fame.library import generate

        kind, index = key
        shape = self[key] = generate(kind, 0, index)
        return shape

    def touch_graph(self, kind, index):
        """The :func:`touch_graph` of shape ``(kind, index)``, computed once."""
        if (kind, index) not in self._graphs:
            self._graphs[kind, index] = touch_graph(self[kind, index])
        return self._graphs[kind, index]
