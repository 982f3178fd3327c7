"""Fitting the upright detector's weights on procedural library shapes.

The training cases are library shapes of **seed 0** only (:data:`FIT_SEED`;
seed 1 measures the detector, see :func:`fame.evaluate.eval_upright`), the
first :data:`FIT_COUNT` of every kind of :data:`fame.library.KINDS`. Library
shapes stand +Z up, so each shape turned to each of the six candidate ups
(:func:`fame.importer.upright.turned`) is one case whose true up is known.

The model is a conditional (softmax) logistic regression over the six
candidates of a case: candidate ``c`` scores ``w . t_c``, with ``t_c`` the
standardised terms of its features (the features, standardised by the mean
and standard deviation of all training candidates, and their pairwise
products: :func:`fame.importer.upright.expand`), and ``w`` minimises the mean
cross-entropy of the true up plus ``L2 / 2 * |w|^2``. The penalty is chosen by
:data:`FOLDS`-fold cross-validation over :data:`L2_GRID` on the same seed-0
shapes: the best held-out accuracy, then the lowest held-out log loss
(:func:`best_penalty`). Newton's method from ``w = 0``
makes the fit deterministic (no random start; the surface samples have a
fixed seed). :func:`write_weights` stores the result in
:data:`fame.importer.upright.WEIGHTS_FILE`; ``fame eval upright --fit`` runs
it all (about two minutes on two cores).
"""

from __future__ import annotations

import numpy as np

from .normalise import UP_ROTATIONS
from .upright import (CANDIDATES, FEATURES, KEEP_BELOW, WEIGHTS_FILE, candidate_scores, expand,
                      feature_matrix, softmax)

#: Library seed of the training shapes (never the evaluation's seed 1).
FIT_SEED = 0

#: Training shapes per library kind.
FIT_COUNT = 30

#: Default L2 penalty on the standardised weights (per training case).
L2 = 3e-2

#: Penalties tried by the cross-validation of :func:`fit_weights`.
L2_GRID = (0.3, 0.1, 0.03, 0.01, 0.003, 0.001)

#: Folds of the cross-validation (every ``FOLDS``-th shape is held out together).
FOLDS = 5

#: Newton iterations (the loss is convex; it converges in far fewer).
ITERATIONS = 50


def shape_meshes(shape) -> list:
    """The part meshes of a :class:`fame.geometry.shape.Shape`, in part order."""
    return [shape.part_mesh(pid) for pid in shape.part_ids]


def turn_permutation(axis: str) -> list:
    """Which upright candidate each candidate of a shape turned to ``axis`` is.

    A +Z-up shape turned to ``axis`` (:func:`fame.importer.upright.turned`)
    has, as its candidate ``CANDIDATES[k]``, the direction that was the
    upright shape's candidate ``CANDIDATES[perm[k]]``; the turned shape's
    true up ``axis`` maps to ``z``.
    """
    up = {c: UP_ROTATIONS[c][2] for c in CANDIDATES}  # R_c @ up[c] = +Z
    rot = UP_ROTATIONS[axis]
    return [next(k for k, c2 in enumerate(CANDIDATES) if np.allclose(up[c2], rot @ up[c]))
            for c in CANDIDATES]


def turned_cases(features):
    """The six cases of each shape turned to each up, from the upright shape's features.

    Every feature is invariant under the quarter turns that relate a turned
    shape's candidates to the upright shape's (see :mod:`fame.importer.upright`;
    ``tests/test_upright.py`` checks that turning the meshes gives the same
    rows), so the turned cases are the upright rows in another order.

    Parameters
    ----------
    features : numpy.ndarray
        ``(shapes, 6, k)``: each upright shape's candidate features.

    Returns
    -------
    features : numpy.ndarray
        ``(6 * shapes, 6, k)``.
    truth : numpy.ndarray
        Index of the true up (the turn) in :data:`CANDIDATES`, per case.
    """
    cases, truth = [], []
    for shape in features:
        for k, axis in enumerate(CANDIDATES):
            cases.append(shape[turn_permutation(axis)])
            truth.append(k)
    return np.stack(cases), np.array(truth)


