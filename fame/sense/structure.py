"""One structure per piece: a piece of furniture stands on one set of legs, wheels or
panels, and is not two objects in one place.

Each original shape an offspring's parts came from (``meta.source``) contributes its
*stance*: the convex hull of the ground-touching points of its parts. A stance is
*full* when it spans at least :data:`FULL_STANCE` of the footprint of that origin's
parts and is not a line. Two checks:

* ``doubled_structure``: two origins have full stances and the smaller one lies, by
  at least :data:`STANCE_OVERLAP` of its area, inside the other: a second leg set
  beside the first, chair legs under a cart frame that already stands on wheels.
* ``two_objects``: two origins each stand on their own (a full stance, their stance's
  parts joined to a functional part of the same origin, and the centre of their parts
  over their stance) and their boxes share at least :data:`BOX_OVERLAP` of the smaller
  box: a whole chair inside a cabinet's frame, a cart parked in a desk's knee space, a
  stool among a bookcase's boards.

* ``unsupported_board``: a board (a part thinner in height than :data:`SLAB` of its
  smaller side) off the floor must be carried: the parts that touch it from below or
  from its sides (not those resting on it) must hold it around its middle, that is the
  footprints where they meet it must surround the middle of its footprint. A board
  touching one leg at a corner, or hanging under another board, is carried by nothing.

* ``overhanging_board``: a board (or a basket) off the floor reaches past what carries it (the
  parts under or beside it, as above) on some side by :data:`OVERHANG` metres and
  :data:`OVERHANG_SHARE` of its side more than it did in its original shape: a desk's
  top twice as deep as the shelf frame it lies on, a seat sticking out past its legs.

A shape of one origin (every parent) passes the first two, and its boards the last two.
"""

from __future__ import annotations

import networkx as nx
import numpy as np

from . import Finding
from .base import FUNCTIONAL, View

#: A stance spans at least this share of its origin's parts' footprint (box area).
FULL_STANCE = 0.2
#: Two full stances doubled: the smaller lies this much (share of its area) in the other.
STANCE_OVERLAP = 0.5
#: Two standing objects in one place: their boxes share this much of the smaller box.
BOX_OVERLAP = 0.3
#: Grid points per side of the footprint on which stance areas are measured.
GRID = 48
#: A part is a board where its height is under this share of its smaller horizontal side.
SLAB = 0.3
#: A board overhangs where it reaches past its carriers this many metres more than in its
#: source, and :data:`OVERHANG_SHARE` of its side along that axis.
OVERHANG = 0.08
#: See :data:`OVERHANG`.
OVERHANG_SHARE = 0.15


class _Hull:
    """The convex hull of 2-D points, for inside tests (``find_simplex`` >= 0 inside)."""

    def __init__(self, hull):
        self.equations = hull.equations

    def find_simplex(self, points) -> np.ndarray:
        """0 for the points inside (or on) the hull, -1 for the others."""
        pts = np.atleast_2d(points)
        inside = np.all(pts @ self.equations[:, :2].T + self.equations[:, 2] <= 1e-12, axis=1)
        out = np.where(inside, 0, -1)
        return out if np.ndim(points) > 1 else out[0]


def _hull(points):
    """The :class:`_Hull` of 2-D points, or ``None`` where they span no area."""
    from scipy.spatial import ConvexHull, QhullError

    pts = np.unique(np.round(points, 9), axis=0)
    if len(pts) < 3:
        return None
    try:
        return _Hull(ConvexHull(pts))
    except QhullError:
        return None


