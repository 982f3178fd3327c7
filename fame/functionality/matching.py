"""Functionality partial matching (seed 4.3) and the shape scores s_p, s_m (4.4).

Partial matching looks for the subset of a shape's parts (a *partial shape*)
that scores highest for each category. Every search here returns a
:class:`Match`: per category the best normalised score and the parts that
give it, the number of distinct partial shapes it evaluated, and its time.

Common rules (Algorithms 2-4 of the seed):

* The scores start from the whole shape's normalised scores.
* Parts move in **units**: a symmetry group of parts (four legs, two side
  panels) is one unit; a part without a symmetry group is a unit of its own.
  Removing one of four legs never makes a better partial shape of anything, and
  units keep the searches at the size the seed's shapes have (about 8).
* Disconnected partial shapes (relation graph, :mod:`fame.geometry.validity`) are never
  scored. The combinatorial, simplified and exact searches skip unstable ones;
  the beam searches keep them with 0.1 taken from their normalised score (the
  thesis takes it from the raw score, whose spread is wider there than ours;
  the aim is the same: stable shapes first in the beam).
* The beam searches run for the *searched* categories, one after the other:
  the shape's *relevant* categories (its parents' categories,
  ``lineage.parent_categories``, else the shape's ``categories``, else every
  category) minus those that already reach ``THETA``, and a category's search
  stops as soon as a partial shape reaches ``THETA`` (with its space free).
  Line 18 of Algorithm 3 scores every partial shape the search meets for every
  category; here every relevant category keeps the best of them, so a
  category that another category's search lifts to ``THETA`` is not searched
  again, and one that the whole shape already serves (chair 0.97) still takes
  a better partial shape (chair 1.0) that a search meets. Categories that are
  not relevant keep their whole-shape score.
* **Functional space** (:meth:`PartialShapes.space_free`): a partial shape counts
  for a category only if the category's functional spaces, located on it, are
  free of every point of the whole shape (other parts may block a seat). A
  partial shape that fails scores 0 for the category, so every search returns,
  per category, the best partial shape it saw whose space is free, and 0 if it
  saw none; the whole shape does not serve a category whose space it blocks, so
  that category is searched even at or above ``THETA``. (The seed zeroes the
  category when the whole shape lacks the space; testing each partial shape
  instead keeps the combinatorial search an optimum that the exact search can
  match and that a search cannot miss by finding a blocked partial shape first.)
  The beam's heuristic stays the plain score.
* ``s_p`` is the maximum of the category scores and ``s_m`` the number of
  categories at or above ``THETA``, both over the shape's *relevant* categories:
  the parents' (else the shape's own, else all; or those asked for), as the
  thesis evaluates an offspring with the models of the categories it inherits
  (3.1.3) and counts the parents' functions in s_m (5.2.4). Every category's
  score is still reported.

Scores of partial shapes are memoised in the *visited* table keyed by the
subset's bitmask, shared by all categories and searches of one
:class:`PartialShapes`.
"""

from __future__ import annotations

import itertools
import time
import numpy as np
from dataclasses import dataclass, field

from ..errors import FameError
from ..geometry.validity import Validity
from .bank import ModelBank
from .exact import GOALS, exact
from .model import prepare
from .search_space import (COMBINATORIAL_MAX_UNITS, METHODS, THETA, UNSTABLE_PENALTY,
                           searched_categories, shape_units, valid_subsets)


@dataclass
class Match:
    """The result of one partial-matching search.

    Attributes
    ----------
    method : str
    params : dict
        Beam width, start size.
    scores : dict
        Category -> best normalised score (0 where the functional space is blocked).
    best : dict
        Category -> ``{"score", "parts", "stable"}`` of the partial shape giving it.
    searched : list of str
        Categories the search looked for.
    evaluations : int
        Distinct partial shapes (the whole shape included) this search scored
        or looked up.
    category_evaluations : int
        Model evaluations it ran (a partial shape times a category).
    seconds : float
    """

    method: str
    params: dict
    scores: dict
    best: dict
    searched: list
    evaluations: int
    category_evaluations: int
    seconds: float
    space_free: dict = field(default_factory=dict)
    relevant: list = field(default_factory=list)

    def _relevant_scores(self) -> list:
        return [self.scores[c] for c in (self.relevant or self.scores)]

    @property
    def s_p(self) -> float:
        """Functional plausibility: the highest score of the relevant categories."""
        return max(self._relevant_scores(), default=0.0)

    @property
    def s_m(self) -> int:
        """Multi-functionality: the relevant categories scoring at least ``THETA``."""
        return sum(s >= THETA for s in self._relevant_scores())

    def to_json(self) -> dict:
        """The method-level summary of the experiment tables.

        A category's ``best`` gives its final ``score`` (0 where the functional
        space is blocked), the partial shape's own normalised score (``match``)
        and its parts.
        """
        return {"s_p": round(self.s_p, 5), "s_m": self.s_m, "seconds": round(self.seconds, 5),
                "evaluations": self.evaluations,
                "category_evaluations": self.category_evaluations,
                "best": {c: {"score": round(self.scores[c], 5), "match": b["score"],
                             "parts": b["parts"]} for c, b in self.best.items()}}


