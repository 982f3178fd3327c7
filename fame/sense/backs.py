"""A back about as wide and as tall as its seat: a back that came from another shape keeps the
width and the rise it had against the seat it stood on there.

``back_width``: the back parts of one origin over a seat of another (``leaning`` parts
rising over the top of the ``sitting`` parts their footprint meets, within :data:`REACH`) are measured along the
back's width (its longer horizontal side) against those seats; in the back's original shape,
the same parts against the seats they stood over there. Where the ratio changed by more than
:data:`WIDER` times either way, the back does not fit its seat: a sofa's back twice as wide
as the round stool it stands on, a chair's back in the middle of a long bench. A back and a
seat of the same origin, or a back that stood over no seat in its source, are not judged.

``back_depth``: the same backs' thickness (their box's other horizontal side) against their
seats' depth along it changed by more than :data:`DEEPER` times either way: a sofa's back
block narrowed onto a round stool takes half its seat.

``back_place``: the same backs' centre, relative to their seats' middle in shares of the
seats' width and depth, moved by more than :data:`SHIFT` of a side from where it was in the
source: a block back set off to one side, or hanging past the rim, of a round seat.

``back_contact``: the share of the same backs' width along which their surface lies within
the contacts' threshold of their seats' surface fell under :data:`HELD` of what it was in the
source: a flat back that stood along a square seat's rear edge meets a round stool's rim at
one point.

``doubled_back``: backs of two origins over the same seat (or one over a seat and the other
standing within :data:`REACH` behind it), along the same side and sharing at least
:data:`SHARED` of the narrower one's width: two slatted backs, one in front of the other, a
chair's tall back behind a sofa's (a sofa's arms, along the seat's depth, are no second back).
"""

from __future__ import annotations

import numpy as np

from . import Finding
from .base import View

#: A back stands over the seats whose footprint lies within this many metres of its own
#: (a chair's back panel a few centimetres behind its seat, on the back posts).
REACH = 0.1
#: Most change (either way) of a back's width against its seat's from its source.
WIDER = 1.6
#: Most change (either way) of a back's thickness against its seat's depth.
DEEPER = 1.6
#: Most shift of a back's centre against its seat's middle, in shares of the seat's sides.
SHIFT = 0.25
#: A back held along less than this share of the width it was held along in its source
#: hangs at its seat's rim (``back_contact``): the sofa's back blocks on half-round stools
#: of the tuning run seating17's judged candidates are held along 0.7 of it.
HELD = 0.75
#: Surface samples per part for ``back_contact``, and the bins across a back's width.
SAMPLES, BINS = 2000, 20
#: Two backs over one seat are one doubled where they share this much of the narrower's width.
SHARED = 0.5
#: The ratio checks of this module, with the most change each allows and the words of its
#: reason.
LIMITS = {"back_width": (WIDER, "as wide as"), "back_depth": (DEEPER, "as deep as")}


def _seats_under(view: View, backs) -> list:
    """The ``sitting`` parts whose footprint lies within :data:`REACH` of the backs' and
    whose top lies below the backs' top, with the slats that make one seat with them
    (:meth:`~fame.sense.base.View.whole_seat`)."""
    lo = np.min([view.boxes[b][0] for b in backs], axis=0)
    hi = np.max([view.boxes[b][1] for b in backs], axis=0)
    reach = max(view.gap, REACH / view.metres)
    out = []
    for pid, (plo, phi) in view.boxes.items():
        if view.label(pid) != "sitting" or phi[2] >= hi[2]:
            continue
        if np.all(plo[:2] <= hi[:2] + reach) and np.all(phi[:2] >= lo[:2] - reach):
            out.append(pid)
    return view.whole_seat(out)


