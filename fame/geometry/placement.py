"""Placing an incoming part group where an outgoing one was (seed 3.2.1).

Part group exchange puts group ``g_in`` of a donor shape in place of group
``g_out`` of a target shape, in two steps and without rotation:

1. *Initial alignment*: the centre of ``g_in``'s axis-aligned box goes to the
   centre of ``g_out``'s, and ``g_in`` is scaled uniformly so that its longest
   box side matches ``g_out``'s extent along that axis.
2. *Refined alignment*: the contact points by which ``g_in`` touched the rest of
   its donor are matched, after the initial alignment, to the closest contact
   points by which the target's remaining parts touched ``g_out``; only the
   ``min(n_in, n_out)`` closest pairs count. The refinement moves the matched
   centroids together and scales each axis along which the contacts spread by
   the least-squares ratio of their centred coordinates (the seed's "average
   of the per-point scalings" as a least-squares fit); an axis along which they
   do not spread (legs meeting a seat at one height) is scaled so that the
   incoming box fills the outgoing box along it. If any
   matched contact stays farther apart than :data:`PROXIMITY` of the target's
   box diagonal, the initial alignment is kept.

Part group insertion (:func:`insertion_placement`) puts a group where its mean
offset to its labeled neighbours in the source matches the offset to the
target's parts with the same labels; a set of casters (:func:`is_casters`) goes under
a shape that does not roll instead, each caster under one of the parts it stood on
(:func:`caster_places`), the shape lifted onto them.

Every placed part keeps, in ``meta["scale"]``, its per-axis scale against the
part it first came from (crossover never rotates). A fit is *in bounds* when,
for every part of the group, that scale times the fit's has a uniform part
(the geometric mean) within :data:`SCALE_RANGE` and per-axis factors at most
:data:`MAX_ASPECT` apart (:func:`in_bounds`). :func:`choose_fit` tries the fits
in order (the refined alignment, the initial alignment, the source size moved
to the same place) and keeps the first within :data:`TOLERANCE` of the bounds,
else the nearest, unless the fits that fill the place are all more than
:data:`FAR` out of bounds (the group does not belong there: the candidate is
dropped); a part whose scale under the kept fit is out of bounds is
projected into them (:func:`bounded`) about where it touches the rest of its
source (:func:`place_part`), so that no part becomes a pillar, a crumb or a
sliver and it still meets what it touched.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Farthest a matched contact may stay (share of the target's box diagonal).
PROXIMITY = 0.05
#: Range of a part's uniform scale against its source part. A part may halve or
#: double (a bar stool's legs on a dining chair are 0.6 of their size, a desk's
#: top on a table 1.5), not more: beyond, it is another part (a pillar or a crumb).
SCALE_RANGE = (0.5, 2.0)
#: Largest ratio of a part's per-axis scales against its source part: the seed's
#: threshold for restoring a labeled part's proportions (3.2, figure 3.6), for all parts.
MAX_ASPECT = 3.0


@dataclass(frozen=True)
class Bounds:
    """How far a placed part may change against its source (config ``evolution.checks``).

    Attributes
    ----------
    scale : (float, float)
        Range of its uniform scale (:data:`SCALE_RANGE` by default).
    aspect : float
        Largest ratio of its per-axis scales (:data:`MAX_ASPECT` by default).
    restore : float or None
        The seed's own rule instead (3.2, figure 3.6): a labeled part whose y or z scale
        is more than this many times its x scale (or less than its inverse) gets x's
        scale on that axis, about its box centre (:data:`THESIS`).
    """

    scale: tuple = SCALE_RANGE
    aspect: float = MAX_ASPECT
    restore: float | None = None


#: The default bounds.
BOUNDS = Bounds()
#: The seed's placement: no bounds, every fit kept as it is, a labeled part's proportions
#: restored where an axis is scaled more than 3 times against x (the partial-matching
#: experiment's fixed recipes compose with it).
THESIS = Bounds((0.0, float("inf")), float("inf"), restore=3.0)
#: Least spread of contacts along an axis (share of the box diagonal) for that
#: axis to be scaled on its own.
MIN_SPREAD = 0.02


@dataclass
class Placement:
    """An affine map without rotation, ``x -> centre + scale * (x - origin)``.

    Attributes
    ----------
    origin, centre, scale : (3,) float
    refined : bool
        Whether the contact refinement was kept (else the initial alignment).
    matched : int
        Contact pairs used by the refinement.
    """

    origin: np.ndarray
    centre: np.ndarray
    scale: np.ndarray
    refined: bool = False
    matched: int = 0

    def to_json(self) -> dict:
        """The map as JSON: ``origin``, ``centre`` and ``scale``, rounded to 1e-6."""
        return {k: [round(float(x), 6) for x in getattr(self, k)]
                for k in ("origin", "centre", "scale")}

    def apply(self, points):
        """Map ``(n, 3)`` points."""
        return self.centre + self.scale * (np.asarray(points, float) - self.origin)


def box(points):
    """Lower and upper corners of the axis-aligned box of ``(n, 3)`` points."""
    points = np.asarray(points, float)
    return points.min(axis=0), points.max(axis=0)


def initial_alignment(incoming, outgoing) -> Placement:
    """Box-centre alignment with the longest incoming side matched (step 1).

    Parameters
    ----------
    incoming, outgoing : (n, 3) float
        Vertices of the incoming and the outgoing group.
    """
    lo_i, hi_i = box(incoming)
    lo_o, hi_o = box(outgoing)
    extent_i = hi_i - lo_i
    axis = int(np.argmax(extent_i))
    scale = (hi_o[axis] - lo_o[axis]) / max(extent_i[axis], 1e-12)
    if scale <= 1e-9:  # a flat outgoing group along that axis: match the largest extent
        scale = (hi_o - lo_o).max() / max(extent_i.max(), 1e-12)
    return Placement((lo_i + hi_i) / 2, (lo_o + hi_o) / 2, np.full(3, scale))


def match_contacts(moved, fixed):
    """The ``min(len)`` closest pairs of two contact sets, each contact used once.

    Returns
    -------
    list of (int, int)
        Index pairs ``(i in moved, j in fixed)``, closest first.
    """
    moved, fixed = np.asarray(moved, float), np.asarray(fixed, float)
    if not len(moved) or not len(fixed):
        return []
    dist = np.linalg.norm(moved[:, None] - fixed[None], axis=2)
    pairs, used_i, used_j = [], set(), set()
    for flat in np.argsort(dist, axis=None, kind="stable"):
        i, j = divmod(int(flat), dist.shape[1])
        if i in used_i or j in used_j:
            continue
        pairs.append((i, j))
        used_i.add(i)
        used_j.add(j)
        if len(pairs) == min(dist.shape):
            break
    return pairs


def box_ratio(incoming, outgoing) -> np.ndarray:
    """Per axis, the outgoing box's extent over the incoming box's (0 where either is flat)."""
    lo_i, hi_i = box(incoming)
    lo_o, hi_o = box(outgoing)
    extent_i, extent_o = hi_i - lo_i, hi_o - lo_o
    flat = extent_i < 1e-9
    return np.where(flat, 0.0, extent_o / np.where(flat, 1.0, extent_i))


def refine(initial: Placement, contacts_in, contacts_out, diagonal: float,
           fill=None) -> Placement:
    """Step 2: align the incoming group's contacts with the target's (see module doc).

    Parameters
    ----------
    initial : Placement
        The initial alignment.
    contacts_in : (k, 3) float
        Where the incoming group touched the rest of its donor (donor frame).
    contacts_out : (l, 3) float
        Where the target's remaining parts touched the outgoing group.
    diagonal : float
        The target's box diagonal (the proximity threshold's unit).
    fill : (3,) float, optional
        :func:`box_ratio` of the two groups, the scale of axes the contacts do
        not spread along (where it is 0 or not given, the initial scale).
    """
    contacts_in = np.asarray(contacts_in, float).reshape(-1, 3)
    contacts_out = np.asarray(contacts_out, float).reshape(-1, 3)
    pairs = match_contacts(initial.apply(contacts_in), contacts_out)
    if not pairs:
        return initial
    p = contacts_in[[i for i, _ in pairs]]
    q = contacts_out[[j for _, j in pairs]]
    cp, cq = p.mean(axis=0), q.mean(axis=0)
    pc, qc = p - cp, q - cq
    scale = initial.scale.copy()
    if fill is not None:
        scale = np.where(np.asarray(fill) > 1e-9, fill, scale)
    spread = np.abs(pc * initial.scale).max(axis=0) if len(p) > 1 else np.zeros(3)
    free = spread > MIN_SPREAD * diagonal
    if free.any():
        fitted = (pc[:, free] * qc[:, free]).sum(axis=0) / (pc[:, free] ** 2).sum(axis=0)
        scale[free] = np.where(fitted > 1e-6, fitted, initial.scale[free])
    placed = Placement(cp, cq, scale, refined=True, matched=len(pairs))
    gaps = np.linalg.norm(placed.apply(p) - q, axis=1)
    if gaps.max() > PROXIMITY * diagonal:
        return Placement(initial.origin, initial.centre, initial.scale, False, len(pairs))
    return placed


def prior_scale(part) -> np.ndarray:
    """A part's per-axis scale against the part it first came from (``meta["scale"]``, else 1)."""
    return np.asarray(part.meta.get("scale", (1.0, 1.0, 1.0)), float)


