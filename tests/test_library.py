"""Checks every kind of the procedural library must pass.

Save/load round trip, placement on the floor, closed parts with names and labels
from the vocabulary, symmetry groups, parts that touch without piercing,
determinism and varied structure. The category-specific checks are in
``test_library_seating_tables.py`` and ``test_library_storage_transport.py``.
"""

from __future__ import annotations

from collections import defaultdict

import networkx as nx
import numpy as np
import pytest
from library_checks import deep_overlaps

from fame.library import KINDS, generate
from fame.geometry.shape import load_shape, save_shape
from fame.vocab import CATEGORY_PART_NAMES, UNCATEGORISED

SEEDS = range(12)
CASES = [(k, i) for k in KINDS for i in SEEDS]

#: Allowed labels of every part name, per kind.
LABELS = {
    "chair": {"seat": {"sitting"}, "back": {"leaning"}, "back_slat": {"leaning"},
              "leg": {"support"}, "sled": {"support"}, "column": {"support"},
              "star_leg": {"support"}, "wheel": {"rolling"}, "rocker": {"rocking"},
              "back_frame": {None}, "rail": {None}, "arm": {None}, "arm_support": {None},
              "stretcher": {None}},
    "stool": {"seat": {"sitting"}, "leg": {"support"}, "column": {"support"},
              "base": {"support"}, "ring": {None}, "stretcher": {None}, "footrest": {None}},
    "bench": {"seat": {"sitting"}, "seat_slat": {"sitting"}, "back": {"leaning"},
              "back_slat": {"leaning"}, "leg": {"support"}, "side_panel": {"support"},
              "rail": {None}, "stretcher": {None}, "back_frame": {None}, "arm": {None},
              "arm_support": {None}, "shelf_board": {"placement"}},
    "sofa": {"cushion": {"sitting", "leaning"}, "back": {"leaning"}, "leg": {"support"},
             "base": {"support", None}, "arm": {None}},
    "bed": {"mattress": {"lying"}, "leg": {"support"}, "frame": {"support", None},
            "rail": {None}, "slat": {None}, "headboard": {None}, "footboard": {None},
            "pillow": {None}},
    "crib": {"mattress": {"lying"}, "post": {"support"}, "wheel": {"rolling"},
             "rocker": {"rocking"}, "base": {None}, "rail": {None}, "bar": {None},
             "side_panel": {None}},
    "table": {"top": {"placement"}, "shelf_board": {"placement"}, "leg": {"support"},
              "column": {"support"}, "base": {"support"}, "side_panel": {"support"},
              "apron": {None}, "stretcher": {None}},
    "desk": {"top": {"placement"}, "leg": {"support"}, "drawer_unit": {"support"},
             "side_panel": {"support"}, "drawer": {"storage"}, "handle": {"grasping"},
             "back_panel": {None}, "apron": {None}},
    "tv_bench": {"top": {"placement"}, "shelf_board": {"placement", "storage"},
                 "bottom": {"placement", "storage", None}, "drawer": {"storage"},
                 "handle": {"grasping"}, "door": {None}, "side_panel": {"support", None},
                 "leg": {"support"}, "base": {"support"}, "back_panel": {None},
                 "divider": {None}},
    "shelf": {"top": {"placement"}, "bottom": {"placement"}, "shelf_board": {"placement"},
              "side_panel": {"support", None}, "post": {"support"}, "leg": {"support"},
              "base": {"support"}, "back_panel": {None}, "divider": {None}},
    "cabinet": {"top": {"placement"}, "shelf_board": {"storage"}, "bottom": {"storage", None},
                "drawer": {"storage"}, "handle": {"grasping"}, "door": {None},
                "side_panel": {"support", None}, "leg": {"support"}, "base": {"support"},
                "back_panel": {None}, "divider": {None}},
    "basket": {"basket": {"storage"}, "bottom": {"storage"}, "wall": {"storage"},
               "handle": {"grasping"}, "foot": {"support"}, "rim": {None}},
    "cart": {"basket": {"storage"}, "shelf_board": {"placement"}, "handle": {"grasping"},
             "wheel": {"rolling"}, "hook": {"hanging"}, "axle": {None}, "frame": {None},
             "post": {None}},
    "stroller": {"seat": {"sitting"}, "back": {"leaning"}, "bassinet": {"lying"},
                 "basket": {"storage"}, "handle": {"grasping"}, "wheel": {"rolling"},
                 "axle": {None}, "frame": {None}, "canopy": {None}, "footrest": {None}},
    "coat_stand": {"hook": {"hanging"}, "shelf_board": {"placement"}, "base": {"support"},
                   "leg": {"support"}, "pole": {None}, "rail": {None}, "top": {None}},
    "rocking_horse": {"seat": {"sitting"}, "handle": {"grasping"}, "rocker": {"rocking"},
                      "body": {None}, "neck": {None}, "head": {None}, "leg": {None},
                      "tail": {None}, "footrest": {None}},
}

