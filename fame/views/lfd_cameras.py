"""Camera geometry of the light field descriptor (:mod:`fame.views.lfd`).

The regular dodecahedron whose vertices carry the cameras (a 5-fold axis along
+Z), its 60 rotations and how they permute the 10 views of a light field, the
0/1 matrix summing a view-distance table along each rotation, the turned camera
systems of the light fields and the image axes of a view. Numpy only.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

#: Silhouette views per light field (the 10 antipodal vertex pairs of a dodecahedron).
VIEWS = 10
#: Light fields per shape, each at a different turn of the camera system about Z.
LIGHT_FIELDS = 10
#: Rotations of the dodecahedron.
ROTATIONS = 60

_GOLDEN = (1 + 5 ** 0.5) / 2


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
