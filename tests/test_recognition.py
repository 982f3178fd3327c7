"""Recognising shapes: the relevance-weight learning, score margins, and the category
the models give a shape that comes without one."""

from __future__ import annotations

import numpy as np
import pytest

from fame.functionality.evaluation import (accepted_categories, ceiling_stats, margin,
                                           margin_ceiling, margin_stats, renormalised,
                                           thesis_stats, top1, top1_by_weight)
from fame.functionality.model import RECOGNITION_INSIDE_WEIGHT, CategoryModel
from fame.functionality.predict import categorise, predict_category, source_names_category
from fame.functionality.train import ranking_weights
from fame.vocab import CATEGORIES


def _auc(d, inside):
    a, b = d[inside], d[~inside]
    return float((a[:, None] < b[None, :]).mean())


def test_ranking_weights_favour_the_terms_that_separate():
    rng = np.random.default_rng(0)
    inside = np.arange(120) < 20
    terms = rng.random((120, 4))
    terms[inside, 0] *= 0.3  # term 0 separates the category from the others
    terms[:, 1] *= 5  # term 1 is large noise
    alpha = ranking_weights(terms, inside)
    assert alpha.min() >= 0 and alpha.sum() == pytest.approx(1)
    assert alpha[0] > 0.5 and alpha[0] > 3 * alpha[1]
    uniform = np.full(4, 0.25)
    assert _auc(terms @ alpha, inside) > _auc(terms @ uniform, inside)


def test_ranking_weights_stay_uniform_without_evidence():
    terms = np.ones((30, 5))
    inside = np.arange(30) < 10
    assert np.allclose(ranking_weights(terms, inside), 0.2)
    assert np.allclose(ranking_weights(terms, np.ones(30, bool)), 0.2)  # nothing outside


def test_margin_is_own_minus_best_other():
    scores = {"chair": (0.9, 0.95), "stool": (0.8, 0.85), "table": (0.5, 0.2)}
    assert margin(scores, "chair") == pytest.approx(0.10)
    assert margin(scores, "stool") == pytest.approx(-0.10)
    stats = margin_stats([0.1, 0.2, 0.3, -0.1], "ikea_")
    assert stats == {"ikea_margin_median": 0.15, "ikea_margin_p10": pytest.approx(-0.04)}
    assert margin_stats([]) == {"margin_median": None, "margin_p10": None}


def _distributions(category, inside, outside):
    return CategoryModel(category, [], [], {}, np.zeros((0, 0)), np.zeros(0), np.zeros((0, 2, 3)),
                         np.sort(np.asarray(inside, float)), np.sort(np.asarray(outside, float)))


def _three_models():
    # 2 shapes inside and 8 outside every model: the thesis's w2 = 0.8
    return {c: _distributions(c, [0.9, 0.95], np.linspace(0.1, 0.8, 8))
            for c in ("chair", "stool", "table")}


def test_the_margin_ceiling_is_set_by_the_best_other_categorys_outside_rank():
    models = _three_models()
    raw = {"chair": 0.97, "stool": 0.75, "table": 0.2}  # stool: below its insiders, above 7 of 8
    scores = renormalised(models, raw, None)
    assert models["stool"].ranks(0.75) == (0.0, 0.875)
    assert models["stool"].outside_weight == pytest.approx(0.8)
    assert scores["stool"][1] == pytest.approx(0.7)  # w2 * p2, the least it can give
    bound, p2 = margin_ceiling(models, scores, "chair", None)
    assert p2 == pytest.approx(0.875) and bound == pytest.approx(1 - 0.8 * 0.875)
    assert scores["chair"][1] == 1.0  # above all its insiders and outsiders: the bound is reached
    assert margin(scores, "chair") == pytest.approx(bound)
    raw["chair"] = 0.92  # between its two insiders: p1 = 0.5, at most 0.2 * 0.5 + 0.8 = 0.9
    scores = renormalised(models, raw, None)
    assert margin_ceiling(models, scores, "chair", None)[0] == pytest.approx(0.9 - 0.7)
    assert margin(scores, "chair") == pytest.approx(0.9 - 0.7)
    # recognition's equal weights: chair 0.5 * 0.5 + 0.5 * 1, stool 0.5 * 0.875
    scores = renormalised(models, raw, RECOGNITION_INSIDE_WEIGHT)
    assert scores["chair"][1] == pytest.approx(0.75) and scores["stool"][1] == pytest.approx(0.4375)
    assert margin_ceiling(models, scores, "chair")[0] == pytest.approx(0.75 - 0.4375)
    assert margin(scores, "chair") == pytest.approx(0.3125)
    assert ceiling_stats([(0.4, 0.75), (0.2, 1.0), (0.3, 0.9)]) == {
        "margin_ceiling_median": 0.3, "best_other_p2_median": 0.9}
    assert ceiling_stats([], "ikea_") == {"ikea_margin_ceiling_median": None,
                                          "ikea_best_other_p2_median": None}


