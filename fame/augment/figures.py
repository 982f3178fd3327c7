"""Pictures of the augmentation experiment: cloud sets drawn by class, and segmentations.

Points are drawn over a ghost of their shape. A single view's cloud
(``ID_view`` or ``ID_viewK``) is drawn over its whole shape, so what the
camera did not see shows as ghost.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from ..errors import FameError

#: Colour of each segmentation class in the figures (the Okabe-Ito palette; a seat in the
#: sitting label's colour, a back in leaning's, a leg in support's, a top in placement's).
CLASS_COLOURS = {"back": (0.337, 0.706, 0.914), "seat": (0.902, 0.624, 0.0),
                 "leg": (0.435, 0.498, 0.580), "arm": (0.835, 0.369, 0.0),
                 "top": (0.0, 0.620, 0.451)}
#: Colour of points without class.
NO_CLASS_COLOUR = (0.8, 0.8, 0.8)
#: The suffix of a single view's cloud id.
VIEW_SUFFIX = re.compile(r"_view\d*$")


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
    from ..views.render import render_sheet

    overlays = [(p, class_rgb(lab, classes)) for p, lab in zip(points, labels)]
    render_sheet(shapes, png, columns=columns, tile=tile, title=title, captions=captions,
                 overlays=overlays, legend=class_legend(classes))


def pooled(sets) -> dict:
    """The cloud sets at ``sets`` (paths) read and joined into one: points, labels, ids, and
    each set's number of shapes (``sizes``)."""
    from .clouds import read_set

    data = [read_set(p, need_labels=True) for p in sets]
    names = data[0]["label_names"]
    for d, p in zip(data, sets):
        if d["label_names"] != names:
            raise FameError(f"classes {d['label_names']} differ from {names}", p, "label_names")
    return {"points": np.concatenate([d["points"] for d in data]),
            "labels": np.concatenate([d["labels"] for d in data]),
            "shape_ids": [i for d in data for i in d["shape_ids"]], "label_names": names,
            "category": data[0].get("category", ""),
            "sizes": [len(d["shape_ids"]) for d in data]}


def ghost_files(shapes_dir, ids) -> list:
    """The shape file of each cloud id under ``shapes_dir`` (a view's whole shape).

    Raises
    ------
    FameError
        Naming the first ids without a file.
    """
    files = {p.stem: p for p in Path(shapes_dir).rglob("*.json") if "." not in p.stem}
    out = [files.get(i) or files.get(VIEW_SUFFIX.sub("", i)) for i in ids]
    missing = [i for i, f in zip(ids, out) if f is None]
    if missing:
        raise FameError(f"no shape files for {', '.join(missing[:5])}", shapes_dir)
    return out


def segmentation_sheet(shapes_dir, sets, models: dict, png, count: int = 6) -> dict:
    """The thesis's figure 6.11: partial test shapes segmented by each model, beside the truth.

    Parameters
    ----------
    shapes_dir : path
        The test shapes (``ID.json`` + ``ID.ply``).
    sets : list of path
        Their cloud sets, pooled.
    models : dict
        Column title -> model file, e.g. ``{"standard": ..., "augmented": ...}``.

    Returns
    -------
    dict
        The ids shown and each model's accuracy on each.
    """
    from ..geometry.shape import load_shape
    from .pointnet import load_model, matched_labels, predict

    data = pooled(sets)
    loaded = {name: load_model(path) for name, path in models.items()}
    classes = next(iter(loaded.values()))["classes"]
    truth = matched_labels(data["labels"], data["label_names"], classes, sets[0])
    preds = {name: predict(m, data["points"]) for name, m in loaded.items()}
    # the shapes where the models differ most, so the figure shows what changed
    acc = {name: ((p == truth) | (truth < 0)).mean(axis=1) for name, p in preds.items()}
    spread = np.ptp(np.stack(list(acc.values())), axis=0)
    shown = sorted(np.argsort(-spread, kind="stable")[:count].tolist())
    files = ghost_files(shapes_dir, [data["shape_ids"][i] for i in shown])
    shapes, points, labels, captions = [], [], [], []
    for i, f in zip(shown, files):
        shape = load_shape(f)
        for name, lab in [("truth", truth[i]), *((n, p[i]) for n, p in preds.items())]:
            shapes.append(shape)
            points.append(data["points"][i])
            labels.append(lab)
            captions.append(name if name == "truth" else f"{name}: {100 * acc[name][i]:.0f}%")
    cloud_sheet(shapes, points, labels, classes, png, columns=1 + len(preds), captions=captions,
                title="Partial test shapes: ground truth and each model's segmentation")
    return {"shown": [data["shape_ids"][i] for i in shown],
            "accuracy": {n: [round(float(a[i]), 4) for i in shown] for n, a in acc.items()}}


def sets_gallery(sets, shapes_dir, png, shown: int, what: str) -> int:
    """A contact sheet of cloud sets' shapes, points coloured by class over the shapes found
    by id under ``shapes_dir``: the first ``shown`` shapes, shared evenly between the sets."""
    from ..geometry.shape import load_shape

    data = pooled(sets)
    sizes = data["sizes"]
    per = max(shown // len(sets), 1)
    starts = np.cumsum([0, *sizes[:-1]])
    pick = [int(a) + k for a, n in zip(starts, sizes) for k in range(min(per, n))]
    ids = [data["shape_ids"][i] for i in pick]
    shapes = [load_shape(f) for f in ghost_files(shapes_dir, ids)]
    first = f", {len(ids)} shown" if len(ids) < len(data["shape_ids"]) else ""
    # a view's caption names the view; its ghost's own id shows beneath
    captions = ids if any(i != s.id for i, s in zip(ids, shapes)) else None
    title = (f"{data['category']}: {len(data['shape_ids'])} {what}{first}, points coloured by "
             "segmentation class")
    cloud_sheet(shapes, data["points"][pick], data["labels"][pick], data["label_names"], png,
                captions=captions, title=title)
    return len(ids)
