"""Procedural carts: a wheeled frame with four corner posts, a push handle at the back.

Structural variants, stored in ``meta["variant"]``:

- ``wheels``: ``casters4`` (four fork casters) | ``axle_casters`` (two big rear
  wheels on an axle, two front casters) | ``tricycle`` (two rear wheels on an
  axle, one front caster);
- ``top``: ``wire`` (a wire box basket) | ``tub`` (a deep, solid-walled tub) |
  ``board`` (an open shelf board);
- ``shelves``: 0-2 open shelf boards below the top;
- ``handle``: ``upright`` (straight up from the rear posts) | ``swept`` (bent
  back towards the user);
- ``hooks``: 0-2 hooks on the back of the rear posts.

Labels: basket and tub ``storage``; shelf boards ``placement``; push handle
``grasping``; wheels ``rolling``; hooks ``hanging``; frame, posts, axle and
caster forks (``axle``) ``None``.

The first cart of every library (``cart_0000``), the default parent, is a
classic shopping cart: a wire basket over a lower tray, four casters, a swept
handle.
"""

from __future__ import annotations

from types import SimpleNamespace

from .furniture_parts import PartList, mirror_x, union
from .primitives import box, wheel
from .storage_parts import (
    even_heights,
    fork_caster,
    fork_height,
    j_hook,
    open_box,
    push_handle,
    wire_box,
)

WHEELS = ("casters4", "axle_casters", "tricycle")
TOPS = ("wire", "tub", "board")


def _variant(rng, shape_id):
    """Draw the structural choices; the library's first cart is the classic shopping cart."""
    if shape_id.endswith("_0000"):
        return {"wheels": "casters4", "top": "wire", "shelves": 1, "handle": "swept",
                "hooks": 0}
    top = str(rng.choice(TOPS))
    return {"wheels": str(rng.choice(WHEELS)), "top": top,
            "shelves": int(rng.integers(1 if top == "board" else 0, 3)),
            "handle": str(rng.choice(("upright", "swept"))), "hooks": int(rng.integers(0, 3))}


def _dims(rng, v):
    """Draw the sizes (metres)."""
    rc = rng.uniform(0.04, 0.065)
    axle = rng.uniform(0.02, 0.03)
    hc = fork_height(rc)
    if v["wheels"] == "casters4":
        rw, zc = rc, hc + rng.uniform(0.0, 0.08)
    else:
        rw = rng.uniform(max(0.08, hc - axle / 2), 0.15)
        zc = rw + axle / 2
    top_z = rng.uniform(0.45, 0.6) if v["top"] != "board" else rng.uniform(0.7, 0.9)
    return SimpleNamespace(W=rng.uniform(0.45, 0.6), D=rng.uniform(0.6, 0.95),
                           p=rng.uniform(0.02, 0.03), rc=rc, wc=rng.uniform(0.025, 0.04),
                           rw=rw, ww=rng.uniform(0.03, 0.05), axle=axle, zc=zc, top_z=top_z,
                           depth=rng.uniform(0.25, 0.4), t=rng.uniform(0.018, 0.03))


def _wheels(parts, d, v):
    """Wheels, caster forks and the rear axle under the frame (whose underside is ``d.zc``)."""
    xp, yf, yr = d.W / 2 - d.p / 2, -d.D / 2 + d.p / 2, d.D / 2 - d.p / 2
    if v["wheels"] == "casters4":
        spots = [(sx * xp, y) for y in (yf, yr) for sx in (-1, 1)]
    elif v["wheels"] == "axle_casters":
        spots = [(-xp, yf), (xp, yf)]
    else:
        spots = [(0.0, yf)]
    casters = [fork_caster(x, y, d.rc, d.wc, d.zc) for x, y in spots]
    group = "casters" if len(casters) > 1 else None
    parts.add_group("wheel", "rolling", [w for w, _ in casters], group and "wheels_casters")
    parts.add_group("axle", None, [f for _, f in casters], group)
    if v["wheels"] == "casters4":
        return
    reach = d.W / 2 + 0.015
    a = d.axle / 2
    parts.add("axle", None, box((-reach, yr - a, d.rw - a), (reach, yr + a, d.zc)))
    rear = wheel((reach + d.ww / 2, yr, d.rw), d.rw, d.ww, "x")
    parts.add_group("wheel", "rolling", [mirror_x(rear), rear], "wheels_rear")


