"""Surface geometry of an imported shape for the upright detector.

What :mod:`fame.importer.upright` measures its candidate features on: the
part meshes gathered into vertices, triangles, areas and normals
(:func:`surface_geometry`), area-weighted surface samples drawn with a fixed
seed (:func:`sample_surface`), mirror symmetry about the planes through the
box centre (:func:`mirror_symmetry`), the check that the shape is not flat
(:func:`check_not_flat`), and the 2D convex support polygon with its area and
the signed distance of a point to its boundary (:func:`convex_polygon`,
:func:`polygon_area`, :func:`signed_margin`).
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from ..errors import FameError

#: Number of area-weighted surface samples of the height maps (drawn with a fixed seed).
SAMPLES = 16384

#: Number of those samples (the first ones) that measure symmetry.
SYMMETRY_SAMPLES = 4096

#: Relative size of the smallest singular value of a degenerate point set.
FLAT_TOLERANCE = 1e-6


# --------------------------------------------------------------------------- geometry


def surface_geometry(meshes, path=None) -> SimpleNamespace:
    """Gather what the features need from the part meshes.

    Parameters
    ----------
    meshes : list of trimesh.Trimesh
        Part meshes in source coordinates.
    path : str or os.PathLike, optional
        File named in errors.

    Returns
    -------
    types.SimpleNamespace
        ``vertices`` (n, 3), ``vertex_part`` (n,), ``triangles`` (f, 3, 3),
        ``areas`` (f,), ``samples`` (SAMPLES, 3), ``parts`` (count),
        ``diagonal``, ``centre`` (box centre), ``com`` (area-weighted centroid)
        and ``symmetry`` (mirror symmetry about the planes through the centre
        across source x, y and z; see :func:`mirror_symmetry`).

    Raises
    ------
    FameError
        If there are no triangles or all points lie on a plane or a line.
    """
    vertices = [np.asarray(m.vertices, dtype=float) for m in meshes]
    triangles = [v[np.asarray(m.faces)] for v, m in zip(vertices, meshes) if len(m.faces)]
    if not triangles:
        raise FameError("no triangles to find the upright orientation from", path)
    allv = np.concatenate(vertices)
    check_not_flat(allv, path)
    tri = np.concatenate(triangles)
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    areas = 0.5 * np.linalg.norm(cross, axis=1)
    lo, hi = allv.min(axis=0), allv.max(axis=0)
    samples = sample_surface(tri, areas)
    reference = sample_surface(tri, areas, SYMMETRY_SAMPLES, seed=1)
    diagonal, centre = float(np.linalg.norm(hi - lo)), (lo + hi) / 2
    return SimpleNamespace(
        vertices=allv, vertex_part=np.repeat(np.arange(len(vertices)), [len(v) for v in vertices]),
        triangles=tri, areas=areas, normals=cross / np.maximum(2 * areas, 1e-300)[:, None],
        samples=samples, parts=len(meshes), diagonal=diagonal,
        centre=centre, com=(areas[:, None] * tri.mean(axis=1)).sum(axis=0) / areas.sum(),
        symmetry=[mirror_symmetry(samples[:SYMMETRY_SAMPLES], reference, centre, i)
                  for i in range(3)])


def check_not_flat(points, path=None) -> None:
    """Raise if ``points`` lie on a plane or a line (a degenerate convex hull).

    Raises
    ------
    FameError
        Naming ``path``, when the smallest spread of the points is below
        :data:`FLAT_TOLERANCE` of the largest.
    """
    centred = points - points.mean(axis=0)
    spread = np.linalg.svd(centred, compute_uv=False) if len(points) >= 3 else np.zeros(3)
    if len(spread) < 3 or spread[0] <= 0 or spread[2] <= FLAT_TOLERANCE * spread[0]:
        kind = "a line or a point" if len(spread) < 2 or spread[1] <= FLAT_TOLERANCE * \
            max(spread[0], 1e-300) else "a plane"
        raise FameError(f"all points of the shape lie on {kind} (degenerate convex hull): no "
                        "upright orientation can be found; give the up axis (--up or "
                        "up_axis) or a solid model", path)


def sample_surface(triangles, areas, count: int = SAMPLES, seed: int = 0) -> np.ndarray:
    """Area-weighted surface samples, drawn with a fixed seed.

    The draw depends only on the triangle order and areas, so a rotated mesh
    gives the rotated samples.
    """
    rng = np.random.default_rng(seed)
    faces = rng.choice(len(areas), size=count, p=areas / areas.sum())
    u, v = rng.random((2, count))
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    t = triangles[faces]
    return t[:, 0] + u[:, None] * (t[:, 1] - t[:, 0]) + v[:, None] * (t[:, 2] - t[:, 0])


def mirror_symmetry(points, reference, centre, axis: int) -> float:
    """Symmetry of the surface about the plane ``x[axis] = centre[axis]``, in [0, 1].

    The mean distance from a mirrored sample to the nearest sample, compared
    with the same distance for a second, independent sample set
    (``reference``), which is what an exactly symmetric surface gives:
    ``min(1, reference distance / mirrored distance)``.
    """
    from scipy.spatial import cKDTree

    tree = cKDTree(points)
    mirrored = points.copy()
    mirrored[:, axis] = 2 * centre[axis] - mirrored[:, axis]
    base = tree.query(reference)[0].mean()
    dist = tree.query(mirrored)[0].mean()
    return float(min(1.0, base / dist)) if dist > 0 else 1.0


# --------------------------------------------------------------------------- support


def convex_polygon(points2d):
    """Return the 2D convex hull of ``points2d`` as ``(m, 2)`` corners, CCW.

    Degenerate sets give one point (``m = 1``) or the two ends of a segment
    (``m = 2``).
    """
    pts = np.unique(np.round(points2d, 12), axis=0)
    if len(pts) >= 3:
        from scipy.spatial import ConvexHull, QhullError

        try:
            return pts[ConvexHull(pts).vertices]
        except QhullError:
            pass
    if len(pts) == 1:
        return pts
    _, _, vt = np.linalg.svd(pts - pts.mean(axis=0))
    t = (pts - pts.mean(axis=0)) @ vt[0]
    return pts[[int(np.argmin(t)), int(np.argmax(t))]]


def polygon_area(poly) -> float:
    """Area of a convex polygon (0 for a point or a segment)."""
    if len(poly) < 3:
        return 0.0
    x, y = poly[:, 0], poly[:, 1]
    return float(0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def segment_distance(p, a, b) -> float:
    """Distance from point ``p`` to the segment ``ab``."""
    ab = b - a
    t = 0.0 if not ab.any() else float(np.clip(np.dot(p - a, ab) / np.dot(ab, ab), 0, 1))
    return float(np.linalg.norm(p - (a + t * ab)))


def signed_margin(p, poly) -> float:
    """Signed distance from ``p`` to the boundary of a convex polygon, positive inside.

    For a point or segment "polygon" it is minus the distance to it.
    """
    m = len(poly)
    edges = [(poly[i], poly[(i + 1) % m]) for i in range(m)] if m >= 2 else [(poly[0], poly[0])]
    outside = min(segment_distance(p, a, b) for a, b in edges)
    if m < 3:
        return -outside
    e = np.roll(poly, -1, axis=0) - poly
    cross = e[:, 0] * (p[1] - poly[:, 1]) - e[:, 1] * (p[0] - poly[:, 0])
    return outside if np.all(cross >= 0) else -outside
