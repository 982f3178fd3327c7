"""Part groups, the units that evolution exchanges and inserts (seed 3.1.4).

Base groups are (1) connected sets of adjacent parts with the same label,
(2) the parts of a symmetry group (possibly disconnected, e.g. four legs) and
(3) single symmetric parts (so that evolution may break a symmetry). Each base
group is a part group; more are grown breadth-first by adding combinations of
adjacent parts that are all unlabeled or all share one label (which may differ
from the base's). A symmetric neighbour may be added alone or with its whole
symmetry group. Growth stops at ``max_added`` added parts and
``max_per_base`` groups per base, so the count stays small.
"""

from __future__ import annotations

from collections import defaultdict

import networkx as nx


def base_groups(shape, graph):
    """Base groups of a shape as ``(kind, frozenset of part ids)``, in a fixed order.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        The shape, with labels and symmetry groups on its parts.
    graph : networkx.Graph
        Its relation graph.
    """
    bases, seen = [], set()

    def add(kind, parts):
        parts = frozenset(parts)
        if parts and parts not in seen:
            seen.add(parts)
            bases.append((kind, parts))

    by_label = defaultdict(list)
    for p in shape.parts:
        if p.label is not None:
            by_label[p.label].append(p.id)
    for label in sorted(by_label):
        for comp in sorted(nx.connected_components(graph.subgraph(by_label[label])), key=min):
            add("label", comp)
    for members in symmetry_groups(shape).values():
        if len(members) > 1:
            add("symmetry", members)
    for members in symmetry_groups(shape).values():
        for pid in members:
            add("symmetric_part", [pid])
    return bases


def symmetry_groups(shape):
    """Map symmetry-group name to the sorted ids of its parts."""
    groups = defaultdict(list)
    for p in shape.parts:
        if p.symmetry is not None:
            groups[p.symmetry].append(p.id)
    return {k: sorted(v) for k, v in sorted(groups.items())}


def _units(shape, graph, current):
    """Addition units next to ``current``: single neighbours and their symmetry groups."""
    sym = symmetry_groups(shape)
    part_sym = {p.id: p.symmetry for p in shape.parts}
    neighbours = sorted({n for c in current for n in graph.neighbors(c)} - current)
    units = []
    for n in neighbours:
        units.append(frozenset([n]))
        if part_sym[n] is not None and len(sym[part_sym[n]]) > 1:
            units.append(frozenset(sym[part_sym[n]]) - current)
    return list(dict.fromkeys(u for u in units if u))


def _added_ok(labels, added):
    """True if the added parts are all unlabeled or all share one label."""
    return len({labels[p] for p in added}) == 1


def grow(shape, graph, base, max_added=4, max_per_base=12):
    """Part groups grown breadth-first from one base group.

    Returns
    -------
    list of frozenset
        The base itself first, then grown groups in breadth-first order.
    """
    labels = {p.id: p.label for p in shape.parts}
    out, seen = [base], {base}
    level = [frozenset()]
    while level and len(out) < max_per_base:
        nxt = []
        for added in level:
            for unit in _units(shape, graph, base | added):
                new = added | unit
                group = base | new
                if len(new) > max_added or group in seen or not _added_ok(labels, new):
                    continue
                seen.add(group)
                out.append(group)
                nxt.append(new)
                if len(out) >= max_per_base:
                    return out
        level = nxt
    return out


def part_groups(shape, graph, max_added=4, max_per_base=12):
    """All part groups of a shape as the groups artefact.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        The shape.
    graph : networkx.Graph
        Its relation graph (see :func:`fame.geometry.contacts.relation_graph`).
    max_added : int
        Most parts added to a base group.
    max_per_base : int
        Most groups grown from one base group (the base included).

    Returns
    -------
    dict
        The groups artefact (see ``schemas/groups.schema.json``).
    """
    labels = {p.id: p.label for p in shape.parts}
    groups, seen = [], set()
    for kind, base in base_groups(shape, graph):
        for group in grow(shape, graph, base, max_added, max_per_base):
            if group in seen:
                continue
            seen.add(group)
            parts = sorted(group)
            groups.append({
                "id": len(groups),
                "parts": parts,
                "base": sorted(base),
                "kind": kind,
                "labels": sorted({labels[p] for p in parts if labels[p] is not None}),
                "connected": nx.is_connected(graph.subgraph(parts)),
            })
    return {"format": "fame-groups/1", "id": shape.id, "groups": groups}
