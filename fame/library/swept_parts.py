"""Swept and lofted parts of the storage, rolling and hanging generators.

Closed meshes lofted through rings (:func:`loft`), round tubes swept along
paths (:func:`tube`) with corners smoothed by :func:`rounded`, circular and
elliptic arcs (:func:`arc_points`), and what is built from them: J-shaped
hooks (:func:`j_hook`), push handles (:func:`push_handle`) and plates bent
round an axis (:func:`bent_plate`: canopies, saddles). Every helper returns
closed trimesh meshes in metres, +Z up, with the front towards -Y.
"""

from __future__ import annotations

import numpy as np


def _closed(vertices, faces):
    """A mesh from raw arrays, its faces turned so that the volume is positive."""
    import trimesh

    m = trimesh.Trimesh(np.asarray(vertices, float), np.asarray(faces, np.int64), process=False)
    if m.volume < 0:
        m.invert()
    return m


def loft(rings, start=None, end=None):
    """A closed mesh through a sequence of rings, capped by fans at both ends.

    Parameters
    ----------
    rings : (k, m, 3) float
        ``k >= 2`` rings of ``m`` points each, in the same order around.
    start, end : (3,) float, optional
        Apex of the first and last cap fan; the ring's centroid when omitted
        (give a point on a curved surface to make the cap follow it).
    """
    rings = np.asarray(rings, float)
    k, m, _ = rings.shape
    start = rings[0].mean(0) if start is None else np.asarray(start, float)
    end = rings[-1].mean(0) if end is None else np.asarray(end, float)
    verts = np.concatenate([rings.reshape(-1, 3), [start, end]])
    j = np.arange(m)
    jn = (j + 1) % m
    faces = []
    for i in range(k - 1):
        a, b = i * m + j, i * m + jn
        c, d = (i + 1) * m + jn, (i + 1) * m + j
        faces += [np.stack([a, b, c], 1), np.stack([a, c, d], 1)]
    s, e = k * m, k * m + 1
    faces.append(np.stack([np.full(m, s), jn, j], 1))
    last = (k - 1) * m
    faces.append(np.stack([np.full(m, e), last + j, last + jn], 1))
    return _closed(verts, np.concatenate(faces))


def rounded(points, reach, steps=6):
    """A polyline whose inner corners are replaced by smooth curves.

    Parameters
    ----------
    points : (n, 3) float
        Corners of the polyline.
    reach : float
        How far along each segment a corner's curve starts (at most half the
        segment).
    steps : int
        Points per curve.

    Returns
    -------
    (p, 3) float
        The path, without repeated points; its first and last segments keep
        their directions.
    """
    pts = np.asarray(points, float)
    out = [pts[0]]
    for a, b, c in zip(pts[:-2], pts[1:-1], pts[2:]):
        da = min(reach, 0.5 * np.linalg.norm(a - b))
        dc = min(reach, 0.5 * np.linalg.norm(c - b))
        t1 = b + (a - b) / np.linalg.norm(a - b) * da
        t2 = b + (c - b) / np.linalg.norm(c - b) * dc
        s = np.linspace(0, 1, steps)[:, None]
        out += list((1 - s) ** 2 * t1 + 2 * s * (1 - s) * b + s ** 2 * t2)
    out = np.array(out + [pts[-1]])
    keep = np.concatenate([[True], np.linalg.norm(np.diff(out, axis=0), axis=1) > 1e-9])
    return out[keep]


