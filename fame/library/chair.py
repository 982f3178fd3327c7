"""Procedural chairs.

Structural variants, stored in ``meta["variant"]``:

- ``base``: ``four_legs`` | ``sled`` (two floor runners, each with a front and a
  back upright) | ``swivel`` (a column on a hub, five star legs, five wheels) |
  ``rockers`` (four legs standing on two rockers);
- ``legs``: ``square`` | ``round`` (round legs only on ``four_legs``);
- ``stretchers``: ``none`` | ``side`` (front to back leg, each side) | ``box``
  (all four sides) | ``h`` (side stretchers joined by a middle one); legged bases only;
- ``back``: ``solid`` (one board) | ``slatted`` (vertical slats between two back
  posts, under a top rail, optionally over a low rail) | ``frame`` (two posts, a
  crest board and a cross rail);
- ``arms``: true | false (an arm on a front arm support, each side).

Labels: seat ``sitting``; back board, crest board and back slats ``leaning``;
legs, sleds, column and star legs ``support``; wheels ``rolling``; rockers
``rocking``; back posts, rails, arms, arm supports and stretchers ``None``.

The first chair of every library (``chair_0000``), the default parent, is a
classic chair: four square legs with stretchers, a slatted back, no arms.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from .furniture_parts import (SINK, PartList, block_on_rocker, caster, caster_top,
                              four_legs, leg_reach, mirror_x, rocker,
                              rotate_z, rocker_half_angle, rod,
                              slatted_panel, union)
from .primitives import box, cylinder

BASES = ("four_legs", "sled", "swivel", "rockers")
BACKS = ("solid", "slatted", "frame")
STRETCHERS = ("none", "side", "box", "h")


def _variant(rng, shape_id):
    """Draw the structural choices; the library's first chair is the classic one."""
    if shape_id.endswith("_0000"):
        return {"base": "four_legs", "legs": "square", "stretchers": "side",
                "back": "slatted", "arms": False}
    base = str(rng.choice(BASES, p=[0.4, 0.2, 0.2, 0.2]))
    legged = base in ("four_legs", "rockers")
    legs = str(rng.choice(("square", "round"))) if base == "four_legs" else "square"
    stretchers = str(rng.choice(STRETCHERS)) if legged else "none"
    if legs == "round" and stretchers == "h":
        stretchers = "side"
    return {"base": base, "legs": legs, "stretchers": stretchers,
            "back": str(rng.choice(BACKS)), "arms": bool(rng.random() < 0.4)}


def _dims(rng, v):
    """Draw the continuous sizes (metres)."""
    swivel = v["base"] == "swivel"
    leg = rng.uniform(0.03, 0.045)
    return SimpleNamespace(
        W=rng.uniform(0.42, 0.52), D=rng.uniform(0.40, 0.48), H=rng.uniform(0.43, 0.49),
        t=rng.uniform(0.05, 0.08) if swivel else rng.uniform(0.025, 0.045),
        leg=leg, inset=rng.uniform(0.0, 0.02), post=rng.uniform(0.028, max(leg, 0.03)),
        back_h=rng.uniform(0.36, 0.50), round_legs=v["legs"] == "round")


def _legs_xy(d):
    """Half spacings of the legs' axes in x and y."""
    return d.W / 2 - d.inset - d.leg / 2, d.D / 2 - d.inset - d.leg / 2


def _stretchers(parts, rng, d, v, z_lo):
    """Stretchers between the legs, above height ``z_lo`` (leg bottoms)."""
    if v["stretchers"] == "none":
        return
    a, b = _legs_xy(d)
    s = rng.uniform(0.016, 0.8 * d.leg)
    r = leg_reach(d.leg, d.round_legs)
    z_side = z_lo + rng.uniform(0.3, 0.45) * (d.H - d.t - z_lo)
    sides = [rod((sx * a, -b + r, z_side), (sx * a, b - r, z_side), s, d.round_legs)
             for sx in (-1, 1)]
    parts.add_group("stretcher", None, sides, "stretchers_side")
    if v["stretchers"] == "box":
        z = z_side + 1.2 * s
        fb = [rod((-a + r, sy * b, z), (a - r, sy * b, z), s, d.round_legs) for sy in (-1, 1)]
        parts.add_group("stretcher", None, fb, "stretchers_front_back")
    elif v["stretchers"] == "h":
        parts.add("stretcher", None, rod((-a + s / 2, 0, z_side), (a - s / 2, 0, z_side), s))


