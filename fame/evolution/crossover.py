"""One generation's crossovers: Algorithm 1 of the seed under a budget (3.2, 3.2.2).

For every ordered pair of population shapes ``S_A != S_B``:

* if ``S_A`` carries every label of ``L_user``, every part group ``g_A`` of
  ``S_A`` that carries no label of ``L_user`` is exchanged for every group
  ``g_B`` of ``S_B`` that can hold together what ``g_A`` held
  (:func:`fame.evolution.pool.can_rejoin`: a group whose leaving splits ``S_A``
  into ``k`` pieces is exchanged only for groups that touched at least ``k``
  parts in their own shape; the others would leave the offspring in pieces), and every labeled ``g_B`` is inserted into ``S_A`` (the
  null group on ``S_A``'s side); with ``deletions``, every such ``g_A`` is
  also exchanged for the null group on ``S_B``'s side, that is deleted (off by
  default: the evolution figures of the docs were made without);
* if labels are missing, the groups of ``S_B`` that carry a missing label are
  inserted into ``S_A`` or exchanged for an allowed ``g_A``; if ``S_B`` has none,
  ``S_A`` and ``S_B`` exchange groups as above. Every label still missing after
  that is added from a group carrying it, from ``S_B`` if it has one, else drawn
  with the seed from the pool of all part groups of the population, placed by
  insertion or by exchange with an allowed group of ``S_A`` (in an order drawn
  with the seed; the other is tried if the first fails). A candidate whose
  missing labels cannot all be added is dropped.

An insertion whose place is taken (the target's parts fill more than
:data:`TAKEN` of the inserted group's box) becomes an exchange of the smallest
allowed group holding the part that fills it most.

The *moves* (first steps) of all pairs are listed in a fixed order and
drawn with the seed, one after the other. Each drawn move is composed at once,
so the plan records the resolved steps (every later step, every fallback) that
the offspring jobs replay exactly, and each candidate's status: ``composed``,
or dropped with its reason. A candidate that is a clone of one of its parents or of
a candidate composed before it on the same target (:mod:`fame.evolution.clones`),
or whose relation graph falls into pieces, is dropped here (``clone``,
``disconnected``: the offspring job's own test), and moves are
drawn until ``budget`` candidates are composed, or :data:`TRIES` times
``budget`` moves are tried.

Moves that make sense first (where the plan runs the sense checks, ``plan(sense=True)``,
the default): every move gets a *cost*, what it gets wrong as furniture, summed
(:data:`COST`, :func:`costs`), from the *roles* of its groups (:class:`Role`: their
functional labels, whether they reach the floor or stand their shape on it, their place
and size in their shape, their parts' layout, what they touch). An exchange costs
nothing where the incoming group has the outgoing one's role (legs for legs, a top for a
top, a back for a back: the same functional labels, both on the floor or off it, about
the same place and size relative to their shapes, a fit within the placement's bounds,
touching as many parts), and more for each thing it gets wrong; two groups laid out alike
(:func:`alike`) cost more too, since fitted in the same place they make a clone. An
insertion costs little where it adds a function with room for it (:func:`crowded`: a
board between a chair's legs, where nothing of the target stands) and much where it
inserts a second stance or most of an object, or a function the target has at that
height. Each label still missing after the move costs :data:`COST` ``missing``. The moves
are drawn without replacement with weights falling with their cost (:func:`draw`, the
seed's Gumbel keys), so the same config makes the same plan. While the plan is composed
a move that would make about the offspring of one already composed or found a clone is
passed over (:func:`repeats`), and the later moves of a place whose moves failed
:data:`FAILS` times come :data:`DEFER` later (:func:`_walk`). A group whose leaving would
leave parts hanging on it alone takes them with it (:func:`hanging`: a chair's legs with
their stretchers, for an office chair's star base), and a missing label is added the way
that costs least (:func:`_add_label`). Composed candidates are screened with the offspring
jobs' own checks (:func:`screen`, with :mod:`fame.sense`'s): one that fails is dropped
with the job's reason and does not count toward the budget; :data:`SENSE_TRIES` times
``budget`` moves are tried. Insertions and exchanges of boards are stretched between the
parts that carry them (:func:`fame.geometry.placement.span_fit`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import FameError
from ..geometry import placement
from .overlap import INTERPENETRATION
from .plans import TAG_DIGITS, offspring_id, plan_digest
from .costs import (SPREAD, alike, costs, exchange_cost, hanging, insertion_cost,
                    labelled_heights, plan_roles)
from .pool import (allowed_outgoing, can_rejoin, evolution_groups, labels_of, neighbours,
                   pieces_left, signature)

#: Share of an inserted group's box that the target's parts may fill before the
#: place counts as taken.
TAKEN = 0.5
#: Grid points per axis of the place-taken test.
GRID = 6
#: Plan format.
FORMAT = "fame-crossover/3"


@dataclass
class Member:
    """A population shape with what crossover needs of it.

    Attributes
    ----------
    shape : fame.geometry.shape.Shape
        With its labels (given or carried).
    contacts : dict
        Its contacts artefact.
    groups : list of Group
        Its evolution part groups (:func:`fame.evolution.pool.evolution_groups`).
    """

    shape: object
    contacts: dict
    groups: list

    @classmethod
    def of(cls, shape, contacts: dict, groups: dict, max_added: int):
        """Build from a shape and its contacts and groups artefacts."""
        return cls(shape, contacts, evolution_groups(shape, groups, max_added))


#: The tag of a plan's ids while it is composed (no plan tag is this word).
PROVISIONAL = "plan"


def retag(data: dict, shapes: dict, tag: str) -> None:
    """Give a plan's candidates (and its composed ``shapes``) the ids of plan ``tag``, in place."""
    generation = data["generation"]
    old = f"gen{generation}_{data['tag']}_o"
    new = f"gen{generation}_{tag}_o"
    for c in data["candidates"]:
        c["id"] = c["id"].replace(old, new)
        if c.get("reason"):
            c["reason"] = c["reason"].replace(old, new)
    for shape in shapes.values():
        shape.id = shape.id.replace(old, new)
    shapes.update({k.replace(old, new): shapes.pop(k) for k in list(shapes)})
    data["tag"] = tag


