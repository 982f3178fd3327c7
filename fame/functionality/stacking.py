"""The learned recognition route: the models' scores, the neighbours' vote and the shape's
proportions, weighed by a conditional logit learned on cross-validated rows.

The route of :mod:`fame.functionality.recognition` adds the vote of a shape's
nearest training shapes to the models' normalised scores with one hand-set
weight. This route learns the weights instead, and adds a third, coarse
opinion: the shape's proportions (:func:`proportions`: its height against its
footprint, where its horizontal surfaces lie, how it fills its bounding box).
For a shape with normalised scores ``s_c``, neighbour shares ``v_c`` and
standardised proportions ``z``, category ``c`` gets

    logit_c = a * s_c + d * v_c + z . w_c + b_c

``a`` and ``d`` are shared by every category, so a category the training rows
never show is still named when its score and its neighbours say so; ``w_c``
and ``b_c`` are per category and shrunk to 0 by an L2 penalty ``lam``. The
weights are learned (:func:`fit`) by weighted maximum likelihood on rows scored
by models and banks that did not see them (each source weighing the same), and
``lam`` is chosen by grouped cross-validation on those rows (:func:`choose`).
``fame eval real`` learns one inside each of its folds, on the inner
cross-validation's rows of the fold's training models.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from scipy.optimize import minimize

#: Names of the :func:`proportions` features, in order.
PROPORTIONS = (
    ("height", "footprint_long", "footprint_short", "footprint_aspect", "log_parts")
    + tuple(f"up_faces_{i}" for i in range(8))
    + ("up_faces", "side_faces")
    + tuple(f"fill_{axis}{i}" for axis in "zxy" for i in range(4)))

#: The penalties :func:`choose` chooses among.
LAMBDAS = (1.0, 3.0, 10.0)

#: The learned route shipped with FAME: ``final_stacker`` of ``fame eval real --folds 5
#: --out DIR`` (``DIR/recognition.stacker.json``), learned on the cross-validated rows of
#: every real model, for models that learn from the library and the real sets (the
#: workflow's ``results/models_real``).
SHIPPED = Path(__file__).with_name("recognition_stacker.json")

#: A models folder's learned route (:func:`models_stacker`).
STACKER_FILE = "recognition.stacker.json"

#: Folds of :func:`choose`'s grouped cross-validation when rows carry no fold.
FOLDS = 3


def proportions(points, normals, part) -> list:
    """Coarse, category-free proportions of a shape's analysis points (z up).

    Parameters
    ----------
    points, normals : (n, 3) float
    part : (n,) int

    Returns
    -------
    list of float
        :data:`PROPORTIONS`: the height and the footprint's long and short sides over
        the largest extent, the footprint's aspect, the log of the part count; the
        share of all points on upward or downward faces (normal within 26 degrees of
        vertical) in each eighth of the height, then in all; the share on vertical
        faces; and the share of filled cells of a 4x4x4 grid over the bounding box in
        each layer along z, x and y.
    """
    points = np.asarray(points, float)
    normals = np.asarray(normals, float)
    lo, hi = points.min(0), points.max(0)
    extent = np.maximum(hi - lo, 1e-9)
    top = extent.max()
    side = np.sort(extent[:2])[::-1] / top
    out = [extent[2] / top, side[0], side[1], side[1] / side[0],
           float(np.log(len(np.unique(part))))]
    flat = np.abs(normals[:, 2]) > 0.9
    height = (points[flat, 2] - lo[2]) / extent[2]
    out += list(np.histogram(height, bins=8, range=(0, 1))[0] / len(points))
    out += [flat.mean(), (np.abs(normals[:, 0]) > 0.9).mean() + (np.abs(normals[:, 1]) > 0.9).mean()]
    cell = np.minimum(((points - lo) / extent * 4).astype(int), 3)
    filled = np.zeros((4, 4, 4))
    filled[cell[:, 0], cell[:, 1], cell[:, 2]] = 1
    out += list(filled.mean((0, 1))) + list(filled.mean((1, 2))) + list(filled.mean((0, 2)))
    return [round(float(v), 5) for v in out]


def proportions_of(points) -> list:
    """:func:`proportions` of analysis points that carry ``points``, ``normals`` and
    ``part`` (a :class:`~fame.functionality.properties.ShapeProperties` or a
    :class:`~fame.geometry.sampling.PointCloud`)."""
    return proportions(points.points, points.normals, points.part)


def _evidence(rows, categories):
    """``(scores, shares)``, each ``(n, K)``: the rows' normalised scores and their
    neighbours' shares of each category."""
    scores = np.array([[float(r["scores"].get(c, 0.0)) for c in categories] for r in rows])
    shares = np.zeros_like(scores)
    index = {c: i for i, c in enumerate(categories)}
    for n, r in enumerate(rows):
        near = r.get("neighbours") or []
        for c in near:
            if c in index:
                shares[n, index[c]] += 1.0 / len(near)
    return scores, shares


