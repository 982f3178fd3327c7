"""Procedural baskets.

Structural variants, stored in ``meta["variant"]``:

- ``shape``: ``round`` (a tapered ring wall on a bottom disc) | ``rect`` (four
  walls on a bottom board);
- ``parts``: ``single`` (bottom and walls are one ``basket`` part) | ``split``
  (a ``bottom`` part and ``wall`` parts);
- ``handles``: ``none`` | ``arch`` (one handle arched over the top) | ``side``
  (a loop on each side);
- ``rim``: true | false (a rim on top of the walls);
- ``feet``: true | false (small feet under the bottom).

Labels: basket, bottom and walls ``storage``; handles ``grasping``; feet
``support``; rim ``None``.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from .furniture_parts import PartList, mirror_x, union
from .primitives import box, cylinder
from .storage_parts import arc_points, open_box, rounded, tube


def _variant(rng):
    """Draw the structural choices."""
    return {"shape": str(rng.choice(("round", "rect"))),
            "parts": str(rng.choice(("single", "split"))),
            "handles": str(rng.choice(("none", "arch", "side"), p=[0.3, 0.35, 0.35])),
            "rim": bool(rng.random() < 0.5), "feet": bool(rng.random() < 0.3)}


def _revolve(profile, sections=32):
    """Solid of revolution about the z axis of a closed ``(r, z)`` profile."""
    import trimesh

    pts = np.asarray(profile, float)
    return trimesh.creation.revolve(np.vstack([pts, pts[:1]]), sections=sections)


def _dims(rng, v):
    """Draw the sizes: radii (round) or half sides (rect), height, wall and floor thickness."""
    if v["shape"] == "round":
        r0 = rng.uniform(0.1, 0.22)
        plan = (r0, r0 * rng.uniform(1.0, 1.3))
    else:
        plan = (rng.uniform(0.15, 0.28), rng.uniform(0.1, 0.2))
    return SimpleNamespace(plan=plan, h=rng.uniform(0.12, 0.4 if v["shape"] == "round" else 0.3),
                           wall=rng.uniform(0.01, 0.016), floor=rng.uniform(0.01, 0.016),
                           rim_h=rng.uniform(0.01, 0.02), over=rng.uniform(0.002, 0.006))


def _round(parts, v, d, z0):
    """A round basket standing on ``z0``; returns the height of its top."""
    (r0, r1), wall = d.plan, d.wall
    zf, z1 = z0 + d.floor, z0 + d.h
    bottom = cylinder((0, 0, z0), (0, 0, zf), r0, 32)
    walls = _revolve([(r0 - wall, zf), (r0, zf), (r1, z1), (r1 - wall, z1)])
    _add_container(parts, v, bottom, [walls], None)
    if not v["rim"]:
        return z1
    a, b = r1 - wall - d.over, r1 + d.over
    parts.add("rim", None, _revolve([(a, z1), (b, z1), (b, z1 + d.rim_h), (a, z1 + d.rim_h)]))
    return z1 + d.rim_h


def _rect(parts, v, d, z0):
    """A rectangular basket standing on ``z0``; returns the height of its top."""
    X, Y = d.plan
    z1 = z0 + d.h
    bottom, walls = open_box((-X, -Y, z0), (X, Y, z1), d.wall, d.floor)
    _add_container(parts, v, bottom, walls[:2], walls[2:])
    if not v["rim"]:
        return z1
    a, b, w = X + d.over, Y + d.over, d.wall + 2 * d.over
    zt = z1 + d.rim_h
    rim = [box((-a, -b, z1), (a, -b + w, zt)), box((-a, b - w, z1), (a, b, zt)),
           box((-a, -b + w, z1), (-a + w, b - w, zt)), box((a - w, -b + w, z1), (a, b - w, zt))]
    parts.add("rim", None, union(rim))
    return zt


def _add_container(parts, v, bottom, walls, side_walls):
    """Add bottom and walls as one basket part or as separate parts (all ``storage``)."""
    if v["parts"] == "single":
        parts.add("basket", "storage", union([bottom] + walls + (side_walls or [])))
        return
    parts.add("bottom", "storage", bottom)
    parts.add_group("wall", "storage", walls, "walls_long" if side_walls else None)
    if side_walls:
        parts.add_group("wall", "storage", side_walls, "walls_short")


def _arch(parts, rng, v, d, top, radius):
    """One handle from rim to rim arched over the top: across x (round, from the top
    radius) or y (rect, from the long walls)."""
    reach = d.plan[1] - d.wall / 2
    plane = "xz" if v["shape"] == "round" else "yz"
    path = arc_points((0, 0, top), (reach, rng.uniform(0.12, 0.3)), np.pi, 0.0, plane, 24)
    parts.add("handle", "grasping", tube(path, radius, 12))


def _side_loops(parts, rng, v, d, z0, radius):
    """A loop handle on the outside of the wall at each side (+-x), normal to the wall."""
    zf, z1 = z0 + d.floor, z0 + d.h
    span = rng.uniform(0.04, 0.07)
    zc = min(z1 - rng.uniform(0.25, 0.45) * d.h, z1 - span / 2 - radius - 0.01)
    lo, hi = zc - span / 2, zc + span / 2
    if v["shape"] == "round":
        r0, r1 = d.plan
        slope = (r1 - r0) / (z1 - zf)
    else:
        r0, slope = d.plan[0], 0.0
    n = np.array([1.0, 0.0, -slope]) / np.hypot(1.0, slope)
    p_lo = np.array([r0 + slope * (lo - zf), 0.0, lo])
    p_hi = np.array([r0 + slope * (hi - zf), 0.0, hi])
    out = rng.uniform(0.03, 0.05)
    path = rounded([p_lo, p_lo + n * out, p_hi + n * out, p_hi], 0.6 * span, 8)
    loop = tube(path, radius, 10)
    parts.add_group("handle", "grasping", [mirror_x(loop), loop], "handles")


def _feet(parts, rng, v, d):
    """Small feet (``support``) under the bottom; returns their height."""
    h = rng.uniform(0.015, 0.035)
    if v["shape"] == "round":
        count = int(rng.integers(3, 5))
        ang = 2 * np.pi * np.arange(count) / count + np.pi / 2
        xy = 0.75 * d.plan[0] * np.stack([np.cos(ang), np.sin(ang)], 1)
    else:
        X, Y = d.plan
        xy = [(sx * 0.8 * X, sy * 0.75 * Y) for sy in (-1, 1) for sx in (-1, 1)]
    rad = rng.uniform(0.01, 0.018)
    parts.add_group("foot", "support", [cylinder((x, y, 0.0), (x, y, h), rad, 16)
                                        for x, y in xy], "feet")
    return h


def generate(rng, shape_id):
    """Draw one basket (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng)
    d = _dims(rng, v)
    parts = PartList("basket")
    z0 = _feet(parts, rng, v, d) if v["feet"] else 0.0
    top = (_round if v["shape"] == "round" else _rect)(parts, v, d, z0)
    radius = rng.uniform(0.006, 0.011)
    if v["handles"] == "arch":
        _arch(parts, rng, v, d, top, radius)
    elif v["handles"] == "side":
        _side_loops(parts, rng, v, d, z0, radius)
    return parts.build(shape_id, v)
