"""Loose ends, parts standing on another object's board, push handles with nothing to push,
containers crossed through their mouth, and boards reaching past what carries them."""

from __future__ import annotations

import numpy as np

from fame.library import generate
from fame.sense import checks, crossing, ends, jobs, structure
from fame.sense.base import View

from test_sense import board, hybrid, pieces_of


def moved(shape, pid, shift=(0, 0, 0), scale=None):
    """Part ``pid``'s mesh of ``shape``, scaled per axis about its box centre, then moved."""
    mesh = shape.part_mesh(pid).copy()
    if scale is not None:
        centre = mesh.bounds.mean(axis=0)
        mesh.vertices = (np.asarray(mesh.vertices) - centre) * np.asarray(scale) + centre
    mesh.apply_translation(shift)
    return mesh


def test_legs_whose_top_ends_no_longer_meet_the_top_are_loose_ends():
    table = generate("table", 2, 0)
    cart = generate("cart", 2, 0)
    top = next(p for p in table.parts if p.name == "top")
    lo, hi = table.part_mesh(top.id).bounds
    # the cart's shelf board takes the top's place 0.25 m lower, between the legs
    shelf = next(p for p in cart.parts if p.name == "shelf_board")
    slo, shi = cart.part_mesh(shelf.id).bounds
    size = (hi - lo) * [0.9, 0.9, 1.0] / (shi - slo)
    plank = moved(cart, shelf.id, scale=size)
    plank.apply_translation((lo + hi) / 2 - plank.bounds.mean(axis=0) - [0, 0, 0.25])
    shape = hybrid("x", pieces_of(table, skip=[top.id])
                   + [(cart, shelf.id, plank, "shelf_board", "placement")])
    view = View(shape, None, {table.id: table, cart.id: cart})
    loose = ends.loose_ends(view)
    legs = {p.id for p in shape.parts if p.name == "leg"}
    assert {pid for pid, end, _ in loose} >= legs
    assert all(end == "top" for pid, end, _ in loose if pid in legs)
    finding = ends.check(view)[0]
    assert finding.check == "loose_end" and not finding.passed and "top end" in finding.detail
    assert ends.loose_ends(View(table)) == []


def test_a_stool_set_on_a_shelfs_lower_board_stands_on_a_board():
    shelf = generate("shelf", 2, 0)
    stool = generate("stool", 2, 0)
    bottom = next(p for p in shelf.parts if p.name == "bottom")
    blo, bhi = shelf.part_mesh(bottom.id).bounds
    lift = bhi[2] - stool.vertices[:, 2].min()
    centre = (blo[:2] + bhi[:2]) / 2 - (stool.vertices.min(axis=0)[:2]
                                        + stool.vertices.max(axis=0)[:2]) / 2
    small = [(stool, p.id, moved(stool, p.id, shift=[centre[0], centre[1], lift]), p.name,
              p.label) for p in stool.parts]
    shape = hybrid("x", pieces_of(shelf) + small, ["shelf"])
    view = View(shape, None, {shelf.id: shelf, stool.id: stool})
    found = ends.on_boards(view)
    base = len(shelf.parts) + next(i for i, p in enumerate(stool.parts) if p.name == "base")
    assert [pid for pid, _ in found] == [base]
    assert found[0][1] == [bottom.id]
    assert not ends.check(view)[1].passed
    assert ends.on_boards(View(shelf)) == [] and ends.on_boards(View(stool)) == []


def test_a_push_handle_on_a_shape_without_wheels_is_idle_and_on_a_cart_it_is_not():
    cart = generate("cart", 2, 0)
    table = generate("table", 2, 0)
    handle = next(p for p in cart.parts if p.label == "grasping")
    top = next(p for p in table.parts if p.name == "top")
    tlo, thi = table.part_mesh(top.id).bounds
    mesh = moved(cart, handle.id)
    mesh.apply_translation([0, 0, thi[2] - mesh.bounds[0][2]])
    shape = hybrid("x", pieces_of(table) + [(cart, handle.id, mesh, "handle", "grasping")])
    view = View(shape, None, {table.id: table, cart.id: cart})
    assert jobs.push_handles(view) == [len(table.parts)]
    assert len(table.parts) in jobs.idle_parts(view)
    assert jobs.push_handles(View(cart)) == [] and jobs.idle_parts(View(cart)) == []


def test_a_post_through_a_wire_basket_crosses_it_as_its_hull():
    basket = generate("basket", 2, 0)
    table = generate("table", 2, 0)
    body = next(p for p in basket.parts if p.label == "storage")
    lo, hi = basket.part_mesh(body.id).bounds
    mid = (lo + hi) / 2
    # a post down through the basket's mouth and out of its bottom, touching no wire
    post = board([mid[0] - 0.025, mid[1] - 0.025, lo[2] - 0.05], [mid[0] + 0.025, mid[1] + 0.025,
                                                                 hi[2] + 0.2])
    shape = hybrid("x", pieces_of(basket) + [(table, 1, post, "leg", "support")], ["basket"])
    found = crossing.crossings(View(shape, None, {basket.id: basket, table.id: table}))
    assert found and {found[0][1], found[0][2]} == {body.id, len(basket.parts)}