def in_bounds(scale, priors, bounds: Bounds = BOUNDS) -> bool:
    """Whether a fit's per-axis ``scale`` keeps every part with its ``priors`` in bounds."""
    lo, hi = bounds.scale
    for prior in priors:
        total = np.asarray(prior, float) * np.asarray(scale, float)
        if (total <= 0).any():
            return False
        uniform = float(np.prod(total)) ** (1 / 3)
        if not lo <= uniform <= hi or total.max() / total.min() > bounds.aspect:
            return False
    return True


def bounded(scale, prior, bounds: Bounds = BOUNDS) -> np.ndarray:
    """The per-axis scale nearest ``scale`` (in log space) that keeps a part of ``prior``
    in bounds: its uniform part clipped to :data:`SCALE_RANGE`, each axis's log
    deviation from it clipped to ``log(MAX_ASPECT) / 2`` and centred again."""
    prior = np.asarray(prior, float)
    total = np.log(prior * np.maximum(np.asarray(scale, float), 1e-9))
    inside = 1e-5  # strictly inside the bounds, so that rounding keeps it there
    mean = float(np.clip(total.mean(), np.log(bounds.scale[0]) + inside,
                         np.log(bounds.scale[1]) - inside))
    half = np.log(bounds.aspect) / 2 - inside
    spread = np.clip(total - total.mean(), -half, half)
    spread -= spread.mean()  # the range stays at most log(MAX_ASPECT)
    return np.exp(mean + spread) / prior