def _balance(rows) -> np.ndarray:
    """Row weights under which every source weighs the same (mean weight 1)."""
    sources = [r["source"] for r in rows]
    count = {s: sources.count(s) for s in set(sources)}
    return np.array([len(rows) / len(count) / count[s] for s in sources])


def fit(rows, categories, lam: float) -> dict:
    """Learn the route's weights on ``rows``.

    Parameters
    ----------
    rows : list of dict
        ``source``, ``category``, ``scores`` (normalised, per category), ``neighbours``
        and ``proportions`` (:func:`proportions`), scored by models that did not see them.
    categories : list of str
        The categories to name (those of the models).
    lam : float
        L2 penalty on the per-category weights.

    Returns
    -------
    dict
        The stacker (JSON-ready): ``categories``, ``lambda``, ``mean`` and ``scale`` of
        the proportions, ``score_weight`` (a), ``vote_weight`` (d), ``weights`` (one
        list per proportion, one value per category) and ``bias``.
    """
    categories = list(categories)
    known = [r for r in rows if r["category"] in categories]
    if not known:
        raise ValueError("no training row of a known category")
    scores, shares = _evidence(known, categories)
    props = np.array([r["proportions"] for r in known], float)
    mean, scale = props.mean(0), props.std(0) + 1e-6
    z = (props - mean) / scale
    y = np.array([categories.index(r["category"]) for r in known])
    weight = _balance(known)
    n, p, k = len(known), z.shape[1], len(categories)
    at = np.arange(n)

    def loss(w):
        a, d = w[:2]
        wc, b = w[2:2 + p * k].reshape(p, k), w[2 + p * k:]
        logit = a * scores + d * shares + z @ wc + b
        logit -= logit.max(1, keepdims=True)
        prob = np.exp(logit)
        prob /= prob.sum(1, keepdims=True)
        value = -(weight * np.log(prob[at, y] + 1e-12)).sum() + lam * ((wc ** 2).sum()
                                                                      + (b ** 2).sum())
        g = prob
        g[at, y] -= 1
        g *= weight[:, None]
        grad = np.concatenate([[(g * scores).sum(), (g * shares).sum()],
                               (z.T @ g + 2 * lam * wc).ravel(), g.sum(0) + 2 * lam * b])
        return value, grad

    start = np.concatenate([[1.0, 1.0], np.zeros(p * k + k)])
    w = minimize(loss, start, jac=True, method="L-BFGS-B").x
    return {"categories": categories, "lambda": lam,
            "mean": [round(float(v), 6) for v in mean],
            "scale": [round(float(v), 6) for v in scale],
            "score_weight": round(float(w[0]), 6), "vote_weight": round(float(w[1]), 6),
            "weights": np.round(w[2:2 + p * k].reshape(p, k), 6).tolist(),
            "bias": [round(float(v), 6) for v in w[2 + p * k:]]}


def logits(stacker, row) -> dict:
    """``{category: logit}`` of one row (``scores``, ``neighbours``, ``proportions``)."""
    categories = stacker["categories"]
    scores, shares = _evidence([row], categories)
    z = (np.asarray(row["proportions"], float) - stacker["mean"]) / np.asarray(stacker["scale"])
    value = (stacker["score_weight"] * scores[0] + stacker["vote_weight"] * shares[0]
             + z @ np.asarray(stacker["weights"]) + np.asarray(stacker["bias"]))
    return {c: float(v) for c, v in zip(categories, value)}


def name(stacker, row) -> str:
    """The category the learned route names (ties to the first in alphabetical order)."""
    joint = logits(stacker, row)
    return max(sorted(joint), key=lambda c: joint[c])


def objective(stacker, rows) -> float:
    """Mean over sources of the share of ``rows`` the stacker names right."""
    from .recognition import source_mean

    return source_mean(rows, lambda r: name(stacker, r) == r["category"])


