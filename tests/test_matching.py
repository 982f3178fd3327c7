"""Validity checks, hybrid composition and functionality partial matching.

The models are the small session models of ``conftest.trained`` (chair, table,
cart, shelf); the hybrid is a hand-built chair standing beside a table.
"""

import json
from pathlib import Path

import numpy as np
import pytest
from shapes import simple_chair, simple_table

from cli import run
from fame.geometry.compose import exchange, join
from fame.geometry.contacts import relation_graph
from fame.errors import FameError
from fame.functionality import experiment
from fame.functionality import matching as M
from fame.functionality.bank import ModelBank
from fame.functionality.exact import BoundInputs, box_distance, face_distance, score_bound
from fame.functionality.model import prepare, save_model
from fame.functionality.properties import ShapeProperties
from fame.library.primitives import box
from fame.geometry.preprocess import PreprocessParams, contacts
from fame.schemas import validate
from fame.geometry.shape import Part, Shape, save_shape
from fame.geometry.validity import Validity, inside_hull

PARAMS = PreprocessParams(contact_samples=5000)


def analysed(shape):
    """Properties and relation graph of a shape (default points, fast contacts)."""
    return ShapeProperties.of_shape(shape), relation_graph(contacts(shape, PARAMS))


def chain(n, gap=0.0, shape_id="chain", categories=("table",)):
    """``n`` boxes in a row along X, each touching the next (or ``gap`` apart)."""
    parts = [Part(i, "shelf_board", None) for i in range(n)]
    meshes = [box([i * (0.1 + gap), 0, 0], [i * (0.1 + gap) + 0.1, 0.3, 0.4]) for i in range(n)]
    return Shape.from_part_meshes(shape_id, list(categories), parts, meshes)


@pytest.fixture(scope="module")
def hybrid():
    """A chair beside a table (5 units), its properties and relation graph."""
    shape = join(simple_chair("c"), [0, 1, 2, 3, 4, 5], simple_table("t"), [0, 1, 2, 3, 4], "ct")
    props, graph = analysed(shape)
    return shape, props, graph


@pytest.fixture(scope="module")
def models(trained):
    return trained["models"]


def partial_shapes(hybrid, models):
    return M.PartialShapes(*hybrid, models)


# ---------------------------------------------------------------- validity
def test_connectivity_of_part_subsets():
    chair = simple_chair()
    v = Validity(chair, relation_graph(contacts(chair, PARAMS)))
    assert v.connected(v.full)
    assert v.connected(v.mask([0, 2]))  # seat and one leg
    assert not v.connected(v.mask([2, 3]))  # two legs alone
    assert not v.connected(0)
    assert v.parts(v.mask([5, 0])) == [0, 5]


def test_stability_uses_box_centres_over_the_ground_hull():
    chair = simple_chair()
    v = Validity(chair, relation_graph(contacts(chair, PARAMS)))
    assert v.stable(v.full)
    assert v.stable(v.mask([0, 1, 2, 3, 4, 5]))
    # a post with a long arm at its top: the centre of mass is beyond its foot
    arm = Shape.from_part_meshes("arm", [], [Part(0, "post"), Part(1, "rail")],
                                 [box([0, 0, 0], [0.1, 0.1, 1.0]), box([0.1, 0, 0.9], [1.5, 0.1, 1.0])])
    va = Validity(arm, relation_graph(contacts(arm, PARAMS)))
    assert va.connected(va.full) and not va.stable(va.full)
    assert va.stable(va.mask([0]))
    assert va.report() == {"connected": True, "stable": False}


def test_inside_hull_degenerate_cases():
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    assert inside_hull(np.array([0.5, 0.5]), square, 1e-9)
    assert not inside_hull(np.array([1.5, 0.5]), square, 1e-9)
    line = np.array([[0, 0], [1, 0], [2, 0]], float)
    assert inside_hull(np.array([1.0, 0.0]), line, 1e-9)
    assert not inside_hull(np.array([1.0, 0.1]), line, 1e-9)
    assert inside_hull(np.array([3.0, 4.0]), np.array([[3.0, 4.0]]), 1e-9)


