"""Procedural sofas.

Structural variants, stored in ``meta["variant"]``:

- ``base``: ``legs`` (a base box on short legs) | ``floor`` (the base box on the floor);
- ``seats``: 1 | 2 | 3 seat cushions side by side on the base;
- ``arms``: true | false (an arm box on the base at each end, beside the cushions);
- ``back_cushions``: true | false (one back cushion over each seat cushion,
  leaning on the back);
- ``legs``: ``round`` | ``square`` | ``none``.

The back stands on the base behind the seat cushions, between the arms.

Labels: seat cushions ``sitting``; back and back cushions ``leaning``; legs
``support``; the base ``support`` when it stands on the floor, else ``None``;
arms ``None``.
"""

from __future__ import annotations

from types import SimpleNamespace

from .furniture_parts import PartList, leg, mirror_x
from .primitives import box


def _variant(rng):
    """Draw the structural choices."""
    on_legs = bool(rng.random() < 0.6)
    seats = int(rng.integers(1, 4))
    return {"base": "legs" if on_legs else "floor", "seats": seats,
            "arms": bool(rng.random() < (0.9 if seats == 1 else 0.7)),
            "back_cushions": bool(rng.random() < 0.5),
            "legs": str(rng.choice(("round", "square"))) if on_legs else "none"}


def _dims(rng, v):
    """Draw the continuous sizes (metres)."""
    single = v["seats"] == 1
    d = SimpleNamespace(
        cw=rng.uniform(0.55, 0.7) if single else rng.uniform(0.5, 0.65),
        D=rng.uniform(0.8, 0.95), H=rng.uniform(0.42, 0.48), ct=rng.uniform(0.12, 0.2),
        arm_w=rng.uniform(0.1, 0.25) if v["arms"] else 0.0, arm_h=rng.uniform(0.58, 0.68),
        back_t=rng.uniform(0.15, 0.25), top=rng.uniform(0.75, 0.95),
        leg=rng.uniform(0.04, 0.06))
    d.zb = d.H - d.ct  # top of the base box
    d.lh = min(rng.uniform(0.05, 0.15), d.zb - 0.1) if v["base"] == "legs" else 0.0
    d.half_in = v["seats"] * d.cw / 2  # half width of the cushions
    d.half = d.half_in + d.arm_w  # half width of the base
    return d


def _legs(parts, d, v):
    inset = d.leg / 2 + 0.03
    xs = [-d.half + inset, d.half - inset]
    if v["seats"] == 3:
        xs.insert(1, 0.0)
    y = d.D / 2 - inset
    legs = [leg(x, sy * y, 0.0, d.lh, d.leg, v["legs"] == "round") for sy in (-1, 1) for x in xs]
    parts.add_group("leg", "support", legs, "legs")


def _cushions(parts, rng, d, v):
    n = v["seats"]
    y_back = d.D / 2 - d.back_t
    xs = [-d.half_in + i * d.cw for i in range(n + 1)]
    seats = [box((x0, -d.D / 2, d.zb), (x1, y_back, d.H)) for x0, x1 in zip(xs, xs[1:])]
    parts.add_group("cushion", "sitting", seats, "seat_cushions")
    if v["back_cushions"]:
        depth = rng.uniform(0.12, 0.2)
        top = d.top - rng.uniform(0.0, 0.06)
        backs = [box((x0, y_back - depth, d.H), (x1, y_back, top)) for x0, x1 in zip(xs, xs[1:])]
        parts.add_group("cushion", "leaning", backs, "back_cushions")


def generate(rng, shape_id):
    """Draw one sofa (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng)
    d = _dims(rng, v)
    parts = PartList("sofa")
    parts.add("base", "support" if v["base"] == "floor" else None,
              box((-d.half, -d.D / 2, d.lh), (d.half, d.D / 2, d.zb)))
    if v["base"] == "legs":
        _legs(parts, d, v)
    _cushions(parts, rng, d, v)
    parts.add("back", "leaning", box((-d.half_in, d.D / 2 - d.back_t, d.zb),
                                     (d.half_in, d.D / 2, d.top)))
    if v["arms"]:
        arm = box((d.half_in, -d.D / 2, d.zb), (d.half, d.D / 2, d.arm_h))
        parts.add_group("arm", None, [mirror_x(arm), arm], "arms")
    return parts.build(shape_id, v)