def library_features(seed: int = FIT_SEED, count: int = FIT_COUNT, kinds=None, log=None):
    """Candidate features of upright library shapes.

    Parameters
    ----------
    seed : int
        Library seed.
    count : int
        Shapes per kind (indices ``0 .. count - 1``).
    kinds : list of str, optional
        Library kinds (default all of :data:`fame.library.KINDS`).
    log : callable, optional
        Called with one progress line per kind.

    Returns
    -------
    features : numpy.ndarray
        ``(shapes, 6, len(FEATURES))``, candidates in :data:`CANDIDATES` order
        (the true up is ``z``, row 0).
    ids : list of str
        Shape ids.
    """
    from ..library import KINDS, generate

    features, ids = [], []
    for kind in kinds or KINDS:
        for index in range(count):
            shape = generate(kind, seed, index)
            features.append(feature_matrix(shape_meshes(shape), shape.id))
            ids.append(shape.id)
        if log:
            log(f"upright: features of {count} {kind} shapes (seed {seed})")
    return np.stack(features), ids


def to_z_up(meshes, rotation) -> list:
    """Meshes rotated by ``rotation`` (a source turned to +Z up)."""
    import trimesh

    return [trimesh.Trimesh(np.asarray(m.vertices) @ rotation.T, np.asarray(m.faces),
                            process=False) for m in meshes]


def model_features(folder):
    """A real model's upright candidate features: of its part meshes as stored, and
    turned to +Z up by its manifest's up axis (the truth).

    Returns
    -------
    stored : numpy.ndarray
        ``(6, k)`` features of the candidates of the meshes as stored.
    truth : int
        Index of the manifest's up axis in :data:`CANDIDATES`.
    upright : numpy.ndarray
        ``(6, k)`` features of the meshes turned to +Z up (the true up is row 0).
    """
    meshes, axis, upright = stored_and_upright(folder)
    return (feature_matrix(meshes, folder), CANDIDATES.index(axis),
            feature_matrix(upright, folder))


def stored_and_upright(folder):
    """A real model's part meshes as stored, its manifest's up axis, and the meshes turned
    to +Z up by it."""
    from . import parse_up_axis, prepare_part, read_source

    parts, _, manifest = read_source(folder)
    meshes = [prepare_part(p) for p in parts]
    axis = parse_up_axis(manifest.get("up_axis", "z"))
    return meshes, axis, meshes if axis == "z" else to_z_up(meshes, UP_ROTATIONS[axis])


def standardisation(features):
    """Mean and scale (standard deviation, 1 where it is 0) over all candidate rows."""
    rows = features.reshape(-1, features.shape[-1])
    mean, scale = rows.mean(axis=0), rows.std(axis=0)
    return mean, np.where(scale > 1e-12, scale, 1.0)


def fit_softmax(z, truth, l2: float = L2, iterations: int = ITERATIONS):
    """Newton fit of a conditional logit over candidates.

    Parameters
    ----------
    z : numpy.ndarray
        ``(cases, candidates, k)`` standardised features.
    truth : numpy.ndarray
        Index of the true candidate per case.
    l2 : float
        Penalty per case on ``|w|^2 / 2``.
    iterations : int
        Most Newton steps.

    Returns
    -------
    numpy.ndarray
        The weights ``w`` (k,).
    """
    n, _, k = z.shape
    w = np.zeros(k)
    chosen = z[np.arange(n), truth]
    rows = z.reshape(-1, k)
    for _ in range(iterations):
        p = softmax(z @ w)
        mean = np.einsum("nc,nck->nk", p, z)
        grad = (mean - chosen).sum(axis=0) + l2 * n * w
        second = (rows * p.reshape(-1, 1)).T @ rows - mean.T @ mean
        step = np.linalg.solve(second + l2 * n * np.eye(k), grad)
        w = w - step
        if np.abs(step).max() < 1e-10:
            break
    return w


