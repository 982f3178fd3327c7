"""Nothing passes through anything, and only parts meant to stand on the floor do.

* ``crossing``: parts of different origins (``meta.source``) touch; none crosses
  another. Nor do two parts of one origin that did not cross in their original shape
  (a board of a shelf scaled through its own side panels). The overlap of two such
  parts is the box of the points of each that lie inside the other (their
  :class:`~fame.geometry.solids.Solid` s); it *crosses* when that box is deeper, along
  its thinnest side, than :data:`DEPTH` metres and two voxels (a contact is a film, a
  crossing a slab), or when one part runs out of the other on two opposite sides, by
  :data:`THROUGH` of its thickness and :data:`POKE` metres (a thin post through a seat
  slab, whatever the share of its volume inside). A container (a ``storage`` part: a
  wire basket, a drawer) is taken as its convex hull, so a leg through a basket's open
  wires crosses it, and so does a part with :data:`CONTAINED` of it inside the hull,
  however thin (a board in a basket).
* ``floor_part``: a part on the floor (its bottom within :data:`NEAR_FLOOR` metres of
  it) that did not stand on the floor in its original shape (a board or a basket left
  there by an insertion), unless it is meant to (:data:`~fame.sense.base.GROUND_LABELS`:
  legs, wheels, runners, bases) or holds a wheel (a small caster's fork reaches down to
  its wheel's middle).
* ``dangling_support``: a leg, wheel or runner (:data:`~fame.sense.base.GROUND_LABELS`)
  that stands on nothing: neither on the floor nor on a part below it, whose footprint
  overlaps its own (a chair hung in a shelf's frame by its back, a base raised between
  side panels it only touches).
"""

from __future__ import annotations

import numpy as np

from . import Finding
from .base import GROUND_LABELS, View

#: Two parts cross where their overlap is deeper than this many metres (and two voxels).
DEPTH = 0.02
#: A part runs out of another on a side when it reaches this share of the other's
#: thickness beyond it (and :data:`POKE` metres): a board's end showing through a panel.
THROUGH = 0.25
#: See :data:`THROUGH` (metres).
POKE = 0.005
#: A part whose bottom is this close to the floor (metres) lies on it, for ``floor_part``.
NEAR_FLOOR = 0.03
#: A part with this share of its points inside a container's hull lies in it (crosses it),
#: however thin it is: a board through a basket, a panel the basket hangs on.
CONTAINED = 0.2
#: Voxels along the longest side of a shape's box (parts that are not closed and convex).
VOXELS = 64


def _key(view: View, pid: int):
    """Where part ``pid``'s solid is kept: a container (``storage``: a basket, a drawer) is
    its convex hull, so that what passes through its open wires or its mouth crosses it."""
    return ("hull", pid) if view.label(pid) == "storage" else pid


def _solids(view: View, solids, ids):
    from ..geometry.solids import Solid

    pitch = float(np.ptp(view.shape.vertices, axis=0).max()) / VOXELS
    for pid in ids:
        key = _key(view, pid)
        if key not in solids:
            mesh = view.shape.part_mesh(pid)
            solids[key] = Solid(mesh.convex_hull if key != pid else mesh, pitch)
    return pitch


def _through(view: View, a: int, b: int) -> bool:
    """Whether part ``a`` runs out of part ``b`` on two opposite sides of b's thinnest axis,
    with its cross-section inside b's footprint there."""
    (la, ha), (lb, hb) = view.boxes[a], view.boxes[b]
    k = int(np.argmin(hb - lb))
    margin = max(THROUGH * float(hb[k] - lb[k]), POKE / view.metres)
    if not (la[k] < lb[k] - margin and ha[k] > hb[k] + margin):
        return False
    others = [i for i in range(3) if i != k]
    return bool(all(la[i] >= lb[i] - 1e-9 and ha[i] <= hb[i] + 1e-9 for i in others))


def _cross(view: View, solids: dict, a: int, b: int, floor: float):
    """How parts ``a`` and ``b`` of a shape cross (``(depth, "through" or "into")``), or
    ``None`` where they only touch (see the module doc)."""
    sa, sb = solids[_key(view, a)], solids[_key(view, b)]
    pa, pb = sa.points, sb.points
    in_b, in_a = sb.contains(pa), sa.contains(pb)
    inside = np.concatenate([pa[in_b], pb[in_a]])
    if len(inside) < 3:
        return None
    depth = float(np.min(np.ptp(inside, axis=0)))
    for key, share in ((_key(view, b), in_b.mean()), (_key(view, a), in_a.mean())):
        if isinstance(key, tuple) and share >= CONTAINED:
            return depth, "in"
    if _through(view, a, b) or _through(view, b, a):
        return depth, "through"
    if depth > floor:
        return depth, "into"
    return None


def _as_before(view: View, a: int, b: int) -> bool:
    """Whether parts ``a`` and ``b`` of one origin sit as they sat in their original
    shape (same sizes, same offset: they moved together), or that shape is unknown."""
    source = view.source_view(view.origins[a])
    if source is None or source is view:
        return True
    sa, sb = view.source_parts[a], view.source_parts[b]
    if sa not in source.boxes or sb not in source.boxes:
        return True
    tol = 1e-6 * view.diagonal
    (la, ha), (lb, hb) = view.boxes[a], view.boxes[b]
    (sla, sha), (slb, shb) = source.boxes[sa], source.boxes[sb]
    return bool(np.allclose(ha - la, sha - sla, atol=tol) and np.allclose(hb - lb, shb - slb, atol=tol)
                and np.allclose(la - lb, sla - slb, atol=tol))


