"""One plan, one folder: offspring ids that name one shape for the life of a results folder.

Every offspring id carries its *plan tag*, a digest of the generation's
crossover plan: ``gen2_3fa9c2_o0013`` is candidate 13 of the plan ``3fa9c2``
of generation 2. The tag is the first :data:`TAG_DIGITS` hex digits of the
SHA-256 of what the plan is made of (every candidate's move and resolved
steps, the constraints and settings, and the digest of every parent's
artefacts, which ``selected.json`` holds), so

* the same plan gets the same ids in any folder, on any machine (a run stays
  reproducible byte for byte, and a re-run of an unchanged plan reuses its
  finished offspring);
* another plan (other parents picked, other constraints, a parent remade)
  gets other ids, so a name never means two shapes; no counter or other state
  is needed, which a deleted file would reset.

Where a new tag equals one already in the folder for a different plan (one
chance in about 10^7 per pair of plans), the tag is lengthened to
:data:`LONG_TAG_DIGITS` digits.

``genN/plan.json`` names the plan the folder holds. When the checkpoint of a
generation makes a plan other than the one its folder holds, the old plan's
folder and every later generation's (made from it) are moved, each by one
rename, into ``replaced/genN_TAG/``, and ``evolved/`` (their union) is
removed; the latest generation goes first, so a crash at any point leaves
each generation's folder whole (its old plan) or gone, never a mix, and the
next run finishes the job.

A replaced plan's folder is whole, its ``crossover.json`` included: Snakemake
deletes a checkpoint's output before it runs the job again, so each plan's
``crossover.json`` has a second name, :data:`KEPT_PLAN` (a hard link, else a
copy), that Snakemake does not know and that :func:`adopt` turns back into
``crossover.json`` when it moves the folder. Each moved folder gets
``replaced.json`` (:data:`RECORD`): when, and by which plan of which generation.
``fame replaced list`` shows them and ``fame replaced restore`` brings one back
(:mod:`fame.evolution.replaced`).
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
from pathlib import Path

from ..atomic import write_json
from ..errors import FameError
from ..schemas import read_json, validate

#: Hex digits of a plan tag.
TAG_DIGITS = 6
#: Hex digits of a tag that would otherwise equal another plan's in the folder.
LONG_TAG_DIGITS = 12
#: An offspring id: generation, plan tag, candidate number.
OFFSPRING_ID = re.compile(r"gen([1-9][0-9]*)_([0-9a-f]{6}|[0-9a-f]{12})_o([0-9]{4,})")
#: The marker of the plan a generation's folder holds.
MARKER = "plan.json"
#: Where the folders of replaced plans go, under the evolution's results folder.
REPLACED = "replaced"
#: The second name of a generation's ``crossover.json``, which Snakemake does not delete.
KEPT_PLAN = ".crossover.json"
#: A replaced plan's record in its folder: when, and by which plan.
RECORD = "replaced.json"


def offspring_id(generation: int, tag: str, k: int) -> str:
    """The id of candidate ``k`` of a generation's plan ``tag``, e.g. ``gen2_3fa9c2_o0013``."""
    return f"gen{generation}_{tag}_o{k:04d}"


def id_generation(sid: str) -> int | None:
    """The generation of an offspring id, ``None`` for any other id (an initial parent's)."""
    match = OFFSPRING_ID.fullmatch(sid) if isinstance(sid, str) else None
    return int(match.group(1)) if match else None