def stances(view: View) -> dict:
    """Origin -> its stance: ``parts`` (its ground-touching parts), ``hull`` (a
    Delaunay, or ``None``), ``area`` and ``full`` (see the module doc)."""
    lo, hi = view.bounds
    xs = np.linspace(lo[0], hi[0], GRID)
    ys = np.linspace(lo[1], hi[1], GRID)
    grid = np.stack(np.meshgrid(xs, ys, indexing="ij"), axis=-1).reshape(-1, 2)
    cell = float((hi[0] - lo[0]) * (hi[1] - lo[1])) / len(grid)
    out = {}
    for origin in sorted(set(view.origins.values())):
        parts = [p for p in view.grounded if view.origins[p] == origin]
        mine = [p for p in view.part if view.origins[p] == origin]
        if not parts:
            continue
        hull = _hull(np.concatenate([view.grounded[p] for p in parts]))
        inside = hull.find_simplex(grid) >= 0 if hull is not None else np.zeros(len(grid), bool)
        box_lo = np.min([view.boxes[p][0] for p in mine], axis=0)
        box_hi = np.max([view.boxes[p][1] for p in mine], axis=0)
        footprint = float(np.prod(box_hi[:2] - box_lo[:2])) or 1e-12
        area = float(inside.sum()) * cell
        out[origin] = {"parts": parts, "members": mine, "hull": hull, "inside": inside,
                       "area": area, "full": hull is not None and area >= FULL_STANCE * footprint,
                       "box": (box_lo, box_hi)}
    return out


def _stands_alone(view: View, stance: dict) -> bool:
    """Whether an origin's parts stand on their own: joined, within the origin, from the
    stance to a functional part, with their centre over the stance."""
    g = view.graph.subgraph(stance["members"])
    reach = set()
    for p in stance["parts"]:
        reach |= nx.node_connected_component(g, p)
    if not any(view.label(p) in FUNCTIONAL for p in reach):
        return False
    centre = np.mean([(view.boxes[p][0] + view.boxes[p][1]) / 2 for p in reach], axis=0)
    return bool(stance["hull"].find_simplex(centre[:2]) >= 0)


def _box_share(a, b) -> float:
    """The share of the smaller of boxes ``a`` and ``b`` that lies in both."""
    lo, hi = np.maximum(a[0], b[0]), np.minimum(a[1], b[1])
    common = float(np.prod(np.clip(hi - lo, 0, None)))
    smaller = min(float(np.prod(a[1] - a[0])), float(np.prod(b[1] - b[0]))) or 1e-12
    return common / smaller


def _board(view: View, pid: int) -> bool:
    """Whether part ``pid`` is a board off the floor (see :data:`SLAB`)."""
    lo, hi = view.boxes[pid]
    side = hi - lo
    return pid not in view.grounded and side[2] < SLAB * min(side[0], side[1])


def _carriers(view: View, pid: int) -> list:
    """The corners (x, y) of where the parts under or beside board ``pid`` meet its
    footprint (not those resting on it)."""
    lo, hi = view.boxes[pid]
    corners = []
    for q, (qlo, qhi) in view.boxes.items():
        if q == pid or view.box_gap(pid, q) > view.gap or qlo[2] >= hi[2] - view.gap:
            continue  # apart, or resting on it
        a = np.maximum(qlo[:2], lo[:2] - view.gap)
        b = np.minimum(qhi[:2], hi[:2] + view.gap)
        if np.all(b >= a):
            corners += [a, b, [a[0], b[1]], [b[0], a[1]]]
    return corners


def _overhang(view: View, pid: int):
    """``(4,) float``: how far board ``pid`` reaches past its carriers' corners on its
    left, right, front and back sides, or ``None`` where nothing carries it."""
    corners = _carriers(view, pid)
    if not corners:
        return None
    lo, hi = view.boxes[pid]
    c = np.array(corners, float)
    return np.clip(np.array([c[:, 0].min() - lo[0], hi[0] - c[:, 0].max(),
                             c[:, 1].min() - lo[1], hi[1] - c[:, 1].max()]), 0, None)


def overhanging(view: View) -> list:
    """``(board, side, metres past its carriers, metres in its source)`` for the boards that
    reach past what carries them more than in their original shape, scaled with the board
    (see the module doc)."""
    out = []
    for pid in view.boxes:
        source = view.source_view(view.origins[pid])
        container = view.label(pid) == "storage" and pid not in view.grounded
        if not (_board(view, pid) or container) or source is None or source is view:
            continue
        sp = view.source_parts[pid]
        now = _overhang(view, pid)
        before = _overhang(source, sp) if sp in source.boxes else None
        if now is None or before is None:
            continue
        lo, hi = view.boxes[pid]
        slo, shi = source.boxes[sp]
        size = np.repeat(hi[:2] - lo[:2], 2)
        scaled = before * size / np.maximum(np.repeat(shi[:2] - slo[:2], 2), 1e-12)
        over = now - scaled - np.maximum(OVERHANG / view.metres, OVERHANG_SHARE * size)
        k = int(np.argmax(over))
        if over[k] > 0:
            out.append((pid, ("left", "right", "front", "back")[k], float(now[k] * view.metres),
                        float(scaled[k] * view.metres)))
    return out


