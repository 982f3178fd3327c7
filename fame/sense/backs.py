"""A back about as wide as its seat: a back that came from another shape keeps the width it
had against the seat it stood on there.

``back_width``: the back parts of one origin over a seat of another (``leaning`` parts
rising over the top of the ``sitting`` parts their footprint meets) are measured along the
back's width (its longer horizontal side) against those seats; in the back's original shape,
the same parts against the seats they stood over there. Where the ratio changed by more than
:data:`WIDER` times either way, the back does not fit its seat: a sofa's back twice as wide
as the round stool it stands on, a chair's back in the middle of a long bench. A back and a
seat of the same origin, or a back that stood over no seat in its source, are not judged.
"""

from __future__ import annotations

import numpy as np

from . import Finding
from .base import View

#: Most change (either way) of a back's width against its seat's from its source.
WIDER = 1.6


def _seats_under(view: View, backs) -> list:
    """The ``sitting`` parts whose footprint meets the backs' and whose top lies below the
    backs' top."""
    lo = np.min([view.boxes[b][0] for b in backs], axis=0)
    hi = np.max([view.boxes[b][1] for b in backs], axis=0)
    out = []
    for pid, (plo, phi) in view.boxes.items():
        if view.label(pid) != "sitting" or phi[2] >= hi[2]:
            continue
        if np.all(plo[:2] <= hi[:2] + view.gap) and np.all(phi[:2] >= lo[:2] - view.gap):
            out.append(pid)
    return out


def _ratio(view: View, backs, seats) -> tuple:
    """The backs' width over the seats' along the backs' longer horizontal side, and that
    axis."""
    lo = np.min([view.boxes[b][0] for b in backs], axis=0)
    hi = np.max([view.boxes[b][1] for b in backs], axis=0)
    axis = int(np.argmax((hi - lo)[:2]))
    slo = min(float(view.boxes[s][0][axis]) for s in seats)
    shi = max(float(view.boxes[s][1][axis]) for s in seats)
    return float(hi[axis] - lo[axis]) / max(shi - slo, 1e-9), axis


def misfit_backs(view: View) -> list:
    """``(back parts, seat parts, ratio now, ratio in the source)`` for every back that does
    not fit its seat (module doc)."""
    by_origin = {}
    for pid in view.boxes:
        if view.label(pid) == "leaning":
            by_origin.setdefault(view.origins[pid], []).append(pid)
    out = []
    for origin, backs in sorted(by_origin.items()):
        seats = [s for s in _seats_under(view, backs) if view.origins[s] != origin]
        source = view.source_view(origin)
        if not seats or source is None or source is view:
            continue
        before = [view.source_parts[b] for b in backs if view.source_parts[b] in source.boxes]
        if not before:
            continue
        under = _seats_under(source, before)
        if not under:
            continue
        now, _ = _ratio(view, backs, seats)
        then, _ = _ratio(source, before, under)
        change = now / max(then, 1e-9)
        if change > WIDER or change < 1 / WIDER:
            out.append((sorted(backs), sorted(seats), now, then))
    return out


def check(view: View) -> Finding:
    """``back_width`` (module doc)."""
    misfits = misfit_backs(view)
    if not misfits:
        return Finding("back_width", True, 1.0, WIDER, "every back that came from another "
                       "shape is about as wide against its seat as in its source")
    backs, seats, now, then = max(misfits, key=lambda m: abs(np.log(m[2] / max(m[3], 1e-9))))
    named = ", ".join(view.describe(b) for b in backs[:2]) + ("" if len(backs) <= 2 else
                                                              f" and {len(backs) - 2} more")
    return Finding("back_width", False, round(now / max(then, 1e-9), 4), WIDER,
                   f"{named} {'is' if len(backs) == 1 else 'are'} {now:.2f} times as wide as "
                   f"the seat under {'it' if len(backs) == 1 else 'them'} "
                   f"({', '.join(view.describe(s) for s in seats[:2])}); {then:.2f} in "
                   f"its source (at most {WIDER} times the change either way)",
                   sorted({p for m in misfits for p in m[0] + m[1]}))
