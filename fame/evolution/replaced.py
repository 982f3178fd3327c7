"""Replaced plans: what ``replaced/`` holds, and bringing a plan back (``fame replaced``).

When a generation gets a new plan (other picks, other constraints), the
folders of its old plan and of every later generation bred from it move into
``RESULTS/replaced/genN_TAG/``, whole (:mod:`fame.evolution.plans`), each with
``replaced.json``: when, by which plan, and which folders moved together.

:func:`restore` brings a plan back as it was: generation N and the later
generations replaced with it return to ``genN/``..., the plans now in their
place move into ``replaced/`` the same way, the picks and constraints files they
were bred from are written again, generation N-1's ``selected.json`` is made
from those picks, and ``evolved/`` is rebuilt, so that the workflow has nothing
left to do. Snakemake's records of the restored files (which name the jobs of
the plan that replaced them) are removed, and the files' times are set in the
order the workflow makes them, so Snakemake takes them as made by their jobs.
"""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
import time
from pathlib import Path

from ..atomic import atomic_path, write_json
from ..errors import FameError
from ..schemas import read_json, validate
from .plans import KEPT_PLAN, RECORD, REPLACED, keep_plan, marker, set_aside

#: The files of a generation that are the declared outputs of its jobs (Snakemake keeps a
#: record of each); the rest of the folder is written by the offspring jobs beside them.
JOB_OUTPUTS = ("crossover.json", "candidates.json", "diverse.json", "ranked.json",
               "selected.json", "gallery.png", "thumbs")
#: The workflow's rules that make ``evolved/`` (the union and its audit), rebuilt on a restore.
UNION_RULES = ("evolved", "audit")
#: The order in which the workflow makes a generation's files (the file times follow it).
STAGES = (("plan.json", "crossover.json"), ("shards", "offspring", "rejected", "scores", "lfd",
                                            "records"),
          ("candidates.json", "diverse.json", "ranked.json"),
          ("selected.json", "gallery.png", "thumbs"))


def _record(folder: Path) -> dict:
    path = folder / RECORD
    if not path.is_file():
        return {}
    try:
        return read_json(path)
    except FameError:
        return {}


def describe(folder) -> dict:
    """One replaced plan: its name, generation, tag, when and by which plan it was replaced,
    the folders moved with it, its candidates and valid offspring, the picks it was bred from
    (``selected``, and whether they were the user's or the ranking's) and its constraints;
    ``whole`` says whether its plan (``crossover.json``) is there to restore it."""
    from .selections import valid_ids

    folder = Path(folder)
    record = _record(folder)
    held = marker(folder) or {}
    name = folder.name
    gen = record.get("generation") or int(name.split("_")[0][3:])
    entry = {"name": name, "generation": gen, "tag": record.get("tag") or held.get("tag"),
             "replaced_at": record.get("replaced_at"), "replaced_by": record.get("replaced_by"),
             "together": record.get("together"), "candidates": None, "offspring": None,
             "selected": None, "selected_by": None, "constraints": None,
             "whole": (folder / "crossover.json").is_file()
             and (folder / "candidates.json").is_file()}
    if (folder / "candidates.json").is_file():
        summary = read_json(folder / "candidates.json")
        entry.update(candidates=summary.get("candidates"), offspring=len(valid_ids(summary)))
    if (folder / "crossover.json").is_file():
        plan = read_json(folder / "crossover.json")
        entry.update(selected=plan.get("selected"), selected_by=plan.get("selected_by"),
                     constraints=plan.get("constraints"))
    return entry


def listing(results) -> list:
    """Every replaced plan under ``RESULTS/replaced/`` (:func:`describe`), by generation and
    then by when it was replaced."""
    root = Path(results) / REPLACED
    if not root.is_dir():
        return []
    found = [describe(p) for p in root.iterdir()
             if p.is_dir() and p.name.startswith("gen") and "_" in p.name]
    return sorted(found, key=lambda e: (e["generation"], e["replaced_at"] or "", e["name"]))


def _find(results, name: str) -> dict:
    """The replaced plan ``name`` (``genN_TAG``); a FameError naming those there are."""
    plans = {e["name"]: e for e in listing(results)}
    if name not in plans:
        there = ", ".join(plans) or "none"
        raise FameError(f"no replaced plan {name!r} (replaced plans: {there})",
                        Path(results) / REPLACED)
    return plans[name]


def _group(results, entry: dict) -> list:
    """The plan ``entry`` and the later generations' plans replaced with it, earliest first."""
    if not entry["together"]:
        return [entry]
    found = [e for e in listing(results) if e["together"] == entry["together"]
             and e["generation"] >= entry["generation"]]
    by_gen = {}
    for e in found:
        by_gen.setdefault(e["generation"], e)
    group, n = [], entry["generation"]
    while n in by_gen:  # consecutive generations only: each bred from the one before
        group.append(entry if n == entry["generation"] else by_gen[n])
        n += 1
    return group


