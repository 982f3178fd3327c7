"""Procedural benches.

Structural variants, stored in ``meta["variant"]``:

- ``base``: ``legs`` (four, or six on long benches) | ``side_panels`` (two
  boards standing on the floor at the ends);
- ``legs``: 4 | 6 | 0 (side panels);
- ``seat``: ``board`` (one board) | ``slats`` (boards along the bench with gaps;
  on legs they rest on a rail across each leg pair);
- ``stretchers``: true | false (legs: a stretcher across each leg pair joined by
  long ones; side panels: a long stretcher under the seat at the back);
- ``back``: ``none`` | ``board`` | ``slats`` (horizontal slats), held by two back posts;
- ``arms``: true | false (an arm at each end on arm supports).

Labels: seat and seat slats ``sitting``; back board and back slats
``leaning``; legs and side panels ``support``; rails, stretchers, back posts,
arms and arm supports ``None``.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from .furniture_parts import PartList, leg, leg_reach, mirror_x, rod, slatted_panel
from .primitives import box


def _variant(rng):
    """Draw the structural choices."""
    base = str(rng.choice(("legs", "side_panels")))
    return {"base": base, "seat": str(rng.choice(("board", "slats"))),
            "stretchers": bool(rng.random() < 0.5),
            "back": str(rng.choice(("none", "board", "slats"), p=[0.4, 0.3, 0.3])),
            "arms": bool(rng.random() < 0.35)}


def _dims(rng, v):
    """Draw the continuous sizes (metres)."""
    slats = v["seat"] == "slats"
    d = SimpleNamespace(
        L=rng.uniform(0.9, 1.8), D=rng.uniform(0.32, 0.46), H=rng.uniform(0.42, 0.48),
        t=rng.uniform(0.025, 0.035) if slats else rng.uniform(0.03, 0.05),
        leg=rng.uniform(0.04, 0.07), overhang=rng.uniform(0.03, 0.12),
        inset=rng.uniform(0.0, 0.03), panel=rng.uniform(0.03, 0.05),
        rail_h=rng.uniform(0.04, 0.07) if slats and v["base"] == "legs" else 0.0,
        post=rng.uniform(0.035, 0.05), back_h=rng.uniform(0.3, 0.45))
    thick = d.leg if v["base"] == "legs" else d.panel
    d.x_end = d.L / 2 - d.overhang - thick / 2  # axis of the end legs or panels
    return d


def _seat(parts, rng, d, v):
    top = d.H
    if v["seat"] == "board":
        parts.add("seat", "sitting", box((-d.L / 2, -d.D / 2, top - d.t), (d.L / 2, d.D / 2, top)))
        return
    count = int(rng.integers(3, 7))
    gap = rng.uniform(0.008, 0.02)
    width = (d.D - (count - 1) * gap) / count
    slats = slatted_panel((-d.L / 2, -d.D / 2, top - d.t), (d.L / 2, d.D / 2, top), count,
                          width, "y", end_gaps=False)
    parts.add_group("seat_slat", "sitting", slats, "seat_slats")


def _legs(parts, rng, d, v):
    xs = [-d.x_end, d.x_end] if d.L < 1.45 else [-d.x_end, 0.0, d.x_end]
    v["legs"] = 2 * len(xs)
    b = d.D / 2 - d.inset - d.leg / 2
    z_top = d.H - d.t - d.rail_h
    legs = [leg(x, y, 0.0, z_top, d.leg) for y in (-b, b) for x in xs]
    parts.add_group("leg", "support", legs, "legs")
    if d.rail_h:
        h = d.leg / 2
        rails = [box((x - h, -d.D / 2, z_top), (x + h, d.D / 2, z_top + d.rail_h)) for x in xs]
        parts.add_group("rail", None, rails, "rails")
    if v["stretchers"]:
        s = rng.uniform(0.02, 0.7 * d.leg)
        z = rng.uniform(0.1, 0.2)
        r = leg_reach(d.leg)
        across = [rod((x, -b + r, z), (x, b - r, z), s) for x in xs]
        along = [rod((x0 + s / 2, 0, z), (x1 - s / 2, 0, z), s) for x0, x1 in zip(xs, xs[1:])]
        parts.add_group("stretcher", None, across, "stretchers_across")
        parts.add_group("stretcher", None, along, "stretchers_along")


def _side_panels(parts, rng, d, v):
    v["legs"] = 0
    h = d.panel / 2
    y = d.D / 2 - d.inset
    panel = box((d.x_end - h, -y, 0.0), (d.x_end + h, y, d.H - d.t))
    parts.add_group("side_panel", "support", [mirror_x(panel), panel], "side_panels")
    if v["stretchers"]:
        depth = rng.uniform(0.02, 0.03)
        z = d.H - d.t
        low = z - rng.uniform(0.06, 0.1)
        parts.add("stretcher", None, box((-d.x_end + h, y - 0.02 - depth, low),
                                         (d.x_end - h, y - 0.02, z)))


def _back(parts, rng, d, v):
    """Back posts on the seat's rear edge and the board or slats between them."""
    p = d.post
    post = box((d.x_end - p / 2, d.D / 2 - p, d.H), (d.x_end + p / 2, d.D / 2, d.H + d.back_h))
    parts.add_group("back_frame", None, [mirror_x(post), post], "back_posts")
    thick = rng.uniform(0.018, 0.8 * p)
    yc = d.D / 2 - p / 2
    lo = np.array([-d.x_end + p / 2, yc - thick / 2, d.H + rng.uniform(0.04, 0.12)])
    hi = np.array([d.x_end - p / 2, yc + thick / 2, d.H + d.back_h])
    if v["back"] == "board":
        parts.add("back", "leaning", box(lo, hi))
        return
    count = int(rng.integers(2, 5))
    width = min(rng.uniform(0.06, 0.12), 0.7 * (hi[2] - lo[2]) / count)
    slats = slatted_panel(lo, hi, count, width, "z", end_gaps=False)
    parts.add_group("back_slat", "leaning", slats, "back_slats")


def _arms(parts, rng, d, v):
    """An arm at each end, on a front support and on the back post or a rear support."""
    height = d.H + rng.uniform(0.18, 0.25)
    thick = rng.uniform(0.025, 0.04)
    width = rng.uniform(max(0.05, d.post), 0.07)
    side = rng.uniform(0.03, 0.045)
    x = d.x_end
    back = d.D / 2 - d.post if v["back"] != "none" else d.D / 2
    arm = box((x - width / 2, -d.D / 2 - 0.03, height - thick), (x + width / 2, back, height))
    ys = [-d.D / 2 + 0.01] + ([] if v["back"] != "none" else [d.D / 2 - 0.01 - side])
    sups = [box((x - side / 2, y, d.H), (x + side / 2, y + side, height - thick)) for y in ys]
    parts.add_group("arm", None, [mirror_x(arm), arm], "arms")
    parts.add_group("arm_support", None, [m for s in sups for m in (mirror_x(s), s)],
                    "arm_supports")


def generate(rng, shape_id):
    """Draw one bench (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng)
    d = _dims(rng, v)
    parts = PartList("bench")
    _seat(parts, rng, d, v)
    (_legs if v["base"] == "legs" else _side_panels)(parts, rng, d, v)
    if v["back"] != "none":
        _back(parts, rng, d, v)
    if v["arms"]:
        _arms(parts, rng, d, v)
    return parts.build(shape_id, v)
