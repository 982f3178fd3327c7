"""The pipeline as a picture, drawn from the workflow itself: Snakemake's rule graph
(``snakemake --rulegraph``), each rule coloured by the rules file (the stage) it is in.

``fame pipeline -o docs/pipeline.png`` draws the default target's graph; the docs and
the README show that picture (``docs/pipeline.png``).
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

from ..errors import FameError

ROOT = Path(__file__).resolve().parents[2]
#: The stages, by the rules file a rule is written in, in the order of the legend.
STAGES = {"library": "library", "preprocess": "preprocessing", "models": "functionality models",
          "matching": "partial matching", "gallery": "diversity and galleries",
          "evolve": "evolution", "augment": "augmentation", "Snakefile": "targets"}
COLOURS = ["#8dd3c7", "#bebada", "#fb8072", "#80b1d3", "#fccde5", "#fdb462", "#b3de69",
           "#d9d9d9"]


def rule_graph(target: str | None = None, root: Path = ROOT) -> tuple:
    """The rule graph of ``target`` (default the workflow's first rule) by
    ``snakemake --rulegraph``.

    Returns
    -------
    tuple
        ``names`` (node id -> rule name) and ``edges`` (``(from, to)`` node ids: ``from``'s
        output is ``to``'s input).
    """
    command = [sys.executable, "-m", "snakemake", "--rulegraph", "dot",
               *([target] if target else [])]
    done = subprocess.run(command, cwd=root, capture_output=True, text=True)
    if done.returncode != 0:
        raise FameError(f"snakemake --rulegraph failed: {done.stderr.strip()[-400:]}", root)
    labels = re.findall(r'^\s*(\d+)\[label = "([^"]+)"', done.stdout, re.M)
    names = {int(i): name for i, name in labels}
    edges = [(int(a), int(b)) for a, b in re.findall(r"^\s*(\d+) -> (\d+)", done.stdout, re.M)]
    if not names:
        raise FameError("snakemake --rulegraph printed no rules", root)
    return names, edges


def rule_stages(root: Path = ROOT) -> dict:
    """Rule name -> its stage (:data:`STAGES`), from where the rule is written."""
    stages = {}
    for path in [root / "Snakefile", *sorted((root / "rules").glob("*.smk"))]:
        stage = STAGES.get(path.stem, "targets")
        for name in re.findall(r"^(?:checkpoint|rule) (\w+):", path.read_text(), re.M):
            stages[name] = stage
    return stages


def loop_edges(names: dict, edges: list) -> set:
    """The edges that close a loop (the generations': ``select`` feeds the next
    ``crossover``), met by a depth-first walk from the sources in name order, so the cut
    does not depend on Snakemake's node numbers."""
    children = {n: sorted({b for a, b in edges if a == n}, key=names.get) for n in names}
    sources = {n for n in names} - {b for _, b in edges}
    state: dict = {}
    back = set()

    def visit(n):
        state[n] = "open"
        for c in children[n]:
            if state.get(c) == "open":
                back.add((n, c))
            elif c not in state:
                visit(c)
        state[n] = "done"

    for n in sorted(sources, key=names.get) + sorted(names, key=names.get):
        if n not in state:
            visit(n)
    return back


def layers(names: dict, edges: list) -> list:
    """Nodes by layer (the longest path from a source, the loops cut at
    :func:`loop_edges`), each layer ordered to keep edges short (a few barycentre sweeps).
    The same graph under other node numbers gives the same layers."""
    cut = loop_edges(names, edges)
    parents = {n: sorted((a for a, b in edges if b == n and (a, b) not in cut), key=names.get)
               for n in names}
    depth: dict = {}

    def level(n):
        if n not in depth:
            depth[n] = 1 + max((level(p) for p in parents[n]), default=-1)
        return depth[n]

    for n in names:
        level(n)
    rows = [sorted((n for n in names if depth[n] == d), key=lambda n: names[n])
            for d in range(max(depth.values()) + 1)]
    for _ in range(4):
        for k in range(1, len(rows)):
            where = {n: i for i, n in enumerate(rows[k - 1])}
            rows[k].sort(key=lambda n: sum(where.get(p, 0) for p in parents[n])
                         / max(1, sum(p in where for p in parents[n])))
    return rows


def draw_pipeline(png, target: str | None = None, root: Path = ROOT) -> dict:
    """Draw the rule graph of ``target`` to ``png``.

    Returns
    -------
    dict
        ``rules`` (their names), ``edges`` (their count) and ``png``.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import FancyBboxPatch, Patch

    from ..atomic import atomic_path

    names, edges = rule_graph(target, root)
    stages = rule_stages(root)
    gather = {n for n, name in names.items() if name == (target or "all")
              and any(b == n for _, b in edges)}  # the target rule only gathers: left out
    names = {n: v for n, v in names.items() if n not in gather}
    edges = [(a, b) for a, b in edges if a in names and b in names]
    rows = layers(names, edges)
    width = max(len(r) for r in rows)
    pos = {n: (2.0 * (i - (len(row) - 1) / 2), -d) for d, row in enumerate(rows)
           for i, n in enumerate(row)}
    order = list(STAGES.values())
    fig, ax = plt.subplots(figsize=(1.9 * width + 0.5, 0.9 * len(rows) + 1.4))
    for a, b in edges:
        (xa, ya), (xb, yb) = pos[a], pos[b]
        ax.annotate("", xy=(xb, yb + 0.17), xytext=(xa, ya - 0.17),
                    arrowprops={"arrowstyle": "->", "color": "#888888", "lw": 0.9})
    for n, (x, y) in pos.items():
        colour = COLOURS[order.index(stages.get(names[n], "targets"))]
        ax.add_patch(FancyBboxPatch((x - 0.9, y - 0.17), 1.8, 0.34, facecolor=colour,
                                    edgecolor="#444444", boxstyle="round,pad=0.02", lw=0.8))
        ax.text(x, y, names[n], ha="center", va="center", fontsize=8)
    ax.set_xlim(-width - 0.1, width + 0.1)
    ax.set_ylim(-len(rows) + 0.3, 0.5)
    ax.axis("off")
    used = [s for s in order if s in {stages.get(v, "targets") for v in names.values()}]
    ax.legend(handles=[Patch(facecolor=COLOURS[order.index(s)], edgecolor="#444444", label=s)
                       for s in used], loc="upper center", bbox_to_anchor=(0.5, 0.0),
              ncol=len(used), frameon=False, fontsize=9)
    later = sorted(set(stages) - set(names.values()) - {target or "all"})
    command = "snakemake --rulegraph" + (f" {target}" if target else "")
    ax.set_title(f"{command}: {len(names)} rules; an arrow runs from the rule that writes an "
                 "artefact to the rule that reads it", fontsize=10)
    if "offspring" in later:  # the checkpoint's jobs: known only once the plan is made
        ax.text(0, -len(rows) + 0.45, "each generation: crossover (a checkpoint) plans the "
                "candidates, then its offspring jobs compose, check and score them",
                ha="center", fontsize=8, style="italic")
    fig.tight_layout()
    with atomic_path(png) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)
    return {"rules": sorted(names.values()), "edges": len(edges), "png": str(png)}
