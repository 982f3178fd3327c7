"""``results/evolved/``: the union of every generation (G_evolved of Algorithm 1).

:func:`write_evolved` ranks every generation's diverse offspring together
(an offspring made again in a later generation, same parts from the same
sources, counts once, at its first appearance; a clone of one of its parents or
of a better ranked shape, :mod:`fame.evolution.clones`, is left out and listed
in ``stats.json``'s ``clones``), draws the gallery and the
lineage picture of the best ones, and writes ``stats.json``, the analogue of
the seed's table 6.1: shapes, part groups and labels of the initial
population, candidates and offspring per generation, the share of valid
offspring that carry every required label, and the share that break a
symmetry of a parent (:func:`breaks_symmetry`).
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

from ..atomic import write_json
from ..schemas import read_json, validate


def _symmetry_counts(parts, parent_id: str) -> Counter:
    """Per symmetry group (named as an offspring names it), how many parts a parent has."""
    from ..geometry.shape import Part
    from ..geometry.compose import inherited

    counts = Counter()
    for p in parts:
        part = Part(p["id"], p["name"], p["label"], p["symmetry"], p.get("meta", {}))
        name = inherited(part, parent_id, part.id).symmetry
        if name is not None:
            counts[name] += 1
    return counts


def breaks_symmetry(child: dict, parents: dict) -> bool:
    """Whether an offspring keeps some but not all parts of a symmetry group of a parent.

    Parameters
    ----------
    child : dict
        The offspring's part graph (``ID.json``), with its lineage.
    parents : dict
        Parent id -> its part graph.
    """
    by_id = {p["id"]: p for p in child["parts"]}
    for pid, own in child["lineage"]["parent_parts"].items():
        if pid not in parents:
            continue
        total = _symmetry_counts(parents[pid]["parts"], pid)
        kept = Counter(by_id[k]["symmetry"] for k in own if by_id[k]["symmetry"] is not None)
        if any(0 < kept[name] < n for name, n in total.items() if n > 1):
            return True
    return False


def write_evolved(start_path, candidates_paths, ranked_paths, selected_paths, out, shown: int,
                  lineage_shown: int, rank_by: str, max_added: int, log=print) -> dict:
    """Write ``ranked.json``, ``gallery.png``, ``lineage.png`` and ``stats.json`` (see module doc).

    Parameters
    ----------
    out : object
        Paths ``ranked``, ``gallery``, ``lineage``, ``stats``.
    """
    from ..views.gallery import rank, render_gallery
    from ..views.render import render_message
    from ..geometry.shape import load_shape
    from .clones import distinct
    from .selections import valid_ids
    from .lineage import ancestry, lineage_picture
    from .offspring import paths
    from .population import load_population

    start = read_json(start_path)
    population = load_population(start, max_added)
    nodes = {sid: {"generation": 0, "parents": [], "path": e["path"]}
             for sid, e in zip(start["ids"], start["shapes"])}
    graphs = {sid: read_json(e["path"], "shape") for sid, e in zip(start["ids"], start["shapes"])}
    entries, seen, per_generation, broken, valid_total = [], set(), [], 0, 0
    for cand_path, ranked_path, sel_path in zip(candidates_paths, ranked_paths, selected_paths):
        gen_dir, summary = Path(cand_path).parent, read_json(cand_path)
        chosen = read_json(sel_path)
        n = summary["generation"]
        records = {c["id"]: c for c in summary["shapes"]}
        valid = valid_ids(summary)
        breaking = 0
        for sid in valid:
            path = paths(gen_dir, sid)["shape"]
            graphs[sid] = read_json(path, "shape")
            nodes[sid] = {"generation": n, "parents": records[sid]["parents"], "path": str(path)}
            breaking += breaks_symmetry(graphs[sid], graphs)
        broken += breaking
        valid_total += len(valid)
        for e in read_json(ranked_path, "ranked")["shapes"]:
            sig = records[e["id"]]["signature"]
            if sig in seen:
                continue
            seen.add(sig)
            entries.append({k: v for k, v in e.items() if k != "rank"})
        per_generation.append({
            "generation": n, "constraints": summary["constraints"],
            "candidates": summary["candidates"], "offspring": summary["offspring"],
            "kept": summary["statuses"].get("ranked", 0), "reasons": summary["reasons"],
            "constraints_met": round(sum(set(summary["constraints"]) <= set(records[i]["labels"])
                                         for i in valid) / len(valid), 3) if valid else None,
            "selected": chosen["ids"], "selected_by": chosen["by"],
            "symmetry_breaking": round(breaking / len(valid), 3) if valid else None})
    meshes = {}

    def shape(sid):
        if sid not in meshes:
            meshes[sid] = load_shape(nodes[sid]["path"])
        return meshes[sid]

    kept, clones = distinct(rank(entries, rank_by), nodes, shape)
    ranked = {"format": "fame-ranked/1", "by": rank_by, "shapes": rank(kept, rank_by)}
    validate(ranked, "ranked", out.ranked)
    write_json(out.ranked, ranked)
    top = ranked["shapes"][:shown]

    if top:
        render_gallery([shape(e["id"]) for e in top], ranked, out.gallery,
                       title=f"Evolved: {len(ranked['shapes'])} offspring of "
                             f"{len(per_generation)} generations, ranked by {rank_by}",
                       limit=shown)
        tree = ancestry(nodes, [e["id"] for e in top[:lineage_shown]])
        lineage_picture(tree, {i: shape(i) for i in tree},
                        [e["id"] for e in top[:lineage_shown]], out.lineage,
                        title=f"Lineage of the best {min(lineage_shown, len(top))} evolved shapes")
    else:
        for png in (out.gallery, out.lineage):
            render_message(png, "No evolved offspring",
                           "no generation produced a valid offspring")
    stats = {"format": "fame-evolution-stats/1",
             "shapes": len(population),
             "part_groups": sum(len(m.groups) for m in population.values()),
             "part_groups_with_null": sum(len(m.groups) + 1 for m in population.values()),
             "part_groups_per_shape": {sid: len(m.groups) for sid, m in population.items()},
             "labels": sorted({p.label for m in population.values() for p in m.shape.parts
                               if p.label}),
             "generations": per_generation,
             "candidates": sum(g["candidates"] for g in per_generation),
             "offspring": valid_total, "evolved": len(ranked["shapes"]), "clones": clones,
             "symmetry_breaking": round(broken / valid_total, 3) if valid_total else None}
    write_json(out.stats, stats)
    log(f"evolved: {len(ranked['shapes'])} shapes ({len(clones)} clones left out); "
        f"{stats['candidates']} candidates, "
        f"{valid_total} valid offspring, symmetry breaking {stats['symmetry_breaking']}")
    return stats
