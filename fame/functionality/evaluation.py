"""Evaluation of the category models on shapes they were not trained on.

Held-out procedural shapes (another library seed) give top-1 category accuracy
by normalised score, a ROC AUC per category, and part-label accuracy against
the generator's labels; the real IKEA models give a top-1 accuracy under the
documented category map; procedurally composed two-category hybrids check the
property partial matching relies on: the parts from one parent score higher for
that parent's category than the whole hybrid does.
"""

from __future__ import annotations

import numpy as np

from ..vocab import CATEGORIES
from .model import RECOGNITION_INSIDE_WEIGHT
from .properties import ShapeProperties
from .scoring import label_parts


def roc_auc(positive, negative) -> float:
    """Area under the ROC curve: P(score of a positive > score of a negative)."""
    pos, neg = np.asarray(positive, float), np.asarray(negative, float)
    if len(pos) == 0 or len(neg) == 0:
        return float("nan")
    greater = (pos[:, None] > neg[None, :]).mean()
    ties = (pos[:, None] == neg[None, :]).mean()
    return float(greater + ties / 2)


def all_scores(models, props, parts=None, inside_weight=RECOGNITION_INSIDE_WEIGHT):
    """Raw and normalised scores of every model, ``{category: (raw, normalised)}``.

    ``inside_weight`` is ``w1`` of :meth:`~fame.functionality.model.CategoryModel.normalise`:
    by default recognition's (:data:`~fame.functionality.model.RECOGNITION_INSIDE_WEIGHT`),
    ``None`` for the thesis's shares.
    """
    mask, feats = props.features(parts)
    raw = {c: m.evaluate(feats, props.points[mask]).score for c, m in models.items()}
    return renormalised(models, raw, inside_weight)


def renormalised(models, scores, inside_weight=RECOGNITION_INSIDE_WEIGHT) -> dict:
    """``{category: (raw, normalised)}`` from raw scores (or from such pairs) under other weights."""
    raw = {c: v[0] if isinstance(v, tuple) else v for c, v in scores.items()}
    return {c: (r, models[c].normalise(r, inside_weight)) for c, r in raw.items()}


def top1(scores) -> str:
    """The category with the highest normalised score (ties to the first in alphabetical order)."""
    return max(sorted(scores), key=lambda c: scores[c][1])


def margin(scores, category) -> float:
    """A shape's own-category normalised score minus the best other category's."""
    return scores[category][1] - max(v[1] for c, v in scores.items() if c != category)


def margin_ceiling(models, scores, category, inside_weight=RECOGNITION_INSIDE_WEIGHT) -> tuple:
    """How large a shape's margin could be, given where the best other category ranks it.

    Under the normalisation ``w1 p1 + w2 p2`` (seed 4.1.2; ``inside_weight`` is
    ``w1``, ``None`` for the thesis's shares, and the normalised scores are
    recomputed from the raw ones under it) the shape's own category gives it at
    most ``w1 p1 + w2``: above every training shape outside the category
    (``p2 = 1``), at its rank ``p1`` among the category's own training
    shapes. That rank is kept as it is: a held-out shape comes from the
    generator of the training shapes, so under any model its ``p1`` is spread
    evenly over [0, 1] (median 0.5). The best other category ``d`` gives it at
    least ``w2 p2``, where ``p2`` is its rank among ``d``'s training shapes
    outside ``d``, even if ``d``'s model ranked it below all of ``d``'s own
    shapes. So unless a model of another category ranks the shape lower among
    its outside shapes, no model raises the margin above
    ``w1 p1 + w2 - w2(d) p2``.

    Returns
    -------
    (float, float)
        The ceiling, and ``p2`` of the best other category.
    """
    scores = renormalised(models, scores, inside_weight)
    own = models[category]
    w1, w2 = own.weights(inside_weight)
    p1 = float(own.ranks(scores[category][0])[0])
    others = {c: v for c, v in scores.items() if c != category}
    best = top1(others)
    p2 = float(models[best].ranks(others[best][0])[1])
    return w1 * p1 + w2 - models[best].weights(inside_weight)[1] * p2, p2


