"""Procedural strollers: two tube side frames on wheels, a carrier between them.

Each side frame (both are one ``frame`` part) has a rear leg from the rear axle
up to the push handle, a front leg from a front fork up to the rear leg, a seat
rail and a lower rail. Everything carried (seat, back, bassinet, canopy,
basket) lies between the two side frames and touches their inner sides.

Structural variants, stored in ``meta["variant"]``:

- ``wheels``: 4 (two front casters) | 3 (one front wheel in a wide fork);
- ``carrier``: ``seat`` (a seat and a reclined back) | ``bassinet`` (a carrycot);
- ``canopy``: true | false (a hood on the back or on the bassinet's head end);
- ``basket``: true | false (a shopping basket on the lower rails);
- ``footrest``: true | false (a plate at the seat's front; seat only);
- ``handle``: ``upright`` | ``swept``.

Labels: seat ``sitting``; back ``leaning``; bassinet ``lying``; basket
``storage``; handle ``grasping``; wheels ``rolling``; frame, axles and forks
(``axle``), canopy and footrest ``None``.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from .furniture_parts import PartList, mirror_x, union
from .primitives import box, cylinder, wheel
from .storage_parts import (
    bent_plate,
    fork_caster,
    fork_height,
    open_box,
    push_handle,
    rounded,
    tube,
)


def _variant(rng):
    """Draw the structural choices."""
    carrier = str(rng.choice(("seat", "bassinet")))
    return {"wheels": int(rng.choice((3, 4))), "carrier": carrier,
            "canopy": bool(rng.random() < 0.6), "basket": bool(rng.random() < 0.6),
            "footrest": carrier == "seat" and bool(rng.random() < 0.5),
            "handle": str(rng.choice(("upright", "swept")))}


def _dims(rng, v):
    """Draw the sizes (metres) and the side-frame geometry."""
    d = SimpleNamespace(fx=rng.uniform(0.2, 0.25), tr=rng.uniform(0.01, 0.013),
                        rr=rng.uniform(0.1, 0.15), rw=rng.uniform(0.03, 0.05),
                        ar=rng.uniform(0.008, 0.012), L=rng.uniform(0.55, 0.75),
                        zh=rng.uniform(0.95, 1.08), plate=0.008)
    d.rf = rng.uniform(0.06, 0.09) if v["wheels"] == 4 else rng.uniform(0.1, 0.14)
    d.fw = rng.uniform(0.025, 0.04)
    d.yr, d.yf = d.L / 2, -d.L / 2
    d.yh = d.yr + rng.uniform(0.1, 0.2)
    d.bar = 0.02 if v["wheels"] == 3 else 0.0
    d.z_ft = fork_height(d.rf, d.plate) + d.bar
    d.z_low = d.z_ft + rng.uniform(0.08, 0.12)
    d.z_rail = max(d.z_low + 0.2, rng.uniform(0.4, 0.48))
    d.zj = d.z_rail + rng.uniform(0.08, 0.15)
    d.inner = d.fx - d.tr
    return d


def _rear_line(d):
    """Ends (y, z) of the slanted segment of a rear leg."""
    return np.array([d.yr, d.rr + d.ar + 0.04]), np.array([d.yh, d.zh - 0.04])


def _on(p, q, z):
    """The point (y, z) of segment p-q at height z."""
    s = (z - p[1]) / (q[1] - p[1])
    return p + s * (q - p)


def _front_line(d):
    """Ends (y, z) of the slanted segment of a front leg (it ends on the rear leg)."""
    return np.array([d.yf, d.z_ft + 0.04]), _on(*_rear_line(d), d.zj)


def _rail_span(d, z):
    """Front and rear y of the rails at height ``z`` (on the legs' centre lines)."""
    return _on(*_front_line(d), z)[0], _on(*_rear_line(d), z)[0]


def _frame(d):
    """Both side frames, each a rear leg, a front leg, a seat rail and a lower rail."""
    a1, h0 = _rear_line(d)
    f1, j = _front_line(d)
    sides = []
    for sx in (-1, 1):
        x = sx * d.fx
        rear = [(d.yr, d.rr + d.ar), a1, h0, (d.yh, d.zh)]
        front = [(d.yf, d.z_ft), f1, j]
        tubes = [tube(rounded([(x, y, z) for y, z in leg], 0.03), d.tr) for leg in (rear, front)]
        for z in (d.z_rail, d.z_low):
            y0, y1 = _rail_span(d, z)
            tubes.append(tube([(x, y0, z), (x, y1, z)], d.tr))
        sides.append(union(tubes))
    return union(sides)


def _wheels(parts, d, v):
    """Rear wheels on a rear axle under the rear legs; front casters or one front wheel."""
    xi = d.fx + d.tr + 0.01
    parts.add("axle", None, cylinder((-xi, d.yr, d.rr), (xi, d.yr, d.rr), d.ar, 20))
    rear = wheel((xi + d.rw / 2, d.yr, d.rr), d.rr, d.rw, "x")
    parts.add_group("wheel", "rolling", [mirror_x(rear), rear], "wheels_rear")
    if v["wheels"] == 4:
        pair = [fork_caster(sx * d.fx, d.yf, d.rf, d.fw, d.z_ft, d.plate) for sx in (-1, 1)]
        parts.add_group("wheel", "rolling", [w for w, _ in pair], "wheels_front")
        parts.add_group("axle", None, [f for _, f in pair], "forks")
        return
    w, fork = fork_caster(0.0, d.yf, d.rf, d.fw, d.z_ft - d.bar, d.plate)
    reach = d.fx + 1.5 * d.tr
    bar = box((-reach, d.yf - 0.015, d.z_ft - d.bar), (reach, d.yf + 0.015, d.z_ft))
    parts.add("wheel", "rolling", w)
    parts.add("axle", None, union([fork, bar]))


def _seat(parts, rng, d, v):
    """Seat on the seat rails, a reclined back hinged at its rear edge; returns the
    canopy's host: the back's top rear edge (y, z), its tilt and thickness."""
    y0, y1 = _rail_span(d, d.z_rail)
    depth = min(rng.uniform(0.22, 0.3), y1 - y0 - 0.05)
    ts = rng.uniform(0.04, 0.07)
    yb = y1 - 0.03
    ya = yb - depth
    z0, z1 = d.z_rail - ts / 2, d.z_rail + ts / 2
    parts.add("seat", "sitting", box((-d.inner, ya, z0), (d.inner, yb, z1)))
    tb, bh = rng.uniform(0.03, 0.05), rng.uniform(0.28, 0.38)
    room = d.yh - 2 * d.tr - 0.05 - yb
    tilt = min(rng.uniform(0.1, 0.45), np.arcsin(np.clip(room / bh, 0.0, 1.0)))
    back = box((-d.inner, yb - tb, z1), (d.inner, yb, z1 + bh))
    c, s = np.cos(tilt), np.sin(tilt)
    verts = back.vertices.copy()
    rel = verts[:, 1:] - (yb, z1)
    verts[:, 1:] = (yb, z1) + np.stack([rel[:, 0] * c + rel[:, 1] * s,
                                        -rel[:, 0] * s + rel[:, 1] * c], 1)
    back.vertices = verts
    parts.add("back", "leaning", back)
    low = z0
    if v["footrest"]:
        low = max(z0 - rng.uniform(0.1, 0.15), d.z_low + 0.12)
        parts.add("footrest", None, box((-d.inner, ya - 0.015, low), (d.inner, ya, d.z_rail)))
    return (yb + bh * s, z1 + bh * c), tilt, tb, low


def _bassinet(parts, rng, d):
    """A carrycot on the seat rails; returns the canopy's host (its head-end wall top)."""
    y0, y1 = _rail_span(d, d.z_rail)
    length, deep = rng.uniform(0.6, 0.8), rng.uniform(0.18, 0.25)
    wall = rng.uniform(0.012, 0.02)
    yc = (y0 + y1) / 2
    z0 = d.z_rail - 0.06
    floor, walls = open_box((-d.inner, yc - length / 2, z0), (d.inner, yc + length / 2, z0 + deep),
                            wall, wall)
    parts.add("bassinet", "lying", union([floor] + walls))
    return (yc + length / 2, z0 + deep), 0.0, wall, z0


def _canopy(parts, rng, d, host, tilt, thick):
    """A hood whose end face lies on the host's top face, arching forward over the carrier."""
    tk = min(rng.uniform(0.01, 0.014), thick)
    p = np.asarray(host)
    radius = min(rng.uniform(0.16, 0.24), (1.12 - p[1]) / (1 + np.sin(tilt)))
    axis = np.array([0.0, np.cos(tilt), -np.sin(tilt)])
    centre = np.array([0.0, p[0], p[1]]) - radius * axis
    parts.add("canopy", None, bent_plate(centre, "x", radius - tk, radius, -tilt,
                                         rng.uniform(1.9, 2.5), 2 * d.inner))


def _basket(parts, rng, d, below):
    """A shopping basket on the lower rails, under the height ``below``."""
    y0, y1 = _rail_span(d, d.z_low)
    z0 = d.z_low - 0.03
    top = min(z0 + rng.uniform(0.1, 0.16), below - 0.01)
    floor, walls = open_box((-d.inner, y0 + 0.03, z0), (d.inner, y1 - 0.03, top), 0.01, 0.01)
    parts.add("basket", "storage", union([floor] + walls))


def generate(rng, shape_id):
    """Draw one stroller (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng)
    d = _dims(rng, v)
    parts = PartList("stroller")
    parts.add("frame", None, _frame(d))
    _wheels(parts, d, v)
    back = rng.uniform(0.08, 0.15) if v["handle"] == "swept" else 0.0
    parts.add("handle", "grasping", push_handle(d.fx, d.yh, d.zh, rng.uniform(0.03, 0.06),
                                                back, d.tr))
    if v["carrier"] == "seat":
        host, tilt, thick, low = _seat(parts, rng, d, v)
    else:
        host, tilt, thick, low = _bassinet(parts, rng, d)
    if v["canopy"]:
        _canopy(parts, rng, d, host, tilt, thick)
    if v["basket"]:
        _basket(parts, rng, d, low)
    return parts.build(shape_id, v)