class PartialShapes:
    """A shape's partial shapes and their memoised scores (the *visited* table).

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
    props : fame.functionality.properties.ShapeProperties
        Analysis points of the whole shape; a partial shape keeps its parts' points.
    graph : networkx.Graph
        Relation graph over part ids.
    models : dict
        Category -> :class:`fame.functionality.model.CategoryModel`.
    rooms : list, optional
        The shape's :func:`fame.functionality.room.rooms`, where already measured.
    backs : list, optional
        The shape's :func:`fame.functionality.room.backs`, where already measured
        (with ``rooms``).
    """

    def __init__(self, shape, props, graph, models, rooms=None, backs=None):
        if not models:
            raise FameError("no category models given", shape.id)
        self.shape, self.props, self.models = shape, props, models
        self.validity = Validity(shape, graph)
        self.units = shape_units(shape)
        self.unit_masks = [self.validity.mask(u) for u in self.units]
        self.full = self.validity.full
        self._raw, self._valid, self._features, self._space, self._banks = {}, {}, {}, {}, {}
        self._fields, self._whole_fields = (None, None, {}), {}
        self._rooms, self.rooms, self.backs, self._loads = None, [], [], {}
        if rooms is not None:
            self._measure_rooms(rooms, backs)
        self.category_evaluations = 0
        self.whole = self._whole()

    # ------------------------------------------------------------ subsets
    def of_units(self, unit_mask: int) -> int:
        """Part bitmask of a unit bitmask."""
        out = 0
        for k, m in enumerate(self.unit_masks):
            if unit_mask >> k & 1:
                out |= m
        return out

    def parts(self, mask: int) -> list:
        """Part ids of a part bitmask."""
        return self.validity.parts(mask)

    def valid(self, mask: int) -> tuple:
        """``(connected, stable)`` of a part bitmask (memoised)."""
        if mask not in self._valid:
            connected = self.validity.connected(mask)
            self._valid[mask] = (connected, connected and self.validity.stable(mask))
        return self._valid[mask]

    def features(self, mask: int):
        """Point features and positions of a partial shape.

        Raises
        ------
        FameError
            If its parts carry no analysis points.
        """
        keep, feats = self.props.features(self.parts(mask))
        points = self.props.points[keep]
        if len(points) == 0:
            raise FameError(f"parts {self.parts(mask)} carry no analysis points", self.shape.id)
        return feats, points

    def prepared(self, mask: int):
        """Features, points and model-independent descriptors (memoised for a few subsets)."""
        if mask not in self._features:
            if len(self._features) > 64:
                self._features.clear()
            feats, points = self.features(mask)
            self._features[mask] = (feats, points, prepare(feats, points))
        return self._features[mask]

    def evaluate(self, mask: int, category: str):
        """Run one model on a partial shape: its :class:`~.descriptors.Evaluation` and points."""
        feats, points, prep = self.prepared(mask)
        self.category_evaluations += 1
        return self.models[category].evaluate(feats, points, prepared=prep), points

    def bank(self, categories) -> ModelBank:
        """A :class:`~.bank.ModelBank` of some categories' models (memoised)."""
        key = tuple(categories)
        if key not in self._banks:
            self._banks[key] = ModelBank([self.models[c] for c in key])
        return self._banks[key]

    def raws(self, mask: int, categories) -> dict:
        """Raw scores of a partial shape for some categories (memoised, refined together).

        The weight fields of the latest partial shape (and of the whole shape)
        are kept for :meth:`space_free`, which usually asks right after.
        """
        missing = [c for c in categories if (mask, c) not in self._raw]
        if missing:
            _, points, prep = self.prepared(mask)
            if mask != self._fields[0]:
                self._fields = (mask, points, {})
            for c, ev in zip(missing, self.bank(missing).evaluate(prep)):
                self._raw[mask, c] = ev.score
                self._fields[2][c] = ev.W
                if mask == self.full:
                    self._whole_fields[c] = ev.W
            self.category_evaluations += len(missing)
        return {c: self._raw[mask, c] for c in categories}

    def scored(self) -> list:
        """Part bitmasks of the partial shapes scored so far (the *visited* table's keys)."""
        return sorted({mask for mask, _ in self._raw})

    def raw(self, mask: int, category: str) -> float:
        """Raw score of a partial shape for one category (memoised)."""
        return self.raws(mask, [category])[category]

    def score(self, mask: int, category: str, penalise: bool = False) -> float:
        """Normalised score; with ``penalise``, an unstable partial shape loses
        :data:`UNSTABLE_PENALTY` of its normalised score."""
        score = self.models[category].normalise(self.raw(mask, category))
        if penalise and not self.valid(mask)[1]:
            score -= UNSTABLE_PENALTY
        return score

    def space_free(self, mask: int, category: str) -> bool:
        """Whether the whole shape leaves free the functional spaces of a category
        as a partial shape places them (memoised).

        The proto-patches are located on the partial shape ``mask`` and their
        spaces are tested against every point of the whole shape, so parts
        outside the partial shape that block, say, the seat count.
        """
        key = (mask, category)
        if key not in self._space:
            W, points = self._field(mask, category)
            model = self.models[category]
            self._space[key] = all(model.space_free(W, points, self.props.points)) and \
                not (mask & self.rooms_blocked(category))
        return self._space[key]

    def _measure_rooms(self, measured=None, leaning=None):
        """Measure (or take) the rooms of the seats and beds and the backs' seats."""
        from .room import backs, rooms

        self.rooms = list(rooms(self.shape) if measured is None else measured)
        self.backs = list(backs(self.shape) if leaning is None else leaning)
        self._rooms = self.validity.mask([r["part"] for r in self.rooms if r["blocked"]]
                                         + [b["part"] for b in self.backs if b["serves"] is None])

    def rooms_blocked(self, category=None) -> int:
        """Bitmask of the parts whose room is covered by other parts of the whole shape
        or out of reach (:func:`fame.functionality.room.rooms`, memoised): seats and
        beds, backs that serve no seat (:func:`fame.functionality.room.backs`), and for
        a category of :data:`fame.functionality.room.LOADS` its load's parts."""
        from .room import LOADS, rooms

        if self._rooms is None:
            self._measure_rooms()
        out = self._rooms
        for label, categories in LOADS.items():
            if category in categories:
                if label not in self._loads:
                    found = rooms(self.shape, labels=(label,))
                    self._loads[label] = (found, self.validity.mask(
                        [r["part"] for r in found if r["blocked"]]))
                out |= self._loads[label][1]
        return out

    def _field(self, mask: int, category: str) -> tuple:
        """The weight field of a category's proto-patches on a partial shape, and its points."""
        if mask == self.full and category in self._whole_fields:
            return self._whole_fields[category], self.props.points
        if mask == self._fields[0] and category in self._fields[2]:
            return self._fields[2][category], self._fields[1]
        ev, points = self.evaluate(mask, category)
        return ev.W, points

    def blocking_parts(self, mask: int, category: str) -> list:
        """The parts of the whole shape that block a category's functional spaces as partial
        shape ``mask`` places them, most points inside first, then those that cover the room
        of one of its seats or beds (empty when all are free)."""
        W, points = self._field(mask, category)
        inside = self.models[category].blocking(W, points, self.props.points)
        parts, counts = np.unique(self.props.part[inside], return_counts=True)
        out = [int(p) for _, p in sorted(zip(-counts, parts))]
        mine = set(self.parts(mask & self.rooms_blocked(category)))
        for r in self.rooms + [r for found, _ in self._loads.values() for r in found]:
            if r["part"] in mine:
                out += [p for p in r["blocked_by"] if p not in out]
        return out

    def _whole(self) -> dict:
        """Whole-shape raw and normalised scores per category."""
        raws = self.raws(self.full, list(self.models))
        return {c: {"raw": raws[c], "score": m.normalise(raws[c])} for c, m in self.models.items()}

    def beats(self, mask: int, category: str, scores: dict, best: dict) -> bool:
        """Whether a partial shape beats the category's best so far.

        Normalised scores are steps of the training distributions, so ties are
        common; they go to the higher raw score, so that every search that
        finds the same optimum also picks the same partial shape.
        """
        return ((self.score(mask, category), self.raw(mask, category))
                > (scores[category], self.raw(best[category], category)))

    def consider(self, mask: int, categories, scores: dict, best: dict) -> None:
        """Score a partial shape for some categories (together); keep it where it beats the
        best and leaves the category's functional space free (:meth:`space_free`)."""
        self.raws(mask, categories)
        for c in categories:
            if self.beats(mask, c, scores, best) and self.space_free(mask, c):
                scores[c], best[c] = self.score(mask, c), mask

    # ------------------------------------------------------------ results
    def entry(self, mask: int, score: float) -> dict:
        """A ``best`` entry: score, parts and stability of a partial shape."""
        return {"score": round(float(score), 5), "parts": self.parts(mask),
                "stable": self.valid(mask)[1]}

    def start(self):
        """The searches' starting point: the whole shape's scores, 0 where it blocks a
        category's functional space; best entries; the bookkeeping start."""
        mark = (self.category_evaluations, time.perf_counter())
        scores = {c: w["score"] if self.space_free(self.full, c) else 0.0
                  for c, w in self.whole.items()}
        return scores, {c: self.full for c in self.models}, mark

    def finish(self, method, params, scores, best, searched, visited, mark,
               categories=None) -> Match:
        """Package a search's result as a :class:`Match` (``categories`` as the search got
        them: they, else the shape's own, are the relevant ones of s_p and s_m)."""
        evaluations_at, started = mark
        space = {c: self.space_free(best[c], c) for c in self.models}
        return Match(method, params, dict(scores),
                     {c: self.entry(best[c], scores[c] if space[c] else self.score(best[c], c))
                      for c in self.models}, list(searched),
                     len(visited | {self.full}), self.category_evaluations - evaluations_at,
                     time.perf_counter() - started, space,
                     searched_categories(self.shape, self.models, categories))

    def to_search(self, categories=None) -> list:
        """Searched categories (see :func:`searched_categories`) that the whole shape does
        not already serve: below ``THETA``, or with their functional space blocked."""
        wanted = searched_categories(self.shape, self.models, categories)
        return [c for c in wanted
                if self.whole[c]["score"] < THETA or not self.space_free(self.full, c)]


