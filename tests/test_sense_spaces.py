"""People-sized spaces and stability in use (:mod:`fame.sense.spaces`).

Library shapes pass every check; shapes built to fail one (a board through a chair's
seated adult, panels round a table's knees, a lifted wheel, a seat far in front of its
legs, a shelf closed at the front) fail it, naming the part to blame.
"""

import json

import numpy as np
import pytest
from shapes import simple_chair, simple_table

from fame.geometry.shape import Part, Shape
from fame.library import generate
from fame.library.primitives import box
from fame.sense import spaces as S


def with_parts(shape, meshes, name="shelf_board", label=None):
    """``shape`` with more parts (boxes or meshes), and their new ids."""
    parts = [Part(p.id, p.name, p.label, p.symmetry, dict(p.meta)) for p in shape.parts]
    old = [shape.part_mesh(p.id) for p in shape.parts]
    new = list(range(max(shape.part_ids) + 1, max(shape.part_ids) + 1 + len(meshes)))
    parts += [Part(pid, name, label) for pid in new]
    return Shape.from_part_meshes(shape.id + "_plus", shape.categories, parts,
                                  old + list(meshes)), new


def moved(shape, pid, shift):
    """``shape`` with part ``pid`` moved by ``shift`` (metres)."""
    meshes = []
    for p in shape.parts:
        mesh = shape.part_mesh(p.id)
        if p.id == pid:
            mesh.apply_translation(shift)
        meshes.append(mesh)
    return Shape.from_part_meshes(shape.id + "_moved", shape.categories, shape.parts, meshes)


def found(findings, check):
    return [f for f in findings if f.check == check]


def failed(findings, check):
    return [f for f in findings if f.check == check and not f.passed]


def part_named(shape, label):
    return next(p.id for p in shape.parts if p.label == label)


@pytest.mark.parametrize("kind, checks", [
    ("chair", {"seated_adult", "loaded_stability"}),
    ("bed", {"lying_adult", "loaded_stability"}),
    ("desk", {"knee_space", "placement_room", "loaded_stability"}),
    ("cart", {"cart_handle", "wheels_on_ground", "loaded_stability"}),
    ("shelf", {"placement_room", "compartment_reach", "loaded_stability"}),
])
def test_library_shapes_pass_every_check(kind, checks):
    for seed, index in ((2, 0), (7, 3)):
        shape = generate(kind, seed, index)
        findings = S.spaces(shape)
        assert checks <= {f.check for f in findings}, (kind, seed, index)
        assert all(f.passed for f in findings), [f.reason for f in findings if not f.passed]
        for f in findings:  # one sentence with its figures, JSON-ready
            assert f.detail and not f.parts
            json.dumps(f.as_dict())


def test_the_checks_that_do_not_apply_return_nothing():
    checks = {f.check for f in S.spaces(generate("shelf", 2, 0))}
    assert not checks & {"seated_adult", "lying_adult", "knee_space", "cart_handle",
                         "wheels_on_ground"}
    assert {f.check for f in S.spaces(generate("coat_stand", 2, 0))} == {"loaded_stability"}


def test_solids_are_cached_and_reused():
    desk = generate("desk", 2, 1)
    solids = {}
    first = S.spaces(desk, solids)
    assert solids and set(solids) <= set(desk.part_ids)
    cached = dict(solids)
    again = S.spaces(desk, solids)
    assert all(solids[k] is cached[k] for k in cached)
    assert [f.as_dict() for f in first] == [f.as_dict() for f in again]


def test_a_board_through_the_seated_adult_cuts_it_in_two():
    chair = generate("chair", 2, 0)
    seat = part_named(chair, "sitting")
    lo, hi = chair.part_mesh(seat).bounds
    cy = (lo[1] + hi[1]) / 2
    # a thin board across the chair, 0.35 m over the seat: it fills under 1% of the box
    board = box([-0.5, cy - 0.05, hi[2] + 0.35], [0.5, cy + 0.05, hi[2] + 0.37])
    boxed, (new,) = with_parts(chair, [board])
    (f,) = found(S.spaces(boxed), "seated_adult")
    assert not f.passed and f.parts == [new] and f.figure < S.FILL
    assert "cuts" in f.detail and f"part {new}" in f.detail
    # a block on the seat fills the room
    block = box([-0.15, cy - 0.15, hi[2]], [0.15, cy + 0.15, hi[2] + 0.3])
    blocked, (new,) = with_parts(chair, [block])
    (f,) = found(S.spaces(blocked), "seated_adult")
    assert not f.passed and f.parts == [new] and f.figure > 0.1
    assert f"part {new} fill" in f.detail and f"seat part {seat}" in f.detail


def test_a_post_at_the_side_of_the_room_does_not_cut_it():
    chair = generate("chair", 2, 0)
    lo, hi = chair.part_mesh(part_named(chair, "sitting")).bounds
    post = box([lo[0], lo[1], hi[2]], [lo[0] + 0.02, lo[1] + 0.02, hi[2] + 0.9])
    side, _ = with_parts(chair, [post])
    assert all(f.passed for f in found(S.spaces(side), "seated_adult"))


