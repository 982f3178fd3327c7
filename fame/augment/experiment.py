"""The data-augmentation experiment of the thesis's section 6.2: its cloud sets and trainings.

Per category (chairs; tables too when configured) and per **standard set**
(``augment.standard``):

* ``library``: the procedural library's shapes of the category
  (``results/library/CATEGORY``, library seed 0);
* ``real``: the real standard shapes of one split of real labelled shapes
  (:mod:`fame.augment.real`; the COSEG chairs by default).

The **evolved set** is every ranked offspring (after the diversity selection)
of all generations of a population evolved under the category's
functionality constraints, labels carried from the parents' parts
(:func:`evolved_shapes`). The ``real`` standard set's population breeds from
real standard shapes as well as the library parents.

The **test shapes** (:func:`write_tests`) are the same for both standard sets:

* ``test``: the real split's test shapes made partial in two ways, one or two
  units removed (:func:`fame.augment.partial.partial_shape`) and what a single
  view sees (:func:`fame.augment.partial.view_cloud`), measured once;
* ``validation``: the split's validation shapes, made partial the same ways,
  on which design choices are made;
* ``procedural``: library shapes of another seed with units removed (the
  experiment's test shapes before real ones existed), a second row.

PointNet is trained on the standard set alone and with shares of the evolved
set added (nested subsets of one fixed shuffle), once per seed, and every
training is measured on every test set (:func:`train_run`). The **ceiling**
(``augment.ceiling_copies``) trains on the standard set plus partial copies of
its own shapes, made as the test shapes are (:func:`write_ceiling_set`): it
has seen the test shapes' own distribution, so it bounds what any added set
of shapes could gain.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..errors import FameError

#: Shares of the evolved set added to the standard set (the thesis's figure 6.10).
FRACTIONS = (0.0, 0.5, 1.0)
#: Seed of the one shuffle of the evolved set from which the nested subsets are taken.
SUBSET_SEED = 0
#: Offset of each cloud set's sampling seed, so that no two sets share a point pattern.
#: (A single view's points are drawn with its camera seed, :data:`REAL_SEEDS`.)
SAMPLING_OFFSETS = {"standard": 0, "evolved": 100000, "procedural": 200000, "ceiling": 300000,
                    "validation_removed": 400000, "test_removed": 600000}
#: Removal seeds of the ceiling set's partial copies (far from ``test_seed * 100000 + i``).
CEILING_SEED = 10 ** 9
#: Removal (and view) seeds of the real validation and test shapes: base + shape index.
REAL_SEEDS = {"validation": 2 * 10 ** 9, "test": 3 * 10 ** 9}
#: The evaluations of a training: name -> the cloud sets pooled into it, and how they are
#: partial. The first present is the experiment's headline figure.
EVALUATIONS = {"test": ("test_removed", "test_view"),
               "validation": ("validation_removed", "validation_view"),
               "procedural": ("procedural",)}
#: The standard sets ``augment.standard`` may name.
STANDARD_SETS = ("library", "real")


def fraction_name(fraction: float) -> str:
    """The file-name tag of a fraction: ``f0``, ``f25``, ..., ``f100``."""
    return f"f{round(fraction * 100)}"


def evolved_shapes(evolution_dir, category=None, min_score=None) -> tuple:
    """The ranked offspring of every generation of an evolution folder, in rank order.

    Parameters
    ----------
    evolution_dir : str or os.PathLike
        A population's evolution folder (``genN/ranked.json``, ``genN/offspring/``,
        ``genN/scores/``).
    category : str, optional
        The category the offspring must function as, when ``min_score`` is given.
    min_score : float, optional
        Keep only the offspring whose whole shape scores at least this for
        ``category`` (the normalised score of ``genN/scores/ID.json``, the one
        partial matching compares with θ); ``None`` keeps every ranked offspring.

    Returns
    -------
    kept : list of fame.geometry.shape.Shape
    dropped : list of str
        The ids of the ranked offspring left out, in rank order.

    Raises
    ------
    FameError
        If no offspring is ranked, or none is kept.
    """
    from ..geometry.shape import load_shape

    evolution_dir = Path(evolution_dir)
    gens = sorted((p for p in evolution_dir.glob("gen*") if p.name[3:].isdigit()
                   and int(p.name[3:]) > 0), key=lambda p: int(p.name[3:]))
    shapes, dropped = [], []
    for gen in gens:
        ranked = json.loads((gen / "ranked.json").read_text())
        for e in ranked["shapes"]:
            if min_score is not None and whole_score(gen, e["id"], category) < min_score:
                dropped.append(e["id"])
            else:
                shapes.append(load_shape(gen / "offspring" / f"{e['id']}.json"))
    if not shapes:
        what = "ranked no offspring" if not dropped else (
            f"ranked no offspring whose whole shape scores at least {min_score} for {category}")
        raise FameError(f"the evolution {what}: nothing to augment with", evolution_dir)
    return shapes, dropped


def whole_score(gen_dir, shape_id: str, category: str) -> float:
    """An offspring's whole-shape normalised score for ``category`` (0 if not scored).

    Raises
    ------
    FameError
        If the offspring's scores file is missing or unreadable.
    """
    from ..evolution.offspring import paths
    from ..schemas import read_json

    path = paths(gen_dir, shape_id)["scores"]
    try:
        scores = read_json(path)["categories"]
    except (FameError, KeyError, TypeError) as exc:
        raise FameError(f"cannot read the offspring's category scores ({exc})", path) from exc
    entry = scores.get(category)
    return float(entry["whole"]) if entry else 0.0


def standard_shapes(library_dir) -> list:
    """The standard set: every shape of a category's library folder, in file order."""
    from ..views.render import shape_files
    from ..geometry.shape import load_shape

    return [load_shape(f) for f in shape_files(library_dir)]


