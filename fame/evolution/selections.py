"""The user's picks: ``selections/genN.txt``, read, checked and written.

A selection file names, one per line, the shapes of generation N that become
the parents of generation N+1 (``#`` starts a comment). The workflow reads it
and never writes it; ``fame select`` writes it after checking the ids.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import FameError

#: Statuses of candidates that became valid offspring (diverse or not).
VALID = ("ranked", "not_diverse")


def valid_ids(summary: dict) -> list:
    """Ids of a generation's valid offspring, from its ``candidates.json``."""
    return [c["id"] for c in summary["shapes"] if c["status"] in VALID]


def generation_ids(index: dict) -> list:
    """The shapes of a generation a user may pick, from the file that lists them: the valid
    offspring of a ``candidates.json``, or every initial parent of generation 0's
    ``selected.json`` (never from a folder's listing, which may hold other files)."""
    if index.get("format") == "fame-selected/1":
        return list(index.get("population", index["ids"]))
    return valid_ids(index)


def listed(path, what: str, text: str | None = None) -> list:
    """``(line number, entry)`` of a user's list file (the ``what`` in errors): one entry per
    line, ``#`` starts a comment, blank lines skipped. ``text`` is the file's content where it
    was read before (a run's picks are read when the run is asked for: :func:`pick_record`).

    Raises
    ------
    FameError
        For a file that cannot be read or is not UTF-8.
    """
    path = Path(path)
    try:
        lines = (path.read_text(encoding="utf-8") if text is None else text).splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise FameError(f"cannot read the {what}: {exc}", path) from None
    return [(k + 1, x) for k, x in enumerate(line.split("#")[0].strip() for line in lines) if x]


def read_selection(path, generation: int, known=None, text: str | None = None) -> list:
    """The ids of a user's selection file ``selections/genN.txt`` (one per line, ``#`` comments).

    Parameters
    ----------
    known : collection of str, optional
        The ids the generation has; others are refused.
    text : str, optional
        The file's content as read before (else it is read now).

    Raises
    ------
    FameError
        For an empty file, an id named twice, an id of another generation, or
        an unknown id (one of another plan of the generation: its offspring
        were bred from other parents).
    """
    entries = listed(path, "selection", text)
    if not entries:
        raise FameError("the selection names no shape (one id per line)", path)
    seen = {}
    for line, sid in entries:
        if sid in seen:
            raise FameError(f"{sid!r} is named twice (lines {seen[sid]} and {line})", path,
                            f"line {line}")
        seen[sid] = line
        _check_id(sid, generation, known, path, f"line {line}")
    return list(seen)


def _check_id(sid: str, generation: int, known, *where) -> None:
    """Refuse an id a pick of ``generation`` cannot name (``where``: the FameError's place)."""
    from .plans import id_generation

    if generation > 0 and id_generation(sid) != generation:
        raise FameError(f"{sid!r} is not a shape of generation {generation} "
                        f"(its ids are gen{generation}_PLAN_oNNNN)", *where)
    if known is not None and sid not in known:
        why = (" (an id of an earlier plan of the generation, bred from other parents: "
               "pick again from the current one)" if generation > 0 else "")
        raise FameError(f"generation {generation} has no offspring {sid!r}{why}", *where)


def check_selections(folder, generations: int, initial_ids, results="results",
                     only=None) -> None:
    """Refuse, before any work, a selection file that names ids it cannot name, and a
    constraints file with an unknown label.

    ``selections/gen0.txt`` may name only initial parents; ``genN.txt`` only ids
    ``genN_PLAN_oNNNN``, and, once generation N has been made, only the valid offspring of
    its plan (a pick wholly of an earlier plan is left to the generation's selection, which
    says it is not used: :func:`stale_pick`). ``only`` checks one generation's file alone.

    Raises
    ------
    FameError
        Naming the file and line.
    """
    from ..schemas import read_json

    folder = Path(folder)
    if not folder.is_dir():
        return
    if only is None:  # also the files of generations beyond the configured ones
        numbers = [int(p.name[3:-4]) for p in folder.glob("gen*.txt") if p.name[3:-4].isdigit()]
        generations = max([generations, *numbers])
        for path in folder.glob("gen*.constraints.txt"):
            read_constraints(path)
    for gen in range(0, generations + 1) if only is None else [only]:
        path = folder / f"gen{gen}.txt"
        if not path.exists():
            continue
        known = set(initial_ids) if gen == 0 else None
        candidates = Path(results) / f"gen{gen}" / "candidates.json"
        if gen > 0 and candidates.is_file():
            data = read_json(candidates)
            if stale_pick(path, gen, data.get("tag")):
                continue  # of an earlier plan: the generation's selection says so, unused
            known = set(valid_ids(data))
        read_selection(path, gen, known)


def stale_pick(path, generation: int, tag, text: str | None = None) -> str | None:
    """The plan tag of a pick file whose every id belongs to another plan of the generation than
    plan ``tag`` (a pick made before the generation was bred again from other parents), else
    ``None``. Such a pick cannot name a current shape, and is not used."""
    from .plans import OFFSPRING_ID

    if tag is None or generation == 0:
        return None
    tags = set()
    for _, sid in listed(path, "selection", text):
        match = OFFSPRING_ID.fullmatch(sid)
        if not match or int(match.group(1)) != generation:
            return None
        tags.add(match.group(2))
    old = tags - {tag}
    return sorted(old)[0] if old and tags == old else None