def _picks_text(ids) -> str:
    return "".join(f"{i}\n" for i in ids)


def _bred_from(results, entry: dict, selections) -> dict:
    """Generation N-1's ``selected.json`` as it was when ``entry`` was bred from it, made
    again from its picks; a FameError where generation N-1 is not the plan it was bred from."""
    from .generation import select
    from .offspring import paths
    from .selections import generation_ids, valid_ids

    root, n = Path(results), entry["generation"]
    prev = root / f"gen{n - 1}"
    where = root / REPLACED / entry["name"]
    if not (prev / "selected.json").is_file():
        raise FameError(f"generation {n - 1} has not been made, so {entry['name']} cannot be "
                        "restored on it", where)
    current = read_json(prev / "selected.json")
    if n - 1 == 0:
        pickable = generation_ids(current)
        ranked = {"shapes": [{"id": i} for i in pickable]}
        shape_paths = {i: str(prev / "offspring" / f"{i}.json") for i in pickable}
        tag = None
    else:
        summary = read_json(prev / "candidates.json")
        pickable = valid_ids(summary)
        ranked = read_json(prev / "ranked.json", "ranked")
        shape_paths = {i: str(paths(prev, i)["shape"]) for i in pickable}
        tag = summary.get("tag")
    wanted = entry["selected"] or []
    missing = [i for i in wanted if i not in pickable]
    if missing:
        raise FameError(f"{entry['name']} was bred from {', '.join(missing)}, which generation "
                        f"{n - 1} no longer has (it has another plan now: restore that "
                        "generation's plan first)", where)
    by_user = entry["selected_by"] == "user"
    pick = Path(selections) / f"gen{n - 1}.txt"
    data = select(n - 1, ranked, pickable, shape_paths, current.get("keep", len(wanted)),
                  str(pick) if by_user else None, tag, _picks_text(wanted) if by_user else None)
    if n - 1 == 0:
        data["population"] = list(current.get("population", pickable))
    if data["ids"] != wanted:
        raise FameError(f"generation {n - 1}'s selection would now take {data['ids']}, not the "
                        f"parents {entry['name']} was bred from ({wanted})", where)
    return data


def _write_user_files(group: list, selections, recorded: dict, log) -> list:
    """The picks and constraints files each restored generation was bred from; a picks file
    the restore must remove or overwrite and that no plan recorded (``recorded``: generation
    -> the ids the plan set aside was bred from) is kept beside it as
    ``genN.txt.before-restore``. Returns the files written."""
    from .selections import constraints_path, listed, write_constraints

    selections = Path(selections)
    written = []
    for entry in group:
        n = entry["generation"]
        pick = selections / f"gen{n - 1}.txt"
        wanted = entry["selected"] if entry["selected_by"] == "user" else None
        if pick.is_file():
            there = [x for _, x in listed(pick, "selection")]
            if there not in (wanted, recorded.get(n)):
                keep = pick.with_name(pick.name + ".before-restore")
                keep.write_bytes(pick.read_bytes())
                log(f"kept the picks that were in {pick.name} as {keep.name}")
            if wanted is None:
                pick.unlink()
        if wanted is not None:
            with atomic_path(pick) as out:
                out.write_text(_picks_text(wanted))
            written.append(pick)
        if entry["constraints"] is not None:
            written.append(write_constraints(n, entry["constraints"], selections))
        elif constraints_path(selections, n).is_file():
            constraints_path(selections, n).unlink()
    return written


def _job_outputs(gen_dir: Path) -> list:
    """A generation's files that Snakemake keeps a record of (see :data:`JOB_OUTPUTS`)."""
    files = [gen_dir / name for name in JOB_OUTPUTS if (gen_dir / name).exists()]
    return files + sorted((gen_dir / "shards").glob("*.json"))


def _retime(gen_dirs: list) -> None:
    """Set the times of the restored folders' files in the order the workflow makes them
    (each generation after the one before it, each stage after the one before it, all now),
    so that no file is older than what it is made from."""
    step = 1_000_000  # 1 ms
    t = time.time_ns() + step
    for gen_dir in gen_dirs:
        for names in STAGES:
            for name in names:
                path = gen_dir / name
                if not path.exists():
                    continue
                for sub in ([*sorted(path.rglob("*")), path] if path.is_dir() else [path]):
                    os.utime(sub, ns=(t, t))
            t += step


