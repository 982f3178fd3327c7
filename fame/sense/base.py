"""What the sense checks share: the parts' boxes, origins, ground contact and relation graph.

A :class:`View` is made once per shape and handed to every check, so that none of
them measures the same thing twice.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np

from ..geometry.validity import GROUND_SHARE

#: Labels of the parts a person or a load uses: a part with one of them has a job of its own.
FUNCTIONAL = ("sitting", "leaning", "lying", "placement", "storage", "grasping", "rolling",
              "rocking", "hanging")
#: Labels of the parts meant to stand on the floor (besides unlabelled panels and frames).
GROUND_LABELS = ("support", "rolling", "rocking")


class View:
    """The measures of one shape that several checks use.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
    graph : networkx.Graph, optional
        Its relation graph (part ids; from its contacts). Where not given, parts
        are adjacent when their boxes lie within :attr:`gap` of each other.
    sources : dict, optional
        Original shape id -> :class:`~fame.geometry.shape.Shape`: the shapes an
        offspring's parts first came from (``meta.source``).
    """

    def __init__(self, shape, graph=None, sources=None):
        self.shape = shape
        self.sources = sources or {}
        self._graph = graph

    @cached_property
    def present(self) -> list:
        """The parts that have faces, in the shape's order."""
        return [p for p in self.shape.parts if (self.shape.face_part == p.id).any()]

    @cached_property
    def part(self) -> dict:
        """Part id -> part."""
        return {p.id: p for p in self.present}

    @cached_property
    def boxes(self) -> dict:
        """Part id -> ``(lo, hi)``, each ``(3,) float``."""
        out = {}
        for p in self.present:
            v = self.shape.vertices[np.unique(self.shape.faces[self.shape.face_part == p.id])]
            out[p.id] = (v.min(axis=0), v.max(axis=0))
        return out

    @cached_property
    def bounds(self):
        """The whole shape's ``(lo, hi)``."""
        return self.shape.vertices.min(axis=0), self.shape.vertices.max(axis=0)

    @cached_property
    def diagonal(self) -> float:
        """The shape's box diagonal."""
        lo, hi = self.bounds
        return float(np.linalg.norm(hi - lo)) or 1.0

    @cached_property
    def gap(self) -> float:
        """Boxes closer than this touch (1% of the box diagonal, the contacts' threshold)."""
        return 0.01 * self.diagonal

    @cached_property
    def metres(self) -> float:
        """Metres per unit (:func:`fame.geometry.units.metres_per_unit`)."""
        from ..geometry.units import metres_per_unit

        return metres_per_unit(self.shape)

    @cached_property
    def origins(self) -> dict:
        """Part id -> the id of the original shape it first came from."""
        from ..geometry.compose import source

        return {p.id: source(p, self.shape.id)["shape"] for p in self.present}

    @cached_property
    def ground_z(self) -> float:
        """Below this height a vertex touches the ground."""
        lo, hi = self.bounds
        return float(lo[2] + GROUND_SHARE * (hi[2] - lo[2]))

    @cached_property
    def grounded(self) -> dict:
        """Part id -> ``(k, 2) float``: its vertices that touch the ground (x, y)."""
        out = {}
        for p in self.present:
            v = self.shape.vertices[np.unique(self.shape.faces[self.shape.face_part == p.id])]
            low = v[v[:, 2] <= self.ground_z]
            if len(low):
                out[p.id] = low[:, :2]
        return out

    @cached_property
    def graph(self):
        """The relation graph over the present parts (``networkx.Graph``)."""
        import networkx as nx

        if self._graph is not None:
            g = nx.Graph()
            g.add_nodes_from(self.part)
            g.add_edges_from((a, b) for a, b in self._graph.edges
                             if a in self.part and b in self.part)
            return g
        g = nx.Graph()
        g.add_nodes_from(self.part)
        ids = list(self.part)
        for i, a in enumerate(ids):
            for b in ids[i + 1:]:
                if self.box_gap(a, b) <= self.gap:
                    g.add_edge(a, b)
        return g

    @cached_property
    def source_parts(self) -> dict:
        """Part id -> its part id in the original shape it came from."""
        from ..geometry.compose import source

        return {p.id: source(p, self.shape.id)["part"] for p in self.present}

    def source_view(self, origin: str):
        """The :class:`View` of original shape ``origin`` (this one where it is its own
        origin), or ``None`` where it is not among the sources."""
        if origin == self.shape.id:
            return self
        if origin not in self.sources:
            return None
        cache = self.__dict__.setdefault("_source_views", {})
        if origin not in cache:
            cache[origin] = View(self.sources[origin])
        return cache[origin]

    def in_source(self, pid: int):
        """``(source View, part id there)`` of part ``pid``, or ``None`` where it is of this
        shape's own origin, its original is not among the sources, or has no such part."""
        source = self.source_view(self.origins[pid])
        part = self.source_parts[pid]
        if source is None or source is self or part not in source.boxes:
            return None
        return source, part

    def whole_seat(self, seats) -> list:
        """The ``sitting`` parts ``seats`` with those that make one seat with them: slats
        whose tops lie within :data:`fame.sense.spaces.SLAT_GAP` of each other's, side by
        side within it (a bench's seat slats, of which its back meets one)."""
        from .spaces import SLAT_GAP

        gap = SLAT_GAP / self.metres
        sitting = [p for p in self.boxes if self.label(p) == "sitting"]
        out, todo = set(seats), list(seats)
        while todo:
            alo, ahi = self.boxes[todo.pop()]
            for q in sitting:
                blo, bhi = self.boxes[q]
                apart = np.maximum(0.0, np.maximum(alo[:2] - bhi[:2], blo[:2] - ahi[:2]))
                if q not in out and abs(ahi[2] - bhi[2]) <= gap and np.all(apart <= gap):
                    out.add(q)
                    todo.append(q)
        return sorted(out)

    def box_gap(self, a: int, b: int) -> float:
        """The distance between the boxes of parts ``a`` and ``b`` (0 where they meet)."""
        (la, ha), (lb, hb) = self.boxes[a], self.boxes[b]
        d = np.maximum(0.0, np.maximum(la - hb, lb - ha))
        return float(np.linalg.norm(d))

    def label(self, pid: int):
        """The label of part ``pid`` (``None`` where unlabelled)."""
        return self.part[pid].label

    def describe(self, pid: int) -> str:
        """``part 7 (leg, support, of chair_0003)``: a part as a reason names it."""
        p = self.part[pid]
        bits = [b for b in (p.name, p.label) if b]
        origin = self.origins[pid]
        return f"part {pid} ({', '.join(bits + [f'of {origin}'])})"
