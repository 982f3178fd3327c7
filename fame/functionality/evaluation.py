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


def all_scores(models, props, parts=None):
    """Raw and normalised scores of every model, ``{category: (raw, normalised)}``."""
    mask, feats = props.features(parts)
    out = {}
    for c, m in models.items():
        raw = m.evaluate(feats, props.points[mask]).score
        out[c] = (raw, m.normalise(raw))
    return out


def top1(scores) -> str:
    """The category with the highest normalised score."""
    return max(sorted(scores), key=lambda c: scores[c][1])


def margin(scores, category) -> float:
    """A shape's own-category normalised score minus the best other category's."""
    return scores[category][1] - max(v[1] for c, v in scores.items() if c != category)


def margin_ceiling(models, scores, category) -> tuple:
    """How large a shape's margin could be, given where the best other category ranks it.

    Under the normalisation of seed 4.1.2 the shape's own category gives it at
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
    own = models[category]
    p1 = float(own.ranks(scores[category][0])[0])
    best_own = (1 - own.outside_weight) * p1 + own.outside_weight
    others = {c: v for c, v in scores.items() if c != category}
    best = max(sorted(others), key=lambda c: others[c][1])
    p2 = float(models[best].ranks(others[best][0])[1])
    return best_own - models[best].outside_weight * p2, p2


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


def heldout(models, seed=1, count=10, log=None) -> dict:
    """Top-1, per-category AUC, label accuracy and the confusion on held-out shapes."""
    from ..library import generate

    cats = [c for c in CATEGORIES if c in models]
    rows, label_ok, label_n = [], 0, 0
    for c in cats:
        for i in range(count):
            shape = generate(c, seed, i)
            props = ShapeProperties.of_shape(shape)
            scores = all_scores(models, props)
            labels = label_parts(models[c], props, shape.parts)["labels"]
            for p in shape.parts:
                truth = p.label if p.label in models[c].patch_types else None
                label_ok += labels[p.id] == truth
                label_n += 1
            rows.append((c, scores))
        if log:
            log(f"held-out {c}: {sum(top1(s) == c for k, s in rows if k == c)}/{count} top-1")
    confusion = {c: {d: 0 for d in cats} for c in cats}
    for c, s in rows:
        confusion[c][top1(s)] += 1
    auc = {c: roc_auc([s[c][0] for k, s in rows if k == c], [s[c][0] for k, s in rows if k != c])
           for c in cats}
    return {"top1": sum(top1(s) == c for c, s in rows) / len(rows),
            **margin_stats([margin(s, c) for c, s in rows]),
            **ceiling_stats([margin_ceiling(models, s, c) for c, s in rows]),
            "auc": auc, "auc_median": float(np.median(list(auc.values()))),
            "label_accuracy": label_ok / max(label_n, 1), "confusion": confusion,
            "raw_scores": [{"category": c, "scores": {k: v[0] for k, v in s.items()}}
                           for c, s in rows]}


#: Category pairs of the hybrid test (first joined to the left of the second).
HYBRID_PAIRS = [("chair", "desk"), ("chair", "table"), ("shelf", "cart"), ("stool", "cabinet"),
                ("bed", "shelf"), ("bench", "coat_stand"), ("sofa", "tv_bench"),
                ("crib", "table"), ("cart", "basket"), ("desk", "cabinet")]


def hybrids(models, seed=2, per_pair=2) -> dict:
    """Whole-hybrid score vs the parent's own parts, per parent category (raw scores)."""
    from ..evolution.compose import join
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
            **ceiling_stats([], "ikea_"), "ikea_per_category": {}, "ikea": []}


def ikea(models, data=None) -> dict:
    """Recognition of the real IKEA models: top-1, margins and a per-category table.

    ``ikea_top1_strict`` counts a model right when its highest normalised
    score is the category its source word maps to (``data/category_map.yaml``);
    ``ikea_top1`` also accepts the neighbouring categories of
    ``data/category_accept.yaml``. The margin is the true category's normalised
    score minus the best other category's.
    """
    import tempfile

    from ..errors import FameError
    from ..importer import import_shape
    from ..datasets import ikea_models
    from ..shape import load_shape

    models_dirs = ikea_models(data)
    if not models_dirs:
        return no_ikea()
    accept = accepted_categories()
    rows, ceilings = [], []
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
                         "margin": round(margin(scores, truth[0]), 4)})
            ceilings.append(margin_ceiling(models, scores, truth[0]))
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
            **ceiling_stats(ceilings, "ikea_"),
            "ikea_per_category": table, "ikea": rows}


def plot_confusion(confusion, png) -> None:
    """Draw the held-out confusion matrix."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..atomic import atomic_path

    cats = list(confusion)
    mat = np.array([[confusion[c][d] for d in cats] for c in cats], float)
    fig, ax = plt.subplots(figsize=(8, 7))
    ax.imshow(mat / np.maximum(mat.sum(1, keepdims=True), 1), cmap="Blues", vmin=0, vmax=1)
    ax.set_xticks(range(len(cats)), cats, rotation=60, ha="right")
    ax.set_yticks(range(len(cats)), cats)
    for i in range(len(cats)):
        for j in range(len(cats)):
            if mat[i, j]:
                ax.text(j, i, int(mat[i, j]), ha="center", va="center", fontsize=8,
                        color="white" if mat[i, j] > mat[i].sum() / 2 else "black")
    ax.set_xlabel("predicted (highest normalised score)")
    ax.set_ylabel("true category")
    ax.set_title("held-out procedural shapes")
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
                    log=None) -> dict:
    """The full evaluation; writes the two PNGs into ``out_dir`` when given.

    Parameters
    ----------
    count, seed : int
        Held-out shapes per category, and their library seed.
    real_data : bool
        Evaluate on the IKEA models too (``ikea_top1`` is null otherwise).
    """
    from pathlib import Path

    result = heldout(models, seed=seed, count=count, log=log)
    result.update(hybrids(models))
    result.update(ikea(models, data) if real_data else no_ikea())
    if out_dir is not None:
        plot_confusion(result["confusion"], Path(out_dir) / "confusion.png")
        plot_distributions(models, Path(out_dir) / "distributions.png")
    return result
