"""Data augmentation: segmentation classes, cloud sets and their bad input, partial shapes,
PointNet training and segmentation through the command line."""

import json

import h5py
import numpy as np
import pytest

from cli import run
from fame.augment.classes import CLASSES, NO_CLASS, class_names, part_class, part_classes
from fame.augment.clouds import cloud_set, read_set, write_set
from fame.augment.experiment import evolved_shapes, subset
from fame.augment.figures import CLASS_COLOURS
from fame.augment.partial import (partial_copies, partial_shape, view_camera, view_cloud,
                                  view_cloud_set, visible_from)
from fame.augment.real import split_ids
from fame.augment.summary import summarise
from fame.functionality.search_space import shape_units
from fame.augment.pointnet import Settings, metrics, normalise, predict, train
from fame.errors import FameError
from fame.library import generate
from fame.geometry.shape import Part, save_shape

TINY = Settings(encoder=[16, 32], head=[32], steps=30, batch=4, points=128, lr=0.01)


@pytest.fixture(scope="module")
def chairs():
    return [generate("chair", 0, i) for i in range(4)]


def test_chair_parts_get_their_classes_and_foreign_parts_go_by_label(chairs):
    names = class_names("chair")
    assert names == ("back", "seat", "leg", "arm")
    for shape in chairs:
        classes = part_classes("chair", shape)
        for p in shape.parts:
            assert classes[p.id] != NO_CLASS, (shape.id, p.name, p.label)
            if p.label == "sitting":
                assert names[classes[p.id]] == "seat"
    # a part of another category's parent: its label decides, else it has no class
    assert part_class("chair", Part(0, "mattress", "lying")) is None
    assert part_class("chair", Part(0, "side_panel", "support")) == "leg"
    assert part_class("chair", Part(0, "cushion", "leaning")) == "back"
    assert part_class("table", Part(0, "shelf_board", "placement")) == "top"
    assert part_class("table", Part(0, "seat", "sitting")) is None
    with pytest.raises(FameError, match="no segmentation classes for category 'bed'"):
        class_names("bed")
    assert {c for names in CLASSES.values() for c in names} <= set(CLASS_COLOURS)


def test_cloud_sets_round_trip_with_their_hdf5_copy(chairs, tmp_path):
    data = cloud_set(chairs, "chair", count=256, seed=3)
    assert data["points"].shape == (4, 256, 3) and data["points"].dtype == np.float32
    assert data["labels"].shape == (4, 256)
    again = cloud_set(chairs, "chair", count=256, seed=3)
    assert np.array_equal(data["points"], again["points"])
    files = write_set(data, tmp_path / "set.npz")
    back = read_set(files[0], need_labels=True)
    assert back["shape_ids"] == [s.id for s in chairs]
    assert back["label_names"] == ["back", "seat", "leg", "arm"]
    assert np.array_equal(back["labels"], data["labels"])
    with h5py.File(files[1]) as f:
        assert f["data"].shape == (4, 256, 3) and f["pid"].dtype == np.uint8
        assert f["label"].shape == (4, 1)
        assert np.array_equal(f["pid"][:], data["labels"])  # chairs' parts all have a class
        assert list(f.attrs["label_names"]) == ["back", "seat", "leg", "arm"]


def _bad(tmp_path, name, **arrays):
    path = tmp_path / f"{name}.npz"
    np.savez(path, **arrays)
    return path


@pytest.mark.parametrize("case, message", [
    ("missing", "missing key\\(s\\) label_names, shape_ids"),
    ("shape", "points has shape \\(2, 5\\)"),
    ("nan", "1 shape\\(s\\) have NaN or infinite points"),
    ("labels_out", "label\\(s\\) outside 0..1"),
    ("labels_shape", "labels are int64 of shape \\(2, 4\\)"),
])
def test_bad_cloud_sets_are_refused_with_the_key(tmp_path, case, message):
    pts = np.zeros((2, 5, 3), np.float32)
    good = {"points": pts, "labels": np.zeros((2, 5), np.int64),
            "label_names": np.array(["top", "leg"]), "shape_ids": np.array(["a", "b"])}
    if case == "missing":
        arrays = {"points": pts}
    elif case == "shape":
        arrays = {**good, "points": np.zeros((2, 5))}
    elif case == "nan":
        bad = pts.copy()
        bad[1, 2, 0] = np.nan
        arrays = {**good, "points": bad}
    elif case == "labels_out":
        arrays = {**good, "labels": np.full((2, 5), 2)}
    else:
        arrays = {**good, "labels": np.zeros((2, 4), np.int64)}
    path = _bad(tmp_path, case, **arrays)
    with pytest.raises(FameError, match=message) as err:
        read_set(path, need_labels=True)
    assert str(path) in str(err.value)


