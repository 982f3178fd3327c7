"""Real furniture as training shapes of the workflow's models (config ``models.real``).

A real data set (:data:`fame.datasets.REAL_SETS`) is prepared once
(:func:`prepare_real_set`): every model imported through the normal importer,
its parts labelled (its ``truth.json``, else predicted by the library-only
model of its category), its analysis points sampled and its interaction scenes
simulated, each written as an artefact (``shapes/ID.json`` + ``ID.ply``,
``points/ID.points.ply``, ``scenes/ID.json``, and ``report.json``: what was
imported, with which labels, and what was skipped and why). The models then
learn from the library's shapes and at most ``per_category`` of the prepared
real shapes of each category (:func:`real_training_examples`), drawn as the
cross-validation draws them (:func:`fame.functionality.realcv.capped`).
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from ..errors import FameError


def held_out_groups(paths, root=None) -> list:
    """The cross-validation groups (:func:`fame.datasets.product_of`) of those ``paths``
    that are models of a real data set under ``root``: the workflow's own inputs taken
    from the real sets, kept out of the real training shapes with their whole product."""
    from ..datasets import REAL_SETS, product_of, realdata_dir

    root = Path(root) if root is not None else realdata_dir()
    if root is None:
        return []
    out = set()
    for p in paths:
        p = Path(p).resolve()
        if p.parent.parent == root.resolve() and p.parent.name in REAL_SETS \
                and (p / "manifest.json").is_file():
            out.add(product_of(p))
    return sorted(out)


def prepare_real_set(name, out, library_models, root=None, held_out=(), log=print) -> dict:
    """Import, label, sample and simulate every model of real data set ``name``.

    Parameters
    ----------
    name : str
        One of :data:`fame.datasets.REAL_SETS`.
    out : path
        The folder written: ``shapes/``, ``points/``, ``scenes/`` and ``report.json``.
    library_models : dict
        Category -> library-only model; labels the parts of models without truth.
    root : path, optional
        The folder holding the real data sets (default :func:`fame.datasets.realdata_dir`).
    held_out : list of str
        Groups (:func:`held_out_groups`) whose models are not prepared (skipped as held out).

    Returns
    -------
    dict
        The report: ``set``, ``imported`` (per model ``id``, ``category``, ``group``,
        ``labels``: ``truth.json`` or ``predicted``, and ``unlabeled`` parts) and
        ``skipped`` (``model``, ``why``).

    Raises
    ------
    FameError
        If the set has no models (absent real data).
    """
    from ..atomic import write_json
    from ..datasets import real_set_models
    from ..geometry.sampling import save_points
    from ..schemas import validate
    from ..geometry.shape import save_shape
    from .realcv import import_real, labelled
    from .scenes import simulate

    if not real_set_models(name, root):
        raise FameError(f"real data set {name!r} not found or empty (config models.real.root "
                        "or FAME_REALDATA names the folder holding it)", root)
    out = Path(out)
    imported = []
    with tempfile.TemporaryDirectory() as work:
        models, skipped = import_real([name], work, root, log)
        for m in models:
            if m.group in held_out:
                skipped.append({"source": name, "model": m.name,
                                "why": f"held out: {m.group} is an input of the workflow"})
                continue
            if m.category not in library_models:
                skipped.append({"source": name, "model": m.name,
                                "why": f"category {m.category!r} has no model"})
                continue
            shape = labelled(m, library_models)
            scene = simulate(shape, m.cloud)
            validate(scene, "scene")
            save_shape(shape, out / "shapes" / f"{shape.id}.json")
            save_points(m.cloud, out / "points" / f"{shape.id}.points.ply")
            write_json(out / "scenes" / f"{shape.id}.json", scene)
            imported.append({"id": shape.id, "category": m.category, "group": m.group,
                             "labels": "truth.json" if m.truth else "predicted",
                             "unlabeled": sum(p.label is None for p in shape.parts),
                             "parts": len(shape.parts)})
    report = {"format": "fame-real-set/1", "set": name, "held_out": sorted(held_out),
              "imported": imported,
              "skipped": [{"model": s["model"], "why": s["why"]} for s in skipped]}
    write_json(out / "report.json", report)
    if log:
        log(f"{name}: {len(imported)} models prepared, {len(skipped)} skipped")
    return report


def drawn_real(set_dirs, per_category: int, seed: int = 0) -> list:
    """The prepared real shapes the models learn from: at most ``per_category`` per
    category, drawn with ``seed`` over all sets together, from the sets' reports.

    Returns
    -------
    drawn : list of dict
        ``dir`` (the set's folder), ``id`` and ``category`` of each drawn shape.
    prepared : int
        How many shapes the sets hold.
    """
    from ..schemas import read_json
    from .realcv import capped

    rows = []  # every prepared shape, in the order its folder lists it
    for d in set_dirs:
        report = read_json(Path(d) / "report.json")
        rows += [{"dir": Path(d), "id": r["id"], "category": r["category"]}
                 for r in sorted(report["imported"], key=lambda r: f"{r['id']}.json")]
    return capped(rows, per_category, seed, key=lambda r: r["category"]), len(rows)


def real_training_examples(set_dirs, per_category: int, seed: int = 0, log=None) -> list:
    """Training examples of prepared real sets, at most ``per_category`` per category
    (:func:`drawn_real`).

    Parameters
    ----------
    set_dirs : list of path
        Folders written by :func:`prepare_real_set`.
    per_category : int
        Most real shapes per category (drawn with ``seed``, over all sets together).
    """
    from .train import load_examples

    kept, prepared = drawn_real(set_dirs, per_category, seed)
    loaded = {}  # only the drawn shapes are read
    for d in dict.fromkeys(r["dir"] for r in kept):
        ids = {r["id"] for r in kept if r["dir"] == d}
        for e in load_examples([d / "shapes"], [d / "points"], [d / "scenes"], keep=ids):
            loaded[d, e.id] = e
    examples = [loaded[r["dir"], r["id"]] for r in kept]
    if log:
        counts = {}
        for r in kept:
            counts[r["category"]] = counts.get(r["category"], 0) + 1
        log(f"{len(kept)} of {prepared} real training shapes (at most {per_category} per "
            f"category): {dict(sorted(counts.items()))}")
    return examples


def real_bank_rows(set_dirs, per_category: int, seed: int = 0) -> list:
    """``(descriptor, category, id)`` of the drawn real shapes (:func:`drawn_real`), for the
    recognition bank of the models that learn from them."""
    from ..views.lfd import descriptor
    from ..geometry.shape import load_shape

    return [(descriptor(load_shape(r["dir"] / "shapes" / f"{r['id']}.json")), r["category"],
             r["id"]) for r in drawn_real(set_dirs, per_category, seed)[0]]
