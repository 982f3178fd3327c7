"""Clones: how near one shape's surface lies to another's.

Two shapes are *clones* when their surface Chamfer distance (:func:`chamfer`:
2048 points of each surface against 20000 of the other's, the mean of the two
one-sided mean distances) is below :data:`THRESHOLD` (1.2%) of the first
shape's box diagonal. The dense target keeps sampling noise out: two samples
of one surface measure 0.40% (median; at most 0.63%) of the diagonal, where two
2048-point samples would measure 1.2%, the threshold itself. Against the
library (``fame eval clones``: 10 shapes of each of the 16 kinds of seed 1),
the nearest other shape of a kind lies a median 2.1% away, and 29 of the 160
lie under the threshold (coat stands, cribs, rocking horses, sofas: kinds whose
variants differ by centimetres). ``fame audit`` measures the shown shapes with
it (:mod:`fame.evolution.audit`).
"""

from __future__ import annotations

import numpy as np

#: Chamfer distance, as a share of the box diagonal, under which two shapes are clones.
THRESHOLD = 0.012
#: Points sampled on each surface: the first QUERIES of them are measured against all of the
#: other's (a dense target keeps the sampling noise of a 2048-point measure out of it).
DENSE, QUERIES = 20000, 2048
#: Points per leaf of the samples' k-d trees: larger leaves than scipy's 16 answer the queries
#: of points far from the other surface (most pairs of shapes) about twice as fast, and near
#: ones as fast, with the same distances (the nearest point is found whatever the tree).
LEAF = 64


class Dense(np.ndarray):
    """A dense surface sample, ``(n, 3)``, that keeps its k-d tree once built (``tree``), so
    that a shape compared with many others builds it once."""

    @property
    def tree(self):
        """The sample's :class:`scipy.spatial.cKDTree` (built on first use)."""
        if getattr(self, "_tree", None) is None:
            from scipy.spatial import cKDTree

            self._tree = cKDTree(np.asarray(self), leafsize=LEAF)
        return self._tree

    @property
    def centre(self) -> np.ndarray:
        """The sample's mean point, the centre of its surface (kept once computed)."""
        if getattr(self, "_centre", None) is None:
            self._centre = np.asarray(self).mean(axis=0)
        return self._centre


def dense_points(shape, seed: int = 0) -> Dense:
    """:data:`DENSE` area-uniform points on a shape's surface (seeded)."""
    import trimesh

    points = np.asarray(trimesh.sample.sample_surface(shape.mesh(), DENSE, seed=seed)[0])
    return points.view(Dense)


def _tree(points):
    if isinstance(points, Dense):
        return points.tree
    from scipy.spatial import cKDTree

    return cKDTree(np.asarray(points), leafsize=LEAF)


def _centre(points) -> np.ndarray:
    return points.centre if isinstance(points, Dense) else np.asarray(points).mean(axis=0)


def chamfer(a, b, diagonal: float, queries: int = QUERIES) -> float:
    """Surface Chamfer distance of two dense samples over ``diagonal``: the mean of the two
    one-sided mean distances from :data:`QUERIES` points of one to all points of the other."""
    d_ab = _tree(b).query(np.asarray(a)[:queries])[0].mean()
    d_ba = _tree(a).query(np.asarray(b)[:queries])[0].mean()
    return float((d_ab + d_ba) / 2 / diagonal)


#: Surfaces whose centres lie farther apart than this many times the threshold (of the
#: box diagonal) are no clones, unmeasured: over every pair of the default run's first
#: plan and its parents whose Chamfer distance is under 3%, the centres lay at most 6
#: times that distance apart.
CENTRES = 10.0
#: The looks of :func:`find_clone` before the full measure: points measured, and how far
#: past the threshold a pair must measure to be settled as no clones (a mean of n points
#: varies by about 1/sqrt(n) of a few times itself: each margin is several of those).
SCREENS = ((256, 2.0), (768, 1.3))


def find_clone(points, others: dict):
    """``(id, distance)`` of the nearest of ``others`` that ``points`` is a clone of, else
    ``(None, inf)``. First looks on fewer points (:data:`SCREENS`) settle the pairs that
    measure far past the threshold; the others get the full :func:`chamfer`. Pairs of
    :class:`Dense` samples whose centres lie over :data:`CENTRES` thresholds apart are
    settled first."""
    diag = diagonal(points)
    best = (None, float("inf"))
    for sid, pts in others.items():
        if isinstance(points, Dense) and isinstance(pts, Dense) and \
                np.linalg.norm(points.centre - pts.centre) > CENTRES * THRESHOLD * diag:
            continue
        if any(chamfer(points, pts, diag, n) > margin * THRESHOLD for n, margin in SCREENS):
            continue
        d = chamfer(points, pts, diag)
        if d < THRESHOLD and (d, sid or "") < (best[1], best[0] or ""):
            best = (sid, d)
    return best