def source_size(initial: Placement, refined: Placement, priors) -> Placement:
    """The group at its source size (its parts' mean prior scale undone), moved to where
    the refinement (else the initial alignment) puts its centre."""
    like = refined if refined.refined else initial
    scale = 1.0 / np.exp(np.mean(np.log(np.asarray(priors, float)), axis=0))
    return Placement(like.origin, like.centre, scale, like.refined, like.matched)


#: Most change (log of the factor) a fit may need to come in bounds and still be kept
#: before the next fit is tried: a fit that matches the contacts but is a quarter out of
#: bounds is better bounded than replaced.
TOLERANCE = float(np.log(1.25))


#: A group whose fits all need more than this change (log of the factor) to come in bounds
#: does not belong in the place it would take (a chair's back in place of its legs): the
#: candidate is dropped rather than the group kept at its size in a place it cannot fill.
FAR = float(np.log(2.0))


class OutOfBounds(Exception):
    """No fit of a group comes near enough the bounds (:data:`FAR`); the message says how far."""


def excess(fit: Placement, priors, bounds: Bounds = BOUNDS) -> float:
    """How far a fit is out of bounds: the largest log change :func:`bounded` makes."""
    if in_bounds(fit.scale, priors, bounds):
        return 0.0
    return max(float(np.abs(np.log(bounded(fit.scale, p, bounds))
                            - np.log(np.maximum(fit.scale, 1e-9))).max()) for p in priors)


