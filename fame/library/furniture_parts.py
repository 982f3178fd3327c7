"""Shared building blocks of the furniture generators.

Legs, rails, slatted panels, handles, drawers, drawer units, rockers and a
small :class:`PartList` that collects labelled parts and builds the
:class:`fame.geometry.shape.Shape`. Every helper returns closed trimesh meshes in
metres, +Z up, with the front of the object towards -Y. Joined pieces either
touch face to face or sink :data:`SINK` into each other where a curved surface
meets another part (a wheel under a leg, a round rail against a round leg).
"""

from __future__ import annotations

import numpy as np

from ..geometry.shape import Part, Shape
from ..vocab import CATEGORY_PART_NAMES, check_label
from .primitives import EMBED, arc_rocker, box, cylinder, wheel

#: Depth (metres) by which a curved surface sinks into the part it rests on;
#: below :data:`fame.library.primitives.EMBED`.
SINK = 0.75 * EMBED

#: Radius of bar handles and of their stand-offs (metres).
HANDLE_RADIUS = 0.006

#: How far a handle stands out of the face it is fixed to (metres).
HANDLE_DEPTH = 0.028


class PartList:
    """The parts of one shape under construction.

    Parameters
    ----------
    category : str
        Category whose part-name vocabulary the parts use.
    categories : list of str, optional
        The shape's categories; ``[category]`` when omitted (pass ``[]`` for
        uncategorised objects).
    """

    def __init__(self, category, categories=None):
        self.category = category
        self.categories = [category] if categories is None else list(categories)
        self.parts = []
        self.meshes = []

    def add(self, name, label, mesh, symmetry=None) -> int:
        """Add one part and return its id.

        Parameters
        ----------
        name : str
            Part name from the category's vocabulary.
        label : str or None
            Functionality label.
        mesh : trimesh.Trimesh or list of trimesh.Trimesh
            The part's closed mesh, or closed pieces joined into one part.
        symmetry : str or None
            Symmetry group shared by symmetric copies.
        """
        if name not in CATEGORY_PART_NAMES[self.category]:
            raise ValueError(f"part name {name!r} is not in the {self.category} vocabulary")
        check_label(label)
        pid = len(self.parts)
        self.parts.append(Part(pid, name, label, symmetry))
        self.meshes.append(union(mesh) if isinstance(mesh, (list, tuple)) else mesh)
        return pid

    def add_group(self, name, label, meshes, symmetry) -> list:
        """Add symmetric copies, one part each; a lone copy gets no symmetry group.

        Returns
        -------
        list of int
            The new part ids.
        """
        group = symmetry if len(meshes) > 1 else None
        return [self.add(name, label, m, group) for m in meshes]

    def build(self, shape_id, variant) -> Shape:
        """Return the shape, centred on x = y = 0 and standing on z = 0.

        Parameters
        ----------
        shape_id : str
            Id of the shape.
        variant : dict
            The structural choices, stored as ``meta["variant"]``.
        """
        verts = np.concatenate([m.vertices for m in self.meshes])
        lo, hi = verts.min(0), verts.max(0)
        shift = np.array([-(lo[0] + hi[0]) / 2, -(lo[1] + hi[1]) / 2, -lo[2]])
        meshes = [m.copy() for m in self.meshes]
        for m in meshes:
            m.vertices = m.vertices + shift
        return Shape.from_part_meshes(shape_id, self.categories, self.parts, meshes,
                                      meta={"variant": dict(variant)})


def union(meshes):
    """Join closed meshes into one mesh (no boolean: pieces keep their own surfaces)."""
    import trimesh

    return trimesh.util.concatenate(list(meshes))


def hull(points):
    """Convex hull of ``(n, 3) float`` points as a closed mesh."""
    import trimesh

    return trimesh.convex.convex_hull(np.asarray(points, float))


def mirror_x(mesh):
    """A copy of ``mesh`` mirrored in the plane x = 0 (left from right)."""
    m = mesh.copy()
    m.apply_transform(np.diag([-1.0, 1.0, 1.0, 1.0]))
    return m


def rotate_z(mesh, angle):
    """A copy of ``mesh`` turned by ``angle`` radians about the vertical axis x = y = 0."""
    import trimesh

    m = mesh.copy()
    m.apply_transform(trimesh.transformations.rotation_matrix(angle, [0, 0, 1]))
    return m


