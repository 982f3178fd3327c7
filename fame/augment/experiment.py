"""The data-augmentation experiment of the thesis's section 6.2.

Per category (chairs, tables):

* the **standard set**: the procedural library's shapes of the category
  (``results/library/CATEGORY``, library seed 0);
* the **evolved set**: every ranked offspring (after the diversity selection)
  of all generations of a population evolved under the category's
  functionality constraints, labels carried from the parents' parts (or only
  those whose whole shape scores at least ``augment.evolved_min_score`` for
  the category, :func:`evolved_shapes`);
* the **test set**: library shapes of another seed with random parts removed
  (:mod:`fame.augment.partial`);
* PointNet trained on the standard set alone and with 25, 50, 75 and 100% of
  the evolved set added (nested subsets of one fixed shuffle), once per seed,
  and its label accuracy on the partial test shapes;
* optionally (``augment.ceiling_copies``), the **ceiling**: PointNet trained on
  the standard set plus partial copies of its own shapes, removed as the test
  shapes' are (:func:`write_ceiling_set`). It is trained on the test set's own
  distribution, so it bounds what any added set of shapes could gain.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..errors import FameError

#: Shares of the evolved set added to the standard set (the thesis's figure 6.10).
FRACTIONS = (0.0, 0.25, 0.5, 0.75, 1.0)
#: Seed of the one shuffle of the evolved set from which the nested subsets are taken.
SUBSET_SEED = 0
#: Offset of each cloud set's sampling seed, so that no two sets share a point pattern.
SAMPLING_OFFSETS = {"standard": 0, "evolved": 100000, "test": 200000, "ceiling": 300000}
#: Removal seeds of the ceiling set's partial copies (far from ``test_seed * 100000 + i``).
CEILING_SEED = 10 ** 9
#: Colour of each segmentation class in the figures (the Okabe-Ito palette; a seat in the
#: sitting label's colour, a back in leaning's, a leg in support's, a top in placement's).
CLASS_COLOURS = {"back": (0.337, 0.706, 0.914), "seat": (0.902, 0.624, 0.0),
                 "leg": (0.435, 0.498, 0.580), "arm": (0.835, 0.369, 0.0),
                 "top": (0.0, 0.620, 0.451)}
#: Colour of points without class.
NO_CLASS_COLOUR = (0.8, 0.8, 0.8)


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
    kept : list of fame.shape.Shape
    dropped : list of str
        The ids of the ranked offspring left out, in rank order.

    Raises
    ------
    FameError
        If no offspring is ranked, or none is kept.
    """
    from ..shape import load_shape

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
    from ..render import shape_files
    from ..shape import load_shape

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


def train_run(standard, evolved, test, fraction: float, seed: int, settings, device=None,
              log=None):
    """One training of the experiment and its accuracy on the test set.

    Parameters
    ----------
    standard, evolved, test : path
        The three cloud sets (``.npz``) of one category.

    Returns
    -------
    (dict, dict)
        The model record and the run's result (fraction, seed, set sizes, the
        test metrics of :func:`fame.augment.pointnet.metrics`, seconds).
    """
    from .clouds import read_set
    from .pointnet import matched_labels, metrics, predict, train

    std, evo, tst = (read_set(p, need_labels=True) for p in (standard, evolved, test))
    classes = std["label_names"]
    pick = subset(len(evo["points"]), fraction)
    points = np.concatenate([std["points"], evo["points"][pick]])
    labels = np.concatenate([std["labels"], matched_labels(evo["labels"][pick],
                                                           evo["label_names"], classes,
                                                           evolved)])
    model = train(points, labels, classes, std.get("category", ""), settings, seed, device, log)
    predicted = predict(model, tst["points"], device=device)
    truth = matched_labels(tst["labels"], tst["label_names"], classes, test)
    result = {"category": std.get("category", ""), "fraction": fraction, "seed": seed,
              "standard_shapes": len(std["points"]), "evolved_shapes": int(len(pick)),
              "evolved_ids": [evo["shape_ids"][i] for i in pick],
              "test_shapes": len(tst["points"]), **metrics(predicted, truth, classes),
              "training": model["training"]}
    if log:
        log(f"{fraction_name(fraction)} seed {seed}: {len(points)} training shapes, test "
            f"accuracy {result['accuracy']:.4f}, {model['training']['seconds']} s")
    return model, result


