"""Naming a shape's category: the models' normalised scores and a vote of its nearest
training shapes by light field descriptor.

The category models judge hybrids; to name the category of a whole shape that
comes without one (an import), their normalised scores are joined by a second,
independent opinion: the categories of the shape's ``k`` nearest training
shapes under the light field descriptor (:mod:`fame.views.lfd`), which compares how
shapes look from all sides. The shape is named

    argmax_c  score_c + beta * share_c

with ``share_c`` the share of category ``c`` among the ``k`` neighbours.
``beta = 0`` is the models alone. ``(k, beta)`` is chosen by grouped
cross-validation inside the training folds (:func:`choose_route`, used by
``fame eval real``): :data:`ROUTE` is the workflow's.
"""

from __future__ import annotations

import numpy as np

#: Nearest training shapes kept per shape (the largest ``k`` of :data:`ROUTE_GRID`).
NEIGHBOURS = 9

#: The ``(k, beta)`` pairs the cross-validation chooses among; ``(0, 0.0)`` is the models
#: alone.
ROUTE_GRID = ((0, 0.0),) + tuple((k, b) for k in (3, 5, 9) for b in (0.1, 0.2, 0.3, 0.5, 1.0))

#: The route the workflow uses: :func:`choose_route` on the cross-validated rows of every
#: real model (``final_route`` of ``fame eval real --folds 5 --json``; each fold's own choice,
#: made on its training models alone, gives that report's figures).
ROUTE = (9, 0.5)


def neighbours(descriptor, bank, n: int = NEIGHBOURS) -> list:
    """The categories of the ``n`` training shapes nearest to ``descriptor``, nearest first.

    Parameters
    ----------
    descriptor : numpy.ndarray
        The shape's light field descriptor (:func:`fame.views.lfd.descriptor`).
    bank : tuple
        ``(descriptors, categories)`` of the training shapes: a stacked
        ``(m, L, 10, F)`` array (or a list) and ``m`` category names.
    """
    from ..views.lfd import distances_from

    descriptors, categories = bank
    if not len(categories):
        return []
    d = distances_from(descriptor, descriptors)
    order = np.lexsort((np.arange(len(d)), d))[:n]  # ties to the earlier training shape
    return [categories[i] for i in order]


def route_scores(scores, near, k: int, beta: float) -> dict:
    """``{category: normalised score + beta * share among the k nearest}``.

    ``scores`` maps each category to its normalised score (or to a ``(raw,
    normalised)`` pair, as :func:`fame.functionality.evaluation.all_scores` gives).
    """
    out = {c: float(v[1] if isinstance(v, (tuple, list)) else v) for c, v in scores.items()}
    if k and beta:
        for c in near[:k]:
            if c in out:
                out[c] += beta / k
    return out


def named(scores, near, k: int, beta: float) -> str:
    """The category the route names (ties to the first in alphabetical order)."""
    joint = route_scores(scores, near, k, beta)
    return max(sorted(joint), key=lambda c: joint[c])


def source_mean(rows, right) -> float:
    """Mean over the rows' ``source`` of the share of rows for which ``right(row)`` holds,
    each source weighing the same (0 without rows)."""
    by = {}
    for r in rows:
        by.setdefault(r["source"], []).append(bool(right(r)))
    return float(np.mean([np.mean(v) for v in by.values()])) if by else 0.0


def objective(rows, k: int, beta: float) -> float:
    """Mean over sources of the share of ``rows`` named right under ``(k, beta)``.

    Each row has ``source``, ``category``, ``scores`` and ``neighbours``.
    """
    return source_mean(rows, lambda r: named(r["scores"], r["neighbours"], k, beta)
                       == r["category"])


def choose_route(rows, grid=ROUTE_GRID) -> tuple:
    """The ``(k, beta)`` of ``grid`` with the highest :func:`objective` on ``rows`` (rows
    scored by models and banks that did not see them); on a tie the first of ``grid``.

    Returns
    -------
    best : tuple
    scores : dict
        ``"k,beta"`` -> objective.
    """
    scores = {f"{k},{b}": round(objective(rows, k, b), 4) for k, b in grid}
    best = max(grid, key=lambda kb: (scores[f"{kb[0]},{kb[1]}"], -grid.index(kb)))
    return best, scores


def bank_rows(library_dirs, lfd_dirs) -> list:
    """The library's shapes that have a category, with their saved descriptors.

    Parameters
    ----------
    library_dirs, lfd_dirs : list of path
        ``results/library/KIND`` and the matching ``results/lfd/library/KIND``
        (``ID.npy`` per shape; a shape without one is described here).

    Returns
    -------
    list of tuple
        ``(descriptor, category, id)``, in folder and file order.
    """
    from pathlib import Path

    from ..views.lfd import descriptor, load_descriptor
    from ..geometry.shape import load_shape

    out = []
    for shapes, lfds in zip(library_dirs, lfd_dirs):
        for path in sorted(Path(shapes).glob("*.json")):
            shape = load_shape(path)
            if not shape.categories:
                continue
            saved = Path(lfds) / f"{path.stem}.npy"
            out.append((load_descriptor(saved) if saved.is_file() else descriptor(shape),
                        shape.categories[0], shape.id))
    return out


def save_bank(path, rows) -> None:
    """Write a descriptor bank atomically: a numpy ``.npz`` archive of ``descriptors``,
    ``categories`` and ``ids`` (named ``recognition.bank`` beside the models, so that a
    folder's ``*.npz`` stay its models)."""
    from ..atomic import atomic_path

    with atomic_path(path) as tmp, open(tmp, "wb") as f:
        np.savez_compressed(f, descriptors=np.stack([r[0] for r in rows]),
                            categories=np.array([r[1] for r in rows]),
                            ids=np.array([r[2] for r in rows]))


def load_bank(path) -> tuple:
    """``(descriptors, categories)`` of a bank written by :func:`save_bank`.

    Raises
    ------
    FameError
        If the file is missing or is not such a bank.
    """
    from ..errors import FameError

    try:
        with np.load(path, allow_pickle=False) as data:
            descriptors, categories = data["descriptors"], [str(c) for c in data["categories"]]
    except (OSError, KeyError, ValueError) as exc:
        raise FameError(f"not a recognition bank ({exc})", path) from None
    if descriptors.ndim != 4 or len(descriptors) != len(categories):
        raise FameError(f"not a recognition bank: descriptors of shape {descriptors.shape} "
                        f"for {len(categories)} categories", path)
    return descriptors, categories
