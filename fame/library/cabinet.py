"""Procedural cabinets, wardrobes, sideboards and storage boxes.

Structural variants, stored in ``meta["variant"]``:

- ``form``: ``cabinet`` (a standard cabinet or chest of drawers) | ``tall`` (a
  tall, narrow cabinet) | ``wardrobe`` | ``sideboard`` (low and wide, 2-3
  columns) | ``cube`` (a small storage cube or bedside cabinet) | ``chest`` (a
  storage box with a lid) | ``kitchen_base`` (a deep kitchen base unit) |
  ``kitchen_wall`` (a shallow kitchen wall unit, standing on its bottom);
- ``front`` (what fills the case's columns):

  - ``doors``: one or two doors in front of a compartment with inner shelf boards;
  - ``drawers``: a chest of drawers, 1-6 per column;
  - ``doors_drawers``: a row of drawers over a door compartment;
  - ``drawers_doors``: doors over a row of drawers (wardrobes, hutches);
  - ``open_top``: an open compartment with shelf boards over a door compartment
    (a bookcase with doors on its lower part);
  - ``mixed`` (sideboard): drawers in one column, doors in the others;
  - ``lid`` (chest): four walls round a bottom, a lid on top;

- ``columns`` (all but the chest): 1 | 2 | 3 (side by side, with dividers
  between; 3 only in sideboards, whose drawers fill two); a front that would
  need more than :data:`MAX_PARTS` parts gets fewer columns, then a plinth
  instead of legs;
- ``base``: ``kick`` | ``plinth`` | ``legs`` | ``floor`` (the case standing
  directly on the floor; see :data:`fame.library.storage_parts.BASES`);
  ``legs``: ``square`` | ``round`` | ``splayed``;
- ``top`` (all but the chest): ``inset`` (between the sides) | ``over`` (on the
  sides, overhanging);
- ``handles``: ``bar`` | ``knob`` | ``none`` (flush, handle-less doors and
  drawers; a chest's handles are on its side walls).

Sizes (metres; :data:`HEIGHT`, :data:`WIDTH` and :data:`DEPTH` hold the ranges
of every form) follow the common standard furniture sizes quoted below:

- ``cabinet``: 0.6-1.5 m high, 0.4-1.4 m wide, 0.35-0.6 m deep (chests of
  drawers are 0.76-1.52 m high and 0.41-0.51 m deep, double dressers about
  1.37 m wide: thesize.net "dressers", engineerfix.com "how deep is a
  standard dresser");
- ``tall``: 1.4-2.0 m high, 0.3-0.6 m wide (one hinged door is 0.4-0.7 m wide:
  almara.com.au "understanding wardrobe dimensions"), 0.3-0.45 m deep;
- ``wardrobe``: 1.8-2.2 m high, 0.6-1.6 m wide, 0.5-0.65 m deep (wardrobes are
  1.8-2.4 m high and about 0.6 m deep, 0.45 m when shallow; single-door ones
  0.76-1.02 m wide, double-door ones 1.22-1.52 m: idealista.com "how big is a
  wardrobe", thesize.net "wardrobes");
- ``sideboard``: 0.7-0.9 m high, 1.2-2.0 m wide, 0.4-0.5 m deep (sideboards are
  0.66-0.91 m high, 0.3-0.6 m deep and 0.9-2.1 m wide: furnituretutor.com
  "how to buy a sideboard", engineerfix.com "floor sideboard",
  homeappropriate.com "how long and deep should a sideboard be");
- ``cube``: 0.3-0.6 m high, wide and 0.3-0.45 m deep (storage cubes of 11 and
  13 inches, bedside cabinets);
- ``chest``: 0.3-0.55 m high, 0.5-1.1 m wide, 0.3-0.5 m deep (toy boxes and
  chests are 0.6-1.2 m wide, 0.3-0.48 m high, 0.3-0.46 m deep:
  thesize.net "toy boxes");
- ``kitchen_base``: 0.7-0.9 m high, 0.3-0.9 m wide (0.8-1.2 m with two
  columns), 0.5-0.62 m deep, so often deeper than wide (base units are
  34.5 in, 0.88 m, high without the worktop and 24 in, 0.61 m, deep, in widths
  of 9-48 in, 0.23-1.22 m: thespruce.com "standard kitchen cabinet
  dimensions", homedepot.com "kitchen cabinet sizes");
- ``kitchen_wall``: 0.3-0.9 m high, 0.3-0.9 m wide (0.6-1.0 m with two
  columns), 0.28-0.37 m deep (wall units are 12 in, 0.3 m, deep and 12-42 in,
  0.3-1.07 m, high: the same sources).

Labels: top (a chest's lid) ``placement``; drawers, the bottom and shelf boards
behind doors, the boards of open compartments (bays inside the case) and a
chest's bottom ``storage``; handles ``grasping``; side panels on the floor,
kick board, plinth and legs ``support``; doors, back panel, dividers and the
boards under drawers ``None``.
"""