def fit_model(features, l2: float = L2) -> dict:
    """Fit the detector's model on upright shapes' candidate features.

    Parameters
    ----------
    features : numpy.ndarray
        ``(shapes, 6, k)``, candidates in :data:`CANDIDATES` order; the true
        up is ``z`` (row 0) for every shape.
    l2 : float
        Penalty per case.

    Returns
    -------
    dict
        ``low`` and ``high`` (the training range of each feature), ``mean``,
        ``scale``, ``term_mean``, ``term_scale`` and ``weights``, as
        :func:`fame.importer.upright.model_inputs` reads them.

    Notes
    -----
    The six turned cases of a shape (:func:`turned_cases`) are its upright
    rows in six orders; the softmax loss does not depend on the order, so the
    six cases add six times the upright case's loss, and with the penalty per
    case the minimiser is the same: the fit runs on the upright cases alone.
    """
    low, high = features.min(axis=(0, 1)), features.max(axis=(0, 1))
    mean, scale = standardisation(features)
    terms = expand((features - mean) / scale)
    term_mean, term_scale = standardisation(terms)
    w = fit_softmax((terms - term_mean) / term_scale, np.zeros(len(features), dtype=int), l2)
    return {"low": low, "high": high, "mean": mean, "scale": scale, "term_mean": term_mean,
            "term_scale": term_scale, "weights": w}


def accuracy(features, truth, model: dict) -> tuple:
    """Share of cases whose best candidate is the truth, and the mean log loss."""
    p = softmax(candidate_scores(features, model))
    chosen = p[np.arange(len(truth)), truth]
    return float(np.mean(p.argmax(axis=1) == truth)), float(-np.mean(np.log(chosen + 1e-300)))


def cross_validate(features, l2s=L2_GRID, folds: int = FOLDS) -> dict:
    """Cross-validated accuracy of each penalty (folds of every ``folds``-th shape).

    Returns
    -------
    dict
        Penalty (as text) to ``[accuracy, log loss]`` on the held-out shapes.
    """
    fold = np.arange(len(features)) % folds
    truth = np.zeros(len(features), dtype=int)
    table = {}
    for l2 in l2s:
        hits, losses = [], []
        for f in range(folds):
            model = fit_model(features[fold != f], l2)
            acc, loss = accuracy(features[fold == f], truth[fold == f], model)
            hits.append(acc * np.sum(fold == f))
            losses.append(loss * np.sum(fold == f))
        table[repr(l2)] = [round(sum(hits) / len(features), 4),
                           round(sum(losses) / len(features), 4)]
    return table


def best_penalty(table: dict) -> float:
    """The penalty of the best cross-validated accuracy (then the lowest log loss, then the largest)."""
    return float(min(table, key=lambda k: (-table[k][0], table[k][1], -float(k))))


def fit_weights(seed: int = FIT_SEED, count: int = FIT_COUNT, kinds=None, l2=None,
                log=None, real=None) -> dict:
    """Fit the detector on library shapes (and real ones); see the module docstring.

    Parameters
    ----------
    seed, count, kinds
        Training shapes (see :func:`library_features`).
    l2 : float, optional
        Penalty; default chosen by cross-validation over :data:`L2_GRID`
        (:func:`best_penalty`).
    log : callable, optional
        Progress lines.
    real : dict, optional
        Real training shapes: ``features`` (``(n, 6, k)`` upright features, the
        third of :func:`model_features`) and ``models`` (their names, recorded).

    Returns
    -------
    dict
        What :func:`write_weights` stores: the model (see :func:`fit_model`),
        ``features``, the fit's ``seed``, ``count`` per kind, ``kinds``,
        ``cases`` (six turned cases per shape), ``l2``, ``cross_validation``,
        ``training_accuracy``, ``training_log_loss`` and ``keep_below``.
    """
    from ..library import KINDS

    kinds = list(kinds or KINDS)
    features, _ = library_features(seed, count, kinds, log)
    if real is not None and len(real["models"]):
        features = np.concatenate([features, np.asarray(real["features"])])
    table = cross_validate(features) if l2 is None else {}
    if l2 is None:
        l2 = best_penalty(table)
    model = fit_model(features, l2)
    cases, truth = turned_cases(features)
    acc, loss = accuracy(cases, truth, model)
    return {"features": list(FEATURES), "terms": "features and their pairwise products",
            **{k: np.round(v, 10).tolist() for k, v in model.items()},
            "fit": "conditional (softmax) logistic regression over the six candidates, Newton, "
                   "L2 penalty chosen by cross-validation on the training shapes",
            "seed": seed, "count": count, "kinds": kinds, "shapes": int(len(features)),
            "real_models": sorted(real["models"]) if real is not None else [],
            "cases": int(len(truth)), "l2": l2, "cross_validation": table,
            "training_accuracy": round(acc, 4), "training_log_loss": round(loss, 4),
            "keep_below": KEEP_BELOW, "command": "fame eval upright --fit"}


