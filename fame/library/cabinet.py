"""Procedural cabinets.

Structural variants, stored in ``meta["variant"]``:

- ``front``: ``doors`` (one or two doors in front of a compartment with inner
  shelf boards) | ``drawers`` (a chest of 2-5 drawers in one or two columns) |
  ``doors_drawers`` (a row of drawers over a door compartment);
- ``columns``: 1 | 2 (side by side, with a divider between);
- ``base``: ``kick`` | ``plinth`` | ``legs`` (see
  :data:`fame.library.storage_parts.BASES`); ``legs``: ``square`` | ``round`` |
  ``splayed``;
- ``top``: ``inset`` (between the sides) | ``over`` (on the sides, overhanging);
- ``handles``: ``bar`` | ``knob``.

Labels: top ``placement``; drawers and the bottom and shelf boards behind doors
``storage``; handles ``grasping``; side panels on the floor, kick board,
plinth and legs ``support``; doors, back panel, dividers and the boards under
drawers ``None``.
"""

from __future__ import annotations

import numpy as np

from .furniture_parts import PartList
from .storage_parts import (
    LEG_STYLES,
    Case,
    add_base,
    add_shell,
    add_zone,
    base_height,
    split_columns,
)

FRONTS = ("doors", "drawers", "doors_drawers")
BASES = ("kick", "plinth", "legs")


def _variant(rng):
    """Draw the structural choices."""
    v = {"front": str(rng.choice(FRONTS)), "columns": int(rng.integers(1, 3)),
         "base": str(rng.choice(BASES)), "top": str(rng.choice(("inset", "over"))),
         "handles": str(rng.choice(("bar", "knob")))}
    if v["base"] == "legs":
        v["legs"] = str(rng.choice(LEG_STYLES))
    return v


def _case(rng, v):
    """Draw the case's size for the front it carries."""
    cols = v["columns"]
    height = {"doors": rng.uniform(0.6, 1.9), "drawers": rng.uniform(0.55, 1.3),
              "doors_drawers": rng.uniform(0.7, 1.3)}[v["front"]]
    narrow = 0.4 + 0.2 * (height > 1.3)
    width = {1: rng.uniform(narrow, 0.8), 2: rng.uniform(0.8, 1.2)}[cols]
    z0 = base_height(rng, v["base"])
    return Case(W=width, D=rng.uniform(0.35, 0.6), z0=z0, H=height - z0,
                t=rng.uniform(0.016, 0.025), back=rng.uniform(0.01, 0.014))


def _fill(parts, rng, v, case, column, doors):
    """Fill one column from the case bottom to its top."""
    c = case
    inner = c.z_top - c.z0 - c.t
    if v["front"] == "drawers":
        count = int(np.clip(round(inner / rng.uniform(0.15, 0.3)), 2, 5))
        add_zone(parts, c, column, c.z0, c.z_top, "drawers", "bottom", drawers=count,
                 style=v["handles"])
        return
    if v["front"] == "doors":
        shelves = int(np.clip(round(inner / rng.uniform(0.3, 0.45)) - 1, 1, 3))
        add_zone(parts, c, column, c.z0, c.z_top, "doors", "bottom", shelves=shelves,
                 doors=doors, style=v["handles"])
        return
    rows = 1 if v["columns"] == 2 else int(rng.integers(1, 3))
    split = c.z_top - rows * rng.uniform(0.12, 0.18) - c.t
    add_zone(parts, c, column, c.z0, split, "doors", "bottom",
             shelves=int(split - c.z0 > 0.45), doors=doors, style=v["handles"])
    add_zone(parts, c, column, split, c.z_top, "drawers", "shelf_board", drawers=rows,
             style=v["handles"])


def generate(rng, shape_id):
    """Draw one cabinet (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng)
    case = _case(rng, v)
    parts = PartList("cabinet")
    side_z0 = add_base(parts, rng, case, v["base"], v.get("legs", "square"))
    add_shell(parts, case, side_z0, None if v["top"] == "inset" else rng.uniform(0.005, 0.02))
    columns, dividers = split_columns(case, np.ones(v["columns"]))
    if dividers:
        parts.add("divider", None, dividers[0])
    doors = 1 if v["columns"] == 2 or case.W < 0.55 else 2
    for column in columns:
        _fill(parts, rng, v, case, column, doors)
    return parts.build(shape_id, v)
