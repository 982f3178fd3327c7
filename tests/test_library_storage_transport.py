"""Category-specific tests of the procedural tv benches, shelves, cabinets, baskets, carts,
strollers, coat stands and rocking horses, and of their building blocks; the checks
every kind passes are in ``test_library.py``."""

from __future__ import annotations

import itertools
from collections import defaultdict

import numpy as np
import pytest
import trimesh

from fame.library import cabinet, generate, shelf, tv_bench
from fame.library import storage_parts as sp

KINDS = ("tv_bench", "shelf", "cabinet", "basket", "cart", "stroller", "coat_stand",
         "rocking_horse")
SEEDS = range(12)
CASES = [(k, i) for k in KINDS for i in SEEDS]

#: The board-built storage kinds, and how many of their shapes (library seed 0)
#: the variant checks draw: enough to meet every form, type and layout.
STORAGE = ("cabinet", "shelf", "tv_bench")
VARIETY = range(60)

#: Labels every shape of a kind has (cabinets and tv benches with handles also
#: have ``grasping``: see :func:`test_handles_follow_the_variant`).
REQUIRED = {"tv_bench": {"placement", "support"}, "shelf": {"placement", "support"},
            "cabinet": {"storage", "placement", "support"},
            "basket": {"storage"}, "cart": {"rolling", "grasping"},
            "stroller": {"rolling", "grasping"}, "coat_stand": {"hanging", "support"},
            "rocking_horse": {"sitting", "grasping", "rocking"}}