def choose_fit(fits, priors, bounds: Bounds = BOUNDS, fallback=None):
    """The first fit within :data:`TOLERANCE` of the bounds, else the one nearest them.

    Where every fit is more than :data:`FAR` out of bounds, :class:`OutOfBounds` is
    raised; the ``fallback`` (the group at its source size) is only tried after them.

    Parameters
    ----------
    fits : list of (str, Placement)
        Named fits that fill the place, in the order they are preferred.
    priors : list of (3,) float
        Every part's :func:`prior_scale`.
    fallback : (str, Placement), optional
        A named fit tried last, when one of ``fits`` is near enough the bounds.

    Returns
    -------
    name : str
        The fit's name, with ``" (bounded)"`` where its parts' scales are projected
        into the bounds (:func:`place_part` does it).
    placement : Placement
    """
    measured = [(name, fit, excess(fit, priors, bounds)) for name, fit in fits]
    if measured and min(m[2] for m in measured) > FAR:
        name, _, out = min(measured, key=lambda m: m[2])
        raise OutOfBounds(f"placement out of bounds: its nearest fit ({name}) would scale it "
                          f"{np.exp(out):.1f} times past the bounds")
    if fallback is not None:
        measured.append((*fallback, excess(fallback[1], priors, bounds)))
    chosen = next((m for m in measured if m[2] <= TOLERANCE), None) or \
        min(measured, key=lambda m: m[2])
    name, fit, out = chosen
    return (f"{name} (bounded)" if out > 1e-9 else name), fit


def place_part(vertices, placement: Placement, prior, anchor=None,
               bounds: Bounds = BOUNDS, labeled: bool = False) -> tuple:
    """A part's vertices under a group's fit, its scale bounded for the part's ``prior``.

    The part's ``anchor`` (where it touches the rest of its source shape, else
    its box centre) goes where the fit puts it, and the part is scaled about it
    by :func:`bounded` (the fit's own scale where it is in bounds), so that a
    bounded leg still meets the seat it hangs from.

    Under :data:`THESIS` bounds, a ``labeled`` part follows the seed's rule instead
    (see :class:`Bounds`).

    Returns
    -------
    vertices : (n, 3) float
    scale : (3,) float
        The scale applied to the part.
    """
    vertices = np.asarray(vertices, float)
    scale = placement.scale if in_bounds(placement.scale, [prior], bounds) else \
        bounded(placement.scale, prior, bounds)
    if bounds.restore and labeled:  # the seed's rule, about the part's box centre
        scale, anchor = np.array(scale, float), None
        for axis in (1, 2):
            ratio = scale[axis] / max(scale[0], 1e-12)
            if ratio > bounds.restore or ratio < 1 / bounds.restore:
                scale[axis] = scale[0]
    if anchor is None:
        anchor = vertices.min(axis=0) / 2 + vertices.max(axis=0) / 2
    anchor = np.asarray(anchor, float)
    return placement.apply(anchor) + scale * (vertices - anchor), scale


def group_contacts(contacts: dict, group) -> np.ndarray:
    """Contact points between the parts of ``group`` and the other parts of the shape.

    Parameters
    ----------
    contacts : dict
        A contacts artefact (``fame-contacts/1``).
    group : iterable of int
    """
    group = set(group)
    points = [pt for pair in contacts["pairs"]
              if (pair["parts"][0] in group) != (pair["parts"][1] in group)
              for pt in pair["points"]]
    return np.asarray(points, float).reshape(-1, 3)


def part_anchors(contacts: dict, group) -> dict:
    """Per part of ``group``, the mean of its contact points with parts outside the group."""
    group = set(group)
    points = {}
    for pair in contacts["pairs"]:
        a, b = pair["parts"]
        if (a in group) != (b in group):
            points.setdefault(a if a in group else b, []).extend(pair["points"])
    return {pid: np.asarray(pts, float).reshape(-1, 3).mean(axis=0) for pid, pts in points.items()}


def context_offsets(shape, group, contacts: dict) -> dict:
    """Where a group sits relative to its labeled neighbours, per label (insertion's record).

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        The group's source shape.
    group : iterable of int
    contacts : dict
        The shape's contacts artefact (its edges are the relation graph).

    Returns
    -------
    dict
        Label -> ``(offset, size)``: the group's box centre minus the box centre
        of the adjacent parts with that label, and that box's diagonal.
    """
    group = set(group)
    neighbours = {b if a in group else a for a, b in contacts["graph"]["edges"]
                  if (a in group) != (b in group)}
    labels = {}
    for pid in sorted(neighbours):
        label = shape.part(pid).label
        if label is not None:
            labels.setdefault(label, []).append(pid)
    centre = np.mean(box(part_vertices(shape, group)), axis=0)
    out = {}
    for label, pids in labels.items():
        lo, hi = box(part_vertices(shape, pids))
        out[label] = (centre - (lo + hi) / 2, float(np.linalg.norm(hi - lo)))
    return out