def summarise(runs, ceiling_runs=()) -> dict:
    """``summary.json``: per category, the fractions and the mean and spread of accuracy.

    Parameters
    ----------
    runs : list of dict
        The results of :func:`train_run`.
    ceiling_runs : list of dict, optional
        The results of the ceiling's trainings (the standard set plus its
        partial copies); a category with some gets ``ceiling``: its
        ``accuracy`` per seed, ``accuracy_mean``, ``accuracy_std`` and
        ``shapes`` (the partial copies added).
    """
    out = {}
    for cat, rows in sorted(_by_category(runs).items()):
        fractions = sorted({r["fraction"] for r in rows})
        seeds = sorted({r["seed"] for r in rows})
        acc = [[r["accuracy"] for r in rows if r["fraction"] == f] for f in fractions]
        mean = [round(float(np.mean(a)), 4) for a in acc]
        out[cat] = {"fractions": fractions, "seeds": seeds,
                    "accuracy_mean": mean,
                    "accuracy_std": [round(float(np.std(a)), 4) for a in acc],
                    "accuracy": acc,
                    "gain": round(mean[-1] - mean[0], 4),
                    "evolved_shapes": [max(r["evolved_shapes"] for r in rows
                                           if r["fraction"] == f) for f in fractions],
                    "standard_shapes": rows[0]["standard_shapes"],
                    "test_shapes": rows[0]["test_shapes"],
                    "iou_mean": {f: _mean_iou([r for r in rows if r["fraction"] == f])
                                 for f in (fractions[0], fractions[-1])}}
    for cat, rows in sorted(_by_category(ceiling_runs).items()):
        if cat in out:
            acc = [r["accuracy"] for r in sorted(rows, key=lambda r: r["seed"])]
            out[cat]["ceiling"] = {"accuracy": acc, "accuracy_mean": round(float(np.mean(acc)), 4),
                                   "accuracy_std": round(float(np.std(acc)), 4),
                                   "shapes": rows[0]["evolved_shapes"]}
    return {"format": "fame-augment-summary/1", "categories": out}


def _by_category(runs) -> dict:
    cats = {}
    for r in runs:
        cats.setdefault(r["category"], []).append(r)
    return cats


def _mean_iou(rows) -> dict:
    names = rows[0]["iou"]
    return {n: round(float(np.mean([r["iou"][n] for r in rows if r["iou"][n] is not None])), 4)
            if any(r["iou"][n] is not None for r in rows) else None for n in names}


