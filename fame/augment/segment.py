"""The ``fame pointnet train`` and ``fame segment`` commands on files."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from ..errors import FameError


def train_files(train_paths, out, settings, seed: int = 0, device=None, threads=None,
                log=None) -> dict:
    """Train PointNet on cloud sets and write the model; returns a summary.

    The classes are the first set's; the other sets' labels are matched to them
    by name.
    """
    from .clouds import read_set
    from .pointnet import matched_labels, save_model, set_threads, train

    sets = [read_set(p, need_labels=True) for p in train_paths]
    classes = sets[0]["label_names"]
    sizes = {s["points"].shape[1] for s in sets}
    if len(sizes) > 1:
        raise FameError(f"the training sets have different points per shape ({sorted(sizes)})",
                        train_paths[0], "points")
    labels = np.concatenate([matched_labels(s["labels"], s["label_names"], classes, p)
                             for s, p in zip(sets, train_paths)])
    set_threads(threads)
    model = train(np.concatenate([s["points"] for s in sets]), labels, classes,
                  sets[0].get("category", ""), settings, seed, device, log)
    save_model(model, out)
    return {"model": str(out), "classes": classes, **model["training"]}


def segment_file(model_path, input_path, output=None, device=None) -> dict:
    """Segment a cloud set; write the predictions beside it; score them if it has labels.

    The predictions go to ``output`` (default ``X.segmented.npz`` beside
    ``X.npz``): ``predictions`` ``(B, N) int16`` (indices into
    ``label_names``, the model's classes) and ``shape_ids``.

    Returns
    -------
    dict
        ``shapes``, ``points``, ``classes``, ``output``, ``seconds`` and, when
        the set has labels, ``accuracy``, ``shape_accuracy`` and ``iou`` (per class).
    """
    from .clouds import read_set, write_npz
    from .pointnet import check_classes, load_model, matched_labels, metrics, predict

    model = load_model(model_path)
    data = read_set(input_path)
    classes = model["classes"]
    check_classes(data["label_names"], classes, input_path)
    truth = (matched_labels(data["labels"], data["label_names"], classes, input_path)
             if "labels" in data else None)
    start = time.perf_counter()
    predicted = predict(model, data["points"], device=device)
    seconds = time.perf_counter() - start
    output = Path(output) if output else Path(input_path).with_suffix(".segmented.npz")
    write_npz(output, {"predictions": predicted.astype(np.int16), "label_names": np.array(classes),
                       "shape_ids": np.array(data["shape_ids"])})
    result = {"shapes": int(predicted.shape[0]), "points": int(predicted.shape[1]),
              "classes": classes, "output": str(output), "seconds": round(seconds, 3)}
    if truth is not None:
        result.update(metrics(predicted, truth, classes))
    return result
