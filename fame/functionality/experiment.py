"""The partial-matching experiment of the seed's chapter 5, on our own hybrids.

Five two-parent crossover offspring of the default parents
(``data/hybrids.yaml``, chosen by :func:`multifunctional_recipes`, composed by
:func:`compose_recipe`) are searched, each several times: the combinatorial
search, reverse beam with ``w = 1, 2, 3``, forward beam with ``n_parts = 1, 2,
3`` (``w = 2``), the simplified search and the exact search. The result
(:func:`run`) is the JSON behind the analogues of the seed's tables 5.1 to 5.9
(:func:`tables_markdown`) and a summary of its targets;
:func:`render_sheets` draws the best partial shapes. :func:`offspring_benchmark`
runs the fast searches against the combinatorial one on random crossover
offspring (:func:`crossover_offspring`).

The pieces live beside this module: the runs in
:mod:`fame.functionality.matchruns`, the hybrids' recipes in
:mod:`fame.functionality.hybrids`, the tables and sheets in
:mod:`fame.functionality.matchreport` and the offspring benchmark in
:mod:`fame.functionality.offspring_searches`; this module runs the experiment and
re-exports the rest.
"""

from __future__ import annotations

import statistics
from pathlib import Path

from .hybrids import RECIPE_PLACES, load_recipes, make_hybrids, analyse, compose_recipe
from .matching import THETA, match_shape, scores_artefact
from .matchreport import TABLES, split_timings, sheets_from_files, tables_markdown, render_sheets
from .matchruns import RUNS, same_scores, same_shape_scores, EXACT_CHECKS
from .offspring_searches import (PROGRESS_EVERY, OFFSPRING_RUNS, crossover_candidates, crossover_offspring,
                        offspring_benchmark, offspring_summary, parents_served,
                        multifunctional_recipes)

__all__ = ["run_shape", "summary", "run", "write", "RUNS", "same_scores", "same_shape_scores",
           "EXACT_CHECKS", "RECIPE_PLACES", "load_recipes", "make_hybrids", "analyse",
           "compose_recipe", "TABLES", "split_timings", "sheets_from_files", "tables_markdown",
           "render_sheets", "PROGRESS_EVERY", "OFFSPRING_RUNS", "crossover_candidates",
           "crossover_offspring", "offspring_benchmark", "offspring_summary", "parents_served",
           "multifunctional_recipes"]


def run_shape(shape, models, params, repeats: int = 3, runs=None, artefacts=None) -> dict:
    """Every run of :data:`RUNS` on one hybrid; seconds are medians of ``repeats`` runs.

    Parameters
    ----------
    artefacts : dict, optional
        Filled with the score artefact (``schemas/scores.schema.json``) of every run.
    """
    props, graph = analyse(shape, params)
    wanted = {c for cats in shape.lineage["parent_categories"].values() for c in cats}
    entry = {"id": shape.id, "parts": len(shape.parts), "parents": list(shape.lineage["parents"]),
             "parent_categories": [c for c in models if c in wanted],
             "recipe": shape.meta.get("recipe"), "methods": {}}
    for name in runs or RUNS:
        method, width, start = RUNS[name]
        times = []
        for _ in range(max(1, repeats)):
            result, ps = match_shape(shape, props, graph, models, method, width, start)
            times.append(result.seconds)
        result.seconds = statistics.median(times)
        entry["methods"][name] = {**result.to_json(), "params": result.params,
                                  "searched": result.searched}
        if artefacts is not None:
            artefacts[name] = scores_artefact(ps, result)
    entry["units"] = len(ps.units)
    entry["connected"], entry["stable"] = ps.valid(ps.full)
    entry["full"] = {c: round(w["score"], 5) for c, w in ps.whole.items()}
    return entry