def test_a_benchs_slats_make_one_seat():
    bench = generate("bench", 2, 3)
    slats = [p.id for p in bench.parts if p.label == "sitting"]
    assert len(slats) > 1 and [ids for ids, _, _ in S.seats(S._Scene(bench))] == [slats]
    (f,) = found(S.spaces(bench), "seated_adult")
    assert f.passed and "seat parts" in f.detail


def test_a_shelf_over_a_bed_blocks_the_lying_adult():
    bed = generate("bed", 2, 0)
    mattress = part_named(bed, "lying")
    lo, hi = bed.part_mesh(mattress).bounds
    shelf = box([lo[0], -0.3, hi[2] + 0.1], [hi[0], 0.3, hi[2] + 0.2])
    boxed, (new,) = with_parts(bed, [shelf])
    (f,) = found(S.spaces(boxed), "lying_adult")
    assert not f.passed and f.parts == [new] and f.figure > S.FILL


def test_panels_round_a_tables_knees_block_them():
    table = simple_table("t")  # 1.2 x 0.8 m top, 0.72 m above the floor
    assert all(f.passed for f in found(S.spaces(table), "knee_space"))
    front = box([-0.55, -0.3, 0], [0.55, -0.28, 0.72])  # a thin modesty panel
    closed, (panel,) = with_parts(table, [front], "side_panel")
    (f,) = found(S.spaces(closed), "knee_space")
    assert f.passed and "back edge" in f.detail  # the front is closed: sit at the back
    panels = [front, box([-0.55, 0.28, 0], [0.55, 0.3, 0.72]),
              box([-0.55, -0.28, 0], [-0.53, 0.28, 0.72]),
              box([0.53, -0.28, 0], [0.55, 0.28, 0.72])]
    walled, new = with_parts(table, panels, "side_panel")
    (f,) = found(S.spaces(walled), "knee_space")
    assert not f.passed and f.parts and f.parts[0] in new
    assert "walled off" in f.detail
    # a drawer unit filling the room under the whole top
    unit = box([-0.5, -0.35, 0.05], [0.5, 0.35, 0.7])
    filled, (new,) = with_parts(table, [unit], "drawer_unit", "support")
    (f,) = found(S.spaces(filled), "knee_space")
    assert not f.passed and f.parts[0] == new and f.figure > S.KNEE_FILL


def test_knee_space_is_for_tables_and_desks_only():
    table = simple_table("t")
    shelf = Shape(table.id, ["shelf"], table.parts, table.vertices, table.faces,
                  table.face_part)
    assert not found(S.spaces(shelf), "knee_space")
    low = moved(table, 0, [0, 0, -0.2])  # a coffee table: its top 0.55 m high
    assert not found(S.spaces(low), "knee_space")


def test_a_board_on_a_table_fills_its_placement_room():
    table = simple_table("t")
    (f,) = found(S.spaces(table), "placement_room")
    assert f.passed and f.figure == 0
    board = box([-0.5, -0.3, 0.85], [0.5, 0.3, 0.87])  # 0.1 m over the top
    boxed, (new,) = with_parts(table, [board])
    (f,) = found(S.spaces(boxed), "placement_room")
    assert not f.passed and f.parts == [new]


def test_a_shelf_closed_at_the_front_has_no_reach():
    shelf = generate("shelf", 2, 0)
    lo, hi = shelf.vertices.min(axis=0), shelf.vertices.max(axis=0)
    front = box([lo[0], lo[1] - 0.02, lo[2]], [hi[0], lo[1], hi[2]])
    closed, (new,) = with_parts(shelf, [front], "back_panel")
    bad = failed(S.spaces(closed), "compartment_reach")
    assert bad and all(f.parts[0] == new and f.figure < S.OPEN_SIDE for f in bad)
    assert "closed on every side" in bad[0].detail
    # a door opens
    door, _ = with_parts(shelf, [front], "door")
    assert not failed(S.spaces(door), "compartment_reach")


def test_a_cart_with_a_lifted_wheel_fails_on_the_ground():
    cart = generate("cart", 2, 0)
    ((f,),) = [found(S.spaces(cart), c) for c in ("wheels_on_ground",)]
    assert f.passed and f.figure < 0.005
    wheel = part_named(cart, "rolling")
    lifted = moved(cart, wheel, [0, 0, 0.05])
    (f,) = found(S.spaces(lifted), "wheels_on_ground")
    assert not f.passed and f.parts == [wheel] and f.figure == pytest.approx(0.05, abs=1e-6)
    assert f"part {wheel}" in f.detail


def test_a_cart_handle_at_hand_height_at_a_side():
    cart = generate("cart", 2, 0)
    handle = next(p.id for p in cart.parts if p.label == "grasping")
    (f,) = found(S.spaces(cart), "cart_handle")
    assert f.passed and S.HANDLE_LOW <= f.figure <= S.HANDLE_HIGH
    low = moved(cart, handle, [0, 0, -0.6])  # the handle down at the basket
    (f,) = found(S.spaces(low), "cart_handle")
    assert not f.passed and f.parts == [handle] and f.figure < S.HANDLE_LOW