def leg(x, y, z0, z1, thickness, round_leg=False, sections=16):
    """One vertical leg centred on ``(x, y)`` from ``z0`` to ``z1``.

    Parameters
    ----------
    x, y : float
        Centre of the leg.
    z0, z1 : float
        Bottom and top.
    thickness : float
        Side of a square leg or diameter of a round one.
    round_leg : bool
        Round (cylinder) instead of square (box).
    """
    if round_leg:
        return cylinder((x, y, z0), (x, y, z1), thickness / 2, sections)
    h = thickness / 2
    return box((x - h, y - h, z0), (x + h, y + h, z1))


def four_legs(half_x, half_y, z0, z1, thickness, round_legs=False):
    """Four vertical legs centred on ``(+-half_x, +-half_y)``.

    Returns
    -------
    list of trimesh.Trimesh
        Front-left, front-right, back-left, back-right.
    """
    return [leg(sx * half_x, sy * half_y, z0, z1, thickness, round_legs)
            for sy in (-1, 1) for sx in (-1, 1)]


def leg_reach(thickness, round_leg=False):
    """Distance from a leg's axis at which a rail that ends against the leg stops.

    A square leg is met face to face; a round leg is entered by :data:`SINK`.
    """
    return thickness / 2 - (SINK if round_leg else 0.0)


def rod(p0, p1, thickness, round_rod=False, sections=12):
    """An axis-parallel rail from ``p0`` to ``p1`` (points on its axis).

    Parameters
    ----------
    p0, p1 : (3,) float
        Ends of the axis; they differ in one coordinate only.
    thickness : float
        Side of the square section, or diameter of the round one.
    round_rod : bool
        Round (cylinder) instead of square (box).
    """
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    if round_rod:
        return cylinder(p0, p1, thickness / 2, sections)
    pad = np.where(np.isclose(p0, p1), thickness / 2, 0.0)
    return box(np.minimum(p0, p1) - pad, np.maximum(p0, p1) + pad)


def slatted_panel(lo, hi, count, width, axis="x", end_gaps=True):
    """Parallel slats spread evenly inside the box ``lo``-``hi``.

    Parameters
    ----------
    lo, hi : (3,) float
        Corners of the box the slats fill; each slat spans it fully along the
        two axes other than ``axis``.
    count : int
        Number of slats.
    width : float
        Size of one slat along ``axis``.
    axis : {"x", "y", "z"}
        Direction in which the slats follow one another.
    end_gaps : bool
        Leave a gap before the first and after the last slat (as between two
        posts); otherwise the outer slats are flush with the box's ends.

    Returns
    -------
    list of trimesh.Trimesh
    """
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    k = "xyz".index(axis)
    span = hi[k] - lo[k]
    if end_gaps:
        gap = (span - count * width) / (count + 1)
        start = lo[k] + gap
    elif count > 1:
        gap = (span - count * width) / (count - 1)
        start = lo[k]
    else:
        gap, start = 0.0, lo[k] + (span - width) / 2
    slats = []
    for i in range(count):
        a, b = lo.copy(), hi.copy()
        a[k] = start + i * (width + gap)
        b[k] = a[k] + width
        slats.append(box(a, b))
    return slats


def handle(center, length, style="bar", axis="x"):
    """A handle fixed to a vertical face ``y = center[1]``, standing out towards -Y.

    Parameters
    ----------
    center : (3,) float
        Point of the face at the handle's middle.
    length : float
        Length of a bar handle along ``axis`` (ignored for knobs).
    style : {"bar", "knob"}
        A bar on two stand-offs, or a round knob.
    axis : {"x", "z"}
        Direction of a bar: horizontal (drawers) or vertical (doors).

    Returns
    -------
    trimesh.Trimesh
        Pieces joined into one closed part.
    """
    c = np.asarray(center, float)
    front = c - np.array([0.0, HANDLE_DEPTH, 0.0])
    if style == "knob":
        stem = cylinder(c, c - [0, 0.6 * HANDLE_DEPTH, 0], 0.008, 16)
        head = cylinder(c - [0, 0.5 * HANDLE_DEPTH, 0], front, 0.015, 16)
        return union([stem, head])
    d = np.zeros(3)
    d["xyz".index(axis)] = length / 2
    bar = cylinder(front - d, front + d, HANDLE_RADIUS, 12)
    off = d * (1 - 4 * HANDLE_RADIUS / length)
    posts = [cylinder(c + s * off, front + s * off, 0.8 * HANDLE_RADIUS, 10) for s in (-1, 1)]
    return union([bar] + posts)


