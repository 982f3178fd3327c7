"""The upright detector's learned model: fitted weights and candidate scores.

The weights fitted by :mod:`fame.importer.upright_fit` are stored in
:data:`WEIGHTS_FILE` (``upright_weights.json``, package data beside this
module) and read by :func:`load_weights`. A candidate's score is linear in
the standardised model terms of its features (:func:`model_inputs`: the
features clipped to the training range and standardised, and their pairwise
products, :func:`expand`); :func:`candidate_scores` gives the scores and
:func:`softmax` their probabilities.
"""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path

import numpy as np

from ..errors import FameError
from .upright_features import FEATURES

#: The committed weights file.
WEIGHTS_FILE = Path(__file__).with_name("upright_weights.json")


# --------------------------------------------------------------------------- model


@lru_cache(maxsize=4)
def _read_weights(path: str) -> dict:
    return json.loads(Path(path).read_text())


def load_weights(path=None) -> dict:
    """Read the fitted weights (default :data:`WEIGHTS_FILE`).

    Raises
    ------
    FameError
        If the file is absent or its feature names differ from :data:`FEATURES`.
    """
    path = Path(path) if path is not None else WEIGHTS_FILE
    if not path.exists():
        raise FameError("upright weights not found; run `fame eval upright --fit`", path)
    data = _read_weights(str(path.resolve()))
    if tuple(data.get("features", ())) != FEATURES:
        raise FameError("upright weights were fitted on other features; run "
                        "`fame eval upright --fit`", path, "features")
    return data


def softmax(scores) -> np.ndarray:
    """Softmax over the last axis."""
    e = np.exp(scores - scores.max(axis=-1, keepdims=True))
    return e / e.sum(axis=-1, keepdims=True)


def expand(z) -> np.ndarray:
    """Model terms of standardised features: the features and their pairwise products.

    Parameters
    ----------
    z : numpy.ndarray
        ``(..., k)`` standardised features.

    Returns
    -------
    numpy.ndarray
        ``(..., k + k (k + 1) / 2)``: ``z`` then ``z_i z_j`` for ``i <= j``.
    """
    i, j = np.triu_indices(z.shape[-1])
    return np.concatenate([z, z[..., i] * z[..., j]], axis=-1)


def model_inputs(features, weights: dict) -> np.ndarray:
    """Standardised model terms of feature rows under fitted ``weights``.

    Features are clipped to their training range (``low``, ``high``), so
    that a shape unlike the training shapes is not scored by extrapolated
    products, standardised (``mean``, ``scale``), expanded (:func:`expand`)
    and the terms standardised again (``term_mean``, ``term_scale``).
    """
    features = np.clip(features, weights["low"], weights["high"])
    z = (features - np.asarray(weights["mean"])) / np.asarray(weights["scale"])
    return (expand(z) - np.asarray(weights["term_mean"])) / np.asarray(weights["term_scale"])


def candidate_scores(features, weights: dict) -> np.ndarray:
    """Linear scores of the model terms of feature rows (``weights["weights"]``)."""
    return model_inputs(features, weights) @ np.asarray(weights["weights"])
