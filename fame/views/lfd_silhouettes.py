"""Silhouettes of the light field descriptor (:mod:`fame.views.lfd`): our own rasteriser.

A shape's mesh is checked and normalised (area-weighted surface centroid at the
origin, farthest vertex at distance 1), its triangles covered by a lattice of
surface samples and the samples splatted, orthographically projected, into the
binary images of every view of every light field (no OpenGL). Numpy only.
"""

from __future__ import annotations

import numpy as np

from ..errors import FameError
from .lfd_cameras import LIGHT_FIELDS, VIEWS, camera_directions, image_axes

#: Side of a silhouette image, in pixels.
RESOLUTION = 64
#: Largest distance between surface samples along and across lattice rows, in pixels.
SAMPLE_SPACING = 0.7
#: Points projected at a time: keeps the (points, 2 * views) block in cache (3x faster than all at once).
_SPLAT_CHUNK = 1024


# ------------------------------------------------------ input and sampling ---


def _rejected(shape, problem: str) -> FameError:
    """The error for a shape whose mesh cannot be described."""
    return FameError(f"shape {getattr(shape, 'id', '?')!r}: {problem}; "
                     "cannot compute its light field descriptor")


def mesh_triangles(shape) -> tuple:
    """Check a shape's mesh and return its triangles and the vertices they use.

    Returns
    -------
    tri : (f, 3, 3) float
        Triangle coordinates.
    vertices : (u, 3) float
        Every vertex used by a triangle, once.

    Raises
    ------
    FameError
        Naming the shape, if the mesh is empty, has bad face indices or
        non-finite coordinates, is collapsed to a single point, is flat (zero
        height along Z) or has no area.
    """
    v = np.asarray(shape.vertices, dtype=np.float64)
    f = np.asarray(shape.faces)
    if v.ndim != 2 or v.shape[1] != 3 or f.ndim != 2 or f.shape[1] != 3 or not (len(v) and len(f)):
        raise _rejected(shape, "empty mesh (no vertices or no triangles)")
    if not np.issubdtype(f.dtype, np.integer) or f.min() < 0 or f.max() >= len(v):
        raise _rejected(shape, "face indices out of range")
    tri = v[f]
    if not np.isfinite(tri).all():
        raise _rejected(shape, "non-finite vertex coordinates")
    extent = np.ptp(tri.reshape(-1, 3), axis=0)
    if extent.max() <= 1e-12 * max(1.0, float(np.abs(tri).max())):
        raise _rejected(shape, "mesh collapsed to a single point")
    if extent[2] <= 1e-9 * extent.max():
        raise _rejected(shape, "mesh is flat (zero height along Z)")
    if _areas(tri).sum() <= 1e-12 * float(extent @ extent):
        raise _rejected(shape, "mesh has zero surface area")
    return tri, v[np.unique(f)]


def _areas(tri: np.ndarray) -> np.ndarray:
    """Areas of ``(f, 3, 3)`` triangles, ``(f,)``."""
    return 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)


def normalise(tri: np.ndarray, vertices: np.ndarray) -> tuple:
    """Centre on the area-weighted surface centroid and scale into the unit ball.

    Parameters
    ----------
    tri : (f, 3, 3) float
        Triangle coordinates.
    vertices : (u, 3) float
        The vertices used by the triangles.

    Returns
    -------
    tri, vertices : (f, 3, 3) float, (u, 3) float
        Moved and scaled alike, the farthest vertex at distance 1 from the origin.
    """
    areas = _areas(tri)
    centre = (areas @ tri.mean(axis=1)) / areas.sum()
    vertices = vertices - centre
    scale = 1 / np.linalg.norm(vertices, axis=1).max()
    return (tri - centre) * scale, vertices * scale


def _ranges(counts: np.ndarray) -> tuple:
    """For groups of ``counts`` items: each item's group and its index within the group."""
    group = np.repeat(np.arange(len(counts)), counts)
    start = np.cumsum(counts) - counts
    return group, np.arange(len(group)) - start[group]


def _from_sharpest_corner(tri: np.ndarray) -> tuple:
    """Each triangle as corners ``A, B, C`` with ``BC`` its shortest side, and ``|BC|``."""
    side = np.linalg.norm(tri[:, [1, 2, 0]] - tri[:, [2, 0, 1]], axis=2)  # side i faces corner i
    apex = np.argmin(side, axis=1)
    order = (apex[:, None] + np.arange(3)) % 3
    a, b, c = np.moveaxis(np.take_along_axis(tri, order[:, :, None], axis=1), 1, 0)
    return a, b, c, side[np.arange(len(tri)), apex]