# ------------------------------------------------------------------ moves
def moves(population: dict, required, deletions: bool = False, extend: bool = True) -> list:
    """Every first step of every ordered pair, in a fixed order (see the module doc).

    With ``extend``, an allowed group whose leaving would leave parts hanging on it alone
    (:func:`hanging`: a chair's stretchers, held by its legs) and that
    :func:`~fame.evolution.pool.can_rejoin` would refuse for a group takes those parts
    with it instead: the chair's legs and stretchers are exchanged for an office chair's
    star base.

    Returns
    -------
    list of dict
        ``{"target", "partner", "operation", "outgoing", "incoming"}`` (part
        lists; ``outgoing`` is ``None`` for an insertion, ``incoming`` empty
        for a deletion).
    """
    required = set(required)
    out = []
    ids = sorted(population)
    reach = {(m.shape.id, g.parts): neighbours(m.contacts, g.parts)
             for m in population.values() for g in m.groups}
    for a in ids:
        missing = required - labels_of(population[a].shape)
        allowed = allowed_outgoing(population[a].groups, required)
        pieces = {ga.parts: pieces_left(population[a].shape, population[a].contacts, ga.parts)
                  for ga in allowed}
        held = {ga.parts: hanging(population[a].shape, population[a].contacts, ga.parts)
                for ga in allowed if pieces[ga.parts] > 1} if extend else {}
        for b in ids:
            if a == b:
                continue
            gb_all = population[b].groups
            carrying = [g for g in gb_all if set(g.labels) & missing]
            incoming = carrying if missing and carrying else gb_all
            for gb in incoming:
                if gb.labels:
                    out.append(_move(a, b, "insertion", None, gb))
                for ga in allowed:
                    if can_rejoin(pieces[ga.parts], reach[b, gb.parts]):
                        out.append(_move(a, b, "exchange", ga, gb))
                    elif held.get(ga.parts):
                        move = _move(a, b, "exchange", ga, gb)
                        move["outgoing"] = sorted(set(ga.parts) | set(held[ga.parts]))
                        out.append(move)
            if deletions and not missing:
                out += [_move(a, b, "deletion", ga, None) for ga in allowed]
    return out


def _move(a, b, operation, ga, gb) -> dict:
    return {"target": a, "partner": b, "operation": operation,
            "outgoing": None if ga is None else list(ga.parts),
            "incoming": [] if gb is None else list(gb.parts)}


def draw(all_moves: list, count: int, seed: int, generation: int, costs=None) -> list:
    """``count`` moves drawn with the seed, in the order drawn (all if it covers them).

    Without ``costs`` every order is as likely (a permutation drawn with the seed). With
    them (one per move, :func:`costs`), the moves are drawn one after the other without
    replacement, each with a weight ``exp(-cost / SPREAD)``: moves that make sense come
    first, and moves of about the same sense in an order drawn with the seed (the
    Gumbel-top-k draw: the moves sorted by ``cost - SPREAD * g``, ``g`` drawn from a
    standard Gumbel distribution with the same generator)."""
    if costs is None:
        rng = np.random.default_rng([seed, generation])
        pick = rng.permutation(len(all_moves))[:count]
    else:
        pick = np.argsort(draw_keys(costs, seed, generation), kind="stable")[:count]
    return [all_moves[i] for i in pick]