def test_shapes(category: str, seed: int, count: int, max_removed: int) -> list:
    """``count`` library shapes of ``category`` drawn with ``seed``, with random parts removed.

    Shape ``i`` loses its parts with seed ``seed * 100000 + i``.
    """
    from ..library import generate
    from .partial import partial_shape

    return [partial_shape(generate(category, seed, i), seed * 100000 + i, max_removed)
            for i in range(count)]


def subset(count: int, fraction: float) -> np.ndarray:
    """Indices of the first ``round(fraction * count)`` shapes of the fixed shuffle."""
    order = np.random.default_rng(SUBSET_SEED).permutation(count)
    return np.sort(order[:round(fraction * count)])


def standard_set(standard: str, library_dir=None, split_dir=None) -> list:
    """The shapes of a standard set: the library folder's (``library``) or the real split's
    standard shapes (``real``).

    Raises
    ------
    FameError
        For an unknown standard set, or one whose folder is not given.
    """
    from .real import split_shapes

    if standard not in STANDARD_SETS:
        raise FameError(f"unknown standard set {standard!r}; expected one of "
                        f"{', '.join(STANDARD_SETS)}", "config", "augment/standard")
    folder = library_dir if standard == "library" else split_dir
    if folder is None:
        raise FameError(f"the {standard} standard set needs its folder")
    return standard_shapes(folder) if standard == "library" else split_shapes(folder, "standard")


def train_run(standard, evolved, tests_dir, fraction: float, seed: int, settings, device=None,
              log=None):
    """One training of the experiment and its accuracy on every test set.

    Parameters
    ----------
    standard, evolved : path
        The standard and the added cloud set (``.npz``) of one category.
    tests_dir : path
        The category's test sets (:func:`write_tests`).

    Returns
    -------
    (dict, dict)
        The model record and the run's result: fraction, seed, set sizes,
        the evolved ids added, ``evaluations`` (name -> the metrics of
        :func:`fame.augment.pointnet.metrics` over its pooled sets, and
        ``sets``: the metrics of each set), ``primary`` (the headline
        evaluation) with its ``accuracy`` and ``iou`` at the top level, and
        the training record.
    """
    from .clouds import read_set
    from .pointnet import matched_labels, train

    std, evo = (read_set(p, need_labels=True) for p in (standard, evolved))
    classes = std["label_names"]
    pick = subset(len(evo["points"]), fraction)
    points = np.concatenate([std["points"], evo["points"][pick]])
    labels = np.concatenate([std["labels"], matched_labels(evo["labels"][pick],
                                                           evo["label_names"], classes,
                                                           evolved)])
    model = train(points, labels, classes, std.get("category", ""), settings, seed, device, log)
    evaluations = evaluate(model, tests_dir, device)
    primary = next(iter(evaluations))
    result = {"category": std.get("category", ""), "standard": str(std.get("standard", "")),
              "fraction": fraction, "seed": seed,
              "standard_shapes": len(std["points"]), "evolved_shapes": int(len(pick)),
              "evolved_ids": [evo["shape_ids"][i] for i in pick], "primary": primary,
              "accuracy": evaluations[primary]["accuracy"], "iou": evaluations[primary]["iou"],
              "test_shapes": evaluations[primary]["shapes"], "evaluations": evaluations,
              "training": model["training"]}
    if log:
        log(f"{fraction_name(fraction)} seed {seed}: {len(points)} training shapes; accuracy "
            + ", ".join(f"{k} {v['accuracy']:.4f}" for k, v in evaluations.items())
            + f"; {model['training']['seconds']} s")
    return model, result


