"""``fame bench evolution``: one generation through the real ``snakemake --cores 2``.

For each population (the default four parents, and the seventeen library
shapes of several categories of ``config/scenarios/seating17.yaml``,
constrained to sitting and leaning like the seed's figure 6.6) a temporary workdir gets a small config that reads the models of
``results/models`` as they are; generation 0 (the preprocessed parents) is
made first and not timed; then ``snakemake --cores 2 results/gen1/ranked.json``
is timed. From the jobs' Snakemake ``benchmark:`` files and logs come the
work inside the jobs and the largest resident memory of any job.

The default generation is also run with one candidate per offspring job
(``one_offspring_per_job``), to show what batching saves.

``overhead_share`` is one minus the work inside the evolution jobs (from each
job's start of work to its end, as its log says) over ``cores x wall``: it
counts Snakemake's scheduling, the start of every job's process and idle cores.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

#: The scenario whose population, constraints and budget the 17-shape generation takes.
SCENARIO17 = "config/scenarios/seating17.yaml"
CORES = 2


def _snakemake(workdir, *targets):
    repo = Path(__file__).resolve().parents[2]
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(repo / "Snakefile"),
           "--directory", str(workdir), "--configfile", str(Path(workdir) / "config.yaml"),
           "--cores", str(CORES), *targets]
    start = time.perf_counter()
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode:
        from ..errors import FameError

        raise FameError(f"snakemake failed: {run.stderr[-2000:]}", workdir)
    return time.perf_counter() - start


def _config(models, evolution: dict) -> str:
    """The default config with these ``evolution`` settings, one generation, no experiment."""
    import yaml

    repo = Path(__file__).resolve().parents[2]
    config = yaml.safe_load((repo / "config.yaml").read_text())
    config["evolution"].update(evolution, generations=1, models=str(Path(models).resolve()))
    config["evolution"].pop("results", None)
    config["evolution"].pop("selections", None)
    config["matching"]["hybrids"] = None
    config["inputs"] = []
    return yaml.safe_dump(config)


def _priors() -> list:
    """The arrangement priors the generation's offspring jobs read (``results/models``
    of the workdir, learned from its library: models trained elsewhere have none beside
    them); made in the untimed setup, as a run learns them once, before its first
    generation."""
    import yaml

    from ..vocab import CATEGORIES

    repo = Path(__file__).resolve().parents[2]
    kinds = yaml.safe_load((repo / "config.yaml").read_text())["library"]["kinds"]
    return [f"results/models/{k}.prior.json" for k in kinds if k in CATEGORIES]


def _job_work(workdir) -> float:
    """Seconds of work inside the generation's jobs, from their logs' ``done in`` lines."""
    total = 0.0
    for log in (Path(workdir) / "logs" / "evolution" / "gen1").glob("*.log"):
        found = re.findall(r"done in ([0-9.]+) s", log.read_text())
        total += float(found[-1]) if found else 0.0
    return total


def _steps(workdir) -> dict:
    """Seconds per step of the offspring jobs (compose, preprocess, match, lfd), from their logs."""
    out = {}
    for log in (Path(workdir) / "logs" / "evolution" / "gen1").glob("shard_*.log"):
        for line in log.read_text().splitlines():
            if line.startswith("["):
                for step, t in re.findall(r"(compose|preprocess|match|lfd) ([0-9.]+) s", line):
                    out[step] = round(out.get(step, 0.0) + float(t), 2)
    return out


def _peak_rss(workdir) -> float:
    """The largest ``max_rss`` (MB) of the generation's benchmark files."""
    peak = 0.0
    for tsv in (Path(workdir) / "benchmarks" / "evolution" / "gen1").glob("*.tsv"):
        header, *rows = tsv.read_text().splitlines()
        col = header.split("\t").index("max_rss")
        for row in rows:
            value = row.split("\t")[col]
            if value not in ("", "-", "NA"):
                peak = max(peak, float(value))
    return peak


def one_generation(models, evolution: dict) -> dict:
    """Time one generation with these ``evolution`` settings through Snakemake (module doc)."""
    with tempfile.TemporaryDirectory(prefix="fame-bench-") as tmp:
        (Path(tmp) / "config.yaml").write_text(_config(models, evolution))
        setup = _snakemake(tmp, "results/gen0/selected.json", *_priors())
        wall = _snakemake(tmp, "results/gen1/ranked.json")
        summary = json.loads((Path(tmp) / "results" / "gen1" / "candidates.json").read_text())
        work = _job_work(tmp)
        offspring = summary["offspring"]
        return {"generation_s": round(wall, 2), "setup_s": round(setup, 2),
                "candidates": summary["candidates"], "offspring": offspring,
                "ranked": summary["statuses"].get("ranked", 0),
                "seconds_per_offspring": round(wall / max(offspring, 1), 3),
                "job_work_s": round(work, 2), "offspring_steps_s": _steps(tmp),
                "overhead_share": round(max(0.0, 1 - work / (CORES * wall)), 3),
                "peak_rss_mb": round(_peak_rss(tmp), 1), "reasons": summary["reasons"]}


def bench_evolution(models_dir="results/models", repeats: int = 1) -> dict:
    """One generation of the default parents and of the 17-shape population, ``repeats`` times.

    Figures are medians over the repeats.
    """
    import statistics

    import yaml

    repo = Path(__file__).resolve().parents[2]
    defaults = yaml.safe_load((repo / "config.yaml").read_text())["evolution"]
    many = {**defaults, **yaml.safe_load((repo / SCENARIO17).read_text())["evolution"]}

    def runs(settings):
        return [one_generation(models_dir, settings) for _ in range(max(1, repeats))]

    def med(rows, keys):
        return {k: statistics.median(r[k] for r in rows) for k in keys}

    keys = ("generation_s", "candidates", "offspring", "seconds_per_offspring",
            "overhead_share", "peak_rss_mb")
    four, seventeen, single = runs(defaults), runs(many), runs({**defaults, "shard_size": 1})
    out = med(four, keys)
    out["shard_size"] = defaults["shard_size"]
    out["one_offspring_per_job"] = med(single, ("generation_s", "overhead_share"))
    out.update(parents=defaults["parents"], reasons=four[0]["reasons"],
               job_work_s=med(four, ["job_work_s"])["job_work_s"],
               offspring_steps_s=four[0]["offspring_steps_s"],
               generation17_s=med(seventeen, ["generation_s"])["generation_s"],
               generation17={**med(seventeen, keys[1:]), "reasons": seventeen[0]["reasons"],
                             "scenario": SCENARIO17},
               repeats=max(1, repeats), cores=CORES)
    return out