def _measures(view: View, backs, seats) -> dict:
    """The backs against the seats, along the backs' longer horizontal side (width) and the
    other (depth): ``back_width`` and ``back_depth``, their sides over the seats';
    ``back_place``, their centre's offset from the seats' middle in shares of the seats'
    sides, ``(2,)``."""
    lo = np.min([view.boxes[b][0] for b in backs], axis=0)
    hi = np.max([view.boxes[b][1] for b in backs], axis=0)
    slo = np.min([view.boxes[s][0] for s in seats], axis=0)
    shi = np.max([view.boxes[s][1] for s in seats], axis=0)
    axis = int(np.argmax((hi - lo)[:2]))
    axes = [axis, 1 - axis]
    side = np.maximum((shi - slo)[axes], 1e-9)
    return {"back_width": float(hi[axis] - lo[axis]) / side[0],
            "back_depth": float(hi[1 - axis] - lo[1 - axis]) / side[1],
            "back_place": ((lo + hi) / 2 - (slo + shi) / 2)[axes] / side}


def _held(view: View, backs, seats) -> float:
    """The share of the backs' width (:data:`BINS` bins along their longer horizontal side)
    in which some point of their surface lies within the contacts' threshold (:attr:`View.gap`)
    of the seats' surface."""
    import trimesh
    from scipy.spatial import cKDTree

    def surface(pids):
        return np.concatenate([np.asarray(trimesh.sample.sample_surface(
            view.shape.part_mesh(p), SAMPLES, seed=0)[0]) for p in pids])

    back, seat = surface(backs), surface(seats)
    lo, hi = back.min(axis=0), back.max(axis=0)
    axis = int(np.argmax((hi - lo)[:2]))
    near = back[cKDTree(seat).query(back, distance_upper_bound=view.gap)[0] <= view.gap]
    if not len(near):
        return 0.0
    bins = np.floor((near[:, axis] - lo[axis]) / max(hi[axis] - lo[axis], 1e-12) * BINS)
    return len(np.unique(np.clip(bins, 0, BINS - 1))) / BINS


def misfit_backs(view: View) -> list:
    """``(check, back parts, seat parts, measure now, measure in the source)`` for every
    back that does not fit its seat, per check (module doc): the ratios of :data:`LIMITS`
    and ``back_place``'s largest shift (now) and :data:`SHIFT` (in the source's place)."""
    out = []
    for origin, backs in sorted(_by_origin(view).items()):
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
        now, then = _measures(view, backs, seats), _measures(source, before, under)
        for name, (limit, _) in LIMITS.items():
            change = now[name] / max(then[name], 1e-9)
            if change > limit or change < 1 / limit:
                out.append((name, sorted(backs), sorted(seats), now[name], then[name]))
        shift = float(np.abs(now["back_place"] - then["back_place"]).max())
        if shift > SHIFT:
            out.append(("back_place", sorted(backs), sorted(seats), shift, SHIFT))
        held, was = _held(view, backs, seats), _held(source, before, under)
        if held < HELD * was:
            out.append(("back_contact", sorted(backs), sorted(seats), held, was))
    return out


def _by_origin(view: View) -> dict:
    """Origin -> its ``leaning`` parts."""
    out = {}
    for pid in view.boxes:
        if view.label(pid) == "leaning":
            out.setdefault(view.origins[pid], []).append(pid)
    return out


def doubled_backs(view: View) -> list:
    """``(back parts, other back parts, seat parts)`` for every two backs of different
    origins over one seat, along the same side, that share :data:`SHARED` of the narrower
    one's width (module doc)."""
    def span(backs):
        lo = np.min([view.boxes[b][0] for b in backs], axis=0)
        hi = np.max([view.boxes[b][1] for b in backs], axis=0)
        return lo, hi, int(np.argmax((hi - lo)[:2]))

    backs = sorted(_by_origin(view).items())
    reach = max(view.gap, REACH / view.metres)
    out = []
    for i, (_, mine) in enumerate(backs):
        seats = set(_seats_under(view, mine))
        for _, other in backs[i + 1:]:
            theirs = set(_seats_under(view, other))
            (alo, ahi, a), (blo, bhi, b) = span(mine), span(other)
            apart = np.maximum(0.0, np.maximum(alo[:2] - bhi[:2], blo[:2] - ahi[:2]))
            shared = seats & theirs or ((seats or theirs) and bool(np.all(apart <= reach)))
            if not shared or a != b:
                continue
            overlap = min(ahi[a], bhi[a]) - max(alo[a], blo[a])
            if overlap >= SHARED * min(ahi[a] - alo[a], bhi[a] - blo[a]):
                out.append((sorted(mine), sorted(other), sorted(seats | theirs)))
    return out


