"""The zones that fill a case's columns: open shelves, doors and drawers.

:func:`add_zone` fills one zone of a column of a
:class:`fame.library.case_parts.Case` with a floor board and open shelves, a
compartment behind one door or a pair, or stacked drawers, with handles of
one of :data:`HANDLE_STYLES` or flush, handle-less fronts; :data:`GAP` and
:data:`PROUD` set how the fronts sit. Every helper returns closed trimesh
meshes in metres, +Z up, with the front towards -Y.
"""

from __future__ import annotations

import numpy as np

from .case_parts import even_heights
from .furniture_parts import drawer_with_handle, handle
from .primitives import box

#: Gap (metres) around doors and between drawers, so their outlines read.
GAP = 0.002

#: How far drawer fronts stand out of the case front (metres).
PROUD = 0.004

#: Handle styles of doors and drawers; ``none``: flush, handle-less fronts
#: (push to open, or a grip cut into the edge).
HANDLE_STYLES = ("bar", "knob", "none")


def add_zone(parts, case, column, zlo, zhi, kind, floor_name, shelves=0, doors=1,
             drawers=2, style="bar", open_label="placement"):
    """Fill one zone of a column: a floor board and open shelves, doors or drawers.

    The zone's floor board lies on ``zlo``; its contents reach up to ``zhi`` (the
    underside of the board above).

    Parameters
    ----------
    parts : fame.library.furniture_parts.PartList
    case : Case
    column : (float, float)
        Left and right x of the column.
    zlo, zhi : float
        Bottom of the zone's floor board and underside of the board above.
    kind : {"open", "doors", "drawers"}
        Open shelves (boards ``open_label``), a compartment behind doors (its
        boards ``storage``, the doors ``None``) or stacked drawers (``storage``;
        their floor board ``None``).
    floor_name : {"bottom", "shelf_board"}
        Name of the floor board (a drawers zone's inner floor is a ``divider``).
    shelves : int
        Shelf boards inside an open or doors zone.
    doors : {1, 2}
        Doors side by side.
    drawers : int
        Drawers stacked in a drawers zone.
    style : {"bar", "knob", "none"}
        Handle style (see :data:`HANDLE_STYLES`); handle-less drawer fronts lie
        flush with the case front.
    open_label : str or None
        Label of an open zone's boards: ``placement`` (open shelves), or
        ``storage`` for a bay in a cabinet.
    """
    c = case
    xa, xb = column
    inner = zlo + c.t
    if kind == "drawers":
        _drawers(parts, c, xa, xb, zlo, zhi, drawers, style, floor_name)
        return
    label = open_label if kind == "open" else "storage"
    y0 = c.y_front if kind == "open" else c.y_front + c.door
    parts.add(floor_name, label, box((xa, y0, zlo), (xb, c.y_back, inner)))
    recess = 0.0 if kind == "open" else 0.01
    boards = [box((xa, y0 + recess, z), (xb, c.y_back, z + c.t))
              for z in even_heights(inner, zhi, shelves, c.t)]
    if boards:
        parts.add_group("shelf_board", label, boards, None)
    if kind == "doors":
        _doors(parts, c, xa, xb, zlo, zhi, doors, style)


def _drawers(parts, case, xa, xb, zlo, zhi, count, style, floor_name):
    """A floor board and ``count`` drawers stacked on it, with handles unless ``style`` is none."""
    c = case
    inner = zlo + c.t
    name = "bottom" if floor_name == "bottom" else "divider"
    parts.add(name, None, box((xa, c.y_front, zlo), (xb, c.y_back, inner)))
    step = (zhi - inner + GAP) / count
    for i in range(count):
        z = inner + i * step
        if style == "none":
            parts.add("drawer", "storage", box((xa, c.y_front, z), (xb, c.y_back, z + step - GAP)))
            continue
        d, h = drawer_with_handle((xa, c.y_front - PROUD, z), (xb, c.y_back, z + step - GAP),
                                  style)
        parts.add("drawer", "storage", d)
        parts.add("handle", "grasping", h)


def _doors(parts, case, xa, xb, zlo, zhi, count, style):
    """One door or a pair in front of a compartment, each with a handle near its free edge.

    A lone door opens towards the middle of the case, a pair in the middle;
    ``style == "none"`` gives flush doors without handles.
    """
    c = case
    z0, z1 = zlo + GAP, zhi - GAP
    edges = np.linspace(xa + GAP, xb - GAP, count + 1)
    doors, handles = [], []
    for i in range(count):
        a = edges[i] + (GAP if i > 0 else 0.0)
        b = edges[i + 1] - (GAP if i < count - 1 else 0.0)
        doors.append(box((a, c.y_front, z0), (b, c.y_front + c.door, z1)))
        if style == "none":
            handles.append(None)
            continue
        free = b if (i == 0 and (count == 2 or a + b <= 0)) else a
        x = free - np.sign(free - (a + b) / 2) * min(0.04, 0.2 * (b - a))
        z = min((z0 + z1) / 2, max(z0 + 0.1, 1.0))
        length = min(0.16, 0.5 * (z1 - z0))
        handles.append(handle((x, c.y_front, z), length, style, "z"))
    pair = f"doors_{len(parts.parts)}" if count > 1 else None
    for door, h in zip(doors, handles):
        parts.add("door", None, door, pair)
        if h is not None:
            parts.add("handle", "grasping", h, pair and f"handles_{pair}")