def plot_accuracy(summary: dict, png) -> None:
    """Label accuracy on the partial test shapes against the share of evolved shapes added
    (the thesis's figure 6.10), mean and standard deviation over the seeds."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..atomic import atomic_path

    cats = summary["categories"]
    fig, axes = plt.subplots(1, len(cats), figsize=(4.6 * len(cats), 3.8), squeeze=False)
    for ax, (cat, s) in zip(axes[0], cats.items()):
        x = [100 * f for f in s["fractions"]]
        mean, std = np.array(s["accuracy_mean"]), np.array(s["accuracy_std"])
        ax.errorbar(x, 100 * mean, yerr=100 * std, marker="o", capsize=4, color="tab:blue")
        for f, accs in zip(x, s["accuracy"]):
            ax.scatter([f] * len(accs), 100 * np.array(accs), s=10, color="tab:gray", zorder=3)
        if "ceiling" in s:
            c = s["ceiling"]
            ax.axhline(100 * c["accuracy_mean"], ls="--", color="tab:green",
                       label=f"ceiling: standard + {c['shapes']} partial copies "
                             f"({100 * c['accuracy_mean']:.1f})")
            ax.legend(fontsize=8, loc="lower right")
        ax.set_xticks(x, [f"{v:.0f}%\n({n})" for v, n in zip(x, s["evolved_shapes"])])
        ax.set_xlabel("evolved shapes added (count)")
        ax.set_ylabel("label accuracy on partial test shapes (%)")
        ax.set_title(f"{cat}: {s['standard_shapes']} standard shapes, {len(s['seeds'])} seeds; "
                     f"gain {100 * s['gain']:+.1f}", fontsize=9)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    with atomic_path(png) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)


def class_rgb(labels, classes) -> np.ndarray:
    """``(n, 3)`` colours of class indices into ``classes`` (grey for no class)."""
    table = np.array([*(CLASS_COLOURS[c] for c in classes), NO_CLASS_COLOUR])
    return table[np.asarray(labels)]  # index -1 takes the last row


def class_legend(classes) -> list:
    """Legend entries ``(name, rgb)`` of the classes and of points without class."""
    return [*((c, CLASS_COLOURS[c]) for c in classes), ("no class", NO_CLASS_COLOUR)]


def cloud_sheet(shapes, points, labels, classes, png, title: str, captions=None,
                tile: int = 220, columns: int | None = None) -> None:
    """A contact sheet of shapes with their points coloured by class over a ghost of each."""
    from ..render import render_sheet

    overlays = [(p, class_rgb(lab, classes)) for p, lab in zip(points, labels)]
    render_sheet(shapes, png, columns=columns, tile=tile, title=title, captions=captions,
                 overlays=overlays, legend=class_legend(classes))


def segmentation_sheet(test_dir, test_set, models: dict, png, count: int = 6) -> dict:
    """The thesis's figure 6.11: partial test shapes segmented by each model, beside the truth.

    Parameters
    ----------
    test_dir : path
        The partial test shapes (``ID.json`` + ``ID.ply``).
    test_set : path
        Their cloud set.
    models : dict
        Column title -> model file, e.g. ``{"standard": ..., "augmented": ...}``.

    Returns
    -------
    dict
        The ids shown and each model's accuracy on each.
    """
    from ..shape import load_shape
    from .clouds import read_set
    from .pointnet import load_model, matched_labels, predict

    data = read_set(test_set, need_labels=True)
    loaded = {name: load_model(path) for name, path in models.items()}
    classes = next(iter(loaded.values()))["classes"]
    truth = matched_labels(data["labels"], data["label_names"], classes, test_set)
    preds = {name: predict(m, data["points"]) for name, m in loaded.items()}
    # the shapes where the models differ most, so the figure shows what changed
    acc = {name: ((p == truth) | (truth < 0)).mean(axis=1) for name, p in preds.items()}
    spread = np.ptp(np.stack(list(acc.values())), axis=0)
    shown = sorted(np.argsort(-spread, kind="stable")[:count].tolist())
    shapes, points, labels, captions = [], [], [], []
    for i in shown:
        shape = load_shape(Path(test_dir) / f"{data['shape_ids'][i]}.json")
        for name, lab in [("truth", truth[i]), *((n, p[i]) for n, p in preds.items())]:
            shapes.append(shape)
            points.append(data["points"][i])
            labels.append(lab)
            captions.append(name if name == "truth" else f"{name}: {100 * acc[name][i]:.0f}%")
    cols = 1 + len(preds)
    cloud_sheet(shapes, points, labels, classes, png, columns=cols, captions=captions,
                title="Partial test shapes: ground truth and each model's segmentation")
    return {"shown": [data["shape_ids"][i] for i in shown],
            "accuracy": {n: [round(float(a[i]), 4) for i in shown] for n, a in acc.items()}}


def write_sets(category: str, library_dir, evolution_dir, out: dict, test_seed: int,
               test_count: int, max_removed: int, points: int, seed: int = 0, log=None,
               min_score=None) -> dict:
    """The three cloud sets of a category, and the partial test shapes as files.

    Parameters
    ----------
    out : dict
        Paths ``standard``, ``evolved``, ``test`` (``.npz``; the ``.h5``
        copies go beside them) and ``test_shapes`` (a folder).
    min_score : float, optional
        The evolved set's least whole-shape score for ``category`` (see
        :func:`evolved_shapes`); ``None`` takes every ranked offspring.

    Returns
    -------
    dict
        Shapes per set, the ranked offspring left out of the evolved set, and
        the removed parts of each test shape.
    """
    from ..shape import save_shape
    from .clouds import cloud_set, write_set

    standard = standard_shapes(library_dir)
    evolved, dropped = evolved_shapes(evolution_dir, category, min_score)
    tests = test_shapes(category, test_seed, test_count, max_removed)
    for shape in tests:
        save_shape(shape, Path(out["test_shapes"]) / f"{shape.id}.json")
    for name, shapes in (("standard", standard), ("evolved", evolved), ("test", tests)):
        write_set(cloud_set(shapes, category, points, seed + SAMPLING_OFFSETS[name]), out[name])
    summary = {"standard": len(standard), "evolved": len(evolved), "test": len(tests),
               "evolved_min_score": min_score, "evolved_dropped": dropped,
               "removed": {s.id: s.meta["removed"] for s in tests}}
    if log:
        log(f"{category}: {len(standard)} standard, {len(evolved)} evolved ({len(dropped)} ranked "
            f"offspring left out) and {len(tests)} partial test shapes, {points} points each")
    return summary


def write_ceiling_set(category: str, library_dir, out, copies: int, max_removed: int,
                      points: int, seed: int = 0, log=None) -> dict:
    """The ceiling's cloud set: ``copies`` partial copies of each standard shape.

    The copies lose 1 to ``max_removed`` units as the test shapes do
    (:func:`fame.augment.partial.partial_copies`, removal seeds from
    :data:`CEILING_SEED`), so a network trained on the standard set plus them
    has seen the test set's own distribution, though none of its shapes.

    Returns
    -------
    dict
        The number of partial copies and the removed parts of each.
    """
    from .clouds import cloud_set, write_set
    from .partial import partial_copies

    if copies < 1:
        raise FameError(f"the ceiling needs at least one partial copy per shape, not {copies}")
    standard = standard_shapes(library_dir)
    shapes = partial_copies(standard, copies, CEILING_SEED, max_removed)
    write_set(cloud_set(shapes, category, points, seed + SAMPLING_OFFSETS["ceiling"]), out)
    if log:
        log(f"{category}: ceiling set of {len(shapes)} partial copies of {len(standard)} "
            f"standard shapes, {points} points each")
    return {"shapes": len(shapes), "copies": copies,
            "removed": {s.id: s.meta["removed"] for s in shapes}}


def sets_gallery(cloud_path, shapes_dir, png, shown: int, what: str) -> int:
    """A contact sheet of a cloud set's first ``shown`` shapes, points coloured by class.

    The shapes' meshes (drawn as ghosts) are looked up by id under ``shapes_dir``.
    """
    from ..shape import load_shape
    from .clouds import read_set

    data = read_set(cloud_path, need_labels=True)
    files = {p.stem: p for p in Path(shapes_dir).rglob("*.json") if "." not in p.stem}
    ids = data["shape_ids"][:shown]
    missing = [i for i in ids if i not in files]
    if missing:
        raise FameError(f"no shape files for {', '.join(missing[:5])}", shapes_dir)
    shapes = [load_shape(files[i]) for i in ids]
    first = f", the first {len(ids)}" if len(ids) < len(data["shape_ids"]) else ""
    cloud_sheet(shapes, data["points"][:shown], data["labels"][:shown], data["label_names"], png,
                title=f"{data.get('category', '')}: {len(data['shape_ids'])} {what}{first}, "
                      "points coloured by segmentation class")
    return len(ids)
