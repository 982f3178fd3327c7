"""The augmentation experiment's summary (``summary.json``) and its figure (the thesis's 6.10).

Per standard set and category: the fractions, the seeds, the set sizes, and
per evaluation (real test, real validation, procedural; see
:data:`fame.augment.experiment.EVALUATIONS`) the mean and spread of label
accuracy over the seeds at each fraction, the gain of the last fraction over
the first, the mean IoU over the test shapes' own classes, and per set (how
the shapes were made partial) the mean accuracy; and the ceiling's accuracy
when it was trained.
"""

from __future__ import annotations

import numpy as np

#: Format tag of ``summary.json``.
FORMAT = "fame-augment-summary/2"
#: Line colour of each standard set in the figure.
STANDARD_COLOURS = {"library": "tab:blue", "real": "tab:orange"}


def summarise(runs, ceiling_runs=()) -> dict:
    """``summary.json`` from the results of :func:`fame.augment.experiment.train_run`.

    Parameters
    ----------
    runs : list of dict
        The trainings with shares of the evolved set.
    ceiling_runs : list of dict, optional
        The ceiling's trainings; an experiment with some gets ``ceiling``:
        ``shapes`` (the partial copies added) and per evaluation the
        ``accuracy`` per seed, its mean and spread.

    Returns
    -------
    dict
        ``{"format", "standard_sets": {STANDARD: {CATEGORY: {...}}}}``.
    """
    out = {}
    for (std, cat), rows in sorted(_grouped(runs).items()):
        fractions = sorted({r["fraction"] for r in rows})
        by_f = [[r for r in rows if r["fraction"] == f] for f in fractions]
        evals = {name: _evaluation([[r["evaluations"][name] for r in fr] for fr in by_f])
                 for name in _ordered(rows[0]["evaluations"])}
        primary = rows[0]["primary"]
        out.setdefault(std, {})[cat] = {
            "fractions": fractions, "seeds": sorted({r["seed"] for r in rows}),
            "standard_shapes": rows[0]["standard_shapes"],
            "evolved_shapes": [max(r["evolved_shapes"] for r in fr) for fr in by_f],
            "primary": primary, "gain": evals[primary]["gain"],
            "accuracy_mean": evals[primary]["accuracy_mean"],
            "accuracy_std": evals[primary]["accuracy_std"], "evaluations": evals}
    for (std, cat), rows in sorted(_grouped(ceiling_runs).items()):
        if cat in out.get(std, {}):
            rows = sorted(rows, key=lambda r: r["seed"])
            out[std][cat]["ceiling"] = {
                "shapes": rows[0]["evolved_shapes"],
                "evaluations": {name: _spread([r["evaluations"][name]["accuracy"] for r in rows])
                                for name in _ordered(rows[0]["evaluations"])}}
    return {"format": FORMAT, "standard_sets": out}


def _ordered(names) -> list:
    """Evaluation names in the order of :data:`fame.augment.experiment.EVALUATIONS`."""
    from .experiment import EVALUATIONS

    return sorted(names, key=lambda n: (list(EVALUATIONS).index(n) if n in EVALUATIONS
                                        else len(EVALUATIONS), n))


def _grouped(runs) -> dict:
    groups = {}
    for r in runs:
        groups.setdefault((r.get("standard") or "library", r["category"]), []).append(r)
    return groups


def _spread(values) -> dict:
    return {"accuracy": [float(v) for v in values],
            "accuracy_mean": round(float(np.mean(values)), 4),
            "accuracy_std": round(float(np.std(values)), 4)}


def _evaluation(per_fraction) -> dict:
    """One evaluation over the fractions: ``per_fraction[i]`` lists its metrics, one a seed."""
    acc = [[m["accuracy"] for m in ms] for ms in per_fraction]
    mean = [round(float(np.mean(a)), 4) for a in acc]
    first, last = per_fraction[0], per_fraction[-1]
    return {"shapes": first[0]["shapes"], "accuracy": acc, "accuracy_mean": mean,
            "accuracy_std": [round(float(np.std(a)), 4) for a in acc],
            "gain": round(mean[-1] - mean[0], 4),
            "miou_mean": [_mean([m.get("miou") for m in ms]) for ms in (first, last)],
            "iou_mean": [{n: _mean([m["iou"][n] for m in ms]) for n in ms[0]["iou"]}
                         for ms in (first, last)],
            "sets": {s: [_mean([m["sets"][s]["accuracy"] for m in ms]) for ms in per_fraction]
                     for s in first[0].get("sets", {})}}


def _mean(values):
    values = [v for v in values if v is not None]
    return round(float(np.mean(values)), 4) if values else None


#: Panel titles of the evaluations.
TITLES = {"test": "real partial test shapes", "validation": "real partial validation shapes",
          "procedural": "procedural partial test shapes"}


def plot_accuracy(summary: dict, png) -> None:
    """Label accuracy against the share of evolved shapes added (the thesis's figure 6.10):
    a panel per category and evaluation, a line per standard set (mean and standard deviation
    over the seeds, each seed a dot), its ceiling dashed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..atomic import atomic_path

    panels = {}
    for std, cats in summary["standard_sets"].items():
        for cat, s in cats.items():
            for name in s["evaluations"]:
                panels.setdefault((cat, name), []).append((std, s))
    fig, axes = plt.subplots(1, len(panels), figsize=(4.8 * len(panels), 4.0), squeeze=False)
    for ax, ((cat, name), lines) in zip(axes[0], panels.items()):
        for std, s in lines:
            e, colour = s["evaluations"][name], STANDARD_COLOURS.get(std, "tab:gray")
            x = [100 * f for f in s["fractions"]]
            ax.errorbar(x, 100 * np.array(e["accuracy_mean"]), yerr=100 * np.array(
                e["accuracy_std"]), marker="o", capsize=4, color=colour,
                label=f"{std}: {s['standard_shapes']} standard, +{s['evolved_shapes'][-1]} "
                      f"evolved; gain {100 * e['gain']:+.1f}")
            for f, accs in zip(x, e["accuracy"]):
                ax.scatter([f] * len(accs), 100 * np.array(accs), s=9, color=colour, zorder=3)
            ceiling = s.get("ceiling", {}).get("evaluations", {}).get(name)
            if ceiling:
                ax.axhline(100 * ceiling["accuracy_mean"], ls="--", color=colour, lw=1,
                           label=f"{std} ceiling: + {s['ceiling']['shapes']} partial copies "
                                 f"({100 * ceiling['accuracy_mean']:.1f})")
        ax.set_xticks([100 * f for f in lines[0][1]["fractions"]])
        ax.set_xlabel("share of the evolved set added (%)")
        ax.set_ylabel("label accuracy (%)")
        ax.set_title(f"{cat}: {TITLES.get(name, name)} "
                     f"({lines[0][1]['evaluations'][name]['shapes']})", fontsize=9)
        ax.legend(fontsize=7, loc="lower right")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    with atomic_path(png) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)
