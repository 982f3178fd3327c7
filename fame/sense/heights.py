"""A seat at a height people sit at: a seat raised onto taller supports is a table with a back.

``seat_height``: a seat (``sitting`` part) whose top was at most :data:`SEAT_HIGH` metres
above the floor in its original shape stands now above :data:`SEAT_HIGH`, and
:data:`RAISE` metres or more higher than it was (a bench's seat and back set on a desk's
legs, at 0.73 m). Chairs, benches and sofas of the library seat people at 0.26 to 0.64 m
(their 99th percentiles 0.48 to 0.62; seeds 0 to 2); a bar stool's seat, high in its
source too, is not judged. A part of the shape's own origin (every parent) passes.
"""

from __future__ import annotations

from . import Finding
from .base import View

#: Highest seat top (metres above the floor) a person sits at without a footrest.
SEAT_HIGH = 0.55
#: A seat raised at least this much (metres) above where it sat in its source is judged.
RAISE = 0.1


def _top(view: View, pid: int) -> float:
    """The height in metres of part ``pid``'s top above its shape's floor."""
    return float(view.boxes[pid][1][2] - view.bounds[0][2]) * view.metres


def raised_seats(view: View) -> list:
    """``(seat, metres now, metres in its source)`` for every seat raised too high (module
    doc)."""
    out = []
    for pid in view.boxes:
        source = view.source_view(view.origins[pid])
        sp = view.source_parts[pid]
        if view.label(pid) != "sitting" or source is None or source is view \
                or sp not in source.boxes:
            continue
        now, before = _top(view, pid), _top(source, sp)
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