# ---------------------------------------------------------------- composing
def test_join_beside_touches_and_records_the_lineage(hybrid):
    shape, _, graph = hybrid
    lin = shape.lineage
    assert lin["parents"] == ["c", "t"] and lin["operation"] == "compose-beside"
    assert lin["parent_parts"] == {"c": [0, 1, 2, 3, 4, 5], "t": [6, 7, 8, 9, 10]}
    assert lin["parent_categories"] == {"c": ["chair"], "t": ["table"]}
    assert shape.categories == ["chair", "table"]
    import networkx as nx

    assert nx.is_connected(graph)
    chair = shape.subset(lin["parent_parts"]["c"])
    table = shape.subset(lin["parent_parts"]["t"])
    assert table.vertices[:, 0].min() >= chair.vertices[:, 0].max() - 0.02  # side by side
    assert abs(table.vertices[:, 2].min() - chair.vertices[:, 2].min()) < 1e-9  # both on the floor
    assert validate(shape.to_json(), "shape") is None


def test_join_on_top_rests_on_the_first_shape():
    shape = join(simple_table("t"), [0, 1, 2, 3, 4], simple_chair("c"), [0, 1, 2, 3, 4, 5], "tc",
                 "on_top")
    chair = shape.subset(shape.lineage["parent_parts"]["c"])
    assert abs(chair.vertices[:, 2].min() - 0.75) < 0.02  # on the table top
    assert relation_graph(contacts(shape, PARAMS)).number_of_edges() >= 9


def test_join_a_shape_to_itself_keeps_both_part_sets():
    chair = simple_chair("c")
    shape = join(chair, chair.part_ids, chair, chair.part_ids, "cc")
    assert shape.lineage["parents"] == ["c", "c_b"]
    assert shape.lineage["parent_parts"] == {"c": [0, 1, 2, 3, 4, 5], "c_b": [6, 7, 8, 9, 10, 11]}
    assert [2, 3, 4, 5] in M.shape_units(shape) and [8, 9, 10, 11] in M.shape_units(shape)


def test_join_and_exchange_refuse_bad_requests():
    table = simple_table("t")
    shape = exchange(table, [1, 2, 3, 4], simple_chair("c"), [2, 3, 4, 5], "legs")
    assert shape.lineage["replaced"] == [1, 2, 3, 4] and len(shape.parts) == 5
    with pytest.raises(FameError, match="unknown"):
        join(table, [0, 9], simple_chair(), [0], "x")
    with pytest.raises(FameError, match="placement"):
        join(table, [0], simple_chair(), [0], "x", "exchange")
    with pytest.raises(FameError, match="needs parts to replace"):
        exchange(table, [], simple_chair(), [0], "x")


# ---------------------------------------------------------------- model bank
def test_bank_scores_like_each_model_alone(hybrid, models):
    shape, props, _ = hybrid
    for parts in (None, [0, 1, 2, 3, 4, 5], [6, 7, 8, 9, 10]):
        keep, feats = props.features(parts)
        pts = props.points[keep]
        prep = prepare(feats, pts)
        together = ModelBank(list(models.values())).evaluate(prep)
        for ev, model in zip(together, models.values()):
            alone = model.evaluate(feats, pts)
            assert abs(ev.score - alone.score) < 1e-5
            assert np.allclose(ev.W, alone.W, atol=1e-5)
            assert np.allclose(ev.unary_terms, alone.unary_terms, atol=1e-6)


def test_a_replaced_alpha_is_used_at_once(hybrid, models):
    import dataclasses

    shape, props, _ = hybrid
    keep, feats = props.features()
    model = dataclasses.replace(models["chair"])
    before = model.evaluate(feats, props.points[keep]).score
    model.alpha = np.full_like(model.alpha, 1 / len(model.alpha))
    fresh = dataclasses.replace(model)  # no cached bank
    after = model.evaluate(feats, props.points[keep]).score
    assert after != before and after == fresh.evaluate(feats, props.points[keep]).score