def write_selection(generation: int, ids, folder="selections", results="results") -> Path:
    """Write the user's ``selections/genN.txt`` (what ``fame select N ID ...`` does).

    The ids are checked first: ids of generation N, and, once it has been made,
    its valid offspring (generation 0: its initial parents).

    Raises
    ------
    FameError
        For a negative generation or an id it cannot name; nothing is written then.
    """
    from ..atomic import atomic_path

    if generation < 0:
        raise FameError(f"generation must be 0 or more, got {generation}")
    path = Path(folder) / f"gen{generation}.txt"
    check_ids(ids, generation, pickable(generation, results), path.name)
    with atomic_path(path) as out:
        out.write_text("".join(f"{i}\n" for i in ids))
    return path


def pick_text(path) -> str | None:
    """The content of a user's pick file now (``None`` without one): what a run asked for now
    breeds from, whatever is saved while it runs.

    Raises
    ------
    FameError
        For a file that cannot be read or is not UTF-8.
    """
    if path is None or not Path(path).is_file():
        return None
    try:
        return Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise FameError(f"cannot read the selection: {exc}", path) from None


def pick_record(path, text: str | None, ids) -> dict | None:
    """What ``selected.json`` says of the pick it took: the file, the SHA-256 of its content as
    read when the run was asked for, and the ids it names (``None`` where no pick was used)."""
    import hashlib

    if path is None or text is None:
        return None
    return {"file": str(path), "sha256": hashlib.sha256(text.encode("utf-8")).hexdigest(),
            "ids": list(ids)}


def pickable(generation: int, results="results"):
    """The ids a pick of a generation may name (``None`` while the generation is not made):
    the initial parents, or the valid offspring of the generation's current plan."""
    from ..schemas import read_json

    if generation == 0:
        return set(_initial_ids(results))
    candidates = Path(results) / f"gen{generation}" / "candidates.json"
    return set(valid_ids(read_json(candidates))) if candidates.is_file() else None


def check_ids(ids, generation: int, known, where: str) -> list:
    """The ids of a pick, checked as :func:`read_selection` checks a file's (``where`` names
    what the user wrote: the file, or the request).

    Raises
    ------
    FameError
        For no id, an id that is not a string, one named twice, more ids than
        the generation has, or an id it does not have.
    """
    if not isinstance(ids, (list, tuple)) or not ids or not all(isinstance(i, str) for i in ids):
        raise FameError("a pick must name at least one shape id", where)
    twice = sorted({i for i in ids if list(ids).count(i) > 1})
    if twice:
        raise FameError(f"{twice[0]!r} is named more than once", where)
    if known is not None and len(ids) > len(known):
        raise FameError(f"{len(ids)} ids, but generation {generation} has only {len(known)} "
                        "shapes to pick", where)
    for sid in ids:
        _check_id(sid, generation, None, where)
    unknown = [sid for sid in ids if known is not None and sid not in known]
    if len(unknown) == 1:
        _check_id(unknown[0], generation, known, where)
    elif unknown:
        why = (" (ids of an earlier plan of the generation, bred from other parents: pick "
               "again from the current one)" if generation > 0 else "")
        raise FameError(f"generation {generation} has no offspring "
                        f"{', '.join(repr(i) for i in unknown)}{why}", where)
    return list(ids)


def _initial_ids(results) -> list:
    """The initial parents' ids, from ``results/gen0/selected.json``."""
    from ..schemas import read_json

    path = Path(results) / "gen0" / "selected.json"
    if not path.is_file():
        raise FameError("generation 0 has not been made: run the workflow first", path)
    return generation_ids(read_json(path))


def constraints_path(folder, generation: int) -> Path:
    """Where a user's label constraints of generation N live: ``selections/genN.constraints.txt``."""
    return Path(folder) / f"gen{generation}.constraints.txt"


def read_constraints(path) -> list:
    """``L_user`` of one generation from its constraints file (labels one per line, ``#``
    comments; a file without labels means no constraint).

    Raises
    ------
    FameError
        For an unreadable file or an unknown label, naming the file and line.
    """
    from ..vocab import LABELS

    labels = []
    for line, label in listed(path, "constraints"):
        if label not in LABELS:
            raise FameError(f"unknown label {label!r}; expected one of {', '.join(LABELS)}",
                            path, f"line {line}")
        labels.append(label)
    return sorted(set(labels))


def check_labels(labels, where="constraints") -> list:
    """The sorted distinct labels of ``labels``, or a FameError naming the first unknown one."""
    from ..vocab import LABELS

    if not isinstance(labels, (list, tuple)) or not all(isinstance(x, str) for x in labels):
        raise FameError("constraints must be a list of label names", where)
    unknown = [x for x in labels if x not in LABELS]
    if unknown:
        raise FameError(f"unknown label {unknown[0]!r}; expected some of {', '.join(LABELS)}",
                        where)
    return sorted(set(labels))


def write_constraints(generation: int, labels, folder="selections") -> Path:
    """Write ``selections/genN.constraints.txt``: the labels generation N's offspring must keep.

    It overrides ``evolution.constraints`` for that generation; an empty list means none.

    Raises
    ------
    FameError
        For a generation below 1 or an unknown label; nothing is written then.
    """
    from ..atomic import atomic_path

    if generation < 1:
        raise FameError(f"constraints apply to generations 1 and later, got {generation}")
    labels = check_labels(labels, f"gen{generation}.constraints.txt")
    path = constraints_path(folder, generation)
    text = (f"# labels every offspring of generation {generation} keeps (none: unconstrained)\n"
            + "".join(f"{x}\n" for x in labels))
    with atomic_path(path) as out:
        out.write_text(text)
    return path
