"""A back about as wide as its seat (fame.sense.backs)."""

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
    assert backs.check(View(shape, sources=sources)).passed


def test_a_back_of_its_own_origin_or_of_no_known_source_is_not_judged():
    chair = generate("chair", 2, 0)
    assert backs.check(View(chair)).passed
    shape, _ = bench_with_a_chairs_back(1.0)
    assert backs.check(View(shape)).passed  # no sources: nothing to measure against
