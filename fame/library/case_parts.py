"""The board-built case of shelves, cabinets and tv benches.

The :class:`Case` (outer size, board thickness, back and door thickness),
its shell of side panels, top and back (:func:`case_shell`,
:func:`add_shell`), what it stands on (:data:`BASES`, :func:`base_height`,
:func:`add_base`, legs of :data:`LEG_STYLES`), its columns split by dividers
(:func:`split_columns`, :func:`even_heights`), grids of square compartments
(:func:`add_grid`) and frames of corner posts (:func:`corner_posts`). Every
helper returns closed trimesh meshes in metres, +Z up, with the front towards
-Y; pieces that join touch face to face.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .furniture_parts import four_legs, splayed_leg
from .primitives import box


@dataclass
class Case:
    """The board box of a shelf, cabinet or tv bench.

    Attributes
    ----------
    W, D : float
        Outer width (x) and depth (y).
    z0 : float
        Underside of the case's bottom boards.
    H : float
        Height from ``z0`` to the top of the top board.
    t : float
        Board thickness.
    back : float
        Back panel thickness, 0 for an open back.
    door : float
        Door thickness.
    """

    W: float
    D: float
    z0: float
    H: float
    t: float
    back: float = 0.0
    door: float = 0.018

    @property
    def y_front(self):
        """Front plane of the case."""
        return -self.D / 2

    @property
    def y_back(self):
        """Front face of the back panel (the back plane when there is none)."""
        return self.D / 2 - self.back

    @property
    def z_top(self):
        """Underside of the top board."""
        return self.z0 + self.H - self.t

    @property
    def x_in(self):
        """Half the inner width between the side panels."""
        return self.W / 2 - self.t


def case_shell(case, side_z0, top_over):
    """Side panels, top and back panel of a case.

    Parameters
    ----------
    case : Case
    side_z0 : float
        Height where the side panels start (0 when they stand on the floor).
    top_over : float or None
        ``None``: the top lies between the sides; otherwise the top lies on the
        sides and overhangs them by this much at the sides and the front.

    Returns
    -------
    sides : list of trimesh.Trimesh
        Left and right.
    top : trimesh.Trimesh
    back : trimesh.Trimesh or None
    """
    c = case
    x = c.W / 2
    side_top = c.z0 + c.H if top_over is None else c.z_top
    sides = [box((-x, c.y_front, side_z0), (-c.x_in, c.D / 2, side_top)),
             box((c.x_in, c.y_front, side_z0), (x, c.D / 2, side_top))]
    if top_over is None:
        top = box((-c.x_in, c.y_front, c.z_top), (c.x_in, c.D / 2, c.z0 + c.H))
    else:
        top = box((-x - top_over, c.y_front - top_over, c.z_top),
                  (x + top_over, c.D / 2, c.z0 + c.H))
    back = None
    if c.back > 0:
        back = box((-c.x_in, c.y_back, c.z0), (c.x_in, c.D / 2, c.z_top))
    return sides, top, back


def add_shell(parts, case, side_z0, top_over):
    """Add a case's side panels, top (``placement``) and back panel (``None``).

    The side panels are ``support`` when they stand on the floor (``side_z0 == 0``).
    See :func:`case_shell` for the parameters.
    """
    sides, top, back = case_shell(case, side_z0, top_over)
    parts.add_group("side_panel", "support" if side_z0 == 0 else None, sides, "side_panels")
    parts.add("top", "placement", top)
    if back is not None:
        parts.add("back_panel", None, back)


#: What a case stands on: ``kick`` (side panels on the floor and a kick board
#: under the raised bottom), ``plinth`` (a recessed block), ``legs`` (four
#: legs), ``floor`` (the bottom boards on the floor).
BASES = ("kick", "plinth", "legs", "floor")

#: Leg styles under a case.
LEG_STYLES = ("square", "round", "splayed")


def base_height(rng, base, legs=(0.08, 0.22)):
    """Draw the height of a case's underside above the floor for ``base``.

    Parameters
    ----------
    rng : numpy.random.Generator
    base : str
        One of :data:`BASES`.
    legs : (float, float)
        Range of the leg height (metres) for ``base == "legs"``.
    """
    return {"kick": rng.uniform(0.05, 0.1), "plinth": rng.uniform(0.05, 0.1),
            "legs": rng.uniform(*legs), "floor": 0.0}[base]


def add_base(parts, rng, case, base, leg_style="square"):
    """Add what a case stands on (all ``support``); return where its side panels start.

    Parameters
    ----------
    parts : fame.library.furniture_parts.PartList
    rng : numpy.random.Generator
    case : Case
        Its ``z0`` is the base's height (see :func:`base_height`).
    base : str
        One of :data:`BASES`.
    leg_style : str
        One of :data:`LEG_STYLES`, for ``base == "legs"``.
    """
    c = case
    if base == "kick":
        y = c.y_front + rng.uniform(0.0, 0.03)
        parts.add("base", "support", box((-c.x_in, y, 0.0), (c.x_in, y + c.t, c.z0)))
    elif base == "plinth":
        r = rng.uniform(0.02, 0.05)
        parts.add("base", "support", box((-c.W / 2 + r, c.y_front + r, 0.0),
                                         (c.W / 2 - r, c.D / 2 - r, c.z0)))
    elif base == "legs":
        parts.add_group("leg", "support", _legs(rng, c, leg_style), "legs")
    return 0.0 if base in ("kick", "floor") else c.z0


def _legs(rng, case, style):
    """Four legs under the corners of a case, from the floor to its underside."""
    c = case
    if style == "splayed":
        r = rng.uniform(0.014, 0.02)
        inset = rng.uniform(0.05, 0.1)
        ax, ay = c.W / 2 - inset, c.D / 2 - inset
        out = min(0.4 * inset, 0.25 * c.z0)
        return [splayed_leg((sx * ax, sy * ay), (sx * (ax + out), sy * (ay + out)),
                            0.0, c.z0, r) for sy in (-1, 1) for sx in (-1, 1)]
    thick = rng.uniform(0.03, 0.05)
    inset = rng.uniform(0.0, 0.04)
    return four_legs(c.W / 2 - inset - thick / 2, c.D / 2 - inset - thick / 2, 0.0, c.z0,
                     thick, style == "round")


def split_columns(case, widths):
    """Divide the case's inner width into columns by vertical dividers.

    Parameters
    ----------
    case : Case
    widths : (k,) float
        Relative widths of the columns.

    Returns
    -------
    columns : list of (float, float)
        Left and right x of every column.
    dividers : list of trimesh.Trimesh
        Boards between neighbouring columns, from the case bottom to the top.
    """
    c = case
    w = np.asarray(widths, float)
    free = 2 * c.x_in - (len(w) - 1) * c.t
    edges = -c.x_in + np.concatenate([[0.0], np.cumsum(w / w.sum() * free)])
    columns, dividers = [], []
    for i in range(len(w)):
        xa = edges[i] + i * c.t
        columns.append((xa, xa + (edges[i + 1] - edges[i])))
    for xa, xb in columns[:-1]:
        dividers.append(box((xb, c.y_front, c.z0), (xb + c.t, c.y_back, c.z_top)))
    return columns, dividers


def even_heights(lo, hi, count, t):
    """Bottoms of ``count`` boards of thickness ``t`` spaced evenly between ``lo`` and ``hi``."""
    step = (hi - lo - count * t) / (count + 1)
    return [lo + step * (i + 1) + t * i for i in range(count)]


def add_grid(parts, case, cols, rows, label="placement"):
    """Fill a case with ``cols`` x ``rows`` equal compartments (a cube grid).

    A bottom board and ``rows - 1`` shelf boards span the inner width; the
    short vertical boards between the compartments of one row are one
    ``divider`` part (``None``), so a grid costs ``2 * rows`` parts.

    Parameters
    ----------
    parts : fame.library.furniture_parts.PartList
    case : Case
    cols, rows : int
        Compartments across and up.
    label : str or None
        Label of the bottom and shelf boards.

    Returns
    -------
    list of float
        Heights of the compartments' floors (tops of the boards), bottom first.
    """
    c = case
    parts.add("bottom", label, box((-c.x_in, c.y_front, c.z0), (c.x_in, c.y_back, c.z0 + c.t)))
    lows = even_heights(c.z0 + c.t, c.z_top, rows - 1, c.t)
    parts.add_group("shelf_board", label, [box((-c.x_in, c.y_front, z), (c.x_in, c.y_back, z + c.t))
                                           for z in lows], None)
    floors = [c.z0 + c.t] + [z + c.t for z in lows]
    ceilings = lows + [c.z_top]
    columns, _ = split_columns(c, np.ones(cols))
    if cols > 1:
        for z0, z1 in zip(floors, ceilings):
            pieces = [box((xb, c.y_front, z0), (xb + c.t, c.y_back, z1)) for _, xb in columns[:-1]]
            parts.add("divider", None, pieces)
    return floors


def corner_posts(width, depth, height, side):
    """Four square posts standing on the floor at the corners of a ``width`` x ``depth`` plan.

    Boards spanning ``|x| <= width / 2 - side`` and the full depth touch the
    posts' inner faces.

    Returns
    -------
    list of trimesh.Trimesh
        Front-left, front-right, back-left, back-right.
    """
    x, y = width / 2, depth / 2
    return [box((min(sx * x, sx * (x - side)), min(sy * y, sy * (y - side)), 0.0),
                (max(sx * x, sx * (x - side)), max(sy * y, sy * (y - side)), height))
            for sy in (-1, 1) for sx in (-1, 1)]