def test_an_unreadable_file_is_not_a_cloud_set(tmp_path):
    path = tmp_path / "x.npz"
    path.write_text("not a zip")
    with pytest.raises(FameError, match="not a readable .npz cloud set"):
        read_set(path)


def test_partial_shapes_lose_whole_symmetry_groups(chairs):
    shape = chairs[0]
    units = shape_units(shape)
    assert sorted(p for u in units for p in u) == sorted(shape.part_ids)
    for seed in range(10):
        part = partial_shape(shape, seed)
        removed = set(part.meta["removed"])
        assert removed and set(part.part_ids) == set(shape.part_ids) - removed
        lost = [u for u in units if set(u) <= removed]
        assert 1 <= len(lost) <= 2 and sum(len(u) for u in lost) == len(removed)
        assert partial_shape(shape, seed).part_ids == part.part_ids


def test_partial_copies_differ_and_repeat(chairs):
    copies = partial_copies(chairs, 3, 10 ** 9)
    assert [c.id for c in copies[:len(chairs)]] == [f"{s.id}_partial0" for s in chairs]
    assert len(copies) == 3 * len(chairs) and len({c.id for c in copies}) == len(copies)
    for k in range(3):
        for shape, copy in zip(chairs, copies[k * len(chairs):]):
            assert copy.meta["source"] == shape.id and copy.meta["removed"]
            assert set(copy.part_ids) < set(shape.part_ids)
    # the three copies of a shape do not all lose the same parts, and a rerun repeats them
    assert any(len({tuple(copies[k * len(chairs) + i].meta["removed"]) for k in range(3)}) > 1
               for i in range(len(chairs)))
    assert [c.part_ids for c in partial_copies(chairs, 3, 10 ** 9)] == [c.part_ids for c in copies]


def _evolution(tmp_path, shapes, chair_scores):
    """An evolution folder with one generation whose ranked offspring have these chair scores."""
    gen = tmp_path / "evolution" / "gen1"
    entries = []
    for rank, (shape, score) in enumerate(zip(shapes, chair_scores), 1):
        save_shape(shape, gen / "offspring" / f"{shape.id}.json")
        cats = {"chair": {"whole": score, "score": score}} if score is not None else {}
        (gen / "scores").mkdir(parents=True, exist_ok=True)
        (gen / "scores" / f"{shape.id}.json").write_text(json.dumps({"categories": cats}))
        entries.append({"id": shape.id, "rank": rank})
    (gen / "ranked.json").write_text(json.dumps({"shapes": entries}))
    return gen.parent


def test_evolved_set_keeps_offspring_that_score_as_the_category(chairs, tmp_path):
    evo = _evolution(tmp_path, chairs, [0.95, 0.5, None, 0.9])
    every, none_left = evolved_shapes(evo)
    assert [s.id for s in every] == [s.id for s in chairs] and none_left == []
    kept, dropped = evolved_shapes(evo, "chair", 0.9)
    assert [s.id for s in kept] == [chairs[0].id, chairs[3].id]
    assert dropped == [chairs[1].id, chairs[2].id]
    with pytest.raises(FameError, match="scores at least 0.99 for chair"):
        evolved_shapes(evo, "chair", 0.99)
    (evo / "gen1" / "scores" / f"{chairs[0].id}.json").unlink()
    with pytest.raises(FameError, match="category scores"):
        evolved_shapes(evo, "chair", 0.9)


def test_nested_subsets():
    quarter, half, full = subset(20, 0.25), subset(20, 0.5), subset(20, 1.0)
    assert len(quarter) == 5 and set(quarter) <= set(half) <= set(full) == set(range(20))
    assert len(subset(20, 0)) == 0


