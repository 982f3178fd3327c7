"""The room a person needs above seats and beds (seed 4.2.3, figure 4.5), at human size.

Figure 4.5's cases: a seat with a board over it, a seat in a shelf's compartment and a
mattress under a shelf serve no one; the chair with its own back, the sofa with its
arms and the crib with its rails do. The models are the small session models of
``conftest.trained``.
"""

import numpy as np
import pytest
import yaml
from shapes import simple_chair

from fame.geometry.contacts import relation_graph
from fame.functionality import matching as M
from fame.functionality import room as R
from fame.geometry import units as U
from fame.functionality.properties import ShapeProperties
from fame.library import generate
from fame.library.primitives import box
from fame.geometry.preprocess import PreprocessParams, contacts
from fame.geometry.shape import Part, Shape

PARAMS = PreprocessParams(contact_samples=5000)


def with_part(shape, mesh, name="shelf_board", label="placement", source="other"):
    """``shape`` with one more part (from another original shape, ``source``)."""
    parts = [Part(p.id, p.name, p.label, p.symmetry, dict(p.meta)) for p in shape.parts]
    meshes = [shape.part_mesh(p.id) for p in shape.parts]
    new = max(shape.part_ids) + 1
    parts.append(Part(new, name, label, None, {"source": {"shape": source, "part": 0,
                                                          "symmetry": None}}))
    meshes.append(mesh)
    return Shape.from_part_meshes(shape.id + "_plus", shape.categories, parts, meshes), new


def seat_top(shape):
    seat = next(p for p in shape.parts if p.label == "sitting")
    return seat.id, shape.part_mesh(seat.id).bounds


@pytest.mark.parametrize("kind", ["chair", "sofa", "bed", "crib", "bench", "stool", "stroller"])
def test_library_seats_and_beds_have_their_room(kind):
    for index in range(3):
        shape = generate(kind, 1, index)
        measured = R.rooms(shape)
        assert measured, f"{kind} {index} has a seat or a bed"
        assert not any(r["blocked"] for r in measured), (kind, index, measured)
        assert all(b["serves"] is not None for b in R.backs(shape)), (kind, index)


def test_a_board_over_a_seat_blocks_its_room_and_scores_0_as_a_chair(trained):
    chair = simple_chair("c")
    seat, (lo, hi) = seat_top(chair)
    board = box([lo[0] - 0.05, lo[1] - 0.1, hi[2] + 0.25], [hi[0] + 0.05, hi[1], hi[2] + 0.27])
    boxed, new = with_part(chair, board)
    measured = {r["part"]: r for r in R.rooms(boxed)}
    assert measured[seat]["blocked"] and measured[seat]["blocked_by"] == [new]
    assert measured[seat]["fill"] == 1.0  # a thin board covers every column
    # the board 0.7 m up leaves the person room: a shelf over a bench's head
    high = box([lo[0], lo[1], hi[2] + 0.7], [hi[0], hi[1], hi[2] + 0.72])
    assert not R.rooms(with_part(chair, high)[0])[0]["blocked"]
    models = {"chair": trained["models"]["chair"]}
    free = M.match_shape(chair, ShapeProperties.of_shape(chair),
                         relation_graph(contacts(chair, PARAMS)), models, "combinatorial")[0]
    assert free.scores["chair"] > 0.5 and free.space_free["chair"]
    props = ShapeProperties.of_shape(boxed)
    result, ps = M.match_shape(boxed, props, relation_graph(contacts(boxed, PARAMS)), models,
                               "combinatorial")
    assert not result.space_free["chair"] and result.scores["chair"] == 0.0
    artefact = M.scores_artefact(ps, result)
    assert artefact["rooms"][0]["blocked"] and artefact["size"]["from"] == "library"
    assert new in artefact["categories"]["chair"]["space_blocked_by"]


