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
"""

from __future__ import annotations

import statistics
from pathlib import Path

from ..errors import FameError
from .matching import THETA, match_shape, scores_artefact, shape_units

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

#: The seed's tables and the runs each shows.
TABLES = [
    ("5.1", "Full matching vs combinatorial partial matching", ["combinatorial"]),
    ("5.2", "Reverse beam search, w = 1", ["reverse-beam-w1"]),
    ("5.3", "Reverse beam search, w = 2", ["reverse-beam-w2"]),
    ("5.4", "Reverse beam search, w = 3", ["reverse-beam-w3"]),
    ("5.5", "Forward beam search, n_parts = 1 (w = 2)", ["forward-beam-n1"]),
    ("5.6", "Forward beam search, n_parts = 2 (w = 2)", ["forward-beam-n2"]),
    ("5.7", "Forward beam search, n_parts = 3 (w = 2)", ["forward-beam-n3"]),
    ("5.8", "Simplified search", ["simplified"]),
]


#: How a recipe puts its hybrid together, and the part lists each way needs
#: besides ``parts_b`` (see :func:`compose_recipe`).
RECIPE_PLACES = {"exchange": ["replaced"], "insert": [], "beside": ["parts_a"],
                 "on_top": ["parts_a"]}


def load_recipes(path) -> list:
    """The hybrid recipes of a YAML file (see ``data/hybrids.yaml``).

    Raises
    ------
    FameError
        If the file is missing or a recipe lacks a field.
    """
    import yaml

    path = Path(path)
    if not path.is_file():
        raise FameError("hybrid recipes not found", path)
    data = yaml.safe_load(path.read_text()) or {}
    recipes = data.get("hybrids")
    if not isinstance(recipes, list) or not recipes:
        raise FameError("expected a non-empty list under 'hybrids'", path, "hybrids")
    for k, r in enumerate(recipes):
        for key in ["id", "a", "b", "parts_b", "place"] + RECIPE_PLACES.get(r.get("place"), []):
            if key not in r:
                raise FameError(f"recipe {k} lacks {key!r}", path, f"hybrids/{k}/{key}")
        if r["place"] not in RECIPE_PLACES:
            raise FameError(f"recipe {k} has place {r['place']!r}; choose from "
                            f"{', '.join(RECIPE_PLACES)}", path, f"hybrids/{k}/place")
    return recipes


def make_hybrids(recipes, parents_dir) -> list:
    """Compose the hybrids of ``recipes`` from the shapes ``parents_dir/ID.json``."""
    from ..geometry.shape import load_shape

    parents = {}
    for r in recipes:
        for key in (r["a"], r["b"]):
            if key not in parents:
                parents[key] = load_shape(Path(parents_dir) / f"{key}.json")
    return [compose_recipe(r, parents) for r in recipes]


def analyse(shape, params):
    """Analysis points and relation graph of a hybrid (default preprocessing)."""
    from ..geometry.contacts import relation_graph
    from ..geometry.preprocess import contacts, sample
    from .properties import ShapeProperties

    return ShapeProperties.from_cloud(sample(shape, params)), relation_graph(contacts(shape, params))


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


def same_scores(run, reference) -> bool:
    """Whether a run's score of every category it searched equals the reference run's."""
    return all(run["best"][c]["score"] == reference["best"][c]["score"]
               for c in run["searched"])


def same_shape_scores(run, reference) -> bool:
    """Whether a run's s_p and s_m equal the reference run's."""
    return run["s_p"] == reference["s_p"] and run["s_m"] == reference["s_m"]


#: The exact runs and what each must equal of the combinatorial search's result.
EXACT_CHECKS = {"exact": same_shape_scores, "exact-categories": same_scores}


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


def split_timings(result) -> tuple:
    """The experiment's report without its timings, and the timings alone.

    The report (``experiment.json``) is then the same for every run with the
    same inputs; the seconds, which differ from run to run, go to a benchmark
    file (``benchmarks/matching/experiment.json``).
    """
    import copy

    report = copy.deepcopy(result)
    timings = {"format": "fame-matching-timings/1", "repeats": result["repeats"],
               "shapes": {}, "seconds": report["summary"].pop("seconds"),
               "seconds_max": report["summary"].pop("seconds_max")}
    for shape in report["shapes"]:
        timings["shapes"][shape["id"]] = {name: m.pop("seconds")
                                          for name, m in shape["methods"].items()}
    return report, timings


def sheets_from_files(report, hybrids_dir, out_dir) -> list:
    """:func:`render_sheets` from the experiment's JSON and hybrids folder."""
    from ..schemas import read_json
    from ..geometry.shape import load_shape

    result = read_json(report)
    hybrids = [load_shape(Path(hybrids_dir) / f"{s['id']}.json") for s in result["shapes"]]
    return render_sheets(hybrids, result, out_dir)


# ---------------------------------------------------------------- tables
def _cell(entry, category):
    best = entry["best"][category]
    return f"{best['score']:.2f} ({len(best['parts'])})"


