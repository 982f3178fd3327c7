"""Procedural cribs.

A mattress lies on a base board inside four sides held by four corner posts;
each side is a top and a bottom rail with vertical bars between them (the
bars of one side form one part), or, at the two short ends, a solid panel.

Structural variants, stored in ``meta["variant"]``:

- ``base``: ``legs`` (the posts stand on the floor) | ``wheels`` (a wheel under
  each post) | ``rockers`` (the posts stand on two rockers running front to back);
- ``ends``: ``bars`` | ``panels`` (the short ends);
- ``bars``: the number of bars on a long side (continuous spacing).

Labels: mattress ``lying``; posts ``support``; wheels ``rolling``; rockers
``rocking``; base board, rails, bars and end panels ``None``.
"""

from __future__ import annotations

from types import SimpleNamespace

from .furniture_parts import (PartList, block_on_rocker, caster, caster_top, leg, mirror_x,
                              rocker, rocker_half_angle, rocker_top, slatted_panel, union)
from .primitives import box


def _variant(rng):
    """Draw the structural choices."""
    return {"base": str(rng.choice(("legs", "wheels", "rockers"))),
            "ends": str(rng.choice(("bars", "panels"), p=[0.65, 0.35]))}


def _dims(rng):
    """Draw the continuous sizes (metres); heights are above the posts' bottoms."""
    post = rng.uniform(0.04, 0.06)
    rail_t = rng.uniform(0.022, min(0.035, post - 0.005))
    return SimpleNamespace(
        hx=rng.uniform(0.6, 0.7), hy=rng.uniform(0.3, 0.375),  # inner half sizes
        post=post, rail_t=rail_t, rail_h=rng.uniform(0.04, 0.07),
        bar=rng.uniform(0.012, rail_t - 0.004), spacing=rng.uniform(0.06, 0.085),
        height=rng.uniform(0.85, 1.0), base_top=rng.uniform(0.3, 0.45),
        base_t=rng.uniform(0.015, 0.025), mt=rng.uniform(0.08, 0.12))


def _posts(parts, rng, d, v):
    """The corner posts and what they stand on; returns the posts' bottom level."""
    p = d.post
    cx, cy = d.hx + p / 2, d.hy + p / 2
    if v["base"] == "rockers":
        radius = rng.uniform(1.0, 1.4)
        thick = rng.uniform(0.03, 0.045)
        z0 = float(rocker_top(d.hy + p, radius, thick))
        posts = [block_on_rocker((sx * cx - p / 2, sy * cy - p / 2),
                                 (sx * cx + p / 2, sy * cy + p / 2), z0 + d.height,
                                 "y", radius, thick) for sy in (-1, 1) for sx in (-1, 1)]
        parts.add_group("post", "support", posts, "posts")
        half = rocker_half_angle(d.hy + p + rng.uniform(0.06, 0.14), radius)
        width = rng.uniform(0.025, p)
        rockers = [rocker("y", sx * cx, radius, half, thick, width) for sx in (-1, 1)]
        parts.add_group("rocker", "rocking", rockers, "rockers")
        return z0
    wheels = v["base"] == "wheels"
    radius = rng.uniform(0.03, 0.045)
    z0 = caster_top(radius) if wheels else 0.0
    corners = [(sx * cx, sy * cy) for sy in (-1, 1) for sx in (-1, 1)]
    posts = [leg(x, y, z0, z0 + d.height, p) for x, y in corners]
    parts.add_group("post", "support", posts, "posts")
    if wheels:
        width = rng.uniform(0.02, p - 0.012)
        parts.add_group("wheel", "rolling", [caster(x, y, radius, width, "y") for x, y in corners],
                        "wheels")
    return z0


def _long_sides(parts, d, rails):
    """Front and back: rails along x between the posts, bars between the rails."""
    sides = []
    for sy in (-1, 1):
        y0, y1 = sorted((sy * d.hy, sy * (d.hy + d.rail_t)))
        sides.append([box((-d.hx, y0, z0), (d.hx, y1, z1)) for z0, z1 in rails])
    parts.add_group("rail", None, [s[0] for s in sides], "rails_long_bottom")
    parts.add_group("rail", None, [s[1] for s in sides], "rails_long_top")
    count = int(round(2 * d.hx / d.spacing))
    bars = []
    for sy in (-1, 1):
        yc = sy * (d.hy + d.rail_t / 2)
        lo = (-d.hx, yc - d.bar / 2, rails[0][1])
        hi = (d.hx, yc + d.bar / 2, rails[1][0])
        bars.append(union(slatted_panel(lo, hi, count, d.bar, "x")))
    parts.add_group("bar", None, bars, "bars_long")


def _short_sides(parts, d, rails, v):
    """The two ends: rails along y with bars between, or one solid panel each."""
    x0, x1 = d.hx, d.hx + d.rail_t
    if v["ends"] == "panels":
        panel = box((x0, -d.hy, rails[0][0]), (x1, d.hy, rails[1][1]))
        parts.add_group("side_panel", None, [mirror_x(panel), panel], "end_panels")
        return
    bottom, top = (box((x0, -d.hy, z0), (x1, d.hy, z1)) for z0, z1 in rails)
    parts.add_group("rail", None, [mirror_x(bottom), bottom], "rails_short_bottom")
    parts.add_group("rail", None, [mirror_x(top), top], "rails_short_top")
    xc = d.hx + d.rail_t / 2
    lo = (xc - d.bar / 2, -d.hy, rails[0][1])
    hi = (xc + d.bar / 2, d.hy, rails[1][0])
    bar = union(slatted_panel(lo, hi, int(round(2 * d.hy / d.spacing)), d.bar, "y"))
    parts.add_group("bar", None, [mirror_x(bar), bar], "bars_short")


def generate(rng, shape_id):
    """Draw one crib (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng)
    d = _dims(rng)
    parts = PartList("crib")
    z0 = _posts(parts, rng, d, v)
    base_top = z0 + d.base_top
    parts.add("base", None, box((-d.hx, -d.hy, base_top - d.base_t), (d.hx, d.hy, base_top)))
    parts.add("mattress", "lying", box((-d.hx, -d.hy, base_top), (d.hx, d.hy, base_top + d.mt)))
    top = z0 + d.height - rng.uniform(0.0, 0.03)
    rails = [(base_top - d.rail_h, base_top), (top - d.rail_h, top)]
    _long_sides(parts, d, rails)
    _short_sides(parts, d, rails, v)
    v["bars"] = int(round(2 * d.hx / d.spacing))
    return parts.build(shape_id, v)