def ceiling_stats(ceilings, prefix="") -> dict:
    """Medians of :func:`margin_ceiling` over shapes: ``PREFIXmargin_ceiling_median``
    and ``PREFIXbest_other_p2_median``."""
    if not ceilings:
        return {f"{prefix}margin_ceiling_median": None, f"{prefix}best_other_p2_median": None}
    bound, p2 = np.asarray(ceilings, float).T
    return {f"{prefix}margin_ceiling_median": round(float(np.median(bound)), 4),
            f"{prefix}best_other_p2_median": round(float(np.median(p2)), 4)}


def margin_stats(margins, prefix="") -> dict:
    """Median and 10th percentile of margins, keyed ``PREFIXmargin_median`` and ``..._p10``."""
    m = np.asarray(margins, float)
    if not len(m):
        return {f"{prefix}margin_median": None, f"{prefix}margin_p10": None}
    return {f"{prefix}margin_median": round(float(np.median(m)), 4),
            f"{prefix}margin_p10": round(float(np.percentile(m, 10)), 4)}


def right_under(models, rows, inside_weight, accept=None) -> np.ndarray:
    """Per shape, whether its top-1 under ``inside_weight`` is right: ``(n, 2)`` bool,
    strict (its own category) and accepted (also the neighbours of ``accept``).

    Parameters
    ----------
    rows : list of (str, dict)
        Each shape's true category and its :func:`all_scores` (or raw scores).
    """
    accept = accept or {}
    best = [(c, top1(renormalised(models, s, inside_weight))) for c, s in rows]
    return np.array([(b == c, b == c or b in accept.get(c, ())) for c, b in best],
                    bool).reshape(-1, 2)


def thesis_stats(models, rows, prefix="", accept=None) -> dict:
    """Top-1, margins and the margin ceiling of the same shapes under the thesis's weights.

    Recognition weighs the two training distributions alike
    (:data:`~fame.functionality.model.RECOGNITION_INSIDE_WEIGHT`); these are the
    figures under seed 4.1.2's shares, for comparison.

    Parameters
    ----------
    rows : list of (str, dict)
        Each shape's true category and its :func:`all_scores`.
    accept : dict, optional
        Neighbouring categories also accepted (:func:`accepted_categories`):
        ``PREFIXthesis_top1`` then counts them and ``PREFIXthesis_top1_strict``
        does not.

    Returns
    -------
    dict
        ``PREFIXthesis_top1`` (and ``..._strict``), ``PREFIXthesis_margin_median``,
        ``..._p10``, ``PREFIXthesis_margin_ceiling_median`` and
        ``PREFIXthesis_best_other_p2_median``.
    """
    if not rows:
        top = {f"{prefix}thesis_top1": None}
        if accept is not None:
            top[f"{prefix}thesis_top1_strict"] = None
        return {**top, **margin_stats([], f"{prefix}thesis_"),
                **ceiling_stats([], f"{prefix}thesis_")}
    thesis = [(c, renormalised(models, s, None)) for c, s in rows]
    right = right_under(models, rows, None, accept).mean(axis=0).round(4)
    out = {f"{prefix}thesis_top1": float(right[0])}
    if accept is not None:
        out[f"{prefix}thesis_top1"], out[f"{prefix}thesis_top1_strict"] = map(float, right[::-1])
    return {**out, **margin_stats([margin(s, c) for c, s in thesis], f"{prefix}thesis_"),
            **ceiling_stats([margin_ceiling(models, s, c, None) for c, s in thesis],
                            f"{prefix}thesis_")}


#: ``w1`` values :func:`weight_cross_validation` chooses from (``None``: the thesis's shares).
WEIGHT_GRID = (RECOGNITION_INSIDE_WEIGHT, None, 0.25, 0.4, 0.6, 0.75)