def _drop_timings(workdir: Path, results: str, generations: list) -> None:
    """Remove the benchmark files of the restored generations' jobs: they time the jobs of the
    plans set aside, and Snakemake takes a job's benchmark for one of its outputs."""
    import shutil

    from .settings import logs_name

    for n in generations:
        folder = workdir / "benchmarks" / logs_name(results) / f"gen{n}"
        if folder.is_dir():
            shutil.rmtree(folder)


def restore(name: str, results="results", selections="selections", workdir=".",
            snakemake_args=(), cores: int = 2, log=print) -> dict:
    """Bring back the replaced plan ``name`` (``genN_TAG``) and the later generations replaced
    with it (see the module doc).

    Parameters
    ----------
    name : str
        The replaced plan's folder in ``RESULTS/replaced/``.
    results, selections : path
        The evolution's results and selections folders (``evolution.results``,
        ``evolution.selections``), relative to ``workdir`` unless absolute.
    workdir : path
        The workflow's folder (where Snakemake runs and keeps its lock).
    snakemake_args : sequence of str
        Passed on to Snakemake (``--snakefile``, ``--configfile``) to rebuild ``evolved/``.
    cores : int
        ``--cores`` of that run.

    Returns
    -------
    dict
        ``restored`` and ``set_aside`` (folder names), ``written`` (the user's files).

    Raises
    ------
    fame.errors.FameError
        For a plan that does not exist or is not whole, one whose generation N-1 is no longer
        the plan it was bred from, or while a run holds the workflow's lock; nothing is moved.
    """
    from ..workflow import lock_holder

    workdir = Path(workdir).resolve()
    configured = str(selections)  # as the workflow names it, in selected.json's picks
    configured_results = str(results)
    results = Path(results) if Path(results).is_absolute() else workdir / results
    selections = Path(selections) if Path(selections).is_absolute() else workdir / selections
    busy = lock_holder(workdir)
    if busy:
        raise FameError(f"no restore while a run goes on: {busy}")
    entry = _find(results, name)
    group = _group(results, entry)
    for e in group:
        if not e["whole"]:
            raise FameError(f"{e['name']} has no crossover.json (it was replaced before FAME kept "
                            "a replaced plan whole), so it cannot be restored",
                            results / REPLACED / e["name"])
    with contextlib.chdir(workdir):  # its paths as the workflow names them
        bred_from = _bred_from(configured_results, entry, configured)  # checked before moving
    n = entry["generation"]
    recorded = {}  # whom the plans set aside were bred from: their picks need no copy
    for e in group:
        plan = results / f"gen{e['generation']}" / "crossover.json"
        if plan.is_file():
            recorded[e["generation"]] = read_json(plan).get("selected")
    # the plans in their place (none where generation N is gone) and evolved/ move aside
    moved = set_aside(results / f"gen{n}", {"generation": n, "tag": entry["tag"]}, log)
    restored = []
    for e in group:
        target = results / f"gen{e['generation']}"
        os.replace(results / REPLACED / e["name"], target)
        (target / RECORD).unlink(missing_ok=True)
        (target / KEPT_PLAN).unlink(missing_ok=True)
        keep_plan(target / "crossover.json")
        restored.append(target)
        log(f"restored {REPLACED}/{e['name']}/ as gen{e['generation']}/")
    written = _write_user_files(group, selections, recorded, log)
    prev = results / f"gen{n - 1}" / "selected.json"
    validate(bred_from, "selected", prev)
    write_json(prev, bred_from)
    _retime(restored)
    _drop_timings(workdir, configured_results, [e["generation"] for e in group])
    outputs = [prev, *(f for d in restored for f in _job_outputs(d))]
    # Snakemake names each file as the workflow does: relative to its folder
    named = [str(f.relative_to(workdir)) if f.is_relative_to(workdir) else str(f)
             for f in outputs]
    _snakemake(workdir, ["--cleanup-metadata", *named], snakemake_args, cores)
    _snakemake(workdir, list(UNION_RULES), snakemake_args, cores)
    log(f"rebuilt {results.name}/evolved/")
    return {"restored": [d.name for d in restored], "set_aside": moved,
            "written": [str(p) for p in written]}


def _snakemake(workdir: Path, args: list, snakemake_args, cores: int) -> None:
    """Run Snakemake in ``workdir``; a FameError with the end of its output if it fails."""
    cmd = [sys.executable, "-m", "snakemake", *args, "--cores", str(cores), "--directory",
           str(workdir), *snakemake_args]
    done = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True)
    # Snakemake's metadata clean-up fails where a file has no record; the others are cleaned
    unrecorded = "because the metadata was not present" in done.stdout + done.stderr
    if done.returncode != 0 and not (args[0] == "--cleanup-metadata" and unrecorded):
        tail = "\n".join((done.stdout + done.stderr).splitlines()[-15:])
        raise FameError(f"snakemake {' '.join(args[:1])} failed:\n{tail}")
