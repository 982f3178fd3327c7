"""Exact partial matching: best-first search on an admissible bound of the score.

The combinatorial search (Algorithm 2) scores every connected, stable subset.
Most of them cannot win: a cheap *upper bound* of a subset's score tells so
without running the model. The bound relaxes the model's distance
``d = sum_k alpha_k ||D_k(W) - N_k||^2 / 2`` term by term, each term minimised
on its own over every weight field the subset's points allow:

* the whole-shape context term has no weights: it is computed exactly;
* a proto-patch's histogram of a property can be any distribution over the
  bins that the subset's points occupy; the closest such distribution to a
  training histogram ``u`` is at squared distance
  ``sum_{b not occupied} u_b^2 + (sum_{b not occupied} u_b)^2 / |occupied|``;
* a proto-patch's binary histogram with the context patch is a convex
  combination of the per-point rows ``r_a = mean_b onehot(a, b)``; it lies in
  the box ``[min_a r_a, max_a r_a]`` and sums to one, and the closest point of
  that set is found by bisection on a shift ``lambda`` of ``u``;
* a binary histogram of two proto-patches is any distribution over the
  occupied pair bins (the first rule again).

Every term's minimum over its relaxed set is below its value at the model's
weight field, and the nearest training descriptor is taken per term (the
model takes one per proto-patch over all its terms, which is never nearer),
so ``1 - sum(minima)`` bounds the raw score from above, and the
monotone normalisation keeps the order. Subsets are evaluated in decreasing
order of their bounds, every relevant category at once (the shape's parents'
categories, as for s_p and s_m, including those the whole shape already
serves: there is no early stop at ``THETA``). What the search certifies is its
*goal*:

``"shape"`` (method ``exact``)
    The shape's scores: ``s_p`` and ``s_m`` equal the combinatorial search's.
    A subset is evaluated only if its bound could raise ``s_p`` (it exceeds
    the best score of every relevant category so far) or ``s_m`` (it reaches
    ``THETA`` for a category still below it). The category that gives ``s_p``
    has its combinatorial score; another category has the best score met,
    which reaches ``THETA`` exactly where the combinatorial one does.
``"categories"`` (method ``exact-categories``)
    Every relevant category's score: a category is settled when its best
    normalised score reaches the normalised bound of every subset not yet
    evaluated, so each score equals the combinatorial search's. This costs
    more evaluations.

Where several partial shapes tie on the normalised score, the one found first
is kept, which may be another than the combinatorial search's (that takes the
highest raw score).
"""

from __future__ import annotations

import heapq
import itertools

import numpy as np

from ..errors import FameError
from .descriptors import BINARY, BINS
from .model import pair_onehot, pair_sample, unary_onehot
from .properties import NAMES
from .search_space import EXACT_MAX_UNITS, THETA, searched_categories, valid_subsets

#: Added to every bound to cover the float32 rounding of the evaluation.
BOUND_SLACK = 1e-5
#: Bisection steps of the box-and-simplex projection.
BISECTIONS = 40


def face_distance(u, occupied):
    """Squared distance from histograms ``u`` to distributions on the occupied bins.

    Parameters
    ----------
    u : (t, p, BINS) float
        Training histograms (``p`` properties).
    occupied : (p, BINS) bool

    Returns
    -------
    (t, p) float
    """
    outside = np.where(occupied[None], 0.0, u)
    mass = outside.sum(axis=2)
    return (outside ** 2).sum(axis=2) + mass ** 2 / np.maximum(occupied.sum(axis=1), 1)[None]


def box_distance(u, lo, hi):
    """Squared distance from ``u`` to ``{h : lo <= h <= hi, sum(h) = 1}`` per property.

    Parameters
    ----------
    u : (t, p, BINS) float
    lo, hi : (p, BINS) float
        With ``sum(lo) <= 1 <= sum(hi)`` per property.
    """
    below = np.full(u.shape[:2] + (1,), -1.0)
    above = np.full(u.shape[:2] + (1,), 1.0)
    for _ in range(BISECTIONS):
        shift = (below + above) / 2
        total = np.clip(u + shift, lo[None], hi[None]).sum(axis=2, keepdims=True)
        below = np.where(total < 1, shift, below)
        above = np.where(total >= 1, shift, above)
    h = np.clip(u + (below + above) / 2, lo[None], hi[None])
    return ((h - u) ** 2).sum(axis=2)


