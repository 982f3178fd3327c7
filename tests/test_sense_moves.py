"""Moves that make sense first, and the plan's screen with the offspring jobs' checks."""

import numpy as np

from fame.evolution import costs as C
from fame.evolution import crossover as X

from shapes import MEMBER_PARAMS as PARAMS


def parts_named(m, *names):
    """The parts of a member's shape with these names, as a sorted tuple."""
    return tuple(sorted(p.id for p in m.shape.parts if p.name in names))


def cost_of(population, target, partner, operation, outgoing, incoming):
    move = {"target": target, "partner": partner, "operation": operation,
            "outgoing": None if outgoing is None else list(outgoing),
            "incoming": list(incoming)}
    return C.costs(population, [move], [])[0]


def test_exchanges_of_the_same_role_cost_less_than_nonsense(population):
    chair, desk, shelf = (population[s] for s in ("chair_0000", "desk_0007", "shelf_0004"))
    role = {sid: C.roles(m) for sid, m in population.items()}
    desk_legs, chair_legs = parts_named(desk, "leg"), parts_named(chair, "leg")
    back = parts_named(chair, "back_slat")
    panels = parts_named(shelf, "side_panel")
    assert desk_legs in role["desk_0007"] and back in role["chair_0000"]
    # legs for legs, or for a shelf's side panels (on the floor, holding the top), before
    # legs for a chair's back slats (off the floor, another label)
    legs = cost_of(population, "desk_0007", "chair_0000", "exchange", desk_legs, chair_legs)
    sides = cost_of(population, "desk_0007", "shelf_0004", "exchange", desk_legs, panels)
    slats = cost_of(population, "desk_0007", "chair_0000", "exchange", desk_legs, back)
    assert sides < slats and legs < slats
    assert C.exchange_cost(role["desk_0007"][desk_legs], role["chair_0000"][chair_legs]) < \
        C.exchange_cost(role["desk_0007"][desk_legs], role["chair_0000"][back])
    # a top for a top, not a top for the legs
    top, shelf_top = parts_named(desk, "top"), parts_named(shelf, "top")
    assert cost_of(population, "desk_0007", "shelf_0004", "exchange", top, shelf_top) < \
        cost_of(population, "desk_0007", "shelf_0004", "exchange", desk_legs, shelf_top)
    # insert a board between a chair's legs, never the shelf's whole body (its own stance)
    bottom = (min(parts_named(shelf, "bottom")),)
    body = parts_named(shelf, "base", "side_panel", "top")
    assert body in role["shelf_0004"] and role["shelf_0004"][body].stance
    assert cost_of(population, "chair_0000", "shelf_0004", "insertion", None, bottom) + 2 < \
        cost_of(population, "chair_0000", "shelf_0004", "insertion", None, body)


def test_sensible_moves_are_drawn_first_and_the_draw_is_reproducible(population):
    all_moves = X.moves(population, [])
    costs = C.costs(population, all_moves, [])
    drawn = X.draw(all_moves, 50, 0, 1, costs)
    again = X.draw(all_moves, 50, 0, 1, C.costs(population, X.moves(population, []), []))
    assert drawn == again  # the same config draws the same moves, in the same order
    assert X.draw(all_moves, 50, 1, 1, costs) != drawn  # another seed, another order
    index = {id(m): k for k, m in enumerate(all_moves)}
    first = np.mean([costs[index[id(m)]] for m in drawn])
    uniform = X.draw(all_moves, 50, 0, 1)  # Algorithm 1's draw, without costs
    assert first < np.mean([costs[index[id(m)]] for m in uniform]) - 1.5
    assert first < np.median(costs)
    # the first moves exchange or insert groups of the same role: no leg for a back
    role = {sid: C.roles(m) for sid, m in population.items()}
    for move in drawn[:10]:
        if move["operation"] == "exchange":
            out = role[move["target"]][tuple(move["outgoing"])]
            inc = role[move["partner"]][tuple(move["incoming"])]
            assert out.grounded == inc.grounded, move