# ---------------------------------------------------------------- searches
def combinatorial(ps: PartialShapes, categories=None) -> Match:
    """Algorithm 2: every connected, stable subset of units, every category.

    Raises
    ------
    FameError
        Above :data:`COMBINATORIAL_MAX_UNITS` units.
    """
    pool = valid_subsets(ps, COMBINATORIAL_MAX_UNITS, "combinatorial", "reverse-beam or exact")
    scores, best, mark = ps.start()
    wanted = list(ps.models) if categories is None else searched_categories(
        ps.shape, ps.models, categories)
    for mask in pool:
        ps.consider(mask, wanted, scores, best)
    return ps.finish("combinatorial", {}, scores, best, wanted, set(pool), mark, categories)


def beam(ps: PartialShapes, reverse: bool = True, width: int = 2, start_units: int = 3,
         categories=None) -> Match:
    """Algorithm 3: reverse (remove a unit per level) or forward (add one) beam search.

    Parameters
    ----------
    reverse : bool
        Start from the whole shape and remove units; else start from every
        subset of ``start_units`` units and add units.
    width : int
        Beam width ``w``.
    start_units : int
        ``n_parts`` of the forward search.
    """
    n = len(ps.units)
    if width < 1 or start_units < 1:
        raise FameError(f"beam width and start size must be >= 1, got {width}, {start_units}")
    scores, best, mark = ps.start()
    searched = ps.to_search(categories)
    relevant = searched_categories(ps.shape, ps.models, categories)
    if reverse:
        start = [(1 << n) - 1]
    else:
        start = [sum(1 << k for k in combo)
                 for combo in itertools.combinations(range(n), min(start_units, n))]
    visited = set()
    for f in searched:
        frontier, closed = list(start), set(start)
        while frontier and scores[f] < THETA:
            opened = []
            for units in frontier:
                for k in range(n):
                    succ = units & ~(1 << k) if reverse else units | (1 << k)
                    if succ == units or succ == 0 or succ in closed:
                        continue
                    mask = ps.of_units(succ)
                    if not ps.valid(mask)[0]:
                        continue
                    ps.raws(mask, relevant)  # every category at once, as line 18 of Algorithm 3
                    visited.add(mask)
                    closed.add(succ)
                    for c in relevant:  # each keeps the best partial shape any search saw
                        s = ps.score(mask, c, penalise=True)
                        if c == f:
                            opened.append((s, ps.raw(mask, f), succ))
                        if s > scores[c] and ps.space_free(mask, c):
                            scores[c], best[c] = s, mask
                    if scores[f] >= THETA:
                        break
                if scores[f] >= THETA:
                    break
            opened.sort(key=lambda t: (-t[0], -t[1]))  # stable: ties keep their order
            frontier = [u for _, _, u in opened[:width]]
    name = "reverse-beam" if reverse else "forward-beam"
    params = {"width": width} if reverse else {"width": width, "start_parts": start_units}
    return ps.finish(name, params, scores, best, searched, visited, mark, categories)