def _four_legs(parts, rng, d, v):
    a, b = _legs_xy(d)
    parts.add_group("leg", "support", four_legs(a, b, 0.0, d.H - d.t, d.leg, d.round_legs),
                    "legs")
    _stretchers(parts, rng, d, v, 0.0)


def _sled(parts, rng, d, v):
    r = rng.uniform(0.01, 0.014)
    x = d.W / 2 - d.inset - r
    y = d.D / 2 - d.inset - r
    ext = rng.uniform(0.0, 0.06)
    sleds = []
    for sx in (-1, 1):
        runner = cylinder((sx * x, -y - ext, r), (sx * x, y + ext, r), r, 16)
        ups = [cylinder((sx * x, sy * y, r), (sx * x, sy * y, d.H - d.t), r, 16)
               for sy in (-1, 1)]
        sleds.append(union([runner] + ups))
    parts.add_group("sled", "support", sleds, "sleds")


def _swivel(parts, rng, d, v):
    wheel_r = rng.uniform(0.022, 0.03)
    z0 = caster_top(wheel_r)
    star_h = rng.uniform(0.025, 0.035)
    hub_r = rng.uniform(0.04, 0.05)
    reach = rng.uniform(0.26, 0.32)
    width = 1.9 * np.sqrt(2 * hub_r * SINK - SINK ** 2)
    hub = cylinder((0, 0, z0), (0, 0, z0 + star_h + 0.03), hub_r, 24)
    shaft = cylinder((0, 0, z0), (0, 0, d.H - d.t), rng.uniform(0.022, 0.03), 20)
    parts.add("column", "support", union([hub, shaft]))
    star_leg = box((hub_r - SINK, -width / 2, z0), (reach, width / 2, z0 + star_h))
    wheel = caster(reach - 0.025, 0.0, wheel_r, 0.8 * width, "y")
    angles = -np.pi / 2 + 2 * np.pi * np.arange(5) / 5
    legs = [rotate_z(star_leg, a) for a in angles]
    wheels = [rotate_z(wheel, a) for a in angles]
    parts.add_group("star_leg", "support", legs, "star_legs")
    parts.add_group("wheel", "rolling", wheels, "wheels")


def _rockers(parts, rng, d, v):
    a, b = _legs_xy(d)
    radius = rng.uniform(0.9, 1.3)
    thick = rng.uniform(0.03, 0.04)
    width = rng.uniform(0.02, d.leg)
    half = rocker_half_angle(b + rng.uniform(0.1, 0.18), radius)
    rockers = [rocker("y", sx * a, radius, half, thick, width) for sx in (-1, 1)]
    h = d.leg / 2
    legs = [block_on_rocker((sx * a - h, sy * b - h), (sx * a + h, sy * b + h), d.H - d.t,
                            "y", radius, thick) for sy in (-1, 1) for sx in (-1, 1)]
    parts.add_group("leg", "support", legs, "legs")
    parts.add_group("rocker", "rocking", rockers, "rockers")
    _stretchers(parts, rng, d, v, float(np.max([m.bounds[0][2] for m in legs])))


def _posts(parts, d):
    """Two back posts standing on the seat's rear corners; returns their inner x."""
    x_in = d.W / 2 - d.post
    post = box((x_in, d.D / 2 - d.post, d.H), (d.W / 2, d.D / 2, d.H + d.back_h))
    posts = [mirror_x(post), post]
    parts.add_group("back_frame", None, posts, "back_posts")
    return x_in