def test_score_bound_is_an_upper_bound(hybrid, models):
    shape, props, graph = hybrid
    ps = M.PartialShapes(shape, props, graph, models)
    for units in range(1, 1 << len(ps.units)):
        mask = ps.of_units(units)
        inputs = BoundInputs(*ps.features(mask))
        for c, model in models.items():
            assert ps.raw(mask, c) <= score_bound(model, inputs) + 1e-9


def test_relaxed_distances_are_exact_on_simple_cases():
    u = np.array([[[0.5, 0.5, 0.0, 0.0]]])
    # mass 0.5 outside two occupied bins: 0.25 + 0.25 / 2
    assert np.isclose(face_distance(u, np.array([[True, False, True, False]]))[0, 0], 0.375)
    assert face_distance(u, np.array([[True, True, False, False]]))[0, 0] == 0
    lo, hi = np.array([[0.0, 0.0, 0.0, 0.0]]), np.array([[0.3, 1.0, 1.0, 1.0]])
    # the closest h is u + 1/15 clipped: (0.3, 17/30, 1/15, 1/15)
    assert np.isclose(box_distance(u, lo, hi)[0, 0], 0.2 ** 2 + 3 / 15 ** 2, atol=1e-9)


# ---------------------------------------------------------------- searches
def test_units_are_symmetry_groups(hybrid):
    assert M.shape_units(hybrid[0]) == [[0], [1], [2, 3, 4, 5], [6], [7, 8, 9, 10]]


def test_searched_categories(hybrid, models):
    shape = hybrid[0]
    assert M.searched_categories(shape, models) == ["chair", "table"]
    assert M.searched_categories(shape, models, ["cart"]) == ["cart"]
    lone = simple_chair()
    lone.categories = []
    assert M.searched_categories(lone, models) == list(models)
    with pytest.raises(FameError, match="no model for categories"):
        M.searched_categories(shape, models, ["sofa"])


@pytest.mark.parametrize("method", M.METHODS)
def test_every_search_is_well_formed(hybrid, models, method):
    ps = partial_shapes(hybrid, models)
    m = M.match(ps, method)
    assert set(m.scores) == set(models) and set(m.best) == set(models)
    assert m.relevant == M.searched_categories(ps.shape, models) == ["chair", "table"]
    assert m.s_p == max(m.scores[c] for c in m.relevant)
    assert m.s_m == sum(m.scores[c] >= M.THETA for c in m.relevant)
    assert 1 <= m.evaluations <= 2 ** len(ps.units)
    for c, best in m.best.items():
        mask = ps.validity.mask(best["parts"])
        assert ps.valid(mask)[0], (method, c)  # only connected partial shapes are kept
        expected = ps.score(mask, c, penalise=method.endswith("beam"))
        assert m.scores[c] in (0.0, pytest.approx(expected) if mask != ps.full else m.scores[c])
        if not m.space_free[c]:
            assert m.scores[c] == 0.0
    artefact = M.scores_artefact(ps, m)
    validate(artefact, "scores")


def test_combinatorial_is_the_best_over_connected_stable_subsets(hybrid, models):
    ps = partial_shapes(hybrid, models)
    m = M.combinatorial(ps)
    masks = [ps.full] + [ps.of_units(u) for u in range(1, (1 << len(ps.units)) - 1)]
    masks = [mask for mask in masks if all(ps.valid(mask)) or mask == ps.full]
    for c in models:  # partial shapes that block the category's space count as 0
        candidates = [ps.score(mask, c) for mask in masks if ps.space_free(mask, c)]
        assert m.scores[c] == pytest.approx(max(candidates, default=0.0))
        assert m.space_free[c] == bool(candidates)
    # the chair's best partial shape is the chair
    assert m.best["chair"]["parts"] == [0, 1, 2, 3, 4, 5] and m.scores["chair"] > 0.9