def parent_masks(ps: PartialShapes) -> list:
    """Part bitmasks of the parts each parent gave (``lineage.parent_parts``)."""
    lineage = ps.shape.lineage or {}
    out = []
    for parent, parts in (lineage.get("parent_parts") or {}).items():
        unknown = sorted(set(parts) - set(ps.validity.ids))
        if unknown:
            raise FameError(f"lineage.parent_parts[{parent!r}] names unknown parts {unknown}",
                            ps.shape.id, "lineage")
        if parts:
            out.append(ps.validity.mask(parts))
    return out


def simplified(ps: PartialShapes, categories=None) -> Match:
    """Algorithm 4: the whole shape and the part set of each parent, every category.

    A shape without ``lineage.parent_parts`` is scored as a whole.
    """
    scores, best, mark = ps.start()
    wanted = list(ps.models) if categories is None else searched_categories(
        ps.shape, ps.models, categories)
    visited = {m for m in parent_masks(ps) if m != ps.full and all(ps.valid(m))}
    for mask in sorted(visited):
        ps.consider(mask, wanted, scores, best)
    return ps.finish("simplified", {}, scores, best, wanted, visited, mark, categories)


def match(ps: PartialShapes, method: str, width: int = 2, start_parts: int = 3,
          categories=None) -> Match:
    """Run one search by name (see :data:`METHODS`)."""
    if method == "combinatorial":
        return combinatorial(ps, categories)
    if method == "reverse-beam":
        return beam(ps, True, width, start_parts, categories)
    if method == "forward-beam":
        return beam(ps, False, width, start_parts, categories)
    if method == "simplified":
        return simplified(ps, categories)
    if method in ("exact", "exact-categories"):
        return exact(ps, categories, next(g for g, name in GOALS.items() if name == method))
    raise FameError(f"unknown matching method {method!r}; choose from {', '.join(METHODS)}")


