"""Procedural rocking horses (an object of no category; its parts carry user labels).

The horse faces -Y: a body, a neck rising forward from the body's front, a head
with handles at its sides, a seat on the back, and two rockers running along Y.

Structural variants, stored in ``meta["variant"]``:

- ``body``: ``box`` | ``capsule`` (a rounded barrel, with a saddle bent round it);
- ``mount``: ``legs`` (four splayed legs down to two bar rockers) | ``direct``
  (the body sits on two solid rocker boards);
- ``handles``: 1 (one bar through the head, both ends one part) | 2 (a peg each side);
- ``tail``: true | false;
- ``footrests``: true | false (a peg on each side of the body).

Labels: seat ``sitting``; handles ``grasping``; rockers ``rocking``; body, neck,
head, legs, tail and footrests ``None``.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from .furniture_parts import (
    SINK,
    PartList,
    hull,
    mirror_x,
    rocker,
    rocker_half_angle,
    rocker_top,
    union,
)
from .primitives import box, capsule, cylinder
from .storage_parts import bent_plate, loft


def _variant(rng):
    """Draw the structural choices."""
    return {"body": str(rng.choice(("box", "capsule"))),
            "mount": str(rng.choice(("legs", "direct"), p=[0.65, 0.35])),
            "handles": int(rng.integers(1, 3)), "tail": bool(rng.random() < 0.6),
            "footrests": bool(rng.random() < 0.4)}


def _dims(rng, v):
    """Draw the sizes (metres)."""
    d = SimpleNamespace(seat_top=rng.uniform(0.45, 0.62), st=rng.uniform(0.03, 0.05),
                        R=rng.uniform(0.9, 1.5), reach=rng.uniform(0.45, 0.6),
                        T=rng.uniform(0.03, 0.045), wr=rng.uniform(0.03, 0.045))
    if v["body"] == "box":
        d.L, d.W, d.H = rng.uniform(0.45, 0.65), rng.uniform(0.16, 0.24), rng.uniform(0.15, 0.22)
        d.top = d.seat_top - d.st
        d.zb = d.top - d.H
        d.flat = d.L / 2  # half length of the flat (straight) part of the body
        d.half_w = d.W / 2
    else:
        d.rb, seg = rng.uniform(0.09, 0.12), rng.uniform(0.3, 0.42)
        d.cz = d.seat_top - d.st - d.rb
        d.top, d.zb = d.cz + d.rb, d.cz - d.rb
        d.flat = seg / 2
        d.half_w = d.rb
    # rockers flat enough that their ends stay under the body
    d.R = max(d.R, d.reach ** 2 / (2 * (d.zb - 0.06)))
    return d


def _surface(d, v, x, upper):
    """Height of the body's upper or lower surface above ``x`` (on its straight part).

    A part meeting the round body sinks :data:`SINK` into it (its facets lie
    inside the exact surface); one meeting the box body touches it face to face.
    """
    if v["body"] == "box":
        return np.full_like(np.asarray(x, float), d.top if upper else d.zb)
    h = np.sqrt(np.maximum(d.rb ** 2 - np.square(x), 0.0)) - SINK
    return d.cz + h if upper else d.cz - h


def _rect_ring(cx, cy, sx, sy, per_side=4):
    """Points (x, y) round a rectangle, ``per_side`` per side, counter-clockwise."""
    s = np.linspace(-0.5, 0.5, per_side, endpoint=False)
    sides = [np.stack([s * sx, np.full_like(s, -sy / 2)], 1),
             np.stack([np.full_like(s, sx / 2), s * sy], 1),
             np.stack([-s * sx, np.full_like(s, sy / 2)], 1),
             np.stack([np.full_like(s, -sx / 2), -s * sy], 1)]
    return np.concatenate(sides) + (cx, cy)


def _strut(top_xy, bottom_xy, size, z_top, z_bottom):
    """A leg-like loft between two rectangles whose heights follow two surfaces.

    Parameters
    ----------
    top_xy, bottom_xy : (2,) float
        Centres of the upper and lower rectangle.
    size : (2,) float
        Their sides in x and y.
    z_top, z_bottom : callable
        Height of each end at points ``(n, 2)``.
    """
    top, bottom = _rect_ring(*top_xy, *size), _rect_ring(*bottom_xy, *size)
    rings = [np.column_stack([bottom, z_bottom(bottom)]), np.column_stack([top, z_top(top)])]
    cb, ct = np.asarray(bottom_xy, float), np.asarray(top_xy, float)
    return loft(rings, np.append(cb, z_bottom(cb[None])[0]), np.append(ct, z_top(ct[None])[0]))


def _body(parts, d, v):
    if v["body"] == "box":
        parts.add("body", None, box((-d.W / 2, -d.L / 2, d.zb), (d.W / 2, d.L / 2, d.top)))
    else:
        parts.add("body", None, capsule((0, -d.flat, d.cz), (0, d.flat, d.cz), d.rb, (32, 32)))


def _seat(parts, rng, d, v, front):
    """The seat on the body's back, behind y = ``front``."""
    length = min(rng.uniform(0.16, 0.24), d.flat - front - 0.01)
    y0 = np.clip(rng.uniform(-0.05, 0.03) - length / 2, front + 0.01, d.flat - length)
    if v["body"] == "box":
        over = rng.uniform(0.0, 0.02)
        parts.add("seat", "sitting", box((-d.W / 2 - over, y0, d.top),
                                         (d.W / 2 + over, y0 + length, d.top + d.st)))
        return
    half = rng.uniform(0.6, 1.0)
    parts.add("seat", "sitting", bent_plate((0, y0 + length / 2, d.cz), "y", d.rb,
                                            d.rb + d.st, np.pi / 2 - half, np.pi / 2 + half,
                                            length))