def test_a_group_takes_the_parts_hanging_on_it(population):
    chair = population["chair_0000"]
    legs, stretchers = parts_named(chair, "leg"), parts_named(chair, "stretcher")
    assert C.hanging(chair.shape, chair.contacts, legs) == stretchers
    assert C.hanging(chair.shape, chair.contacts, parts_named(chair, "back_slat")) == ()
    desk = population["desk_0007"]  # without its top, its legs stand apart: no function
    assert C.hanging(desk.shape, desk.contacts, parts_named(desk, "top")) == ()
    extended = [m for m in X.moves(population, []) if m["outgoing"] and
                tuple(m["outgoing"]) == tuple(sorted(legs + stretchers))]
    assert extended and all(m["target"] == "chair_0000" for m in extended)
    assert len(X.moves(population, [], extend=False)) < len(X.moves(population, []))


def nonsense(population):
    """The chair's stretchers exchanged for the cart's basket: a basket on the floor."""
    chair, cart = population["chair_0000"], population["cart_0000"]
    return {"target": "chair_0000", "partner": "cart_0000", "operation": "exchange",
            "outgoing": list(parts_named(chair, "stretcher")),
            "incoming": list(parts_named(cart, "basket"))}


def test_the_screen_gives_the_offspring_jobs_reason(population):
    from fame.evolution.offspring import Checks, lowest_parent, verdict

    builder = X.build(nonsense(population), "gen1_x_o0000", population, [],
                      np.random.default_rng(0), [], 1)
    shape = builder.shape
    shape.lineage = builder.lineage(1, population)
    found = X.found_contacts(shape, PARAMS)
    sources = {sid: m.shape for sid, m in population.items()}
    why = X.screen(shape, found, Checks(), lowest_parent(shape, population), sources)
    assert why is not None and why.startswith("floor_part:") and "basket" in why
    assert why == verdict(shape, found, Checks(), lowest_parent(shape, population),
                          sources)["reason"]


def test_the_plan_drops_a_nonsense_candidate_with_its_reason_before_it_counts(population,
                                                                             monkeypatch):
    bad = nonsense(population)
    real = X.draw_keys

    def bad_first(costs, seed, generation):  # the nonsense move drawn first
        keys = real(costs, seed, generation)
        for k, move in enumerate(X.moves(population, [])):
            if move == bad:
                keys[k] = -100.0
        return keys

    monkeypatch.setattr(X, "draw_keys", bad_first)
    data, shapes = X.plan(population, 1, [], 1, 0, 12, params=PARAMS)
    first = data["candidates"][0]
    assert first["move"] == {k: bad[k] for k in ("operation", "outgoing", "incoming")}
    assert first["status"] == "dropped" and first["reason"].startswith("floor_part:")
    assert len(shapes) == 1 and data["drawn"] > 1  # it did not count toward the budget
    composed = [c for c in data["candidates"] if c["status"] == "composed"]
    assert len(composed) == 1 and composed[0]["id"] in shapes
    unscreened, _ = X.plan(population, 1, [], 1, 0, 12, params=PARAMS, sense=False)
    assert all(not (c["reason"] or "").startswith("floor_part:")
               for c in unscreened["candidates"])  # the seed's plan does not screen


def test_a_sensible_plan_is_made_again_byte_for_byte(population):
    import json

    small = {sid: population[sid] for sid in ("chair_0000", "shelf_0004")}
    one, shapes = X.plan(small, 1, [], 2, 0, 12, params=PARAMS)
    two, again = X.plan(small, 1, [], 2, 0, 12, params=PARAMS)
    assert json.dumps(one, sort_keys=True) == json.dumps(two, sort_keys=True)
    assert one["sense"] and one["drawn"] <= X.SENSE_TRIES * 2
    for cid, shape in shapes.items():
        np.testing.assert_array_equal(shape.vertices, again[cid].vertices)
        entry = next(c for c in one["candidates"] if c["id"] == cid)
        assert X.replay(entry, small, 1).to_json() == shape.to_json()
