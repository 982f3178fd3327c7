"""Geometric checks shared by the library tests: parts touch, none pierce deeply."""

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


def touch_graph(shape):
    """Graph of parts whose surfaces come within :data:`TOUCH` of each other."""
    meshes = {pid: shape.part_mesh(pid) for pid in shape.part_ids}
    pts = {pid: dense_points(m) for pid, m in meshes.items()}
    trees = {pid: cKDTree(p) for pid, p in pts.items()}
    g = nx.Graph()
    g.add_nodes_from(shape.part_ids)
    for a, b in itertools.combinations(shape.part_ids, 2):
        lo = np.maximum(meshes[a].bounds[0], meshes[b].bounds[0]) - TOUCH
        hi = np.minimum(meshes[a].bounds[1], meshes[b].bounds[1]) + TOUCH
        if (lo > hi).any():
            continue
        d, _ = trees[b].query(pts[a], distance_upper_bound=TOUCH * 4)
        if d.min() < TOUCH * 4:
            # refine with exact point-to-surface distances near the joint
            import trimesh

            near = pts[a][d < TOUCH * 4]
            _, dist, _ = trimesh.proximity.closest_point(meshes[b], near[:200])
            if dist.min() < TOUCH:
                g.add_edge(a, b)
    return g


def deep_overlaps(shape):
    """Pairs ``(a, b, depth)`` where samples of part a lie deeper than DEEP inside part b."""
    import trimesh

    meshes = {pid: shape.part_mesh(pid) for pid in shape.part_ids}
    bad = []
    for a, b in itertools.permutations(shape.part_ids, 2):
        lo = np.maximum(meshes[a].bounds[0], meshes[b].bounds[0])
        hi = np.minimum(meshes[a].bounds[1], meshes[b].bounds[1])
        if (lo >= hi).any():
            continue
        pts = dense_points(meshes[a], 1500)
        pts = pts[((pts > lo) & (pts < hi)).all(axis=1)]
        if len(pts) == 0:
            continue
        inside = pts[meshes[b].contains(pts)]
        if len(inside):
            _, dist, _ = trimesh.proximity.closest_point(meshes[b], inside)
            if dist.max() > DEEP:
                bad.append((a, b, float(dist.max())))
    return bad
