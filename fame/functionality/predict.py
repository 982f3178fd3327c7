"""The category of a shape that comes without one, predicted by the models.

An imported shape whose source names no category (no ``category`` argument,
no manifest word that ``data/category_map.yaml`` maps) takes the category with
the highest normalised score (top-1), under recognition's weights
(:data:`fame.functionality.model.RECOGNITION_INSIDE_WEIGHT`). The shape records the guess in
``meta["category_prediction"]``: ``source: "predicted"``, the category, the
margin to the runner-up and every category's normalised score, so a user can
see how sure it is and override it with ``category`` in the config.
"""

from __future__ import annotations


def predict_category(shape, models) -> dict:
    """The top-1 category of a whole shape under ``models``.

    Parameters
    ----------
    shape : fame.shape.Shape
    models : dict
        ``{category: CategoryModel}`` (see :func:`fame.functionality.scoring.load_models`).

    Returns
    -------
    dict
        ``source`` ("predicted"), ``category``, ``margin`` (its normalised score
        minus the runner-up's) and ``scores`` (normalised, per category).
    """
    from .evaluation import all_scores, margin, top1
    from .properties import ShapeProperties

    scores = all_scores(models, ShapeProperties.of_shape(shape))
    best = top1(scores)
    return {"source": "predicted", "category": best,
            "margin": round(margin(scores, best), 4) if len(scores) > 1 else None,
            "scores": {c: round(v[1], 4) for c, v in sorted(scores.items())}}


def categorise(json_path, models) -> dict | None:
    """Give the shape at ``json_path`` its predicted category if it has none.

    The shape file is rewritten atomically with ``categories = [predicted]``
    and ``meta["category_prediction"]``; a shape that has a category is left
    untouched.

    Returns
    -------
    dict or None
        The prediction (see :func:`predict_category`), or ``None`` when the
        shape already had a category.
    """
    from ..shape import load_shape, save_shape

    shape = load_shape(json_path)
    if shape.categories:
        return None
    guess = predict_category(shape, models)
    shape.categories = [guess["category"]]
    shape.meta["category_prediction"] = guess
    save_shape(shape, json_path)
    return guess


def source_names_category(src) -> bool:
    """Whether a source model names its own category (a manifest word the map knows).

    Parameters
    ----------
    src : str or os.PathLike
        A model folder (with or without ``manifest.json``) or a mesh file.
    """
    import json
    from pathlib import Path

    from ..importer.vocabulary import map_category

    manifest = Path(src) / "manifest.json"
    if not manifest.is_file():
        return False
    try:
        word = json.loads(manifest.read_text()).get("category")
    except (OSError, ValueError, AttributeError):
        return False  # the importer reports a broken manifest itself
    return bool(map_category(word))
