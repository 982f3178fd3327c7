"""The light field descriptor (LFD) of Chen et al. 2003, in numpy.

Chen, Tian, Shen and Ouhyoung, "On visual similarity based 3D model retrieval"
(Eurographics 2003): two shapes are similar if they look alike from all sides.

Method
------
1. **Normalise.** The shape is translated so that its area-weighted surface
   centroid is at the origin and scaled so that its farthest vertex lies at
   distance 1. Both are rotation-equivariant, so a turned shape gives turned
   silhouettes, never different ones.
2. **Views.** Cameras sit on the 20 vertices of a regular dodecahedron looking
   at the origin. A parallel projection from a vertex and from the opposite
   vertex gives mirror-image silhouettes, and every feature below is invariant
   to mirroring, so one *light field* is :data:`VIEWS` = 10 silhouettes. The
   dodecahedron is turned so that one of its 5-fold axes is the vertical axis.
3. **Light fields.** Every shape gets :data:`LIGHT_FIELDS` light fields (10,
   as in Chen), the camera system of light field ``l`` turned by
   ``72 degrees * l / LIGHT_FIELDS`` about the vertical axis. Chen turns the
   light fields in all of SO(3); FAME shapes are upright (+Z up, standing on
   the floor), so the poses two shapes differ by are turns about Z, and the
   light fields are spent there. The dodecahedron's own rotations include the
   turns by multiples of 72 degrees about its vertical 5-fold axis and the
   light-field offsets split that step, so the relative turns compared are
   the multiples of 7.2 degrees: a turn about Z is matched to within 3.6
   degrees. (A quarter turn is such a worst case: 90 = 12.5 x 7.2.)
4. **Rendering** (our own rasteriser, no OpenGL): dense deterministic surface
   sampling and splatting. Every triangle is covered by its vertices plus a
   lattice of points (:func:`surface_samples`): rows parallel to its shortest
   edge at most :data:`SAMPLE_SPACING` pixels apart, points on a row at most
   that far apart, so lattice cells are about 0.7 pixel square and every
   point of the triangle is about half a pixel or less from a sample;
   orthographic projection only shrinks distances. A pixel whose centre lies
   in a projected triangle thus receives a sample (checked: no holes in a
   single square sheet seen in 20 random orientations x 100 views; library
   silhouettes have about as many enclosed one-pixel holes, real gaps between
   slats and wires, as with half the spacing), and so do the pixels crossed
   by parts thinner than a pixel (chair rods, coat-stand hooks), which a
   centre-sampling scanline fill would drop.
   Splatting was chosen over a scanline fill because it is a few vectorised
   numpy operations for all 100 images at once (one small matrix product
   projects a block of samples into every view, one fancy-index assignment
   fills the pixels), and its cost grows with the surface area, not with the
   number or shape of the triangles: a long thin cylinder-side triangle gets
   one row of samples, not a big bounding box of pixels to test. Images are
   :data:`RESOLUTION` pixels square over ``[-1, 1]^2``; 64 was enough (48 and
   96 gave the same precision on the library; the sample count, hence the
   rendering time, grows with the square of the resolution).
5. **Features per image**, each from precomputed bases by matrix products over
   all images of a shape at once:

   * magnitudes of the Zernike moments up to order :data:`ZERNIKE_ORDER` (36
     coefficients with ``n - m`` even, ``0 <= m <= n <= 10``) over the unit
     disk, which holds the whole silhouette after normalisation; invariant to
     rotations and reflections of the image;
   * magnitudes of the first :data:`FOURIER_COEFFICIENTS` Fourier coefficients
     of the centroid-distance function of the outer contour (the largest
     distance from the silhouette's centroid to its boundary pixels, in
     :data:`CONTOUR_BINS` angular bins); also rotation/reflection invariant.

   The two groups are weighted by :data:`ZERNIKE_WEIGHT` and
   :data:`FOURIER_WEIGHT` (L1 distance, as in Chen). With both 1, the
   Zernike group makes about 85% of the distance between different library
   shapes; precision on the library hardly changes for Fourier weights from
   0 to 2, so the plain choice is kept.
6. **Distance.** For two descriptors, the distance of light field ``i`` of one
   to light field ``j`` of the other under a rotation ``g`` of the dodecahedron
   is the sum over the 10 views of the L1 distance between view ``v`` and view
   ``g(v)``; the LFD distance is the minimum over all light-field pairs and all
   60 rotations. The 60 view permutations are derived from the geometry
   (:func:`view_permutations`). The 60 sums of one light-field pair are a
   single matrix product of the flattened 10x10 image-distance table with a
   fixed 0/1 matrix (:func:`permutation_matrix`). :func:`pairwise` therefore
   computes, for each row of the upper triangle, one L1 table between all
   images of a shape and all images of the later shapes
   (:func:`scipy.spatial.distance.cdist`, which releases the GIL, so rows run
   in a thread per core), one matrix product and a minimum. The L1 table
   (``(n * 100)**2 / 2`` image pairs) is the cost that bounds the number of
   light fields.

:func:`fame.bench.bench_lfd` measures speed and retrieval quality on the
procedural library.
"""

