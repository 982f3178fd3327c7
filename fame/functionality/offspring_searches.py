"""The searches on random crossover offspring of the parents.

Every two-parent crossover of the parents as a recipe
(:func:`crossover_candidates`), the valid offspring of a given size
(:func:`crossover_offspring`), the fast searches against the combinatorial
one on them (:data:`OFFSPRING_RUNS`, :func:`offspring_benchmark`,
:func:`offspring_summary`), and the multifunctional offspring that give the
partial-matching experiment its hybrids (:func:`parents_served`,
:func:`multifunctional_recipes`).
"""

from __future__ import annotations

import statistics

from ..errors import FameError
from .hybrids import analyse, compose_recipe
from .matching import THETA, match_shape, shape_units
from .matchruns import EXACT_CHECKS, RUNS


#: Crossover candidates between two progress lines of :func:`crossover_offspring`.
PROGRESS_EVERY = 250
#: Searches compared on random crossover offspring (:func:`offspring_benchmark`).
OFFSPRING_RUNS = ("combinatorial", "reverse-beam-w2", "simplified", "exact", "exact-categories")


def crossover_candidates(parents: dict, params, seed: int = 0):
    """Every two-parent crossover of ``parents``, shuffled: their recipes and the contacts.

    Per ordered pair ``(a, b)``: every part group of ``a`` but the whole shape
    exchanged for every labeled part group of ``b``, and every labeled group of
    ``b`` inserted into ``a`` (:mod:`fame.geometry.groups`). A recipe is a dict as in
    ``data/hybrids.yaml`` (``place`` ``exchange`` with ``replaced``, or ``insert``).

    Returns
    -------
    recipes : list of dict
    contacts : dict
        Parent id -> its contacts artefact.
    """
    import itertools
    import random

    from ..geometry.preprocess import contacts, groups

    found_contacts = {k: contacts(s, params) for k, s in parents.items()}
    found_groups = {k: groups(s, found_contacts[k], params)["groups"] for k, s in parents.items()}
    recipes = []
    for a, b in itertools.permutations(sorted(parents), 2):
        incoming = [g["parts"] for g in found_groups[b] if g["labels"]]
        for parts_b in incoming:
            recipes.append({"a": a, "b": b, "place": "insert", "parts_b": parts_b})
            recipes += [{"a": a, "b": b, "place": "exchange", "replaced": g["parts"],
                         "parts_b": parts_b} for g in found_groups[a]
                        if set(g["parts"]) != set(parents[a].part_ids)]
    random.Random(seed).shuffle(recipes)
    for k, r in enumerate(recipes):
        r["id"] = f"{r['a']}_{r['b']}_{k}"
    return recipes, found_contacts


def crossover_offspring(parents: dict, models, params, count: int, seed: int = 0,
                        units=(6, 10), keep=None, log=None, wanted=None):
    """Valid crossover offspring of ``parents`` of a given size, in the order of ``seed``.

    Candidates (:func:`crossover_candidates`) are taken in turn while they
    have ``units[0]`` to ``units[1]`` units, are connected and stable, and pass
    ``keep(partial_shapes)`` (their :class:`~.matching.PartialShapes`) if
    given, until ``count`` are found.
    Impossible insertions are skipped, and so are recipes that fail
    ``wanted(recipe)`` if given (before anything is composed).

    Returns
    -------
    list of (fame.geometry.shape.Shape, ShapeProperties, networkx.Graph)
    """
    from .matching import PartialShapes

    recipes, found_contacts = crossover_candidates(parents, params, seed)
    out = []
    for tried, recipe in enumerate(recipes):
        if len(out) >= count:
            break
        if log and tried and tried % PROGRESS_EVERY == 0:
            log(f"tried {tried} of {len(recipes)} crossovers, kept {len(out)}")
        if wanted is not None and not wanted(recipe):
            continue
        try:
            child = compose_recipe(recipe, parents, found_contacts)
        except FameError:
            continue  # an insertion whose labels the target lacks
        if not units[0] <= len(shape_units(child)) <= units[1]:
            continue
        props, graph = analyse(child, params)
        ps = PartialShapes(child, props, graph, models)
        if all(ps.valid(ps.full)) and (keep is None or keep(ps)):
            out.append((child, props, graph))
            if log:
                log(f"offspring {len(out)}/{count}: {child.id}")
    return out


