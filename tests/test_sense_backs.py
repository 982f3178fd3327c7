"""Seats and their backs: a back that fits its seat (fame.sense.backs), a seat with room to sit
on (fame.sense.heights)."""

from __future__ import annotations

import numpy as np

from fame.library import generate
from fame.sense import backs, checks
from fame.sense.base import View

from test_sense import hybrid, pieces_of


def bench_with_a_chairs_back(scale_x):
    """A bench (seed 2) with its back parts taken off and a chair's back (its slats),
    stretched ``scale_x`` times along the bench's length about its middle, set on the
    middle of its seat at the back."""
    bench, chair = generate("bench", 2, 0), generate("chair", 2, 0)
    gone = {p.id for p in bench.parts if p.label == "leaning" or "back" in p.name}
    seats = [bench.part_mesh(p.id).bounds for p in bench.parts if p.label == "sitting"]
    seat_hi, back_y = max(b[1][2] for b in seats), max(b[1][1] for b in seats)
    slats = [p for p in chair.parts if p.label == "leaning"]
    boxes = [chair.part_mesh(p.id).bounds for p in slats]
    lo = np.min([b[0] for b in boxes], axis=0)
    hi = np.max([b[1] for b in boxes], axis=0)
    middle = (lo + hi) / 2
    pieces = pieces_of(bench, gone)
    for p in slats:
        mesh = chair.part_mesh(p.id).copy()
        v = np.asarray(mesh.vertices) - [middle[0], hi[1], lo[2]]
        v[:, 0] *= scale_x
        mesh.vertices = v + [0.0, back_y, seat_hi]
        pieces.append((chair, p.id, mesh, p.name, p.label))
    return hybrid("b", pieces, ["bench"]), {bench.id: bench, chair.id: chair}


def test_a_chairs_back_in_the_middle_of_a_long_bench_does_not_fit_it():
    shape, sources = bench_with_a_chairs_back(1.0)
    (f,) = [f for f in checks.geometric(shape, sources=sources) if f.check == "back_width"]
    assert not f.passed and f.figure < 1 / backs.WIDER
    assert all(shape.part(p).label in ("leaning", "sitting") for p in f.parts)
    assert "times as wide as the seat under" in f.detail


def test_the_same_back_stretched_to_the_benchs_length_fits_it():
    bench = generate("bench", 2, 0)
    seats = [bench.part_mesh(p.id).bounds for p in bench.parts if p.label == "sitting"]
    length = max(b[1][0] for b in seats) - min(b[0][0] for b in seats)
    chair = generate("chair", 2, 0)
    back = [chair.part_mesh(p.id).bounds for p in chair.parts if p.label == "leaning"]
    width = max(b[1][0] for b in back) - min(b[0][0] for b in back)
    shape, sources = bench_with_a_chairs_back(0.74 * length / width)  # as in the chair
    assert all(f.passed for f in backs.check(View(shape, sources=sources)))


def test_a_back_of_its_own_origin_or_of_no_known_source_is_not_judged():
    chair = generate("chair", 2, 0)
    assert all(f.passed for f in backs.check(View(chair)))
    shape, _ = bench_with_a_chairs_back(1.0)
    assert all(f.passed for f in backs.check(View(shape)))  # no sources: nothing to measure against


def chair_with_anothers_back(shift=0.0, thicker=1.0):
    """A chair (seed 2, index 0) whose back parts are those of another chair (index 1) set
    where its own back was, moved ``shift`` of the seat's width sideways and made
    ``thicker`` times as deep about their middle."""
    chair, other = generate("chair", 2, 0), generate("chair", 2, 1)

    def back_box(shape):
        boxes = [shape.part_mesh(p.id).bounds for p in shape.parts if p.label == "leaning"]
        return np.min([b[0] for b in boxes], axis=0), np.max([b[1] for b in boxes], axis=0)

    seat = np.array([chair.part_mesh(p.id).bounds for p in chair.parts
                     if p.label == "sitting"])
    width = seat[:, 1, 0].max() - seat[:, 0, 0].min()
    (lo, hi), (olo, ohi) = back_box(chair), back_box(other)
    pieces = pieces_of(chair, {p.id for p in chair.parts if p.label == "leaning"})
    for p in other.parts:
        if p.label != "leaning":
            continue
        mesh = other.part_mesh(p.id).copy()
        v = np.asarray(mesh.vertices) - (olo + ohi) / 2
        v[:, 1] *= thicker
        mesh.vertices = v + (lo + hi) / 2 + [shift * width, 0.0, 0.0]
        pieces.append((other, p.id, mesh, p.name, p.label))
    return hybrid("c", pieces, ["chair"]), {chair.id: chair, other.id: other}


