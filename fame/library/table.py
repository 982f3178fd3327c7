"""Procedural tables.

Structural variants, stored in ``meta["variant"]``:

- ``base``: ``four_legs`` | ``column`` (one column on a base) | ``trestle`` (two
  side panels standing on the floor) | ``shelf`` (four legs with a lower shelf board);
- ``top``: ``rect`` | ``square`` | ``round`` (trestles are rectangular; columns
  carry round or square tops);
- ``legs``: ``square`` | ``round`` (round legs never carry an apron) | ``none``;
- ``apron``: true | false (boards under the top between the legs);
- ``stretchers``: true | false (four legs: between the legs near the floor;
  trestle: one stretcher between the panels);
- ``column_base``: ``disc`` | ``feet`` (four feet around a hub) | ``none``.

Labels: top and lower shelf board ``placement``; legs, feet, column, base disc
and side panels ``support``; aprons and stretchers ``None``.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from .furniture_parts import PartList, four_legs, leg_reach, mirror_x, rod, rotate_z, union
from .primitives import box, cylinder


def _variant(rng):
    """Draw the structural choices."""
    base = str(rng.choice(("four_legs", "column", "trestle", "shelf"), p=[0.35, 0.25, 0.2, 0.2]))
    top = {"column": ("round", "round", "square"), "trestle": ("rect",),
           "shelf": ("rect", "square")}.get(base, ("rect", "square", "round"))
    legged = base in ("four_legs", "shelf")
    legs = str(rng.choice(("square", "round"))) if legged else "none"
    apron = legged and legs == "square" and bool(rng.random() < 0.6)
    return {"base": base, "top": str(rng.choice(top)), "legs": legs, "apron": apron,
            "stretchers": base in ("four_legs", "trestle") and bool(rng.random() < 0.4),
            "column_base": str(rng.choice(("disc", "feet"))) if base == "column" else "none"}


def _dims(rng, v):
    """Draw the continuous sizes (metres); ``hx``, ``hy`` are the top's half sizes."""
    d = SimpleNamespace(H=rng.uniform(0.72, 0.76), tt=rng.uniform(0.025, 0.045),
                        leg=rng.uniform(0.04, 0.07), overhang=rng.uniform(0.02, 0.1))
    column = v["base"] == "column"
    if v["top"] == "rect":
        d.hx, d.hy = rng.uniform(0.5, 0.9), rng.uniform(0.3, 0.45)
    elif v["top"] == "square":
        d.hx = d.hy = rng.uniform(0.3, 0.4) if column else rng.uniform(0.35, 0.5)
    else:
        d.hx = d.hy = rng.uniform(0.35, 0.5) if column else rng.uniform(0.4, 0.6)
    d.zb = d.H - d.tt  # underside of the top
    return d


def _top(parts, d, v):
    if v["top"] == "round":
        mesh = cylinder((0, 0, d.zb), (0, 0, d.H), d.hx, 48)
    else:
        mesh = box((-d.hx, -d.hy, d.zb), (d.hx, d.hy, d.H))
    parts.add("top", "placement", mesh)


def _legs_xy(d, v):
    """Half spacings of the legs' axes."""
    h = d.leg / 2
    if v["top"] == "round":
        a = (d.hx - d.overhang) / np.sqrt(2) - h
        return a, a
    return d.hx - d.overhang - h, d.hy - d.overhang - h


def _aprons(parts, rng, d, a, b):
    h = d.leg / 2
    height, thick = rng.uniform(0.06, 0.12), rng.uniform(0.018, 0.025)
    out = rng.uniform(0.0, 2 * h - thick - 0.005)  # set back from the legs' outer faces
    z0 = d.zb - height
    front = box((-(a - h), -(b + h) + out, z0), (a - h, -(b + h) + out + thick, d.zb))
    back = box((-(a - h), b + h - out - thick, z0), (a - h, b + h - out, d.zb))
    side = box((a + h - out - thick, -(b - h), z0), (a + h - out, b - h, d.zb))
    parts.add_group("apron", None, [front, back], "aprons_front_back")
    parts.add_group("apron", None, [mirror_x(side), side], "aprons_side")


def _four_legs(parts, rng, d, v):
    a, b = _legs_xy(d, v)
    round_legs = v["legs"] == "round"
    parts.add_group("leg", "support", four_legs(a, b, 0.0, d.zb, d.leg, round_legs), "legs")
    if v["apron"]:
        _aprons(parts, rng, d, a, b)
    h = d.leg / 2
    if v["base"] == "shelf":
        z = rng.uniform(0.12, 0.25)
        parts.add("shelf_board", "placement",
                  box((-(a - h), -(b + h), z), (a - h, b + h, z + rng.uniform(0.018, 0.03))))
    elif v["stretchers"]:
        s = rng.uniform(0.02, 0.7 * d.leg)
        z = rng.uniform(0.1, 0.25)
        r = leg_reach(d.leg, round_legs)
        sides = [rod((sx * a, -b + r, z), (sx * a, b - r, z), s, round_legs) for sx in (-1, 1)]
        parts.add_group("stretcher", None, sides, "stretchers_side")
        if not round_legs:
            parts.add("stretcher", None, rod((-a + s / 2, 0, z), (a - s / 2, 0, z), s))


def _column(parts, rng, d, v):
    col_r = rng.uniform(0.04, 0.07)
    if v["column_base"] == "disc":
        disc_t = rng.uniform(0.025, 0.04)
        disc_r = rng.uniform(0.6, 0.8) * d.hx
        parts.add("base", "support", cylinder((0, 0, 0), (0, 0, disc_t), disc_r, 40))
        parts.add("column", "support", cylinder((0, 0, disc_t), (0, 0, d.zb), col_r, 24))
        return
    foot_h, foot_w = rng.uniform(0.04, 0.07), rng.uniform(0.04, 0.06)
    hub = max(col_r, foot_w / 2) + 0.01
    shaft = cylinder((0, 0, 0), (0, 0, d.zb), col_r, 24)
    parts.add("column", "support", union([shaft, box((-hub, -hub, 0), (hub, hub, foot_h + 0.03))]))
    reach = rng.uniform(0.25, 0.35)
    foot = box((hub, -foot_w / 2, 0), (reach, foot_w / 2, foot_h))
    feet = [rotate_z(foot, k * np.pi / 2) for k in range(4)]
    parts.add_group("leg", "support", feet, "feet")


def _trestle(parts, rng, d, v):
    thick = rng.uniform(0.03, 0.06)
    x = d.hx - d.overhang - thick / 2
    y = d.hy - rng.uniform(0.05, 0.15)
    panel = box((x - thick / 2, -y, 0.0), (x + thick / 2, y, d.zb))
    parts.add_group("side_panel", "support", [mirror_x(panel), panel], "side_panels")
    if v["stretchers"]:
        z = rng.uniform(0.1, 0.3)
        depth, height = rng.uniform(0.03, 0.05), rng.uniform(0.05, 0.1)
        parts.add("stretcher", None, box((-x + thick / 2, -depth / 2, z),
                                         (x - thick / 2, depth / 2, z + height)))


_BASE = {"four_legs": _four_legs, "shelf": _four_legs, "column": _column, "trestle": _trestle}


def generate(rng, shape_id):
    """Draw one table (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng)
    d = _dims(rng, v)
    parts = PartList("table")
    _top(parts, d, v)
    _BASE[v["base"]](parts, rng, d, v)
    return parts.build(shape_id, v)
