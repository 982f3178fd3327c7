"""A seat people sit on: at a height people sit at (a seat raised onto taller supports is a
table with a back), and with room to sit on.

``seat_height``: a seat (``sitting`` part) whose top was at most :data:`SEAT_HIGH` metres
above the floor in its original shape stands now above :data:`SEAT_HIGH`, and
:data:`RAISE` metres or more higher than it was (a bench's seat and back set on a desk's
legs, at 0.73 m). Chairs, benches and sofas of the library seat people at 0.26 to 0.64 m
(their 99th percentiles 0.48 to 0.62; seeds 0 to 2); a bar stool's seat, high in its
source too, is not judged. A part of the shape's own origin (every parent) passes.

``seat_depth``: a seat (a ``sitting`` part with the slats that make one seat with it) whose
shorter horizontal side is under :data:`SEAT_SHALLOW` metres and under :data:`SHRUNK` of
the seat its parts made in their source: one slat of a bench left as the seat, a bar with
no room to sit on. A seat of the shape's own origin passes.
"""

from __future__ import annotations

import numpy as np

from . import Finding
from .base import View

#: Highest seat top (metres above the floor) a person sits at without a footrest.
SEAT_HIGH = 0.55
#: A seat raised at least this much (metres) above where it sat in its source is judged.
RAISE = 0.1
#: A seat shallower than this (metres, its shorter horizontal side) ...
SEAT_SHALLOW = 0.3
#: ... and than this share of the seat its parts made in their source has lost its room.
SHRUNK = 0.5


def _top(view: View, pid: int) -> float:
    """The height in metres of part ``pid``'s top above its shape's floor."""
    return float(view.boxes[pid][1][2] - view.bounds[0][2]) * view.metres


def raised_seats(view: View) -> list:
    """``(seat, metres now, metres in its source)`` for every seat raised too high (module
    doc)."""
    out = []
    for pid in view.boxes:
        found = view.in_source(pid) if view.label(pid) == "sitting" else None
        if found is None:
            continue
        now, before = _top(view, pid), _top(*found)
        if before <= SEAT_HIGH < now and now - before >= RAISE:
            out.append((pid, now, before))
    return out


def check(view: View) -> Finding:
    """``seat_height`` (module doc)."""
    raised = raised_seats(view)
    if not raised:
        return Finding("seat_height", True, 0.0, SEAT_HIGH, "every seat is at a height people "
                       f"sit at (at most {SEAT_HIGH:.2f} m, or as high as in its source)")
    pid, now, before = max(raised, key=lambda r: r[1])
    return Finding("seat_height", False, now, SEAT_HIGH,
                   f"the top of {view.describe(pid)} is {now:.2f} m above the floor "
                   f"({before:.2f} m in its source; people sit at most {SEAT_HIGH:.2f} m high "
                   "without a footrest)", [p for p, _, _ in raised])


def _side(view: View, seat) -> float:
    """The shorter horizontal side of a seat's parts' box, metres."""
    lo = np.min([view.boxes[q][0] for q in seat], axis=0)
    hi = np.max([view.boxes[q][1] for q in seat], axis=0)
    return float((hi - lo)[:2].min()) * view.metres


def shallow_seats(view: View) -> list:
    """``(seat parts, metres now, metres in the source)`` for every seat that lost its room
    (module doc)."""
    out, seen = [], set()
    for pid in view.boxes:
        if view.label(pid) != "sitting" or pid in seen:
            continue
        seat = view.whole_seat([pid])
        seen |= set(seat)
        if all(view.origins[q] == view.shape.id for q in seat):
            continue
        now = _side(view, seat)
        if now >= SEAT_SHALLOW:
            continue
        before = [_side(source, source.whole_seat([part]))
                  for source, part in filter(None, map(view.in_source, seat))]
        if before and now < SHRUNK * max(before):
            out.append((seat, now, max(before)))
    return out


def depth_check(view: View) -> Finding:
    """``seat_depth`` (module doc)."""
    shallow = shallow_seats(view)
    if not shallow:
        return Finding("seat_depth", True, 0.0, SEAT_SHALLOW, "every seat has room to sit on "
                       f"(at least {SEAT_SHALLOW:.2f} m deep, or half as deep as in its source)")
    seat, now, before = min(shallow, key=lambda s: s[1])
    return Finding("seat_depth", False, round(now, 4), SEAT_SHALLOW,
                   f"the seat of {', '.join(view.describe(q) for q in seat[:2])} is "
                   f"{now:.2f} m deep ({before:.2f} m in its source; a seat under "
                   f"{SEAT_SHALLOW:.2f} m has no room to sit on)",
                   sorted({q for s in shallow for q in s[0]}))