from __future__ import annotations

import numpy as np

from .furniture_parts import PartList, handle, mirror_x, rotate_z
from .primitives import box
from .storage_parts import (
    HANDLE_STYLES,
    LEG_STYLES,
    Case,
    add_base,
    add_shell,
    add_zone,
    base_height,
    split_columns,
)

FORMS = ("cabinet", "tall", "wardrobe", "sideboard", "cube", "chest", "kitchen_base",
         "kitchen_wall")
FORM_P = (0.2, 0.12, 0.12, 0.16, 0.08, 0.12, 0.12, 0.08)

#: The fronts every form may carry.
FRONTS = {"cabinet": ("doors", "drawers", "doors_drawers", "drawers_doors", "open_top"),
          "tall": ("doors", "drawers", "drawers_doors", "open_top"),
          "wardrobe": ("doors", "drawers_doors"),
          "sideboard": ("doors", "drawers", "doors_drawers", "mixed", "open_top"),
          "cube": ("doors", "drawers"),
          "chest": ("lid",),
          "kitchen_base": ("doors", "drawers", "doors_drawers"),
          "kitchen_wall": ("doors",)}

#: Column counts of every form.
COLUMNS = {"cabinet": (1, 2), "tall": (1,), "wardrobe": (1, 2), "sideboard": (2, 3),
           "cube": (1,), "chest": (1,), "kitchen_base": (1, 2), "kitchen_wall": (1, 2)}

#: What every form stands on.
BASES = {"cabinet": ("kick", "plinth", "legs", "floor"), "tall": ("kick", "plinth", "floor"),
         "wardrobe": ("kick", "plinth", "floor"), "sideboard": ("kick", "plinth", "legs", "floor"),
         "cube": ("floor", "legs", "plinth"), "chest": ("floor", "plinth", "legs"),
         "kitchen_base": ("kick", "legs", "floor"), "kitchen_wall": ("floor",)}

#: How often each of :data:`fame.library.storage_parts.HANDLE_STYLES` is drawn.
HANDLE_P = (0.35, 0.25, 0.4)

#: Height range (metres) of every form, from the floor to the top (sources: module docstring).
HEIGHT = {"cabinet": (0.6, 1.5), "tall": (1.4, 2.0), "wardrobe": (1.8, 2.2),
          "sideboard": (0.7, 0.9), "cube": (0.3, 0.6), "chest": (0.3, 0.55),
          "kitchen_base": (0.7, 0.9), "kitchen_wall": (0.3, 0.9)}

#: Width range (metres) of every form and column count.
WIDTH = {("cabinet", 1): (0.4, 0.9), ("cabinet", 2): (0.8, 1.4), ("tall", 1): (0.3, 0.6),
         ("wardrobe", 1): (0.6, 1.2), ("wardrobe", 2): (1.0, 1.6),
         ("sideboard", 2): (1.2, 1.6), ("sideboard", 3): (1.5, 2.0), ("cube", 1): (0.3, 0.6),
         ("chest", 1): (0.5, 1.1), ("kitchen_base", 1): (0.3, 0.9),
         ("kitchen_base", 2): (0.8, 1.2), ("kitchen_wall", 1): (0.3, 0.9),
         ("kitchen_wall", 2): (0.6, 1.0)}

#: Depth range (metres) of every form.
DEPTH = {"cabinet": (0.35, 0.6), "tall": (0.3, 0.45), "wardrobe": (0.5, 0.65),
         "sideboard": (0.4, 0.5), "cube": (0.3, 0.45), "chest": (0.3, 0.5),
         "kitchen_base": (0.5, 0.62), "kitchen_wall": (0.28, 0.37)}

#: Leg height range (metres) under every form.
LEGS = {"cabinet": (0.08, 0.22), "sideboard": (0.1, 0.25), "cube": (0.05, 0.12),
        "chest": (0.04, 0.1), "kitchen_base": (0.1, 0.15)}

#: Most parts of a cabinet: the fronts give up inner shelves, then drawers, to stay below.
MAX_PARTS = 20


def _variant(rng):
    """Draw the structural choices."""
    form = str(rng.choice(FORMS, p=FORM_P))
    v = {"form": form, "front": str(rng.choice(FRONTS[form])),
         "columns": int(rng.choice(COLUMNS[form])), "base": str(rng.choice(BASES[form])),
         "top": str(rng.choice(("inset", "over"))),
         "handles": str(rng.choice(HANDLE_STYLES, p=HANDLE_P))}
    if v["base"] == "legs":
        v["legs"] = str(rng.choice(LEG_STYLES))
    if form == "sideboard" and v["front"] == "drawers":
        v["columns"] = 2  # three columns of drawers would hold one drawer each
    if form == "chest":
        del v["columns"], v["top"]
        return v
    return _fit(v)