def _crossed_before(view: View, a: int, b: int) -> bool:
    """Whether parts ``a`` and ``b`` of one origin crossed in their original shape too."""
    source = view.source_view(view.origins[a])
    sa, sb = view.source_parts[a], view.source_parts[b]
    if source.box_gap(sa, sb) > 0.0:  # apart there (_as_before made sure both are there)
        return False
    cache = source.__dict__.setdefault("_solids", {})
    pitch = _solids(source, cache, [sa, sb])
    return _cross(source, cache, sa, sb, max(DEPTH / source.metres, 2 * pitch)) is not None


def crossings(view: View, solids=None) -> list:
    """The pairs of parts that cross, deepest first: ``(depth in metres, a, b, how)``
    (parts of different origins, or of one origin that did not cross in it)."""
    solids = {} if solids is None else solids
    ids = sorted(view.boxes)
    pairs = [(a, b) for i, a in enumerate(ids) for b in ids[i + 1:]
             if view.box_gap(a, b) == 0.0 and (view.origins[a] != view.origins[b]
                                               or not _as_before(view, a, b))]
    pitch = _solids(view, solids, sorted({*sum(pairs, ())}))
    floor = max(DEPTH / view.metres, 2 * pitch)
    out = []
    for a, b in pairs:
        found = _cross(view, solids, a, b, floor)
        if found is None:
            continue
        if view.origins[a] == view.origins[b] and _crossed_before(view, a, b):
            continue
        out.append((found[0] * view.metres, a, b, found[1]))
    return sorted(out, key=lambda c: -c[0])


def _holds_wheel(view: View, pid: int) -> bool:
    """Whether a part holds a wheel of its own origin (a caster's fork or axle: it reaches
    down to the wheel's middle)."""
    return any(view.label(q) == "rolling" and view.origins[q] == view.origins[pid]
               and view.box_gap(pid, q) <= view.gap for q in view.boxes if q != pid)


def floor_parts(view: View) -> list:
    """Parts on the floor that did not stand on it in their original shape and are not
    meant to (see the module doc)."""
    out = []
    near = view.bounds[0][2] + max(NEAR_FLOOR / view.metres, view.ground_z - view.bounds[0][2])
    for pid, (lo, _) in view.boxes.items():
        if lo[2] > near or view.label(pid) in GROUND_LABELS \
                or view.origins[pid] == view.shape.id or _holds_wheel(view, pid):
            continue
        source = view.source_view(view.origins[pid])
        if source is None:
            continue
        sp = view.source_parts[pid]
        if sp in source.boxes and source.boxes[sp][0][2] > source.bounds[0][2] + max(
                NEAR_FLOOR / source.metres, source.ground_z - source.bounds[0][2]):
            out.append(pid)
    return out


def dangling(view: View) -> list:
    """Legs, wheels and runners that stand on nothing (see the module doc)."""
    out = []
    for pid, part in view.part.items():
        if part.label not in GROUND_LABELS or pid in view.grounded:
            continue
        lo, hi = view.boxes[pid]
        rests = False
        for q, (qlo, qhi) in view.boxes.items():
            if q == pid:
                continue  # under it: their footprints overlap, not only touch at a side
            across = np.all(qlo[:2] < hi[:2] - view.gap) and np.all(qhi[:2] > lo[:2] + view.gap)
            if across and qlo[2] < lo[2] + view.gap and qhi[2] >= lo[2] - view.gap:
                rests = True
                break
        if not rests:
            out.append(pid)
    return out


def check(view: View, solids=None) -> list:
    """``crossing``, ``floor_part`` and ``dangling_support`` (see the module doc)."""
    found = crossings(view, solids)
    out = []
    if found:
        depth, a, b, how = found[0]
        what = {"through": "runs through", "in": "lies in the hull of"}.get(
            how, f"sinks {depth:.2f} m into")
        out.append(Finding("crossing", False, depth, DEPTH,
                           f"{view.describe(a)} {what} {view.describe(b)}", [a, b]))
    else:
        out.append(Finding("crossing", True, 0.0, DEPTH,
                           "parts of different origin touch and none crosses another"))
    floor = floor_parts(view)
    out.append(Finding("floor_part", not floor, len(floor), 0,
                       (", ".join(view.describe(p) for p in floor) + " lie"
                        + ("s" if len(floor) == 1 else "") + " on the floor, where "
                        + ("it" if len(floor) == 1 else "they") + " did not in "
                        + ("its" if len(floor) == 1 else "their") + " original shape")
                       if floor else "only parts meant to stand on the floor do", floor))
    hanging = dangling(view)
    out.append(Finding("dangling_support", not hanging, len(hanging), 0,
                       (", ".join(view.describe(p) for p in hanging[:3])
                        + (" stands" if len(hanging) == 1 else " stand") + " on nothing")
                       if hanging else "every leg, wheel and runner stands on something",
                       hanging))
    return out