def test_exact_categories_equals_combinatorial_with_fewer_evaluations(hybrid, models):
    comb = M.combinatorial(partial_shapes(hybrid, models))
    exact = M.match(partial_shapes(hybrid, models), "exact-categories")
    assert exact.method == "exact-categories" and exact.params["goal"] == "categories"
    assert exact.searched == ["chair", "table"]
    for c in exact.searched:
        assert exact.scores[c] == comb.scores[c]
    assert (exact.s_p, exact.s_m) == (comb.s_p, comb.s_m)
    assert exact.evaluations <= comb.evaluations
    assert exact.params["bounded"] == comb.evaluations - 1  # every connected, stable proper subset


def test_exact_equals_combinatorial_s_p_and_s_m_with_no_more_evaluations(hybrid, models):
    comb = M.combinatorial(partial_shapes(hybrid, models))
    full = M.match(partial_shapes(hybrid, models), "exact-categories")
    exact = M.match(partial_shapes(hybrid, models), "exact")
    assert exact.method == "exact" and exact.params["goal"] == "shape"
    assert (exact.s_p, exact.s_m) == (comb.s_p, comb.s_m)
    top = max(exact.relevant, key=lambda c: exact.scores[c])
    assert exact.scores[top] == comb.scores[top] == comb.s_p
    for c in exact.relevant:  # every category is on the same side of THETA
        assert (exact.scores[c] >= M.THETA) == (comb.scores[c] >= M.THETA)
    assert exact.evaluations <= full.evaluations


def test_exact_search_goal_is_checked(hybrid, models):
    from fame.functionality.exact import exact

    with pytest.raises(FameError, match="unknown exact-search goal 'all'; choose from shape"):
        exact(partial_shapes(hybrid, models), goal="all")


def test_reverse_beam_finds_the_chair_and_stops_at_theta(hybrid, models):
    m = M.beam(partial_shapes(hybrid, models), reverse=True, width=2)
    assert m.best["chair"]["parts"] == [0, 1, 2, 3, 4, 5] and m.scores["chair"] >= M.THETA
    narrow = M.beam(partial_shapes(hybrid, models), reverse=True, width=1)
    # width 1 expands one partial shape per level: the whole shape, then at most n, n - 1, ...
    units = len(M.shape_units(hybrid[0]))
    assert 0 < narrow.evaluations <= units * (units + 1) // 2


def test_beam_keeps_every_relevant_category_best_partial_shape_it_meets(hybrid, models):
    ps = partial_shapes(hybrid, models)
    m = M.beam(ps, reverse=True, width=2)
    met = ps.scored()  # a fresh visited table: the whole shape and what the beam met
    assert len(met) == m.evaluations
    for c in m.relevant:  # searched or not, each takes the best free partial shape met
        seen = [ps.score(mask, c, penalise=mask != ps.full) for mask in met
                if ps.space_free(mask, c)]
        assert m.scores[c] == pytest.approx(max(seen, default=0.0)), c


def test_categories_already_at_theta_are_not_searched(models):
    chair = simple_chair()
    ps = M.PartialShapes(chair, *analysed(chair), models)
    assert ps.whole["chair"]["score"] >= M.THETA
    m = M.beam(ps)
    assert m.searched == [] and m.evaluations == 1


def test_simplified_scores_the_parents_part_sets(hybrid, models):
    m = M.simplified(partial_shapes(hybrid, models))
    assert m.evaluations == 3
    lone = simple_chair()
    assert M.simplified(M.PartialShapes(lone, *analysed(lone), models)).evaluations == 1


# ---------------------------------------------------------------- bad input
def test_one_part_shape_gives_the_whole_shape_scores(models):
    one = chain(1)
    ps = M.PartialShapes(one, *analysed(one), models)
    for method in M.METHODS:
        m = M.match(M.PartialShapes(one, ps.props, relation_graph(contacts(one, PARAMS)), models),
                    method, categories=["table"])
        assert m.evaluations == 1 and m.scores["table"] in (0.0, ps.whole["table"]["score"])