def diagonal(points) -> float:
    """The box diagonal of a point set."""
    return float(np.linalg.norm(np.ptp(np.asarray(points), axis=0)))


#: The cut of :func:`beyond`, a multiple of the distance to beat: farther points count at it.
CUT = 1.5


def beyond(a, b, diagonal: float, limit: float, queries: int = QUERIES) -> bool:
    """Whether ``chamfer(a, b, diagonal)`` is certainly above ``limit``, looked at quickly.

    Each distance of the two one-sided means is cut at :data:`CUT` times ``limit`` (of the
    diagonal): a point farther from the other surface counts at the cut, which a k-d tree
    answers without searching far (ten times faster for the points of a surface far from
    the other). The cut means are a lower bound of :func:`chamfer`'s, in floating point too
    (each term is no larger, and rounding keeps the order), so ``True`` is never wrong.
    """
    cut = CUT * limit * diagonal
    sides = [np.minimum(_tree(y).query(np.asarray(x)[:queries], distance_upper_bound=cut)[0],
                        cut).mean() for x, y in ((a, b), (b, a))]
    return float((sides[0] + sides[1]) / 2 / diagonal) > limit * (1 + 1e-9)


def nearest(points, others: dict):
    """``(id, distance)`` of the nearest of ``others`` (id -> dense points) by :func:`chamfer`
    over ``points``' diagonal; ``(None, inf)`` when there are none.

    The others are measured nearest centre first; one that :func:`beyond` already puts past
    the nearest so far cannot be the nearest and is not measured in full, so the answer is
    that of measuring every one (ties go to the smaller id).
    """
    diag = diagonal(points)
    best = (None, float("inf"))
    centre = _centre(points)
    for sid in sorted(others, key=lambda k: (float(np.linalg.norm(_centre(others[k]) - centre)),
                                             k or "")):
        pts = others[sid]
        if best[0] is not None and beyond(points, pts, diag, best[1]):
            continue
        d = chamfer(points, pts, diag)
        if (d, sid or "") < (best[1], best[0] or ""):
            best = (sid, d)
    return best


def distinct(ranked: list, nodes: dict, shape) -> tuple:
    """The ranked entries that are clones of neither a parent nor a better ranked entry
    (:mod:`fame.evolution.clones`), and the others: id -> ``{"clone_of", "chamfer"}``.

    ``shape(id)`` loads a shape of ``nodes`` (every entry and parent).
    """
    points = {}

    def dense(sid):
        if sid not in points:
            points[sid] = dense_points(shape(sid))
        return points[sid]

    kept, left = [], {}
    for e in ranked:
        near = {p: dense(p) for p in nodes[e["id"]]["parents"] if p in nodes}
        near.update({k["id"]: dense(k["id"]) for k in kept})
        other, distance = find_clone(dense(e["id"]), near)
        if other is not None:
            left[e["id"]] = {"clone_of": other, "chamfer": round(distance, 5)}
        else:
            kept.append({k: v for k, v in e.items() if k != "rank"})
    return kept, left


def calibrate(count: int = 10, seed: int = 1, kinds=None, log=print) -> dict:
    """The clone threshold against the library (``fame eval clones``).

    For ``count`` library shapes of each kind drawn with ``seed``: the Chamfer
    distance of each shape to a second sample of its own surface (the measure's
    noise floor), and to the nearest other shape of its kind (how close two
    different shapes come). :data:`THRESHOLD` should lie between the two.
    """
    from ..library import KINDS, generate

    floor, nearest_other, per_kind = [], [], {}
    for kind in kinds or KINDS:
        shapes = [generate(kind, seed, i) for i in range(count)]
        points = [dense_points(s) for s in shapes]
        again = [dense_points(s, seed=1) for s in shapes]
        own = [chamfer(p, q, diagonal(p)) for p, q in zip(points, again)]
        near = [min(chamfer(p, q, diagonal(p)) for j, q in enumerate(points) if j != i)
                for i, p in enumerate(points)]
        floor += own
        nearest_other += near
        per_kind[kind] = {"noise_max": round(max(own), 5), "nearest_min": round(min(near), 5),
                          "nearest_median": round(float(np.median(near)), 5)}
        log(f"{kind}: noise floor at most {max(own):.4f}, nearest other shape at least "
            f"{min(near):.4f} (median {np.median(near):.4f})")
    return {"threshold": THRESHOLD, "count": count, "seed": seed, "dense": DENSE,
            "queries": QUERIES,
            "noise_median": round(float(np.median(floor)), 5),
            "noise_max": round(max(floor), 5),
            "nearest_min": round(min(nearest_other), 5),
            "nearest_p5": round(float(np.percentile(nearest_other, 5)), 5),
            "nearest_median": round(float(np.median(nearest_other)), 5),
            "below_threshold": sum(d < THRESHOLD for d in nearest_other),
            "pairs": len(nearest_other), "per_kind": per_kind}
