"""Category-specific tests of the procedural tv benches, shelves, cabinets, baskets, carts,
strollers, coat stands and rocking horses, and of their building blocks; the checks
every kind passes are in ``test_library.py``."""

from __future__ import annotations

import itertools
from collections import defaultdict

import numpy as np
import pytest
import trimesh

from fame.library import generate
from fame.library import storage_parts as sp

KINDS = ("tv_bench", "shelf", "cabinet", "basket", "cart", "stroller", "coat_stand",
         "rocking_horse")
SEEDS = range(12)
CASES = [(k, i) for k in KINDS for i in SEEDS]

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


@pytest.mark.parametrize("kind,index", CASES)
def test_size_and_required_labels(library, kind, index):
    shape = library[kind, index]
    extent = np.ptp(shape.vertices, axis=0)
    small, big = SIZE[kind]
    assert np.all(extent >= np.array(small) - 1e-9) and np.all(extent <= big), extent
    assert REQUIRED[kind] <= {p.label for p in shape.parts}


@pytest.mark.parametrize("kind,index", [c for c in CASES if c[0] in ("cart", "stroller")])
def test_wheels_roll_on_the_floor(library, kind, index):
    shape = library[kind, index]
    graph = library.touch_graph(kind, index)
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
def test_rocking_horse_rocks(library, index):
    shape = library["rocking_horse", index]
    rockers = [p for p in shape.parts if p.name == "rocker"]
    assert len(rockers) == 2 and rockers[0].symmetry == rockers[1].symmetry
    assert all(abs(shape.part_mesh(p.id).bounds[0][2]) < 1e-9 for p in rockers)
    assert all(shape.part_mesh(p.id).bounds[0][2] > 0.01 for p in shape.parts
               if p.name != "rocker")
    assert 1 <= sum(p.name == "handle" for p in shape.parts) <= 2


@pytest.mark.parametrize("kind,index", CASES)
def test_counts_follow_the_variant(library, kind, index):
    shape = library[kind, index]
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
    for (_, b), (c, _) in itertools.pairwise(columns):
        assert np.isclose(c - b, case.t)