def plan_digest(data: dict, inputs: str) -> str:
    """The full SHA-256 hex digest of a plan (its JSON, canonical) and its inputs' digest."""
    text = json.dumps({"plan": data, "inputs": inputs}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()


def marker(gen_dir) -> dict | None:
    """The ``plan.json`` of a generation's folder, ``None`` where it has none or a broken one."""
    path = Path(gen_dir) / MARKER
    if not path.is_file():
        return None
    try:
        return read_json(path)
    except FameError:
        return None


def choose_tag(digest: str, gen_dir) -> str:
    """The tag of a plan: its digest's first :data:`TAG_DIGITS` hex digits, or
    :data:`LONG_TAG_DIGITS` where those name another plan already in the folder."""
    gen_dir = Path(gen_dir)
    short = digest[:TAG_DIGITS]
    held = [marker(gen_dir)] + [marker(p) for p in
                                (gen_dir.parent / REPLACED).glob(f"{gen_dir.name}_{short}")]
    if any(m and m.get("tag") == short and m.get("digest") != digest for m in held):
        return digest[:LONG_TAG_DIGITS]
    return short


def _has_content(folder: Path) -> bool:
    return folder.is_dir() and any(folder.iterdir())


def _later_generations(gen_dir: Path) -> list:
    """The folders of the generations after ``gen_dir``'s, latest first."""
    n = int(gen_dir.name[3:])
    later = [p for p in gen_dir.parent.glob("gen*") if p.name[3:].isdigit()
             and int(p.name[3:]) > n and p.is_dir()]
    return sorted(later, key=lambda p: -int(p.name[3:]))


def keep_plan(path) -> None:
    """Give a generation's ``crossover.json`` its second name :data:`KEPT_PLAN` (a hard link
    where the file system has them, else a copy), so that its folder stays whole when it is
    replaced."""
    path = Path(path)
    kept = path.parent / KEPT_PLAN
    tmp = path.parent / f"{KEPT_PLAN}.new"
    tmp.unlink(missing_ok=True)
    try:
        os.link(path, tmp)
    except OSError:
        shutil.copy2(path, tmp)
    os.replace(tmp, kept)


def _whole(folder: Path) -> None:
    """A moved folder's ``crossover.json`` back from its second name (see :func:`keep_plan`)."""
    kept, plan = folder / KEPT_PLAN, folder / "crossover.json"
    if kept.is_file() and not plan.is_file():
        os.replace(kept, plan)
    else:
        kept.unlink(missing_ok=True)


def _move(folder: Path, log, by: dict | None = None, together: str | None = None) -> Path:
    """Move a generation's folder into ``replaced/`` by one rename (see the module doc); ``by``
    (the generation and tag of the plan that replaces it) and ``together`` (the name, in
    ``replaced/``, of the earliest folder moved with it) go into its :data:`RECORD`."""
    import datetime

    held = marker(folder)
    tag = held["tag"] if held else "untagged"
    target = folder.parent / REPLACED / f"{folder.name}_{tag}"
    target.parent.mkdir(parents=True, exist_ok=True)
    if target.exists():  # the same plan replaced before: the same files
        _remove(target)
    os.replace(folder, target)
    _whole(target)
    when = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    record = {"format": "fame-replaced/1", "generation": int(folder.name[3:]), "tag": tag,
              "replaced_at": when, "replaced_by": by, "together": together or target.name}
    validate(record, "replaced", target / RECORD)
    write_json(target / RECORD, record)
    log(f"moved {folder.name}/ (plan {tag}) to {REPLACED}/{target.name}/")
    return target


def _remove(folder: Path) -> None:
    """Remove a folder: first renamed out of the way (one step), then deleted."""
    trash = folder.parent / f".{folder.name}.removing"
    if trash.exists():
        shutil.rmtree(trash)
    os.replace(folder, trash)
    shutil.rmtree(trash)


def adopt(gen_dir, generation: int, tag: str, digest: str, log=print) -> list:
    """Make ``gen_dir`` the folder of plan ``tag``: move an other plan's folder and every later
    generation's into ``replaced/``, remove ``evolved/``, and write ``plan.json``.

    A folder that already holds plan ``tag`` is kept as it is (its finished
    offspring are reused). Returns the names of the folders moved.
    """
    gen_dir = Path(gen_dir)
    root = gen_dir.parent
    for trash in root.glob(".*.removing"):  # left by a crash in _remove
        shutil.rmtree(trash, ignore_errors=True)
    held = marker(gen_dir)
    moved = []
    if _has_content(gen_dir) and not (held and held.get("tag") == tag):
        moved = set_aside(gen_dir, {"generation": generation, "tag": tag}, log)
    data = {"format": "fame-plan/1", "generation": generation, "tag": tag, "digest": digest}
    if moved or held != data:  # an unchanged marker stays untouched
        write_json(gen_dir / MARKER, data)
    return moved


def set_aside(gen_dir, by: dict, log=print) -> list:
    """Move a generation's folder and every later generation's into ``replaced/`` (the latest
    first), after removing ``evolved/``; ``by`` names the plan that replaces them. Returns
    the names of the folders moved."""
    gen_dir = Path(gen_dir)
    root = gen_dir.parent
    if (root / "evolved").is_dir():
        _remove(root / "evolved")
        log("removed evolved/ (the union of the replaced generations)")
    held = marker(gen_dir)
    together = f"{gen_dir.name}_{held['tag'] if held else 'untagged'}"
    moved = []
    for folder in [*_later_generations(gen_dir), gen_dir]:
        if folder.is_dir():
            _move(folder, log, by, together)
            moved.append(folder.name)
    return moved

