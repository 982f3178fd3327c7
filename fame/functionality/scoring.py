"""Scoring shapes and partial shapes with the category models, and labelling parts.

Models live in a folder as ``CATEGORY.npz`` (see :mod:`.model`); this module
loads them and turns their evaluations into the JSON that ``fame score`` and
``fame label`` print and the workflow stores.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import FameError
from .model import RECOGNITION_INSIDE_WEIGHT, load_model

#: A part is labelled only if a patch puts at least this share of its weight on it.
LABEL_MINIMUM = 0.05


def load_models(directory) -> dict:
    """Load every ``CATEGORY.npz`` of a folder, keyed by category.

    Raises
    ------
    FameError
        If the folder is missing or holds no model.
    """
    directory = Path(directory)
    if not directory.is_dir():
        raise FameError("models folder not found", directory)
    models = {p.stem: load_model(p) for p in sorted(directory.glob("*.npz"))}
    if not models:
        raise FameError("no models (CATEGORY.npz) in folder", directory)
    return models


def patch_part_sums(W, part_ids, kept_part):
    """Per proto-patch, the sum of its weights on each part: ``{part: sum}`` lists."""
    return [{int(p): round(float(W[kept_part == p, i].sum()), 4) for p in part_ids}
            for i in range(W.shape[1])]


def score_category(model, props, parts=None) -> dict:
    """Score a (partial) shape with one model.

    Parameters
    ----------
    model : fame.functionality.model.CategoryModel
    props : fame.functionality.properties.ShapeProperties
    parts : list of int, optional
        Parts to keep (the whole shape if ``None``).

    Returns
    -------
    dict
        ``raw`` (s = 1 - d), ``normalised`` (the thesis's weights, what partial
        matching compares with θ), ``recognition`` (equal weights, what names a
        shape's category), ``space_free`` and, per proto-patch, its type,
        whether its space is free and its weight sum per part.
    """
    mask, feats = props.features(parts)
    ev = model.evaluate(feats, props.points[mask])
    kept_part = props.part[mask]
    part_ids = sorted(set(kept_part.tolist()))
    free = model.space_free(ev.W, props.points[mask])
    return {
        "raw": round(ev.score, 5),
        "normalised": round(model.normalise(ev.score), 5),
        "recognition": round(model.normalise(ev.score, RECOGNITION_INSIDE_WEIGHT), 5),
        "space_free": all(free),
        "patches": [{"type": t, "space_free": f, "part_weights": s}
                    for t, f, s in zip(model.patch_types, free,
                                       patch_part_sums(ev.W, part_ids, kept_part))],
    }


def score_shape(models, props, parts=None, part_ids=None) -> dict:
    """Scores of a (partial) shape for every category.

    Parameters
    ----------
    part_ids : list of int, optional
        All part ids of the shape, to report parts that carry no points.
    """
    present = set(np.unique(props.part).tolist())
    kept = set(parts if parts is not None else part_ids if part_ids is not None else present)
    if part_ids is not None:
        kept &= set(part_ids)
    empty = sorted(kept - present)
    if not kept & present:
        raise FameError(f"none of the parts {sorted(kept)} carries points")
    keep = None if parts is None else sorted(kept & present)
    return {"parts": sorted(kept & present), "empty_parts": empty,
            "categories": {c: score_category(m, props, keep) for c, m in models.items()}}


def best_category(scores: dict) -> str:
    """The category with the highest recognition score (see :func:`score_category`)."""
    cats = scores["categories"]
    return max(sorted(cats), key=lambda c: cats[c]["recognition"])


def label_units(parts):
    """Groups of part ids that are labelled together: symmetry groups, other parts alone."""
    units = {}
    for p in parts:
        units.setdefault(p.symmetry if p.symmetry is not None else ("part", p.id), []).append(p.id)
    return list(units.values())


def label_parts(model, props, parts) -> dict:
    """Part labels from a model's patches (seed 3.1.3); see :func:`labels_from_weights`.

    Parameters
    ----------
    parts : list of fame.geometry.shape.Part
        The shape's parts (their ids and symmetry groups).
    """
    _, feats = props.features()
    ev = model.evaluate(feats, props.points)
    labels, weights = labels_from_weights(model, ev.W, props.part, parts)
    return {"category": model.category, "labels": labels, "weights": weights}


def labels_from_weights(model, W, point_part, parts, threshold=None):
    """Part labels from patch weights.

    Symmetric parts form one unit (their weight sums are added), as the thesis
    keeps them together. A unit takes the type of the patch with the largest
    weight sum on it if that sum is at least :data:`LABEL_MINIMUM` and at least
    ``threshold`` (one value, or one per proto-patch; default: the model's,
    learned per proto-patch on its training shapes; the thesis uses 0.5) of
    that patch's largest unit sum; else it stays unlabeled.

    Returns
    -------
    labels : dict
        Part id -> label or ``None``.
    weights : dict
        Part id -> {patch type: weight sum on the part}.
    """
    threshold = model.label_threshold if threshold is None else threshold
    part_ids = [p.id for p in parts]
    sums = patch_part_sums(W, part_ids, point_part)
    threshold = np.broadcast_to(np.asarray(threshold, float), (len(sums),))
    units = label_units(parts)
    unit_sums = np.array([[sum(s[p] for p in unit) for s in sums] for unit in units])
    tops = unit_sums.max(axis=0) if len(units) else np.zeros(len(sums))
    labels, weights = {}, {}
    for unit, per in zip(units, unit_sums):
        best = int(np.argmax(per))
        ok = per[best] >= LABEL_MINIMUM and per[best] >= threshold[best] * tops[best]
        for p in unit:
            labels[int(p)] = model.patch_types[best] if ok else None
            weights[int(p)] = {t: s[p] for t, s in zip(model.patch_types, sums)}
    return labels, weights


def shape_labels(shape, props, models) -> dict:
    """The labels artefact of a shape: its own labels if it has any, else predicted.

    A shape that carries labels (a procedural shape, or one the user labelled)
    keeps them (``source: given``); otherwise the model of its category, or of
    the category of the best recognition score when it has none, predicts them
    (``source: predicted``, with the per-part patch weights).
    """
    given = {p.id: p.label for p in shape.parts}
    if any(label is not None for label in given.values()):
        return {"format": "fame-labels/1", "id": shape.id, "source": "given", "category": None,
                "labels": {str(k): v for k, v in given.items()}, "weights": {}}
    known = [c for c in shape.categories if c in models]
    category = known[0] if known else best_category(score_shape(models, props))
    result = label_parts(models[category], props, shape.parts)
    return {"format": "fame-labels/1", "id": shape.id, "source": "predicted",
            "category": category,
            "labels": {str(k): v for k, v in result["labels"].items()},
            "weights": {str(k): v for k, v in result["weights"].items()}}


def apply_labels(shape, labels: dict):
    """Set the parts' labels of ``shape`` from a labels artefact (in place); return it.

    A shape of no category keeps the artefact's predicted one in
    ``meta["predicted_category"]`` (the size a person's room is measured at takes it,
    :func:`fame.geometry.units.size_of`).
    """
    for p in shape.parts:
        p.label = labels["labels"].get(str(p.id))
    if not shape.categories and labels.get("category"):
        shape.meta["predicted_category"] = labels["category"]
    return shape