def _least_parts(v):
    """The fewest parts a case of this variant can have (one door or drawer per zone)."""
    h = int(v["handles"] != "none")
    each = {"doors": 2 + h, "drawers": 2 + h, "mixed": 2 + h, "open_top": 3 + h,
            "doors_drawers": 4 + 2 * h, "drawers_doors": 4 + 2 * h}[v["front"]]
    cols = v["columns"]
    return {"legs": 4, "floor": 0}.get(v["base"], 1) + 4 + cols - 1 + cols * each


def _fit(v):
    """Fewer columns, then a plinth instead of legs, until a case fits :data:`MAX_PARTS`."""
    while _least_parts(v) > MAX_PARTS and v["columns"] > min(COLUMNS[v["form"]]):
        v["columns"] -= 1
    if _least_parts(v) > MAX_PARTS and v["base"] == "legs":
        v["base"] = "plinth"
        del v["legs"]
    return v


def _case(rng, v):
    """Draw the case's size for its form."""
    form, cols = v["form"], v["columns"]
    height = rng.uniform(*HEIGHT[form])
    if form == "cube":
        width = float(np.clip(height * rng.uniform(0.8, 1.25), *WIDTH["cube", 1]))
    else:
        width = rng.uniform(*WIDTH[form, cols])
    z0 = base_height(rng, v["base"], LEGS.get(form, (0.08, 0.22)))
    return Case(W=width, D=rng.uniform(*DEPTH[form]), z0=z0, H=height - z0,
                t=rng.uniform(0.016, 0.025), back=rng.uniform(0.01, 0.014))


def _kinds(rng, v):
    """The front of every column; ``mixed`` puts drawers in one column, doors in the others."""
    cols = v["columns"]
    if v["front"] != "mixed":
        return [v["front"]] * cols
    if cols == 2:
        return ["drawers", "doors"] if rng.random() < 0.5 else ["doors", "drawers"]
    return ["doors", "drawers", "doors"]


def _split(rng, v, case):
    """Where the two zones of a two-zone front meet (the same in every column).

    Returns
    -------
    split : float or None
        Bottom of the board between the zones.
    rows : int
        Drawers in the drawer row of ``doors_drawers`` and ``drawers_doors``.
    """
    c = case
    rows = 1 if v["columns"] > 1 or v["form"] == "cube" else int(rng.integers(1, 3))
    if v["front"] == "doors_drawers":
        return c.z_top - rows * rng.uniform(0.12, 0.2) - c.t, rows
    if v["front"] == "drawers_doors":
        return c.z0 + c.t + rows * rng.uniform(0.15, 0.25), rows
    if v["front"] == "open_top":
        frac = rng.uniform(0.55, 0.7) if v["form"] == "sideboard" else rng.uniform(0.35, 0.6)
        return c.z0 + frac * (c.z_top - c.z0), rows
    return None, rows


def _doors_for(column):
    """One door in front of a column narrower than 0.6 m, else a pair."""
    return 1 if column[1] - column[0] < 0.6 else 2