def test_forty_parts_are_refused_by_the_exhaustive_searches(models):
    many = chain(40)
    props, graph = analysed(many)
    ps = M.PartialShapes(many, props, graph, models)
    with pytest.raises(FameError, match=r"combinatorial search refuses 40 units \(at most 12"):
        M.combinatorial(ps)
    with pytest.raises(FameError, match="exact search refuses 40 units"):
        M.match(ps, "exact", categories=["table"])
    m = M.beam(ps, width=1, categories=["shelf"])  # a chain: only its ends can go
    assert m.evaluations <= 2 * 40


def test_disconnected_shape_scores_its_components(models):
    apart = chain(3, gap=0.2)
    props, graph = analysed(apart)
    assert graph.number_of_edges() == 0
    ps = M.PartialShapes(apart, props, graph, models)
    assert ps.validity.report()["connected"] is False
    m = M.combinatorial(ps)
    assert m.evaluations == 4  # the whole shape and its three boxes
    assert all(len(b["parts"]) in (1, 3) for b in m.best.values())
    # the beams cannot pass through disconnected subsets: the whole shape's scores stand
    for reverse in (True, False):
        beam = M.beam(M.PartialShapes(apart, props, graph, models), reverse, start_units=1)
        assert beam.evaluations == 1


def test_bad_beam_parameters(hybrid, models):
    with pytest.raises(FameError, match="beam width"):
        M.beam(partial_shapes(hybrid, models), width=0)
    with pytest.raises(FameError, match="unknown matching method"):
        M.match(partial_shapes(hybrid, models), "greedy")


# ---------------------------------------------------------------- CLI and experiment
@pytest.fixture(scope="module")
def saved(tmp_path_factory, models, hybrid):
    root = tmp_path_factory.mktemp("matching")
    for kind, model in models.items():
        save_model(model, root / "models" / f"{kind}.npz")
    save_shape(hybrid[0], root / "ct.json")
    return root




def test_cli_match_writes_a_valid_artefact(saved, capsys):
    out_file = saved / "ct.scores.json"
    code, out, _ = run(capsys, "match", saved / "ct.json", "--models", saved / "models",
                       "--method", "exact", "-o", out_file, "--json")
    assert code == 0
    printed = json.loads(out)
    assert printed == json.loads(out_file.read_text())
    assert printed["method"] == "exact" and printed["searched"] == ["chair", "table"]
    assert printed["categories"]["chair"]["best_parts"] == [0, 1, 2, 3, 4, 5]
    code, out, _ = run(capsys, "match", saved / "ct.json", "--models", saved / "models",
                       "--method", "forward-beam", "--start-parts", "2", "--categories", "table")
    assert code == 0 and json.loads(out)["params"] == {"width": 2, "start_parts": 2}


def test_cli_match_errors(saved, capsys, tmp_path):
    code, _, err = run(capsys, "match", saved / "ct.json", "--models", saved / "models",
                       "--categories", "sofa")
    assert code == 1 and "no model for categories ['sofa']" in err
    other = contacts(simple_chair(), PARAMS)
    (tmp_path / "c.json").write_text(json.dumps(other))
    code, _, err = run(capsys, "match", saved / "ct.json", "--models", saved / "models",
                       "--contacts", tmp_path / "c.json")
    assert code == 1 and "contacts are of parts" in err
    code, _, err = run(capsys, "match", saved / "ct.json", "--models", saved / "models",
                       "--method", "greedy")
    assert code == 2


