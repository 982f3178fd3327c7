"""Room for the person a shape serves: the space above its seats and beds, at human size.

A person sits on a ``sitting`` part and lies on a ``lying`` one, and needs room
above it whatever else the shape holds (seed 4.2.3, figure 4.5: a seat under
a board, in a shelf's compartment, a mattress under a shelf serve no one).
The *room* of such a part is the box over the middle of its footprint
(:data:`INSET` of each side left out, where arms and rails stand), from its top
up to the largest of half its larger side, :data:`HEIGHT_SHARE` of the shape's
height and :data:`REACH` metres (a seated person's head above the seat). A
column of the room is *covered* when another part of the shape crosses it,
however thin (backs and canopies, made to be over a seat, do not count:
:data:`OPEN_LABELS`, :data:`OPEN_NAMES`); the room is blocked when more than
:data:`FILL` of its columns are covered (:func:`rooms`). A cart and a basket also need the room above
their ``storage`` parts (:data:`LOADS`): a cart inside a shelf or under a
board holds nothing. A person also reaches the seat: a ``sitting`` part whose
top is more than :data:`SEAT_HIGH` metres above the floor, or less than :data:`SEAT_LOW`
(a seat on the floor), has no room either. And
a back serves the sitter only where it rises over a seat beside it
(:func:`backs`: at least :data:`BACK_RISE` metres over the seat's top, within
:data:`BACK_GAP` metres of its box): a chair's back stood in a shelf's compartment
under a stool's seat leans no one. On the library (``fame.library``, seed 1, ten
shapes of each kind) no room is blocked and every back serves a seat.

Sizes are in metres where a shape's units are known (:func:`metres_per_unit`):
library shapes are made in metres; an import records the metres of its
stored unit where its manifest gives ``units``, else the room takes the size
of its first category from ``data/category_sizes.yaml`` (and says so).
"""

from __future__ import annotations


import numpy as np

from ..geometry.units import metres_per_unit

#: Labels of the surfaces a person sits or lies on: every category needs their room.
SURFACES = ("sitting", "lying")
#: Labels whose room only some categories need: a cart's or a basket's load goes in
#: from above (a shelf's boards, covered by the next, need none).
LOADS = {"storage": ("cart", "basket")}
#: Share of each side of a surface's footprint left out of its room.
INSET = 0.2
#: The room reaches at least this share of the shape's height above the surface ...
HEIGHT_SHARE = 0.3
#: ... and at least this many metres.
REACH = 0.6
#: Largest share of a room's columns that other parts may cover.
FILL = 0.25
#: Parts that belong over a seat and never block its room: backs recline over it
#: (label ``leaning``), handles arch over baskets (``grasping``), a stroller's canopy
#: shades its seat (part name ``canopy``).
OPEN_LABELS, OPEN_NAMES = ("leaning", "grasping"), ("canopy",)
#: A load's part whose footprint's shorter side is under this share of its longer one
#: is a wall or a rim, not a floor a load lies on.
WALL = 0.25
#: The highest seat top a person climbs onto, metres above the floor (the library's
#: seats reach 0.26 to 0.79 m, bar stools about 0.85; the rest leaves room for an
#: import's estimated size, :func:`fame.geometry.units.size_of`).
SEAT_HIGH = 1.1
#: The lowest seat top a person sits on, metres above the floor: a seat lying on the
#: floor, its legs gone, seats no one (the library's seats are 0.26 m or more).
SEAT_LOW = 0.2
#: A back (``leaning``) serves a seat when its top is at least this many metres over the
#: seat's top (the library's backs rise 0.08 m or more) ...
BACK_RISE = 0.05
#: ... and its box lies within this many metres of the seat's box, across (the
#: library's are within 0.08 m).
BACK_GAP = 0.15
#: Voxels along the longest side of a shape's box (the room's columns).
VOXELS = 64
def room_columns(part_box, shape_height: float, pitch: float, metres: float):
    """The cells of a surface's room: ``(nx * ny * nz, 3)`` points and the grid's shape, or
    ``None`` where its footprint is too small for a column."""
    lo, hi = part_box
    side = hi[:2] - lo[:2]
    top = hi[2] + max(0.5 * float(side.max()), HEIGHT_SHARE * shape_height, REACH / metres)
    axes = [np.arange(a + pitch / 2, b, pitch) for a, b in
            zip(lo[:2] + INSET * side, hi[:2] - INSET * side)]
    axes.append(np.arange(hi[2] + pitch / 8, top, pitch / 4))  # thin boards are met
    if any(len(a) == 0 for a in axes):
        return None
    cells = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    return cells, tuple(len(a) for a in axes)


def _floor_like(bounds) -> bool:
    """Whether a part's footprint is a floor (its shorter side at least
    :data:`WALL` of its longer), not a wall or a rim."""
    side = np.sort(bounds[1][:2] - bounds[0][:2])
    return bool(side[0] >= WALL * side[1])