def write_weights(data: dict, path=None):
    """Write fitted weights (default :data:`fame.importer.upright.WEIGHTS_FILE`)."""
    from ..atomic import write_json

    path = path if path is not None else WEIGHTS_FILE
    write_json(path, data)
    return path



#: Surface samples of each of the two draws that :func:`standing_equivalents` compares.
SAME_SAMPLES = 6000

#: A candidate stands a shape as its true up does when the two turned shapes are no
#: farther apart than this many times two draws of the same surface are.
SAME_RATIO = 1.5

#: Largest difference of the boxes' sides (a share of the diagonal) of two standings that can
#: be the same.
SAME_BOX = 0.03


def _horizontal_maps() -> list:
    """The eight turns and mirrors of the ground plane that keep the up axis (3x3 each)."""
    turns = [np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
             for a in np.arange(4) * np.pi / 2]
    mirror = np.diag([-1.0, 1.0, 1.0])
    return [np.round(t) for t in turns] + [np.round(t) @ mirror for t in turns]


def _chamfer(a, b) -> float:
    """Mean of the two mean nearest-neighbour distances between point sets ``a`` and ``b``."""
    from scipy.spatial import cKDTree

    return 0.5 * (cKDTree(b).query(a)[0].mean() + cKDTree(a).query(b)[0].mean())


def standing_equivalents(meshes, seed: int = 0) -> np.ndarray:
    """Which candidate ups stand the upright shape ``meshes`` just as +Z does.

    A shape symmetric between its top and its bottom (a cube bookcase) stands
    the same on either: turned to such a candidate it is the upright shape again,
    up to a turn or a mirror about the vertical. Two independent draws of
    :data:`SAME_SAMPLES` surface points are compared: candidate ``c`` is
    equivalent when the first draw turned to ``c`` (and centred on its box) lies
    within :data:`SAME_RATIO` times the two upright draws' distance of the second,
    under the best of the eight ground-plane maps.

    Returns
    -------
    numpy.ndarray
        ``(6,)`` bool in :data:`CANDIDATES` order; ``z`` is always true.
    """
    import trimesh

    mesh = trimesh.util.concatenate(list(meshes))
    rng = np.random.default_rng(seed)
    draws = []
    for _ in range(2):
        points, _ = trimesh.sample.sample_surface(mesh, SAME_SAMPLES, seed=rng.integers(2**31))
        draws.append(np.asarray(points, float))
    a, b = draws

    def centred(p):
        return p - 0.5 * (p.min(axis=0) + p.max(axis=0))

    def extents(p):  # height, then the two ground extents in order
        e = p.max(axis=0) - p.min(axis=0)
        return np.r_[e[2], np.sort(e[:2])]

    b = centred(b)
    size, diag = extents(b), float(np.linalg.norm(b.max(axis=0) - b.min(axis=0)))
    base = None
    out = np.zeros(len(CANDIDATES), bool)
    for k, c in enumerate(CANDIDATES):
        if c == "z":
            out[k] = True
            continue
        turned = centred(a @ UP_ROTATIONS[c].T)
        if np.abs(extents(turned) - size).max() > SAME_BOX * diag:  # another box: not the same
            continue
        base = _chamfer(centred(a), b) if base is None else base
        out[k] = any(_chamfer(turned @ m.T, b) <= SAME_RATIO * base for m in _horizontal_maps())
    return out