def choose(rows, categories, group=None, lambdas=LAMBDAS) -> tuple:
    """The stacker learned on every row with the penalty of ``lambdas`` that names
    held-out rows best, by grouped cross-validation over ``rows``.

    Parameters
    ----------
    rows : list of dict
        As for :func:`fit`.
    categories : list of str
    group : str, optional
        The row key that deals rows into folds (``fold`` or ``inner_fold``); default
        :data:`FOLDS` folds by the row's ``group`` (:func:`fame.datasets.grouped_folds`).
    lambdas : tuple of float

    Returns
    -------
    stacker : dict
        :func:`fit` on all ``rows`` with the chosen penalty (the smaller on a tie).
    tried : dict
        Penalty (as text) -> cross-validated :func:`objective`.
    """
    from .recognition import source_mean

    if group is None:
        from ..datasets import grouped_folds

        fold_of = grouped_folds([r["group"] for r in rows], FOLDS, 0)
    else:
        fold_of = [r[group] for r in rows]
    tried = {}
    for lam in lambdas:
        held = []
        for k in sorted(set(fold_of)):
            train = [r for r, f in zip(rows, fold_of) if f != k]
            test = [r for r, f in zip(rows, fold_of) if f == k]
            stacker = fit(train, categories, lam)
            held += [dict(r, named=name(stacker, r)) for r in test]
        tried[str(lam)] = round(source_mean(held, lambda r: r["named"] == r["category"]), 4)
    best = max(lambdas, key=lambda lam: (tried[str(lam)], -lam))
    return fit(rows, categories, best), tried


def models_stacker(models_dir):
    """The learned route of a models folder (its ``recognition.stacker.json``), or ``None``
    where it has none (:func:`load`)."""
    path = Path(models_dir) / STACKER_FILE
    return load(path) if path.is_file() else None


def restricted(stacker, categories) -> dict:
    """The stacker naming only ``categories`` (a subset of its own): the shared weights
    stay, the per-category weights of the others are dropped.

    Raises
    ------
    ValueError
        If a category is not the stacker's.
    """
    missing = sorted(set(categories) - set(stacker["categories"]))
    if missing:
        raise ValueError(f"the stacker does not name {missing} (it names "
                         f"{stacker['categories']})")
    keep = [stacker["categories"].index(c) for c in sorted(categories)]
    return {**stacker, "categories": sorted(categories),
            "weights": [[row[i] for i in keep] for row in stacker["weights"]],
            "bias": [stacker["bias"][i] for i in keep]}


def install(source, target, categories) -> dict:
    """Write a stacker (:func:`load`) into a models folder, restricted to the folder's
    ``categories`` (:func:`restricted`).

    Raises
    ------
    FameError
        If ``source`` is not a stacker or lacks one of the categories (nothing is written).
    """
    from ..errors import FameError

    try:
        stacker = restricted(load(source), categories)
    except ValueError as exc:
        raise FameError(f"{exc}: learn it again with `fame eval real --out DIR` on these "
                        "models' categories", source) from None
    save(target, stacker)
    return stacker


def save(path, stacker) -> None:
    """Write a stacker (:func:`fit`) as JSON, atomically."""
    from ..atomic import atomic_path

    with atomic_path(path) as tmp, open(tmp, "w") as f:
        json.dump(stacker, f, indent=1)


def load(path) -> dict:
    """Read a stacker written by :func:`save`.

    Raises
    ------
    FameError
        If the file is missing, is not JSON, or lacks a field or has one of the wrong size.
    """
    from ..errors import FameError

    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError) as exc:
        raise FameError(f"not a recognition stacker ({exc})", path) from None
    need = ("categories", "mean", "scale", "score_weight", "vote_weight", "weights", "bias")
    missing = [k for k in need if not isinstance(data, dict) or k not in data]
    if missing:
        raise FameError(f"not a recognition stacker: no {', '.join(missing)}", path)
    k, p = len(data["categories"]), len(PROPORTIONS)
    shape = np.shape(data["weights"])
    if shape != (p, k) or len(data["bias"]) != k or len(data["mean"]) != p \
            or len(data["scale"]) != p:
        raise FameError(f"not a recognition stacker: weights of shape {shape}, expected "
                        f"({p}, {k}) for {k} categories and {p} proportions", path)
    return data
