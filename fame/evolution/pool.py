"""The part groups evolution exchanges, and where every part came from.

Preprocessing grows many part groups per shape (:mod:`fame.geometry.groups`: a cart has
over a hundred, most of them a base group with one symmetric part or one
unlabeled part more). Evolution works on a smaller pool, as the seed's does (17
part groups for four shapes): :func:`evolution_groups` keeps whole symmetry
groups (and one lone symmetric part per group, to break symmetries), at most
``max_added`` units grown onto a base group, no two groups one unlabeled unit
apart, and never the whole shape.

Every part of an offspring records its original shape and part
(``meta.source``, see :func:`fame.geometry.compose.source`); a shape's
*signature* is the set of those sources, so two offspring made of the same
parts from the same sources are duplicates (:func:`signature`).
"""

from __future__ import annotations

from dataclasses import dataclass

#: Default most units (symmetry groups or lone parts) grown onto a base group in the pool.
MAX_ADDED = 2


@dataclass(frozen=True)
class Group:
    """One part group of a population shape.

    Attributes
    ----------
    shape : str
        Id of the shape that holds it.
    parts : tuple of int
        Its part ids, sorted.
    labels : tuple of str
        The functionality labels its parts carry, sorted.
    kind : str
        ``label``, ``symmetry`` or ``symmetric_part`` (its base group's kind).
    """

    shape: str
    parts: tuple
    labels: tuple
    kind: str

    def to_json(self) -> dict:
        """The group as recorded in a crossover plan."""
        return {"shape": self.shape, "parts": list(self.parts), "labels": list(self.labels)}


def _units(shape) -> dict:
    """Part id -> the unit it belongs to (its whole symmetry group, or itself)."""
    groups = {}
    for p in shape.parts:
        if p.symmetry is not None:
            groups.setdefault(p.symmetry, set()).add(p.id)
    return {p.id: frozenset(groups[p.symmetry]) if p.symmetry is not None
            else frozenset([p.id]) for p in shape.parts}


def _near_duplicate(parts: frozenset, kept: list, unit_of: dict, labels: dict) -> bool:
    """Whether ``parts`` differs from a kept group by exactly one unlabeled unit."""
    for other in kept:
        diff = parts ^ other
        if diff and diff == unit_of[next(iter(diff))] and all(labels[p] is None for p in diff):
            return True
    return False


def _splits_symmetry(parts: frozenset, unit_of: dict) -> bool:
    """Whether ``parts`` holds some but not all of a symmetry group, other than one lone
    representative (the group's lowest part id) making up the whole group."""
    if len(parts) == 1:
        unit = unit_of[next(iter(parts))]
        return len(unit) > 1 and next(iter(parts)) != min(unit)
    return any(not unit_of[p] <= parts for p in parts)


def evolution_groups(shape, groups: dict, max_added: int = MAX_ADDED) -> list:
    """The part groups of ``shape`` that evolution exchanges (see the module doc).

    A group is kept if it is not the whole shape, holds either whole symmetry
    groups or a single symmetric part (the lowest id of its group, the one that
    breaks the symmetry; its mirror images would make mirror offspring), has at
    most ``max_added`` units (symmetry groups or lone parts) grown onto its
    base, and differs by more than one unlabeled unit from every group kept
    before it.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        The shape, its parts' labels carried or given.
    groups : dict
        Its groups artefact (``schemas/groups.schema.json``).
    max_added : int
        Most units grown onto a base group.

    Returns
    -------
    list of Group
        In the artefact's order (base groups before the groups grown from them).
    """
    labels = {p.id: p.label for p in shape.parts}
    unit_of = _units(shape)
    whole = frozenset(shape.part_ids)
    kept, out = [], []
    for g in groups["groups"]:
        parts = frozenset(g["parts"])
        added = parts - frozenset(g["base"])
        grown = len({unit_of[p] for p in added})
        if parts == whole or grown > max_added or _splits_symmetry(parts, unit_of):
            continue
        if grown and _near_duplicate(parts, kept, unit_of, labels):
            continue
        if parts in kept:
            continue
        kept.append(parts)
        out.append(Group(shape.id, tuple(sorted(parts)),
                         tuple(sorted({labels[p] for p in parts if labels[p] is not None})),
                         g["kind"]))
    return out


def part_source(part, shape_id: str) -> str:
    """``SHAPE:PART`` of a part's original shape and part."""
    from ..geometry.compose import source

    origin = source(part, shape_id)
    return f"{origin['shape']}:{origin['part']}"


def signature(shape) -> str:
    """The sorted sources of a shape's parts, joined: equal for the same parts of the same
    sources, whatever their ids and order."""
    return " ".join(sorted(part_source(p, shape.id) for p in shape.parts))


def labels_of(shape) -> set:
    """The functionality labels a shape's parts carry."""
    return {p.label for p in shape.parts if p.label is not None}


def allowed_outgoing(groups, required) -> list:
    """Groups that may leave a shape: unlabeled, or carrying no required label."""
    required = set(required)
    return [g for g in groups if not set(g.labels) & required]


def pieces_left(shape, contacts: dict, group) -> int:
    """How many connected pieces a shape's other parts fall into when ``group`` leaves it
    (its relation graph, ``contacts["graph"]["edges"]``, without the group's parts)."""
    import networkx as nx

    graph = nx.Graph()
    graph.add_nodes_from(pid for pid in shape.part_ids if pid not in set(group))
    graph.add_edges_from((a, b) for a, b in contacts["graph"]["edges"]
                         if a in graph and b in graph)
    return nx.number_connected_components(graph) if len(graph) else 0


def neighbours(contacts: dict, group) -> int:
    """How many parts outside ``group`` touch it in its shape's relation graph."""
    group = set(group)
    return len({b if a in group else a for a, b in contacts["graph"]["edges"]
                if (a in group) != (b in group)})


def can_rejoin(pieces: int, reach: int) -> bool:
    """Whether a group that touched ``reach`` parts in its shape can hold ``pieces`` pieces
    together: it must have touched at least as many parts as there are pieces (a shelf's
    side panels held five boards; a chair's legs, touching one seat, cannot)."""
    return pieces <= 1 or reach >= pieces