@pytest.mark.parametrize("index", [0, 1])
def test_a_cart_under_a_board_holds_nothing_and_scores_0_as_a_cart(trained, index):
    cart = generate("cart", 1, index)
    baskets = [p.id for p in cart.parts if p.label == "storage"]
    lo, hi = cart.part_mesh(baskets[-1]).bounds
    assert not any(r["blocked"] for r in R.rooms(cart, labels=("storage",)))
    # a shelf's board over its basket, as when a cart stands in a shelf's compartment
    board = box([lo[0] - 0.1, lo[1] - 0.1, hi[2] + 0.05], [hi[0] + 0.1, hi[1] + 0.1, hi[2] + 0.07])
    covered, new = with_part(cart, board)
    measured = {r["part"]: r for r in R.rooms(covered, labels=("storage",))}
    assert measured[baskets[-1]]["blocked"] and new in measured[baskets[-1]]["blocked_by"]
    assert R.rooms(covered) == []  # a cart has no seat: the room of a load is the cart's own
    models = {"cart": trained["models"]["cart"], "chair": trained["models"]["chair"]}

    def score(shape):
        return M.match_shape(shape, ShapeProperties.of_shape(shape),
                             relation_graph(contacts(shape, PARAMS)), models,
                             "reverse-beam")[0]

    free = score(cart)
    assert free.space_free["cart"] and set(baskets) & set(free.best["cart"]["parts"])
    # the basket can no longer count: what is left of the cart scores less
    result = score(covered)
    assert not result.space_free["cart"] or not set(result.best["cart"]["parts"]) & set(baskets)
    assert result.scores["cart"] < free.scores["cart"]


def test_a_seat_in_a_shelf_compartment_has_no_room():
    shelf = generate("shelf", 1, 0)
    boards = sorted((shelf.part_mesh(p.id).bounds for p in shelf.parts
                     if p.name in ("shelf_board", "bottom", "top")), key=lambda b: b[0][2])
    (lo, hi), (lo2, _) = boards[0], boards[1]  # the lowest compartment
    cushion = box([lo[0] + 0.05, lo[1] + 0.05, hi[2]],
                  [hi[0] - 0.05, hi[1] - 0.05, hi[2] + 0.3 * (lo2[2] - hi[2])])
    stuffed, new = with_part(shelf, cushion, "cushion", "sitting")
    (measured,) = R.rooms(stuffed)
    assert measured["part"] == new and measured["blocked"] and measured["fill"] > 0.9


def test_a_mattress_under_a_shelf_has_no_room():
    bed = generate("bed", 1, 0)
    mattress = next(p for p in bed.parts if p.label == "lying")
    lo, hi = bed.part_mesh(mattress.id).bounds
    shelf = box([lo[0], lo[1], hi[2] + 0.3], [hi[0], hi[1], hi[2] + 0.32])
    covered, _ = with_part(bed, shelf)
    assert [r["blocked"] for r in R.rooms(covered) if r["part"] == mattress.id] == [True]


def test_a_back_stowed_under_the_seat_serves_no_one_and_no_chair_is_scored_with_it(trained):
    chair = simple_chair("c")
    assert R.backs(chair) == [{"part": 1, "serves": 0, "rise": 0.44}]
    stowed = simple_chair("s", back_label="support")  # its own back does not lean
    board = box([-0.15, 0.1, 0.1], [0.15, 0.12, 0.42])  # a back under the seat, among the legs
    stowed, new = with_part(stowed, board, "back", "leaning")
    (measured,) = R.backs(stowed)
    assert measured["part"] == new and measured["serves"] is None and measured["rise"] < 0
    models = {"chair": trained["models"]["chair"]}
    result, ps = M.match_shape(stowed, ShapeProperties.of_shape(stowed),
                               relation_graph(contacts(stowed, PARAMS)), models, "combinatorial")
    artefact = M.scores_artefact(ps, result)
    assert artefact["backs"] == [measured]
    chair_best = artefact["categories"]["chair"]
    assert new not in chair_best["best_parts"] or chair_best["score"] == 0.0