def _neck_head(parts, rng, d, v):
    """Neck from the body's front top, head on it; returns the back of the neck's foot (y)
    and the head's side planes and peg centre."""
    nx = rng.uniform(0.045, 0.055) if v["body"] == "capsule" else rng.uniform(0.06, 0.09)
    ny = rng.uniform(0.08, 0.12)
    yn = -d.flat + ny / 2 + 0.01
    rise, fwd = rng.uniform(0.16, 0.26), rng.uniform(0.04, 0.1)
    zt = d.top + rise
    top_y = yn - fwd
    neck = _strut((0, top_y), (0, yn), (nx, ny),
                  lambda p: np.full(len(p), zt), lambda p: _surface(d, v, p[:, 0], True))
    parts.add("neck", None, neck)
    hw = max(nx / 2 + 0.005, rng.uniform(0.03, 0.045))
    hh, snout = rng.uniform(0.1, 0.14), rng.uniform(0.14, 0.2)
    back = top_y + ny / 2
    profile = [(top_y - snout, zt), (back, zt), (back, zt + hh), (top_y - 0.04, zt + hh),
               (top_y - snout, zt + 0.06)]
    parts.add("head", None, hull([(x, y, z) for x in (-hw, hw) for y, z in profile]))
    return yn + ny / 2, hw, np.array([0.0, top_y, zt + 0.55 * hh])


def _handles(parts, rng, v, hw, centre):
    r, length = rng.uniform(0.01, 0.013), rng.uniform(0.04, 0.07)
    peg = cylinder(centre + (hw, 0, 0), centre + (hw + length, 0, 0), r, 16)
    pegs = [mirror_x(peg), peg]
    if v["handles"] == 1:
        parts.add("handle", "grasping", union(pegs))
    else:
        parts.add_group("handle", "grasping", pegs, "handles")


def _rocker_x(d, v, rng):
    """Offset of the rockers from the middle in x."""
    if v["mount"] == "direct":
        if v["body"] == "capsule":
            d.wr = min(d.wr, 0.03)
        return d.half_w * rng.uniform(0.4, 0.55)
    return rng.uniform(0.16, 0.22)


def _legs(parts, rng, d, v, xr):
    """Four splayed legs from the body's underside to the two rockers."""
    lw = min(rng.uniform(0.03, 0.045), d.wr)
    ld = rng.uniform(0.04, 0.06)
    x_top = (d.half_w - lw / 2 - 0.01) if v["body"] == "box" else 0.35 * d.rb
    y_top = d.flat - ld / 2 - rng.uniform(0.0, 0.04)
    y_bot = min(y_top + rng.uniform(0.02, 0.08), d.reach - ld)
    legs = []
    for sy in (-1, 1):
        for sx in (-1, 1):
            legs.append(_strut((sx * x_top, sy * y_top), (sx * xr, sy * y_bot), (lw, ld),
                               lambda p: _surface(d, v, p[:, 0], False),
                               lambda p: rocker_top(p[:, 1], d.R, d.T) - SINK))
    parts.add_group("leg", None, legs, "legs")


