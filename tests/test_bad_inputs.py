"""The bad-input corpus (``tests/data/bad/``): every case gives its clear error, through the
command line and through the workflow, and writes nothing.

Each case is a folder with a ``case.yaml``: ``what`` it is, the ``cli`` arguments of ``fame``
(``{case}``: the case's folder, ``{out}``: an output folder), how the ``workflow`` meets it
(``input``: an entry of ``inputs``; ``parent``: a folder of evolution parents; ``config``: a
change to the config; ``configfile``: a config file of its own; ``selections``: the user's
selection files), the ``error`` expected (``workflow_error`` where the workflow words it
otherwise), or ``ok``: what a handled edge case gives. ``make``
creates what git cannot hold (an empty folder, a symbolic link).
"""

import os
import shutil
from pathlib import Path

import pytest
import yaml

from test_evolution_workflow import copy_workdir, mtimes, small_config, snakemake

CORPUS = Path(__file__).parent / "data" / "bad"
CASES = sorted(p.name for p in CORPUS.iterdir() if (p / "case.yaml").is_file())


def spec_of(name):
    return yaml.safe_load((CORPUS / name / "case.yaml").read_text())


def test_the_corpus_is_large_and_every_case_says_what_it_expects():
    assert len(CASES) >= 25
    for name in CASES:
        spec = spec_of(name)
        assert spec["what"] and ("cli" in spec or "workflow" in spec), name
        assert bool(spec.get("error")) != bool(spec.get("ok")), name


def materialise(name, tmp_path) -> Path:
    """A copy of a case in ``tmp_path``, with what ``make`` asks for."""
    case = tmp_path / "case"
    shutil.copytree(CORPUS / name, case, symlinks=True)
    make = spec_of(name).get("make", {})
    if "empty" in make:
        (case / make["empty"]).mkdir()
    if "symlink" in make:
        link, target = make["symlink"]
        os.symlink(target, case / link)
    return case


def fame_command(args):
    import subprocess
    import sys

    return subprocess.run([sys.executable, "-m", "fame.cli", *args], capture_output=True,
                          text=True, timeout=300)


@pytest.mark.parametrize("name", [n for n in CASES if "cli" in spec_of(n)])
def test_each_case_through_the_command_line(name, tmp_path):
    spec = spec_of(name)
    case = materialise(name, tmp_path)
    out = tmp_path / "out"
    before = mtimes(case)
    args = [a.replace("{case}", str(case)).replace("{out}", str(out)) for a in spec["cli"]]
    run = fame_command(args)
    assert mtimes(case) == before  # the input is only read
    if spec.get("error"):
        assert run.returncode == 1, run.stdout + run.stderr
        errors = [line for line in run.stderr.splitlines() if line.startswith("fame: error: ")]
        assert len(errors) == 1 and spec["error"] in errors[0], run.stderr
        assert str(case) in errors[0] or "[" in errors[0]  # it names the file or the field
        assert not out.exists() or not any(out.rglob("*"))  # nothing written
        assert "Traceback" not in run.stderr
    else:
        assert run.returncode == 0, run.stderr
        check_outcome(spec["ok"], out)


def check_outcome(ok, out):
    import json

    shapes = [p for p in out.glob("*.json") if p.name.count(".") == 1]
    assert len(shapes) == 1
    shape = json.loads(shapes[0].read_text())
    if "parts" in ok:
        assert len(shape["parts"]) == ok["parts"]
    if "up_axis" in ok:
        assert shape["meta"]["normalisation"]["up_axis"] == ok["up_axis"]


# ------------------------------------------------------------------ through the workflow
@pytest.fixture(scope="module")
def workflow_base(tmp_path_factory):
    """A workdir with the small library's models made once (parents' jobs need them)."""
    workdir = tmp_path_factory.mktemp("bad_base")
    (workdir / "config.yaml").write_text(yaml.safe_dump(base_config()))
    run = snakemake(workdir, "results/models/normalization.json")
    assert run.returncode == 0, run.stderr[-3000:]
    return workdir


def base_config():
    config = small_config(["chair", "desk", "cart", "shelf"], 2)
    config["evolution"].update(parents=["chair_0000", "desk_0007"], generations=1,
                               crossovers=4, library_seed=2)
    return config


@pytest.mark.parametrize("name", [n for n in CASES if "workflow" in spec_of(n)])
def test_each_case_through_the_workflow(name, tmp_path, workflow_base):
    spec = spec_of(name)
    how = spec["workflow"]
    workdir = copy_workdir(workflow_base, tmp_path)
    case = materialise(name, tmp_path)
    config, args, target = base_config(), ["-n"], []
    if "input" in how:
        entry = {"id": "bad", **how["input"], "path": str(case / how["input"]["path"])}
        config["inputs"] = [entry]
        args, target = [], ["results/shapes/bad.json"]
    if "parent" in how:
        config["evolution"]["parents"] = [str(case / how["parent"]), "desk_0007"]
        args, target = [], ["results/gen0/selected.json"]
    if "config" in how:
        change = how["config"]
        for section, value in change.items():
            if isinstance(value, dict):
                config[section] = {**config.get(section, {}), **value}
            else:
                config[section] = [{**e, "path": str(case / e["path"])} for e in value] \
                    if section == "inputs" else value
    if "selections" in how:
        (workdir / "selections").mkdir()
        for file, text in how["selections"].items():
            (workdir / "selections" / file).write_bytes(text.encode("latin-1"))
    (workdir / "config.yaml").write_text(yaml.safe_dump(config))
    if "configfile" in how:
        shutil.copy(case / how["configfile"], workdir / "config.yaml")
    before_case, before_results = mtimes(case), mtimes(workdir / "results")
    user_files = {p: p.read_bytes() for p in [workdir / "config.yaml",
                                             *(workdir / "selections").glob("*")]}
    run = snakemake(workdir, *target, *args)
    said = run.stdout + run.stderr
    if spec.get("ok"):
        assert run.returncode == 0, said[-3000:]
        check_outcome(spec["ok"], workdir / "results" / "shapes")
        return
    assert run.returncode != 0, said[-3000:]
    assert spec.get("workflow_error", spec["error"]) in said, said[-3000:]
    assert mtimes(case) == before_case
    after = mtimes(workdir / "results")
    new = sorted(set(after) - set(before_results))
    assert not [f for f in new if f.startswith("shapes/bad") or f.startswith("gen0/selected")], new
    assert {k: after[k] for k in before_results} == before_results  # nothing rewritten
    assert {p: p.read_bytes() for p in user_files} == user_files  # the user's files untouched


def test_a_part_file_name_that_is_not_utf8_is_named_and_refused(tmp_path):
    case = materialise("shape_sixty_parts", tmp_path)
    model = case / "model"
    (model / "manifest.json").unlink()
    os.rename(bytes(model / "slat_00.obj"), bytes(model) + b"/slat_\xff\xfe.obj")
    run = fame_command(["import", str(model), "-o", str(tmp_path / "out"), "--category",
                        "table"])
    assert run.returncode == 1
    assert "part file name 'slat_\\\\xff\\\\xfe.obj' is not UTF-8" in run.stderr, run.stderr
    assert not (tmp_path / "out").exists()