def test_a_seat_far_in_front_of_its_legs_tips_under_a_seated_adult():
    chair = simple_chair("c")
    (f,) = found(S.spaces(chair), "loaded_stability")
    assert f.passed and f.figure > 0
    tipping = moved(chair, 0, [0, -0.5, 0])  # the seat 0.5 m forward, the back stays
    (f,) = found(S.spaces(tipping), "loaded_stability")
    assert not f.passed and f.parts == [0] and f.figure < -S.TOLERANCE
    assert "seated adult" in f.detail and "seat part 0" in f.detail


def test_a_seats_front_is_the_side_away_from_its_back():
    chair = simple_chair("c")  # its back at +y: its front at -y
    assert S.front_edge(S._Scene(chair), *chair.part_mesh(0).bounds) == (1, -1)
    turned = simple_chair("t")
    turned.vertices = turned.vertices[:, [1, 0, 2]] * [-1, 1, 1]  # the back now at -x
    assert S.front_edge(S._Scene(turned), *turned.part_mesh(0).bounds) == (0, 1)
    # its seat pushed out at the front (+x) tips it
    (f,) = found(S.spaces(moved(turned, 0, [0.5, 0, 0])), "loaded_stability")
    assert not f.passed and "front edge of seat part 0" in f.detail
    # a chair's seat only a little wider than its legs is loaded at its front's middle only
    wider = simple_chair("w")
    seat = np.unique(wider.faces[wider.face_part == 0])
    wider.vertices[seat, 0] *= 1.5
    (f,) = found(S.spaces(wider), "loaded_stability")
    assert f.passed


def test_a_bench_wide_seat_on_legs_in_its_middle_tips_when_one_sits_at_an_end():
    wide = simple_chair("w")
    seat = np.unique(wide.faces[wide.face_part == 0])
    wide.vertices[seat, 0] *= 2.5  # 1.1 m: two places, the legs under the middle one
    assert np.ptp(wide.vertices[seat, 0]) >= 2 * S.SEAT_PLACE
    (f,) = found(S.spaces(wide), "loaded_stability")
    assert not f.passed and f.parts == [0] and "end" in f.detail
    for index in range(3):  # benches and sofas on legs at their ends stand
        for kind in ("bench", "sofa"):
            shape = generate(kind, 7, index)
            (f,) = found(S.spaces(shape), "loaded_stability")
            assert f.passed, (shape.id, f.detail)


@pytest.mark.parametrize("short, stands", [(0.02, True), (0.08, False)])
def test_a_leg_that_ends_short_supports_a_seated_adult_only_where_the_chair_rocks_onto_it(
        short, stands):
    chair = simple_chair("c")
    leg = 2  # the front left leg (x -0.19, y -0.19)
    foot = np.unique(chair.faces[chair.face_part == leg])
    bottom = foot[chair.vertices[foot, 2] < 0.01]
    chair.vertices[bottom, 2] += short
    (f,) = found(S.spaces(chair), "loaded_stability")
    assert f.passed == stands
    assert (short < S.ROCK) == stands


def test_a_column_stools_base_and_rockers_support_it():
    stool = generate("stool", 2, 0)  # a seat on a column on a round base
    assert any(p.name == "base" for p in stool.parts)
    (f,) = found(S.spaces(stool), "loaded_stability")
    assert f.passed
    crib = generate("crib", 2, 0)  # on rockers: their footprint supports it
    assert any(p.label == "rocking" for p in crib.parts)
    assert all(f.passed for f in found(S.spaces(crib), "loaded_stability"))


def test_the_spaces_are_in_metres_in_any_unit():
    chair = generate("chair", 2, 0)
    lo, hi = chair.part_mesh(part_named(chair, "sitting")).bounds
    cy = (lo[1] + hi[1]) / 2
    block = box([-0.15, cy - 0.15, hi[2] + 0.5], [0.15, cy + 0.15, hi[2] + 0.7])
    boxed, _ = with_parts(chair, [block])
    metres = [f.as_dict() for f in S.spaces(boxed)]
    cm = Shape(boxed.id, boxed.categories, boxed.parts, boxed.vertices * 100, boxed.faces,
               boxed.face_part, None, {"normalisation": {"scale": 100.0},
                                       "size": {"metres_per_unit": 0.01,
                                                "from": "manifest units"}})
    centimetres = [f.as_dict() for f in S.spaces(cm)]
    assert [(f["check"], f["passed"], f["parts"]) for f in metres] == \
        [(f["check"], f["passed"], f["parts"]) for f in centimetres]
    for a, b in zip(metres, centimetres):
        assert a["figure"] == pytest.approx(b["figure"], abs=2e-3)
    assert not all(f["passed"] for f in metres)


def test_spaces_is_fast_with_its_solids_cached():
    import time

    desk = generate("desk", 2, 1)
    solids = {}
    S.spaces(desk, solids)
    start = time.perf_counter()
    S.spaces(desk, solids)
    assert time.perf_counter() - start < 1.0  # about 0.02 s; generous for busy machines
    assert np.all([isinstance(f.figure, float) for f in S.spaces(desk, solids)])