def test_recognition_weighs_how_a_shape_ranks_among_a_categorys_own_shapes():
    models = _three_models()
    models["chair"] = _distributions("chair", [0.9, 0.95], [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.94, 0.96])
    assert models["chair"].weights() == pytest.approx((0.2, 0.8))
    assert models["chair"].weights(0.5) == (0.5, 0.5)
    # chair: typical of its own shapes (p1 = 0.5), above 6 of 8 outsiders; stool: below
    # every one of its own shapes, above all its outsiders
    raw = {"chair": 0.92, "stool": 0.85, "table": 0.2}
    thesis = renormalised(models, raw, None)
    assert thesis["chair"][1] == pytest.approx(0.2 * 0.5 + 0.8 * 0.75)
    assert thesis["stool"][1] == pytest.approx(0.8)
    assert top1(thesis) == "stool"
    recognition = renormalised(models, raw)
    assert recognition == renormalised(models, thesis, RECOGNITION_INSIDE_WEIGHT)
    assert recognition["chair"][1] == pytest.approx(0.625) and recognition["stool"][1] == 0.5
    assert top1(recognition) == "chair"
    by_weight = top1_by_weight(models, [("chair", recognition)])
    assert by_weight["shares"] == 0.0 and by_weight["0.5"] == 1.0 and len(by_weight) == 6
    stats = thesis_stats(models, [("chair", recognition)])
    assert stats["thesis_top1"] == 0.0 and stats["thesis_margin_median"] == pytest.approx(-0.1)
    empty = thesis_stats(models, [], "ikea_", accept={})
    assert set(empty) == {"ikea_thesis_top1", "ikea_thesis_top1_strict", "ikea_thesis_margin_median",
                          "ikea_thesis_margin_p10", "ikea_thesis_margin_ceiling_median",
                          "ikea_thesis_best_other_p2_median"} and set(empty.values()) == {None}
    lone = _distributions("chair", [0.9, 0.95], [])  # nothing outside: p1 alone
    assert lone.weights(0.5) == (1.0, 0.0) and lone.normalise(0.92, 0.5) == 0.5


def test_accepted_categories_name_only_categories():
    accept = accepted_categories()
    assert accept["table"] == {"desk"}
    for category, others in accept.items():
        assert category in CATEGORIES and others <= set(CATEGORIES) and category not in others


def test_a_shape_without_category_gets_the_predicted_one(trained, tmp_path):
    from fame.library import generate
    from fame.geometry.shape import load_shape, save_shape

    shape = generate("table", 1, 0)  # a held-out table
    shape.categories = []
    path = tmp_path / f"{shape.id}.json"
    save_shape(shape, path)
    guess = categorise(path, trained["models"])
    assert guess["category"] == "table" and guess["source"] == "predicted"
    assert set(guess["scores"]) == set(trained["models"])
    assert guess["margin"] == pytest.approx(guess["scores"]["table"] - max(
        v for c, v in guess["scores"].items() if c != "table"), abs=1e-3)
    saved = load_shape(path)
    assert saved.categories == ["table"]
    assert saved.meta["category_prediction"] == guess


def test_a_shape_with_a_category_keeps_it(trained, tmp_path):
    from fame.library import generate
    from fame.geometry.shape import save_shape

    shape = generate("chair", 1, 0)
    path = tmp_path / f"{shape.id}.json"
    save_shape(shape, path)
    before = path.read_bytes()
    assert categorise(path, trained["models"]) is None
    assert path.read_bytes() == before
    assert predict_category(shape, trained["models"])["category"] in trained["models"]


def test_source_names_category(tmp_path):
    model = tmp_path / "m"
    model.mkdir()
    assert not source_names_category(model)  # no manifest
    (model / "manifest.json").write_text('{"category": "bookcase"}')
    assert source_names_category(model)
    (model / "manifest.json").write_text('{"category": "spaceship"}')
    assert not source_names_category(model)
    assert not source_names_category(tmp_path / "chair.obj")


def test_fame_import_with_models_predicts_the_category(trained, tmp_path, capsys):
    from fame.cli import main
    from fame.functionality.model import save_model
    from fame.library import generate
    from fame.geometry.shape import load_shape

    models = tmp_path / "models"
    for category, model in trained["models"].items():
        save_model(model, models / f"{category}.npz")
    shape = generate("chair", 1, 0)  # a held-out chair, as a folder of part meshes
    src = tmp_path / "my_chair"
    src.mkdir()
    for part in shape.parts:
        shape.part_mesh(part.id).export(src / f"part_{part.id:02d}.obj")
    main(["import", str(src), "-o", str(tmp_path / "out"), "--up", "z", "--models", str(models)])
    out = capsys.readouterr().out
    saved = load_shape(tmp_path / "out" / "my_chair.json")
    assert saved.meta["category_prediction"]["category"] == saved.categories[0] == "chair"
    assert "category predicted: chair" in out



def test_with_a_descriptor_bank_the_route_names_the_category_and_says_why(trained, tmp_path):
    from fame.views import lfd
    from fame.functionality.recognition import load_bank, named, save_bank
    from fame.library import generate

    rows = [(lfd.descriptor(s), s.categories[0], s.id) for s, _, _ in trained["items"]]
    save_bank(tmp_path / "recognition.bank", rows)
    bank = load_bank(tmp_path / "recognition.bank")
    assert bank[1] == [r[1] for r in rows] and bank[0].shape == (len(rows), *rows[0][0].shape)
    shape = generate("cart", 1, 0)  # a held-out cart
    shape.categories = []
    guess = predict_category(shape, trained["models"], bank, route=(3, 0.3))
    alone = predict_category(shape, trained["models"])
    assert guess["route"] == {"k": 3, "beta": 0.3} and len(guess["neighbours"]) == 3
    assert guess["models_category"] == alone["category"] and guess["scores"] == alone["scores"]
    assert guess["category"] == named(guess["scores"], guess["neighbours"], 3, 0.3) == "cart"
    assert guess["neighbours"].count("cart") >= 2  # its nearest training shapes are carts
    # beta 0: the models alone
    assert predict_category(shape, trained["models"], bank, (3, 0.0))["category"] == \
        alone["category"]


def test_a_broken_bank_is_one_clear_error(tmp_path):
    from fame.errors import FameError
    from fame.functionality.recognition import load_bank

    (tmp_path / "recognition.bank").write_bytes(b"not an archive")
    with pytest.raises(FameError, match="not a recognition bank"):
        load_bank(tmp_path / "recognition.bank")