def match_shape(shape, props, graph, models, method: str = "reverse-beam", width: int = 2,
                start_parts: int = 3, categories=None, rooms=None, backs=None):
    """Score a shape by partial matching from scratch (whole-shape scoring included).

    Returns
    -------
    match : Match
        With ``seconds`` and ``category_evaluations`` counting the whole job.
    ps : PartialShapes
        The partial shapes and their visited table.
    """
    started = time.perf_counter()
    ps = PartialShapes(shape, props, graph, models, rooms, backs)
    result = match(ps, method, width, start_parts, categories)
    result.seconds = time.perf_counter() - started
    result.category_evaluations = ps.category_evaluations
    return result, ps


def scores_artefact(ps: PartialShapes, result: Match) -> dict:
    """The per-shape score artefact (``schemas/scores.schema.json``).

    It says how much of the room above each seat and bed other parts cover
    (``rooms``, at the shape's ``size``) and which seat each back serves (``backs``).

    It holds no timing, so that the same inputs give the same bytes; the search's
    seconds are in ``result.seconds`` for logs and benchmarks.
    """
    from ..geometry.units import size_of

    ps.rooms_blocked()  # measures the rooms where no search needed them
    categories = {}
    for c in ps.models:
        best = result.best[c]
        categories[c] = {"score": round(result.scores[c], 5),
                         "whole": round(ps.whole[c]["score"], 5),
                         "raw_whole": round(ps.whole[c]["raw"], 5),
                         "best_parts": best["parts"], "best_stable": best["stable"],
                         "space_free": result.space_free[c]}
        if not result.space_free[c]:
            categories[c]["space_blocked_by"] = ps.blocking_parts(
                ps.validity.mask(best["parts"]), c)
    return {"format": "fame-scores/1", "id": ps.shape.id, "method": result.method,
            "params": result.params, "theta": THETA, "parts": len(ps.shape.parts),
            "units": [list(u) for u in ps.units], "validity": ps.validity.report(),
            "relevant": result.relevant, "searched": result.searched, "categories": categories,
            "rooms": ps.rooms, "backs": ps.backs,
            "size": size_of(ps.shape),
            "s_p": round(result.s_p, 5), "s_m": result.s_m,
            "evaluations": result.evaluations,
            "category_evaluations": result.category_evaluations}