def summary(shapes) -> dict:
    """The comparison's targets, measured on the experiment's shapes."""
    def meth(s, name):
        return s["methods"][name]

    def median(name, key="seconds"):
        return round(statistics.median(meth(s, name)[key] for s in shapes), 4)

    out = {"shapes": len(shapes), "median_units": statistics.median(s["units"] for s in shapes)}
    out["seconds"] = {name: median(name) for name in RUNS}
    out["seconds_max"] = {name: round(max(meth(s, name)["seconds"] for s in shapes), 4)
                          for name in RUNS}
    out["reverse_w2_within_0.02_of_combinatorial_s_p"] = sum(
        meth(s, "reverse-beam-w2")["s_p"] >= meth(s, "combinatorial")["s_p"] - 0.02 for s in shapes)
    out["reverse_w2_s_m_at_least_2"] = sum(meth(s, "reverse-beam-w2")["s_m"] >= 2 for s in shapes)
    both, lower = 0, 0
    for s in shapes:
        best = meth(s, "combinatorial")["best"]
        cats = s["parent_categories"]
        both += all(best[c]["score"] >= THETA for c in cats)
        lower += all(s["full"][c] < best[c]["score"] for c in cats)
    out["combinatorial_parent_categories_at_least_theta"] = both
    out["full_lower_than_partial"] = lower
    out["s_m_mean"] = {name: round(statistics.mean(meth(s, name)["s_m"] for s in shapes), 3)
                       for name in RUNS}
    out["evaluations_mean"] = {name: round(statistics.mean(meth(s, name)["evaluations"]
                                                           for s in shapes), 1) for name in RUNS}
    out["reverse_w2_over_combinatorial_evaluations"] = [
        round(meth(s, "reverse-beam-w2")["evaluations"] / meth(s, "combinatorial")["evaluations"], 3)
        for s in shapes]
    rev = sum(meth(s, "reverse-beam-w2")["evaluations"] for s in shapes)
    out["reverse_w2_over_combinatorial_evaluations_total"] = round(
        rev / sum(meth(s, "combinatorial")["evaluations"] for s in shapes), 3)
    for name, same in EXACT_CHECKS.items():
        if not all(name in s["methods"] for s in shapes):
            continue
        key = name.replace("-", "_")
        out[f"{key}_equals_combinatorial"] = sum(
            same(meth(s, name), meth(s, "combinatorial")) for s in shapes)
        out[f"{key}_over_reverse_w2_evaluations"] = [
            round(meth(s, name)["evaluations"] / meth(s, "reverse-beam-w2")["evaluations"], 3)
            for s in shapes]
        out[f"{key}_over_reverse_w2_evaluations_total"] = round(
            sum(meth(s, name)["evaluations"] for s in shapes) / rev, 3)
    return out


def run(hybrids, models, params, repeats: int = 3, log=None, artefacts=None) -> dict:
    """The whole experiment: per shape every run, and the summary.

    Parameters
    ----------
    artefacts : dict, optional
        Filled with ``{shape id: {run: score artefact}}``.
    """
    shapes = []
    for shape in hybrids:
        per_run = {} if artefacts is not None else None
        shapes.append(run_shape(shape, models, params, repeats, artefacts=per_run))
        if artefacts is not None:
            artefacts[shape.id] = per_run
        if log:
            m = shapes[-1]["methods"]
            log(f"{shape.id}: " + ", ".join(f"{k} s_p {v['s_p']:.3f} s_m {v['s_m']} "
                                            f"{v['seconds']:.2f}s" for k, v in m.items()))
    return {"format": "fame-matching-experiment/1", "theta": THETA, "repeats": repeats,
            "shapes": shapes, "summary": summary(shapes)}


def write(hybrids, models, params, repeats, output, log=None) -> dict:
    """Run the experiment and write its artefacts.

    Parameters
    ----------
    output : object
        With paths ``report`` (the JSON, without timings), ``timings`` (the
        seconds of every run, see :func:`split_timings`), ``tables`` (the
        Markdown, with the seconds) and folders
        ``hybrids`` (the hybrids, ``ID.json`` + ``ID.ply``) and ``scores``
        (``ID/RUN.json`` score artefacts).
    """
    from ..atomic import atomic_path, write_json
    from ..schemas import validate
    from ..geometry.shape import save_shape

    hybrids_dir, scores_dir = Path(output.hybrids), Path(output.scores)
    for shape in hybrids:
        save_shape(shape, hybrids_dir / f"{shape.id}.json")
    artefacts = {}
    result = run(hybrids, models, params, repeats, log, artefacts)
    for shape_id, per_run in artefacts.items():
        for name, data in per_run.items():
            validate(data, "scores")
            write_json(scores_dir / shape_id / f"{name}.json", data)
    with atomic_path(output.tables) as tmp:
        Path(tmp).write_text(tables_markdown(result, "sheets"))
    report, timings = split_timings(result)
    write_json(output.report, report)
    write_json(output.timings, timings)
    return result
