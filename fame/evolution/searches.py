"""``fame bench evolved-searches``: every search on the offspring evolution really made.

The analogue of the seed's table 5.9 over all valid offspring of some
generations of a results folder (by default generations 1 and 2 of the
default run), not a chosen few. Every search scores the same categories, each
offspring's relevant ones (its parents' categories), so that evaluations and
seconds compare like for like. Offspring with more units than the
combinatorial search accepts are counted and left out. Two worker processes
(one per core) share the offspring.
"""

from __future__ import annotations

import statistics
from pathlib import Path

from ..errors import FameError


def _offspring(results, generations):
    """``(shape, props, graph)`` of every valid offspring of some generations."""
    from ..geometry.contacts import relation_graph
    from ..functionality.properties import ShapeProperties
    from ..geometry.preprocess import read_contacts
    from ..geometry.sampling import load_points
    from ..schemas import read_json
    from ..geometry.shape import load_shape
    from .selections import valid_ids

    for gen in generations:
        gen_dir = Path(results) / f"gen{gen}"
        summary = gen_dir / "candidates.json"
        if not summary.is_file():
            raise FameError(f"generation {gen} has not been made (run snakemake)", summary)
        for sid in valid_ids(read_json(summary)):
            base = gen_dir / "offspring" / sid
            shape = load_shape(f"{base}.json")
            props = ShapeProperties.from_cloud(load_points(f"{base}.points.ply"))
            yield shape, props, relation_graph(read_contacts(f"{base}.contacts.json"))


def _search_one(args) -> dict:
    """Every run of the experiment on one offspring (a worker's task)."""
    from ..functionality.experiment import RUNS
    from ..functionality.matching import match_shape, searched_categories, shape_units
    from ..functionality.scoring import load_models

    shape, props, graph, models_dir = args
    models = _MODELS.setdefault(str(models_dir), load_models(models_dir))
    cats = searched_categories(shape, models)
    row = {"id": shape.id, "units": len(shape_units(shape)), "categories": cats, "methods": {}}
    for name, (method, width, start) in RUNS.items():
        result, _ = match_shape(shape, props, graph, models, method, width, start, cats)
        row["methods"][name] = {"s_p": round(result.s_p, 5), "s_m": result.s_m,
                                "evaluations": result.evaluations,
                                "seconds": round(result.seconds, 4)}
    return row


#: Models loaded once per worker process.
_MODELS = {}


def evolved_searches(results="results", generations=(1, 2), models_dir=None, workers: int = 2,
                     log=None) -> dict:
    """Run every search of the experiment on every valid offspring (see the module doc).

    ``workers`` processes (one per core, numerical libraries single-threaded)
    share the offspring; each offspring's searches run one after the other in
    one process, so their seconds compare.
    """
    from ..functionality.experiment import RUNS
    from ..functionality.matching import COMBINATORIAL_MAX_UNITS, shape_units
    from ..parallel import job_pool

    models_dir = models_dir or Path(results) / "models"
    tasks, skipped = [], []
    for shape, props, graph in _offspring(results, generations):
        units = len(shape_units(shape))
        if units > COMBINATORIAL_MAX_UNITS:
            skipped.append({"id": shape.id, "units": units})
        else:
            tasks.append((shape, props, graph, models_dir))
    rows = []
    with job_pool(workers) as pool:
        for row in pool.map(_search_one, tasks):
            rows.append(row)
            if log:
                log(f"searched {len(rows)}/{len(tasks)}: {row['id']} ({row['units']} units, "
                    f"{', '.join(row['categories'])})")
    return {"format": "fame-evolved-searches/1", "generations": list(generations),
            "offspring": len(rows), "skipped": skipped, "workers": workers,
            "summary": summarise(rows, RUNS), "rows": rows}


def summarise(rows, runs) -> dict:
    """Table 5.9's columns per search and the targets against the combinatorial search."""
    if not rows:
        return {}

    def m(row, name, key):
        return row["methods"][name][key]

    n = len(rows)
    table = {name: {"s_p_mean": round(statistics.mean(m(r, name, "s_p") for r in rows), 3),
                    "s_m_mean": round(statistics.mean(m(r, name, "s_m") for r in rows), 3),
                    "evaluations_mean": round(statistics.mean(m(r, name, "evaluations")
                                                              for r in rows), 1),
                    "seconds_median": round(statistics.median(m(r, name, "seconds")
                                                              for r in rows), 4),
                    "seconds_max": round(max(m(r, name, "seconds") for r in rows), 4)}
             for name in runs}
    comb = sum(m(r, "combinatorial", "evaluations") for r in rows)
    return {
        "table": table,
        "reverse_w2_same_s_m": round(sum(m(r, "reverse-beam-w2", "s_m")
                                         == m(r, "combinatorial", "s_m") for r in rows) / n, 3),
        "reverse_w2_s_p_within_0.02": round(sum(
            m(r, "reverse-beam-w2", "s_p") >= m(r, "combinatorial", "s_p") - 0.02
            for r in rows) / n, 3),
        "reverse_w2_over_combinatorial_evaluations_total": round(
            sum(m(r, "reverse-beam-w2", "evaluations") for r in rows) / max(comb, 1), 3),
        "exact_equals_combinatorial": round(sum(
            m(r, "exact", "s_p") == m(r, "combinatorial", "s_p")
            and m(r, "exact", "s_m") == m(r, "combinatorial", "s_m") for r in rows) / n, 3),
        "median_units": statistics.median(r["units"] for r in rows),
    }