def rooms(shape, solids=None, labels=SURFACES) -> list:
    """Per part with one of ``labels`` (seats and beds by default): how much of its room
    other parts cover, and which.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        With its parts' labels.
    solids : dict, optional
        Part id -> :class:`fame.geometry.solids.Solid` (made here where not given).
    labels : tuple of str
        The labels whose parts' rooms are measured (:data:`SURFACES`, or a key of
        :data:`LOADS`).

    Returns
    -------
    list of dict
        ``part``, ``label``, ``height`` (metres of its top above the floor),
        ``fill`` (the share of the room's columns covered), ``high`` (a seat out
        of reach, above :data:`SEAT_HIGH`), ``low`` (a seat on the floor, below
        :data:`SEAT_LOW`), ``blocked`` (``fill > FILL``, ``high`` or ``low``) and
        ``blocked_by`` (the parts that cover columns, most first).
    """
    from ..geometry.solids import Solid

    surfaces = [p for p in shape.parts if p.label in labels
                and (shape.face_part == p.id).any()]
    if set(labels) & set(LOADS):  # a load lies on a floor, not on the walls around it
        surfaces = [p for p in surfaces if _floor_like(shape.part_mesh(p.id).bounds)]
    if not surfaces:
        return []
    pitch = float(np.ptp(shape.vertices, axis=0).max()) / VOXELS
    height = float(np.ptp(shape.vertices[:, 2]))
    metres = metres_per_unit(shape)
    if solids is None:
        solids = {}
    out = []
    for part in surfaces:
        if part.id not in solids:
            solids[part.id] = Solid(shape.part_mesh(part.id), pitch)
        grid = room_columns((solids[part.id].lo, solids[part.id].hi), height, pitch, metres)
        if grid is None:
            continue
        cells, dims = grid
        lo, hi = cells.min(axis=0), cells.max(axis=0)
        covered, by = np.zeros(dims[:2], bool), {}
        for other in shape.parts:
            pid = other.id
            if pid == part.id or not (shape.face_part == pid).any() \
                    or other.label in OPEN_LABELS or other.name in OPEN_NAMES:
                continue
            v = shape.vertices[np.unique(shape.faces[shape.face_part == pid])]
            if np.any(v.max(axis=0) < lo) or np.any(v.min(axis=0) > hi):
                continue  # its box misses the room
            if pid not in solids:
                solids[pid] = Solid(shape.part_mesh(pid), pitch)
            mine = solids[pid].contains(cells).reshape(dims).any(axis=2)
            if mine.any():
                by[pid] = int(mine.sum())
                covered |= mine
        fill = float(covered.mean())
        up = (float(solids[part.id].hi[2]) - float(shape.vertices[:, 2].min())) * metres
        high = part.label == "sitting" and up > SEAT_HIGH
        low = part.label == "sitting" and up < SEAT_LOW
        out.append({"part": part.id, "label": part.label, "height": round(up, 3),
                    "fill": round(fill, 4), "high": high, "low": low,
                    "blocked": fill > FILL or high or low,
                    "blocked_by": [p for p, _ in sorted(by.items(), key=lambda kv: -kv[1])]})
    return out


def backs(shape) -> list:
    """Per back (``leaning`` part): the seat or bed it serves, if any.

    A back serves a ``sitting`` or ``lying`` part when its top rises at least
    :data:`BACK_RISE` metres over the part's top and the two boxes lie within
    :data:`BACK_GAP` metres of each other across (in x and y).

    Returns
    -------
    list of dict
        ``part``, ``serves`` (the nearest such seat's part id, or ``None``) and
        ``rise`` (metres its top rises over that seat's, or over the highest seat
        where it serves none; ``None`` on a shape without seats).
    """
    present = [p for p in shape.parts if (shape.face_part == p.id).any()]
    leaning = [p for p in present if p.label == "leaning"]
    if not leaning:
        return []
    metres = metres_per_unit(shape)
    seats = [(p.id, shape.part_mesh(p.id).bounds) for p in present if p.label in SURFACES]
    out = []
    for part in leaning:
        lo, hi = shape.part_mesh(part.id).bounds
        best, rise = None, None
        for sid, (slo, shi) in seats:
            up = float(hi[2] - shi[2]) * metres
            gap = np.maximum(0.0, np.maximum(slo[:2] - hi[:2], lo[:2] - shi[:2]))
            gap = float(np.linalg.norm(gap)) * metres
            if up >= BACK_RISE and gap <= BACK_GAP:
                if best is None or gap < best[0]:
                    best, rise = (gap, sid), up
            elif best is None and (rise is None or up > rise):
                rise = up
        out.append({"part": part.id, "serves": best[1] if best else None,
                    "rise": None if rise is None else round(rise, 3)})
    return out