def _bar_rockers(parts, d, xr):
    half = rocker_half_angle(d.reach, d.R)
    parts.add_group("rocker", "rocking", [rocker("y", sx * xr, d.R, half, d.T, d.wr)
                                          for sx in (-1, 1)], "rockers")


def _board_rockers(parts, d, v, xr):
    """Two solid rocker boards: curved underside, top along the body's underside."""
    ys = np.linspace(-d.reach, d.reach, 25)
    arc = d.R - np.sqrt(d.R ** 2 - ys ** 2)
    boards = []
    for sx in (-1, 1):
        xs = sx * xr + np.array([-0.5, 0.0, 0.5]) * d.wr
        z0, zm, z1 = _surface(d, v, xs, False)
        sag = (z0 + z1) / 2 - zm  # the flat top's chord lies this far inside a round body
        pts = []
        for x, z_top in ((xs[0], z0 - sag / 2), (xs[2], z1 - sag / 2)):
            pts += [(x, y, z) for y, z in zip(ys, arc)]
            pts += [(x, -d.flat, z_top), (x, d.flat, z_top)]
        boards.append(hull(pts))
    parts.add_group("rocker", "rocking", boards, "rockers")


def _tail(parts, rng, d, v):
    """A tail from the body's back end, drooping down and back."""
    if v["body"] == "box":
        base, u = np.array([0.0, d.L / 2, d.top - 0.04]), np.array([0.0, 1.0, 0.0])
    else:
        b = rng.uniform(0.4, 0.8)
        u = np.array([0.0, np.cos(b), np.sin(b)])
        base = np.array([0.0, d.flat, d.cz]) + d.rb * u
    r = rng.uniform(0.015, 0.022)
    a = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    e1 = np.array([1.0, 0.0, 0.0])
    e2 = np.cross(u, e1)
    circle = np.cos(a)[:, None] * e1 + np.sin(a)[:, None] * e2
    if v["body"] == "box":
        ring0 = base + r * circle
    else:
        centre = np.array([0.0, d.flat, d.cz])
        dirs = d.rb * u + r * circle
        ring0 = centre + (d.rb - SINK) * dirs / np.linalg.norm(dirs, axis=1, keepdims=True)
    droop = np.array([0.0, 0.6, -0.8])
    length = rng.uniform(0.15, 0.25)
    p1 = base + 0.03 * u
    tip = p1 + length * droop
    rings = [ring0, p1 + r * circle, tip + 0.4 * r * circle]
    sink = SINK if v["body"] == "capsule" else 0.0
    parts.add("tail", None, loft(rings, base - sink * u, tip))


def _footrests(parts, rng, d, v):
    """A peg on each side of the body, under the seat."""
    r, length = rng.uniform(0.01, 0.014), rng.uniform(0.05, 0.08)
    z = d.zb + 0.35 * (d.top - d.zb) if v["body"] == "box" else d.cz
    x0 = d.half_w - (SINK if v["body"] == "capsule" else 0.0)
    peg = cylinder((x0, 0.0, z), (x0 + length, 0.0, z), r, 16)
    parts.add_group("footrest", None, [mirror_x(peg), peg], "footrests")


def generate(rng, shape_id):
    """Draw one rocking horse (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng)
    d = _dims(rng, v)
    parts = PartList("rocking_horse", [])
    _body(parts, d, v)
    front, hw, centre = _neck_head(parts, rng, d, v)
    _seat(parts, rng, d, v, front)
    _handles(parts, rng, v, hw, centre)
    xr = _rocker_x(d, v, rng)
    if v["mount"] == "legs":
        _legs(parts, rng, d, v, xr)
        _bar_rockers(parts, d, xr)
    else:
        _board_rockers(parts, d, v, xr)
    if v["tail"]:
        _tail(parts, rng, d, v)
    if v["footrests"]:
        _footrests(parts, rng, d, v)
    return parts.build(shape_id, v)