def top1_by_weight(models, rows, accept=None) -> dict:
    """Top-1 of the same shapes under each ``w1`` of :data:`WEIGHT_GRID`.

    Returns
    -------
    dict
        ``{"shares" or str(w1): top-1}``, counting the neighbouring categories
        of ``accept`` as right when it is given.
    """
    column = 0 if accept is None else 1
    return {"shares" if w is None else str(w):
            round(float(right_under(models, rows, w, accept)[:, column].mean()), 4)
            if rows else None for w in WEIGHT_GRID}


def weight_cross_validation(models, rows, accept, folds=5, prefix="ikea_") -> dict:
    """Top-1 on each fold's shapes of the ``w1`` that does best on the other folds.

    The recognition weight is fixed (:data:`~fame.functionality.model.RECOGNITION_INSIDE_WEIGHT`),
    not fitted; this measures what fitting it to these shapes instead would
    give on shapes the fit did not see, so the figures under the fixed weight
    can be read against it. Shapes go to folds by their order (``i % folds``);
    ties go to the earlier weight of :data:`WEIGHT_GRID`.

    Parameters
    ----------
    rows : list of (str, dict)
        Each shape's true category and its :func:`all_scores`.
    accept : dict
        Neighbouring categories also accepted (:func:`accepted_categories`).

    Returns
    -------
    dict
        ``PREFIXtop1_cv``, ``PREFIXtop1_strict_cv`` (accepted and strict top-1
        of the held-out folds together) and ``PREFIXcv_weights`` (the weight
        chosen per fold, ``null`` for the shares).
    """
    if len(rows) < folds:
        return {f"{prefix}top1_cv": None, f"{prefix}top1_strict_cv": None,
                f"{prefix}cv_weights": []}
    right = {w: right_under(models, rows, w, accept) for w in WEIGHT_GRID}
    fold = np.arange(len(rows)) % folds
    hits, chosen = np.zeros((len(rows), 2), bool), []
    for k in range(folds):
        w = max(WEIGHT_GRID, key=lambda w: (right[w][fold != k, 1].sum(),
                                            -WEIGHT_GRID.index(w)))
        hits[fold == k] = right[w][fold == k]
        chosen.append(w)
    return {f"{prefix}top1_cv": round(float(hits[:, 1].mean()), 4),
            f"{prefix}top1_strict_cv": round(float(hits[:, 0].mean()), 4),
            f"{prefix}cv_weights": chosen}