def unsupported(view: View, judge_sources: bool = True) -> list:
    """The boards off the floor that nothing carries (see the module doc), leaving out
    those that were so in their original shape too (drawers hung under a desk's top)."""
    out = []
    for pid, (lo, hi) in view.boxes.items():
        if not _board(view, pid) or (judge_sources and view.source_view(view.origins[pid]) is view):
            continue
        corners = _carriers(view, pid)
        middle = (lo[:2] + hi[:2]) / 2
        hull = _hull(np.array(corners)) if len(corners) >= 3 else None
        if hull is None:
            held = bool(corners) and any(np.allclose(c, middle, atol=view.gap) for c in corners)
        else:
            held = bool(hull.find_simplex(middle) >= 0) or any(
                hull.find_simplex(middle + d) >= 0 for d in
                ([view.gap, 0], [-view.gap, 0], [0, view.gap], [0, -view.gap]))
        if not held and judge_sources:
            source = view.source_view(view.origins[pid])
            if source is not None and view.source_parts[pid] in unsupported(source, False):
                held = True
        if not held:
            out.append(pid)
    return out


def check(view: View) -> list:
    """``doubled_structure``, ``two_objects``, ``unsupported_board`` and
    ``overhanging_board`` (see the module doc)."""
    st = stances(view)
    full = [o for o in st if st[o]["full"]]
    worst_doubled, worst_two = (0.0, None), (0.0, None)
    for i, a in enumerate(full):
        for b in full[i + 1:]:
            both = float((st[a]["inside"] & st[b]["inside"]).sum())
            smaller = min(st[a]["inside"].sum(), st[b]["inside"].sum()) or 1
            share = both / smaller
            if share > worst_doubled[0]:
                worst_doubled = (share, (a, b))
            if _stands_alone(view, st[a]) and _stands_alone(view, st[b]):
                boxes = _box_share(st[a]["box"], st[b]["box"])
                if boxes > worst_two[0]:
                    worst_two = (boxes, (a, b))
    out = []
    share, pair = worst_doubled
    if pair is not None and share >= STANCE_OVERLAP:
        a, b = pair
        parts = st[a]["parts"] + st[b]["parts"]
        out.append(Finding("doubled_structure", False, share, STANCE_OVERLAP,
                           f"the parts {st[a]['parts']} of {a} and {st[b]['parts']} of {b} "
                           f"each stand it on the floor, {share:.0%} of one's stance inside "
                           "the other's", parts))
    else:
        out.append(Finding("doubled_structure", True, share, STANCE_OVERLAP,
                           "one set of legs, wheels or panels stands it on the floor"))
    share, pair = worst_two
    if pair is not None and share >= BOX_OVERLAP:
        a, b = pair
        out.append(Finding("two_objects", False, share, BOX_OVERLAP,
                           f"the parts of {a} and those of {b} each stand on their own, "
                           f"{share:.0%} of one's box inside the other's: two objects in one "
                           "place", st[a]["members"] + st[b]["members"]))
    else:
        out.append(Finding("two_objects", True, share, BOX_OVERLAP,
                           "no two parts of different origin each stand on their own in "
                           "one place"))
    loose = unsupported(view)
    out.append(Finding("unsupported_board", not loose, len(loose), 0,
                       (", ".join(view.describe(p) for p in loose[:3])
                        + (" is" if len(loose) == 1 else " are") + " carried by nothing "
                        "around its middle") if loose else
                       "every board off the floor is carried around its middle", loose))
    over = overhanging(view)
    if over:
        pid, side, now, before = over[0]
        out.append(Finding("overhanging_board", False, now, before + OVERHANG,
                           f"{view.describe(pid)} reaches {now:.2f} m past what carries it on "
                           f"its {side} side ({before:.2f} m in its source, scaled)",
                           [p for p, *_ in over]))
    else:
        out.append(Finding("overhanging_board", True, 0.0, OVERHANG,
                           "no board reaches past what carries it much further than in its "
                           "source"))
    return out