def tube(path, radius, sections=12):
    """A closed round tube swept along ``path``, with flat caps at both ends.

    The end caps are perpendicular to the first and last segment, so a tube
    that starts with a segment normal to a face stands on it face to face.

    Parameters
    ----------
    path : (n, 3) float
        Points of the centre line (no two consecutive equal).
    radius : float
        Tube radius.
    sections : int
        Points around the tube.
    """
    p = np.asarray(path, float)
    seg = np.diff(p, axis=0)
    seg /= np.linalg.norm(seg, axis=1, keepdims=True)
    tang = np.concatenate([seg[:1], seg[:-1] + seg[1:], seg[-1:]])
    tang /= np.linalg.norm(tang, axis=1, keepdims=True)
    helper = np.eye(3)[np.argmin(np.abs(tang[0]))]
    normal = np.cross(tang[0], helper)
    a = np.linspace(0, 2 * np.pi, sections, endpoint=False)
    rings = []
    for t in tang:
        normal = normal - normal @ t * t
        normal /= np.linalg.norm(normal)
        bi = np.cross(t, normal)
        rings.append(radius * (np.cos(a)[:, None] * normal + np.sin(a)[:, None] * bi))
    rings = np.array(rings) + p[:, None, :]
    return loft(rings, p[0], p[-1])


def arc_points(center, radius, a0, a1, plane, count=12):
    """Points of a circular arc (or an ellipse with ``radius = (r_u, r_v)``).

    Parameters
    ----------
    center : (3,) float
        Centre of the arc.
    radius : float or (2,) float
        Radius, or the two half axes along the plane's axes.
    a0, a1 : float
        Start and end angle (radians) from the plane's first axis.
    plane : str
        Two axis letters, e.g. ``"xz"``: the first is angle 0.

    Returns
    -------
    (count, 3) float
    """
    ru, rv = np.broadcast_to(np.asarray(radius, float), (2,))
    a = np.linspace(a0, a1, count)
    out = np.tile(np.asarray(center, float), (count, 1))
    out[:, "xyz".index(plane[0])] += ru * np.cos(a)
    out[:, "xyz".index(plane[1])] += rv * np.sin(a)
    return out


def j_hook(start, out, rise, radius, up=(0.0, 0.0, 1.0)):
    """A J-shaped hook from a vertical face: out along ``out``, then bent up.

    Parameters
    ----------
    start : (3,) float
        Centre of the hook's foot on the face.
    out : (3,) float
        Unit normal of the face (the direction the hook grows in).
    rise : float
        Reach of the hook away from the face; its tip rises ``0.6 * rise``.
    radius : float
        Radius of the hook's rod.
    """
    s, o, u = (np.asarray(v, float) for v in (start, out, up))
    path = rounded([s, s + o * rise, s + o * rise + u * 0.6 * rise], 0.4 * rise, 8)
    return tube(path, radius, 10)


def push_handle(x, y, z0, rise, back, radius):
    """A push handle: a tube up from two post tops at ``(+-x, y, z0)`` and across.

    Parameters
    ----------
    x, y, z0 : float
        The posts' top centres are ``(-x, y, z0)`` and ``(x, y, z0)``; the tube
        stands on them face to face.
    rise : float
        Height of the straight, vertical feet.
    back : float
        How far the grip is swept back (+Y) and up beyond the feet (0: straight).
    radius : float
        Tube radius.
    """
    side = [(x, y, z0), (x, y, z0 + rise)]
    if back > 0:
        side.append((x, y + back, z0 + rise + 0.6 * back))
    left = [(-a, b, c) for a, b, c in side]
    return tube(rounded(left + side[::-1], 0.04, 8), radius, 14)


def bent_plate(center, axis, r_in, r_out, a0, a1, length, segments=24):
    """A plate bent round ``axis``: an annular sector extruded along the axis.

    Parameters
    ----------
    center : (3,) float
        A point of the axis, at the middle of the plate's length.
    axis : {"x", "y"}
        Axis the plate is bent round.
    r_in, r_out : float
        Inner and outer radius.
    a0, a1 : float
        Angles (radians) of its two long edges, measured from +Y (axis x) or
        +X (axis y) towards +Z.
    length : float
        Extent along the axis.
    """
    u = "y" if axis == "x" else "x"
    k = "xyz".index(axis)
    rings = []
    for r, s in ((r_out, -0.5), (r_out, 0.5), (r_in, 0.5), (r_in, -0.5)):
        pts = arc_points(center, r, a0, a1, u + "z", segments + 1)
        pts[:, k] += s * length
        rings.append(pts)
    return loft(np.stack(rings, 1))