def heldout(models, seed=1, count=10, log=None, bank=None, stacker=None) -> dict:
    """Top-1, per-category AUC, label accuracy and the confusion on held-out shapes.

    ``label_errors`` counts the wrongly labelled parts by category, part name,
    true and predicted label, the most common first. With the models' descriptor
    ``bank`` (:func:`fame.functionality.recognition.load_bank`), ``named_top1`` is the
    share the recognition route names right (:data:`~fame.functionality.recognition.ROUTE`);
    with a ``stacker`` too (:func:`fame.functionality.stacking.load`), ``stacked_top1`` is
    the share the learned route names right.
    """
    from ..views.lfd import descriptor
    from ..library import generate
    from .recognition import ROUTE, named, neighbours
    from .stacking import name as learned
    from .stacking import proportions_of

    cats = [c for c in CATEGORIES if c in models]
    rows, label_ok, label_n, errors, hits, stacked = [], 0, 0, {}, [], []
    for c in cats:
        for i in range(count):
            shape = generate(c, seed, i)
            props = ShapeProperties.of_shape(shape)
            scores = all_scores(models, props)
            if bank is not None:
                near = neighbours(descriptor(shape), bank)
                hits.append(named(scores, near, *ROUTE) == c)
                if stacker is not None:
                    stacked.append(learned(stacker, {
                        "scores": {d: v[1] for d, v in scores.items()}, "neighbours": near,
                        "proportions": proportions_of(props)}) == c)
            labels = label_parts(models[c], props, shape.parts)["labels"]
            for p in shape.parts:
                truth = p.label if p.label in models[c].patch_types else None
                label_ok += labels[p.id] == truth
                label_n += 1
                if labels[p.id] != truth:
                    key = (c, p.name, truth, labels[p.id])
                    errors[key] = errors.get(key, 0) + 1
            rows.append((c, scores))
        if log:
            log(f"held-out {c}: {sum(top1(s) == c for k, s in rows if k == c)}/{count} top-1")
    confusion = {c: {d: 0 for d in cats} for c in cats}
    for c, s in rows:
        confusion[c][top1(s)] += 1
    auc = {c: roc_auc([s[c][0] for k, s in rows if k == c], [s[c][0] for k, s in rows if k != c])
           for c in cats}
    named_top1 = {"named_top1": float(np.mean(hits)), "route": list(ROUTE)} if hits else {}
    if stacked:
        named_top1["stacked_top1"] = float(np.mean(stacked))
    return {"top1": sum(top1(s) == c for c, s in rows) / len(rows), **named_top1,
            **margin_stats([margin(s, c) for c, s in rows]),
            **ceiling_stats([margin_ceiling(models, s, c) for c, s in rows]),
            **thesis_stats(models, rows), "top1_by_weight": top1_by_weight(models, rows),
            "auc": auc, "auc_median": float(np.median(list(auc.values()))),
            "label_accuracy": label_ok / max(label_n, 1), "label_parts": label_n,
            "label_errors": [{"category": c, "part": n, "truth": t, "predicted": q, "count": k}
                             for (c, n, t, q), k in sorted(errors.items(),
                                                           key=lambda e: (-e[1], str(e[0])))],
            "confusion": confusion,
            "raw_scores": [{"category": c, "scores": {k: v[0] for k, v in s.items()}}
                           for c, s in rows]}


#: Obstacles of the functional-space test (shares of the agent's box): a
#: cushion of half its size in every dimension at its centre, and a board
#: across it of this share of its extent along the agent's direction; the
#: cushion moved sideways by this share of the diagonal beyond the box's side
#: is a near miss.
CUSHION, BOARD, BESIDE_GAP = 0.5, 0.1, 0.02