def tables_markdown(result, sheets_dir=None) -> str:
    """The tables 5.1 to 5.9 as Markdown.

    Each cell gives a category's best normalised score and, in brackets, the
    number of parts of the partial shape that gives it; ``sheets_dir``
    (relative to the Markdown file) links every shape's sheet of best partial
    shapes.
    """
    shapes = result["shapes"]
    lines = ["# Partial matching on the default hybrids", "",
             f"theta = {result['theta']}; times are medians of {result['repeats']} runs on this "
             "machine, whole-shape scoring included. A cell: best normalised score (parts of the "
             "partial shape that gives it).", ""]
    lines += ["| shape | parents | parts | units | connected | stable |", "|---|---|---|---|---|---|"]
    for s in shapes:
        link = f"[{s['id']}]({sheets_dir}/{s['id']}.png)" if sheets_dir else s["id"]
        lines.append(f"| {link} | {', '.join(s['parents'])} | {s['parts']} | {s['units']} | "
                     f"{s['connected']} | {s['stable']} |")
    lines.append("")
    for number, title, runs in TABLES:
        lines += [f"## Table {number}: {title}", ""]
        head = "| shape | " + ("full | " if number == "5.1" else "")
        head += "category scores | s_p | s_m | evaluations | seconds |"
        lines += [head, "|" + "---|" * (head.count("|") - 1)]
        for s in shapes:
            e = s["methods"][runs[0]]
            cats = s["parent_categories"]
            row = f"| {s['id']} | "
            if number == "5.1":
                row += ", ".join(f"{c} {s['full'][c]:.2f}" for c in cats) + " | "
            row += ", ".join(f"{c} {_cell(e, c)}" for c in cats)
            row += f" | {e['s_p']:.3f} | {e['s_m']} | {e['evaluations']} | {e['seconds']:.3f} |"
            lines.append(row)
        lines.append("")
    lines += ["## Table 5.9: s_p, s_m and time per method (means over shapes; time median)", "",
              "| method | mean s_p | mean s_m | mean evaluations | median seconds |",
              "|---|---|---|---|---|"]
    summ = result["summary"]
    for name in RUNS:
        if not all(name in s["methods"] for s in shapes):
            continue
        sp = statistics.mean(s["methods"][name]["s_p"] for s in shapes)
        lines.append(f"| {name} | {sp:.3f} | {summ['s_m_mean'][name]:.2f} | "
                     f"{summ['evaluations_mean'][name]} | {summ['seconds'][name]:.3f} |")
    lines.append("")
    return "\n".join(lines)


def render_sheets(hybrids, result, out_dir, tile: int = 220) -> list:
    """Contact sheets: all hybrids, and per hybrid each run's best partial shapes.

    ``hybrids.png`` shows the hybrids. In ``ID.png`` the columns are the
    parents' categories; the first row shows the parts each parent gave, then
    one row per run its best partial shape per category, captioned with the
    score. Returns the PNG paths.
    """
    from ..views.render import render_sheet

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    by_id = {s["id"]: s for s in result["shapes"]}
    overview = out_dir / "hybrids.png"
    render_sheet(hybrids, overview, title="Hybrids of the partial-matching experiment",
                 captions=[", ".join(by_id[h.id]["parents"]) for h in hybrids])
    written = [overview]
    for shape in hybrids:
        entry = by_id[shape.id]
        cats = entry["parent_categories"]
        tiles, captions = [], []
        given = shape.lineage["parent_parts"]
        if len(given) == len(cats):
            for parent, parts in given.items():
                tiles.append(shape.subset(parts, f"from {parent}"))
                captions.append(f"{len(parts)} parts")
        for name, e in entry["methods"].items():
            for c in cats:
                best = e["best"][c]
                tiles.append(shape.subset(best["parts"], name))
                captions.append(f"{c} {best['score']:.2f}")
        png = out_dir / f"{shape.id}.png"
        render_sheet(tiles, png, columns=len(cats), tile=tile,
                     title=f"{shape.id}: best partial shape per search", captions=captions)
        written.append(png)
    return written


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


def compose_recipe(recipe, parents: dict, contacts=None):
    """The hybrid of one recipe (``beside``, ``on_top``, ``exchange`` or ``insert``), placed
    as the seed places it (:data:`fame.geometry.placement.THESIS`: no bounds, no snap):
    the experiment measures the searches on the thesis's kind of hybrid, not evolution's
    checks."""
    from ..geometry.compose import exchange, insert, join
    from ..geometry.placement import THESIS

    a, b = parents[recipe["a"]], parents[recipe["b"]]
    contacts = contacts or {}
    if recipe["place"] == "insert":
        shape = insert(a, b, recipe["parts_b"], recipe["id"], contacts.get(recipe["b"]),
                       THESIS, snapping=False)
    elif recipe["place"] == "exchange":
        shape = exchange(a, recipe["replaced"], b, recipe["parts_b"], recipe["id"],
                         contacts.get(recipe["a"]), contacts.get(recipe["b"]), THESIS,
                         snapping=False)
    else:
        shape = join(a, recipe["parts_a"], b, recipe["parts_b"], recipe["id"], recipe["place"])
    shape.meta["recipe"] = dict(recipe)
    return shape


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
