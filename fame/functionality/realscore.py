"""Learning and scoring in a fold of the real cross-validation (:mod:`fame.functionality.realcv`).

The capped draw of a fold's real training models (:func:`capped`), the
category models learned from examples in worker processes
(:func:`train_models`), the upright detector fitted and measured per fold
(:func:`upright_fold`), one model's scored row (:func:`score_real`) and what
the inner cross-validation maximises (:func:`objective`).
"""

from __future__ import annotations

import pickle
import tempfile
from pathlib import Path

import numpy as np

from .realexamples import RealModel


def upright_fold(library, train, test) -> list:
    """Fit the upright detector on library and real training features and measure it.

    The penalty is chosen by cross-validation on the training features alone
    (:func:`fame.importer.upright_fit.best_penalty`).

    Parameters
    ----------
    library : numpy.ndarray
        ``(n, 6, k)`` upright features of the library's training shapes.
    train : list of tuple
        :func:`fame.importer.upright_fit.model_features` of the fold's real training
        models.
    test : list of RealModel
        The fold's scored models.

    Returns
    -------
    list of dict
        Per test model: ``as_stored`` (the stored up found), ``turned`` (the share
        of its six turns whose up is found), and the same up to the shape's own
        symmetry, ``as_stored_same`` and ``turned_same`` (a found up that stands the
        shape just as its true up does counts: :attr:`RealModel.standing`).
    """
    from ..importer.upright import CANDIDATES, candidate_scores
    from ..importer.upright_fit import (best_penalty, cross_validate, fit_model,
                                        turn_permutation, turned_cases)

    features = np.concatenate([library, np.stack([u for _, _, u in train])]) if train \
        else library
    detector = fit_model(features, best_penalty(cross_validate(features)))
    # a shape stored (or turned) with true up CANDIDATES[k]: its candidate j is the upright
    # shape's candidate turns_of[k][j]
    turns_of = [turn_permutation(c) for c in CANDIDATES]
    out = []
    for model in test:
        stored, truth, upright = model.upright
        found = int(np.argmax(candidate_scores(stored[None], detector)[0]))
        cases, turns = turned_cases(upright[None])
        picked = np.argmax(candidate_scores(cases, detector), axis=1)
        row = {"as_stored": found == truth, "turned": round(float((picked == turns).mean()), 4)}
        same = [bool(model.standing[turns_of[truth][found]])] + [
            bool(model.standing[turns_of[t][p]]) for p, t in zip(picked, turns)]
        row.update(as_stored_same=same[0], turned_same=round(float(np.mean(same[1:])), 4))
        out.append(row)
    return out


def capped(models, per_category: int, seed: int, key=None) -> list:
    """At most ``per_category`` of ``models`` per category, drawn with ``seed``.

    ``key`` gives an item's category (default its ``category`` attribute).
    """
    key = key or (lambda m: m.category)
    rng = np.random.default_rng(seed)
    out = []
    for c in sorted({key(m) for m in models}):
        mine = [m for m in models if key(m) == c]
        keep = sorted(rng.permutation(len(mine))[:per_category])
        out.extend(mine[i] for i in keep)
    return out


def _train_one(examples_path, category):
    """Worker: learn one category's model from pickled examples."""
    from .train import train_category

    with open(examples_path, "rb") as f:
        examples = pickle.load(f)
    return category, train_category(category, examples)


def train_models(examples, categories, workers=2) -> dict:
    """Learn the models of ``categories`` from ``examples`` in ``workers`` processes
    (0: in this one)."""
    from ..parallel import job_pool
    from .train import train_category

    if workers == 0:
        return {c: train_category(c, examples) for c in categories}
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "examples.pkl"
        with open(path, "wb") as f:
            pickle.dump(examples, f, protocol=pickle.HIGHEST_PROTOCOL)
        with job_pool(workers) as pool:
            done = [pool.submit(_train_one, str(path), c) for c in categories]
            return dict(f.result() for f in done)


def score_real(models, model: RealModel, accept, bank=None) -> dict:
    """One real model's recognition under ``models``, and its part labels against truth.

    With a descriptor ``bank`` (:func:`bank_of`) the row also lists the categories of its
    nearest training shapes (``neighbours``, :func:`fame.functionality.recognition.neighbours`)
    and its ``proportions`` (:func:`fame.functionality.stacking.proportions`), for the
    recognition routes.
    """
    from ..geometry.shape import load_shape
    from .evaluation import all_scores, margin, top1
    from .recognition import neighbours
    from .scoring import label_parts
    from .stacking import proportions_of

    props = model.props
    scores = all_scores(models, props)
    best = top1(scores)
    row = {"source": model.source, "model": model.name, "group": model.group,
           "category": model.category, "predicted": best, "strict": best == model.category,
           "accepted": best == model.category or best in accept.get(model.category, ()),
           "margin": round(margin(scores, model.category), 4),
           "scores": {c: round(float(v[1]), 4) for c, v in sorted(scores.items())}}
    if bank is not None:
        row["neighbours"] = neighbours(model.lfd, bank)
        row["proportions"] = proportions_of(props)
    if model.truth:
        shape = load_shape(model.path)
        labels = label_parts(models[model.category], props, shape.parts)["labels"]
        row["part_labels"] = [int(labels[p.id] == p.label) for p in shape.parts]
    return row


def objective(rows) -> float:
    """What the inner cross-validation maximises: the mean over sources of the strict
    top-1 (so that the many COSEG chairs do not outweigh the IKEA sets)."""
    from .recognition import source_mean

    return source_mean(rows, lambda r: r["strict"])
