"""Grouped cross-validation on real furniture: groups, folds and the evaluation's pieces."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from shapes import export_model

from fame.datasets import REAL_SETS, grouped_folds, product_of, real_set_models, realdata_dir


def model_folder(root: Path, source: str, name: str, word: str) -> Path:
    folder = root / source / name
    folder.mkdir(parents=True)
    (folder / "manifest.json").write_text(json.dumps({"name": name, "category": word}))
    return folder


def test_an_ikea_product_is_one_group_across_both_sets_and_a_coseg_chair_its_own(tmp_path):
    a = model_folder(tmp_path, "ikea", "table_lack_0825", "table")
    b = model_folder(tmp_path, "ikea_manuals", "table_lack", "table")
    c = model_folder(tmp_path, "ikea", "tvunit_lack_0829", "tvunit")
    d = model_folder(tmp_path, "ikea_manuals", "chair_applaro_2", "chair")
    e = model_folder(tmp_path, "ikea", "tvunit_0406", "tvunit")
    f = model_folder(tmp_path, "ikea", "swivel_chair_0700", "swivel")
    g = model_folder(tmp_path, "coseg_chairs", "coseg_chair_0002", "chair")
    assert product_of(a) == product_of(b) == product_of(c) == "ikea:lack"
    assert product_of(d) == "ikea:applaro"
    assert product_of(e) == "ikea:tvunit_0406"
    assert product_of(f) == "ikea:chair"
    assert product_of(g) == "coseg_chairs:coseg_chair_0002"


def test_grouped_folds_keep_a_group_together_and_balance_the_folds():
    groups = ["a"] * 6 + ["b"] * 3 + ["c"] * 3 + [f"s{i}" for i in range(18)]
    folds = grouped_folds(groups, 5, seed=3)
    for g in set(groups):
        assert len({f for f, h in zip(folds, groups) if h == g}) == 1
    sizes = [folds.count(k) for k in range(5)]
    assert max(sizes) - min(sizes) <= 1 and sum(sizes) == len(groups)
    assert grouped_folds(groups, 5, seed=3) == folds  # the same seed, the same folds
    with pytest.raises(ValueError):
        grouped_folds(groups, 1)


@pytest.mark.skipif(realdata_dir() is None, reason="real data absent")
def test_no_real_product_falls_in_two_folds():
    models = [m for s in REAL_SETS for m in real_set_models(s)]
    groups = [product_of(m) for m in models]
    folds = grouped_folds(groups, 5)
    fold_of = {}
    for g, f in zip(groups, folds):
        assert fold_of.setdefault(g, f) == f
    assert len(set(folds)) == 5


@pytest.fixture(scope="module")
def fake_real(tmp_path_factory):
    """Three small real sets made of library shapes of seed 4: two IKEA-like sets sharing
    products (one y up), one COSEG-like set of chairs with a truth file, a misc model."""
    from fame.library import generate

    root = tmp_path_factory.mktemp("realdata")
    for i, name in enumerate(["table_lack_0001", "table_klubbo_0002", "chair_agne_0003",
                              "chair_ivar_0004", "shelf_ivar_0005", "misc_satsumas_0006"]):
        kind = name.split("_")[0]
        shape = generate("table" if kind == "misc" else kind, 4, i)
        export_model(shape, root / "ikea" / name, kind)
    for i, name in enumerate(["table_lack", "chair_agne", "cart_rasker"]):
        shape = generate(name.split("_")[0], 4, 10 + i)
        export_model(shape, root / "ikea_manuals" / name, name.split("_")[0], up="y")
    truth = {}
    for i in range(4):
        shape = generate("chair", 4, 20 + i)
        folder = export_model(shape, root / "coseg_chairs" / f"coseg_chair_{i:04d}", "chair")
        for k, pid in enumerate(shape.part_ids):
            truth[f"{folder.name}/part_{k:02d}.obj"] = {"word": shape.part(pid).name,
                                                       "label": shape.part(pid).label}
    (root / "coseg_chairs" / "truth.json").write_text(json.dumps(truth))
    broken = export_model(generate("table", 4, 30), root / "ikea" / "table_broken_0009", "table")
    (broken / "part_00.obj").write_bytes(b"v 0 0 nan\nf 1 2 3\n\x00\xff")  # unreadable
    return root


def test_grouped_cross_validation_scores_every_real_model_once_and_never_trains_on_it(
        trained, fake_real):
    from fame.functionality.realcv import grouped_cv

    result = grouped_cv(trained["examples"], trained["models"], folds=3, root=fake_real,
                        per_category=2, upright=False, workers=0)
    rows = result["rows"]
    names = sorted(f"{r['source']}/{r['model']}" for r in rows)
    assert len(names) == len(set(names)) == 12  # 14 models, the misc and broken ones skipped
    skipped = {s["model"]: s["why"] for s in result["skipped"]}
    assert set(skipped) == {"misc_satsumas_0006", "table_broken_0009"}
    assert "'misc' is not mapped" in skipped["misc_satsumas_0006"]
    assert "part_00.obj" in skipped["table_broken_0009"]
    for fold in result["folds"]:
        assert not set(fold["train"]) & set(fold["test"])
        trained_on = [n for n in fold["train"] if n.startswith("coseg")]
        assert len(trained_on) <= 2  # per_category
    fold_of = {f"{r['source']}/{r['model']}": r["fold"] for r in rows}
    assert fold_of["ikea/table_lack_0001"] == fold_of["ikea_manuals/table_lack"]
    assert fold_of["ikea/chair_ivar_0004"] == fold_of["ikea/shelf_ivar_0005"]
    coseg = result["by_source"]["coseg_chairs"]
    assert coseg["models"] == 4 and coseg["part_labels"] > 0
    assert 0.0 <= coseg["part_label_accuracy"] <= 1.0
    # library chairs and tables under models of chairs, tables, carts and shelves
    assert result["all"]["top1_strict"] >= 0.75
    assert set(result["confusion"]) == {"chair", "table", "cart", "shelf"}


def test_relabelling_rounds_learn_from_labels_the_folds_models_predict(trained, fake_real,
                                                                       monkeypatch):
    from fame.functionality import realcv

    seen = []
    original = realcv.real_examples

    def spy(models, label_models, cache=None):
        seen.append(label_models)
        return original(models, label_models, cache)

    monkeypatch.setattr(realcv, "real_examples", spy)
    result = realcv.grouped_cv(trained["examples"], trained["models"], folds=2, root=fake_real,
                               per_category=1, upright=False, workers=0, relabel=1)
    assert result["relabel"] == 1 and result["all"]["models"] == 12
    # per fold: first labelled by the library-only models, then by the fold's own models
    assert len(seen) == 4
    assert seen[0] is trained["models"] and seen[2] is trained["models"]
    assert seen[1] is not trained["models"] and set(seen[1]) == set(trained["models"])


def test_a_cap_given_as_choices_is_chosen_in_each_fold_on_its_training_models_alone(
        trained, fake_real, monkeypatch):
    from fame.functionality import realcv

    seen = []
    original = realcv.choose_cap

    def spy(library, library_models, models, choices, **kw):
        seen.append({f"{m.source}/{m.name}" for m in models})
        return original(library, library_models, models, choices, **kw)

    monkeypatch.setattr(realcv, "choose_cap", spy)
    result = realcv.grouped_cv(trained["examples"], trained["models"], folds=2, root=fake_real,
                               per_category=[1, 3], upright=False, workers=0)
    assert len(seen) == 2 and result["all"]["models"] == 12
    for fold, inner in zip(result["folds"], seen):
        assert not inner & set(fold["test"])  # the inner choice never sees the fold's test
        assert inner >= set(fold["train"])
        assert fold["chosen_per_category"] in (1, 3)
        assert set(fold["inner_objective"]) == {1, 3}
        coseg = [n for n in fold["train"] if n.startswith("coseg")]
        assert len(coseg) <= fold["chosen_per_category"]


def test_objective_weighs_each_source_alike():
    from fame.functionality.realcv import objective

    rows = [{"source": "coseg_chairs", "strict": True}] * 9 + [
        {"source": "ikea", "strict": False}]
    assert objective(rows) == 0.5
    assert objective([]) == 0.0


def test_a_prepared_real_set_holds_out_the_workflows_inputs_with_their_product(
        trained, fake_real, tmp_path):
    from fame.functionality.realtrain import (held_out_groups, prepare_real_set,
                                              real_training_examples)

    held = held_out_groups([fake_real / "ikea_manuals" / "table_lack", "data/examples/stool_parts"],
                           fake_real)
    assert held == ["ikea:lack"]
    report = prepare_real_set("ikea", tmp_path / "ikea", trained["models"], fake_real, held,
                              log=None)
    ids = {r["id"] for r in report["imported"]}
    why = {s["model"]: s["why"] for s in report["skipped"]}
    assert "table_lack_0001" not in ids and "held out" in why["table_lack_0001"]
    assert {"misc_satsumas_0006", "table_broken_0009"} <= set(why)
    assert ids == {"table_klubbo_0002", "chair_agne_0003", "chair_ivar_0004", "shelf_ivar_0005"}
    for r in report["imported"]:
        assert r["labels"] == "predicted"
        for sub, name in (("shapes", f"{r['id']}.json"), ("points", f"{r['id']}.points.ply"),
                          ("scenes", f"{r['id']}.json")):
            assert (tmp_path / "ikea" / sub / name).is_file()
    coseg = prepare_real_set("coseg_chairs", tmp_path / "coseg", trained["models"], fake_real,
                             log=None)
    assert {r["labels"] for r in coseg["imported"]} == {"truth.json"}
    examples = real_training_examples([tmp_path / "ikea", tmp_path / "coseg"], 2, seed=0)
    chairs = [e for e in examples if "chair" in e.categories]
    assert len(chairs) == 2 and len(examples) == 2 + 1 + 1  # chairs capped; a table, a shelf


def test_a_missing_real_set_is_one_clear_error(trained, tmp_path):
    from fame.errors import FameError
    from fame.functionality.realtrain import prepare_real_set

    with pytest.raises(FameError, match="real data set 'ikea' not found"):
        prepare_real_set("ikea", tmp_path / "out", trained["models"], tmp_path / "none")
    assert not (tmp_path / "out").exists()


def test_the_workflows_default_cap_is_the_cross_validated_one():
    import yaml

    from fame.functionality.realcv import REAL_PER_CATEGORY

    schema = yaml.safe_load((Path(__file__).resolve().parents[1] / "schemas" /
                             "config.schema.yaml").read_text())
    real = schema["properties"]["models"]["properties"]["real"]["properties"]
    assert real["per_category"]["default"] == REAL_PER_CATEGORY


def test_the_recognition_route_is_chosen_inside_each_fold_and_names_every_scored_model(
        trained, fake_real, monkeypatch):
    from fame.views import lfd
    from fame.functionality import realcv, recognition, stacking

    bank = ([lfd.descriptor(shape) for shape, _, _ in trained["items"]],
            [shape.categories[0] for shape, _, _ in trained["items"]])
    seen = []
    original = recognition.choose_route

    def spy(rows, grid=recognition.ROUTE_GRID):
        seen.append({f"{r['source']}/{r['model']}" for r in rows})
        assert all(len(r["neighbours"]) == recognition.NEIGHBOURS for r in rows)
        return original(rows, grid)

    monkeypatch.setattr(recognition, "choose_route", spy)
    learned, learn = [], stacking.choose

    def spy_learned(rows, categories, group=None, lambdas=stacking.LAMBDAS):
        stacker, tried = learn(rows, categories, group, lambdas)
        learned.append(({f"{r['source']}/{r['model']}" for r in rows}, stacker))
        return stacker, tried

    monkeypatch.setattr(stacking, "choose", spy_learned)
    result = realcv.grouped_cv(trained["examples"], trained["models"], folds=2, root=fake_real,
                               per_category=2, upright=False, workers=0, bank=bank)
    assert len(seen) == 3 and result["all"]["models"] == 12
    for fold, inner in zip(result["folds"], seen):
        assert not inner & set(fold["test"])  # chosen on the fold's training models alone
        assert tuple(fold["chosen_route"]) in recognition.ROUTE_GRID
    assert len(seen[2]) == 12  # and last on every model's cross-validated row
    for r in result["rows"]:
        k, beta = result["folds"][r["fold"]]["chosen_route"]
        assert r["named"] == recognition.named(r["scores"], r["neighbours"], k, beta)
        assert r["named_strict"] == (r["named"] == r["category"])
    assert 0 <= result["all"]["named_strict"] <= result["all"]["named_accepted"] <= 1
    # the workflow's route: the choice on every model's cross-validated row
    assert tuple(result["final_route"]) == recognition.choose_route(result["rows"])[0]
    # the learned route too: learned on the fold's training models alone, then on every row
    def real(names):
        return {n for n in names if not n.startswith("library/")}

    assert len(learned) == 3 and len(real(learned[2][0])) == 12
    for fold, (inner, stacker) in zip(result["folds"], learned):
        assert not inner & set(fold["test"]) and fold["stacker_lambda"] == stacker["lambda"]
        # it learns from library shapes of seed 2 too, which no model trained on
        assert {n.split("/")[1].rsplit("_", 2)[0] for n in inner - real(inner)} == \
            set(trained["models"])
        for r in result["rows"]:
            if f"{r['source']}/{r['model']}" in fold["test"]:
                assert r["stacked"] == stacking.name(stacker, r)
                assert len(r["proportions"]) == len(stacking.PROPORTIONS)
    assert result["final_stacker"] == learned[2][1]
    assert sum(sum(v.values()) for v in result["learned_confusion"].values()) == 12
    assert 0 <= result["all"]["stacked_strict"] <= result["all"]["stacked_accepted"] <= 1


def test_the_route_adds_the_neighbours_vote_to_the_models_scores():
    from fame.functionality.recognition import choose_route, named, route_scores

    scores = {"chair": 0.6, "stool": 0.7, "table": 0.1}
    near = ["chair", "chair", "stool", "table", "table"]
    assert named(scores, near, 0, 0.0) == "stool"  # the models alone
    assert route_scores(scores, near, 3, 0.3) == pytest.approx(
        {"chair": 0.8, "stool": 0.8, "table": 0.1})
    assert named(scores, near, 3, 0.3) == "chair"  # a tie goes to the first name
    assert named(scores, near, 3, 0.6) == "chair"
    rows = [{"source": "a", "category": "chair", "scores": scores, "neighbours": near},
            {"source": "b", "category": "stool", "scores": {"chair": 0.2, "stool": 0.5},
             "neighbours": ["stool"] * 5}]
    best, tried = choose_route(rows, ((0, 0.0), (3, 0.6), (5, 1.0)))
    assert tried == {"0,0.0": 0.5, "3,0.6": 1.0, "5,1.0": 1.0}
    assert best == (3, 0.6)  # of two as good, the first