def test_experiment_tables_and_summary(hybrid, models, tmp_path):
    shape = hybrid[0]
    shape.meta["recipe"] = {"id": shape.id}
    result = experiment.run([shape], models, PARAMS, repeats=1)
    entry = result["shapes"][0]
    assert set(entry["methods"]) == set(experiment.RUNS)
    assert entry["parent_categories"] == ["chair", "table"] and entry["units"] == 5
    summ = result["summary"]
    assert summ["exact_equals_combinatorial"] == 1 and summ["full_lower_than_partial"] in (0, 1)
    assert summ["exact_categories_equals_combinatorial"] == 1
    rev = entry["methods"]["reverse-beam-w2"]["evaluations"]
    assert summ["exact_over_reverse_w2_evaluations_total"] == round(
        entry["methods"]["exact"]["evaluations"] / rev, 3)
    text = experiment.tables_markdown(result, "sheets")
    for number in ("5.1", "5.5", "5.8", "5.9"):
        assert f"Table {number}" in text
    assert "[ct](sheets/ct.png)" in text


def test_recipes_are_checked(tmp_path):
    (tmp_path / "r.yaml").write_text("hybrids:\n  - id: x\n    a: chair\n")
    with pytest.raises(FameError, match="recipe 0 lacks 'b'"):
        experiment.load_recipes(tmp_path / "r.yaml")
    (tmp_path / "r.yaml").write_text("hybrids:\n  - {id: x, a: c, b: d, parts_b: [1], place: beside}\n"
                                     "  - {id: y, a: c, b: d, parts_b: [1], place: exchange}\n")
    with pytest.raises(FameError, match="recipe 0 lacks 'parts_a'"):
        experiment.load_recipes(tmp_path / "r.yaml")
    (tmp_path / "r.yaml").write_text("hybrids:\n  - {id: y, a: c, b: d, parts_b: [1], place: exchange}\n")
    with pytest.raises(FameError, match="recipe 0 lacks 'replaced'"):
        experiment.load_recipes(tmp_path / "r.yaml")
    (tmp_path / "r.yaml").write_text("hybrids:\n  - {id: y, a: c, b: d, parts_b: [1], place: under}\n")
    with pytest.raises(FameError, match="place 'under'; choose from exchange, insert, beside"):
        experiment.load_recipes(tmp_path / "r.yaml")
    with pytest.raises(FameError, match="not found"):
        experiment.load_recipes(tmp_path / "missing.yaml")


# ---------------------------------------------------------------- real shapes
def _ikea_models():
    from fame.datasets import ikea_models

    return ikea_models()


@pytest.mark.skipif(not _ikea_models(), reason="IKEA real data absent")
def test_exact_equals_combinatorial_on_real_shapes(models, tmp_path):
    from fame.importer import import_shape
    from fame.geometry.shape import load_shape

    checked = 0
    for model in _ikea_models()[::12]:  # five models spread over the set
        try:
            shape = load_shape(import_shape(model, tmp_path))
        except FameError:
            continue
        props, graph = analysed(shape)
        comb = M.combinatorial(M.PartialShapes(shape, props, graph, models), list(models))
        exact = M.match(M.PartialShapes(shape, props, graph, models), "exact-categories",
                        categories=list(models))
        for c in exact.searched:
            assert exact.scores[c] == comb.scores[c], (shape.id, c)
        quick = M.match(M.PartialShapes(shape, props, graph, models), "exact",
                        categories=list(models))
        assert (quick.s_p, quick.s_m) == (comb.s_p, comb.s_m), shape.id
        assert quick.evaluations <= exact.evaluations
        checked += 1
    assert checked >= 3


