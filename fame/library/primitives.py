"""Closed mesh primitives for the procedural library, in metres, +Z up.

All primitives are watertight trimesh meshes. Parts that join are placed so
that their surfaces touch (a leg's top face lies on the seat's bottom face), or
overlap by at most :data:`EMBED` so that joints have no visible gap.
"""

from __future__ import annotations

import numpy as np

#: Largest overlap between two joined parts (metres): joints may sink this deep.
EMBED = 0.002


def box(lo, hi):
    """Axis-aligned box between corners ``lo`` and ``hi``.

    Parameters
    ----------
    lo, hi : (3,) float
        Minimum and maximum corner.
    """
    import trimesh

    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    m = trimesh.creation.box(extents=hi - lo)
    m.apply_translation((lo + hi) / 2)
    return m


def cylinder(p0, p1, radius, sections=20):
    """Closed cylinder from point ``p0`` to point ``p1``.

    Parameters
    ----------
    p0, p1 : (3,) float
        Centres of the two caps.
    radius : float
        Radius in metres.
    sections : int
        Segments around the axis.
    """
    import trimesh

    return trimesh.creation.cylinder(radius=radius, segment=np.array([p0, p1], float),
                                     sections=sections)


def capsule(p0, p1, radius, count=(10, 10)):
    """Closed capsule along ``p0``-``p1``: a cylinder of that length with hemispherical
    caps that reach ``radius`` beyond both points."""
    import trimesh

    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    axis = p1 - p0
    length = float(np.linalg.norm(axis))
    m = trimesh.creation.capsule(height=length, radius=radius, count=list(count))
    # trimesh's capsule is centred on the origin along Z; its caps reach past the segment
    align = trimesh.geometry.align_vectors([0, 0, 1], axis / length)
    m.apply_transform(align)
    m.apply_translation((p0 + p1) / 2)
    return m


def wheel(center, radius, width, axis="x", sections=24):
    """A wheel: a short closed cylinder centred at ``center`` along ``axis``."""
    c = np.asarray(center, float)
    d = np.zeros(3)
    d["xyz".index(axis)] = width / 2
    return cylinder(c - d, c + d, radius, sections)


def torus(center, major, minor, axis="z", sections=(32, 12)):
    """Closed torus (rings, rims) around ``axis`` through ``center``."""
    import trimesh

    m = trimesh.creation.torus(major_radius=major, minor_radius=minor,
                               major_sections=sections[0], minor_sections=sections[1])
    if axis != "z":
        target = np.eye(3)["xyz".index(axis)]
        m.apply_transform(trimesh.geometry.align_vectors([0, 0, 1], target))
    m.apply_translation(center)
    return m


def arc_rocker(center_x, y, radius, half_angle, z_bottom, thickness, width, segments=16):
    """A curved rocker: a bent bar in the XZ plane, lowest point at ``z_bottom``.

    Parameters
    ----------
    center_x, y : float
        Position of the rocker's lowest point in x, and its y.
    radius : float
        Radius of the arc.
    half_angle : float
        Half the arc's opening angle in radians.
    z_bottom : float
        Height of the rocker's underside at its lowest point.
    thickness, width : float
        Radial thickness and width along y.
    """
    import trimesh

    angles = np.linspace(-half_angle, half_angle, segments + 1)
    cz = z_bottom + radius
    n = len(angles)
    verts = []
    for r in (radius, radius - thickness):          # outer, inner
        for yy in (y - width / 2, y + width / 2):   # front, back
            verts.append(np.stack([center_x + r * np.sin(angles), np.full(n, yy),
                                   cz - r * np.cos(angles)], 1))
    v = np.concatenate(verts)  # blocks: outer-front, outer-back, inner-front, inner-back
    of, ob, inf, ib = (np.arange(n) + k * n for k in range(4))
    faces = []
    for a, b in ((of, ob), (ob, ib), (ib, inf), (inf, of)):  # the four long sides
        for i in range(n - 1):
            faces += [[a[i], a[i + 1], b[i + 1]], [a[i], b[i + 1], b[i]]]
    for i in (0, n - 1):  # the two end caps
        faces += [[of[i], inf[i], ib[i]], [of[i], ib[i], ob[i]]]
    m = trimesh.Trimesh(v, np.array(faces), process=True)
    trimesh.repair.fix_normals(m)
    return m
