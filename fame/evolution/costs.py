"""How much sense a move makes: the cost the plan draws moves by (:mod:`.crossover`).

Each part group of a population gets a :class:`Role` (its labels, on or off the floor, its
place and size in its shape, what it touches); an exchange costs what its incoming group gets
wrong against the outgoing one's role (:func:`exchange_cost`), an insertion what it gets wrong
where it lands (:func:`insertion_cost`, :func:`landing`, :func:`crowded`), and every label a
constraint still misses (:data:`COST`). :func:`costs` gives every move's cost; the plan draws
moves with weights ``exp(-cost / SPREAD)`` from its seed, so that the moves that make sense
come first.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry import placement
from .pool import labels_of, part_source, pieces_left

#: Points per axis of the grid on which the share of a box that parts take is measured.
GRID = 6

#: The spread of the drawn order about the moves' costs (:func:`draw`): a move one
#: ``SPREAD`` costlier is drawn before the cheaper one about a quarter of the time.
SPREAD = 0.35
#: A group is grounded where its lowest point lies within this share of its shape's height
#: of the floor (:data:`fame.geometry.placement.GROUNDED`).
GROUNDED = placement.GROUNDED
#: A group whose box fills more than this share of its shape's box is most of an object.
WHOLE = 0.4
#: An insertion whose group would land where the target's parts' boxes hold more than this
#: share of its box (:func:`landing`, :func:`taken_share`) has no room there: it would
#: replace a part (a top on a seat: a clone) or cross one.
CROWDED = 0.25
#: Labels of the parts that stand a shape on the floor (:data:`fame.sense.base.GROUND_LABELS`).
STANCE_LABELS = ("support", "rolling", "rocking")
#: The cost of a move (:func:`costs`), summed over what it gets wrong:
COST = {
    "labels": 1.5,        # an exchange of groups of other functional labels
    "one_labeled": 1.0,   # ... of a labeled group for an unlabeled one, or back
    "ground": 2.0,        # a group on the floor for one off it, or back (legs for a back)
    "place": 2.0,         # times the distance of their boxes, relative to their shapes'
    "size": 0.5,          # times the log of the uniform scale that fits one into the other
    "bounds": 3.0,        # times the log of that fit past the bounds (its scale or aspect):
                          # bounded, the incoming group cannot fill the place nor meet its parts
    "same": 8.0,          # groups of the same parts from the same sources (a duplicate)
    "count": 0.5,         # times the log2 of the ratio of their part counts (legs for a leg)
    "alike": 2.0,         # groups whose parts lie alike in their boxes (legs for legs, a top
                          # for a top): fitted in its place, the incoming one makes a clone
    "hanging": 1.0,       # per piece its leaving leaves behind more than the incoming
                          # group touched parts (it cannot hold them all together again)
    "contacts": 1.0,      # times the log2 of how many more parts the outgoing group touched
                          # than the incoming one did (legs cannot hold a shelf's boards)
    "insertion": 0.5,     # an insertion (it adds; an exchange of the same sense comes first)
    "stance": 3.0,        # an insertion of parts that stand their shape on the floor
    "casters": 1.0,       # ... but casters, under a shape that does not roll
    "whole": 2.0,         # ... of most of an object
    "idle": 1.5,          # ... of a group that has no functional label
    "no_context": 6.0,    # ... into a shape with none of its neighbours' labels
    "taken": 2.5,         # ... of a function its target has at the same height (a top on a
                          # top), or where it has no room (:func:`crowded`), each
    "deletion": 2.0,      # a deletion
    "missing": 2.5,       # per required label still missing after the move
}


@dataclass(frozen=True)
class Role:
    """What a part group does in its shape, as far as crossover tells roles apart.

    Attributes
    ----------
    lo, hi : (3,) float
        Its box relative to its shape's box (0 to 1 on every axis).
    size : (3,) float
        Its box's sides, metres.
    functional : frozenset of str
        Its functional labels (:data:`fame.sense.base.FUNCTIONAL`).
    grounded : bool
        Whether it reaches the floor (:data:`GROUNDED`).
    stance : bool
        Whether it stands its shape on the floor: grounded, with a part of
        :data:`STANCE_LABELS` that reaches the floor.
    share : float
        Its box's share of its shape's box.
    parts : int
    context : frozenset of str
        The labels of the parts it touches in its shape.
    touching : int
        How many parts outside it it touches in its shape.
    layout : (n, 6) float
        Its parts' boxes relative to its own box (low and high corners), sorted.
    pieces : int
        The pieces its shape's other parts fall into when it leaves
        (:func:`fame.evolution.pool.pieces_left`).
    sources : tuple of str
        Its parts' original shapes and parts (:func:`fame.evolution.pool.part_source`),
        sorted.
    casters : bool
        Whether it is a set of casters (:func:`fame.geometry.placement.is_casters`).
    """

    lo: np.ndarray
    hi: np.ndarray
    size: np.ndarray
    functional: frozenset
    grounded: bool
    stance: bool
    share: float
    parts: int
    context: frozenset
    touching: int
    layout: np.ndarray
    pieces: int
    sources: tuple
    casters: bool = False


def roles(member, extra=()) -> dict:
    """Group parts -> :class:`Role` of every evolution group of a population member, and of
    the ``extra`` part tuples (outgoing groups with the parts they hold, :func:`hanging`)."""
    from ..geometry.units import metres_per_unit
    from ..sense.base import FUNCTIONAL

    shape = member.shape
    boxes = part_boxes(shape)
    lo, hi = shape.vertices.min(axis=0), shape.vertices.max(axis=0)
    extent = np.maximum(hi - lo, 1e-12)
    metres = metres_per_unit(shape)
    floor = lo[2] + GROUNDED * extent[2]
    edges = member.contacts["graph"]["edges"]
    out = {}
    for parts in [g.parts for g in member.groups] + [tuple(sorted(e)) for e in extra]:
        mine = [p for p in parts if p in boxes]
        if not mine or parts in out:
            continue
        glo = np.min([boxes[p][0] for p in mine], axis=0)
        ghi = np.max([boxes[p][1] for p in mine], axis=0)
        touching = {b if a in parts else a for a, b in edges if (a in parts) != (b in parts)}
        grounded = bool(glo[2] <= floor)
        stance = any(boxes[p][0][2] <= floor and shape.part(p).label in STANCE_LABELS
                     for p in mine)
        gext = np.maximum(ghi - glo, 1e-12)
        layout = np.array(sorted(np.round(np.concatenate([(boxes[p][0] - glo) / gext,
                                                           (boxes[p][1] - glo) / gext]), 6)
                                 .tolist() for p in mine))
        labels = {shape.part(p).label for p in parts} - {None}
        out[parts] = Role((glo - lo) / extent, (ghi - lo) / extent, (ghi - glo) * metres,
                          frozenset(labels & set(FUNCTIONAL)), grounded, stance,
                          float(np.prod((ghi - glo) / extent)), len(parts),
                          frozenset(shape.part(p).label for p in touching
                                    if shape.part(p).label is not None), len(touching),
                          layout, pieces_left(shape, member.contacts, parts),
                          tuple(sorted(part_source(shape.part(p), shape.id) for p in mine)),
                          placement.is_casters(shape, mine, member.contacts))
    return out


def hanging(shape, contacts: dict, group) -> tuple:
    """The parts that hang on a group alone: where the group's leaving splits its shape's
    other parts into pieces, the parts of every piece but the largest (a chair's stretchers,
    held by its legs); ``()`` where the group's leaving splits nothing, where the largest
    piece has no functional part, or where a hanging part has a functional label or stands
    on the floor (it has a job of its own)."""
    import networkx as nx

    from ..sense.base import FUNCTIONAL

    graph = nx.Graph()
    graph.add_nodes_from(pid for pid in shape.part_ids if pid not in set(group))
    graph.add_edges_from((a, b) for a, b in contacts["graph"]["edges"]
                         if a in graph and b in graph)
    comps = sorted((sorted(c) for c in nx.connected_components(graph)),
                   key=lambda c: (-len(c), c))
    held = tuple(sorted(p for c in comps[1:] for p in c))
    if not held or not any(shape.part(p).label in FUNCTIONAL for p in comps[0]):
        return ()
    floor = shape.vertices[:, 2].min() + GROUNDED * np.ptp(shape.vertices[:, 2])
    boxes = part_boxes(shape)
    if any(shape.part(p).label in FUNCTIONAL or (p in boxes and boxes[p][0][2] <= floor)
           for p in held):
        return ()
    return held


#: Two groups are alike where, matched part to part, their parts' boxes relative to their
#: groups' boxes lie this close (share of the group's side, every corner).
ALIKE = 0.2


def alike(a: Role, b: Role) -> bool:
    """Whether two groups have as many parts, laid out alike in their boxes (see
    :data:`ALIKE`): one fitted into the other's box takes the other's form (a clone)."""
    if len(a.layout) != len(b.layout):
        return False
    left = list(range(len(b.layout)))
    for row in a.layout:
        gaps = [float(np.abs(row - b.layout[j]).max()) for j in left]
        k = int(np.argmin(gaps))
        if gaps[k] > ALIKE:
            return False
        left.pop(k)
    return True


def labelled_heights(shape) -> dict:
    """Label -> the ``(low, high)`` relative heights (0 to 1 of the shape's box) of each of
    a shape's functional parts with it."""
    from ..sense.base import FUNCTIONAL

    lo, hi = shape.vertices[:, 2].min(), shape.vertices[:, 2].max()
    height = max(hi - lo, 1e-12)
    out = {}
    for p in shape.parts:
        if p.label in FUNCTIONAL:
            z = shape.vertices[np.unique(shape.faces[shape.face_part == p.id]), 2]
            if len(z):
                out.setdefault(p.label, []).append(((z.min() - lo) / height,
                                                    (z.max() - lo) / height))
    return out


def exchange_cost(out: Role, incoming: Role) -> float:
    """How little sense it makes to put group ``incoming`` where group ``out`` was (0: the
    same role: the same functional labels, both on the floor or both off it, in about the
    same place of their shapes, of about the same size and part count)."""
    cost = 0.0
    if out.functional != incoming.functional:
        cost += COST["labels"] if out.functional and incoming.functional \
            else COST["one_labeled"]
    if out.grounded != incoming.grounded:
        cost += COST["ground"]
    place = (np.abs(out.lo - incoming.lo) + np.abs(out.hi - incoming.hi)).mean() / 2
    cost += COST["place"] * float(place)
    solid = (out.size > 0.01) & (incoming.size > 0.01)
    if incoming.size[2] < placement.BOARD * min(incoming.size[0], incoming.size[1]):
        solid[2] = False  # a board keeps its thickness (it is stretched between carriers)
    if solid.any():
        fill = np.log(out.size[solid] / incoming.size[solid])
        uniform = float(fill.mean())
        lo, hi = placement.SCALE_RANGE
        past = max(0.0, np.log(lo) - uniform, uniform - np.log(hi)) + max(
            0.0, float(fill.max() - fill.min()) - np.log(placement.MAX_ASPECT))
        cost += COST["size"] * abs(uniform) + COST["bounds"] * past
    if out.sources == incoming.sources:
        cost += COST["same"]
    cost += COST["count"] * abs(float(np.log2(out.parts / incoming.parts)))
    if alike(out, incoming):
        cost += COST["alike"]
    cost += COST["hanging"] * max(0, out.pieces - max(incoming.touching, 1))
    cost += COST["contacts"] * max(0.0, float(np.log2(max(out.touching, 1)
                                                      / max(incoming.touching, 1))))
    return cost


def insertion_cost(incoming: Role, target_labels, heights=None) -> float:
    """How little sense it makes to insert group ``incoming`` into a shape carrying
    ``target_labels`` (``heights``: its :func:`labelled_heights`): an insertion adds a
    function (a board, a basket, a back) where its neighbours' labels are and where the
    target has no part of that function at the same height, never a second stance nor
    most of an object; a set of casters goes under a shape that does not roll."""
    cost = COST["insertion"]
    if incoming.casters and "rolling" not in set(target_labels):
        return cost + COST["casters"]  # under the target (fame.geometry.compose.on_casters)
    if incoming.stance:
        cost += COST["stance"]
    if incoming.share > WHOLE:
        cost += COST["whole"]
    if not incoming.functional:
        cost += COST["idle"]
    if not incoming.context & set(target_labels):
        cost += COST["no_context"]
    low, high = float(incoming.lo[2]), float(incoming.hi[2])
    if any(lo <= high + 0.05 and hi >= low - 0.05
           for label in incoming.functional for lo, hi in (heights or {}).get(label, ())):
        cost += COST["taken"]
    return cost


def plan_roles(population: dict, all_moves: list) -> dict:
    """Shape id -> :func:`roles` of its groups and of the outgoing part lists of
    ``all_moves`` that are no group (a group with the parts hanging on it)."""
    extra = {}
    for move in all_moves:
        if move["outgoing"]:
            extra.setdefault(move["target"], set()).add(tuple(move["outgoing"]))
    return {sid: roles(m, extra.get(sid, ())) for sid, m in population.items()}


def part_boxes(shape) -> dict:
    """Part id -> ``(lo, hi)`` of every part of a shape that has faces."""
    out = {}
    for pid in shape.part_ids:
        v = shape.vertices[np.unique(shape.faces[shape.face_part == pid])]
        if len(v):
            out[pid] = (v.min(axis=0), v.max(axis=0))
    return out


def landing(donor, parts, target, donor_boxes: dict, target_boxes: dict,
            offsets=None):
    """The box an inserted group lands in (:func:`fame.geometry.placement.insertion_placement`
    on the parts' boxes, before it is bounded or stretched), or ``None`` where the target
    has none of its neighbours' labels (``offsets``: its
    :func:`~fame.geometry.placement.context_offsets`, computed where not given)."""
    if offsets is None:
        offsets = placement.context_offsets(donor.shape, parts, donor.contacts)
    mine = [donor_boxes[p] for p in parts if p in donor_boxes]
    if not mine:
        return None
    glo = np.min([b[0] for b in mine], axis=0)
    ghi = np.max([b[1] for b in mine], axis=0)
    anchors = []
    for label, (offset, size) in offsets.items():
        held = [target_boxes[p.id] for p in target.parts
                if p.label == label and p.id in target_boxes]
        if held:
            lo = np.min([b[0] for b in held], axis=0)
            hi = np.max([b[1] for b in held], axis=0)
            anchors.append(((lo + hi) / 2, offset, float(np.linalg.norm(hi - lo)) /
                            max(size, 1e-12)))
    if not anchors:
        return None
    scale = float(np.mean([r for _, _, r in anchors]))
    centre = np.mean([a + scale * o for a, o, _ in anchors], axis=0)
    half = scale * (ghi - glo) / 2
    return centre - half, centre + half


def taken_share(lo, hi, boxes: dict) -> float:
    """The share of a grid of :data:`GRID` points per axis over the box ``lo``-``hi`` that
    the boxes of a shape's parts hold (:func:`occupying_part`'s test, on boxes)."""
    axes = [np.linspace(lo[k], hi[k], GRID) for k in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    inside = np.zeros(len(grid), bool)
    for plo, phi in boxes.values():
        inside |= np.all((grid >= plo) & (grid <= phi), axis=1)
    return float(inside.mean())


#: A part's box overlaps an inserted group's box by more than this many metres along every
#: axis: the group would sink into the part or run through it.
OVERLAP = 0.02


def crowded(box, target, boxes: dict, carriers=()) -> bool:
    """Whether an inserted group landing in ``box`` (:func:`landing`) has no room there:
    the target's parts' boxes hold more than :data:`CROWDED` of it, or a part that does not
    carry it (its label is not one of ``carriers``, the labels the group touched in its
    source: a board lies between legs, it does not cross a seat) overlaps it by more than
    :data:`OVERLAP` along every axis. ``False`` where it lands nowhere (``box`` ``None``)."""
    if box is None:
        return False
    if taken_share(*box, boxes) > CROWDED:
        return True
    from ..geometry.units import metres_per_unit

    depth = OVERLAP / metres_per_unit(target)
    lo, hi = box
    for pid, (plo, phi) in boxes.items():
        if target.part(pid).label in set(carriers):
            continue
        if np.all(np.minimum(hi, phi) - np.maximum(lo, plo) > depth):
            return True
    return False


def costs(population: dict, all_moves: list, required, role=None) -> list:
    """The cost of every move (see :data:`COST`): what it gets wrong, summed; the moves
    that make sense cost least and are drawn first (:func:`draw`). ``role``: the
    members' :func:`roles` by shape id, where already known."""
    required = set(required)
    role = role or plan_roles(population, all_moves)
    labels = {sid: labels_of(m.shape) for sid, m in population.items()}
    heights = {sid: labelled_heights(m.shape) for sid, m in population.items()}
    boxes = {sid: part_boxes(m.shape) for sid, m in population.items()}
    landed = {}
    out = []
    for move in all_moves:
        a, b = move["target"], move["partner"]
        incoming = role[b].get(tuple(move["incoming"])) if move["incoming"] else None
        if move["operation"] == "deletion":
            cost = COST["deletion"]
        elif move["operation"] == "insertion":
            cost = insertion_cost(incoming, labels[a], heights[a]) if incoming \
                else COST["no_context"]
            key = (a, b, tuple(move["incoming"]))
            if key not in landed:
                landed[key] = incoming is not None and crowded(
                    landing(population[b], move["incoming"], population[a].shape, boxes[b],
                            boxes[a]), population[a].shape, boxes[a], incoming.context)
            if landed[key]:
                cost += COST["taken"]
        else:
            gone = role[a].get(tuple(move["outgoing"]))
            cost = exchange_cost(gone, incoming) if gone and incoming else COST["no_context"]
        added = {population[b].shape.part(p).label for p in move["incoming"]}
        cost += COST["missing"] * len(required - labels[a] - added)
        out.append(round(float(cost), 9))
    return out
