"""Tests of the procedural tv benches, shelves, cabinets, baskets, carts, strollers,
coat stands and rocking horses, and of their building blocks."""

from __future__ import annotations

import itertools
from collections import defaultdict

import networkx as nx
import numpy as np
import pytest
import trimesh
from library_checks import TOUCH, deep_overlaps, dense_points

from fame.library import generate
from fame.library import storage_parts as sp
from fame.shape import load_shape, save_shape
from fame.vocab import CATEGORY_PART_NAMES

KINDS = ("tv_bench", "shelf", "cabinet", "basket", "cart", "stroller", "coat_stand",
         "rocking_horse")
SEEDS = range(12)
CASES = [(k, i) for k in KINDS for i in SEEDS]

#: Allowed labels of every part name, per kind.
LABELS = {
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

#: Labels every shape of a kind has.
REQUIRED = {"tv_bench": {"placement", "support"}, "shelf": {"placement", "support"},
            "cabinet": {"storage", "placement", "support", "grasping"},
            "basket": {"storage"}, "cart": {"rolling", "grasping"},
            "stroller": {"rolling", "grasping"}, "coat_stand": {"hanging", "support"},
            "rocking_horse": {"sitting", "grasping", "rocking"}}

#: Bounding box (lowest, highest) of (width, depth, height) in metres.
SIZE = {"tv_bench": ((1.0, 0.35, 0.35), (1.9, 0.55, 0.6)),
        "shelf": ((0.5, 0.15, 0.45), (1.7, 0.55, 2.3)),
        "cabinet": ((0.4, 0.35, 0.55), (1.3, 0.7, 1.9)),
        "basket": ((0.15, 0.15, 0.12), (0.7, 0.6, 0.8)),
        "cart": ((0.45, 0.55, 0.7), (0.95, 1.3, 1.4)),
        "stroller": ((0.4, 0.6, 0.9), (0.8, 1.3, 1.3)),
        "coat_stand": ((0.2, 0.2, 1.5), (1.6, 0.75, 2.0)),
        "rocking_horse": ((0.1, 0.8, 0.6), (0.6, 1.3, 1.1))}


@pytest.fixture(scope="module")
def shapes():
    """Every shape of the test library, drawn once."""
    return {(k, i): generate(k, 0, i) for k, i in CASES}


def exact_touch_graph(shape, count=2000):
    """Graph of parts closer than TOUCH, by exact point-to-surface distances.

    :func:`library_checks.touch_graph` compares samples with samples, so it can
    miss a handle touching the middle of a large door whose samples lie farther
    apart than its search radius; here the samples of one part near the other
    are measured against the other's surface, in both directions.
    """
    meshes = {pid: shape.part_mesh(pid) for pid in shape.part_ids}
    pts = {pid: dense_points(m, count) for pid, m in meshes.items()}
    g = nx.Graph()
    g.add_nodes_from(shape.part_ids)
    for a, b in itertools.combinations(shape.part_ids, 2):
        lo = np.maximum(meshes[a].bounds[0], meshes[b].bounds[0]) - TOUCH
        hi = np.minimum(meshes[a].bounds[1], meshes[b].bounds[1]) + TOUCH
        if (lo > hi).any():
            continue
        for x, y in ((a, b), (b, a)):
            near = pts[x][((pts[x] >= lo) & (pts[x] <= hi)).all(axis=1)]
            if len(near) and trimesh.proximity.closest_point(meshes[y], near)[1].min() < TOUCH:
                g.add_edge(a, b)
                break
    return g


@pytest.mark.parametrize("kind,index", CASES)
def test_round_trip(shapes, kind, index, tmp_path):
    shape = shapes[kind, index]
    path = tmp_path / f"{shape.id}.json"
    save_shape(shape, path)
    back = load_shape(path)
    assert back.id == shape.id == f"{kind}_{index:04d}"
    assert back.categories == ([] if kind == "rocking_horse" else [kind])
    assert np.array_equal(back.vertices, shape.vertices)
    assert np.array_equal(back.faces, shape.faces)
    assert [p.to_json() for p in back.parts] == [p.to_json() for p in shape.parts]
    assert back.meta["variant"] == shape.meta["variant"]


@pytest.mark.parametrize("kind,index", CASES)
def test_placement_and_parts(shapes, kind, index):
    shape = shapes[kind, index]
    lo, hi = shape.vertices.min(0), shape.vertices.max(0)
    assert abs(lo[2]) < 1e-9
    assert np.allclose((lo[:2] + hi[:2]) / 2, 0.0, atol=1e-9)
    small, big = SIZE[kind]
    assert np.all(hi - lo >= np.array(small) - 1e-9) and np.all(hi - lo <= big), hi - lo
    assert len(shape.faces) < 20000
    assert [p.id for p in shape.parts] == list(range(len(shape.parts)))
    for p in shape.parts:
        mesh = shape.part_mesh(p.id)
        assert mesh.is_watertight, (p.id, p.name)
        assert mesh.is_winding_consistent and mesh.volume > 0, (p.id, p.name)
        assert np.ptp(mesh.vertices, axis=0).min() >= 0.0095, (p.id, p.name)
        assert p.name in CATEGORY_PART_NAMES[kind]
        assert p.label in LABELS[kind][p.name], (p.name, p.label)
        assert not p.meta
    assert REQUIRED[kind] <= {p.label for p in shape.parts}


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
    graph = exact_touch_graph(shape)
    assert nx.is_connected(graph), [sorted(c) for c in nx.connected_components(graph)]
    assert deep_overlaps(shape) == []


@pytest.mark.parametrize("kind,index", [c for c in CASES if c[0] in ("cart", "stroller")])
def test_wheels_roll_on_the_floor(shapes, kind, index):
    shape = shapes[kind, index]
    graph = exact_touch_graph(shape)
    wheels = [p for p in shape.parts if p.name == "wheel"]
    assert 3 <= len(wheels) <= 4
    for w in wheels:
        mesh = shape.part_mesh(w.id)
        assert abs(mesh.bounds[0][2]) < 1e-9
        ext = np.ptp(mesh.vertices, axis=0)
        assert ext[0] < 0.6 * ext[2] and np.isclose(ext[1], ext[2], rtol=0.02)  # axis along x
        holders = {shape.part(n).name for n in graph.neighbors(w.id)}
        assert holders & {"axle", "leg", "frame"}, holders
    assert all(shape.part_mesh(p.id).bounds[0][2] > 0.01 for p in shape.parts
               if p.name != "wheel")


@pytest.mark.parametrize("index", SEEDS)
def test_rocking_horse_rocks(shapes, index):
    shape = shapes["rocking_horse", index]
    rockers = [p for p in shape.parts if p.name == "rocker"]
    assert len(rockers) == 2 and rockers[0].symmetry == rockers[1].symmetry
    assert all(abs(shape.part_mesh(p.id).bounds[0][2]) < 1e-9 for p in rockers)
    assert all(shape.part_mesh(p.id).bounds[0][2] > 0.01 for p in shape.parts
               if p.name != "rocker")
    assert 1 <= sum(p.name == "handle" for p in shape.parts) <= 2


@pytest.mark.parametrize("kind,index", CASES)
def test_counts_follow_the_variant(shapes, kind, index):
    shape = shapes[kind, index]
    v = shape.meta["variant"]
    count = defaultdict(int)
    for p in shape.parts:
        count[p.name] += 1
    if kind == "shelf" and v["type"] == "bookcase":
        assert 3 <= v["boards"] <= 6 and count["shelf_board"] % v["boards"] == 0
    if kind == "cabinet" and v["front"] == "drawers":
        assert 2 * v["columns"] <= count["drawer"] <= 5 * v["columns"]
    if kind in ("cabinet", "tv_bench"):
        assert count["handle"] == count["drawer"] + count["door"]
    if kind == "tv_bench":
        assert count["divider"] == len(v["cells"]) - 1
    if kind == "coat_stand" and v["type"] == "pole":
        assert 3 * v["rows"] <= count["hook"] <= 6 * v["rows"]
    if kind == "basket":
        assert count["handle"] == {"none": 0, "arch": 1, "side": 2}[v["handles"]]
    if kind in ("cart", "stroller"):
        expected = {"casters4": 4, "axle_casters": 4, "tricycle": 3, 3: 3, 4: 4}[v["wheels"]]
        assert count["wheel"] == expected


@pytest.mark.parametrize("kind", KINDS)
def test_structure_varies(kind):
    seen = defaultdict(set)
    for i in range(40):
        for axis, value in generate(kind, 3, i).meta["variant"].items():
            seen[axis].add(str(value))
    assert len(seen) >= 2
    for axis, values in seen.items():
        assert len(values) > 1, axis


@pytest.mark.parametrize("kind", KINDS)
def test_deterministic(kind):
    a, b = generate(kind, 5, 2), generate(kind, 5, 2)
    assert np.array_equal(a.vertices, b.vertices)
    assert [p.to_json() for p in a.parts] == [p.to_json() for p in b.parts]


@pytest.mark.parametrize("seed", [0, 7])
def test_default_parents_are_classic(seed):
    cart = generate("cart", seed, 0)
    assert cart.meta["variant"]["top"] == "wire"
    assert cart.meta["variant"]["wheels"] == "casters4"
    names = [p.name for p in cart.parts]
    assert names.count("basket") == 1 and names.count("wheel") == 4
    assert names.count("handle") == 1 and "shelf_board" in names
    shelf = generate("shelf", seed, 0)
    assert shelf.meta["variant"]["type"] == "bookcase"
    names = [p.name for p in shelf.parts]
    assert names.count("side_panel") == 2 and names.count("back_panel") == 1
    assert names.count("shelf_board") == 4 and "top" in names and "bottom" in names


def test_tube_is_closed_and_capped_square_to_its_ends():
    path = sp.rounded([(0, 0, 0), (0, 0, 0.1), (0.3, 0, 0.1), (0.3, 0, 0)], 0.04)
    assert (np.linalg.norm(np.diff(path, axis=0), axis=1) > 0).all()
    m = sp.tube(path, 0.01)
    assert m.is_watertight and m.is_winding_consistent and m.volume > 0
    ends = m.vertices[np.isclose(m.vertices[:, 2], 0.0)]
    assert len(ends) >= 24  # both caps lie in the plane z = 0
    assert np.isclose(m.bounds[0][2], 0.0) and np.isclose(m.bounds[1][2], 0.11, atol=1e-3)


def test_bent_plate_and_loft_are_closed():
    plate = sp.bent_plate((0, 0, 0.5), "x", 0.2, 0.21, 0.0, 2.2, 0.4)
    assert plate.is_watertight and plate.is_winding_consistent
    assert np.isclose(plate.volume, 0.5 * 2.2 * (0.21 ** 2 - 0.2 ** 2) * 0.4, rtol=0.01)
    ring = np.array([(0, 0), (1, 0), (1, 1), (0, 1)], float)
    prism = sp.loft([np.column_stack([ring, np.zeros(4)]), np.column_stack([ring, np.ones(4)])])
    assert prism.is_watertight and np.isclose(prism.volume, 1.0)


def test_fork_caster_holds_its_wheel_on_the_floor():
    w, fork = sp.fork_caster(0.1, 0.2, 0.05, 0.03, 0.2)
    assert w.is_watertight and fork.is_watertight
    assert np.isclose(w.bounds[0][2], 0.0) and np.isclose(fork.bounds[1][2], 0.2)
    assert np.isclose(fork.bounds[0][0], w.bounds[0][0] - 0.008)
    _, dist, _ = trimesh.proximity.closest_point(fork, w.vertices)
    assert dist.min() < 1e-9


def test_case_columns_fill_the_inner_width():
    case = sp.Case(W=1.2, D=0.4, z0=0.1, H=0.5, t=0.02, back=0.01)
    columns, dividers = sp.split_columns(case, [1, 2, 1])
    assert np.isclose(columns[0][0], -case.x_in) and np.isclose(columns[-1][1], case.x_in)
    widths = [b - a for a, b in columns]
    assert np.isclose(widths[1], 2 * widths[0]) and len(dividers) == 2
    for (a, b), (c, _) in zip(columns, columns[1:]):
        assert np.isclose(c - b, case.t)
