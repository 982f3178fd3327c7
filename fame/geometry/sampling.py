"""Area-uniform point sampling of a shape, with normals and part ids (seed 3.1.2).

Points are spread over the surface in proportion to area so that analysis does
not depend on the tessellation; every part receives at least a minimum number
of points so that small parts (handles, hooks) stay visible to the analysis.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..atomic import atomic_path
from ..errors import FameError


@dataclass
class PointCloud:
    """Sampled points of a shape.

    Attributes
    ----------
    points : (n, 3) float
        Positions.
    normals : (n, 3) float
        Unit outward normals of the faces the points lie on.
    part : (n,) int
        Part id of every point.
    """

    points: np.ndarray
    normals: np.ndarray
    part: np.ndarray

    def __len__(self) -> int:
        return len(self.points)

    def subset(self, part_ids) -> "PointCloud":
        """Return the points of the given parts only."""
        mask = np.isin(self.part, list(part_ids))
        return PointCloud(self.points[mask], self.normals[mask], self.part[mask])


def face_areas(vertices, faces):
    """Areas of triangles, ``(f,) float``."""
    tri = vertices[faces]
    return 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)


def allocate(areas, total, minimum):
    """Split ``total`` points over parts in proportion to ``areas``, each at least ``minimum``.

    Parameters
    ----------
    areas : (k,) float
        Surface area of every part.
    total : int
        Points to hand out; raised to ``k * minimum`` if smaller.
    minimum : int
        Least points per part.

    Returns
    -------
    (k,) int
        Points per part, summing to ``max(total, k * minimum)``.
    """
    areas = np.asarray(areas, dtype=float)
    k = len(areas)
    total = max(int(total), k * minimum)
    counts = np.full(k, minimum, dtype=np.int64)
    spare = total - counts.sum()
    if spare > 0:
        share = areas / areas.sum() * spare
        extra = np.floor(share).astype(np.int64)
        order = np.argsort(-(share - extra), kind="stable")  # largest remainders first
        extra[order[: spare - extra.sum()]] += 1
        counts += extra
    return counts


def sample_points(shape, count=2048, min_per_part=16, seed=0) -> PointCloud:
    """Sample points uniformly by area over a shape.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        The shape.
    count : int
        Total points (raised to ``n_parts * min_per_part`` if that is larger).
    min_per_part : int
        Least points on every part.
    seed : int
        Seed of the random generator; same seed, same points.

    Returns
    -------
    PointCloud
        Points ordered by part, in the order of ``shape.parts``.
    """
    rng = np.random.default_rng(seed)
    v, f = shape.vertices, shape.faces
    areas = face_areas(v, f)
    normals = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-30)
    pids = shape.part_ids
    faces_of = [np.nonzero(shape.face_part == pid)[0] for pid in pids]
    part_area = np.array([areas[idx].sum() for idx in faces_of])
    counts = allocate(part_area, count, min_per_part)
    pts, nrm, lab = [], [], []
    for pid, idx, n in zip(pids, faces_of, counts):
        if part_area[pids.index(pid)] <= 0:
            raise FameError(f"part {pid} has zero area and cannot carry points")
        cdf = np.cumsum(areas[idx])
        pick = idx[np.searchsorted(cdf, rng.random(n) * cdf[-1], side="right").clip(0, len(idx) - 1)]
        r = rng.random((n, 2))
        flip = r.sum(axis=1) > 1
        r[flip] = 1 - r[flip]
        a, b, c = v[f[pick, 0]], v[f[pick, 1]], v[f[pick, 2]]
        pts.append(a + r[:, :1] * (b - a) + r[:, 1:] * (c - a))
        nrm.append(normals[pick])
        lab.append(np.full(n, pid, dtype=np.int64))
    return PointCloud(np.concatenate(pts), np.concatenate(nrm), np.concatenate(lab))


def save_points(cloud: PointCloud, path) -> None:
    """Write ``ID.points.ply`` (vertex properties x y z nx ny nz part), atomically."""
    from plyfile import PlyData, PlyElement

    names = ("x", "y", "z", "nx", "ny", "nz")
    arr = np.empty(len(cloud), dtype=[(n, "f4") for n in names] + [("part", "i4")])
    for i, n in enumerate(names[:3]):
        arr[n] = cloud.points[:, i]
    for i, n in enumerate(names[3:]):
        arr[n] = cloud.normals[:, i]
    arr["part"] = cloud.part
    with atomic_path(path) as tmp:
        PlyData([PlyElement.describe(arr, "vertex")]).write(str(tmp))


def load_points(path) -> PointCloud:
    """Read ``ID.points.ply``.

    Raises
    ------
    FameError
        If the file is missing, corrupt, lacks a property or holds non-finite values.
    """
    from plyfile import PlyData

    try:
        vert = PlyData.read(str(path))["vertex"].data
    except FileNotFoundError:
        raise FameError("points file not found", path) from None
    except Exception as exc:
        raise FameError(f"cannot read points PLY: {exc}", path) from None
    missing = [n for n in ("x", "y", "z", "nx", "ny", "nz", "part") if n not in vert.dtype.names]
    if missing:
        raise FameError(f"points PLY lacks vertex properties {missing}", path)
    pts = np.stack([vert["x"], vert["y"], vert["z"]], 1).astype(np.float64)
    nrm = np.stack([vert["nx"], vert["ny"], vert["nz"]], 1).astype(np.float64)
    if not (np.isfinite(pts).all() and np.isfinite(nrm).all()):
        raise FameError("points PLY holds non-finite values", path)
    return PointCloud(pts, nrm, np.asarray(vert["part"], dtype=np.int64))
