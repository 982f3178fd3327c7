"""Learning category functionality models from simulated scenes of training shapes."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..vocab import LABELS
from .descriptors import BINARY, BINS
from .model import (PATCH_SHARE, SPACE_TOLERANCE, CategoryModel, binary_descriptor, pair_onehot,
                    pair_sample, unary_onehot)
from .properties import NAMES, ShapeProperties
from .scenes import INWARD_SPACES, dense_weights
from .spaces import SPACE_KINDS, box_to_frame, footprint, space_frame


#: Key of the whole shape among an example's patches (the binary context patch).
WHOLE = "whole_shape"


@dataclass(eq=False)
class Example:
    """One training shape: its categories, properties and true patches."""

    id: str
    categories: list
    props: ShapeProperties
    features: np.ndarray
    patches: dict  # interaction type -> (n,) weights
    spaces: dict  # interaction type -> (2, 3) relative box or None
    parts: list  # the shape's parts, with their true labels


def make_example(shape, cloud, scene) -> Example:
    """Bundle a training shape, its points and its scene."""
    props = ShapeProperties.from_cloud(cloud)
    _, feats = props.features()
    n = len(cloud)
    patches = {it["type"]: dense_weights(it, n) for it in scene["interactions"]}
    patches[WHOLE] = np.full(n, 1.0 / n)
    spaces = {it["type"]: None if it["space"] is None else np.array([it["space"]["lo"],
                                                                    it["space"]["hi"]])
              for it in scene["interactions"]}
    return Example(shape.id, list(shape.categories), props, feats, patches, spaces,
                   list(shape.parts))


def _unary(example, t):
    return (example.patches[t] @ unary_onehot(example.features)).reshape(len(NAMES), BINS)


def _binary(example, ti, tj):
    pts = example.props.points
    sample = pair_sample(len(pts))
    return binary_descriptor(pair_onehot(pts, sample), example.patches[ti][sample],
                             example.patches[tj][sample])


def _ratio(ins, types):
    """Log likelihood ratio tables (m, F * BINS) of patch points against all points."""
    eps = 1e-3
    total = sum(unary_onehot(e.features).mean(axis=0) for e in ins)
    rows = []
    for t in types:
        patch = sum(e.patches[t] @ unary_onehot(e.features) for e in ins if t in e.patches)
        p = (patch.reshape(len(NAMES), BINS) + eps)
        q = (total.reshape(len(NAMES), BINS) + eps)
        rows.append(np.log((p / p.sum(1, keepdims=True)) / (q / q.sum(1, keepdims=True))).ravel())
    return np.array(rows)


def _spaces(ins, types):
    """Per proto-patch, the median of the training shapes' spaces, each in its patch's frame
    (:func:`fame.functionality.spaces.space_frame`)."""
    out = np.full((len(types), 2, 3), np.nan)
    for i, t in enumerate(types):
        boxes = [box_to_frame(e.spaces[t], *space_frame(e.patches[t] @ e.props.points,
                                                        footprint(e.props.points),
                                                        t in INWARD_SPACES))
                 for e in ins if e.spaces.get(t) is not None]
        if boxes:
            out[i] = np.median(np.stack(boxes), axis=0)
    return out


def _fisher(terms, inside):
    """Relevance weights: how well each property separates inside from outside shapes."""
    a, b = terms[inside], terms[~inside]
    gap = (b.mean(axis=0) - a.mean(axis=0)) / (a.std(axis=0) + b.std(axis=0) + 1e-6)
    w = gap.clip(min=0.05)
    return w / w.sum()


#: Relevance learning: exponentiated-gradient steps, step size, and the weight of
#: the pull towards uniform weights (a KL divergence) against the ranking loss.
RANK_STEPS, RANK_STEP, RANK_PRIOR = 300, 0.5, 0.02


def ranking_weights(terms, inside, start=None, prior=RANK_PRIOR, steps=RANK_STEPS):
    """Relevance weights Ω that rank the category's shapes closer than all others.

    Hu et al. (2016) learn Ω by metric learning: the weighted distance
    ``d = Ω · t`` of a shape of the category should be smaller than that of a
    shape outside it. We minimise, over Ω on the simplex, the mean logistic
    loss of every (inside, outside) pair,
    ``log(1 + exp((d_in - d_out) / tau))``, plus ``prior`` times the KL
    divergence of Ω from the starting weights (so no term is dropped on the
    evidence of the training shapes alone), by exponentiated gradient descent.
    ``tau`` is the spread (standard deviation) of the distances under the
    starting weights, so the loss does not depend on the terms' scale.

    Parameters
    ----------
    terms : (N, K) float
        Every training shape's unary and binary terms (before Ω).
    inside : (N,) bool
        Which shapes belong to the category.
    start : (K,) float, optional
        Starting weights, which the prior pulls towards (default uniform).

    Returns
    -------
    (K,) float
        Non-negative weights summing to 1.
    """
    terms = np.asarray(terms, float)
    k = terms.shape[1]
    anchor = np.full(k, 1.0 / k) if start is None else np.asarray(start, float) / np.sum(start)
    anchor = np.maximum(anchor, 1e-9)
    alpha = anchor.copy()
    a, b = terms[inside], terms[~inside]
    if not len(a) or not len(b):
        return alpha
    diff = (a[:, None, :] - b[None, :, :]).reshape(-1, k)  # d_in - d_out per pair, per term
    tau = max(float(np.std(terms @ alpha)), 1e-9)
    for _ in range(steps):
        z = diff @ alpha / tau
        sig = 0.5 * (1 + np.tanh(z / 2))  # the logistic function, overflow-free
        grad = diff.T @ sig / (len(diff) * tau) + prior * (np.log(alpha / anchor) + 1)
        alpha = alpha * np.exp(-RANK_STEP * grad / (np.abs(grad).max() + 1e-12))
        alpha = np.maximum(alpha / alpha.sum(), 1e-9)
    return alpha / alpha.sum()


#: How Ω is learned: ``"fisher"`` (:func:`_fisher`, a per-term criterion) or
#: ``"ranking"`` (:func:`ranking_weights`, the metric learning of Hu et al.,
#: started from and pulled towards the Fisher weights). The default is the one
#: that measured better on validation shapes (library seed 3, see the docs' Functionality models page).
RELEVANCE = "fisher"
RELEVANCE_METHODS = ("fisher", "ranking")
#: How the functional spaces are placed on a shape (``models.space``; see
#: :mod:`fame.functionality.spaces`).
SPACE = "box"
#: Rounds of locating the patches and re-learning Ω under the new weights.
RELEVANCE_ROUNDS = 1


#: Label thresholds tried on the training shapes for the whole category.
LABEL_THRESHOLDS = (0.3, 0.4, 0.5, 0.6, 0.7)

#: Thresholds tried per proto-patch, starting from the category's.
PATCH_LABEL_THRESHOLDS = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8)

#: Rounds of choosing each proto-patch's threshold with the others fixed.
LABEL_ROUNDS = 3


def _label_accuracy(model, pairs, threshold) -> float:
    """Share of the parts of ``pairs`` (example, evaluation) labelled right under ``threshold``."""
    from .scoring import labels_from_weights

    ok = n = 0
    for e, ev in pairs:
        labels, _ = labels_from_weights(model, ev.W, e.props.part, e.parts, threshold)
        for p in e.parts:
            ok += labels[p.id] == (p.label if p.label in model.patch_types else None)
            n += 1
    return ok / max(n, 1)


def _label_thresholds(model, pairs) -> np.ndarray:
    """Per proto-patch, the label threshold that labels the category's training shapes best.

    First one threshold for all the category's proto-patches from
    :data:`LABEL_THRESHOLDS` (ties to the thesis's 0.5); then, for
    :data:`LABEL_ROUNDS` rounds, each proto-patch's from
    :data:`PATCH_LABEL_THRESHOLDS` with the others fixed (ties keep the
    current value, then the closer one). A patch that spans several parts,
    such as the storage of a basket's floor and walls, needs a lower share than
    one that lies on a single part.

    Returns
    -------
    (m,) float
    """
    m = len(model.patch_types)
    start = max(LABEL_THRESHOLDS,
                key=lambda t: (_label_accuracy(model, pairs, t), -abs(t - 0.5)))
    thr = np.full(m, float(start))
    for _ in range(LABEL_ROUNDS):
        for j in range(m):
            def trial(t, j=j):
                return np.r_[thr[:j], t, thr[j + 1:]]
            thr[j] = max(PATCH_LABEL_THRESHOLDS,
                         key=lambda t: (_label_accuracy(model, pairs, trial(t)), -abs(t - thr[j])))
    return thr


#: The space tolerance is this factor times the 95th percentile of the
#: occupancies of the category's own training shapes (at least SPACE_TOLERANCE).
SPACE_MARGIN = 1.25


def space_tolerances(model, pairs) -> np.ndarray:
    """Per proto-patch, the functional-space occupancy the category's own shapes show.

    Parameters
    ----------
    pairs : list of (Example, Evaluation)
        The category's training shapes and the model's evaluation of each
        (left out of its own nearest-neighbour search).
    """
    occupancy = np.array([model.space_occupancy(ev.W, e.props.points) for e, ev in pairs])
    out = np.full(len(model.patch_types), SPACE_TOLERANCE)
    for i in range(len(model.patch_types)):
        values = occupancy[:, i][~np.isnan(occupancy[:, i])] if len(occupancy) else []
        if len(values):
            out[i] = max(SPACE_TOLERANCE, SPACE_MARGIN * float(np.percentile(values, 95)))
    return np.round(out, 4)


def train_category(category, examples, log=None, relevance=None,
                   space=None) -> CategoryModel:
    """Learn the model of one category from all training examples.

    Proto-patches are the interaction types seen on at least :data:`PATCH_SHARE`
    of the category's shapes. Ω is learned from every example (inside and
    outside the category), and the normalisation distributions are the scores
    of all examples under the learned Ω, each inside shape scored with itself
    left out of the nearest-neighbour search.

    Parameters
    ----------
    relevance : str, optional
        How Ω is learned (default :data:`RELEVANCE`).
    space : str, optional
        How the functional spaces are placed on a shape, one of
        :data:`fame.functionality.spaces.SPACE_KINDS` (default :data:`SPACE`);
        the space tolerances are learned under it.
    """
    relevance = RELEVANCE if relevance is None else relevance
    if relevance not in RELEVANCE_METHODS:
        raise ValueError(f"unknown relevance learning {relevance!r}")
    space = SPACE if space is None else space
    if space not in SPACE_KINDS:
        raise ValueError(f"unknown functional space kind {space!r}")
    ins = [e for e in examples if category in e.categories]
    if not ins:
        from ..errors import FameError

        raise FameError(f"no training shapes of category {category!r}")
    types = [t for t in LABELS if sum(t in e.patches for e in ins) >= PATCH_SHARE * len(ins)]
    rows_u = {t: [e for e in ins if t in e.patches] for t in types + [WHOLE]}
    unary = [np.stack([_unary(e, t) for e in rows_u[t]]) for t in types + [WHOLE]]
    binary, rows_b = {}, {}
    context = types + [WHOLE]  # index len(types): the whole shape, a fixed context patch
    for i in range(len(types)):
        for j in range(i + 1, len(context)):
            rows = [e for e in ins if types[i] in e.patches and context[j] in e.patches]
            if rows:
                binary[i, j] = np.stack([_binary(e, types[i], context[j]) for e in rows])
                rows_b[i, j] = rows
    n_terms = len(unary) * len(NAMES) + len(binary) * len(BINARY)
    model = CategoryModel(category, types, unary, binary, _ratio(ins, types),
                          np.full(n_terms, 1 / n_terms), _spaces(ins, types))

    def leave_out(e):
        ex = {("u", i): rows_u[t].index(e) for i, t in enumerate(types + [WHOLE])
              if e in rows_u[t]}
        ex.update({("b", i, j): rows.index(e) for (i, j), rows in rows_b.items() if e in rows})
        return ex

    def evaluate_all():
        return [model.evaluate(e.features, e.props.points, leave_out(e)) for e in examples]

    inside = np.array([category in e.categories for e in examples])
    evals = evaluate_all()
    for _ in range(RELEVANCE_ROUNDS if relevance == "ranking" else 1):
        terms = np.array([np.r_[v.unary_terms.ravel(), v.binary_terms.ravel()] for v in evals])
        model.alpha = _fisher(terms, inside)
        if relevance == "ranking":
            model.alpha = ranking_weights(terms, inside, model.alpha)
        evals = evaluate_all()
    scores = np.array([v.score for v in evals])
    model.inside, model.outside = np.sort(scores[inside]), np.sort(scores[~inside])
    own = [(e, v) for e, v, k in zip(examples, evals, inside) if k]
    model.label_threshold = _label_thresholds(model, own)
    model.space_kind = space
    model.space_tolerance = space_tolerances(model, own)
    if log:
        log(f"{category}: {len(ins)} shapes, proto-patches {types}, "
            f"inside median {np.median(model.inside):.3f}, outside median "
            f"{np.median(model.outside):.3f}, label thresholds {model.label_threshold.tolist()}, "
            f"space tolerance {model.space_tolerance.tolist()}")
    return model


def load_examples(shape_dirs, points_dirs, scene_dirs, log=None, keep=None) -> list:
    """Training examples from matching folders of shapes, points and scenes.

    Parameters
    ----------
    shape_dirs, points_dirs, scene_dirs : list of path
        Per library kind: the shapes (``ID.json``), their ``ID.points.ply`` and
        their ``ID.json`` scenes, in the same order.
    keep : set of str, optional
        Only the shapes of these ids (default all).
    """
    from pathlib import Path

    from ..geometry.sampling import load_points
    from ..schemas import read_json
    from ..geometry.shape import load_shape

    examples = []
    for sdir, pdir, cdir in zip(shape_dirs, points_dirs, scene_dirs, strict=True):
        for path in sorted(Path(sdir).glob("*.json")):
            if keep is not None and path.stem not in keep:
                continue
            shape = load_shape(path)
            cloud = load_points(Path(pdir) / f"{path.stem}.points.ply")
            scene = read_json(Path(cdir) / f"{path.stem}.json", "scene")
            examples.append(make_example(shape, cloud, scene))
    if log:
        log(f"{len(examples)} training shapes")
    return examples


def model_summary(model) -> dict:
    """A JSON summary of a model: proto-patches, Ω and the score distributions."""
    context = model.patch_types + [WHOLE]
    names = [f"{t}:{n}" for t in context for n in NAMES]
    names += [f"{context[i]}-{context[j]}:{b}" for i, j in model.binary for b in BINARY]
    return {
        "format": "fame-model-summary/1",
        "category": model.category,
        "proto_patches": model.patch_types,
        "training_patches": [int(len(u)) for u in model.unary],
        "alpha": dict(zip(names, np.round(model.alpha, 5).tolist())),
        "label_threshold": dict(zip(model.patch_types,
                                    np.asarray(model.label_threshold, float).tolist())),
        "space_kind": model.space_kind,
        "space_tolerance": dict(zip(model.patch_types, np.round(model.space_tolerance, 4).tolist())),
        "inside_scores": np.round(model.inside, 5).tolist(),
        "outside_scores": np.round(model.outside, 5).tolist(),
    }


def normalization_table(summary_paths) -> dict:
    """The normalisation distributions D1 (inside) and D2 (outside) of every model."""
    from ..schemas import read_json

    table = {}
    for path in summary_paths:
        s = read_json(path)
        n1, n2 = len(s["inside_scores"]), len(s["outside_scores"])
        table[s["category"]] = {"inside": s["inside_scores"], "outside": s["outside_scores"],
                                "w_inside": n1 / max(n1 + n2, 1),
                                "w_outside": n2 / max(n1 + n2, 1)}
    return {"format": "fame-normalization/1", "categories": table}