#: Bounding box (lowest, highest) of (width, depth, height) in metres.
SIZE = {"tv_bench": ((0.9, 0.3, 0.3), (2.3, 0.55, 0.6)),
        "shelf": ((0.25, 0.25, 0.25), (2.05, 0.55, 2.2)),
        "cabinet": ((0.3, 0.28, 0.3), (2.05, 0.7, 2.2)),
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
    if kind == "shelf" and v["type"] in ("bookcase", "tower"):
        columns = count["bottom"]
        assert 0 <= v["boards"] <= 6 and count["shelf_board"] == v["boards"] * columns
        assert columns == (1 if v.get("dividers", "none") != "columns" else count["divider"] + 1)
    if kind == "shelf" and v["type"] == "grid":
        assert count["shelf_board"] == v["rows"] - 1 == v["boards"]
        assert count["divider"] == (v["rows"] if v["cols"] > 1 else 0)
    if kind == "cabinet" and v["front"] == "drawers":
        assert v["columns"] <= count["drawer"] <= 6 * v["columns"]
    if kind == "cabinet" and v["form"] != "chest":
        assert count["divider"] >= v["columns"] - 1 and count["bottom"] == v["columns"]
    if kind == "tv_bench" and v["layout"] != "frame":
        assert count["divider"] == len(v["cells"]) - 1 + v["cells"].count("drawer_open")
        assert count["bottom"] == len(v["cells"])
    if kind in STORAGE:
        assert len(shape.parts) <= 20
    if kind == "coat_stand" and v["type"] == "pole":
        assert 3 * v["rows"] <= count["hook"] <= 6 * v["rows"]
    if kind == "basket":
        assert count["handle"] == {"none": 0, "arch": 1, "side": 2}[v["handles"]]
    if kind in ("cart", "stroller"):
        expected = {"casters4": 4, "axle_casters": 4, "tricycle": 3, 3: 3, 4: 4}[v["wheels"]]
        assert count["wheel"] == expected


@pytest.fixture(scope="module")
def storage():
    """The first :data:`VARIETY` shapes of every :data:`STORAGE` kind, drawn once."""
    return {kind: [generate(kind, 0, i) for i in VARIETY] for kind in STORAGE}


def _names(shape, *names):
    """The parts of ``shape`` with one of ``names``."""
    return [p for p in shape.parts if p.name in names]


def _bounds(shape, parts):
    """Bounding box ``(lo, hi)`` of some parts of ``shape``."""
    pts = np.concatenate([shape.part_mesh(p.id).vertices for p in parts])
    return pts.min(0), pts.max(0)


def _variants(shapes, axis):
    return {s.meta["variant"].get(axis) for s in shapes}


@pytest.mark.parametrize("kind", ["cabinet", "tv_bench"])
def test_handles_follow_the_variant(storage, kind):
    for shape in storage[kind]:
        v = shape.meta["variant"]
        handles = _names(shape, "handle")
        grasping = [p for p in shape.parts if p.label == "grasping"]
        assert grasping == handles, shape.id
        fronts = len(_names(shape, "drawer", "door"))
        if v["handles"] == "none":
            assert not handles, shape.id
        elif v.get("form") == "chest":
            assert len(handles) == 2 and handles[0].symmetry == handles[1].symmetry
        else:
            assert len(handles) == fronts > 0, shape.id
    assert _variants(storage[kind], "handles") == set(sp.HANDLE_STYLES)


def _ranges(kind, v):
    """Documented (height, width, depth) ranges of a shape's variant."""
    if kind == "cabinet":
        cols = v.get("columns", 1)
        return cabinet.HEIGHT[v["form"]], cabinet.WIDTH[v["form"], cols], cabinet.DEPTH[v["form"]]
    if kind == "shelf":
        return shelf.SIZES[v["type"]]
    return tv_bench.HEIGHT, tv_bench.WIDTH, tv_bench.DEPTH


@pytest.mark.parametrize("kind", STORAGE)
def test_sizes_lie_in_the_documented_ranges(storage, kind):
    for shape in storage[kind]:
        v = shape.meta["variant"]
        (h_lo, h_hi), (w_lo, w_hi), (d_lo, d_hi) = _ranges(kind, v)
        lo, hi = _bounds(shape, [p for p in shape.parts if p.name != "handle"])
        w, d, h = hi - lo
        assert h_lo - 1e-9 <= h <= h_hi + 1e-9, (shape.id, h)
        assert w_lo - 1e-9 <= w <= w_hi + 0.06, (shape.id, w)  # tops overhang the sides
        assert d_lo - 1e-9 <= d <= d_hi + 0.03, (shape.id, d)  # and the front
    axis = {"cabinet": "form", "shelf": "type", "tv_bench": "layout"}[kind]
    every = {"cabinet": cabinet.FORMS, "shelf": shelf.TYPES, "tv_bench": tv_bench.LAYOUTS}[kind]
    assert _variants(storage[kind], axis) == set(every)


@pytest.mark.parametrize("kind", STORAGE)
def test_proportions_follow_the_form(storage, kind):
    for shape in storage[kind]:
        v = shape.meta["variant"]
        w, _, h = np.ptp(shape.vertices, axis=0)
        form = v.get("form") or v.get("type") or "tv_bench"
        if form in ("tall", "tower"):
            assert h >= 1.4 and h / w >= 2.1, shape.id
        if form == "wardrobe":
            assert h >= 1.8, shape.id
        if form in ("sideboard", "low", "tv_bench"):
            assert w / h >= 1.3, shape.id


@pytest.mark.parametrize("kind", STORAGE)
def test_the_base_stands_on_the_floor(storage, kind):
    for shape in storage[kind]:
        v = shape.meta["variant"]
        support = [p for p in shape.parts if p.label == "support"]
        lows = [shape.part_mesh(p.id).bounds[0][2] for p in support]
        assert np.allclose(lows, 0.0, atol=1e-9), shape.id
        names = {p.name for p in support}
        base = v.get("base")
        if base == "floor":
            assert names == {"side_panel"}, shape.id
        elif base == "legs":
            assert names <= {"leg", "post"} and len(support) == 4, shape.id
        elif base in ("plinth", "kick"):
            assert "base" in names and len(_names(shape, "base")) == 1, shape.id
    if kind != "shelf":
        assert {"floor", "plinth", "legs"} <= _variants(storage[kind], "base")


def test_cube_grids_have_square_compartments(storage):
    grids = [s for s in storage["shelf"] if s.meta["variant"]["type"] == "grid"]
    assert len(grids) >= 5
    for shape in grids:
        v = shape.meta["variant"]
        boards = _names(shape, "bottom", "shelf_board")
        floors = sorted(shape.part_mesh(p.id).bounds[1][2] for p in boards)
        ceilings = sorted(shape.part_mesh(p.id).bounds[0][2]
                          for p in _names(shape, "shelf_board", "top"))
        assert len(floors) == len(ceilings) == v["rows"]
        lo, hi = _bounds(shape, _names(shape, "bottom"))
        cells, t = [1] * v["rows"], 0.0  # compartments per row, divider thickness
        for p in _names(shape, "divider"):
            mesh = shape.part_mesh(p.id)
            row = int(np.argmin(np.abs(np.array(floors) - mesh.bounds[0][2])))
            assert np.isclose(mesh.bounds[0][2], floors[row])
            assert np.isclose(mesh.bounds[1][2], ceilings[row])
            pieces = mesh.split(only_watertight=False)
            cells[row] += len(pieces)
            t = np.ptp(pieces[0].vertices[:, 0])
        assert cells == [v["cols"]] * v["rows"], shape.id
        cell_w = (hi[0] - lo[0] - (v["cols"] - 1) * t) / v["cols"]
        cell_h = ceilings[0] - floors[0]
        assert np.isclose(cell_w, cell_h) and shelf.CELL[0] - 1e-9 <= cell_h <= shelf.CELL[1]
        assert np.allclose(np.diff(floors), np.diff(ceilings))
    assert max(s.meta["variant"]["cols"] for s in grids) >= 3
    assert max(s.meta["variant"]["rows"] for s in grids) >= 3


def test_chests_are_closed_boxes_under_a_lid(storage):
    chests = [s for s in storage["cabinet"] if s.meta["variant"]["form"] == "chest"]
    assert chests
    for shape in chests:
        walls = _names(shape, "side_panel")
        (lid,), (bottom,) = _names(shape, "top"), _names(shape, "bottom")
        assert len(walls) == 4 and lid.label == "placement" and bottom.label == "storage"
        w_lo, w_hi = _bounds(shape, walls)
        l_lo, l_hi = _bounds(shape, [lid])
        b_lo, b_hi = _bounds(shape, [bottom])
        assert np.all(l_lo[:2] <= w_lo[:2] + 1e-9) and np.all(l_hi[:2] >= w_hi[:2] - 1e-9)
        assert np.isclose(l_lo[2], w_hi[2]) and np.isclose(l_hi[2], shape.vertices[:, 2].max())
        assert np.all(b_lo[:2] > w_lo[:2]) and np.all(b_hi[:2] < w_hi[:2])
        assert np.isclose(b_lo[2], w_lo[2])


def test_open_top_cabinets_have_an_open_bay_over_doors(storage):
    tops = [s for s in storage["cabinet"] if s.meta["variant"]["front"] == "open_top"]
    assert tops
    for shape in tops:
        doors = _names(shape, "door")
        door_top = _bounds(shape, doors)[1][2]
        front = shape.vertices[:, 1].min()
        bays = [p for p in _names(shape, "shelf_board")
                if shape.part_mesh(p.id).bounds[0][2] >= door_top]
        assert doors and bays, shape.id
        for p in bays:  # open to the front, a bay inside the case: storage
            assert p.label == "storage"
            assert shape.part_mesh(p.id).bounds[0][1] - front < 0.05


def test_tv_bench_frames_stand_on_four_corner_legs(storage):
    frames = [s for s in storage["tv_bench"] if s.meta["variant"]["layout"] == "frame"]
    assert frames
    for shape in frames:
        legs = _names(shape, "leg")
        assert len(legs) == 4 and {p.label for p in legs} == {"support"}
        (top,) = _names(shape, "top")
        t_lo, _ = _bounds(shape, [top])
        assert all(np.isclose(shape.part_mesh(p.id).bounds[1][2], t_lo[2]) for p in legs)
        assert not _names(shape, "side_panel", "door", "drawer", "handle")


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
