"""Procedural beds.

Structural variants, stored in ``meta["variant"]``:

- ``base``: ``legs`` (the frame on four legs, six on double beds) | ``floor``
  (a platform frame down to the floor);
- ``frame``: ``box`` (one closed frame box) | ``rails`` (side and end rails with
  slats between them; on legs only);
- ``width``: ``single`` | ``double``;
- ``headboard``: ``floor`` (standing on the floor) | ``frame`` (fixed to the
  frame's head end, its bottom level with the frame's);
- ``footboard``: ``none`` | ``floor`` | ``frame``;
- ``pillows``: 0 | 1 | 2 (two only on double beds).

Labels: mattress ``lying``; legs ``support``; the platform frame ``support``
when it stands on the floor, else ``None``; rails, slats, headboard,
footboard and pillows ``None``.
"""

from __future__ import annotations

from types import SimpleNamespace

from .furniture_parts import PartList, four_legs, leg, mirror_x, slatted_panel, union
from .primitives import box


def _variant(rng):
    """Draw the structural choices."""
    base = str(rng.choice(("legs", "floor"), p=[0.65, 0.35]))
    width = str(rng.choice(("single", "double")))
    return {"base": base,
            "frame": str(rng.choice(("box", "rails"))) if base == "legs" else "box",
            "width": width,
            "headboard": str(rng.choice(("floor", "frame"))),
            "footboard": str(rng.choice(("none", "floor", "frame"), p=[0.5, 0.25, 0.25])),
            "pillows": int(rng.integers(0, 3 if width == "double" else 2))}


def _dims(rng, v):
    """Draw the continuous sizes (metres)."""
    on_legs = v["base"] == "legs"
    d = SimpleNamespace(
        W=rng.uniform(0.9, 1.0) if v["width"] == "single" else rng.uniform(1.4, 1.8),
        L=rng.uniform(1.9, 2.1), mt=rng.uniform(0.15, 0.25), margin=rng.uniform(0.0, 0.04),
        lh=rng.uniform(0.1, 0.3) if on_legs else 0.0,
        ft=rng.uniform(0.1, 0.2) if on_legs else rng.uniform(0.25, 0.4),
        leg=rng.uniform(0.05, 0.08), board=rng.uniform(0.03, 0.07))
    d.hx = d.W / 2 + d.margin  # half width of the frame
    d.hy = d.L / 2 + d.margin  # half length of the frame
    d.ztop = d.lh + d.ft  # top of the frame, under the mattress
    return d


def _legs(parts, d, v):
    a, b = d.hx - d.leg / 2, d.hy - d.leg / 2
    legs = four_legs(a, b, 0.0, d.lh, d.leg)
    if v["width"] == "double":
        legs += [leg(0.0, y, 0.0, d.lh, d.leg) for y in (-b, b)]
    parts.add_group("leg", "support", legs, "legs")


def _rails(parts, rng, d):
    """Side and end rails around the slats, all topped at the frame's top."""
    rw = rng.uniform(0.03, 0.05)
    lo, hi = d.lh, d.ztop
    side = box((d.hx - rw, -d.hy, lo), (d.hx, d.hy, hi))
    parts.add_group("rail", None, [mirror_x(side), side], "rails_side")
    ends = [box((-d.hx + rw, -d.hy, lo), (d.hx - rw, -d.hy + rw, hi)),
            box((-d.hx + rw, d.hy - rw, lo), (d.hx - rw, d.hy, hi))]
    parts.add_group("rail", None, ends, "rails_end")
    count = int(rng.integers(10, 17))
    slat_t = rng.uniform(0.018, 0.025)
    slats = slatted_panel((-d.hx + rw, -d.hy + rw, hi - slat_t), (d.hx - rw, d.hy - rw, hi),
                          count, rng.uniform(0.05, 0.08), "y")
    parts.add("slat", None, union(slats))


def _board(d, y_in, y_out, top, to_floor):
    """A head- or footboard between ``y_in`` (against the frame) and ``y_out``."""
    lo_y, hi_y = min(y_in, y_out), max(y_in, y_out)
    return box((-d.hx, lo_y, 0.0 if to_floor else d.lh), (d.hx, hi_y, top))


def _pillows(parts, rng, d, v):
    count = v["pillows"]
    if count == 0:
        return
    z = d.ztop + d.mt
    depth, thick = rng.uniform(0.3, 0.4), rng.uniform(0.08, 0.14)
    gap = rng.uniform(0.04, 0.12)
    w = min(rng.uniform(0.5, 0.7), (d.W - (count + 1) * gap) / count)
    y1 = d.L / 2 - rng.uniform(0.03, 0.08)
    xs = [0.0] if count == 1 else [-(w + gap) / 2, (w + gap) / 2]
    pillows = [box((x - w / 2, y1 - depth, z), (x + w / 2, y1, z + thick)) for x in xs]
    parts.add_group("pillow", None, pillows, "pillows")


def generate(rng, shape_id):
    """Draw one bed (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng)
    d = _dims(rng, v)
    parts = PartList("bed")
    parts.add("mattress", "lying", box((-d.W / 2, -d.L / 2, d.ztop),
                                       (d.W / 2, d.L / 2, d.ztop + d.mt)))
    if v["frame"] == "box":
        parts.add("frame", "support" if v["base"] == "floor" else None,
                  box((-d.hx, -d.hy, d.lh), (d.hx, d.hy, d.ztop)))
    else:
        _rails(parts, rng, d)
    if v["base"] == "legs":
        _legs(parts, d, v)
    head_top = d.ztop + d.mt + rng.uniform(0.3, 0.7)
    parts.add("headboard", None, _board(d, d.hy, d.hy + d.board, head_top,
                                        v["headboard"] == "floor"))
    if v["footboard"] != "none":
        foot_top = d.ztop + rng.uniform(0.1, d.mt + 0.3)
        parts.add("footboard", None, _board(d, -d.hy, -d.hy - d.board, foot_top,
                                            v["footboard"] == "floor"))
    _pillows(parts, rng, d, v)
    return parts.build(shape_id, v)