def spaces(models, seed=1, count=10) -> dict:
    """Does the functional-space check see what blocks a shape's functions, and only that?

    On each held-out shape (library seed ``seed``, ``count`` per category),
    the category's model locates its proto-patches, and each interaction of
    the shape's simulated scene whose type is a proto-patch with a space is a
    case: the space is checked
    (:meth:`fame.functionality.model.CategoryModel.space_free`) on the shape
    as it is (it should be free), with a cushion or a board (a solid box, see
    :data:`CUSHION` and :data:`BOARD`) in the agent's space (it should be
    blocked), and with the cushion moved sideways just out of the agent's
    space (it should be free, as arms beside a seat are). Obstacle points are
    drawn on the box's surface at the shape's point density.

    Returns
    -------
    dict
        ``space_kind`` (the models'), ``space_cases``, ``space_free_rate``,
        ``space_cushion_detect_rate``, ``space_board_detect_rate``,
        ``space_beside_free_rate``; ``space_cushion_auc`` and
        ``space_board_auc``, the mean over proto-patches (category and type)
        of the ROC AUC of the occupancy with the obstacle against the
        occupancy of the shapes as they are, which does not depend on the
        tolerances; and ``space_per_type``, the four rates per interaction type.
    """
    from ..library import generate
    from ..geometry.preprocess import PreprocessParams, sample
    from .scenes import SPACE, dense_weights, simulate

    rng = np.random.default_rng(seed)
    tally, occupancy = {}, {}
    for c in [c for c in CATEGORIES if c in models]:
        model = models[c]
        for i in range(count):
            shape = generate(c, seed, i)
            cloud = sample(shape, PreprocessParams())
            props = ShapeProperties.from_cloud(cloud)
            points = props.points
            W = model.evaluate(props.features()[1], points).W
            area = sum(float(shape.part_mesh(pid).area) for pid in shape.part_ids)
            diag = float(np.linalg.norm(np.ptp(points, axis=0)))
            density = len(points) / max(area, 1e-12)
            as_built = model.space_occupancy(W, points)
            for inter in simulate(shape, cloud)["interactions"]:
                t = inter["type"]
                if t not in model.patch_types or inter["space"] is None:
                    continue
                k = model.patch_types.index(t)
                if np.isnan(model.spaces[k]).any():
                    continue
                centroid = dense_weights(inter, len(points)) @ points  # the weights sum to 1
                lo = centroid + np.asarray(inter["space"]["lo"]) * diag
                hi = centroid + np.asarray(inter["space"]["hi"]) * diag
                half = CUSHION * (hi - lo) / 2
                cushion = _box_points((lo + hi) / 2, half, density, rng)
                board_half = (hi - lo) / 2
                board_half[1 if SPACE[t][0] == "front" else 2] *= BOARD
                board = _box_points((lo + hi) / 2, board_half, density, rng)
                side = int(np.argmax((hi - lo)[:2]))
                beside = cushion.copy()
                beside[:, side] += (hi - lo)[side] / 2 + BESIDE_GAP * diag + half[side]
                occ = [as_built[k]] + [model.space_occupancy(W, points, np.r_[points, extra])[k]
                                       for extra in (cushion, board, beside)]
                ok = [occ[0] <= model.space_tolerance[k], occ[1] > model.space_tolerance[k],
                      occ[2] > model.space_tolerance[k], occ[3] <= model.space_tolerance[k]]
                row = tally.setdefault(t, np.zeros(5))
                row += [*ok, 1]
                occupancy.setdefault((c, t), []).append(occ[:3])

    def rates(r):
        n = max(int(r[4]), 1)
        return {"free": round(r[0] / n, 4), "cushion_detect": round(r[1] / n, 4),
                "board_detect": round(r[2] / n, 4), "beside_free": round(r[3] / n, 4),
                "cases": int(r[4])}

    total = rates(np.sum(list(tally.values()), axis=0) if tally else np.zeros(5))
    groups = [np.array(v) for v in occupancy.values()]
    auc = {name: round(float(np.mean([roc_auc(g[:, j], g[:, 0]) for g in groups])), 4)
           if groups else None for j, name in ((1, "cushion"), (2, "board"))}
    return {"space_kind": sorted({m.space_kind for m in models.values()}),
            "space_cases": total["cases"], "space_free_rate": total["free"],
            "space_cushion_detect_rate": total["cushion_detect"],
            "space_board_detect_rate": total["board_detect"],
            "space_beside_free_rate": total["beside_free"],
            "space_cushion_auc": auc["cushion"], "space_board_auc": auc["board"],
            "space_per_type": {t: rates(r) for t, r in sorted(tally.items())}}


def _box_points(centre, half, density, rng) -> np.ndarray:
    """Points on the surface of an axis-aligned box, ``density`` per unit area (at least 8)."""
    size = 2 * np.asarray(half, float)
    faces = [(a, s) for a in range(3) for s in (-1, 1)]
    areas = np.array([np.prod(np.delete(size, a)) for a, _ in faces])
    n = max(8, int(round(density * areas.sum())))
    pick = rng.choice(len(faces), size=n, p=areas / areas.sum())
    pts = centre + (rng.random((n, 3)) - 0.5) * size
    for f, (a, s) in enumerate(faces):
        pts[pick == f, a] = centre[a] + s * half[a]
    return pts


#: Category pairs of the hybrid test (first joined to the left of the second).
HYBRID_PAIRS = [("chair", "desk"), ("chair", "table"), ("shelf", "cart"), ("stool", "cabinet"),
                ("bed", "shelf"), ("bench", "coat_stand"), ("sofa", "tv_bench"),
                ("crib", "table"), ("cart", "basket"), ("desk", "cabinet")]


