"""Procedural shelves.

Structural variants, stored in ``meta["variant"]``:

- ``type``: ``bookcase`` (two side panels, a top, a bottom and 3-6 shelf
  boards) | ``frame`` (four corner posts with boards between them) |
  ``ladder`` (trapezoid side panels, boards that get shallower upwards) |
  ``low`` (a low, wide case of 2-4 open columns);
- ``base`` (bookcase, low): ``kick`` (a kick board under a raised bottom) |
  ``floor`` (the bottom board on the floor) | ``legs`` (four short legs);
- ``back``: true | false (a back panel; bookcase, frame, low);
- ``dividers`` (bookcase): ``none`` | ``columns`` (full-height dividers) |
  ``rows`` (short dividers between some shelf boards);
- ``top`` (bookcase, low): ``inset`` (between the sides) | ``over`` (on the sides);
- ``boards``: number of shelf boards between bottom and top.

Labels: top, bottom and shelf boards ``placement``; side panels and posts that
stand on the floor, legs and the kick board ``support``; back panels, dividers and
side panels on legs ``None``.

The first shelf of every library (``shelf_0000``), the default parent, is a
classic bookcase: four shelf boards, a back panel and a kick board.
"""

from __future__ import annotations

import numpy as np

from .furniture_parts import PartList, hull, mirror_x
from .primitives import box
from .storage_parts import (
    Case,
    add_base,
    add_shell,
    add_zone,
    base_height,
    even_heights,
    split_columns,
)

TYPES = ("bookcase", "frame", "ladder", "low")
BASES = ("kick", "floor", "legs")


def _variant(rng, shape_id):
    """Draw the structural choices; the library's first shelf is the classic bookcase."""
    if shape_id.endswith("_0000"):
        return {"type": "bookcase", "base": "kick", "back": True, "dividers": "none",
                "top": "inset", "boards": 4}
    kind = str(rng.choice(TYPES, p=[0.4, 0.2, 0.2, 0.2]))
    v = {"type": kind}
    if kind in ("bookcase", "low"):
        v["base"] = str(rng.choice(BASES))
        v["top"] = str(rng.choice(("inset", "over")))
    if kind != "ladder":
        v["back"] = bool(rng.random() < 0.6)
    if kind == "bookcase":
        v["dividers"] = str(rng.choice(("none", "columns", "rows"), p=[0.5, 0.25, 0.25]))
        v["boards"] = int(rng.integers(3, 7))
    elif kind == "frame":
        v["boards"] = int(rng.integers(1, 4))
    elif kind == "ladder":
        v["boards"] = int(rng.integers(2, 5))
    else:
        v["boards"] = int(rng.integers(0, 2))
    return v


def _bookcase(parts, rng, v):
    n = v["boards"]
    cols = {"none": 1, "rows": 1, "columns": int(rng.integers(2, 4))}[v["dividers"]]
    t = rng.uniform(0.016, 0.025)
    gap = rng.uniform(0.26, 0.36)
    z0 = base_height(rng, v["base"])
    gap = min(gap, (2.05 - z0 - (n + 2) * t) / (n + 1))  # at most about 2 m tall
    case = Case(W=cols * rng.uniform(0.4, 0.5) if cols > 1 else rng.uniform(0.6, 0.95),
                D=rng.uniform(0.25, 0.4), z0=z0, H=(n + 1) * gap + (n + 2) * t, t=t,
                back=rng.uniform(0.01, 0.014) if v["back"] else 0.0)
    side_z0 = add_base(parts, rng, case, v["base"])
    add_shell(parts, case, side_z0, None if v["top"] == "inset" else 0.01)
    columns, dividers = split_columns(case, np.ones(cols))
    if dividers:
        parts.add_group("divider", None, dividers, None)
    for col in columns:
        add_zone(parts, case, col, z0, case.z_top, "open", "bottom", shelves=n)
    if v["dividers"] == "rows":
        levels = [z0 + t] + [z + t for z in even_heights(z0 + t, case.z_top, n, t)]
        tops = even_heights(z0 + t, case.z_top, n, t) + [case.z_top]
        rows = rng.choice(n + 1, size=int(rng.integers(1, 3)), replace=False)
        for i in sorted(rows):
            x = rng.uniform(-0.2, 0.2) * case.W
            parts.add("divider", None, box((x - t / 2, case.y_front, levels[i]),
                                           (x + t / 2, case.y_back, tops[i])))