def evaluate(model: dict, tests_dir, device=None) -> dict:
    """A model's metrics on a category's test sets, per evaluation of :data:`EVALUATIONS`
    (in that order, those the folder holds), each over its pooled sets and per set."""
    from .clouds import read_set
    from .pointnet import matched_labels, metrics, predict

    listed = read_tests(tests_dir)["sets"]
    out = {}
    for name, sets in EVALUATIONS.items():
        sets = [s for s in sets if s in listed]
        if not sets:
            continue
        preds, truths, each = [], [], {}
        for s in sets:
            path = Path(tests_dir) / f"{s}.npz"
            data = read_set(path, need_labels=True)
            pred = predict(model, data["points"], device=device)
            truth = matched_labels(data["labels"], data["label_names"], model["classes"], path)
            each[s] = {**metrics(pred, truth, model["classes"]), "shapes": len(pred)}
            preds.append(pred)
            truths.append(truth)
        pooled = metrics(np.concatenate(preds), np.concatenate(truths), model["classes"])
        out[name] = {**pooled, "shapes": sum(v["shapes"] for v in each.values()), "sets": each}
    return out


def read_tests(tests_dir) -> dict:
    """``tests.json`` of a category's test folder.

    Raises
    ------
    FameError
        If it is missing or unreadable.
    """
    path = Path(tests_dir) / "tests.json"
    try:
        return json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise FameError(f"unreadable test sets' summary ({exc})", path) from None


def write_sets(category: str, standard: str, shapes, evolution_dir, out: dict, points: int,
               seed: int = 0, log=None, min_score=None) -> dict:
    """The standard and the evolved cloud sets of one standard set and category.

    Parameters
    ----------
    standard : str
        The standard set's name (recorded in the sets as ``standard``).
    shapes : list of fame.geometry.shape.Shape
        The standard shapes (:func:`standard_set`).
    out : dict
        Paths ``standard`` and ``evolved`` (``.npz``; the ``.h5`` copies go
        beside them).
    min_score : float, optional
        The evolved set's least whole-shape score for ``category`` (see
        :func:`evolved_shapes`); ``None`` takes every ranked offspring.

    Returns
    -------
    dict
        Shapes per set, whether the evolved set is at least as large as the
        standard set, and the ranked offspring left out of the evolved set.
    """
    from .clouds import cloud_set, write_set

    evolved, dropped = evolved_shapes(evolution_dir, category, min_score)
    for name, members in (("standard", shapes), ("evolved", evolved)):
        data = cloud_set(members, category, points, seed + SAMPLING_OFFSETS[name])
        write_set({**data, "standard": np.array(standard)}, out[name])
    summary = {"standard_set": standard, "standard": len(shapes), "evolved": len(evolved),
               "evolved_at_least_standard": len(evolved) >= len(shapes),
               "evolved_min_score": min_score, "evolved_dropped": dropped}
    if log:
        log(f"{category}, {standard} standard set: {len(shapes)} standard and {len(evolved)} "
            f"evolved shapes ({len(dropped)} ranked offspring left out), {points} points each")
        if len(evolved) < len(shapes):
            log(f"warning: the evolved set ({len(evolved)}) is smaller than the standard set "
                f"({len(shapes)}); evolve more generations or crossovers")
    return summary