def hybrids(models, seed=2, per_pair=2) -> dict:
    """Whole-hybrid score vs the parent's own parts, per parent category (raw scores)."""
    from ..geometry.compose import join
    from ..library import generate

    rows = []
    for k, (ca, cb) in enumerate(HYBRID_PAIRS):
        if ca not in models or cb not in models:
            continue
        for i in range(per_pair):
            a, b = generate(ca, seed, i), generate(cb, seed, i)
            shape = join(a, a.part_ids, b, b.part_ids, f"{ca}_{cb}_{i}")
            pa, pb = shape.lineage["parent_parts"].values()
            props = ShapeProperties.of_shape(shape)
            whole = all_scores(models, props)
            for cat, own in ((ca, pa), (cb, pb)):
                part_score = all_scores({cat: models[cat]}, props, own)[cat][0]
                rows.append({"hybrid": shape.id, "category": cat, "whole": round(whole[cat][0], 4),
                             "own_parts": round(part_score, 4), "partial_wins": part_score > whole[cat][0]})
    wins = sum(r["partial_wins"] for r in rows)
    return {"hybrid_partial_wins": wins / max(len(rows), 1), "hybrids": rows}


def accepted_categories(path=None) -> dict:
    """Per category, the other categories ``ikea_top1`` also accepts (``data/category_accept.yaml``)."""
    import yaml

    from ..importer.vocabulary import DATA_DIR

    data = yaml.safe_load(open(path or DATA_DIR / "category_accept.yaml")) or {}
    return {c: set(v) for c, v in data.items()}


def no_ikea() -> dict:
    """The IKEA figures when the real models are absent or not evaluated (all null)."""
    return {"ikea_top1": None, "ikea_top1_strict": None, **margin_stats([], "ikea_"),
            **ceiling_stats([], "ikea_"), **thesis_stats({}, [], "ikea_", {}),
            **weight_cross_validation({}, [], {}), "ikea_top1_by_weight": {},
            "ikea_top1_strict_by_weight": {},
            "ikea_per_category": {}, "ikea": []}


def ikea(models, data=None) -> dict:
    """Recognition of the real IKEA models: top-1, margins and a per-category table.

    ``ikea_top1_strict`` counts a model right when its highest recognition
    score (:func:`all_scores`) is the category its source word maps to
    (``data/category_map.yaml``); ``ikea_top1`` also accepts the neighbouring
    categories of ``data/category_accept.yaml``. The margin is the true
    category's recognition score minus the best other category's. The same
    under the thesis's weights are ``ikea_thesis_*`` (:func:`thesis_stats`).
    """
    import tempfile

    from ..errors import FameError
    from ..importer import import_shape
    from ..datasets import ikea_models
    from ..geometry.shape import load_shape

    models_dirs = ikea_models(data)
    if not models_dirs:
        return no_ikea()
    accept = accepted_categories()
    rows, scored = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for model_dir in models_dirs:
            try:
                shape = load_shape(import_shape(model_dir, tmp))
            except FameError:
                continue
            truth = [c for c in shape.categories if c in models]
            if not truth:
                continue
            scores = all_scores(models, ShapeProperties.of_shape(shape))
            best = top1(scores)
            rows.append({"model": model_dir.name, "category": truth[0], "predicted": best,
                         "strict": best == truth[0],
                         "accepted": best == truth[0] or best in accept.get(truth[0], ()),
                         "margin": round(margin(scores, truth[0]), 4),
                         "raw_scores": {c: round(float(v[0]), 6) for c, v in scores.items()}})
            scored.append((truth[0], scores))
    if not rows:
        return no_ikea()
    table = {}
    for r in rows:
        t = table.setdefault(r["category"], {"models": 0, "strict": 0, "accepted": 0,
                                             "predicted": {}})
        t["models"] += 1
        t["strict"] += r["strict"]
        t["accepted"] += r["accepted"]
        t["predicted"][r["predicted"]] = t["predicted"].get(r["predicted"], 0) + 1
    return {"ikea_top1": round(sum(r["accepted"] for r in rows) / len(rows), 4),
            "ikea_top1_strict": round(sum(r["strict"] for r in rows) / len(rows), 4),
            **margin_stats([r["margin"] for r in rows], "ikea_"),
            **ceiling_stats([margin_ceiling(models, s, c) for c, s in scored], "ikea_"),
            **thesis_stats(models, scored, "ikea_", accept),
            **weight_cross_validation(models, scored, accept),
            "ikea_top1_by_weight": top1_by_weight(models, scored, accept),
            "ikea_top1_strict_by_weight": top1_by_weight(models, scored),
            "ikea_per_category": table, "ikea": rows}