def test_pointnet_learns_a_separable_labelling():
    """Points above z = 0 are class 1, below class 0: a few steps learn it."""
    rng = np.random.default_rng(0)
    pts = rng.uniform(-1, 1, (12, 256, 3)).astype(np.float32)
    labels = (pts[..., 2] > 0).astype(np.int64)
    labels[:, :10] = NO_CLASS  # ignored by the loss
    settings = Settings(encoder=[16, 32], head=[32], steps=120, batch=4, points=128, lr=0.01)
    model = train(pts, labels, ["low", "high"], "table", settings, seed=0)
    test = rng.uniform(-1, 1, (4, 256, 3)).astype(np.float32)
    truth = (test[..., 2] > 0).astype(np.int64)
    result = metrics(predict(model, test), truth, ["low", "high"])
    assert result["accuracy"] > 0.9, result
    assert set(result["iou"]) == {"low", "high"}
    assert np.allclose(np.linalg.norm(normalise(test), axis=2).max(axis=1), 1, atol=1e-5)


def test_metrics_count_only_labelled_points():
    pred = np.array([[0, 1, 1, 0]])
    truth = np.array([[0, 1, 0, NO_CLASS]])
    m = metrics(pred, truth, ["a", "b"])
    assert m["accuracy"] == pytest.approx(2 / 3, abs=1e-4) and m["points"] == 3
    assert m["iou"] == {"a": 0.5, "b": 0.5}
    assert m["present"] == ["a", "b"] and m["miou"] == 0.5 and m["absent_predicted"] == 0


def test_a_class_the_test_shapes_lack_counts_as_wrong_and_stays_out_of_the_mean_iou():
    # a chair without arms: one of its seat points predicted as an arm (class 2)
    pred = np.array([[0, 1, 2, 1]])
    truth = np.array([[0, 1, 1, 1]])
    m = metrics(pred, truth, ["back", "seat", "arm"])
    assert m["accuracy"] == 0.75 and m["present"] == ["back", "seat"]
    assert m["iou"]["arm"] == 0.0 and m["miou"] == pytest.approx((1 + 2 / 3) / 2, abs=1e-4)
    assert m["absent_predicted"] == 0.25


def _run(fraction, seed, acc, std="library", name="test"):
    e = {"accuracy": acc, "iou": {"seat": acc}, "miou": acc, "shapes": 40,
         "sets": {f"{name}_removed": {"accuracy": acc}}}
    return {"standard": std, "category": "chair", "fraction": fraction, "seed": seed,
            "primary": name, "accuracy": acc, "evolved_shapes": int(fraction * 8),
            "standard_shapes": 30, "evaluations": {name: e, "procedural": {**e, "sets": {}}}}


def test_summary_gives_mean_and_spread_per_fraction_and_evaluation():
    runs = [_run(f, s, a) for f, s, a in [(0, 0, 0.7), (0, 1, 0.8), (1, 0, 0.85), (1, 1, 0.85)]]
    runs += [_run(f, 0, a, std="real") for f, a in [(0, 0.6), (1, 0.7)]]
    out = summarise(runs)["standard_sets"]
    s = out["library"]["chair"]
    assert s["fractions"] == [0, 1] and s["seeds"] == [0, 1] and s["primary"] == "test"
    assert s["accuracy_mean"] == [0.75, 0.85] and s["accuracy_std"] == [0.05, 0.0]
    assert s["gain"] == pytest.approx(0.1)
    assert set(s["evaluations"]) == {"test", "procedural"}
    assert s["evaluations"]["test"]["sets"] == {"test_removed": [0.75, 0.85]}
    assert s["evaluations"]["test"]["miou_mean"] == [0.75, 0.85]
    assert s["evolved_shapes"] == [0, 8] and "ceiling" not in s
    assert out["real"]["chair"]["gain"] == pytest.approx(0.1)


def test_summary_adds_the_ceiling_when_it_was_trained():
    runs = [_run(f, 0, a) for f, a in [(0, 0.7), (1, 0.8)]]
    ceiling = [{**_run(1, s, a), "evolved_shapes": 120} for s, a in [(1, 0.96), (0, 0.9)]]
    c = summarise(runs, ceiling)["standard_sets"]["library"]["chair"]["ceiling"]
    assert c["shapes"] == 120
    assert c["evaluations"]["test"] == {"accuracy": [0.9, 0.96], "accuracy_mean": 0.93,
                                        "accuracy_std": 0.03}


