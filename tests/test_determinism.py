"""Same config and seed, same bytes: two runs of a small workflow from scratch, on 1 and on 2
cores, give byte-identical JSON and PLY artefacts; another evolution seed gives other offspring.
(The default workflow and the SLURM run are compared with ``fame compare``: README,
"Determinism".)"""

import json

from fame.reproducible import compare, identical
from test_evolution_workflow import snakemake, write_config

TARGETS = ["results/gen1/selected.json", "results/gen1/gallery.png",
           "results/models/normalization.json"]


def run_in(path, cores, **evolution):
    path.mkdir()
    write_config(path, **evolution)
    run = snakemake(path, *TARGETS, "--cores", cores)
    assert run.returncode == 0, run.stderr[-3000:]
    return path / "results"


def test_one_and_two_cores_give_the_same_bytes_and_another_seed_other_offspring(tmp_path):
    one = run_in(tmp_path / "one", "1")
    two = run_in(tmp_path / "two", "2")
    report = compare(one, two)
    assert identical(report), {k: report[k] for k in ("differ", "where", "only_a", "only_b")}
    compared = {p.relative_to(one).as_posix() for p in one.rglob("*.json")}
    assert report["files"] > 100 and any(f.startswith("gen1/scores/") for f in compared)
    other = run_in(tmp_path / "seed1", "2", seed=1)
    plan_a = json.loads((one / "gen1" / "crossover.json").read_text())
    plan_b = json.loads((other / "gen1" / "crossover.json").read_text())
    assert [c["move"] for c in plan_a["candidates"]] != [c["move"] for c in plan_b["candidates"]]
    assert not identical(compare(one, other))