#: Least extent of a part along any axis (metres); a cart's hooks are rods of
#: radius 5 mm, 9.5 mm across the flats of their ten sides.
MIN_EXTENT = defaultdict(lambda: 0.01 - 1e-9, cart=0.0095)


def _hashable(value):
    """A variant value as a hashable key equal for equal values (lists become tuples)."""
    if isinstance(value, (list, tuple)):
        return tuple(_hashable(v) for v in value)
    return value


def test_label_table_covers_every_kind():
    assert set(LABELS) == set(KINDS)
    for kind, names in LABELS.items():
        assert set(names) <= set(CATEGORY_PART_NAMES[kind]), kind


@pytest.mark.parametrize("kind,index", CASES)
def test_round_trip(tmp_path, library, kind, index):
    shape = library[kind, index]
    path = tmp_path / f"{shape.id}.json"
    save_shape(shape, path)
    back = load_shape(path)
    assert back.id == shape.id == f"{kind}_{index:04d}"
    assert back.categories == ([] if kind in UNCATEGORISED else [kind])
    assert np.array_equal(back.vertices, shape.vertices)
    assert np.array_equal(back.faces, shape.faces)
    assert np.array_equal(back.face_part, shape.face_part)
    assert [p.to_json() for p in back.parts] == [p.to_json() for p in shape.parts]
    assert back.meta["variant"] == shape.meta["variant"]


@pytest.mark.parametrize("kind,index", CASES)
def test_placement_and_parts(library, kind, index):
    shape = library[kind, index]
    lo, hi = shape.vertices.min(0), shape.vertices.max(0)
    assert abs(lo[2]) < 1e-9
    assert np.allclose((lo[:2] + hi[:2]) / 2, 0.0, atol=1e-9)
    assert len(shape.faces) < 20000
    assert [p.id for p in shape.parts] == list(range(len(shape.parts)))
    for p in shape.parts:
        mesh = shape.part_mesh(p.id)
        assert mesh.is_watertight, (p.id, p.name)
        assert mesh.is_winding_consistent and mesh.volume > 0, (p.id, p.name)
        assert np.ptp(mesh.vertices, axis=0).min() >= MIN_EXTENT[kind], (p.id, p.name)
        assert p.name in CATEGORY_PART_NAMES[kind]
        assert p.label in LABELS[kind][p.name], (p.name, p.label)
        assert not p.meta


@pytest.mark.parametrize("kind,index", CASES)
def test_symmetry_groups(library, kind, index):
    groups = defaultdict(list)
    for p in library[kind, index].parts:
        if p.symmetry is not None:
            groups[p.symmetry].append(p)
    for name, members in groups.items():
        assert len(members) >= 2, name
        assert len({(p.name, p.label) for p in members}) == 1, name


@pytest.mark.parametrize("kind,index", CASES)
def test_parts_touch_without_piercing(library, kind, index):
    graph = library.touch_graph(kind, index)
    assert nx.is_connected(graph), [sorted(c) for c in nx.connected_components(graph)]
    assert deep_overlaps(library[kind, index]) == []


@pytest.mark.parametrize("kind", KINDS)
def test_structure_varies(kind):
    seen = defaultdict(set)
    for i in range(40):
        for axis, value in generate(kind, 3, i).meta["variant"].items():
            seen[axis].add(_hashable(value))
    assert len(seen) >= 2
    for axis, values in seen.items():
        assert len(values) > 1, axis


@pytest.mark.parametrize("kind", KINDS)
def test_deterministic(kind):
    a, b = generate(kind, 5, 2), generate(kind, 5, 2)
    assert np.array_equal(a.vertices, b.vertices)
    assert [p.to_json() for p in a.parts] == [p.to_json() for p in b.parts]
    assert not np.array_equal(a.vertices, generate(kind, 5, 3).vertices)
