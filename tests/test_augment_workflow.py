"""The augmentation experiment through the real ``snakemake`` command, at smoke size."""

import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from PIL import Image

from fame.augment.pointnet import load_model
from test_evolution_workflow import small_config, snakemake

SMOKE = {
    "populations": {
        "chair": {"parents": ["chair_0000", "chair_0001", "stool_0000"],
                  "constraints": ["sitting"], "generations": 1, "crossovers": 10},
        "table": {"parents": ["table_0000", "table_0001", "desk_0000"],
                  "constraints": ["placement"], "generations": 1, "crossovers": 10},
    },
    "test_count": 3, "points": 256, "fractions": [0, 1], "seeds": [0], "ceiling_copies": 2,
    "pointnet": {"steps": 5, "batch": 2, "points": 64, "encoder": [8, 16], "head": [16]},
}


def write_config(workdir, augment):
    config = small_config(["chair", "table", "stool", "desk"], 3)
    config["augment"] = augment
    (Path(workdir) / "config.yaml").write_text(yaml.safe_dump(config))


def test_the_smoke_experiment_runs_and_resumes(tmp_path):
    write_config(tmp_path, SMOKE)
    run = snakemake(tmp_path, "augment")
    assert run.returncode == 0, run.stderr[-3000:]
    res = tmp_path / "results" / "augment"
    summary = json.loads((res / "summary.json").read_text())
    assert set(summary["categories"]) == {"chair", "table"}
    for cat, s in summary["categories"].items():
        assert s["fractions"] == [0, 1] and s["seeds"] == [0]
        assert len(s["accuracy_mean"]) == 2 and all(0 <= a <= 1 for a in s["accuracy_mean"])
        assert s["test_shapes"] == 3 and s["standard_shapes"] == 3
        sets = json.loads((res / cat / "sets.json").read_text())
        ranked = sum(len(json.loads(p.read_text())["shapes"])
                     for p in (res / cat / "evolution").glob("gen*/ranked.json"))
        assert sets["evolved"] == ranked == s["evolved_shapes"][-1] > 0
        assert len(list((res / cat / "test").glob("*_partial.json"))) == 3
        data = np.load(res / cat / "evolved.npz")
        assert data["points"].shape == (ranked, 256, 3)
        assert (res / cat / "evolved.h5").exists()
        # the ceiling: two partial copies of each of the 3 standard shapes, trained once
        ceiling = np.load(res / cat / "ceiling.npz")
        assert ceiling["points"].shape == (6, 256, 3)
        assert all(i.endswith(("_partial0", "_partial1")) for i in ceiling["shape_ids"])
        assert s["ceiling"]["shapes"] == 6 and len(s["ceiling"]["accuracy"]) == 1
        assert 0 <= s["ceiling"]["accuracy_mean"] <= 1
        base, aug = load_model(res / cat / "baseline.pt"), load_model(res / cat / "augmented.pt")
        assert base["training"]["shapes"] == 3 and aug["training"]["shapes"] == 3 + ranked
        for png in ("segmentations.png", "evolved.png", "test.png"):
            img = np.asarray(Image.open(res / cat / png).convert("L"))
            assert (img < 200).mean() > 0.01, png  # something is drawn
    assert (res / "accuracy.png").exists()
    again = snakemake(tmp_path, "augment", "-n")
    assert again.returncode == 0 and "Nothing to be done" in again.stdout + again.stderr


@pytest.mark.parametrize("change, message", [
    ({"populations": {"bed": {"parents": ["bed_0000", "bed_0001"], "constraints": [],
                              "generations": 1, "crossovers": 4}}}, "bed"),
    ({"test_seed": 0}, "augment/test_seed"),
])
def test_bad_augment_config_is_refused_before_work(tmp_path, change, message):
    write_config(tmp_path, {**SMOKE, **change})
    run = snakemake(tmp_path, "augment", "-n")
    assert run.returncode != 0
    assert message in run.stdout + run.stderr, run.stdout[-2000:]
    assert not (tmp_path / "results").exists()