def write_tests(category: str, out_dir, test_seed: int, test_count: int, max_removed: int,
                points: int, seed: int = 0, split_dir=None, log=None) -> dict:
    """A category's test sets: procedural partial shapes and, with a real split, the real
    validation and test shapes made partial two ways.

    Written under ``out_dir``: ``procedural.npz`` (``test_count`` library
    shapes of ``test_seed`` with units removed), and with ``split_dir``
    ``validation_removed``, ``validation_view``, ``test_removed`` and
    ``test_view`` (``.npz`` + ``.h5``); ``shapes/`` (every partial shape, and
    the whole real shapes a view was taken of); ``tests.json`` (per set its
    shapes, kind and source; the parts each partial shape lost; the share of
    each view's points the camera saw; the evaluations and the ``primary``
    one, the first of :data:`EVALUATIONS` present).

    Returns
    -------
    dict
        ``tests.json``.
    """
    from ..geometry.shape import save_shape
    from .clouds import cloud_set, write_set
    from .partial import partial_shape, view_cloud_set
    from .real import split_shapes

    out_dir = Path(out_dir)
    shapes_dir = out_dir / "shapes"
    procedural = test_shapes(category, test_seed, test_count, max_removed)
    # name -> (kind, source, shapes, the views' camera seed)
    made = {"procedural": ("removed parts", f"library seed {test_seed}", procedural, None)}
    removed = {s.id: s.meta["removed"] for s in procedural}
    seen = {}
    for which in (("validation", "test") if split_dir is not None else ()):
        whole = split_shapes(split_dir, which)
        base = REAL_SEEDS[which]
        partial = [partial_shape(s, base + i, max_removed) for i, s in enumerate(whole)]
        removed.update({s.id: s.meta["removed"] for s in partial})
        made[f"{which}_removed"] = ("removed parts", f"real {which}", partial, None)
        made[f"{which}_view"] = ("single view", f"real {which}", whole, base)
    sets = {}
    for name, (kind, source, shapes, camera_seed) in made.items():
        for s in shapes:
            save_shape(s, shapes_dir / f"{s.id}.json")
        if camera_seed is not None:
            data = view_cloud_set(shapes, category, points, camera_seed)
            seen.update(zip(data["shape_ids"].tolist(), data.pop("seen").tolist()))
        else:
            data = cloud_set(shapes, category, points, seed + SAMPLING_OFFSETS[name])
        write_set(data, out_dir / f"{name}.npz")
        sets[name] = {"shapes": len(shapes), "kind": kind, "source": source}
    evaluations = {k: [s for s in v if s in sets] for k, v in EVALUATIONS.items()
                   if any(s in sets for s in v)}
    summary = {"category": category, "sets": sets, "removed": removed, "seen": seen,
               "evaluations": evaluations, "primary": next(iter(evaluations))}
    from ..atomic import write_json

    write_json(out_dir / "tests.json", summary)
    if log:
        log(f"{category} test sets: " + ", ".join(f"{k} {v['shapes']} ({v['kind']}, "
                                                  f"{v['source']})" for k, v in sets.items()))
    return summary


def write_ceiling_set(category: str, standard: str, shapes, out, copies: int, max_removed: int,
                      points: int, seed: int = 0, views: bool = False, log=None) -> dict:
    """The ceiling's cloud set: ``copies`` partial copies of each standard shape, made as
    the test shapes are.

    The copies lose 1 to ``max_removed`` units as the test shapes do
    (:func:`fame.augment.partial.partial_copies`, removal seeds from
    :data:`CEILING_SEED`); with ``views`` (where the test shapes include
    single views) as many copies again are single views of each shape
    (view seeds from :data:`CEILING_SEED` too, ids ``ID_viewK``). A network
    trained on the standard set plus them has seen the test shapes' own
    distribution, though none of their shapes.

    Returns
    -------
    dict
        The number of partial copies, and the removed parts of each.
    """
    from .clouds import cloud_set, write_set
    from .partial import partial_copies, view_cloud_set

    if copies < 1:
        raise FameError(f"the ceiling needs at least one partial copy per shape, not {copies}")
    partial = partial_copies(shapes, copies, CEILING_SEED, max_removed)
    data = cloud_set(partial, category, points, seed + SAMPLING_OFFSETS["ceiling"])
    if views:
        view_sets = [view_cloud_set(shapes, category, points, CEILING_SEED + k * 100000,
                                    suffix=f"_view{k}") for k in range(copies)]
        data = {**data, **{key: np.concatenate([data[key], *(v[key] for v in view_sets)])
                           for key in ("points", "labels", "shape_ids")}}
    write_set({**data, "standard": np.array(standard)}, out)
    if log:
        log(f"{category}, {standard} standard set: ceiling set of {len(data['points'])} partial "
            f"copies of {len(shapes)} standard shapes, {points} points each")
    return {"shapes": len(data["points"]), "copies": copies, "views": views,
            "removed": {s.id: s.meta["removed"] for s in partial}}