def insertion_placement(incoming, offsets: dict, target) -> Placement | None:
    """Where an inserted group goes in ``target`` (seed 3.2.1, part group insertion).

    For every label of the group's source neighbours that ``target`` also has,
    the target's parts with that label give an anchor (their box centre) and a
    size ratio (their box diagonal over the source neighbours'). The group is
    scaled by the mean ratio (it keeps its size relative to its context; the
    seed does not say) and its centre goes to the mean of anchor + scaled
    offset, so that its mean offset to those parts matches the one it had.

    Returns
    -------
    Placement or None
        ``None`` if the target has none of the labels.
    """
    anchors = []
    for label, (offset, size) in offsets.items():
        pids = [p.id for p in target.parts if p.label == label]
        if pids:
            lo, hi = box(part_vertices(target, pids))
            ratio = float(np.linalg.norm(hi - lo)) / max(size, 1e-12)
            anchors.append(((lo + hi) / 2, offset, ratio))
    if not anchors:
        return None
    scale = float(np.mean([r for _, _, r in anchors]))
    centre = np.mean([a + scale * o for a, o, _ in anchors], axis=0)
    return Placement(np.mean(box(incoming), axis=0), centre, np.full(3, scale), refined=False,
                     matched=len(anchors))


def carriers(shape, part_ids) -> list:
    """The boxes ``(lo, hi)`` of some parts of a shape: the parts that could carry a placed
    group (the target's parts with the labels an inserted group touched in its source, or
    those that touched an exchanged group)."""
    out = []
    for pid in part_ids:
        v = part_vertices(shape, [pid])
        if len(v):
            out.append(box(v))
    return out


#: A group is a board (it may be stretched between its carriers on exchange) where its
#: box's height is under this share of its smaller horizontal side.
BOARD = 0.3


def is_board(vertices) -> bool:
    """Whether a group's box is a board's (:data:`BOARD`): flat and lying."""
    lo, hi = box(vertices)
    side = hi - lo
    return bool(side[2] < BOARD * min(side[0], side[1]))


def span_fit(incoming, placed: Placement, boxes) -> Placement | None:
    """An inserted or exchanged group stretched across the gap between the parts that carry
    it (``boxes``: their boxes, :func:`carriers`).

    The carriers are those of ``boxes`` that pass through the placed group's middle height
    (legs, posts, side panels). Along each horizontal axis where carriers stand on both
    sides of the group's placed centre, clear of it (a chair's or a desk's legs, a shelf's
    side panels, a cart's posts), the group's side runs from the inner face of the nearest
    carriers on one side to the inner face of those on the other, centred between them,
    so that it meets them (a board between a chair's legs, not one lying beside them);
    its height, and an axis without carriers on both sides, keep the placement's scale.
    ``None`` where no axis has carriers on both sides.
    """
    lo_i, hi_i = box(incoming)
    lo, hi = box(placed.apply(incoming))
    middle = (lo[2] + hi[2]) / 2
    boxes = [b for b in boxes if b[0][2] <= middle <= b[1][2]]
    centre = placed.apply((lo_i + hi_i) / 2)
    scale = placed.scale.astype(float).copy()
    spanned = False
    for k in (0, 1):
        below = [b for b in boxes if (b[0][k] + b[1][k]) / 2 < centre[k]]
        above = [b for b in boxes if (b[0][k] + b[1][k]) / 2 > centre[k]]
        if not below or not above or hi_i[k] - lo_i[k] < 1e-9:
            continue
        inner_lo = max(float(b[1][k]) for b in below)
        inner_hi = min(float(b[0][k]) for b in above)
        if not inner_lo < centre[k] < inner_hi:  # the centre is inside a carrier
            continue
        scale[k] = (inner_hi - inner_lo) / (hi_i[k] - lo_i[k])
        centre[k] = (inner_lo + inner_hi) / 2
        spanned = True
    if not spanned:
        return None
    return Placement((lo_i + hi_i) / 2, centre, scale, refined=False, matched=placed.matched)


