"""Faults: a broken artefact is named when read, deleting it remakes only what depends on it;
a crash or a full disk while writing leaves the previous artefact or none, never a truncated
one; the workflow never modifies the user's config. (A run killed with SIGKILL in the middle of
a generation: ``test_evolution_workflow.test_a_killed_generation_recomputes_only_unfinished_
offspring``.)"""

import errno
import json
import os
from pathlib import Path

import numpy as np
import pytest

from test_evolution_workflow import base, mtimes, read, snakemake, workdir  # noqa: F401

GEN1 = ["results/gen1/ranked.json"]


@pytest.fixture()
def evolved(workdir):  # noqa: F811
    run = snakemake(workdir, *GEN1)
    assert run.returncode == 0, run.stderr[-3000:]
    return workdir


def truncate(path):
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    return data


@pytest.mark.parametrize("artefact, says", [
    ("chair_0000.ply", "cannot read PLY mesh"),
    ("chair_0000.groups.json", "malformed JSON"),
])
def test_a_truncated_parent_artefact_is_named_and_deleting_it_remakes_it(evolved, artefact,
                                                                         says):
    res = evolved / "results"
    config = (evolved / "config.yaml").read_bytes()
    path = res / "gen0" / "offspring" / artefact
    whole = truncate(path)
    run = snakemake(evolved, *GEN1)
    assert run.returncode != 0
    said = run.stdout + run.stderr
    assert f"{artefact}: {says}" in said or (artefact in said and says in said), said[-3000:]

    # Snakemake does not remake a deleted intermediate file by itself: name it (and the
    # crossover plan, whose failed job Snakemake removed) as targets with the usual ones.
    path.unlink()
    others = {k: v for k, v in mtimes(res).items()
              if not k.startswith("gen0/offspring/chair_0000.") and k.startswith(("gen0/", "gen1/"))
              and not k.endswith(("selected.json", "crossover.json"))}
    run = snakemake(evolved, str(path.relative_to(evolved)), "results/gen1/crossover.json",
                    *GEN1)
    assert run.returncode == 0, run.stderr[-3000:]
    assert path.read_bytes() == whole  # remade, the same bytes
    now = mtimes(res)
    assert {k: now[k] for k in others} == others  # nothing else was recomputed
    assert (evolved / "config.yaml").read_bytes() == config  # the user's config untouched


def test_a_truncated_descriptor_is_named_with_the_way_to_remake_it(evolved):
    res = evolved / "results" / "gen1"
    plan = read(res / "crossover.json")
    sid = read(res / "ranked.json")["shapes"][0]["id"]
    path = res / "lfd" / f"{sid}.npy"
    whole = truncate(path)
    run = snakemake(evolved, *GEN1, "--forcerun", "generation")
    said = run.stdout + run.stderr
    assert run.returncode != 0
    shard = next(k for k, ids in enumerate(plan["shards"]) if sid in ids)
    assert f"{sid}.npy: cannot read descriptor" in said, said[-3000:]
    assert f"delete it and gen1/shards/{shard}.json and run again" in said

    path.unlink()
    (res / "shards" / f"{shard}.json").unlink()
    others = {k: v for k, v in mtimes(res).items() if f"{sid}." not in k and "/" in k
              and not k.startswith("shards/")}
    run = snakemake(evolved, *GEN1)
    assert run.returncode == 0, run.stderr[-3000:]
    assert path.read_bytes() == whole
    now = mtimes(res)
    assert {k: now[k] for k in others} == others  # the shard's other offspring were reused


# ------------------------------------------------------------------ the writers
def writers():
    from fame.atomic import write_json
    from fame.views.lfd import save_descriptor
    from fame.library import generate
    from fame.geometry.sampling import save_points
    from fame.geometry.shape import save_shape

    shape = generate("chair", 2, 0)

    def points(path):
        from fame.geometry.preprocess import PreprocessParams, sample

        save_points(sample(shape, PreprocessParams(points=256)), path)

    return {"json": ("x.json", lambda p: write_json(p, {"a": list(range(1000))})),
            "shape": ("s.json", lambda p: save_shape(shape, p)),
            "points": ("p.points.ply", points),
            "descriptor": ("d.npy", lambda p: save_descriptor(
                np.ones((10, 10, 46), dtype=np.float32), p))}


@pytest.mark.parametrize("kind", ["json", "shape", "points", "descriptor"])
@pytest.mark.parametrize("fault", ["crash in the middle", "disk full at the rename"])
def test_a_failed_write_leaves_the_previous_artefact_whole(tmp_path, monkeypatch, kind, fault):
    name, write = writers()[kind]
    path = tmp_path / name
    write(path)
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    real_replace, real_write = os.replace, os.write

    if fault == "disk full at the rename":
        def failing(*args, **kwargs):
            raise OSError(errno.ENOSPC, "No space left on device")
        monkeypatch.setattr(os, "replace", failing)
    else:  # the process dies half-way through writing the temporary file
        import builtins

        real_open = builtins.open

        class Half:
            def __init__(self, fh):
                self.fh = fh

            def write(self, data):
                self.fh.write(data[: len(data) // 2])
                raise OSError(errno.ENOSPC, "No space left on device")

            def __getattr__(self, name):
                return getattr(self.fh, name)

            def __enter__(self):
                return self

            def __exit__(self, *exc):
                self.fh.close()

        def opening(file, mode="r", *args, **kwargs):
            fh = real_open(file, mode, *args, **kwargs)
            return Half(fh) if ".tmp" in str(file) and "w" in mode else fh
        monkeypatch.setattr(builtins, "open", opening)
        monkeypatch.setattr(Path, "write_text", lambda self, text, **kw: opening(
            self, "w").write(text))
        monkeypatch.setattr(Path, "write_bytes", lambda self, data: opening(
            self, "wb").write(data))
    with pytest.raises(OSError):
        write(path)
    monkeypatch.setattr(os, "replace", real_replace)
    monkeypatch.setattr(os, "write", real_write)
    after = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    assert after == before  # the previous artefact, whole, and no temporary file left
    if kind in ("json", "shape"):
        json.loads((tmp_path / name).read_text())