# ---------------------------------------------------------------- random offspring
def test_offspring_benchmark_searches_valid_crossover_children(models):
    parents = {"c": simple_chair("c"), "t": simple_table("t")}
    result = experiment.offspring_benchmark(parents, models, PARAMS, count=2, seed=1,
                                            units=(2, 6))
    rows, summary = result["offspring"], result["summary"]
    assert len(rows) == summary["offspring"] == 2
    for row in rows:
        assert 2 <= row["units"] <= 6
        assert row["recipe"]["place"] in ("exchange", "insert") and row["recipe"]["id"] == row["id"]
        assert set(row["methods"]) == set(experiment.OFFSPRING_RUNS)
        comb, exact = row["methods"]["combinatorial"], row["methods"]["exact-categories"]
        for c in exact["searched"]:
            assert exact["best"][c]["score"] == comb["best"][c]["score"]
        assert (row["methods"]["exact"]["s_p"], row["methods"]["exact"]["s_m"]) == (
            comb["s_p"], comb["s_m"])
        assert row["methods"]["reverse-beam-w2"]["evaluations"] >= 1
    assert summary["exact_equals_combinatorial"] == summary[
        "exact_categories_equals_combinatorial"] == 1.0
    assert 0 <= summary["reverse_w2_within_0.02_of_combinatorial_s_p"] <= 1
    assert experiment.offspring_summary([]) == {"offspring": 0}


def test_multifunctional_offspring_benchmark_keeps_children_serving_both_parents(models):
    parents = {"c": simple_chair("c"), "t": simple_table("t")}
    result = experiment.offspring_benchmark(parents, models, PARAMS, count=2, seed=1,
                                            units=(2, 6), multifunctional=True)
    assert result["multifunctional"] is True
    assert result["offspring"], "no child of a chair and a table serves both"
    for row in result["offspring"]:
        best = row["methods"]["combinatorial"]["best"]
        assert best["chair"]["score"] >= M.THETA and best["table"]["score"] >= M.THETA
        assert row["methods"]["combinatorial"]["s_m"] == 2
    summary = result["summary"]
    total = summary["reverse_w2_over_combinatorial_evaluations_total"]
    rows = result["offspring"]
    assert total == round(sum(r["methods"]["reverse-beam-w2"]["evaluations"] for r in rows)
                          / sum(r["methods"]["combinatorial"]["evaluations"] for r in rows), 3)


def test_crossover_offspring_are_connected_stable_and_sized(models):
    parents = {"c": simple_chair("c"), "t": simple_table("t")}
    recipes, _ = experiment.crossover_candidates(parents, PARAMS)
    assert {r["place"] for r in recipes} == {"exchange", "insert"}
    assert len({r["id"] for r in recipes}) == len(recipes)
    found = experiment.crossover_offspring(parents, models, PARAMS, count=3, seed=0, units=(2, 6))
    assert found
    for child, props, graph in found:
        ps = M.PartialShapes(child, props, graph, models)
        assert ps.valid(ps.full) == (True, True)
        assert 2 <= len(M.shape_units(child)) <= 6
        assert child.lineage["operation"] in ("exchange", "insertion")
        assert child.meta["recipe"]["id"] == child.id


def test_cli_hybrids_writes_multifunctional_recipes(saved, models, capsys, tmp_path):
    save_shape(simple_chair("c"), tmp_path / "c.json")
    code, _, err = run(capsys, "hybrids", tmp_path, "--models", saved / "models")
    assert code == 1 and "at least two parent shapes" in err
    save_shape(simple_table("t"), tmp_path / "t.json")
    out_file = tmp_path / "h.yaml"
    code, out, err = run(capsys, "hybrids", tmp_path, "--models", saved / "models", "--count", "1",
                         "--min-units", "2", "--max-units", "8", "-o", out_file)
    assert code == 0 and out == out_file.read_text() and "offspring 1/1" in err
    recipes = experiment.load_recipes(out_file)
    assert len(recipes) == 1 and recipes[0]["place"] in ("exchange", "insert")
    child = experiment.make_hybrids(recipes, tmp_path)[0]
    result = M.combinatorial(M.PartialShapes(child, *analysed(child), models))
    assert result.relevant == ["chair", "table"] and result.s_m == 2  # both parents served


def test_config_offers_every_experiment_run_for_the_gallery():
    import yaml

    schema = yaml.safe_load(open(Path(__file__).parents[1] / "schemas" / "config.schema.yaml"))
    enum = schema["properties"]["gallery"]["properties"]["scores"]["enum"]
    assert enum == list(experiment.RUNS)
