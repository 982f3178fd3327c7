"""Tests of the procedural chairs, stools, benches, sofas, beds, cribs, tables and desks."""

from __future__ import annotations

from collections import defaultdict

import networkx as nx
import numpy as np
import pytest
import trimesh
from library_checks import deep_overlaps, touch_graph

from fame.library import furniture_parts as fp
from fame.library import generate
from fame.shape import load_shape, save_shape
from fame.vocab import CATEGORY_PART_NAMES

KINDS = ("chair", "stool", "bench", "sofa", "bed", "crib", "table", "desk")
SEEDS = range(12)
TOUCH = 0.003

#: Allowed labels of every part name, per category.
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
              "arm_support": {None}},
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
}

#: (part names, lowest and highest top height in metres) of the surface a category offers.
SURFACE = {"chair": (("seat",), 0.42, 0.5), "stool": (("seat",), 0.42, 0.8),
           "bench": (("seat", "seat_slat"), 0.42, 0.5), "sofa": (("cushion",), 0.4, 0.5),
           "table": (("top",), 0.72, 0.76), "desk": (("top",), 0.72, 0.76),
           "bed": (("mattress",), 0.25, 0.75), "crib": (("mattress",), 0.35, 0.8)}

CASES = [(k, i) for k in KINDS for i in SEEDS]


@pytest.fixture(scope="module")
def shapes():
    """Every shape of the test library, drawn once."""
    return {(k, i): generate(k, 0, i) for k, i in CASES}


@pytest.mark.parametrize("kind,index", CASES)
def test_round_trip(tmp_path, shapes, kind, index):
    shape = shapes[kind, index]
    path = tmp_path / f"{shape.id}.json"
    save_shape(shape, path)
    back = load_shape(path)
    assert back.categories == [kind]
    assert [p.to_json() for p in back.parts] == [p.to_json() for p in shape.parts]
    assert np.array_equal(back.vertices, shape.vertices)
    assert np.array_equal(back.face_part, shape.face_part)
    assert back.meta["variant"] == shape.meta["variant"]


@pytest.mark.parametrize("kind,index", CASES)
def test_placement_and_parts(shapes, kind, index):
    shape = shapes[kind, index]
    lo, hi = shape.vertices.min(0), shape.vertices.max(0)
    assert abs(lo[2]) < 1e-9
    assert np.allclose((lo[:2] + hi[:2]) / 2, 0.0, atol=1e-9)
    assert len(shape.faces) < 20000
    assert [p.id for p in shape.parts] == list(range(len(shape.parts)))
    for p in shape.parts:
        mesh = shape.part_mesh(p.id)
        assert mesh.is_watertight, (p.id, p.name)
        assert mesh.volume > 0, (p.id, p.name)
        assert np.ptp(mesh.vertices, axis=0).min() >= 0.01 - 1e-9, (p.id, p.name)
        assert p.name in CATEGORY_PART_NAMES[kind]
        assert p.label in LABELS[kind][p.name], (p.name, p.label)
        assert not p.meta


@pytest.mark.parametrize("kind,index", CASES)
def test_symmetry_groups(shapes, kind, index):
    groups = defaultdict(list)
    for p in shapes[kind, index].parts:
        if p.symmetry is not None:
            groups[p.symmetry].append(p)
    for name, members in groups.items():
        assert len(members) >= 2, name
        assert len({(p.name, p.label) for p in members}) == 1, name


@pytest.mark.parametrize("kind,index", CASES)
def test_parts_touch_without_piercing(shapes, kind, index):
    shape = shapes[kind, index]
    graph = touch_graph(shape)
    assert nx.is_connected(graph), [sorted(c) for c in nx.connected_components(graph)]
    assert deep_overlaps(shape) == []


@pytest.mark.parametrize("kind,index", CASES)
def test_surface_height(shapes, kind, index):
    shape = shapes[kind, index]
    names, low, high = SURFACE[kind]
    tops = [shape.part_mesh(p.id).bounds[1][2] for p in shape.parts
            if p.name in names and p.label in ("sitting", "placement", "lying")]
    assert tops
    assert low <= max(tops) <= high


@pytest.mark.parametrize("kind", KINDS)
def test_structure_varies(kind):
    seen = defaultdict(set)
    for i in range(40):
        for axis, value in generate(kind, 3, i).meta["variant"].items():
            seen[axis].add(value)
    assert len(seen) >= 2
    for axis, values in seen.items():
        assert len(values) > 1, axis


