"""The artefacts of the partial-matching experiment (:mod:`fame.functionality.experiment`).

Its report split from its timings (:func:`split_timings`), the analogues of
the seed's tables 5.1 to 5.9 as Markdown (:data:`TABLES`,
:func:`tables_markdown`), and the contact sheets of the best partial shapes
(:func:`render_sheets`, :func:`sheets_from_files`).
"""

from __future__ import annotations

import statistics
from pathlib import Path

from .matchruns import RUNS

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