def plot_confusion(confusion, png, title="held-out procedural shapes") -> None:
    """Draw a confusion matrix, ``{true: {predicted: count}}``: a row per true category,
    a column per category predicted (the rows' first)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..atomic import atomic_path

    cats = list(confusion)
    cols = cats + sorted({d for row in confusion.values() for d in row} - set(cats))
    mat = np.array([[confusion[c].get(d, 0) for d in cols] for c in cats], float)
    fig, ax = plt.subplots(figsize=(8, 2.4 + 0.4 * len(cats)) if len(cats) < 10 else (8, 7))
    ax.imshow(mat / np.maximum(mat.sum(1, keepdims=True), 1), cmap="Blues", vmin=0, vmax=1)
    ax.set_xticks(range(len(cols)), cols, rotation=60, ha="right")
    ax.set_yticks(range(len(cats)), cats)
    for i in range(len(cats)):
        for j in range(len(cols)):
            if mat[i, j]:
                ax.text(j, i, int(mat[i, j]), ha="center", va="center", fontsize=8,
                        color="white" if mat[i, j] > mat[i].sum() / 2 else "black")
    ax.set_xlabel("predicted (highest recognition score)")
    ax.set_ylabel("true category")
    ax.set_title(title)
    fig.tight_layout()
    with atomic_path(png) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)


def plot_distributions(models, png) -> None:
    """Per category, the training score distributions inside (green) and outside (red)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..atomic import atomic_path

    cats = [c for c in CATEGORIES if c in models]
    cols = 5
    rows = -(-len(cats) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3 * cols, 2.4 * rows), squeeze=False)
    for ax, c in zip(axes.ravel(), cats):
        m = models[c]
        lo = min(m.inside.min(initial=1), m.outside.min(initial=1))
        bins = np.linspace(lo, 1, 25)
        ax.hist(m.outside, bins, color="tab:red", alpha=0.6, density=True, label="outside")
        ax.hist(m.inside, bins, color="tab:green", alpha=0.6, density=True, label="inside")
        ax.set_title(c, fontsize=10)
        ax.tick_params(labelsize=7)
    for ax in axes.ravel()[len(cats):]:
        ax.axis("off")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("training score distributions per category model (raw score s = 1 - d)")
    fig.tight_layout()
    with atomic_path(png) as tmp:
        fig.savefig(tmp, format="png", dpi=100)
    plt.close(fig)


def evaluate_models(models, out_dir=None, data=None, count=10, seed=1, real_data=True,
                    log=None, bank=None, stacker=None) -> dict:
    """The full evaluation; writes the two PNGs into ``out_dir`` when given.

    Parameters
    ----------
    count, seed : int
        Held-out shapes per category, and their library seed.
    real_data : bool
        Evaluate on the IKEA models too (``ikea_top1`` is null otherwise).
    bank : tuple, optional
        The models' descriptor bank: the held-out shapes are also named by the
        recognition route (:func:`heldout`).
    stacker : dict, optional
        The models' learned route: with the bank, the held-out shapes are also named by it.
    """
    from pathlib import Path

    result = heldout(models, seed=seed, count=count, log=log, bank=bank, stacker=stacker)
    result.update(hybrids(models))
    result.update(spaces(models, seed=seed, count=count))
    result.update(ikea(models, data) if real_data else no_ikea())
    if out_dir is not None:
        plot_confusion(result["confusion"], Path(out_dir) / "confusion.png")
        plot_distributions(models, Path(out_dir) / "distributions.png")
    return result