from __future__ import annotations

import math
import os
import threading
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache
from pathlib import Path

import numpy as np

from ..atomic import atomic_path
from ..errors import FameError

#: Silhouette views per light field (the 10 antipodal vertex pairs of a dodecahedron).
VIEWS = 10
#: Light fields per shape, each at a different turn of the camera system about Z.
LIGHT_FIELDS = 10
#: Side of a silhouette image, in pixels.
RESOLUTION = 64
#: Largest distance between surface samples along and across lattice rows, in pixels.
SAMPLE_SPACING = 0.7
#: Highest order of the Zernike moments.
ZERNIKE_ORDER = 10
#: Angular bins of the centroid-distance function of a contour.
CONTOUR_BINS = 64
#: Fourier coefficients kept of the centroid-distance function (orders 0, 1, ...).
FOURIER_COEFFICIENTS = 10
#: Weight of the Zernike magnitudes in the L1 image distance.
ZERNIKE_WEIGHT = 1.0
#: Weight of the Fourier magnitudes in the L1 image distance.
FOURIER_WEIGHT = 1.0
#: Rotations of the dodecahedron.
ROTATIONS = 60

_GOLDEN = (1 + 5 ** 0.5) / 2
#: Descriptors compared with one query at a time (bounds the work buffers to ~40 MB a thread).
_OTHERS_BLOCK = 256
#: Points projected at a time: keeps the (points, 2 * views) block in cache (3x faster than all at once).
_SPLAT_CHUNK = 1024


# ----------------------------------------------------------------- geometry ---


def rotation_about_z(angle: float) -> np.ndarray:
    """Rotation matrix turning by ``angle`` radians about +Z, ``(3, 3)``."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _rotation_onto(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Rotation taking unit vector ``a`` onto unit vector ``b`` (not antipodal)."""
    axis = np.cross(a, b)
    s, c = np.linalg.norm(axis), float(a @ b)
    if s < 1e-12:
        return np.eye(3)
    k = axis / s
    cross = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + s * cross + (1 - c) * cross @ cross


@lru_cache(maxsize=1)
def dodecahedron_vertices() -> np.ndarray:
    """The 20 unit vertices of a regular dodecahedron with a 5-fold axis along +Z.

    Returns
    -------
    (20, 3) float
        The first 10 have ``z > 0``; vertex ``i + 10`` is the opposite of vertex ``i``.
    """
    g, h = _GOLDEN, 1 / _GOLDEN
    cube = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    rings = []
    for a in (-1, 1):
        for b in (-1, 1):
            rings += [(0, a * h, b * g), (a * h, b * g, 0), (a * g, 0, b * h)]
    vert = np.array(cube + rings, dtype=float)
    vert /= np.linalg.norm(vert, axis=1, keepdims=True)
    face_axis = np.array([0.0, g, 1.0]) / math.hypot(g, 1.0)  # centre of a pentagonal face
    vert = vert @ _rotation_onto(face_axis, np.array([0.0, 0.0, 1.0])).T
    turned = vert @ rotation_about_z(2 * math.pi / 5).T
    if not np.allclose(np.abs(turned @ vert.T).max(axis=1), 1.0, atol=1e-9):
        raise AssertionError("the dodecahedron's vertical axis is not 5-fold")
    upper = vert[vert[:, 2] > 0]  # no vertex lies on the equator of a 5-fold axis
    out = np.concatenate([upper, -upper])
    out.flags.writeable = False
    return out


def view_directions() -> np.ndarray:
    """The 10 view directions of a light field (one vertex of each opposite pair), ``(10, 3)``."""
    return dodecahedron_vertices()[:VIEWS]


