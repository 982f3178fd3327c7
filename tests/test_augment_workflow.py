"""The augmentation experiment through the real ``snakemake`` command, at smoke size, with
both standard sets: the library's and a real-like set of labelled chairs made here."""

import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from PIL import Image
from shapes import export_model

from fame.augment.pointnet import load_model
from test_evolution_workflow import small_config, snakemake

SMOKE = {
    "populations": {
        "chair": {"parents": ["chair_0000", "chair_0001", "stool_0000"],
                  "constraints": ["sitting"], "generations": 1, "crossovers": 10},
        "table": {"parents": ["table_0000", "table_0001", "desk_0000"],
                  "constraints": ["placement"], "generations": 1, "crossovers": 10},
    },
    "test_count": 3, "points": 256, "fractions": [0, 1], "seeds": [0], "ceiling_copies": 1,
    "real": {"validation": 0.3, "test": 0.4, "parents": 2},
    "pointnet": {"steps": 5, "batch": 2, "points": 64, "encoder": [8, 16], "head": [16]},
}


def labelled_chairs(root: Path, count: int = 10) -> Path:
    """A folder of ``count`` chairs (library seed 7) as model folders with a truth.json."""
    from fame.library import generate

    truth = {}
    for i in range(count):
        shape = generate("chair", 7, i)
        folder = export_model(shape, root / f"real_chair_{i:04d}", "chair")
        for k, pid in enumerate(shape.part_ids):
            truth[f"{folder.name}/part_{k:02d}.obj"] = {"word": shape.part(pid).name,
                                                       "label": shape.part(pid).label}
    (root / "truth.json").write_text(json.dumps(truth))
    return root


def write_config(workdir, augment):
    config = small_config(["chair", "table", "stool", "desk"], 3)
    config["augment"] = augment
    (Path(workdir) / "config.yaml").write_text(yaml.safe_dump(config))


@pytest.fixture
def real_source(tmp_path):
    return labelled_chairs(tmp_path / "labelled")


def test_the_smoke_experiment_runs_both_standard_sets_and_resumes(tmp_path, real_source):
    write_config(tmp_path, {**SMOKE, "real": {**SMOKE["real"], "source": str(real_source)}})
    run = snakemake(tmp_path, "augment")
    assert run.returncode == 0, run.stderr[-3000:]
    res = tmp_path / "results" / "augment"
    split = json.loads((res / "real_split" / "split.json").read_text())
    assert [len(split[k]) for k in ("standard", "validation", "test")] == [3, 3, 4]
    assert split["parents"] and set(split["parents"]) <= set(split["standard"])
    tests = json.loads((res / "tests" / "chair" / "tests.json").read_text())
    assert tests["evaluations"] == {"test": ["test_removed", "test_view"],
                                    "validation": ["validation_removed", "validation_view"],
                                    "procedural": ["procedural"]}
    assert tests["primary"] == "test"
    assert {k: v["shapes"] for k, v in tests["sets"].items()} == {
        "procedural": 3, "validation_removed": 3, "validation_view": 3, "test_removed": 4,
        "test_view": 4}
    view = np.load(res / "tests" / "chair" / "test_view.npz")
    assert view["points"].shape == (4, 256, 3)
    assert all(0 < tests["seen"][i] < 1 for i in view["shape_ids"])
    summary = json.loads((res / "summary.json").read_text())["standard_sets"]
    assert set(summary) == {"library", "real"}
    # tables: the library standard set only, measured on procedural partial tables
    assert set(summary["library"]) == {"chair", "table"} and set(summary["real"]) == {"chair"}
    table = summary["library"]["table"]
    assert table["primary"] == "procedural" and set(table["evaluations"]) == {"procedural"}
    assert (res / "library" / "table" / "segmentations.png").exists()
    for std, cats in summary.items():
        s = cats["chair"]
        assert s["fractions"] == [0, 1] and s["seeds"] == [0] and s["primary"] == "test"
        assert set(s["evaluations"]) == {"test", "validation", "procedural"}
        assert all(0 <= a <= 1 for e in s["evaluations"].values() for a in e["accuracy_mean"])
        assert s["standard_shapes"] == (3 if std == "library" else len(split["standard"]))
        sets = json.loads((res / std / "chair" / "sets.json").read_text())
        ranked = sum(len(json.loads(p.read_text())["shapes"])
                     for p in (res / std / "chair" / "evolution").glob("gen*/ranked.json"))
        assert sets["evolved"] == ranked == s["evolved_shapes"][-1] > 0
        parents = json.loads((res / std / "chair" / "evolution" / "gen0" / "selected.json")
                             .read_text())
        real_parents = {p for p in json.dumps(parents).split('"') if p in split["parents"]}
        assert bool(real_parents) == (std == "real")  # only the real set breeds from real chairs
        ceiling = np.load(res / std / "chair" / "ceiling.npz")  # a removed copy and a view each
        assert len(ceiling["points"]) == 2 * s["standard_shapes"]
        assert s["ceiling"]["shapes"] == 2 * s["standard_shapes"]
        base = load_model(res / std / "chair" / "baseline.pt")
        aug = load_model(res / std / "chair" / "augmented.pt")
        assert aug["training"]["shapes"] == base["training"]["shapes"] + ranked
        for png in ("segmentations.png", "evolved.png"):
            img = np.asarray(Image.open(res / std / "chair" / png).convert("L"))
            assert (img < 200).mean() > 0.01, png  # something is drawn
    assert (res / "accuracy.png").exists() and (res / "tests" / "chair" / "test.png").exists()
    again = snakemake(tmp_path, "augment", "-n")
    assert again.returncode == 0 and "Nothing to be done" in again.stdout + again.stderr