def _frame(parts, d):
    """The base frame: four rails round the plan, on top of the wheels."""
    x, y, p = d.W / 2, d.D / 2, d.p
    z0, z1 = d.zc, d.zc + p
    rails = [box((-x, -y, z0), (-x + p, y, z1)), box((x - p, -y, z0), (x, y, z1)),
             box((-x + p, -y, z0), (x - p, -y + p, z1)), box((-x + p, y - p, z0), (x - p, y, z1))]
    parts.add("frame", None, union(rails))


def _posts(parts, d, front_top, rear_top):
    """Corner posts standing on the frame: the front ones to the top level, the rear ones higher."""
    x, y, p = d.W / 2, d.D / 2, d.p
    z = d.zc + p
    front = box((x - p, -y, z), (x, -y + p, front_top))
    rear = box((x - p, y - p, z), (x, y, rear_top))
    parts.add_group("post", None, [mirror_x(front), front], "posts_front")
    parts.add_group("post", None, [mirror_x(rear), rear], "posts_rear")


def _top(parts, rng, d, v):
    """The top level between the posts; returns the height of its top."""
    x, y = d.W / 2 - d.p, d.D / 2
    z = d.top_z
    if v["top"] == "board":
        parts.add("shelf_board", "placement", box((-x, -y, z), (x, y, z + d.t)))
        return z + d.t
    top = z + d.depth
    if v["top"] == "wire":
        parts.add("basket", "storage", wire_box((-x, -y, z), (x, y, top),
                                                rng.uniform(0.005, 0.007), rng.uniform(0.04, 0.06)))
    else:
        wall = rng.uniform(0.01, 0.015)
        floor, walls = open_box((-x, -y, z), (x, y, top), wall, wall)
        parts.add("basket", "storage", union([floor] + walls))
    return top


def _shelves(parts, d, v):
    """Open shelf boards between the frame and the top level, the lowest on the frame."""
    x, y = d.W / 2 - d.p, d.D / 2
    lo = d.zc + d.p
    count = v["shelves"]
    heights = [lo] + even_heights(lo + d.t, d.top_z, count - 1, d.t) if count else []
    boards = [box((-x, -y, z), (x, y, z + d.t)) for z in heights]
    parts.add_group("shelf_board", "placement", boards, None)


def _handle(parts, rng, d, v, z0):
    """The push handle, standing on the rear posts' tops at ``z0``."""
    back = rng.uniform(0.08, 0.15) if v["handle"] == "swept" else 0.0
    parts.add("handle", "grasping", push_handle(d.W / 2 - d.p / 2, d.D / 2 - d.p / 2, z0,
                                                rng.uniform(0.04, 0.1), back,
                                                min(0.014, 0.5 * d.p)))


def _hooks(parts, rng, d, v, z_lo, z_hi):
    """Hooks on the back faces of the rear posts."""
    if not v["hooks"]:
        return
    xp = d.W / 2 - d.p / 2
    z = rng.uniform(z_lo + 0.05, z_hi - 0.05)
    rise = rng.uniform(0.03, 0.05)
    hooks = [j_hook((sx * xp, d.D / 2, z), (0, 1, 0), rise, 0.005)
             for sx in ((1,) if v["hooks"] == 1 else (-1, 1))]
    parts.add_group("hook", "hanging", hooks, "hooks")


def generate(rng, shape_id):
    """Draw one cart (the contract: :func:`fame.library.generate`)."""
    v = _variant(rng, shape_id)
    d = _dims(rng, v)
    parts = PartList("cart")
    _wheels(parts, d, v)
    _frame(parts, d)
    top = _top(parts, rng, d, v)
    _shelves(parts, d, v)
    rear_top = top + rng.uniform(0.05, 0.2)
    _posts(parts, d, top, rear_top)
    _handle(parts, rng, d, v, rear_top)
    _hooks(parts, rng, d, v, d.zc + d.p, d.top_z)
    return parts.build(shape_id, v)