def surface_samples(tri: np.ndarray, vertices: np.ndarray, spacing: float) -> np.ndarray:
    """Cover triangles with the mesh vertices plus a lattice of points about ``spacing`` apart.

    Each triangle is seen from the vertex ``A`` opposite its shortest edge
    ``BC``: rows ``A + t (B - A) .. A + t (C - A)`` at ``t = i / n``,
    ``i = 1 .. n``, with ``n = ceil(max(|AB|, |AC|) / spacing)``, and on each
    row ``k = ceil(t |BC| / spacing)`` points at the centres of ``k`` equal
    pieces. Rows and the points on a row are at most ``spacing`` apart, so the
    lattice cells are about ``spacing`` square. Triangles whose sides are all
    shorter than ``spacing`` are covered by their vertices alone (every point
    of such a triangle is within ``spacing / sqrt(3)`` of a vertex). Slivers
    get one point per row, fat triangles about one point per ``spacing**2``.

    Parameters
    ----------
    tri : (f, 3, 3) float
        Triangles.
    vertices : (u, 3) float
        Their vertices, each once.
    spacing : float
        Largest gap between rows and between the points of a row.

    Returns
    -------
    (m, 3) float32
        Sample points, the vertices first.
    """
    a, b, c, base = _from_sharpest_corner(tri)
    reach = np.maximum(np.linalg.norm(b - a, axis=1), np.linalg.norm(c - a, axis=1))
    big = reach > spacing
    a, b, c, base = a[big], b[big] - a[big], c[big] - a[big], base[big]
    steps = np.ceil(reach[big] / spacing).astype(np.int64)
    row_tri, row_index = _ranges(steps)
    t = (row_index + 1) / steps[row_tri]
    per_row = np.maximum(1, np.ceil(t * base[row_tri] / spacing)).astype(np.int64)
    point_row, point_index = _ranges(per_row)
    s = ((point_index + 0.5) / per_row[point_row])[:, None]
    t, k = t[point_row, None], row_tri[point_row]
    lattice = a[k] + t * ((1 - s) * b[k] + s * c[k])
    return np.concatenate([vertices, lattice]).astype(np.float32)


# ---------------------------------------------------------------- rendering ---


def projection_matrix(directions: np.ndarray, resolution: int = RESOLUTION) -> np.ndarray:
    """Matrix taking homogeneous points ``[x, y, z, 1]`` to pixel coordinates in all views.

    For a point in the unit ball, column ``v`` gives its image column in view
    ``v`` and column ``k + v`` its image row, both in ``[0, resolution)``, so
    that truncating to integers gives its pixel.

    Returns
    -------
    (4, 2 * k) float32
    """
    axes = image_axes(np.asarray(directions, dtype=np.float64))
    half = resolution / 2 * (1 - 1e-5)  # keep +-1 inside the edge pixels despite float32 rounding
    out = np.empty((4, 2 * len(axes)))
    out[:3] = np.concatenate([axes[:, 0], axes[:, 1]]).T * half
    out[3] = resolution / 2
    return out.astype(np.float32)


def render_silhouettes(points: np.ndarray, directions: np.ndarray,
                       resolution: int = RESOLUTION) -> np.ndarray:
    """Splat points, orthographically projected along each direction, into binary images.

    Parameters
    ----------
    points : (m, 3) float
        Surface samples inside the unit ball.
    directions : (k, 3) float
        Unit view directions.
    resolution : int
        Image side in pixels; the image spans ``[-1, 1]^2``.

    Returns
    -------
    (k, resolution, resolution) bool
        Silhouettes, indexed ``[view, row (image y), column (image x)]``.
    """
    k = len(directions)
    homogeneous = np.empty((len(points), 4), dtype=np.float32)
    homogeneous[:, :3], homogeneous[:, 3] = points, 1
    project = projection_matrix(directions, resolution)
    first_row = np.arange(k, dtype=np.int32) * np.int32(resolution)  # of each view in the stack
    images = np.zeros(k * resolution * resolution, dtype=bool)
    for start in range(0, len(points), _SPLAT_CHUNK):
        pixel = (homogeneous[start:start + _SPLAT_CHUNK] @ project).astype(np.int32)
        flat = pixel[:, k:]
        flat += first_row
        flat *= np.int32(resolution)
        flat += pixel[:, :k]
        images[flat.ravel()] = True
    return images.reshape(k, resolution, resolution)


def pixel_centres(resolution: int = RESOLUTION) -> tuple:
    """Coordinates ``(x, y)`` in ``[-1, 1]`` of the pixel centres, each ``(resolution**2,)``."""
    c = (np.arange(resolution) + 0.5) * (2 / resolution) - 1
    y, x = np.meshgrid(c, c, indexing="ij")
    return x.ravel(), y.ravel()


def silhouettes(shape, light_fields: int = LIGHT_FIELDS, resolution: int = RESOLUTION) -> np.ndarray:
    """All silhouettes of a shape, ``(light_fields, 10, resolution, resolution)`` bool.

    Raises
    ------
    FameError
        For an empty, flat or collapsed mesh (see :func:`mesh_triangles`).
    """
    tri, vertices = normalise(*mesh_triangles(shape))
    points = surface_samples(tri, vertices, SAMPLE_SPACING * 2 / resolution)
    images = render_silhouettes(points, camera_directions(light_fields).reshape(-1, 3), resolution)
    return images.reshape(light_fields, VIEWS, resolution, resolution)