def draw_keys(costs, seed: int, generation: int) -> np.ndarray:
    """The keys :func:`draw` sorts moves of these ``costs`` by: ``cost - SPREAD * g``."""
    rng = np.random.default_rng([seed, generation])
    return np.asarray(costs, float) - SPREAD * rng.gumbel(size=len(costs))


def pieces(shape, params) -> int:
    """How many connected pieces a composed shape's relation graph has (the offspring job's
    connectivity test, :func:`fame.geometry.contacts.relation_graph` of its contacts)."""
    return len(found_contacts(shape, params)["graph"]["components"])


def box_pieces(shape, params) -> int:
    """How many pieces a composed shape's parts' boxes, grown by the contact threshold, fall
    into (:func:`fame.geometry.contacts.box_pieces`): where more than one, its relation
    graph has more than one component too, so the plan drops it without looking for its
    contacts."""
    from ..geometry.contacts import box_pieces as pieces_of
    from ..sense.base import View

    view = View(shape)
    return pieces_of(view.boxes, params.contact_threshold * view.diagonal)


def found_contacts(shape, params) -> dict:
    """A composed shape's contacts, as the offspring job finds them (``params``: the run's
    preprocessing)."""
    from ..geometry.contacts import find_contacts

    return find_contacts(shape, params.contact_threshold, params.contact_spread,
                         params.contact_samples, params.seed)


def screen(shape, found: dict, checks, lowest=None, sources=None):
    """Why its offspring job would drop a composed candidate before scoring it, or ``None``.

    The job's own checks (:func:`fame.evolution.offspring.verdict` on the contacts
    ``found``: stability, interpenetration, function, height, a person's room and, where
    ``checks.sense``, the sense checks that need no scores,
    :func:`fame.sense.checks.geometric`, on the contacts' relation graph; ``lowest``: its
    lowest parent's height, ``sources``: original id -> shape); only the arrangement
    prior, which needs the scores, is left to the job. A candidate dropped here does not
    count toward the plan's budget."""
    from .offspring import verdict

    return verdict(shape, found, checks, lowest, sources)["reason"]


# ------------------------------------------------------------------ composition
class Dropped(Exception):
    """A candidate that cannot be made; the message is its reason."""