def _low(parts, rng, v):
    t = rng.uniform(0.016, 0.025)
    z0 = base_height(rng, v["base"])
    height = rng.uniform(0.45, 0.85)
    case = Case(W=rng.uniform(0.9, 1.6), D=rng.uniform(0.3, 0.45), z0=z0, H=height - z0, t=t,
                back=rng.uniform(0.01, 0.014) if v["back"] else 0.0)
    side_z0 = add_base(parts, rng, case, v["base"])
    add_shell(parts, case, side_z0, None if v["top"] == "inset" else 0.01)
    cols = int(np.clip(round(case.W / rng.uniform(0.35, 0.5)), 2, 4))
    columns, dividers = split_columns(case, np.ones(cols))
    parts.add_group("divider", None, dividers, None)
    for col in columns:
        add_zone(parts, case, col, z0, case.z_top, "open", "bottom", shelves=v["boards"])


def _frame(parts, rng, v):
    W, D = rng.uniform(0.6, 1.2), rng.uniform(0.3, 0.5)
    H = rng.uniform(1.2, 1.9)
    p = rng.uniform(0.025, 0.04)
    t = rng.uniform(0.015, 0.03)
    zb = rng.uniform(0.03, 0.15)
    back = rng.uniform(0.01, 0.014) if v["back"] else 0.0
    x = W / 2 - p
    post = box((x, -D / 2, 0.0), (W / 2, -D / 2 + p, H))
    posts = [post, mirror_x(post)]
    posts += [m.copy() for m in posts]
    for m in posts[2:]:
        m.apply_translation((0.0, D - p, 0.0))
    parts.add_group("post", "support", posts, "posts")
    yb = D / 2 - back
    parts.add("bottom", "placement", box((-x, -D / 2, zb), (x, yb, zb + t)))
    parts.add("top", "placement", box((-x, -D / 2, H - t), (x, yb, H)))
    boards = [box((-x, -D / 2, z), (x, yb, z + t)) for z in even_heights(zb + t, H - t,
                                                                       v["boards"], t)]
    parts.add_group("shelf_board", "placement", boards, None)
    if back:
        parts.add("back_panel", None, box((-x, yb, zb), (x, D / 2, H)))


def _ladder(parts, rng, v):
    W = rng.uniform(0.5, 0.9)
    deep, shallow = rng.uniform(0.35, 0.5), rng.uniform(0.15, 0.25)
    H = rng.uniform(1.2, 1.8)
    ts, t = rng.uniform(0.02, 0.03), rng.uniform(0.016, 0.025)
    back = deep / 2

    def front(z):
        return back - deep + (deep - shallow) * z / H

    x = W / 2 - ts
    yz = [(back - deep, 0.0), (back, 0.0), (back, H), (back - shallow, H)]
    side = hull([(xx, y, z) for xx in (x, W / 2) for y, z in yz])
    parts.add_group("side_panel", "support", [mirror_x(side), side], "side_panels")
    zb = rng.uniform(0.02, 0.1)
    parts.add("bottom", "placement", box((-x, front(zb + t), zb), (x, back, zb + t)))
    parts.add("top", "placement", box((-x, front(H), H - t), (x, back, H)))
    boards = [box((-x, front(z + t), z), (x, back, z + t))
              for z in even_heights(zb + t, H - t, v["boards"], t)]
    parts.add_group("shelf_board", "placement", boards, None)


_TYPE = {"bookcase": _bookcase, "frame": _frame, "ladder": _ladder, "low": _low}


def generate(rng, shape_id):
    """Draw one shelf (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng, shape_id)
    parts = PartList("shelf")
    _TYPE[v["type"]](parts, rng, v)
    return parts.build(shape_id, v)