def part_vertices(shape, part_ids) -> np.ndarray:
    """Vertices of the faces of some parts of a shape."""
    faces = shape.faces[np.isin(shape.face_part, list(part_ids))]
    return shape.vertices[np.unique(faces)]


#: Fewest ``rolling`` parts of a set of casters (:func:`is_casters`).
CASTERS = 3
#: Tallest a set of casters is made (metres), within the bounds: furniture's casters lift
#: it 5 to 10 cm (a cart's big wheels under a chair would raise its seat out of reach).
CASTER_HEIGHT = 0.1
#: A part stands on the floor where its lowest point lies within this share of its shape's
#: height of the shape's lowest point.
GROUNDED = 0.03


def grounded_boxes(shape) -> dict:
    """Part id -> box ``(lo, hi)`` of the parts a shape stands on (:data:`GROUNDED`)."""
    lo, hi = box(shape.vertices)
    floor = lo[2] + GROUNDED * (hi[2] - lo[2])
    out = {}
    for pid in shape.part_ids:
        v = part_vertices(shape, [pid])
        if len(v) and v[:, 2].min() <= floor:
            out[pid] = box(v)
    return out


def rolls(shape) -> bool:
    """Whether a shape stands on ``rolling`` parts."""
    return any(shape.part(p).label == "rolling" for p in grounded_boxes(shape))


def is_casters(shape, parts, contacts: dict | None = None) -> bool:
    """Whether parts of a shape are a set of casters: at least :data:`CASTERS` ``rolling``
    parts that stand the shape on the floor, every other part unlabelled (their axles or
    forks), and (where its ``contacts`` are given) every unlabelled part that holds one of
    the wheels in the shape among them: a wheel without its fork is no caster."""
    parts = list(parts)
    labels = [shape.part(p).label for p in parts]
    rolling = [p for p, label in zip(parts, labels) if label == "rolling"]
    if len(rolling) < CASTERS or not all(label in ("rolling", None) for label in labels):
        return False  # decided by the labels alone, before the parts' boxes are measured
    standing = grounded_boxes(shape)
    if not all(p in standing for p in rolling):
        return False
    if contacts is None:
        return True
    wheels, mine = set(rolling), set(parts)
    holders = {b if a in wheels else a for a, b in contacts["graph"]["edges"]
               if (a in wheels) != (b in wheels)}
    return all(q in mine for q in holders if shape.part(q).label is None)


def caster_places(units: list, feet: dict, scale: float) -> list:
    """Where each caster of a set goes under a shape: its middle, ``(x, y)``.

    The casters' middles (``units``: per caster its box ``(lo, hi)`` in its source) are
    mapped, axis by axis, from the span of the set onto the span of the parts the shape
    stands on (``feet``: their boxes), kept inside it by the casters' half width
    (``scale`` times their source size); each then moves to the nearest point of the
    footprint of the foot nearest the corner of the span it maps to, so that it carries
    a foot (a chair's leg, a shelf's side panel rather than the base between them).
    """
    middles = np.array([(lo[:2] + hi[:2]) / 2 for lo, hi in units])
    boxes = list(feet.values())
    half = scale * max(float(np.max(hi[:2] - lo[:2])) for lo, hi in units) / 2
    feet_lo = np.min([b[0][:2] for b in boxes], axis=0)
    feet_hi = np.max([b[1][:2] for b in boxes], axis=0)
    inner_lo, inner_hi = feet_lo + half, feet_hi - half
    inner_lo, inner_hi = (np.minimum(inner_lo, (feet_lo + feet_hi) / 2),
                          np.maximum(inner_hi, (feet_lo + feet_hi) / 2))
    m_lo, m_hi = middles.min(axis=0), middles.max(axis=0)
    span = np.where(m_hi - m_lo > 1e-9, m_hi - m_lo, 1.0)
    share = np.where(m_hi - m_lo > 1e-9, (middles - m_lo) / span, 0.5)
    out = []
    for k in range(len(units)):
        corner = feet_lo + share[k] * (feet_hi - feet_lo)
        foot = min(boxes, key=lambda b: float(np.linalg.norm(
            np.clip(corner, b[0][:2], b[1][:2]) - corner)))
        out.append(np.clip(inner_lo + share[k] * (inner_hi - inner_lo), foot[0][:2],
                           foot[1][:2]))
    return out
