"""Casters put under a shape that does not roll: an insertion whose contacts land on the
parts the shape stands on (fame.geometry.compose.on_casters)."""

from __future__ import annotations

import numpy as np
import pytest

from fame.evolution.costs import COST, insertion_cost, roles
from fame.evolution.crossover import Builder, Dropped, found_contacts, screen
from fame.evolution.offspring import Checks, lowest_parent
from fame.geometry import placement
from fame.geometry.contacts import relation_graph
from fame.sense.base import View

from shapes import MEMBER_PARAMS

#: The cart's wheels with their axles, and the wheels alone.
CASTERS = [0, 1, 2, 3, 4, 5, 6, 7]
WHEELS = [0, 1, 2, 3]


def on_casters(population, target, parts=CASTERS):
    builder = Builder(population[target], f"{target}_on_casters", [], None)
    builder.insert(population["cart_0000"], parts)
    shape = builder.shape
    shape.lineage = builder.lineage(1, population)
    return shape


def test_a_carts_wheels_and_axles_are_a_set_of_casters_and_its_basket_is_not(population):
    member = population["cart_0000"]
    cart, contacts = member.shape, member.contacts
    assert [cart.part(p).label for p in WHEELS] == ["rolling"] * 4
    assert placement.is_casters(cart, CASTERS, contacts)
    assert not placement.is_casters(cart, WHEELS, contacts)  # wheels without their axles
    assert placement.is_casters(cart, WHEELS)  # ... are casters where nothing says so
    assert not placement.is_casters(cart, [0, 4], contacts)  # one caster is no set
    basket = [p.id for p in cart.parts if p.label == "storage"]
    assert not placement.is_casters(cart, CASTERS + basket, contacts)
    assert placement.rolls(cart)
    assert not placement.rolls(population["chair_0000"].shape)


@pytest.mark.parametrize("target", ["chair_0000", "desk_0007"])
def test_casters_go_under_the_legs_and_lift_the_shape_onto_them(population, target):
    source = population[target].shape
    shape = on_casters(population, target)
    step = shape.lineage["steps"][0]
    assert step["operation"] == "insertion" and step["placement"]["fit"] == "casters"
    lift = step["placement"]["lift"]
    assert 0.05 <= lift <= placement.CASTER_HEIGHT + 1e-6
    view = View(shape)
    assert view.bounds[0][2] == pytest.approx(source.vertices[:, 2].min(), abs=1e-6)
    wheels = [p.id for p in shape.parts if p.label == "rolling"]
    assert len(wheels) == 4 and all(p in view.grounded for p in wheels)
    # every leg is lifted by the casters' height and carried by one of them
    legs = [p.id for p in source.parts if p.name == "leg"]
    contacts = found_contacts(shape, MEMBER_PARAMS)
    assert len(contacts["graph"]["components"]) == 1
    graph = relation_graph(contacts)
    new = {p.id for p in shape.parts if p.meta["source"]["shape"] == "cart_0000"}
    for leg in legs:
        before = source.vertices[np.unique(source.faces[source.face_part == leg])]
        after = view.boxes[leg]
        assert after[0][2] == pytest.approx(before[:, 2].min() + lift, abs=1e-6)
        assert set(graph.neighbors(leg)) & new, f"leg {leg} stands on no caster"


@pytest.mark.parametrize("target", ["chair_0000", "desk_0007"])
def test_a_chair_or_a_desk_on_casters_passes_the_checks(population, target):
    # a desk needs no push handle for the cart's casters, and a caster's axle may reach
    # down near the floor
    shape = on_casters(population, target)
    checks = Checks(placement.BOUNDS, 0.25, True)
    found = found_contacts(shape, MEMBER_PARAMS)
    sources = {sid: m.shape for sid, m in population.items()}
    assert screen(shape, found, checks, lowest_parent(shape, population), sources) is None


def test_wheels_without_their_axles_are_inserted_as_any_group(population):
    # they touched no labelled part in the cart: a chair has no place for them
    with pytest.raises(Dropped, match="insertion impossible"):
        on_casters(population, "chair_0000", WHEELS)


def test_a_leg_may_stand_on_a_wheel_but_not_on_another_objects_board(population):
    from fame.sense import ends

    shape = on_casters(population, "chair_0000")
    sources = {sid: m.shape for sid, m in population.items()}
    axles = [p for p in shape.parts if p.label is None and p.name == "axle"]
    assert len(axles) == 4
    for label, standing in (("rolling", False), ("placement", True)):
        for part in axles:  # the legs stand on the axles' tops: call them wheels, or boards
            part.label = label
        assert bool(ends.on_boards(View(shape, sources=sources))) == standing


def test_casters_cost_little_under_a_shape_that_does_not_roll_and_much_under_a_cart(
        population):
    cart = population["cart_0000"]
    role = roles(cart)[tuple(CASTERS)]
    assert role.casters
    chair = insertion_cost(role, {"sitting", "leaning", "support"})
    assert chair == pytest.approx(COST["insertion"] + COST["casters"])
    assert insertion_cost(role, {"rolling", "placement", "storage"}) > chair + COST["stance"]
