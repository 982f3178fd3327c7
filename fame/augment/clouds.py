"""Labelled point clouds of shapes: export to ``.npz`` (and HDF5) and validated reading.

A cloud set is one ``.npz`` file with

* ``points`` ``(B, N, 3) float32``: area-uniform surface points, in the
  project's convention (+Z up, front −Y, metres);
* ``labels`` ``(B, N) int16``: each point's segmentation class, an index into
  ``label_names``, or :data:`fame.augment.classes.NO_CLASS` (−1) for a point
  whose part has no class (optional when a set is only to be segmented);
* ``label_names`` ``(C,) str``: the classes;
* ``shape_ids`` ``(B,) str``: the shapes' ids;
* ``category`` ``() str``: the category whose classes the labels are.

Beside it, ``X.h5`` holds the same points in the layout of the ShapeNet part
benchmark's HDF5 files: ``data`` ``(B, N, 3) float32``, ``label`` ``(B, 1)
uint8`` (the category's index in the file attribute ``category_names``) and
``pid`` ``(B, N) uint8`` (the class index; 255 for no class), with the
attributes ``label_names`` and ``shape_ids``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..atomic import atomic_path
from ..errors import FameError
from .classes import NO_CLASS, class_names, part_classes

#: Points per shape of an exported set (the thesis samples 2048).
POINTS = 2048
#: ``pid`` of a point without class in the HDF5 copy (uint8 has no −1).
H5_NO_CLASS = 255
#: The keys every cloud set has (``labels`` is optional).
REQUIRED = ("points", "label_names", "shape_ids")


def shape_cloud(shape, category: str, count: int = POINTS, seed: int = 0):
    """Sample one shape: ``(count, 3) float32`` points and ``(count,) int16`` classes.

    Every part gets at least one point when the shape has fewer parts than
    ``count`` (at most 16), the rest go by area, so a set has exactly ``count``
    points per shape.
    """
    from ..geometry.sampling import sample_points

    minimum = max(1, min(16, count // max(len(shape.parts), 1)))
    if minimum * len(shape.parts) > count:
        raise FameError(f"shape {shape.id} has {len(shape.parts)} parts, more than the "
                        f"{count} points a shape gets")
    cloud = sample_points(shape, count=count, min_per_part=minimum, seed=seed)
    classes = part_classes(category, shape)
    labels = np.array([classes[int(p)] for p in cloud.part], dtype=np.int16)
    return cloud.points.astype(np.float32), labels


def cloud_set(shapes, category: str, count: int = POINTS, seed: int = 0) -> dict:
    """The cloud set of ``shapes`` (a list of :class:`fame.geometry.shape.Shape`).

    Shape ``i`` is sampled with seed ``seed + i``.
    """
    if not shapes:
        raise FameError("no shapes to export")
    pts, labels = zip(*(shape_cloud(s, category, count, seed + i) for i, s in enumerate(shapes)))
    return {"points": np.stack(pts), "labels": np.stack(labels),
            "label_names": np.array(class_names(category)),
            "shape_ids": np.array([s.id for s in shapes]), "category": np.array(category)}


def write_set(data: dict, path, h5: bool = True) -> list:
    """Write a cloud set to ``path`` (``.npz``) and, with ``h5``, its HDF5 copy; atomic.

    Returns
    -------
    list of pathlib.Path
        The files written.
    """
    path = Path(path)
    if path.suffix != ".npz":
        raise FameError("a cloud set is written as .npz", path)
    write_npz(path, data)
    written = [path]
    if h5:
        written.append(write_h5(data, path.with_suffix(".h5")))
    return written


def write_npz(path, arrays: dict) -> None:
    """Write ``arrays`` to a compressed ``.npz``, atomically."""
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as fh:
            np.savez_compressed(fh, **arrays)


def write_h5(data: dict, path) -> Path:
    """The HDF5 copy of a cloud set, in the ShapeNet part benchmark's layout."""
    try:
        import h5py
    except ImportError:
        raise FameError("the HDF5 copy needs h5py, which is not installed: pip install -e "
                        "'.[augment]' (or pass --no-h5)", path) from None

    from ..vocab import CATEGORIES

    labels = data.get("labels")
    pid = (np.full(data["points"].shape[:2], H5_NO_CLASS, np.uint8) if labels is None
           else np.where(labels < 0, H5_NO_CLASS, labels).astype(np.uint8))
    category = str(data.get("category", ""))
    with atomic_path(path) as tmp:
        with h5py.File(tmp, "w") as f:
            f.create_dataset("data", data=data["points"].astype(np.float32))
            f.create_dataset("pid", data=pid)
            index = CATEGORIES.index(category) if category in CATEGORIES else 255
            f.create_dataset("label", data=np.full((len(pid), 1), index, np.uint8))
            f.attrs["category_names"] = list(CATEGORIES)
            f.attrs["label_names"] = [str(n) for n in data["label_names"]]
            f.attrs["shape_ids"] = [str(n) for n in data["shape_ids"]]
            f.attrs["no_class_pid"] = H5_NO_CLASS
    return Path(path)