class BoundInputs:
    """What the bound needs of a (partial) shape: occupied bins and context rows."""

    def __init__(self, features, points):
        nf, nb = len(NAMES), len(BINARY)
        onehot = unary_onehot(features).reshape(len(features), nf, BINS)
        self.occupied = onehot.any(axis=0)
        self.whole = onehot.mean(axis=0)
        sample = pair_sample(len(points))
        pairs = pair_onehot(points, sample).reshape(len(sample), len(sample), nb, BINS)
        self.pair_occupied = pairs.any(axis=(0, 1))
        rows = pairs.mean(axis=1)  # per sampled point: its pairs with the whole shape
        self.context_lo, self.context_hi = rows.min(axis=0), rows.max(axis=0)


def score_bound(model, inputs: BoundInputs) -> float:
    """An upper bound of ``model``'s raw score of the (partial) shape of ``inputs``."""
    m = len(model.patch_types)
    au, ab = model.term_weights()
    d = 0.0
    for i in range(m):
        d += (au[i] * face_distance(model.unary[i], inputs.occupied).min(axis=0)).sum() / 2
    whole = ((model.unary[m] - inputs.whole[None]) ** 2).sum(axis=2).min(axis=0)
    d += (au[m] * whole).sum() / 2
    for p, (i, j) in enumerate(model.binary):
        u = model.binary[i, j]
        if j == m:
            dist = box_distance(u, inputs.context_lo, inputs.context_hi)
        else:
            dist = face_distance(u, inputs.pair_occupied)
        d += (ab[p] * dist.min(axis=0)).sum() / 2
    return float(min(1.0, 1.0 - d + BOUND_SLACK))


#: What the exact search certifies (see the module's docstring) -> its method name.
GOALS = {"shape": "exact", "categories": "exact-categories"}


def exact(ps, categories=None, goal: str = "shape"):
    """The combinatorial optimum, evaluating few subsets.

    Parameters
    ----------
    ps : fame.functionality.matching.PartialShapes
    categories : list of str, optional
        The relevant categories (default: the parents' categories, see
        :func:`~fame.functionality.search_space.searched_categories`).
    goal : {"shape", "categories"}
        Certify ``s_p`` and ``s_m``, or every relevant category's score.

    Returns
    -------
    fame.functionality.matching.Match
        ``params`` holds the ``goal``, ``bounded`` (subsets bounded) and
        ``pruned`` (bounded subsets never evaluated).
    """
    if goal not in GOALS:
        raise FameError(f"unknown exact-search goal {goal!r}; choose from {', '.join(GOALS)}")
    scores, best, mark = ps.start()
    searched = searched_categories(ps.shape, ps.models, categories)
    pool = valid_subsets(ps, EXACT_MAX_UNITS, "exact", "reverse-beam") if searched else []
    heap, counter = [], itertools.count()
    for mask in pool:
        inputs = BoundInputs(*ps.features(mask))
        for c in searched:
            raw = score_bound(ps.models[c], inputs)
            bound = (ps.models[c].normalise(raw), raw)
            if bound[0] > scores[c]:
                heapq.heappush(heap, (-bound[0], -bound[1], next(counter), c, mask))
    visited = set()
    while heap:
        neg_norm, _, _, c, mask = heapq.heappop(heap)
        bound = -neg_norm
        if bound <= scores[c]:
            continue  # this subset cannot beat the category's best
        if goal == "shape" and bound <= max(scores[k] for k in searched):
            if bound < THETA:
                break  # no subset left can raise s_p or reach THETA
            if scores[c] >= THETA:
                continue  # the category counts in s_m already and cannot raise s_p
        if mask not in visited:
            visited.add(mask)
            ps.consider(mask, searched, scores, best)
    return ps.finish(GOALS[goal], {"goal": goal, "bounded": len(pool),
                                   "pruned": len(pool) - len(visited)},
                     scores, best, searched, visited, mark, categories)