def drawer_with_handle(lo, hi, style="bar"):
    """A drawer filling the box ``lo``-``hi`` with a handle centred on its front (``y = lo[1]``).

    Returns
    -------
    drawer, handle : trimesh.Trimesh
        The drawer box and its handle, touching face to face.
    """
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    width = hi[0] - lo[0]
    center = np.array([(lo[0] + hi[0]) / 2, lo[1], (lo[2] + hi[2]) / 2])
    return box(lo, hi), handle(center, min(0.55 * width, 0.16), style)


def drawer_unit(lo, hi, count, wall=0.018, style="bar", proud=0.004):
    """A carcass open at the front with ``count`` equal drawers in its openings.

    Parameters
    ----------
    lo, hi : (3,) float
        Corners of the carcass; its front is ``y = lo[1]``.
    count : int
        Number of drawers, stacked.
    wall : float
        Thickness of the carcass boards and of the dividers between drawers.
    style : {"bar", "knob"}
        Handle style.
    proud : float
        How far the drawer fronts stand out of the carcass front.

    Returns
    -------
    carcass : trimesh.Trimesh
        Sides, top, bottom, back and dividers joined into one part.
    drawers, handles : list of trimesh.Trimesh
        From the bottom drawer up; each handle touches its drawer's front.
    """
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    boards = [box((x0, y0, z0), (x0 + wall, y1, z1)), box((x1 - wall, y0, z0), (x1, y1, z1)),
              box((x0 + wall, y0, z0), (x1 - wall, y1, z0 + wall)),
              box((x0 + wall, y0, z1 - wall), (x1 - wall, y1, z1)),
              box((x0 + wall, y1 - wall, z0 + wall), (x1 - wall, y1, z1 - wall))]
    step = (z1 - z0 - wall) / count
    drawers, handles = [], []
    for i in range(count):
        bottom = z0 + wall + i * step
        if i > 0:
            boards.append(box((x0 + wall, y0, bottom - wall), (x1 - wall, y1 - wall, bottom)))
        d, h = drawer_with_handle((x0 + wall, y0 - proud, bottom),
                                  (x1 - wall, y1 - wall, bottom + step - wall), style)
        drawers.append(d)
        handles.append(h)
    return union(boards), drawers, handles


def rocker(axis, offset, radius, half_angle, thickness, width, segments=24):
    """A floor rocker running along ``axis``, its lowest point at 0 on that axis and at z = 0.

    Parameters
    ----------
    axis : {"x", "y"}
        Direction the rocker runs in (the direction of rocking).
    offset : float
        Position of the rocker on the other horizontal axis.
    radius, half_angle : float
        Radius of the arc and half its opening angle (radians).
    thickness, width : float
        Radial thickness and width across the rocker.
    """
    import trimesh

    if axis == "x":
        return arc_rocker(0.0, offset, radius, half_angle, 0.0, thickness, width, segments)
    m = arc_rocker(0.0, 0.0, radius, half_angle, 0.0, thickness, width, segments)
    m.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [0, 0, 1]))
    m.apply_translation([offset, 0.0, 0.0])
    return m


def rocker_top(t, radius, thickness):
    """Height of a rocker's upper surface at distance ``t`` along it from its lowest point."""
    return radius - np.sqrt((radius - thickness) ** 2 - np.square(t))


def rocker_half_angle(reach, radius):
    """Half opening angle of a rocker of ``radius`` that reaches ``reach`` either side."""
    return float(np.arcsin(min(reach / radius, 0.95)))


def block_on_rocker(lo_xy, hi_xy, z_top, axis, radius, thickness):
    """A vertical block (leg, post) from a rocker's curved top up to ``z_top``.

    Its bottom face is the plane through the rocker's upper surface under the
    block's corners, sunk by :data:`SINK`, so it rests on the curve without a gap.

    Parameters
    ----------
    lo_xy, hi_xy : (2,) float
        Corners of the block's footprint.
    z_top : float
        Height of its flat top.
    axis : {"x", "y"}
        Direction the rocker runs in.
    radius, thickness : float
        The rocker's radius and radial thickness (see :func:`rocker`).
    """
    k = "xy".index(axis)
    pts = []
    for x in (lo_xy[0], hi_xy[0]):
        for y in (lo_xy[1], hi_xy[1]):
            t = (x, y)[k]
            pts += [(x, y, z_top), (x, y, rocker_top(t, radius, thickness) - SINK)]
    return hull(pts)