@pytest.mark.parametrize("change, message", [
    ({"populations": {"bed": {"parents": ["bed_0000", "bed_0001"], "constraints": [],
                              "generations": 1, "crossovers": 4}}}, "bed"),
    ({"test_seed": 0}, "augment/test_seed"),
    ({"fractions": [0, 1.5]}, "fractions"),
    ({"standard": ["library", "photos"]}, "standard"),
    ({"real": {"source": "no/such/folder"}}, "no/such/folder"),
])
def test_bad_augment_config_is_refused_before_work(tmp_path, change, message):
    write_config(tmp_path, {**SMOKE, **change})
    run = snakemake(tmp_path, "augment", "-n")
    assert run.returncode != 0
    assert message in run.stdout + run.stderr, run.stdout[-2000:]
    assert not (tmp_path / "results").exists()


@pytest.mark.parametrize("case", ["empty split", "missing part"])
def test_a_bad_real_set_stops_before_any_training(tmp_path, real_source, case):
    real = {**SMOKE["real"], "source": str(real_source)}
    if case == "empty split":
        real.update(validation=0.5, test=0.5)
        message = "leaves standard empty"
    else:
        truth = json.loads((real_source / "truth.json").read_text())
        truth["real_chair_0001/part_99.obj"] = {"word": "seat", "label": "sitting"}
        (real_source / "truth.json").write_text(json.dumps(truth))
        message = "part_99.obj"
    write_config(tmp_path, {**SMOKE, "real": real})
    run = snakemake(tmp_path, "augment")
    assert run.returncode != 0
    assert message in run.stdout + run.stderr, (run.stdout + run.stderr)[-3000:]
    assert not list((tmp_path / "results" / "augment").glob("*/chair/runs/*.json"))


def test_without_real_data_the_library_set_runs_and_the_real_one_says_what_is_missing(
        tmp_path, monkeypatch):
    monkeypatch.setenv("FAME_REALDATA", str(tmp_path / "no_realdata"))
    write_config(tmp_path, {**SMOKE, "standard": ["library"]})
    run = snakemake(tmp_path, "augment", "-n")
    assert run.returncode == 0, (run.stdout + run.stderr)[-3000:]
    assert "augment_tests" in run.stdout and "augment_real_split" not in run.stdout
    write_config(tmp_path, SMOKE)
    run = snakemake(tmp_path, "augment", "-n")
    assert run.returncode != 0
    assert "the real standard set needs real labelled shapes" in run.stdout + run.stderr
    assert "augment.real.source" in run.stdout + run.stderr
