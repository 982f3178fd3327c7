"""Grouped cross-validation of the category models on real furniture (``fame eval real``).

The real data sets beside the project (:data:`fame.datasets.REAL_SETS`) are
imported through the normal importer (:func:`import_real`): categories mapped
with ``data/category_map.yaml``, the manifests' up axes, the COSEG chairs'
part labels from their ``truth.json``. A model whose category word is not
mapped (``misc``), or that fails to import, is skipped and counted.

The real models are dealt into folds by group (:func:`fame.datasets.product_of`:
an IKEA product across both IKEA sets, a COSEG chair alone;
:func:`fame.datasets.grouped_folds`). For each fold the category models are
learned from the library's training shapes (``results/library``, seed 0) and
the real models of the other folds (:func:`real_examples`: their simulated
scenes on their parts, as for library shapes; an IKEA model's labels are
predicted by the library-only model of its category, a COSEG chair's are its
truth), at most :data:`REAL_PER_CATEGORY` real shapes of a category (drawn with
the seed); then every real model of the fold is scored (:func:`score_real`).
Nothing about a model of the fold is seen before it is scored. Given several
caps, each fold chooses among them by a grouped cross-validation on its own
training models (:func:`choose_cap`), never on its scored ones.

The pieces live beside this module: the real and library examples and their
import in :mod:`fame.functionality.realexamples`, the drawing, learning and
scoring inside a fold in :mod:`fame.functionality.realscore`; this module
holds the fold loops, their summary and report, and re-exports the rest.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from ..errors import FameError
from .realexamples import (Scored, RealModel, LIBRARY_ROWS_SEED, LIBRARY_ROWS, LibraryShape,
                           library_shapes, import_real, labelled, real_examples, library_examples,
                           library_bank, bank_of)
from .realscore import upright_fold, capped, train_models, score_real, objective

__all__ = ["REAL_PER_CATEGORY", "INNER_FOLDS", "choose_cap", "summary", "cross_validate",
           "grouped_cv", "plot_confusion", "confusion_of", "report", "Scored", "RealModel",
           "LIBRARY_ROWS_SEED", "LIBRARY_ROWS", "LibraryShape", "library_shapes", "import_real",
           "labelled", "real_examples", "library_examples", "library_bank", "bank_of",
           "upright_fold", "capped", "train_models", "score_real", "objective"]

#: Most real training shapes per category in a fold. Chosen among 30 (as many as the
#: library's shapes of a kind) and 100 by the inner grouped cross-validation of
#: :func:`choose_cap` (``fame eval real --per-category 30,100``): every one of the five
#: outer folds chose 100.
REAL_PER_CATEGORY = 100

#: Folds of the inner cross-validation that chooses among caps (:func:`choose_cap`).
INNER_FOLDS = 3



def choose_cap(library, library_models, models, choices, folds=INNER_FOLDS, seed=0,
               workers=2, cache=None, log=None, bank=None, extra=()) -> tuple:
    """The cap on real training shapes per category, chosen by grouped cross-validation
    on ``models`` alone (an outer fold's training models: its test models are not seen).

    ``bank``, the library's descriptor bank (:func:`library_bank`), adds each inner
    row's nearest training shapes (the library's and the inner fold's), for the choice
    of the recognition route (:func:`fame.functionality.recognition.choose_route`).
    ``extra`` (:class:`LibraryShape`, with a bank) are dealt into the inner folds by
    position and scored by each inner fold's models too, as rows for the learned route;
    the objective counts the real models' rows alone.

    Returns
    -------
    best : int
        The choice of ``choices`` with the highest :func:`objective` (the smaller on a tie).
    scores : dict
        Choice -> objective.
    rows : list of dict
        The inner rows (:func:`score_real`, with ``inner_fold``) of ``best``, the
        ``extra`` rows last.
    """
    from ..datasets import grouped_folds
    from .evaluation import accepted_categories

    accept = accepted_categories()
    categories = sorted(library_models)
    fold_of = grouped_folds([m.group for m in models], folds, seed)
    trained, scores, inner = {}, {}, {}
    for cap in choices:
        rows, more = [], []
        for k in range(folds):
            train = capped([m for m, f in zip(models, fold_of) if f != k], cap, seed)
            key = tuple((m.source, m.name) for m in train)
            if key not in trained:  # a cap above every category's count draws the same set
                trained[key] = train_models(
                    library + real_examples(train, library_models, cache), categories, workers)
            fold_bank = bank_of(bank, train) if bank is not None else None
            rows += [{**score_real(trained[key], m, accept, fold_bank), "inner_fold": k}
                     for m, f in zip(models, fold_of) if f == k]
            if bank is not None:
                more += [{**score_real(trained[key], m, accept, fold_bank), "inner_fold": k}
                         for i, m in enumerate(extra) if i % folds == k]
        scores[cap], inner[cap] = round(objective(rows), 4), rows + more
        if log:
            log(f"  inner cross-validation, at most {cap} real shapes per category: "
                f"{scores[cap]}")
    best = max(choices, key=lambda c: (scores[c], -c))
    return best, scores, inner[best]


def summary(rows) -> dict:
    """Strict and accepted top-1, margin median and part-label accuracy of ``rows``."""
    if not rows:
        return {"models": 0}
    parts = [x for r in rows for x in r.get("part_labels", [])]
    out = {"models": len(rows),
           "top1_strict": round(float(np.mean([r["strict"] for r in rows])), 4),
           "top1_accepted": round(float(np.mean([r["accepted"] for r in rows])), 4),
           "margin_median": round(float(np.median([r["margin"] for r in rows])), 4)}
    for route in ("named", "stacked"):
        if all(route in r for r in rows):
            for key in (f"{route}_strict", f"{route}_accepted"):
                out[key] = round(float(np.mean([r[key] for r in rows])), 4)
    if all("as_stored" in r for r in rows):
        for key in ("as_stored", "turned", "as_stored_same", "turned_same"):
            out[f"upright_{key}"] = round(float(np.mean([r[key] for r in rows])), 4)
    if parts:
        out["part_label_accuracy"] = round(float(np.mean(parts)), 4)
        out["part_labels"] = len(parts)
    return out


def cross_validate(results="results", folds=5, seed=0, sets=None, root=None,
                   per_category=REAL_PER_CATEGORY, upright=True, workers=2, log=None,
                   relabel=0, route=True) -> dict:
    """Grouped ``folds``-fold cross-validation of the category models on the real sets.

    Parameters
    ----------
    results : path
        A finished run's results: the library's training shapes, points and
        scenes, and ``models/``, the library-only models that label the IKEA
        training shapes and give the untrained baseline.
    folds, seed : int
        Number of folds; seed of the folds' order and of the capped draws.
    sets : list of str, optional
        Real data sets (default all of :data:`fame.datasets.REAL_SETS` present).
    root : path, optional
        The folder holding the real data sets (default
        :func:`fame.datasets.realdata_dir`).
    per_category : int or list of int
        Most real training shapes per category in a fold (0: the library alone). A
        list is a choice made in each fold by an inner grouped cross-validation on
        the fold's training models (:func:`choose_cap`).
    upright : bool
        Also fit the upright detector in each fold (on the library's training
        shapes and the fold's real training shapes) and measure it on the fold's
        models as stored and turned (:func:`upright_fold`).
    relabel : int
        Rounds of re-labelling the real training shapes with the fold's models
        (:func:`grouped_cv`).
    route : bool
        Also measure the recognition route, its ``(k, beta)`` chosen inside each fold
        (:func:`grouped_cv`; it runs the inner cross-validation even for one cap).

    Returns
    -------
    dict
        See :func:`report`.
    """
    from .scoring import load_models

    library_models = load_models(Path(results) / "models")
    bank = library_bank(results, log) if route else None
    return grouped_cv(library_examples(results, log), library_models, folds, seed, sets, root,
                      per_category, upright, workers, log, relabel, bank)


def grouped_cv(library, library_models, folds=5, seed=0, sets=None, root=None,
               per_category=REAL_PER_CATEGORY, upright=True, workers=2, log=None,
               relabel=0, bank=None) -> dict:
    """:func:`cross_validate` from the library's training ``examples`` and its models.

    ``relabel`` rounds re-predict the labels of the fold's real training shapes without
    truth with the models the fold has just learned, and learn again (0: the labels of
    the library-only models). ``bank``, the library's descriptor bank
    (:func:`library_bank`), also measures the recognition route
    (:mod:`fame.functionality.recognition`): each fold chooses its ``(k, beta)`` on the
    inner cross-validation's rows of its training models and names its scored models
    with it (``named``, ``named_strict``, ``named_accepted``).
    """
    from ..datasets import REAL_SETS, grouped_folds, real_set_models
    from ..importer.upright_fit import library_features
    from .evaluation import accepted_categories
    from .recognition import choose_route, named
    from .stacking import choose, name

    sets = [s for s in (sets or REAL_SETS) if real_set_models(s, root)]
    if not sets:
        raise FameError("no real data sets found (real data absent?)", root)
    categories = sorted(library_models)
    accept = accepted_categories()
    with tempfile.TemporaryDirectory() as work:
        models, skipped = import_real(sets, work, root, log)
        models = [m for m in models if m.category in library_models]
        fold_of = grouped_folds([m.group for m in models], folds, seed)
        baseline = [score_real(library_models, m, accept) for m in models]
        up_library = library_features(log=log)[0] if upright else None
        choices = [per_category] if isinstance(per_category, int) else list(per_category)
        rows, plan, cache, extra_rows = [], [], {}, []
        extra = library_shapes(categories) if bank is not None else []
        for k in range(folds):
            outer = [m for m, f in zip(models, fold_of) if f != k]
            chosen = {}
            cap = choices[0]
            if len(choices) > 1 or bank is not None:
                if log:
                    log(f"fold {k + 1}/{folds}: inner cross-validation of its training models")
                cap, inner, inner_rows = choose_cap(library, library_models, outer, choices,
                                                    seed=seed, workers=workers, cache=cache,
                                                    log=log, bank=bank, extra=extra)
                if len(choices) > 1:
                    chosen = {"chosen_per_category": cap, "inner_objective": inner}
                if bank is not None:
                    route, tried = choose_route([r for r in inner_rows
                                                 if r["source"] != "library"])
                    stacker, tried_lam = choose(inner_rows, categories, group="inner_fold")
                    chosen.update(chosen_route=list(route), inner_route_objective=tried,
                                  stacker_lambda=stacker["lambda"],
                                  inner_stacker_objective=tried_lam)
                    if log:
                        log(f"  recognition route chosen: k {route[0]}, beta {route[1]}; "
                            f"learned route: lambda {stacker['lambda']}")
            train = capped(outer, cap, seed)
            test = [m for m, f in zip(models, fold_of) if f == k]
            plan.append({"fold": k, **chosen, "train": [f"{m.source}/{m.name}" for m in train],
                         "test": [f"{m.source}/{m.name}" for m in test]})
            trained = train_models(library + real_examples(train, library_models, cache),
                                   categories, workers)
            for _ in range(relabel):
                trained = train_models(library + real_examples(train, trained), categories,
                                       workers)
            found = upright_fold(up_library, [m.upright for m in train], test) if upright \
                else [{}] * len(test)
            fold_bank = bank_of(bank, train) if bank is not None else None
            for m, u in zip(test, found):
                row = {**score_real(trained, m, accept, fold_bank), **u, "fold": k}
                if fold_bank is not None:
                    row["named"] = named(row["scores"], row["neighbours"], *route)
                    row["named_strict"] = row["named"] == m.category
                    row["named_accepted"] = row["named_strict"] or \
                        row["named"] in accept.get(m.category, ())
                    row["stacked"] = name(stacker, row)
                    row["stacked_strict"] = row["stacked"] == m.category
                    row["stacked_accepted"] = row["stacked_strict"] or \
                        row["stacked"] in accept.get(m.category, ())
                rows.append(row)
            if fold_bank is not None:  # the library's rows for the workflow's learned route
                extra_rows += [{**score_real(trained, m, accept, fold_bank), "fold": k}
                               for i, m in enumerate(extra) if i % folds == k]
            if log:
                s = summary(rows[-len(test):]) if test else {}
                log(f"fold {k + 1}/{folds}: {len(train)} real training shapes, {len(test)} "
                    f"scored, top-1 strict {s.get('top1_strict')}, named {s.get('named_strict')}"
                    f", learned route {s.get('stacked_strict')}")
    out = {**report(rows, baseline, skipped, plan, per_category), "relabel": relabel}
    if bank is not None:  # the workflow's route: chosen on every model's cross-validated row
        final, tried = choose_route(rows)
        out.update(final_route=list(final), final_route_objective=tried)
        stacker, tried = choose(rows + extra_rows, categories, group="fold")
        out.update(final_stacker=stacker, final_stacker_objective=tried,
                   stacker_library_rows={"seed": LIBRARY_ROWS_SEED, "per_category": LIBRARY_ROWS,
                                         "rows": len(extra_rows)})
    return out


def plot_confusion(confusion, png, by="the models") -> None:
    """The cross-validated confusion matrix of the real models, as a picture (``by``: who
    names them, for the title)."""
    from .evaluation import plot_confusion as draw

    order = sorted(confusion)
    draw({c: confusion[c] for c in order}, png,
         title=f"real models named by {by} (grouped cross-validation)")


def confusion_of(rows, key="predicted") -> dict:
    """``{true category: {named: count}}`` of ``rows`` named by their ``key``."""
    out = {}
    for r in rows:
        row = out.setdefault(r["category"], {})
        row[r[key]] = row.get(r[key], 0) + 1
    return out


def report(rows, baseline, skipped, plan, per_category) -> dict:
    """The report of :func:`cross_validate`.

    Returns
    -------
    dict
        ``folds`` (each fold's training and scored models, ``SET/NAME``, and its
        choices), ``per_category``, ``skipped``, :func:`summary` of all
        cross-validated rows (``all``: top-1 strict and accepted, margin median,
        the routes' ``named_strict``, ``named_accepted``, ``stacked_strict`` and
        ``stacked_accepted``, part labels, upright
        as stored and turned, by axis and up to symmetry), of the IKEA sets
        together (``ikea``), per source (``by_source``) and per category
        (``by_category``), the same of the library-only models
        (``library_only``), ``confusion`` (true -> predicted counts; with a bank
        also ``learned_confusion``, true -> named by the learned route) and ``rows``
        (each with every category's normalised score and, with a bank, its
        nearest training shapes' categories, its proportions and what each route
        names). :func:`grouped_cv` adds ``relabel`` and, with a bank,
        ``final_route`` and ``final_stacker`` (the learned route of
        :mod:`fame.functionality.stacking`, learned on every cross-validated row),
        with the objectives they were chosen by.
    """
    def split(rs, key):
        return {v: summary([r for r in rs if r[key] == v]) for v in sorted({r[key] for r in rs})}

    ikea = [r for r in rows if r["source"].startswith("ikea")]
    learned = {"learned_confusion": confusion_of(rows, "stacked")} \
        if rows and all("stacked" in r for r in rows) else {}
    return {"format": "fame-eval-real/1", "folds": plan, "per_category": per_category,
            "skipped": skipped, "all": summary(rows), "ikea": summary(ikea),
            "by_source": split(rows, "source"), "by_category": split(rows, "category"),
            "library_only": {"all": summary(baseline),
                             "ikea": summary([r for r in baseline
                                              if r["source"].startswith("ikea")]),
                             "by_source": split(baseline, "source")},
            "confusion": confusion_of(rows), **learned, "rows": rows}