def read_set(path, need_labels: bool = False) -> dict:
    """Read and check a cloud set.

    Raises
    ------
    FameError
        Naming the file and the key, if the file is not a readable ``.npz``, a
        key is missing, an array has the wrong shape or type, a point is not
        finite, or a label lies outside ``label_names``.
    """
    path = Path(path)
    try:
        with np.load(path, allow_pickle=False) as npz:
            data = {k: npz[k] for k in npz.files}
    except FileNotFoundError:
        raise FameError("no such file", path) from None
    except (OSError, ValueError) as exc:
        raise FameError(f"not a readable .npz cloud set ({exc})", path) from None
    wanted = REQUIRED + (("labels",) if need_labels else ())
    missing = [k for k in wanted if k not in data]
    if missing:
        raise FameError(f"missing key(s) {', '.join(missing)}; a cloud set has points (B, N, 3), "
                        "labels (B, N), label_names (C,) and shape_ids (B,)", path)
    pts = data["points"]
    if pts.ndim != 3 or pts.shape[2] != 3 or not len(pts) or not pts.shape[1]:
        raise FameError(f"points has shape {pts.shape}; expected (B, N, 3) with B, N > 0",
                        path, "points")
    if not np.issubdtype(pts.dtype, np.floating):
        raise FameError(f"points are {pts.dtype}; expected floats", path, "points")
    bad = ~np.isfinite(pts).all(axis=(1, 2))
    if bad.any():
        raise FameError(f"{int(bad.sum())} shape(s) have NaN or infinite points, the first "
                        f"shape {int(np.argmax(bad))}", path, "points")
    ids, names = data["shape_ids"], data["label_names"]
    if ids.shape != (len(pts),):
        raise FameError(f"shape_ids has shape {ids.shape}; expected ({len(pts)},)", path,
                        "shape_ids")
    if names.ndim != 1 or not len(names) or names.dtype.kind not in "US":
        raise FameError("label_names must be a non-empty list of strings", path, "label_names")
    if "labels" in data:
        lab = data["labels"]
        if lab.shape != pts.shape[:2] or not np.issubdtype(lab.dtype, np.integer):
            raise FameError(f"labels are {lab.dtype} of shape {lab.shape}; expected integers of "
                            f"shape {pts.shape[:2]}", path, "labels")
        out = (lab < NO_CLASS) | (lab >= len(names))
        if out.any():
            raise FameError(f"{int(out.sum())} label(s) outside 0..{len(names) - 1} (and "
                            f"{NO_CLASS} for no class), e.g. {int(lab[out][0])}", path, "labels")
    data["label_names"] = [str(n) for n in names]
    data["shape_ids"] = [str(n) for n in ids]
    if "category" in data:
        data["category"] = str(data["category"])
    return data


def export(paths, category: str, out, count: int = POINTS, seed: int = 0, h5: bool = True,
           log=None) -> dict:
    """Export the shapes of files and folders to a cloud set; returns a summary."""
    from ..views.render import shape_files
    from ..geometry.shape import load_shape

    class_names(category)
    shapes = [load_shape(f) for p in paths for f in shape_files(p)]
    data = cloud_set(shapes, category, count, seed)
    files = write_set(data, out, h5)
    counts = np.bincount(data["labels"].ravel() + 1, minlength=len(data["label_names"]) + 1)
    summary = {"shapes": len(shapes), "points": count, "category": category,
               "files": [str(f) for f in files],
               "class_points": {"none": int(counts[0]),
                                **{n: int(c) for n, c in zip(data["label_names"], counts[1:])}}}
    if log:
        log(f"exported {len(shapes)} shapes x {count} points to {out}: {summary['class_points']}")
    return summary
