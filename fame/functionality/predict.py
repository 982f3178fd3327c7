"""The category of a shape that comes without one, predicted by the models.

An imported shape whose source names no category (no ``category`` argument,
no manifest word that ``data/category_map.yaml`` maps) takes the category the
recognition route names (:mod:`fame.functionality.recognition`): the models'
normalised scores, under recognition's weights
(:data:`fame.functionality.model.RECOGNITION_INSIDE_WEIGHT`), plus the vote of
its nearest training shapes by light field descriptor when the models come with
a descriptor bank (``recognition.bank``); the models alone (top-1) otherwise.
The shape records the guess in ``meta["category_prediction"]``: ``source:
"predicted"``, the category, the margin to the runner-up, every category's
normalised score, and with a bank the route, the neighbours' categories and
what the models alone would name, so a user can see how sure it is and
override it with ``category`` in the config.
"""

from __future__ import annotations


def predict_category(shape, models, bank=None, route=None, stacker=None) -> dict:
    """The category of a whole shape under ``models`` (and a descriptor ``bank``).

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
    models : dict
        ``{category: CategoryModel}`` (see :func:`fame.functionality.scoring.load_models`).
    bank : tuple, optional
        ``(descriptors, categories)`` of the models' training shapes
        (:func:`fame.functionality.recognition.load_bank`).
    route : tuple, optional
        ``(k, beta)`` (default :data:`fame.functionality.recognition.ROUTE`).
    stacker : dict, optional
        The learned route's weights (:func:`fame.functionality.stacking.load`); with a
        bank it names the category instead of ``route``.

    Returns
    -------
    dict
        ``source`` ("predicted"), ``category``, ``margin`` (its joint score minus the
        runner-up's), ``scores`` (normalised, per category); with a bank also ``route``,
        ``neighbours`` and ``models_category``.
    """
    from .evaluation import all_scores, top1
    from .properties import ShapeProperties
    from .recognition import ROUTE, named, neighbours, route_scores

    props = ShapeProperties.of_shape(shape)
    scores = all_scores(models, props)
    out = {"source": "predicted",
           "scores": {c: round(v[1], 4) for c, v in sorted(scores.items())}}
    if bank is None:
        joint = {c: v[1] for c, v in scores.items()}
        best = top1(scores)
    else:
        from ..views.lfd import descriptor

        near = neighbours(descriptor(shape), bank)
        if stacker is not None:
            from .stacking import logits, name, proportions_of

            row = {"scores": out["scores"], "neighbours": near,
                   "proportions": proportions_of(props)}
            joint, best = logits(stacker, row), name(stacker, row)
            out.update(route={"learned": True, "lambda": stacker.get("lambda")},
                       neighbours=near, proportions=row["proportions"])
        else:
            k, beta = ROUTE if route is None else route
            joint = route_scores(scores, near, k, beta)
            best = named(scores, near, k, beta)
            out.update(route={"k": k, "beta": beta}, neighbours=near[:k] if k else [])
        out["models_category"] = top1(scores)
    others = [v for c, v in joint.items() if c != best]
    out["category"] = best
    out["margin"] = round(joint[best] - max(others), 4) if others else None
    return out


def categorise(json_path, models, bank=None, stacker=None) -> dict | None:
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
    from ..geometry.shape import load_shape, save_shape

    shape = load_shape(json_path)
    if shape.categories:
        return None
    guess = predict_category(shape, models, bank, stacker=stacker)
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