@pytest.mark.parametrize("kind", KINDS)
def test_deterministic(kind):
    a, b = generate(kind, 5, 2), generate(kind, 5, 2)
    assert np.array_equal(a.vertices, b.vertices)
    assert [p.to_json() for p in a.parts] == [p.to_json() for p in b.parts]
    assert not np.array_equal(a.vertices, generate(kind, 5, 3).vertices)


def test_default_chair_is_classic():
    shape = generate("chair", 11, 0)
    assert shape.meta["variant"] == {"base": "four_legs", "legs": "square",
                                     "stretchers": "side", "back": "slatted", "arms": False}
    names = [p.name for p in shape.parts]
    assert names.count("leg") == 4 and names.count("back_slat") >= 3 and "seat" in names


def test_armchair_with_slatted_back_has_many_parts():
    for i in range(1, 80):
        shape = generate("chair", 0, i)
        v = shape.meta["variant"]
        if v["base"] == "four_legs" and v["arms"] and v["back"] == "slatted":
            assert len(shape.parts) >= 10
            return
    pytest.fail("no four-legged armchair with a slatted back in 80 draws")


def test_desk_drawers_have_handles():
    for i in range(30):
        shape = generate("desk", 1, i)
        names = [p.name for p in shape.parts]
        assert names.count("drawer") == names.count("handle")
        assert names.count("drawer") >= shape.meta["variant"]["drawers"]


def test_four_legs_order_and_height():
    legs = fp.four_legs(0.2, 0.1, 0.0, 0.4, 0.04)
    centres = [m.bounds.mean(axis=0) for m in legs]
    expected = [(-0.2, -0.1), (0.2, -0.1), (-0.2, 0.1), (0.2, 0.1)]
    assert np.allclose([c[:2] for c in centres], expected)
    assert all(np.isclose(m.bounds[0][2], 0.0) and np.isclose(m.bounds[1][2], 0.4) for m in legs)


def test_slatted_panel_spacing():
    slats = fp.slatted_panel((0, 0, 0), (1.0, 0.02, 0.5), 4, 0.1, "x")
    lows = sorted(m.bounds[0][0] for m in slats)
    assert np.allclose(lows, [0.12, 0.34, 0.56, 0.78])
    flush = fp.slatted_panel((0, 0, 0), (0.02, 0.5, 1.0), 3, 0.1, "z", end_gaps=False)
    assert np.isclose(min(m.bounds[0][2] for m in flush), 0.0)
    assert np.isclose(max(m.bounds[1][2] for m in flush), 1.0)


@pytest.mark.parametrize("style", ["bar", "knob"])
def test_drawer_with_handle_touches_front(style):
    drawer, handle = fp.drawer_with_handle((-0.2, -0.3, 0.1), (0.2, 0.2, 0.3), style)
    assert drawer.is_watertight and handle.is_watertight
    assert np.isclose(handle.bounds[1][1], -0.3)
    assert handle.bounds[0][1] < -0.3 - 0.02
    assert -0.2 < handle.bounds[0][0] and handle.bounds[1][0] < 0.2


def test_drawer_unit_fills_its_box():
    carcass, drawers, handles = fp.drawer_unit((0, 0, 0), (0.4, 0.5, 0.7), 3)
    assert len(drawers) == len(handles) == 3
    assert np.allclose(carcass.bounds, [(0, 0, 0), (0.4, 0.5, 0.7)])
    zs = [d.bounds[:, 2] for d in drawers]
    assert all(a[1] < b[0] for a, b in zip(zs, zs[1:]))


def test_block_on_rocker_rests_on_the_curve():
    radius, thick = 1.0, 0.04
    block = fp.block_on_rocker((-0.02, 0.18), (0.02, 0.22), 0.4, "y", radius, thick)
    rock = fp.rocker("y", 0.0, radius, 0.4, thick, 0.04)
    bottom = block.vertices[block.vertices[:, 2] < 0.3]
    _, dist, _ = trimesh.proximity.closest_point(rock, bottom)
    assert dist.max() < fp.SINK + 1e-3


def test_part_list_rejects_foreign_names():
    parts = fp.PartList("chair")
    with pytest.raises(ValueError):
        parts.add("mattress", "lying", fp.leg(0, 0, 0, 1, 0.1))