def _back_solid(parts, rng, d):
    thick = rng.uniform(0.02, 0.06)
    parts.add("back", "leaning", box((-d.W / 2, d.D / 2 - thick, d.H),
                                     (d.W / 2, d.D / 2, d.H + d.back_h)))
    return d.D / 2 - thick


def _back_slatted(parts, rng, d):
    x_in = _posts(parts, d)
    yc = d.D / 2 - d.post / 2
    rail_t = rng.uniform(0.02, d.post)
    top = d.H + d.back_h
    rail_h = rng.uniform(0.05, 0.09)
    parts.add("rail", None, box((-x_in, yc - rail_t / 2, top - rail_h),
                                (x_in, yc + rail_t / 2, top)))
    low = d.H
    if rng.random() < 0.5:
        low = d.H + rng.uniform(0.04, 0.1)
        parts.add("rail", None, box((-x_in, yc - rail_t / 2, low - 0.035),
                                    (x_in, yc + rail_t / 2, low)))
    count = int(rng.integers(3, 6))
    width = rng.uniform(0.025, min(0.05, 0.7 * 2 * x_in / count))
    slat_t = rng.uniform(0.012, rail_t)
    slats = slatted_panel((-x_in, yc - slat_t / 2, low), (x_in, yc + slat_t / 2, top - rail_h),
                          count, width, "x")
    parts.add_group("back_slat", "leaning", slats, "back_slats")
    return d.D / 2 - d.post


def _back_frame(parts, rng, d):
    x_in = _posts(parts, d)
    yc = d.D / 2 - d.post / 2
    top = d.H + d.back_h
    crest_t = rng.uniform(0.02, d.post)
    crest_h = rng.uniform(0.08, 0.16)
    parts.add("back", "leaning", box((-x_in, yc - crest_t / 2, top - crest_h),
                                     (x_in, yc + crest_t / 2, top)))
    z = d.H + rng.uniform(0.3, 0.5) * (d.back_h - crest_h)
    rail_t = rng.uniform(0.015, crest_t)
    parts.add("rail", None, box((-x_in, yc - rail_t / 2, z), (x_in, yc + rail_t / 2,
                                                               z + rng.uniform(0.025, 0.045))))
    return d.D / 2 - d.post


def _arms(parts, rng, d, back_front):
    """An arm support at the front of each side and an arm from it to the back."""
    height = d.H + rng.uniform(0.18, min(0.25, d.back_h - 0.05))
    thick = rng.uniform(0.02, 0.035)
    width = rng.uniform(max(0.04, d.post), 0.065)
    side = rng.uniform(0.025, 0.035)
    front = -d.D / 2 + rng.uniform(0.0, 0.04)
    xc = d.W / 2 - width / 2
    arm = box((d.W / 2 - width, front - 0.03, height - thick), (d.W / 2, back_front, height))
    sup = box((xc - side / 2, front, d.H), (xc + side / 2, front + side, height - thick))
    arms, sups = [mirror_x(arm), arm], [mirror_x(sup), sup]
    parts.add_group("arm", None, arms, "arms")
    parts.add_group("arm_support", None, sups, "arm_supports")


_BASE = {"four_legs": _four_legs, "sled": _sled, "swivel": _swivel, "rockers": _rockers}
_BACK = {"solid": _back_solid, "slatted": _back_slatted, "frame": _back_frame}


def generate(rng, shape_id):
    """Draw one chair (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng, shape_id)
    d = _dims(rng, v)
    parts = PartList("chair")
    parts.add("seat", "sitting", box((-d.W / 2, -d.D / 2, d.H - d.t), (d.W / 2, d.D / 2, d.H)))
    _BASE[v["base"]](parts, rng, d, v)
    back_front = _BACK[v["back"]](parts, rng, d)
    if v["arms"]:
        _arms(parts, rng, d, back_front)
    return parts.build(shape_id, v)