@lru_cache(maxsize=1)
def dodecahedron_rotations() -> np.ndarray:
    """The 60 rotations mapping the dodecahedron onto itself, derived from its edges.

    A rotation of the dodecahedron is fixed by where it sends one directed edge,
    and it can send it onto any of the 60 directed edges; the matrix is the one
    taking the frame (vertex, neighbour, their cross product) of edge 0 onto
    the frame of the target edge.

    Returns
    -------
    (60, 3, 3) float
        Rotation matrices, the identity first.
    """
    vert = dodecahedron_vertices()
    gap = np.linalg.norm(vert[:, None] - vert[None], axis=2)
    edge = np.min(gap[gap > 1e-9])
    neighbours = [np.nonzero(np.abs(row - edge) < 1e-6)[0] for row in gap]

    def frame(i, j):
        return np.stack([vert[i], vert[j], np.cross(vert[i], vert[j])], axis=1)

    inverse = np.linalg.inv(frame(0, neighbours[0][0]))
    rotations = [frame(i, j) @ inverse for i in range(len(vert)) for j in neighbours[i]]
    out = np.array(rotations)
    if len(out) != ROTATIONS or not np.allclose(out @ out.transpose(0, 2, 1), np.eye(3), atol=1e-9):
        raise AssertionError("dodecahedron rotations are not 60 orthogonal matrices")
    out.flags.writeable = False
    return out


@lru_cache(maxsize=1)
def view_permutations() -> np.ndarray:
    """How each dodecahedron rotation permutes the 10 views of a light field.

    Returns
    -------
    (60, 10) int
        Row ``r``, entry ``v``: the view whose direction (up to sign) rotation
        ``r`` sends view ``v`` to. Row 0 is the identity.
    """
    views = view_directions()
    turned = np.einsum("rij,vj->rvi", dodecahedron_rotations(), views)
    match = np.abs(turned @ views.T)  # |cos| of the angle to every view
    perms = np.argmax(match, axis=2)
    if not np.allclose(np.take_along_axis(match, perms[..., None], 2), 1.0, atol=1e-9):
        raise AssertionError("a rotation does not map views onto views")
    perms.flags.writeable = False
    return perms


@lru_cache(maxsize=1)
def permutation_matrix() -> np.ndarray:
    """0/1 matrix summing a flattened 10x10 view-distance table along each rotation.

    Returns
    -------
    (100, 60) float32
        ``table.reshape(-1) @ P`` gives, for each rotation ``r``,
        ``sum_v table[v, perm_r(v)]``.
    """
    perms = view_permutations()
    out = np.zeros((VIEWS * VIEWS, ROTATIONS), dtype=np.float32)
    for r, perm in enumerate(perms):
        out[np.arange(VIEWS) * VIEWS + perm, r] = 1
    out.flags.writeable = False
    return out


@lru_cache(maxsize=1)
def _permutation_matrix64() -> np.ndarray:
    """:func:`permutation_matrix` in float64, for products with float64 distance tables."""
    return permutation_matrix().astype(np.float64)


@lru_cache(maxsize=4)
def camera_directions(light_fields: int = LIGHT_FIELDS) -> np.ndarray:
    """View directions of every light field, ``(light_fields, 10, 3)``.

    Light field ``l`` is the dodecahedron turned by ``2 pi / 5 * l / light_fields``
    about +Z: the light fields split the 72-degree step of its vertical 5-fold axis.
    """
    step = 2 * math.pi / 5 / light_fields
    out = np.stack([view_directions() @ rotation_about_z(step * l).T for l in range(light_fields)])
    out.flags.writeable = False
    return out


def image_axes(directions: np.ndarray) -> np.ndarray:
    """Two orthonormal image axes perpendicular to each view direction.

    Parameters
    ----------
    directions : (k, 3) float
        Unit view directions.

    Returns
    -------
    (k, 2, 3) float
        Image x and y axes of every view.
    """
    helper = np.where(np.abs(directions[:, 2:3]) < 0.9, [[0.0, 0.0, 1.0]], [[1.0, 0.0, 0.0]])
    x = np.cross(helper, directions)
    x /= np.linalg.norm(x, axis=1, keepdims=True)
    y = np.cross(directions, x)
    return np.stack([x, y], axis=1)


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


# ----------------------------------------------------------------- features ---


def zernike_indices(order: int = ZERNIKE_ORDER) -> list:
    """The ``(n, m)`` of the Zernike moments used: ``0 <= m <= n <= order``, ``n - m`` even."""
    return [(n, m) for n in range(order + 1) for m in range(n % 2, n + 1, 2)]