def _named(view: View, backs) -> str:
    return ", ".join(view.describe(b) for b in backs[:2]) + (
        "" if len(backs) <= 2 else f" and {len(backs) - 2} more")


def check(view: View) -> list:
    """The ``back_width``, ``back_depth``, ``back_place``, ``back_contact`` and
    ``doubled_back`` findings (module doc)."""
    misfits = misfit_backs(view)
    out = []
    for name, (limit, words) in LIMITS.items():
        mine = [m[1:] for m in misfits if m[0] == name]
        if not mine:
            out.append(Finding(name, True, 1.0, limit, "every back that came from another "
                               f"shape is about {words} its seat as in its source"))
            continue
        backs, seats, now, then = max(mine, key=lambda m: abs(np.log(max(m[2], 1e-9)
                                                                     / max(m[3], 1e-9))))
        one = len(backs) == 1
        out.append(Finding(
            name, False, round(now / max(then, 1e-9), 4), limit,
            f"{_named(view, backs)} {'is' if one else 'are'} {now:.2f} times {words} the "
            f"seat under {'it' if one else 'them'} "
            f"({', '.join(view.describe(s) for s in seats[:2])}); {then:.2f} in its source "
            f"(at most {limit} times the change either way)",
            sorted({p for m in mine for p in m[0] + m[1]})))
    placed = [m[1:] for m in misfits if m[0] == "back_place"]
    if not placed:
        out.append(Finding("back_place", True, 0.0, SHIFT, "every back that came from "
                           "another shape stands where it stood on its seat in its source"))
    else:
        backs, seats, shift, _ = max(placed, key=lambda m: m[2])
        out.append(Finding(
            "back_place", False, round(shift, 4), SHIFT,
            f"{_named(view, backs)} stand{'s' if len(backs) == 1 else ''} {shift:.0%} of "
            f"the seat's side away from where {'it' if len(backs) == 1 else 'they'} stood on "
            f"the seat in the source ({', '.join(view.describe(s) for s in seats[:2])}; at "
            f"most {SHIFT:.0%})", sorted({p for m in placed for p in m[0] + m[1]})))
    held = [m[1:] for m in misfits if m[0] == "back_contact"]
    if not held:
        out.append(Finding("back_contact", True, 1.0, HELD, "every back that came from "
                           "another shape meets its seat along as much of its width as in "
                           "its source, or nearly"))
    else:
        backs, seats, now, was = min(held, key=lambda m: m[2] / max(m[3], 1e-9))
        out.append(Finding(
            "back_contact", False, round(now / max(was, 1e-9), 4), HELD,
            f"{_named(view, backs)} meet{'s' if len(backs) == 1 else ''} the seat under "
            f"{'it' if len(backs) == 1 else 'them'} "
            f"({', '.join(view.describe(s) for s in seats[:2])}) along {now:.0%} of "
            f"{'its' if len(backs) == 1 else 'their'} width, {was:.0%} in the source (at "
            f"least {HELD:.0%} of that)", sorted({p for m in held for p in m[0] + m[1]})))
    doubled = doubled_backs(view)
    if not doubled:
        out.append(Finding("doubled_back", True, 0, 1, "no seat has two backs"))
    else:
        mine, other, seats = doubled[0]
        out.append(Finding(
            "doubled_back", False, len(doubled), 1,
            f"two backs over {', '.join(view.describe(s) for s in seats[:2])}: "
            f"{_named(view, mine)}, and {_named(view, other)}",
            sorted({p for d in doubled for p in d[0] + d[1]})))
    return out
