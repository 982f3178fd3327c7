"""Procedural desks.

Structural variants, stored in ``meta["variant"]``:

- ``base``: ``four_legs`` | ``one_unit`` (a drawer unit standing on the floor
  under one side of the top, two legs on the other side) | ``two_units`` (a
  drawer unit under each side) | ``panels`` (two side panels and a back, or
  modesty, panel between them);
- ``unit_side``: ``left`` | ``right`` | ``both`` | ``none``;
- ``drawers``: 0 to 3 drawers per unit (a unit is a carcass with 1-3 drawers,
  each with a handle);
- ``handles``: ``bar`` | ``knob``;
- ``center_drawer``: true | false (a shallow drawer under the middle of the top);
- ``apron``: true | false (four legs: boards at the back and the sides under the top).

Labels: top ``placement``; legs, drawer units and side panels ``support``;
drawers ``storage``; handles ``grasping``; back panel and aprons ``None``.
"""

from __future__ import annotations

from types import SimpleNamespace

from .furniture_parts import PartList, drawer_unit, drawer_with_handle, leg, mirror_x
from .primitives import box


def _variant(rng):
    """Draw the structural choices."""
    base = str(rng.choice(("four_legs", "one_unit", "two_units", "panels")))
    side = {"one_unit": str(rng.choice(("left", "right"))), "two_units": "both"}.get(base, "none")
    return {"base": base, "unit_side": side,
            "drawers": int(rng.choice((1, 2, 3), p=[0.2, 0.4, 0.4])) if side != "none" else 0,
            "handles": str(rng.choice(("bar", "knob"))),
            "center_drawer": base != "one_unit" and bool(rng.random() < 0.4),
            "apron": base == "four_legs" and bool(rng.random() < 0.5)}


def _dims(rng, v):
    """Draw the continuous sizes (metres); two drawer units need a wider top."""
    wide = v["base"] == "two_units"
    d = SimpleNamespace(H=rng.uniform(0.72, 0.76), tt=rng.uniform(0.025, 0.04),
                        hx=rng.uniform(0.72, 0.85) if wide else rng.uniform(0.5, 0.8),
                        hy=rng.uniform(0.275, 0.375),
                        leg=rng.uniform(0.04, 0.06), inset=rng.uniform(0.0, 0.04))
    d.zb = d.H - d.tt  # underside of the top
    return d


def _units(parts, rng, d, v):
    """Drawer units under the chosen side(s); returns the inner x of the right-hand unit."""
    width = rng.uniform(0.36, 0.46)
    y0 = -d.hy + rng.uniform(0.0, 0.04)
    y1 = d.hy - rng.uniform(0.0, 0.04)
    x1 = d.hx - rng.uniform(0.0, 0.03)
    carcass, drawers, handles = drawer_unit((x1 - width, y0, 0.0), (x1, y1, d.zb),
                                            v["drawers"], style=v["handles"])
    units = {"right": [(carcass, drawers, handles)]}
    if v["unit_side"] != "right":
        units["left"] = [(mirror_x(carcass), [mirror_x(m) for m in drawers],
                          [mirror_x(m) for m in handles])]
    chosen = units["left"] + units["right"] if v["unit_side"] == "both" else units[v["unit_side"]]
    parts.add_group("drawer_unit", "support", [u[0] for u in chosen], "drawer_units")
    parts.add_group("drawer", "storage", [m for u in chosen for m in u[1]], "drawers")
    parts.add_group("handle", "grasping", [m for u in chosen for m in u[2]], "handles")
    return x1 - width


def _legs(parts, d, v):
    a = d.hx - d.inset - d.leg / 2
    b = d.hy - d.inset - d.leg / 2
    xs = {"none": (-a, a), "left": (a,), "right": (-a,)}[v["unit_side"]]
    legs = [leg(x, y, 0.0, d.zb, d.leg) for y in (-b, b) for x in xs]
    parts.add_group("leg", "support", legs, "legs")
    return a, b


def _aprons(parts, rng, d, a, b):
    """Boards under the top at the back and the sides, flush with the legs' outer faces."""
    h = d.leg / 2
    height, thick = rng.uniform(0.08, 0.15), rng.uniform(0.018, 0.025)
    z0 = d.zb - height
    parts.add("apron", None, box((-(a - h), b + h - thick, z0), (a - h, b + h, d.zb)))
    side = box((a + h - thick, -(b - h), z0), (a + h, b - h, d.zb))
    parts.add_group("apron", None, [mirror_x(side), side], "aprons_side")


def _panels(parts, rng, d):
    """Side panels and a back panel; returns the panels' inner x."""
    thick = rng.uniform(0.025, 0.04)
    x = d.hx - d.inset - thick
    y0, y1 = -d.hy + rng.uniform(0.02, 0.06), d.hy - rng.uniform(0.0, 0.03)
    panel = box((x, y0, 0.0), (x + thick, y1, d.zb))
    parts.add_group("side_panel", "support", [mirror_x(panel), panel], "side_panels")
    back_t = rng.uniform(0.015, 0.025)
    yb = y1 - rng.uniform(0.0, 0.05)
    parts.add("back_panel", None, box((-x, yb - back_t, d.zb - rng.uniform(0.3, 0.5)),
                                      (x, yb, d.zb)))
    return x


def _center_drawer(parts, rng, d, v, half_free):
    """A shallow drawer hanging under the middle of the top, with its handle."""
    w = min(rng.uniform(0.4, 0.6), 2 * half_free - 0.1)
    y0 = -d.hy + rng.uniform(0.03, 0.06)
    lo = (-w / 2, y0, d.zb - rng.uniform(0.08, 0.12))
    hi = (w / 2, y0 + min(rng.uniform(0.35, 0.45), 2 * d.hy - 0.2), d.zb)
    drawer, handle = drawer_with_handle(lo, hi, v["handles"])
    parts.add("drawer", "storage", drawer)
    parts.add("handle", "grasping", handle)


def generate(rng, shape_id):
    """Draw one desk (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng)
    d = _dims(rng, v)
    parts = PartList("desk")
    parts.add("top", "placement", box((-d.hx, -d.hy, d.zb), (d.hx, d.hy, d.H)))
    if v["base"] == "panels":
        half_free = _panels(parts, rng, d)
    if v["unit_side"] != "none":
        half_free = _units(parts, rng, d, v)
    if v["base"] in ("four_legs", "one_unit"):
        a, b = _legs(parts, d, v)
        if v["apron"]:
            _aprons(parts, rng, d, a, b)
        if v["base"] == "four_legs":
            half_free = a - d.leg / 2
    if v["center_drawer"]:
        _center_drawer(parts, rng, d, v, half_free)
    return parts.build(shape_id, v)