class Builder:
    """An offspring under construction: the shape, its parts' parents, its steps.

    Parameters
    ----------
    member : Member
        The target ``S_A``.
    shape_id : str
        The offspring's id.
    allowed_groups : list of Group
        The target's groups that may leave it (no required label).
    bounds : fame.geometry.placement.Bounds, optional
        How far a placed part may change against its source.
    """

    def __init__(self, member: Member, shape_id: str, allowed_groups=(), bounds=None):
        self.target = member
        self.bounds = bounds
        self.allowed_groups = list(allowed_groups)
        self.shape = member.shape
        self.id = shape_id
        self.origin = {pid: member.shape.id for pid in member.shape.part_ids}
        self.steps, self.placements = [], []
        self.outgoing_used = set()

    def _target_contacts(self) -> dict:
        """The target's contacts among the parts still present (the first step's are exact)."""
        present = set(self.shape.part_ids)
        c = self.target.contacts
        return {**c, "pairs": [p for p in c["pairs"] if set(p["parts"]) <= present]}

    def exchange(self, outgoing, donor: Member, incoming, label=None, note=None) -> None:
        """Exchange ``outgoing`` parts of the offspring for ``incoming`` parts of ``donor``."""
        from ..geometry.compose import exchange

        offset = max(self.shape.part_ids) + 1
        try:
            shape = exchange(self.shape, outgoing, donor.shape, incoming, self.id,
                             self._target_contacts(), donor.contacts, self.bounds)
        except placement.OutOfBounds as exc:
            raise Dropped(str(exc)) from None
        self._record(shape, offset, donor, incoming, "exchange", outgoing, label, note)

    def insert(self, donor: Member, incoming, label=None, check_place: bool = True) -> None:
        """Insert ``incoming`` parts of ``donor``; an exchange instead if the place is taken
        (``check_place=False`` inserts as recorded, when a plan is replayed). Casters put
        under the offspring (:func:`fame.geometry.compose.on_casters`) take no part's place.

        Raises
        ------
        Dropped
            If the offspring has none of the labels around the group in its
            donor, or the place is taken by a part no allowed group holds.
        """
        from ..geometry.compose import insert

        offset = max(self.shape.part_ids) + 1
        try:
            shape = insert(self.shape, donor.shape, incoming, self.id, donor.contacts,
                           self.bounds)
        except FameError as exc:
            raise Dropped(f"insertion impossible: {exc.message}") from None
        except placement.OutOfBounds as exc:
            raise Dropped(str(exc)) from None
        new = [p for p in shape.part_ids if p >= offset]
        under = (shape.lineage or {}).get("placement", {}).get("fit") == "casters"
        occupant = occupying_part(self.shape, shape.subset(new).vertices) \
            if check_place and not under else None
        if occupant is None:
            self._record(shape, offset, donor, incoming, "insertion", None, label, None)
            return
        group = self._allowed_holding(occupant)
        if group is None:
            raise Dropped(f"insertion place taken by part {occupant} "
                          f"({self.shape.part(occupant).name}), which no allowed group holds")
        self.exchange(list(group.parts), donor, incoming, label,
                      f"insertion place taken by part {occupant}")

    def delete(self, outgoing) -> None:
        """Delete ``outgoing`` parts (an exchange for the null group).

        Raises
        ------
        Dropped
            If no part would be left.
        """
        keep = [pid for pid in self.shape.part_ids if pid not in set(outgoing)]
        if not keep:
            raise Dropped("deletion would leave no part")
        from ..geometry.compose import inherited

        shape = self.shape.subset(keep, shape_id=self.id)
        shape.parts = [inherited(p, self.shape.id, p.id) for p in shape.parts]
        shape.lineage, shape.meta = None, {}
        self._record(shape, max(self.shape.part_ids) + 1, None, [], "deletion", outgoing, None,
                     None)

    def _allowed_holding(self, part_id):
        """The smallest allowed group of the target that holds ``part_id`` and is still whole."""
        present = set(self.shape.part_ids)
        options = [g for g in self.allowed() if part_id in g.parts]
        options = [g for g in options if set(g.parts) <= present]
        return min(options, key=lambda g: (len(g.parts), g.parts), default=None)

    def allowed(self) -> list:
        """The target's allowed outgoing groups not yet exchanged (set by the plan)."""
        return [g for g in self.allowed_groups if not set(g.parts) & self.outgoing_used]

    def _record(self, shape, offset, donor, incoming, operation, outgoing, label, note) -> None:
        origin = {pid: who for pid, who in self.origin.items() if pid in set(shape.part_ids)}
        for pid in shape.part_ids:
            if pid >= offset:
                origin[pid] = donor.shape.id
        self.origin = origin
        self.outgoing_used |= set(outgoing or [])
        step = {"operation": operation, "donor": None if donor is None else donor.shape.id,
                "incoming": sorted(incoming),
                "outgoing": sorted(outgoing) if outgoing is not None else None,
                "label": label, "placement": (shape.lineage or {}).get("placement")}
        if note:
            step["note"] = note
        self.steps.append(step)
        self.shape = shape

    def lineage(self, generation: int, population: dict) -> dict:
        """The offspring's lineage: parents, operation, steps, parts per parent, generation."""
        parents = list(dict.fromkeys([self.target.shape.id] +
                                     [s["donor"] for s in self.steps if s["donor"]]))
        first = self.steps[0]
        return {"generation": generation, "parents": parents,
                "operation": "+".join(s["operation"] for s in self.steps),
                "replaced": first["outgoing"] or [], "steps": self.steps,
                "parent_categories": {p: list(population[p].shape.categories) for p in parents},
                "parent_parts": {p: sorted(k for k, v in self.origin.items() if v == p)
                                 for p in parents}}


