"""Procedural coat stands.

Structural variants, stored in ``meta["variant"]``:

- ``type``: ``pole`` (a central pole with 3-6 hooks near its top) | ``rack`` (two
  poles on feet joined by a top rail with hooks);
- ``base`` (pole): ``cross`` (four legs on the floor round a hub) | ``disc`` (a
  round base plate) | ``tripod`` (three splayed legs under a raised hub);
- ``rows`` (pole): 1 | 2 rings of hooks;
- ``finial`` (pole): true | false (a cap on top of the pole);
- ``shoe_shelf``, ``hat_shelf`` (rack): true | false (a low board between the
  poles; a board on top of the poles).

Labels: hooks ``hanging``; shelf boards ``placement``; base, hub and legs
``support``; poles, rail and finial ``None``.
"""

from __future__ import annotations

import numpy as np

from .furniture_parts import PartList, mirror_x, splayed_leg
from .primitives import box, cylinder
from .storage_parts import j_hook


def _variant(rng):
    """Draw the structural choices."""
    if rng.random() < 0.7:
        return {"type": "pole", "base": str(rng.choice(("cross", "disc", "tripod"))),
                "rows": int(rng.integers(1, 3)), "finial": bool(rng.random() < 0.6)}
    return {"type": "rack", "shoe_shelf": bool(rng.random() < 0.5),
            "hat_shelf": bool(rng.random() < 0.4)}


def _base(parts, rng, base, r_pole):
    """What the pole stands on (``support``); returns the height of its top."""
    if base == "disc":
        h = rng.uniform(0.02, 0.04)
        parts.add("base", "support", cylinder((0, 0, 0), (0, 0, h), rng.uniform(0.17, 0.25), 32))
        return h
    hub = rng.uniform(r_pole + 0.01, r_pole + 0.025)
    if base == "cross":
        h = rng.uniform(0.03, 0.05)
        reach = rng.uniform(0.22, 0.3)
        w = rng.uniform(0.03, min(0.05, 2 * hub))
        parts.add("base", "support", box((-hub, -hub, 0), (hub, hub, h)))
        leg = box((hub, -w / 2, 0), (reach, w / 2, h))
        side = box((-w / 2, hub, 0), (w / 2, reach, h))
        flip = side.copy()
        flip.apply_transform(np.diag([1.0, -1.0, 1.0, 1.0]))
        parts.add_group("leg", "support", [leg, mirror_x(leg), side, flip], "legs")
        return h
    h, z = rng.uniform(0.06, 0.1), rng.uniform(0.25, 0.4)
    parts.add("base", "support", cylinder((0, 0, z - h), (0, 0, z), hub + 0.02, 24))
    reach, r = rng.uniform(0.25, 0.32), rng.uniform(0.012, 0.018)
    ang = np.pi / 2 + 2 * np.pi * np.arange(3) / 3
    inner = hub + 0.02 - r - 0.003
    legs = [splayed_leg(inner * np.array([np.cos(a), np.sin(a)]),
                        reach * np.array([np.cos(a), np.sin(a)]), 0.0, z - h, r) for a in ang]
    parts.add_group("leg", "support", legs, "legs")
    return z


def _pole(parts, rng, v):
    r = rng.uniform(0.015, 0.025)
    height = rng.uniform(1.6, 1.9)
    z0 = _base(parts, rng, v["base"], r)
    parts.add("pole", None, cylinder((0, 0, z0), (0, 0, height), r, 24))
    if v["finial"]:
        parts.add("top", None, cylinder((0, 0, height), (0, 0, height + rng.uniform(0.02, 0.05)),
                                        r * rng.uniform(1.3, 1.8), 24))
    count = int(rng.integers(3, 7))
    rise = rng.uniform(0.08, 0.13)
    rad = rng.uniform(0.006, 0.009)
    sink = min(0.0015, (r - np.sqrt(r * r - rad * rad)) / 2)
    for row in range(v["rows"]):
        z = height - 0.06 - row * rng.uniform(0.12, 0.2)
        turn = row * np.pi / count
        hooks = []
        for k in range(count):
            a = turn + 2 * np.pi * k / count
            out = np.array([np.cos(a), np.sin(a), 0.0])
            hooks.append(j_hook(out * (r - sink) + (0, 0, z), out, rise, rad))
        parts.add_group("hook", "hanging", hooks, f"hooks_{row}")


def _rack(parts, rng, v):
    width, depth = rng.uniform(0.8, 1.4), rng.uniform(0.35, 0.5)
    height = rng.uniform(1.5, 1.8)
    p, fh = rng.uniform(0.03, 0.045), rng.uniform(0.025, 0.04)
    x = width / 2 - p
    foot = box((x, -depth / 2, 0), (width / 2, depth / 2, fh))
    pole = box((x, -p / 2, fh), (width / 2, p / 2, height))
    parts.add_group("leg", "support", [mirror_x(foot), foot], "legs")
    parts.add_group("pole", None, [mirror_x(pole), pole], "poles")
    rh = rng.uniform(0.03, 0.05)
    z_rail = height - rng.uniform(0.06, 0.12) if v["hat_shelf"] else height - rng.uniform(0.0, 0.1)
    parts.add("rail", None, box((-x, -p / 2, z_rail - rh), (x, p / 2, z_rail)))
    count = int(rng.integers(3, 7))
    rise = rng.uniform(0.05, 0.08)
    hooks = [j_hook((hx, -p / 2, z_rail - rh / 2), (0, -1, 0), rise, rng.uniform(0.006, 0.008))
             for hx in np.linspace(-x, x, count + 2)[1:-1]]
    parts.add_group("hook", "hanging", hooks, "hooks")
    if v["shoe_shelf"]:
        z = rng.uniform(0.12, 0.3)
        parts.add("shelf_board", "placement", box((-x, -depth / 2 + 0.03, z),
                                                  (x, depth / 2 - 0.03, z + 0.02)))
    if v["hat_shelf"]:
        over = rng.uniform(0.0, 0.05)
        parts.add("shelf_board", "placement",
                  box((-width / 2 - over, -depth / 2 + 0.05, height),
                      (width / 2 + over, depth / 2 - 0.05, height + 0.02)))


def generate(rng, shape_id):
    """Draw one coat stand (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng)
    parts = PartList("coat_stand")
    (_pole if v["type"] == "pole" else _rack)(parts, rng, v)
    return parts.build(shape_id, v)