def offspring_benchmark(parents: dict, models, params, count: int = 30, seed: int = 0,
                        units=(6, 10), log=None, multifunctional: bool = False) -> dict:
    """How the fast searches compare with the combinatorial one on random crossover offspring.

    With ``multifunctional``, only children in which the combinatorial search
    finds every parent category at or above ``THETA`` (:func:`parents_served`)
    are kept, as the experiment's hybrids are chosen, but every one of them in
    the order of ``seed`` rather than one per pair of parents.

    Returns
    -------
    dict
        ``offspring`` (per child: units, and per search s_p, s_m, evaluations,
        seconds) and ``summary``: the share of children on which reverse beam
        w = 2 comes within 0.02 of the combinatorial s_p and matches its s_m,
        mean s_m per search, the median ratios of evaluations and how often the
        exact search equals the combinatorial optimum.
    """
    rows = []
    keep = (lambda ps: parents_served(ps) is not None) if multifunctional else None
    children = crossover_offspring(parents, models, params, count, seed, units, keep, log=log)
    for k, (child, props, graph) in enumerate(children):
        row = {"id": child.id, "units": len(shape_units(child)),
               "recipe": child.meta["recipe"],
               "methods": {}}
        for name in OFFSPRING_RUNS:
            method, width, start = RUNS[name]
            result, _ = match_shape(child, props, graph, models, method, width, start)
            row["methods"][name] = {"s_p": result.s_p, "s_m": result.s_m,
                                    "evaluations": result.evaluations,
                                    "seconds": round(result.seconds, 4),
                                    "searched": result.searched,
                                    "best": result.to_json()["best"]}
        rows.append(row)
        if log:
            log(f"searched {k + 1}/{len(children)}: {child.id}, " + ", ".join(
                f"{name} {m['seconds']:.2f}s" for name, m in row["methods"].items()))
    return {"format": "fame-offspring-benchmark/1", "seed": seed,
            "multifunctional": multifunctional, "offspring": rows,
            "summary": offspring_summary(rows)}


def offspring_summary(rows) -> dict:
    """The summary of :func:`offspring_benchmark` (see there)."""
    if not rows:
        return {"offspring": 0}

    def m(row, name, key):
        return row["methods"][name][key]

    def ratio(row, top, bottom):
        return m(row, top, "evaluations") / max(m(row, bottom, "evaluations"), 1)

    n = len(rows)
    out = {
        "offspring": n,
        "median_units": statistics.median(r["units"] for r in rows),
        "reverse_w2_within_0.02_of_combinatorial_s_p": round(sum(
            m(r, "reverse-beam-w2", "s_p") >= m(r, "combinatorial", "s_p") - 0.02
            for r in rows) / n, 3),
        "reverse_w2_same_s_m_as_combinatorial": round(sum(
            m(r, "reverse-beam-w2", "s_m") == m(r, "combinatorial", "s_m") for r in rows) / n, 3),
        "reverse_w2_over_combinatorial_evaluations_total": round(
            sum(m(r, "reverse-beam-w2", "evaluations") for r in rows)
            / max(sum(m(r, "combinatorial", "evaluations") for r in rows), 1), 3),
        "s_m_mean": {k: round(statistics.mean(m(r, k, "s_m") for r in rows), 3)
                     for k in OFFSPRING_RUNS},
        "reverse_w2_over_combinatorial_evaluations_median": round(statistics.median(
            ratio(r, "reverse-beam-w2", "combinatorial") for r in rows), 3),
        "seconds_median": {k: round(statistics.median(m(r, k, "seconds") for r in rows), 4)
                           for k in OFFSPRING_RUNS},
    }
    for name, same in EXACT_CHECKS.items():
        key = name.replace("-", "_")
        out[f"{key}_over_reverse_w2_evaluations_median"] = round(statistics.median(
            ratio(r, name, "reverse-beam-w2") for r in rows), 3)
        out[f"{key}_equals_combinatorial"] = round(sum(
            same(r["methods"][name], r["methods"]["combinatorial"]) for r in rows) / n, 3)
    return out


def parents_served(ps):
    """The combinatorial scores of a child's parent categories if all reach ``THETA``, else None.

    Parameters
    ----------
    ps : fame.functionality.matching.PartialShapes
        Of a crossover child (``lineage.parent_categories``).
    """
    from .matching import combinatorial

    lineage = ps.shape.lineage or {}
    cats = [c for cs in (lineage.get("parent_categories") or {}).values() for c in cs
            if c in ps.models]
    if not cats:
        return None
    result = combinatorial(ps, cats)
    if any(result.scores[c] < THETA for c in cats):
        return None
    return {c: result.scores[c] for c in cats}


def multifunctional_recipes(parents: dict, models, params, count: int = 5, seed: int = 0,
                            units=(7, 10), log=None) -> list:
    """Recipes of crossover offspring that serve both parents' categories, one per pair.

    The seed's experiment took five multi-functional offspring of its
    evolution; this takes, in the order of :func:`crossover_candidates` with
    ``seed``, the first valid offspring of ``units`` units of each unordered
    pair of parents in which the combinatorial search finds both parents'
    categories at or above ``THETA``, until ``count`` are found.

    Returns
    -------
    list of dict
        Recipes as in ``data/hybrids.yaml``, each with a ``note`` giving the
        combinatorial scores that chose it.
    """
    taken, notes = set(), {}

    def new_pair(recipe):
        return frozenset((recipe["a"], recipe["b"])) not in taken

    def both_categories(ps):
        scores = parents_served(ps)
        if scores is None:
            return False
        taken.add(frozenset(ps.shape.lineage["parents"]))
        notes[ps.shape.id] = "combinatorial: " + ", ".join(
            f"{c} {v:.3f}" for c, v in scores.items())
        return True

    found = crossover_offspring(parents, models, params, count, seed, units, both_categories, log,
                                new_pair)
    recipes = []
    for child, _, _ in found:
        recipe = dict(child.meta["recipe"])
        recipe["note"] = f"{child.lineage['operation']}, {len(shape_units(child))} units; " \
                         f"{notes[child.id]}"
        recipes.append(recipe)
    return recipes
