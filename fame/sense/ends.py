"""Every end still meets what it met: a part's ends are held as they were in its source.

A long part (a leg, a post, a stretcher, a rail: its longest side at least
:data:`LONG` times its second) has two *ends*, the last :data:`END` of its length at
each extreme. In its original shape each end met something: another part, or the
floor. Two checks compare the offspring with that:

* ``loose_end``: an end that met something in its source meets nothing now (a post
  rising out of a lowered top with nothing on it, a stretcher poking out past the legs
  it joined, a rail whose far end hangs in the air).
* ``standing_on_board``: a part that stood on the floor in its source (a stool's legs,
  a chair's, a cabinet's panels) now stands, off the floor, only on the board, seat or
  basket of another origin (:data:`~fame.sense.base.FUNCTIONAL` parts): a stool set on a
  shelf's lower board, a chair on a cart's platform. Standing on a frame or a base
  (support or unlabelled parts) is how an exchange of structures looks, and passes; so
  does standing on casters (``rolling`` parts).

A part of the shape's own origin (every parent) passes both; so does one whose source
is not known.
"""

from __future__ import annotations

import numpy as np

from . import Finding
from .base import FUNCTIONAL, View

#: A part is long where its longest side is at least this many times its second.
LONG = 2.0
#: An end is this share of a long part's length at each extreme.
END = 0.1


def _points(view: View, pid: int) -> np.ndarray:
    """The vertices of part ``pid``."""
    s = view.shape
    return s.vertices[np.unique(s.faces[s.face_part == pid])]


def _met(view: View, pid: int, points: np.ndarray) -> set:
    """What ``points`` of part ``pid`` meet: the ids of the other parts whose boxes (grown by
    the contact gap) hold one of them, and ``"floor"`` where one touches the ground."""
    out = set()
    if len(points) and points[:, 2].min() <= view.ground_z:
        out.add("floor")
    for q, (lo, hi) in view.boxes.items():
        if q != pid and np.any(np.all((points >= lo - view.gap) & (points <= hi + view.gap),
                                      axis=1)):
            out.add(q)
    return out


def _ends(view: View, pid: int, axis: int) -> list:
    """The two ends of part ``pid`` along ``axis``: ``[(name, what it meets), ...]``."""
    pts = _points(view, pid)
    lo, hi = view.boxes[pid]
    slab = max(END * float(hi[axis] - lo[axis]), view.gap)
    names = ({0: "left", 1: "front", 2: "bottom"}[axis], {0: "right", 1: "back", 2: "top"}[axis])
    return [(names[0], _met(view, pid, pts[pts[:, axis] <= lo[axis] + slab])),
            (names[1], _met(view, pid, pts[pts[:, axis] >= hi[axis] - slab]))]


def _source(view: View, pid: int):
    """``(source view, its part id)`` of an offspring's part, or ``None`` where the part is
    of the shape's own origin or its source is unknown or lacks it."""
    origin = view.origins[pid]
    source = view.source_view(origin)
    if source is None or source is view or view.source_parts[pid] not in source.boxes:
        return None
    return source, view.source_parts[pid]


def loose_ends(view: View) -> list:
    """``(part, end, what it met in its source)`` for every loose end (see the module doc)."""
    out = []
    for pid in view.boxes:
        found = _source(view, pid)
        if found is None:
            continue
        source, sp = found
        slo, shi = source.boxes[sp]
        side = np.sort(shi - slo)
        if side[2] < LONG * max(side[1], 1e-12):
            continue
        axis = int(np.argmax(shi - slo))
        for (name, before), (_, now) in zip(_ends(source, sp, axis), _ends(view, pid, axis)):
            if before and not now:
                out.append((pid, name, sorted(map(str, before))))
    return out


def on_boards(view: View) -> list:
    """``(part, the boards it stands on)`` for every part that stood on the floor in its
    source and stands on another origin's functional parts only (see the module doc)."""
    out = []
    for pid, (lo, hi) in view.boxes.items():
        if pid in view.grounded:
            continue
        found = _source(view, pid)
        if found is None or found[1] not in found[0].grounded:
            continue
        pts = _points(view, pid)
        under = _met(view, pid, pts[pts[:, 2] <= lo[2] + view.gap]) - {"floor"}
        under = {q for q in under if abs(view.boxes[q][1][2] - lo[2]) <= view.gap}  # tops
        if under and all(view.label(q) in FUNCTIONAL and view.label(q) != "rolling"
                         and view.origins[q] != view.origins[pid] for q in under):
            out.append((pid, sorted(under)))
    return out


def check(view: View) -> list:
    """``loose_end`` and ``standing_on_board`` (see the module doc)."""
    loose = loose_ends(view)
    if loose:
        pid, name, before = loose[0]
        met = ", ".join("the floor" if b == "floor" else f"part {b}" for b in before)
        more = "" if len(loose) == 1 else f" (and {len(loose) - 1} more loose ends)"
        first = Finding("loose_end", False, len(loose), 0,
                        f"the {name} end of {view.describe(pid)} meets nothing; in its source "
                        f"it met {met}{more}", sorted({p for p, _, _ in loose}))
    else:
        first = Finding("loose_end", True, 0, 0, "every long part's ends meet what they met in "
                        "their source")
    boards = on_boards(view)
    if boards:
        pid, under = boards[0]
        second = Finding("standing_on_board", False, len(boards), 0,
                         f"{view.describe(pid)} stood on the floor in its source and stands on "
                         + ", ".join(view.describe(q) for q in under) + " here",
                         sorted({p for p, _ in boards} | {q for _, u in boards for q in u}))
    else:
        second = Finding("standing_on_board", True, 0, 0, "nothing that stood on the floor "
                         "stands on another object's board")
    return [first, second]
