"""Procedural tv benches: low, wide cases of 2-4 columns.

Structural variants, stored in ``meta["variant"]``:

- ``layout``: ``open`` (open shelves) | ``drawers`` (drawers with handles) |
  ``doors`` (doors with handles in front of compartments) | ``mixed`` (columns
  of different kinds); ``cells`` lists the kind of every column, left to right;
- ``base``: ``legs`` | ``plinth`` | ``kick`` (see
  :data:`fame.library.storage_parts.BASES`); ``legs``: ``square`` | ``round`` |
  ``splayed``;
- ``top``: ``inset`` (between the sides) | ``over`` (on the sides, overhanging);
- ``handles``: ``bar`` | ``knob``.

Labels: top, bottom and shelf boards of open columns ``placement``; drawers and
the boards behind doors ``storage``; handles ``grasping``; legs, plinth, kick
board and side panels on the floor ``support``; doors, back panel, dividers and
the boards under drawers ``None``.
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

LAYOUTS = ("open", "drawers", "doors", "mixed")
CELLS = ("open", "drawers", "doors")
BASES = ("legs", "plinth", "kick")


def _variant(rng):
    """Draw the structural choices."""
    layout = str(rng.choice(LAYOUTS))
    count = int(rng.integers(2, 5))
    if layout == "mixed":
        outer, inner = rng.choice(CELLS, size=2, replace=False)
        cells = [str(outer)] + [str(inner)] * (count - 2) + [str(outer)]
        if count == 2:
            cells = [str(outer), str(inner)]
    else:
        cells = [layout] * count
    v = {"layout": layout, "cells": cells, "base": str(rng.choice(BASES)),
         "top": str(rng.choice(("inset", "over"))), "handles": str(rng.choice(("bar", "knob")))}
    if v["base"] == "legs":
        v["legs"] = str(rng.choice(LEG_STYLES))
    return v


def _fill(parts, rng, v, case, column, kind):
    """Fill one column with open shelves, drawers or a door compartment."""
    c = case
    inner = c.z_top - c.z0 - c.t
    width = column[1] - column[0]
    if kind == "drawers":
        add_zone(parts, c, column, c.z0, c.z_top, "drawers", "bottom",
                 drawers=int(rng.integers(1, 3)) if inner > 0.24 else 1, style=v["handles"])
        return
    shelves = int(inner > 0.28 and rng.random() < 0.6)
    add_zone(parts, c, column, c.z0, c.z_top, kind, "bottom", shelves=shelves,
             doors=2 if width > 0.6 else 1, style=v["handles"])


def generate(rng, shape_id):
    """Draw one tv bench (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng)
    height = rng.uniform(0.35, 0.6)
    z0 = base_height(rng, v["base"])
    if v["base"] == "legs":
        z0 = min(z0, 0.4 * height)
    case = Case(W=rng.uniform(1.0, 1.8), D=rng.uniform(0.35, 0.48), z0=z0, H=height - z0,
                t=rng.uniform(0.016, 0.025), back=rng.uniform(0.01, 0.014))
    parts = PartList("tv_bench")
    side_z0 = add_base(parts, rng, case, v["base"], v.get("legs", "square"))
    add_shell(parts, case, side_z0, None if v["top"] == "inset" else rng.uniform(0.005, 0.03))
    widths = np.where(np.array(v["cells"]) == "open", 1.0, rng.uniform(0.8, 1.2))
    columns, dividers = split_columns(case, widths)
    parts.add_group("divider", None, dividers, None)
    for column, kind in zip(columns, v["cells"]):
        _fill(parts, rng, v, case, column, kind)
    return parts.build(shape_id, v)