def test_a_top_twice_as_deep_as_its_legs_overhangs_and_at_its_own_size_does_not():
    table = generate("table", 2, 0)
    shelf = generate("shelf", 2, 0)
    top = next(p for p in table.parts if p.name == "top")
    deep = [(table, p.id, moved(table, p.id, scale=[1, 2.2, 1]) if p.id == top.id else
             table.part_mesh(p.id), p.name, p.label) for p in table.parts]
    for pid, mesh in ((top.id, deep[top.id][2]),):
        assert mesh.extents[1] > 2 * table.part_mesh(pid).extents[1]
    # the scaled top is a part of another origin for the check: take it from the shelf
    deep[top.id] = (shelf, 3, deep[top.id][2], "top", "placement")
    shape = hybrid("x", deep)
    view = View(shape, None, {table.id: table, shelf.id: shelf})
    over = structure.overhanging(view)
    assert [pid for pid, *_ in over] == [top.id] and over[0][1] in ("front", "back")
    finding = next(f for f in structure.check(view) if f.check == "overhanging_board")
    assert not finding.passed
    assert structure.overhanging(View(table)) == []


def test_the_new_checks_run_in_their_place_of_the_order():
    names = [f.check for f in checks.geometric(generate("cart", 2, 0))]
    assert names.index("unsupported_board") < names.index("overhanging_board") \
        < names.index("loose_end") < names.index("standing_on_board") < names.index("idle_part")


def test_a_chair_back_frame_without_its_slats_on_a_desk_has_lost_its_job():
    chair = generate("chair", 2, 0)
    desk = generate("desk", 2, 7)
    frame = [p for p in chair.parts if p.label is None and any(
        q.label == "leaning" for q in chair.parts if q.id in View(chair).graph[p.id])]
    assert frame, "chair 2/0 has an unlabelled back frame holding its slats"
    top = next(p for p in desk.parts if p.name == "top")
    tlo, thi = desk.part_mesh(top.id).bounds
    lift = thi[2] - min(chair.part_mesh(p.id).bounds[0][2] for p in frame)
    shape = hybrid("x", pieces_of(desk) + [(chair, p.id, moved(chair, p.id, [0, 0, lift]),
                                             p.name, None) for p in frame], ["desk"])
    view = View(shape, None, {desk.id: desk, chair.id: chair})
    lost = jobs.lost_jobs(view)
    assert lost and set(lost) <= set(range(len(desk.parts), len(shape.parts)))
    assert set(lost) <= set(jobs.idle_parts(view))
    assert jobs.lost_jobs(View(chair)) == []


def test_box_pieces_drop_only_shapes_whose_contacts_fall_apart_too():
    from fame.evolution.crossover import box_pieces, pieces
    from fame.geometry.preprocess import PreprocessParams

    params = PreprocessParams()
    table = generate("table", 2, 0)
    assert box_pieces(table, params) == 1 == pieces(table, params)
    top = next(p for p in table.parts if p.name == "top")
    apart = hybrid("x", [(table, p.id, moved(table, p.id, [0, 0, 0.3]) if p.id == top.id
                          else table.part_mesh(p.id), p.name, p.label) for p in table.parts])
    assert box_pieces(apart, params) == 2
    assert pieces(apart, params) >= 2


def test_a_board_lying_inside_a_baskets_hull_crosses_it_however_thin():
    basket = generate("basket", 2, 0)
    shelf = generate("shelf", 2, 0)
    body = next(p for p in basket.parts if p.label == "storage")
    lo, hi = basket.part_mesh(body.id).bounds
    z = lo[2] + 0.3 * (hi[2] - lo[2])
    plank = board([lo[0] - 0.05, lo[1] + 0.02, z], [hi[0] + 0.05, hi[1] - 0.02, z + 0.015])
    shape = hybrid("x", pieces_of(basket) + [(shelf, 6, plank, "shelf_board", "placement")],
                   ["basket"])
    found = crossing.crossings(View(shape, None, {basket.id: basket, shelf.id: shelf}))
    assert found and found[0][3] == "in"
    assert {found[0][1], found[0][2]} == {body.id, len(basket.parts)}


def test_a_bench_seat_raised_onto_a_desks_legs_is_too_high_and_a_bar_stool_is_not():
    from fame.sense import heights

    bench = generate("bench", 2, 0)
    seat = next(p for p in bench.parts if p.label == "sitting")
    desk = generate("desk", 2, 7)
    lift = 0.3
    raised = hybrid("x", [(bench, p.id, moved(bench, p.id, [0, 0, lift]) if p.id == seat.id
                           else bench.part_mesh(p.id), p.name, p.label) for p in bench.parts],
                    ["bench"])
    # the seat is of another origin than the rest, as an exchange makes it
    pieces = [(desk if p.id != seat.id else bench, p.id, raised.part_mesh(p.id), p.name,
               p.label) for p in raised.parts]
    view = View(hybrid("y", pieces, ["bench"]), None, {bench.id: bench, desk.id: desk})
    found = heights.raised_seats(view)
    assert [pid for pid, *_ in found] == [seat.id]
    assert found[0][1] - found[0][2] >= lift - 1e-6 and found[0][1] > heights.SEAT_HIGH
    assert not heights.check(view).passed
    assert heights.raised_seats(View(bench)) == []
    for index in range(6):  # the library's stools, bar stools among them, pass as parents
        assert heights.check(View(generate("stool", 2, index))).passed
