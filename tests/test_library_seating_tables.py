"""Category-specific tests of the procedural chairs, stools, benches, sofas, beds, cribs,
tables and desks, and of their building blocks; the checks every kind passes are in
``test_library.py``."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from fame.library import furniture_parts as fp
from fame.library import generate

KINDS = ("chair", "stool", "bench", "sofa", "bed", "crib", "table", "desk")
SEEDS = range(12)
CASES = [(k, i) for k in KINDS for i in SEEDS]

#: (part names, lowest and highest top height in metres) of the surface a category offers.
SURFACE = {"chair": (("seat",), 0.42, 0.5), "stool": (("seat",), 0.42, 0.8),
           "bench": (("seat", "seat_slat"), 0.42, 0.5), "sofa": (("cushion",), 0.4, 0.5),
           "table": (("top",), 0.72, 0.76), "desk": (("top",), 0.72, 0.76),
           "bed": (("mattress",), 0.25, 0.75), "crib": (("mattress",), 0.35, 0.8)}


@pytest.mark.parametrize("kind,index", CASES)
def test_surface_height(library, kind, index):
    shape = library[kind, index]
    names, low, high = SURFACE[kind]
    tops = [shape.part_mesh(p.id).bounds[1][2] for p in shape.parts
            if p.name in names and p.label in ("sitting", "placement", "lying")]
    assert tops
    assert low <= max(tops) <= high


def test_default_chair_is_classic():
    shape = generate("chair", 11, 0)
    assert shape.meta["variant"] == {"base": "four_legs", "legs": "square",
                                     "stretchers": "side", "back": "slatted", "arms": False}
    names = [p.name for p in shape.parts]
    assert names.count("leg") == 4 and names.count("back_slat") >= 3 and "seat" in names


def test_armchair_with_slatted_back_has_many_parts(library):
    for i in range(1, 80):
        shape = library["chair", i]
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
