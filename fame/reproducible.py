"""Are two runs the same? Byte-for-byte comparison of their JSON and PLY artefacts.

Two runs of the workflow with the same config and seed give the same bytes in
every JSON and PLY artefact, whatever ``--cores`` or executor (timings live in
logs and ``benchmarks/``, never in artefacts). :func:`compare` checks that and,
for a JSON file that differs, names the first key where it does.
"""

from __future__ import annotations

import json
from pathlib import Path

#: What counts as an artefact.
SUFFIXES = (".json", ".ply")


def artefact_files(root) -> dict:
    """``{relative path: path}`` of every JSON and PLY file under ``root`` (temporary files of
    interrupted writes, named ``.NAME.*.tmp``, are not artefacts)."""
    root = Path(root)
    return {p.relative_to(root).as_posix(): p for p in sorted(root.rglob("*"))
            if p.is_file() and p.suffix in SUFFIXES and not p.name.startswith(".")}


def first_difference(a, b, where: str = "") -> str | None:
    """The path (``key/0/key``) of the first place where two JSON values differ."""
    if type(a) is not type(b):
        return where or "/"
    if isinstance(a, dict):
        for key in sorted(set(a) | set(b)):
            if key not in a or key not in b:
                return f"{where}/{key}"
            found = first_difference(a[key], b[key], f"{where}/{key}")
            if found:
                return found
        return None
    if isinstance(a, list):
        if len(a) != len(b):
            return f"{where} (length {len(a)} against {len(b)})"
        for k, (x, y) in enumerate(zip(a, b)):
            found = first_difference(x, y, f"{where}/{k}")
            if found:
                return found
        return None
    return None if a == b else (where or "/")


def compare(a, b) -> dict:
    """Compare the artefacts of two results folders.

    Returns
    -------
    dict
        ``files`` (in both), ``same``, ``differ`` (relative paths), ``only_a``,
        ``only_b``, and ``where``: for each differing JSON file the first key
        that differs.
    """
    files_a, files_b = artefact_files(a), artefact_files(b)
    both = sorted(set(files_a) & set(files_b))
    differ, where = [], {}
    for rel in both:
        data_a, data_b = files_a[rel].read_bytes(), files_b[rel].read_bytes()
        if data_a == data_b:
            continue
        differ.append(rel)
        if rel.endswith(".json"):
            try:
                where[rel] = first_difference(json.loads(data_a), json.loads(data_b))
            except ValueError:
                where[rel] = "not JSON"
    return {"a": str(a), "b": str(b), "files": len(both), "same": len(both) - len(differ),
            "differ": differ, "where": where,
            "only_a": sorted(set(files_a) - set(files_b)),
            "only_b": sorted(set(files_b) - set(files_a))}


def identical(report: dict) -> bool:
    """Whether a :func:`compare` report found the two folders the same."""
    return not (report["differ"] or report["only_a"] or report["only_b"])