def _back(shape, sources, name):
    (f,) = [f for f in backs.check(View(shape, sources=sources)) if f.check == name]
    return f


def test_a_back_set_off_to_one_side_of_its_seat_is_out_of_place():
    shape, sources = chair_with_anothers_back(shift=0.4)
    f = _back(shape, sources, "back_place")
    assert not f.passed and f.figure > backs.SHIFT
    assert "away from where" in f.reason
    assert all(_back(*chair_with_anothers_back(shift=0.0), name).passed
               for name in ("back_place", "back_width", "back_depth", "back_contact"))


def test_a_back_block_three_times_as_deep_does_not_fit_its_seat():
    shape, sources = chair_with_anothers_back(thicker=3.0)
    f = _back(shape, sources, "back_depth")
    assert not f.passed and f.figure > backs.DEEPER
    assert "times as deep as the seat under" in f.reason
    assert _back(shape, sources, "back_place").passed


def test_a_second_back_in_front_of_the_first_is_doubled():
    chair, other = generate("chair", 2, 0), generate("chair", 2, 1)
    pieces = pieces_of(chair)
    back = [p for p in other.parts if p.label == "leaning"]
    mine = np.array([chair.part_mesh(p.id).bounds for p in chair.parts
                     if p.label == "leaning"])
    theirs = np.array([other.part_mesh(p.id).bounds for p in back])
    shift = mine[:, 0].min(axis=0) - theirs[:, 0].min(axis=0) - [0.0, 0.08, 0.0]
    for p in back:  # the other chair's back 8 cm in front of this one's
        mesh = other.part_mesh(p.id).copy()
        mesh.vertices = np.asarray(mesh.vertices) + shift
        pieces.append((other, p.id, mesh, p.name, p.label))
    shape = hybrid("d", pieces, ["chair"])
    f = _back(shape, {chair.id: chair, other.id: other}, "doubled_back")
    assert not f.passed and "two backs over" in f.reason
    assert {shape.part(q).label for q in f.parts} == {"leaning"}
    assert _back(chair, {}, "doubled_back").passed


def seat_with_an_office_chairs_back(kind):
    """A stool's round seat (``kind`` ``stool``) or a chair's square one (``chair``) with
    the back of an office chair (library seed 2, index 3), scaled to the seat's width and
    set on the rear of its top as it stood on its own seat."""
    office, base = generate("chair", 2, 3), generate(kind, 2, 0)
    (back,) = [p for p in office.parts if p.label == "leaning"]
    (seat,) = [p for p in base.parts if p.label == "sitting"]
    olo, ohi = office.part_mesh(0).bounds  # the office chair's seat
    blo, bhi = office.part_mesh(back.id).bounds
    slo, shi = base.part_mesh(seat.id).bounds
    scale = (shi[0] - slo[0]) / (ohi[0] - olo[0])
    mesh = office.part_mesh(back.id).copy()
    v = (np.asarray(mesh.vertices) - [0.0, ohi[1], ohi[2]]) * scale  # its seat's rear top
    mesh.vertices = v + [(slo[0] + shi[0]) / 2, shi[1], shi[2]]
    pieces = pieces_of(base, {p.id for p in base.parts if p.label == "leaning"
                              or "back" in p.name})
    pieces.append((office, back.id, mesh, back.name, back.label))
    return hybrid("s", pieces, ["chair"]), {office.id: office, base.id: base}


def test_a_flat_back_on_a_round_seats_rim_is_held_along_little_of_its_width():
    shape, sources = seat_with_an_office_chairs_back("stool")
    f = _back(shape, sources, "back_contact")
    assert not f.passed and f.figure < backs.HELD
    assert "along" in f.reason and "of its width" in f.reason
    square, sources = seat_with_an_office_chairs_back("chair")
    assert _back(square, sources, "back_contact").passed


def test_one_slat_of_a_benchs_seat_left_as_the_seat_has_no_room_to_sit_on():
    from fame.sense import heights

    bench = generate("bench", 2, 0)
    slats = [p.id for p in bench.parts if p.label == "sitting"]
    assert len(slats) > 1
    sources = {bench.id: bench}
    whole = hybrid("w", pieces_of(bench), ["bench"])
    assert heights.depth_check(View(whole, sources=sources)).passed
    one = hybrid("o", pieces_of(bench, set(slats[1:])), ["bench"])
    f = heights.depth_check(View(one, sources=sources))
    assert not f.passed and f.figure < heights.SEAT_SHALLOW
    assert "has no room to sit on" in f.reason
    assert heights.depth_check(View(bench)).passed  # a seat of its own origin passes
