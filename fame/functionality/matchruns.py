"""The searches of the partial-matching experiment (:mod:`fame.functionality.experiment`).

The runs, each a search method with its width and start parts (:data:`RUNS`),
and what each exact run must equal of the combinatorial search's result
(:data:`EXACT_CHECKS`, :func:`same_scores`, :func:`same_shape_scores`); shared
by the experiment, its tables and the offspring benchmark.
"""

from __future__ import annotations

#: The runs of the experiment: name -> (method, width, start parts).
RUNS = {
    "combinatorial": ("combinatorial", 2, 3),
    "reverse-beam-w1": ("reverse-beam", 1, 3),
    "reverse-beam-w2": ("reverse-beam", 2, 3),
    "reverse-beam-w3": ("reverse-beam", 3, 3),
    "forward-beam-n1": ("forward-beam", 2, 1),
    "forward-beam-n2": ("forward-beam", 2, 2),
    "forward-beam-n3": ("forward-beam", 2, 3),
    "simplified": ("simplified", 2, 3),
    "exact": ("exact", 2, 3),
    "exact-categories": ("exact-categories", 2, 3),
}


def same_scores(run, reference) -> bool:
    """Whether a run's score of every category it searched equals the reference run's."""
    return all(run["best"][c]["score"] == reference["best"][c]["score"]
               for c in run["searched"])


def same_shape_scores(run, reference) -> bool:
    """Whether a run's s_p and s_m equal the reference run's."""
    return run["s_p"] == reference["s_p"] and run["s_m"] == reference["s_m"]


#: The exact runs and what each must equal of the combinatorial search's result.
EXACT_CHECKS = {"exact": same_shape_scores, "exact-categories": same_scores}
