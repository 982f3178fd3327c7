"""Parts as solids: points inside a part, its volume, and a test of which points it holds.

A part that is closed and convex (most parts: boards, legs, cushions) is tested
exactly by the half-spaces of its hull; any other part is voxelised at a
pitch (its surface cells filled inside, :func:`voxel_grid`), and a point is
inside when its voxel is. :mod:`fame.evolution.overlap` measures how far parts
sink into each other with it, :mod:`fame.functionality.room` what covers a seat.
"""

from __future__ import annotations

import numpy as np

#: Points inside each part that a :class:`Solid` keeps (a share of them is within about 1%).
SAMPLES = 2000


def surface_points(vertices, faces, count: int, seed: int = 0) -> np.ndarray:
    """``count`` area-weighted points on a triangle mesh (seeded), after its vertices."""
    vertices = np.asarray(vertices, float)
    tri = vertices[np.asarray(faces)]
    area = np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    if not area.sum() > 0:
        return vertices
    rng = np.random.default_rng(seed)
    pick = rng.choice(len(tri), count, p=area / area.sum())
    u, v = rng.random((2, count))
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    t = tri[pick]
    pts = t[:, 0] + u[:, None] * (t[:, 1] - t[:, 0]) + v[:, None] * (t[:, 2] - t[:, 0])
    return np.concatenate([vertices, pts])


def surface_samples(mesh, spacing: float, limit: int = 400_000) -> np.ndarray:
    """Points on a mesh's surface about ``spacing`` apart (:func:`surface_points`)."""
    tri = np.asarray(mesh.vertices, float)[np.asarray(mesh.faces)]
    total = 0.5 * float(np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0],
                                                 tri[:, 2] - tri[:, 0]), axis=1).sum())
    count = int(min(limit, max(1000, total / spacing ** 2)))
    return surface_points(mesh.vertices, mesh.faces, count)


def voxel_grid(mesh, pitch: float) -> tuple:
    """A mesh's solid as voxels: its surface cells and what they enclose.

    Returns
    -------
    origin : (3,) float
        The corner of cell ``(0, 0, 0)``.
    filled : (nx, ny, nz) bool
    """
    from scipy import ndimage

    points = surface_samples(mesh, pitch / 3)
    origin = points.min(axis=0) - pitch
    keys = np.floor((points - origin) / pitch).astype(np.int64)
    grid = np.zeros(keys.max(axis=0) + 2, bool)
    grid[tuple(keys.T)] = True
    return origin, ndimage.binary_fill_holes(grid)


class Solid:
    """One part as a solid (see the module doc).

    Parameters
    ----------
    mesh : trimesh.Trimesh
    pitch : float
        The voxel side for parts that are not closed and convex.
    """

    def __init__(self, mesh, pitch: float):
        mesh = mesh.copy()
        mesh.merge_vertices()
        self.lo, self.hi = mesh.bounds
        self.planes = None
        rng = np.random.default_rng(0)
        if mesh.is_watertight and mesh.volume > 0 and mesh.is_convex:
            from scipy.spatial import ConvexHull

            self.planes = ConvexHull(mesh.vertices).equations
            self.points = np.zeros((0, 3))
            for tries in (4 * SAMPLES, 40 * SAMPLES):  # uniform points in the box, inside kept
                pts = self.lo + rng.random((tries, 3)) * (self.hi - self.lo)
                self.points = pts[self.contains(pts)][:SAMPLES]
                if len(self.points) >= SAMPLES // 10:
                    break
            self.volume = float(mesh.volume)
        else:
            self.pitch = pitch
            self.origin, self.filled = voxel_grid(mesh, pitch)
            cells = np.argwhere(self.filled)
            self.volume = len(cells) * pitch ** 3
            keep = np.sort(rng.permutation(len(cells))[:SAMPLES])
            self.points = self.origin + (cells[keep] + 0.5) * pitch

    def contains(self, points) -> np.ndarray:
        """``(n,) bool``: which points lie inside the part."""
        points = np.asarray(points, float)
        out = np.zeros(len(points), bool)
        near = np.all((points >= self.lo) & (points <= self.hi), axis=1)
        if near.any():
            if self.planes is not None:
                inside = points[near] @ self.planes[:, :3].T + self.planes[:, 3] <= 1e-12
                out[near] = inside.all(axis=1)
            else:
                keys = np.floor((points[near] - self.origin) / self.pitch).astype(np.int64)
                ok = np.all((keys >= 0) & (keys < self.filled.shape), axis=1)
                hit = np.zeros(len(keys), bool)
                hit[ok] = self.filled[tuple(keys[ok].T)]
                out[near] = hit
        return out