def occupying_part(shape, placed_vertices):
    """The part of ``shape`` that takes an inserted group's place, or ``None``.

    The place is taken when the boxes of ``shape``'s parts hold more than
    :data:`TAKEN` of a grid over the inserted group's box; the part holding
    most of the grid is returned.
    """
    lo, hi = placed_vertices.min(axis=0), placed_vertices.max(axis=0)
    axes = [np.linspace(lo[k], hi[k], GRID) for k in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    inside_any = np.zeros(len(grid), bool)
    best, best_count = None, 0
    for pid in shape.part_ids:
        v = shape.vertices[np.unique(shape.faces[shape.face_part == pid])]
        plo, phi = v.min(axis=0), v.max(axis=0)
        inside = np.all((grid >= plo) & (grid <= phi), axis=1)
        inside_any |= inside
        if inside.sum() > best_count:
            best, best_count = pid, int(inside.sum())
    return best if inside_any.mean() > TAKEN else None


def build(move: dict, shape_id: str, population: dict, required, rng, pool: list,
          generation: int, bounds=None, sense=None):
    """Compose one candidate: its first step, then the labels still missing.

    ``sense`` (group roles of every member, :func:`roles`, by shape id) makes a missing
    label's group and step the one that makes most sense, with the seed's draw among
    those of about the same sense (:func:`_add_label`); without it they are drawn
    uniformly, as Algorithm 1 does.

    Returns
    -------
    Builder
        The composed offspring (``builder.shape``) and its steps.

    Raises
    ------
    Dropped
        With the reason the candidate cannot be made.
    """
    required = set(required)
    a, b = population[move["target"]], population[move["partner"]]
    builder = Builder(a, shape_id, allowed_outgoing(a.groups, required), bounds)
    missing_before = required - labels_of(a.shape)
    first_label = _label_added(move["incoming"], b, missing_before)
    if move["operation"] == "insertion":
        builder.insert(b, move["incoming"], first_label)
    elif move["operation"] == "deletion":
        builder.delete(move["outgoing"])
    else:
        builder.exchange(move["outgoing"], b, move["incoming"], first_label)
    for label in sorted(required):
        if label in labels_of(builder.shape):
            continue
        _add_label(builder, label, b, pool, population, rng, sense)
    return builder


def _label_added(parts, member, missing):
    labels = {member.shape.part(p).label for p in parts} & missing
    return ",".join(sorted(labels)) or None


def _add_label(builder, label, partner, pool, population, rng, sense=None) -> None:
    """Add a group carrying ``label``: from the partner if it has one, else from the pool.

    Without ``sense`` the group, the order of insertion and exchange and the exchanged
    group are drawn uniformly with ``rng``. With it (group roles by shape id,
    :func:`roles`), every way to add the label (the group inserted, or exchanged for
    each allowed group of the target still whole) gets its cost (:func:`insertion_cost`,
    :func:`exchange_cost`) and they are tried cheapest first, in an order drawn with
    ``rng`` (:func:`draw`'s Gumbel keys), at most :data:`LABEL_TRIES` of them.
    """
    options = [g for g in partner.groups if label in g.labels]
    if not options:
        options = [g for g in pool if label in g.labels]
    if not options:
        raise Dropped(f"missing label {label}: no part group of the population carries it")
    if sense is not None:
        _add_label_sensibly(builder, label, options, population, rng, sense)
        return
    group = options[int(rng.integers(len(options)))]
    order = ["insertion", "exchange"] if rng.random() < 0.5 else ["exchange", "insertion"]

    def drawn_outgoing():  # drawn only when the exchange is tried, as Algorithm 1 draws it
        allowed = builder.allowed()
        if not allowed:
            raise Dropped("no allowed group left to exchange")
        return allowed[int(rng.integers(len(allowed)))]

    _first_that_works(builder, label, [(op, group, drawn_outgoing) for op in order], population)


#: Most ways to add a missing label tried (:func:`_add_label` with sense).
LABEL_TRIES = 3


def _add_label_sensibly(builder, label, options, population, rng, sense) -> None:
    target = builder.target
    labels = labels_of(builder.shape)
    heights = labelled_heights(builder.shape)
    mine = sense.get(target.shape.id, {})
    ways = []
    for group in options:
        incoming = sense.get(group.shape, {}).get(group.parts)
        if incoming is None:
            continue
        ways.append((insertion_cost(incoming, labels, heights), "insertion", group, None))
        for out in builder.allowed():
            gone = mine.get(out.parts)
            if gone is not None:
                ways.append((exchange_cost(gone, incoming), "exchange", group, out))
    if not ways:
        raise Dropped(f"cannot add missing label {label} (no group of known role carries it)")
    keys = np.array([w[0] for w in ways]) - SPREAD * rng.gumbel(size=len(ways))
    chosen = [ways[int(k)] for k in np.argsort(keys, kind="stable")[:LABEL_TRIES]]
    _first_that_works(builder, label, [(op, g, out) for _, op, g, out in chosen], population)


def _first_that_works(builder, label, ways, population) -> None:
    """Add ``label`` by the first of ``ways`` (``(operation, group, outgoing)``: the
    outgoing group of an exchange, or a function that draws it when it is tried, or
    ``None`` for an insertion) that works; else drop the candidate with every way's
    reason."""
    reasons = []
    for operation, group, out in ways:
        donor = population[group.shape]
        try:
            if operation == "insertion":
                builder.insert(donor, list(group.parts), label)
            else:
                out = out() if callable(out) else out
                builder.exchange(list(out.parts), donor, list(group.parts), label)
            return
        except Dropped as exc:
            reasons.append(f"{operation}: {exc}")
    raise Dropped(f"cannot add missing label {label} ({'; '.join(reasons)})")


# ------------------------------------------------------------------ the plan
#: Two inserted groups are of a size where each side (metres) is within this factor of
#: the other's.
SIZE_FACTOR = 1.5


def _key(move: dict) -> tuple:
    return move["target"], move["operation"], tuple(move["outgoing"] or ())


#: A place (a target's outgoing group, or insertions into a target from one partner) whose
#: moves have failed this many times has its later moves deferred (:func:`_walk`).
FAILS = 3


def _place(move: dict) -> tuple:
    """Where a move changes its target: the outgoing group, or for an insertion the partner
    it inserts from."""
    if move["operation"] == "insertion":
        return move["target"], "insertion", move["partner"]
    return _key(move)


#: How much later (in cost) a deferred move comes (:func:`_walk`).
DEFER = 2.0


def _walk(all_moves: list, keys, failed: dict, deferred: list):
    """The moves in the order :func:`draw` gives them (by ``keys``, :func:`draw_keys`),
    but a move on a place that has failed :data:`FAILS` times by the time it comes
    (``failed``: place -> failures, filled in as the moves are tried) is deferred once:
    it comes :data:`DEFER` later in cost (and is listed in ``deferred``): the other
    moves on such a place would most likely fail as the first did (a bench's panel
    exchanged for a shelf's panels, board after board)."""
    import heapq

    heap = [(float(k), i, False) for i, k in enumerate(keys)]
    heapq.heapify(heap)
    while heap:
        key, i, late = heapq.heappop(heap)
        move = all_moves[i]
        if not late and failed.get(_place(move), 0) >= FAILS:
            deferred.append(move)
            heapq.heappush(heap, (key + DEFER, i, True))
            continue
        yield move


def remember(move: dict, made: dict, role: dict) -> None:
    """Record a move whose offspring was composed, or was a clone or a duplicate: another
    move that would make about the same offspring repeats it (:func:`repeats`)."""
    incoming = role.get(move["partner"], {}).get(tuple(move["incoming"]))
    if incoming is not None:
        made.setdefault(_key(move), []).append(incoming)


def repeats(move: dict, made: dict, role: dict) -> bool:
    """Whether a move would make about the offspring of a move :func:`remember` recorded:
    on the same target, the same group out (or an insertion), a group in of the same
    functional labels laid out alike (:func:`alike`; an inserted one also of about the same
    size, :data:`SIZE_FACTOR`): fitted in the same place, it would make a clone. Such a
    move is passed over, not tried."""
    incoming = role.get(move["partner"], {}).get(tuple(move["incoming"]))
    if incoming is None:
        return False
    for other in made.get(_key(move), ()):
        if other.functional != incoming.functional or not alike(other, incoming):
            continue
        if move["operation"] != "insertion":
            return True
        ratio = np.maximum(other.size, 1e-3) / np.maximum(incoming.size, 1e-3)
        if np.all(ratio <= SIZE_FACTOR) and np.all(ratio >= 1 / SIZE_FACTOR):
            return True
    return False


#: Moves tried per candidate of the budget, at most: a move whose offspring is a clone of
#: a parent or of an earlier candidate, or falls into pieces, is recorded as dropped and the next drawn move is tried.
TRIES = 4
#: ... where the plan screens its candidates with the offspring jobs' checks (``sense``):
#: most moves' candidates are dropped there, before they count toward the budget, so more
#: of them are tried (the default parents' first generation has its 16th valid offspring
#: at about the 450th move tried).
SENSE_TRIES = 8


def clone_of(points, parents, population: dict, parent_points: dict, composed: dict):
    """``clone of ID: ...`` where a composed shape's surface (its
    :func:`~fame.evolution.clones.dense_points`) lies within
    :data:`fame.evolution.clones.THRESHOLD` of one of its ``parents``' or of a candidate
    composed before it in this plan (``composed``: id -> points, those of the same
    target: a cheap first cull, as the generation sets aside any clone of a better-ranked
    offspring, :func:`fame.evolution.generation.generation_clones`), else ``None``
    (``parent_points`` caches the parents' dense samples)."""
    from . import clones

    near = {}
    for pid in parents:
        if pid in population:
            if pid not in parent_points:
                parent_points[pid] = clones.dense_points(population[pid].shape)
            near[pid] = parent_points[pid]
    for what, others in (("its parent's", near), ("a candidate's composed before it", composed)):
        other, distance = clones.find_clone(points, others)
        if other is not None:
            return (f"clone of {other}: its surface lies {distance:.2%} of its box diagonal "
                    f"from {what} (Chamfer; under {clones.THRESHOLD:.1%} is a clone)")
    return None


def plan(population: dict, generation: int, required, budget: int, seed: int,
         max_units: int, log=None, deletions: bool = False, inputs: str = "", params=None,
         bounds=None, interpenetration=None, sense: bool = True, originals=None,
         arrangement: bool = False):
    """The crossover plan of one generation and its composed offspring.

    Parameters
    ----------
    population : dict
        Id -> :class:`Member`, the shapes of ``G(i-1)``.
    generation : int
        ``i``.
    required : list of str
        ``L_user`` for this generation.
    budget : int
        Candidates to compose in one piece (``evolution.crossovers``): moves are drawn
        with the seed and tried in turn, at most :data:`TRIES` (:data:`SENSE_TRIES` with
        ``sense``) times ``budget`` of them.
    seed : int
    max_units : int
        Most units (symmetry groups and lone parts) an offspring may have.
    deletions : bool
        Also exchange allowed groups for the null group, that is delete them.
    inputs : str
        A digest of the population's artefacts (``selected.json`` holds one per
        shape); it enters the plan's digest, so a remade parent makes another plan.
    params : fame.geometry.preprocess.PreprocessParams, optional
        The contact detection of the connectivity test (default parameters if not given).
    bounds : fame.geometry.placement.Bounds, optional
        How far a placed part may change against its source (recorded in the plan's
        ``bounds``, which its replay uses).
    interpenetration : float, optional
        The offspring jobs' largest share of a part inside a part of another original
        shape (recorded in the plan; default
        :data:`fame.evolution.offspring.INTERPENETRATION`).
    sense : bool
        Whether the offspring jobs run the sense checks (:mod:`fame.sense`; recorded in
        the plan's ``sense``). Where they do, the plan makes sense of its moves too: the
        moves that make sense are drawn first (:func:`costs`, :func:`draw`), a move that
        would repeat a clone or a composed candidate is passed over (:func:`repeats`),
        a place whose moves keep failing comes later (:func:`_walk`), groups take the
        parts hanging on them (:func:`moves`' ``extend``), missing labels are added the
        way that makes most sense (:func:`build`), up to :data:`SENSE_TRIES` times
        ``budget`` moves are tried, and every candidate is screened with its offspring
        job's own checks (:func:`screen`): one that fails them is dropped with the
        job's reason and does not count toward the budget. Without, the plan is
        Algorithm 1's: moves drawn uniformly, :data:`TRIES` times ``budget`` of them.
    originals : dict, optional
        Original shape id -> shape (the run's ``gen0``): where the offspring's parts
        first came from (the sense checks' sources; the population's shapes where not
        given).

    Returns
    -------
    data : dict
        The plan (``candidates`` with their steps, status and reason, the pool
        and move counts, a ``message`` when the constraints cannot be met), its
        ``digest`` and ``tag`` (:mod:`fame.evolution.plans`): the candidates'
        ids are ``genN_TAG_oNNNN``.
    shapes : dict
        Candidate id -> composed :class:`fame.geometry.shape.Shape` of the kept ones.
    """
    from ..functionality.matching import shape_units
    from . import clones

    required = sorted(set(required))
    bounds = bounds or placement.BOUNDS
    pool = [g for m in population.values() for g in m.groups]
    carried = set().union(*(labels_of(m.shape) for m in population.values())) \
        if population else set()
    absent = [label for label in required if label not in carried]
    message = None
    if absent:
        message = (f"no shape of the population carries {', '.join(absent)}: no candidate can "
                   f"satisfy the constraints {required}; the generation is empty")
    all_moves = [] if absent or len(population) < 2 else moves(population, required, deletions,
                                                                extend=sense)
    tries = (SENSE_TRIES if sense else TRIES) * budget
    failed, deferred = {}, []
    if sense:
        role = plan_roles(population, all_moves)
        order = _walk(all_moves, draw_keys(costs(population, all_moves, required, role), seed,
                                           generation), failed, deferred)
    else:  # Algorithm 1's uniform draw
        role, order = None, iter(draw(all_moves, tries, seed, generation))
    sources = originals or {sid: m.shape for sid, m in population.items()}
    from .offspring import Checks, lowest_parent

    checks = Checks(bounds, INTERPENETRATION if interpenetration is None else interpenetration,
                    sense)
    seen = {signature(m.shape): sid for sid, m in population.items()}
    candidates, shapes, parent_points, composed = [], {}, {}, {}
    if params is None:
        from ..geometry.preprocess import PreprocessParams

        params = PreprocessParams()
    drawn, made, skipped = [], {}, 0
    for move in order:
        if len(shapes) >= budget or len(drawn) >= tries:
            break
        if sense and repeats(move, made, role):
            skipped += 1
            continue
        k = len(drawn)
        drawn.append(move)
        cid = offspring_id(generation, PROVISIONAL, k)
        entry = {"id": cid, "target": move["target"], "partner": move["partner"],
                 "move": {"operation": move["operation"], "outgoing": move["outgoing"],
                          "incoming": move["incoming"]}}
        rng = np.random.default_rng([seed, generation, k])
        try:
            builder = build(move, cid, population, required, rng, pool, generation, bounds,
                            role)
            shape = builder.shape
            shape.lineage = builder.lineage(generation, population)
            units = len(shape_units(shape))
            if units > max_units:
                raise Dropped(f"too large: {units} units (at most {max_units})")
            sig = signature(shape)
            if sig in seen:
                raise Dropped(f"duplicate of {seen[sig]} (same parts from the same sources)")
            missing = sorted(set(required) - labels_of(shape))
            if missing:
                raise Dropped(f"missing labels {missing}")
            apart = box_pieces(shape, params)
            if apart > 1:
                raise Dropped(f"disconnected: the parts' boxes fall into {apart} pieces")
            points = clones.dense_points(shape)
            twin = clone_of(points, shape.lineage["parents"], population, parent_points,
                            composed.get(move["target"], {}))
            if twin:
                raise Dropped(twin)
            found = found_contacts(shape, params)
            count = len(found["graph"]["components"])
            if count > 1:
                raise Dropped(f"disconnected: the relation graph has {count} components")
            why = screen(shape, found, checks, lowest_parent(shape, population), sources) \
                if sense else None
            if why is not None:
                raise Dropped(why)
        except Dropped as exc:
            entry.update(status="dropped", reason=str(exc), steps=[])
            candidates.append(entry)
            if sense and str(exc).startswith(("clone of", "duplicate of")):
                remember(move, made, role)
            failed[_place(move)] = failed.get(_place(move), 0) + 1
            continue
        if sense:
            remember(move, made, role)
        seen[sig] = cid
        composed.setdefault(move["target"], {})[cid] = points
        entry.update(status="composed", reason=None, steps=shape.lineage["steps"],
                     parents=shape.lineage["parents"], units=units,
                     labels=sorted(labels_of(shape)), signature=sig)
        candidates.append(entry)
        shapes[cid] = shape
        if log and len(candidates) % 25 == 0:
            log(f"composed {len(candidates)} of {len(drawn)} candidates")
    data = {"format": FORMAT, "generation": generation, "seed": seed, "constraints": required,
            "bounds": {"scale": list(bounds.scale), "aspect": bounds.aspect},
            "interpenetration": INTERPENETRATION if interpenetration is None
            else interpenetration, "sense": sense, "arrangement": arrangement,
            "budget": budget, "moves": len(all_moves), "drawn": len(drawn),
            "skipped": skipped, "deferred": len(deferred),
            "population": {sid: {"groups": len(m.groups), "labels": sorted(labels_of(m.shape)),
                                 "parts": len(m.shape.parts)}
                           for sid, m in sorted(population.items())},
            "pool": len(pool) + 1, "message": message, "candidates": candidates}
    data["digest"] = plan_digest(data, inputs)
    data["tag"] = PROVISIONAL
    retag(data, shapes, data["digest"][:TAG_DIGITS])
    return data, shapes


def replay(entry: dict, population: dict, generation: int, bounds=None):
    """The offspring of a composed plan entry, rebuilt exactly from its recorded steps
    (``bounds``: the plan's, :func:`plan_bounds`).

    Raises
    ------
    FameError
        If a step no longer applies (the plan does not fit the population).
    """
    builder = Builder(population[entry["target"]], entry["id"], bounds=bounds)
    for k, step in enumerate(entry["steps"]):
        try:
            if step["operation"] == "deletion":
                builder.delete(step["outgoing"])
                continue
            donor = population[step["donor"]]
            if step["operation"] == "exchange":
                builder.exchange(step["outgoing"], donor, step["incoming"], step["label"],
                                 step.get("note"))
            else:
                builder.insert(donor, step["incoming"], step["label"], check_place=False)
        except Dropped as exc:
            raise FameError(f"step {k + 1} of {entry['id']} no longer applies ({exc}): the plan "
                            "was made by another version of FAME; re-run its generation with "
                            "--forcerun crossover", entry["id"]) from None
    shape = builder.shape
    shape.lineage = builder.lineage(generation, population)
    return shape


def plan_bounds(data: dict):
    """The :class:`~fame.geometry.placement.Bounds` a plan was composed with."""
    b = data.get("bounds")
    return placement.Bounds(tuple(b["scale"]), b["aspect"]) if b else placement.BOUNDS


def shards(data: dict, size: int) -> list:
    """The composed candidates cut into shards of about ``size`` (the offspring jobs).

    There are ``ceil(n / size)`` shards; candidates are dealt to them largest
    first (by units, which the matching time grows with), each to the shard with
    the fewest units so far, so that the jobs take about as long and no core
    waits for one long job at the end. Each shard keeps the plan's order.
    """
    composed = [c for c in data["candidates"] if c["status"] == "composed"]
    count = -(-len(composed) // max(1, size))
    loads, members = [0] * count, [[] for _ in range(count)]
    for k, c in sorted(enumerate(composed), key=lambda kc: (-kc[1]["units"], kc[0])):
        target = min(range(count), key=lambda j: (loads[j], j))
        loads[target] += c["units"]
        members[target].append(k)
    return [[composed[k]["id"] for k in sorted(ks)] for ks in members]