def _zernike_radial(n: int, m: int, rho: np.ndarray) -> np.ndarray:
    """Zernike radial polynomial ``R_nm(rho)``."""
    out = np.zeros_like(rho)
    for s in range((n - m) // 2 + 1):
        coef = (-1) ** s * math.factorial(n - s) / (
            math.factorial(s) * math.factorial((n + m) // 2 - s) * math.factorial((n - m) // 2 - s))
        out += coef * rho ** (n - 2 * s)
    return out


@lru_cache(maxsize=4)
def zernike_basis(resolution: int = RESOLUTION, order: int = ZERNIKE_ORDER) -> np.ndarray:
    """Real and imaginary parts of the conjugate Zernike functions on the pixel grid.

    ``images.reshape(k, -1) @ basis`` gives the moments
    ``A_nm = (n + 1) / pi * sum f(x, y) conj(V_nm(x, y)) dA`` over the unit disk,
    as ``[Re A_0, Im A_0, Re A_1, ...]`` (the sign of the imaginary part is
    irrelevant for magnitudes).

    Returns
    -------
    (resolution**2, 2 * n_moments) float32
    """
    x, y = pixel_centres(resolution)
    rho, theta = np.hypot(x, y), np.arctan2(y, x)
    inside = rho <= 1
    area = (2 / resolution) ** 2
    columns = []
    for n, m in zernike_indices(order):
        radial = _zernike_radial(n, m, rho) * inside * ((n + 1) / math.pi * area)
        columns += [radial * np.cos(m * theta), radial * np.sin(m * theta)]
    out = np.stack(columns, axis=1).astype(np.float32)
    out.flags.writeable = False
    return out


def zernike_features(images: np.ndarray) -> np.ndarray:
    """Zernike moment magnitudes of binary images, ``(k, n_moments)`` float32."""
    k, resolution = len(images), images.shape[-1]
    moments = images.reshape(k, -1).astype(np.float32) @ zernike_basis(resolution)
    return np.hypot(moments[:, 0::2], moments[:, 1::2])


def boundary(images: np.ndarray) -> np.ndarray:
    """Pixels of the silhouettes with a background 4-neighbour (or on the image border)."""
    padded = np.pad(images, ((0, 0), (1, 1), (1, 1)))
    inner = (padded[:, :-2, 1:-1] & padded[:, 2:, 1:-1] & padded[:, 1:-1, :-2] & padded[:, 1:-1, 2:])
    return images & ~inner


def contour_radii(images: np.ndarray, bins: int = CONTOUR_BINS) -> np.ndarray:
    """Centroid-distance function of each silhouette's outer contour.

    For each of ``bins`` equal angular sectors around the silhouette's
    centroid, the largest distance from the centroid to a boundary pixel in the
    sector (0 for an empty sector), in image units (the image spans ``[-1, 1]``).

    Returns
    -------
    (k, bins) float32
    """
    k, resolution = len(images), images.shape[-1]
    x, y = pixel_centres(resolution)
    flat = images.reshape(k, -1).astype(np.float32)
    centroid = (flat @ np.stack([x, y, np.ones_like(x)], axis=1).astype(np.float32))
    centroid = centroid[:, :2] / centroid[:, 2:]
    image, pixel = np.nonzero(boundary(images).reshape(k, -1))
    dx, dy = x[pixel] - centroid[image, 0], y[pixel] - centroid[image, 1]
    sector = ((np.arctan2(dy, dx) + math.pi) * (bins / (2 * math.pi))).astype(np.int64) % bins
    radii = np.zeros(k * bins, dtype=np.float32)
    np.maximum.at(radii, image * bins + sector, np.hypot(dx, dy).astype(np.float32))
    return radii.reshape(k, bins)


@lru_cache(maxsize=4)
def fourier_basis(bins: int = CONTOUR_BINS, count: int = FOURIER_COEFFICIENTS) -> np.ndarray:
    """Cosine and sine columns of the discrete Fourier transform, divided by ``bins``.

    Returns
    -------
    (bins, 2 * count) float32
        ``radii @ basis`` gives ``[Re F_0, Im F_0, Re F_1, ...]``.
    """
    angle = 2 * math.pi * np.outer(np.arange(bins), np.arange(count)) / bins
    out = np.empty((bins, 2 * count), dtype=np.float32)
    out[:, 0::2], out[:, 1::2] = np.cos(angle) / bins, np.sin(angle) / bins
    out.flags.writeable = False
    return out


def fourier_features(images: np.ndarray) -> np.ndarray:
    """Magnitudes of the Fourier coefficients of the contours' centroid distance, ``(k, count)``."""
    coef = contour_radii(images) @ fourier_basis()
    return np.hypot(coef[:, 0::2], coef[:, 1::2])


def image_features(images: np.ndarray) -> np.ndarray:
    """The weighted feature vector of every silhouette: Zernike, then Fourier, ``(k, features)``."""
    return np.concatenate([ZERNIKE_WEIGHT * zernike_features(images),
                           FOURIER_WEIGHT * fourier_features(images)], axis=1).astype(np.float32)


def feature_count() -> int:
    """Length of one image's feature vector."""
    return len(zernike_indices()) + FOURIER_COEFFICIENTS


# --------------------------------------------------------------- descriptor ---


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


def descriptor(shape) -> np.ndarray:
    """The light field descriptor of a shape.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        Any shape; only ``vertices``, ``faces`` and ``id`` are used.

    Returns
    -------
    (LIGHT_FIELDS, 10, features) float32
        Feature vector of every view of every light field.

    Raises
    ------
    FameError
        If the mesh is empty, flat (zero height), collapsed to a point or degenerate.
    """
    images = silhouettes(shape)
    features = image_features(images.reshape(-1, RESOLUTION, RESOLUTION))
    return features.reshape(LIGHT_FIELDS, VIEWS, -1)


def _check_descriptor(array, path=None) -> np.ndarray:
    """Return ``array`` as a float32 descriptor, or raise FameError."""
    array = np.asarray(array)
    if array.ndim != 3 or array.shape[1] != VIEWS or not np.issubdtype(array.dtype, np.floating):
        raise FameError(f"not a light field descriptor: expected a float array (light_fields, {VIEWS}, "
                        f"features), got {array.dtype} {array.shape}", path)
    if not np.isfinite(array).all():
        raise FameError("light field descriptor holds non-finite values", path)
    return array.astype(np.float32, copy=False)


def save_descriptor(array, path) -> None:
    """Write a descriptor to ``path`` (``.npy``) atomically (temporary file, then rename).

    Raises
    ------
    FameError
        If ``array`` is not a finite descriptor or ``path`` does not end in ``.npy``.
    """
    array = _check_descriptor(array, path)
    if Path(path).suffix != ".npy":
        raise FameError("descriptor files must end in .npy", path)
    with atomic_path(path) as tmp, open(tmp, "wb") as fh:
        np.save(fh, array, allow_pickle=False)


def load_descriptor(path) -> np.ndarray:
    """Read a descriptor written by :func:`save_descriptor`.

    Raises
    ------
    FameError
        If the file is missing, unreadable or not a finite descriptor.
    """
    try:
        array = np.load(path, allow_pickle=False)
    except FileNotFoundError:
        raise FameError("descriptor file not found", path) from None
    except (OSError, ValueError, EOFError) as exc:
        raise FameError(f"cannot read descriptor: {exc}", path) from None
    return _check_descriptor(array, path)


# ----------------------------------------------------------------- distance ---


class _Scratch(threading.local):
    """Per-thread work buffers, grown on demand and reused (fresh memory is slow to touch)."""

    def get(self, name: str, shape: tuple) -> np.ndarray:
        """A float64 array of ``shape`` backed by this thread's buffer ``name``."""
        size = math.prod(shape)
        buffer = getattr(self, name, None)
        if buffer is None or buffer.size < size:
            buffer = np.empty(size)
            setattr(self, name, buffer)
        return buffer[:size].reshape(shape)


_SCRATCH = _Scratch()


def _distances_from(query: np.ndarray, others: np.ndarray) -> np.ndarray:
    """LFD distances from one descriptor to each of several.

    Parameters
    ----------
    query : (L, 10, F) float
    others : (q, L, 10, F) float

    Returns
    -------
    (q,) float64
        For each other descriptor, the minimum over light-field pairs ``(i, j)``
        and rotations ``r`` of ``sum_v |query[i, v] - other[j, perm_r(v)]|_1``.
    """
    query = np.asarray(query, np.float64)
    others = np.asarray(others, np.float64)
    blocks = [_block_distances_from(query, others[s:s + _OTHERS_BLOCK])
              for s in range(0, len(others), _OTHERS_BLOCK)]
    return np.concatenate(blocks) if blocks else np.zeros(0)


def _block_distances_from(query: np.ndarray, others: np.ndarray) -> np.ndarray:
    """:func:`_distances_from` for one block of float64 descriptors (bounded memory)."""
    from scipy.spatial.distance import cdist

    q, lf, views, feat = others.shape
    table = _SCRATCH.get("table", (lf * views, q * lf * views))  # (i, v) x (other, j, w)
    cdist(query.reshape(-1, feat), others.reshape(-1, feat), "cityblock", out=table)
    grouped = _SCRATCH.get("grouped", (q, lf, lf, views, views))  # other, i, j, v, w
    np.copyto(grouped, table.reshape(lf, views, q, lf, views).transpose(2, 0, 3, 1, 4))
    sums = _SCRATCH.get("sums", (q * lf * lf, ROTATIONS))
    np.matmul(grouped.reshape(-1, views * views), _permutation_matrix64(), out=sums)
    return sums.reshape(q, -1).min(axis=1)


def _stack(descriptors) -> np.ndarray:
    """Check descriptors and stack them into ``(n, L, 10, F)`` float32."""
    arrays = [_check_descriptor(d) for d in descriptors]
    if arrays and any(a.shape != arrays[0].shape for a in arrays):
        raise FameError(f"descriptors differ in shape: {sorted({a.shape for a in arrays})}")
    return np.stack(arrays) if arrays else np.zeros((0, LIGHT_FIELDS, VIEWS, feature_count()), np.float32)


def distances_from(query, others) -> np.ndarray:
    """LFD distances from one descriptor to each of ``others`` (a list or a stacked array)."""
    others = others if isinstance(others, np.ndarray) and others.ndim == 4 else _stack(others)
    return _distances_from(_check_descriptor(query), others)


def distance(a, b) -> float:
    """LFD distance between two descriptors.

    The minimum, over all pairs of light fields and all 60 rotations of the
    dodecahedron, of the summed L1 distances between corresponding views.
    """
    pair = _stack([a, b])
    return float(_distances_from(pair[0], pair[1:])[0])


def _workers() -> int:
    """CPU cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def pairwise(descriptors) -> np.ndarray:
    """The symmetric matrix of LFD distances between descriptors.

    Row ``i`` of the upper triangle (descriptor ``i`` against ``i + 1, ...``)
    is one task; tasks run in a thread per core (the L1 table and the matrix
    product release the GIL) and the result is mirrored.

    Parameters
    ----------
    descriptors : sequence of (L, 10, F) arrays, or an (n, L, 10, F) array

    Returns
    -------
    (n, n) float32
        Exactly symmetric, zero diagonal.
    """
    d = _stack(list(descriptors)).astype(np.float64)
    n = len(d)
    upper = np.zeros((n, n))

    def row(i):
        upper[i, i + 1:] = _distances_from(d[i], d[i + 1:])

    with ThreadPoolExecutor(max_workers=_workers()) as pool:
        list(pool.map(row, range(n - 1)))
    return (upper + upper.T).astype(np.float32)


def precision_at_1(distance, labels) -> dict:
    """Retrieval check: the share of shapes whose nearest other shape has their label.

    Parameters
    ----------
    distance : (n, n) float
        Pairwise LFD distances.
    labels : sequence of str
        A label (category) per shape.

    Returns
    -------
    dict
        ``precision_at_1`` overall and ``by_label``.
    """
    d = np.asarray(distance, float) + np.diag(np.full(len(distance), np.inf))
    labels = np.asarray(labels)
    hits = labels[np.argmin(d, axis=1)] == labels if len(labels) > 1 else np.zeros(0, bool)
    return {"precision_at_1": round(float(hits.mean()), 4) if len(hits) else None,
            "by_label": {str(c): round(float(hits[labels == c].mean()), 4)
                         for c in sorted(set(labels.tolist()))} if len(hits) else {}}


def descriptors_of_folder(shape_dir, out_dir, log=None) -> list:
    """Write ``out_dir/ID.npy`` for every shape ``ID.json`` of a folder; return the paths."""
    from .render import shape_files
    from ..geometry.shape import load_shape

    written = []
    for path in shape_files(shape_dir):
        shape = load_shape(path)
        target = Path(out_dir) / f"{shape.id}.npy"
        save_descriptor(descriptor(shape), target)
        written.append(target)
    if log:
        log(f"{len(written)} descriptors in {out_dir}")
    return written
