"""The hybrids of the partial-matching experiment (:mod:`fame.functionality.experiment`).

Their recipes (``data/hybrids.yaml``, :func:`load_recipes`), how a recipe puts
its hybrid together from the parents (:data:`RECIPE_PLACES`,
:func:`compose_recipe`, :func:`make_hybrids`), and a hybrid's analysis points
and relation graph (:func:`analyse`).
"""

from __future__ import annotations

from pathlib import Path

from ..errors import FameError


#: How a recipe puts its hybrid together, and the part lists each way needs
#: besides ``parts_b`` (see :func:`compose_recipe`).
RECIPE_PLACES = {"exchange": ["replaced"], "insert": [], "beside": ["parts_a"],
                 "on_top": ["parts_a"]}


def load_recipes(path) -> list:
    """The hybrid recipes of a YAML file (see ``data/hybrids.yaml``).

    Raises
    ------
    FameError
        If the file is missing or a recipe lacks a field.
    """
    import yaml

    path = Path(path)
    if not path.is_file():
        raise FameError("hybrid recipes not found", path)
    data = yaml.safe_load(path.read_text()) or {}
    recipes = data.get("hybrids")
    if not isinstance(recipes, list) or not recipes:
        raise FameError("expected a non-empty list under 'hybrids'", path, "hybrids")
    for k, r in enumerate(recipes):
        for key in ["id", "a", "b", "parts_b", "place"] + RECIPE_PLACES.get(r.get("place"), []):
            if key not in r:
                raise FameError(f"recipe {k} lacks {key!r}", path, f"hybrids/{k}/{key}")
        if r["place"] not in RECIPE_PLACES:
            raise FameError(f"recipe {k} has place {r['place']!r}; choose from "
                            f"{', '.join(RECIPE_PLACES)}", path, f"hybrids/{k}/place")
    return recipes


def make_hybrids(recipes, parents_dir) -> list:
    """Compose the hybrids of ``recipes`` from the shapes ``parents_dir/ID.json``."""
    from ..geometry.shape import load_shape

    parents = {}
    for r in recipes:
        for key in (r["a"], r["b"]):
            if key not in parents:
                parents[key] = load_shape(Path(parents_dir) / f"{key}.json")
    return [compose_recipe(r, parents) for r in recipes]


def analyse(shape, params):
    """Analysis points and relation graph of a hybrid (default preprocessing)."""
    from ..geometry.contacts import relation_graph
    from ..geometry.preprocess import contacts, sample
    from .properties import ShapeProperties

    return ShapeProperties.from_cloud(sample(shape, params)), relation_graph(contacts(shape, params))


def compose_recipe(recipe, parents: dict, contacts=None):
    """The hybrid of one recipe (``beside``, ``on_top``, ``exchange`` or ``insert``), placed
    as the seed places it (:data:`fame.geometry.placement.THESIS`: no bounds, no snap):
    the experiment measures the searches on the thesis's kind of hybrid, not evolution's
    checks."""
    from ..geometry.compose import exchange, insert, join
    from ..geometry.placement import THESIS

    a, b = parents[recipe["a"]], parents[recipe["b"]]
    contacts = contacts or {}
    if recipe["place"] == "insert":
        shape = insert(a, b, recipe["parts_b"], recipe["id"], contacts.get(recipe["b"]),
                       THESIS, snapping=False)
    elif recipe["place"] == "exchange":
        shape = exchange(a, recipe["replaced"], b, recipe["parts_b"], recipe["id"],
                         contacts.get(recipe["a"]), contacts.get(recipe["b"]), THESIS,
                         snapping=False)
    else:
        shape = join(a, recipe["parts_a"], b, recipe["parts_b"], recipe["id"], recipe["place"])
    shape.meta["recipe"] = dict(recipe)
    return shape