def test_the_real_split_is_fixed_by_its_seed_and_never_empty():
    ids = [f"chair_{i:03d}" for i in range(20)]
    a = split_ids(ids, 0, 0.2, 0.5)
    assert [len(a[k]) for k in ("standard", "validation", "test")] == [6, 4, 10]
    assert sorted(a["standard"] + a["validation"] + a["test"]) == ids
    assert split_ids(list(reversed(ids)), 0, 0.2, 0.5) == a  # the order given does not matter
    assert split_ids(ids, 1, 0.2, 0.5) != a
    with pytest.raises(FameError, match="leaves standard empty"):
        split_ids(ids, 0, 0.5, 0.5)
    with pytest.raises(FameError, match="leaves validation empty"):
        split_ids(ids[:3], 0, 0.1, 0.3)
    with pytest.raises(FameError, match="outside"):
        split_ids(ids, 0, 1.5, 0.2)


def test_a_single_view_sees_the_near_side_and_not_what_lies_behind_it(chairs):
    from fame.geometry.shape import Shape
    import trimesh

    box = trimesh.creation.box((1.0, 1.0, 1.0))
    shape = Shape.from_part_meshes("box", ["chair"], [Part(0, "seat", "sitting")], [box])
    camera = np.array([0.0, 0.0, 5.0])
    top, bottom = np.array([[0.1, 0.2, 0.5]]), np.array([[0.1, 0.2, -0.5]])
    assert visible_from(shape, np.vstack([top, bottom]), camera).tolist() == [True, False]
    # a chair's view keeps fewer than all its points, the same ones for the same seed
    points, labels, seen = view_cloud(chairs[0], "chair", 512, seed=7)
    assert points.shape == (512, 3) and labels.shape == (512,) and 0.1 < seen < 0.9
    again = view_cloud(chairs[0], "chair", 512, seed=7)
    assert np.array_equal(points, again[0])
    cam = view_camera(chairs[0], 7)
    assert cam[2] > chairs[0].vertices[:, 2].max() * 0.1  # above the floor
    assert visible_from(chairs[0], points, cam).all()
    data = view_cloud_set(chairs[:2], "chair", 128, seed=3, suffix="_view1")
    assert data["shape_ids"].tolist() == [f"{s.id}_view1" for s in chairs[:2]]
    assert data["points"].shape == (2, 128, 3) and data["seen"].shape == (2,)


def test_export_train_and_segment_commands(chairs, tmp_path, capsys):
    folder = tmp_path / "shapes"
    for s in chairs:
        save_shape(s, folder / f"{s.id}.json")
    code, out, err = run(capsys, "export-points", folder, "--category", "chair", "-o",
                         tmp_path / "train.npz", "--points", "256", "--json")
    assert code == 0, err
    summary = json.loads(out)
    assert summary["shapes"] == 4 and (tmp_path / "train.h5").exists()
    code, out, err = run(capsys, "pointnet", "train", "--train", tmp_path / "train.npz",
                         "--out", tmp_path / "m.pt", "--steps", "5", "--batch", "2", "--points",
                         "64", "--encoder", "8", "16", "--head", "16", "--json")
    assert code == 0, err
    assert json.loads(out)["classes"] == ["back", "seat", "leg", "arm"]
    code, out, err = run(capsys, "segment", "--model", tmp_path / "m.pt", "--input",
                         tmp_path / "train.npz", "--json")
    assert code == 0, err
    result = json.loads(out)
    assert result["shapes"] == 4 and 0 <= result["accuracy"] <= 1
    assert set(result["iou"]) == {"back", "seat", "leg", "arm"}
    pred = np.load(tmp_path / "train.segmented.npz")
    assert pred["predictions"].shape == (4, 256)
    # a set of other classes is refused, naming both lists
    tables = cloud_set([generate("table", 0, 0)], "table", count=64)
    write_set(tables, tmp_path / "tables.npz", h5=False)
    code, _, err = run(capsys, "segment", "--model", tmp_path / "m.pt", "--input",
                       tmp_path / "tables.npz")
    assert code == 1
    assert "(top, leg) are not the model's (back, seat, leg, arm)" in err
    # a file that is no model
    code, _, err = run(capsys, "segment", "--model", tmp_path / "train.npz", "--input",
                       tmp_path / "train.npz")
    assert code == 1 and "not a PointNet model file" in err