def _fill(parts, rng, v, case, column, kind, room, split, rows):
    """Fill one column from the case bottom to its top, with at most ``room`` parts."""
    c = case
    h = int(v["handles"] != "none")
    doors = _doors_for(column)
    style = v["handles"]
    if kind == "drawers":
        inner = c.z_top - c.z0 - c.t
        least = 1 if v["form"] == "cube" else 2
        count = int(np.clip(round(inner / rng.uniform(0.15, 0.3)), least, 6))
        count = max(1, min(count, (room - 1) // (1 + h)))
        add_zone(parts, c, column, c.z0, c.z_top, "drawers", "bottom", drawers=count, style=style)
        return
    if kind == "doors":
        wanted = int(np.clip(round((c.z_top - c.z0) / rng.uniform(0.3, 0.45)) - 1, 0, 4))
        doors = min(doors, max(1, (room - 1) // (1 + h)))
        shelves = max(0, min(wanted, room - 1 - doors * (1 + h)))
        add_zone(parts, c, column, c.z0, c.z_top, "doors", "bottom", shelves=shelves,
                 doors=doors, style=style)
        return
    _fill_two_zones(parts, rng, v, case, column, kind, room, split, rows)


def _fill_two_zones(parts, rng, v, case, column, kind, room, split, rows):
    """A column of two zones meeting at ``split``: drawers, doors or an open bay over another."""
    c = case
    h = int(v["handles"] != "none")
    style = v["handles"]
    doors = _doors_for(column)
    if kind == "doors_drawers":
        doors = min(doors, max(1, (room - 2 - rows * (1 + h)) // (1 + h)))
        shelves = int(split - c.z0 > 0.45 and room - 2 - (rows + doors) * (1 + h) > 0)
        add_zone(parts, c, column, c.z0, split, "doors", "bottom", shelves=shelves, doors=doors,
                 style=style)
        add_zone(parts, c, column, split, c.z_top, "drawers", "shelf_board", drawers=rows,
                 style=style)
        return
    if kind == "drawers_doors":
        doors = min(doors, max(1, (room - 2 - rows * (1 + h)) // (1 + h)))
        wanted = int(np.clip(round((c.z_top - split) / rng.uniform(0.35, 0.5)) - 1, 0, 3))
        shelves = max(0, min(wanted, room - 2 - (rows + doors) * (1 + h)))
        add_zone(parts, c, column, c.z0, split, "drawers", "bottom", drawers=rows, style=style)
        add_zone(parts, c, column, split, c.z_top, "doors", "shelf_board", shelves=shelves,
                 doors=doors, style=style)
        return
    # open_top: an open bay over a door compartment
    doors = min(doors, max(1, (room - 2) // (1 + h)))
    wanted = int(np.clip(round((c.z_top - split) / rng.uniform(0.25, 0.4)) - 1, 0, 4))
    shelves = max(0, min(wanted, room - 2 - doors * (1 + h)))
    inner = int(split - c.z0 > 0.5 and room - 2 - doors * (1 + h) - shelves > 0)
    add_zone(parts, c, column, c.z0, split, "doors", "bottom", shelves=inner, doors=doors,
             style=style)
    add_zone(parts, c, column, split, c.z_top, "open", "shelf_board", shelves=shelves,
             open_label="storage")


def _cabinet(parts, rng, v):
    """A board case with its base, shell, dividers and fronts."""
    case = _case(rng, v)
    side_z0 = add_base(parts, rng, case, v["base"], v.get("legs", "square"))
    add_shell(parts, case, side_z0, None if v["top"] == "inset" else rng.uniform(0.005, 0.02))
    columns, dividers = split_columns(case, np.ones(v["columns"]))
    parts.add_group("divider", None, dividers, None)
    split, rows = _split(rng, v, case)
    room = (MAX_PARTS - len(parts.parts)) // len(columns)
    for column, kind in zip(columns, _kinds(rng, v)):
        _fill(parts, rng, v, case, column, kind, room, split, rows)


def _chest(parts, rng, v):
    """A storage box: four walls round a bottom board, a lid on them, handles on the sides."""
    H, W, D = (rng.uniform(*HEIGHT["chest"]), rng.uniform(*WIDTH["chest", 1]),
               rng.uniform(*DEPTH["chest"]))
    z0 = {"floor": 0.0, "plinth": rng.uniform(0.03, 0.08),
          "legs": rng.uniform(*LEGS["chest"])}[v["base"]]
    t, lid = rng.uniform(0.012, 0.022), rng.uniform(0.015, 0.03)
    case = Case(W=W, D=D, z0=z0, H=H - z0, t=t)
    add_base(parts, rng, case, v["base"], v.get("legs", "square"))
    zl = H - lid
    x, y = W / 2, D / 2
    label = "support" if z0 == 0 else None
    sides = [box((-x, -y, z0), (-x + t, y, zl)), box((x - t, -y, z0), (x, y, zl))]
    ends = [box((-x + t, -y, z0), (x - t, -y + t, zl)), box((-x + t, y - t, z0), (x - t, y, zl))]
    parts.add_group("side_panel", label, sides, "side_panels")
    parts.add_group("side_panel", label, ends, "end_panels")
    parts.add("bottom", "storage", box((-x + t, -y + t, z0), (x - t, y - t, z0 + t)))
    over = rng.uniform(0.0, 0.015)
    parts.add("top", "placement", box((-x - over, -y - over, zl), (x + over, y + over, H)))
    if v["handles"] != "none":
        zc = zl - rng.uniform(0.05, 0.09)
        grip = rotate_z(handle((0.0, -x, zc), min(0.16, 0.5 * D), v["handles"], "x"), -np.pi / 2)
        parts.add_group("handle", "grasping", [grip, mirror_x(grip)], "handles")


def generate(rng, shape_id):
    """Draw one cabinet (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng)
    parts = PartList("cabinet")
    (_chest if v["form"] == "chest" else _cabinet)(parts, rng, v)
    return parts.build(shape_id, v)