def splayed_leg(top_xy, bottom_xy, z0, z1, radius, sides=16):
    """A round leg leaning from ``bottom_xy`` at ``z0`` to ``top_xy`` at ``z1``.

    Both ends are horizontal discs, so the leg stands flat on the floor and
    meets a seat's underside face to face.
    """
    a = np.linspace(0, 2 * np.pi, sides, endpoint=False)
    ring = radius * np.stack([np.cos(a), np.sin(a)], 1)
    bottom = np.column_stack([ring + bottom_xy, np.full(sides, z0)])
    top = np.column_stack([ring + top_xy, np.full(sides, z1)])
    return hull(np.concatenate([bottom, top]))


def caster(x, y, radius, width, axis="x"):
    """A wheel on the floor under ``(x, y)``; what it carries starts at :func:`caster_top`."""
    return wheel((x, y, radius), radius, width, axis)


def caster_top(radius):
    """Height of the underside of the part a :func:`caster` of ``radius`` carries."""
    return 2 * radius - SINK


def shear_y(mesh, z0, slope):
    """A copy of ``mesh`` raked backwards: each point moves ``slope * (z - z0)`` along +Y.

    Points at height ``z0`` stay where they are, so a chair back sheared about the
    seat's top keeps standing on the seat; parts sheared together keep touching.
    """
    m = mesh.copy()
    shear = np.eye(4)
    shear[1, 2], shear[1, 3] = slope, -slope * z0
    m.apply_transform(shear)
    return m


def tube(points, radius, sections=16):
    """A bent round tube along a polyline (tubular chair frames).

    Parameters
    ----------
    points : (n, 3) float
        Points on the tube's axis; consecutive points give one straight run.
    radius : float
        Radius of the tube.

    Returns
    -------
    trimesh.Trimesh
        Closed cylinders, one per run, and a ball at every bend, joined into one part.
    """
    import trimesh

    pts = np.asarray(points, float)
    pieces = [cylinder(p, q, radius, sections) for p, q in zip(pts, pts[1:])]
    for p in pts[1:-1]:
        ball = trimesh.creation.icosphere(subdivisions=2, radius=radius)
        ball.apply_translation(p)
        pieces.append(ball)
    return union(pieces)


def splayed_axis(top_xy, bottom_xy, z0, z1, z):
    """Centre ``(x, y)`` at height ``z`` of a :func:`splayed_leg` from ``bottom_xy`` at
    ``z0`` to ``top_xy`` at ``z1`` (its horizontal sections are circles of its radius)."""
    f = (z - z0) / (z1 - z0)
    return np.asarray(bottom_xy, float) + f * (np.asarray(top_xy, float) - np.asarray(bottom_xy, float))


def rung(leg_a, leg_b, z, radius, thickness, sections=12):
    """A round horizontal rung at height ``z`` between two :func:`splayed_leg` legs.

    Parameters
    ----------
    leg_a, leg_b : tuple
        ``(top_xy, bottom_xy, z0, z1)`` of each leg.
    z : float
        Height of the rung's axis.
    radius : float
        Radius of the legs.
    thickness : float
        Diameter of the rung.

    Each end enters its leg by :data:`SINK` where the leaning leg comes closest
    (at the rung's top or bottom edge), so the rung touches without piercing.
    """
    ca, cb = (splayed_axis(t, b, z0, z1, z) for t, b, z0, z1 in (leg_a, leg_b))
    u = (cb - ca) / np.linalg.norm(cb - ca)
    ends = []
    for (t, b, z0, z1), c, sign in ((leg_a, ca, 1.0), (leg_b, cb, -1.0)):
        shift = max(abs(float((splayed_axis(t, b, z0, z1, z + dz) - c) @ u))
                    for dz in (-thickness / 2, thickness / 2))
        xy = c + sign * u * (radius - SINK + shift)
        ends.append((xy[0], xy[1], z))
    return cylinder(ends[0], ends[1], thickness / 2, sections)