def test_a_seat_out_of_reach_has_no_room():
    chair = simple_chair("c")
    lift = 0.8  # the chair stood on a pedestal: its seat top 1.26 m up
    parts = list(chair.parts) + [Part(9, "pedestal", "support", None,
                                      {"source": {"shape": "other", "part": 0,
                                                  "symmetry": None}})]
    meshes = [chair.part_mesh(p.id).apply_translation([0, 0, lift]) for p in chair.parts]
    meshes.append(box([-0.25, -0.25, 0], [0.25, 0.25, lift]))
    raised = Shape.from_part_meshes("raised", ["chair"], parts, meshes)
    (measured,) = R.rooms(raised)
    assert measured["height"] == pytest.approx(1.26) and measured["high"]
    assert measured["blocked"] and measured["fill"] == 0.0  # free above, yet out of reach
    assert not R.rooms(chair)[0]["high"] and R.rooms(chair)[0]["height"] == pytest.approx(0.46)


def test_a_seat_on_the_floor_seats_no_one():
    chair = simple_chair("c")
    seat = next(p for p in chair.parts if p.label == "sitting")
    floor = Shape.from_part_meshes("floor", ["chair"], [seat], [chair.part_mesh(seat.id)])
    (measured,) = R.rooms(floor)  # the seat alone, its legs gone: on the floor
    assert measured["height"] < R.SEAT_LOW and measured["low"] and measured["blocked"]
    assert not R.rooms(chair)[0]["low"]


def test_library_seats_are_above_the_lowest_seat():
    tops = [r["height"] for kind in ("chair", "stool", "bench", "sofa", "stroller")
            for i in range(10) for r in R.rooms(generate(kind, 1, i)) if r["label"] == "sitting"]
    assert tops and min(tops) > R.SEAT_LOW


def test_the_room_is_at_human_size_in_the_shapes_units():
    chair = simple_chair("c")
    seat, (lo, hi) = seat_top(chair)
    board = box([lo[0], lo[1], hi[2] + 0.5], [hi[0], hi[1], hi[2] + 0.52])  # 0.5 m up
    boxed, _ = with_part(chair, board)
    assert R.rooms(boxed)[0]["blocked"]  # within 0.6 m of the seat: no room for a head
    # the same chair in centimetres (an import with manifest units) keeps its room at 0.6 m
    cm = Shape(boxed.id, boxed.categories, boxed.parts, boxed.vertices * 100, boxed.faces,
               boxed.face_part, None, {"normalisation": {"scale": 100.0},
                                       "size": {"metres_per_unit": 0.01,
                                                "from": "manifest units"}})
    assert R.rooms(cm)[0]["blocked"]
    assert U.size_of(cm) == {"metres_per_unit": 0.01, "from": "manifest units"}
    # without units, the size of its category is assumed, and said
    guessed = Shape(cm.id, ["chair"], cm.parts, cm.vertices, cm.faces, cm.face_part, None,
                    {"normalisation": {"scale": 100.0}})
    size = U.size_of(guessed)
    diagonal = float(np.linalg.norm(np.ptp(cm.vertices, axis=0)))
    assert size["from"] == "size of a chair"
    assert np.isclose(size["metres_per_unit"], U.category_sizes()["chair"] / diagonal)
    # an import of no category takes its predicted one, else the median category's size
    from fame.functionality.scoring import apply_labels

    unknown = Shape(cm.id, [], cm.parts, cm.vertices, cm.faces, cm.face_part, None,
                    {"normalisation": {"scale": 100.0}})
    assert U.size_of(unknown)["from"] == "size of the median category"
    apply_labels(unknown, {"labels": {str(p.id): p.label for p in cm.parts},
                           "category": "sofa"})
    assert U.size_of(unknown) == {"metres_per_unit": U.category_sizes()["sofa"] / diagonal,
                                  "from": "size of a sofa"}
    assert R.rooms(unknown)  # measured, no crash


def test_the_category_sizes_are_the_librarys():
    table = yaml.safe_load(U.SIZES.read_text())
    for kind, metres in table.items():
        diagonals = [float(np.linalg.norm(np.ptp(generate(kind, 1, i).vertices, axis=0)))
                     for i in range(10)]
        assert abs(np.median(diagonals) - metres) <= 0.01, kind
