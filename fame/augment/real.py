"""Real labelled shapes in the augmentation experiment: one split into standard, validation
and test shapes.

The real source is a folder of model folders (one mesh per part and a
``manifest.json`` each) beside a ``truth.json`` that names and labels every
part (:mod:`fame.importer.truth`); by default the COSEG chairs of the real-data
folder (:data:`DEFAULT_SOURCE`). :func:`import_split` imports every model
through the normal importer, so each part takes its truth word and label, and
splits the models once, by shape and with a fixed seed (:func:`split_ids`):

* **standard**: the real standard set (``augment.standard`` ``real``), and the
  real parents of its population (the first ``parents`` standard shapes whose
  relation graph is connected);
* **validation**: the partial shapes every design choice is made on;
* **test**: the partial shapes measured once, at the end.

Validation and test shapes are never trained on and never bred from.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..errors import FameError

#: The real source when ``augment.real.source`` is null: this folder of the real-data folder.
DEFAULT_SOURCE = "coseg_chairs"
#: The split's sets, in order.
SPLIT_SETS = ("standard", "validation", "test")
#: Format tag of ``split.json``.
SPLIT_FORMAT = "fame-augment-split/1"


def real_source(source=None, root=None) -> Path:
    """The folder of real model folders: ``source``, else :data:`DEFAULT_SOURCE` in the
    real-data folder (``root``, else :func:`fame.datasets.realdata_dir`).

    Raises
    ------
    FameError
        If the folder is missing, holds no model folder with ``manifest.json``
        or has no ``truth.json``.
    """
    from ..datasets import realdata_dir
    from ..importer.truth import TRUTH

    if source is None:
        root = Path(root) if root is not None else realdata_dir()
        if root is None:
            raise FameError("no real-data folder (FAME_REALDATA, or shared/realdata beside the "
                            "repository) for the real standard and test shapes; set "
                            "augment.real.source to a folder of labelled model folders, or "
                            "augment.standard to [library] without real test shapes",
                            "config", "augment/real/source")
        source = root / DEFAULT_SOURCE
    source = Path(source)
    if not source.is_dir() or not model_folders(source):
        raise FameError("not a folder of model folders (each with manifest.json); expected "
                        "real labelled shapes", source)
    if not (source / TRUTH).is_file():
        raise FameError(f"has no {TRUTH}: the real standard and test shapes need every part "
                        "labelled", source)
    return source


def model_folders(source) -> list:
    """The model folders (with ``manifest.json``) of ``source``, sorted by name."""
    return sorted(p.parent for p in Path(source).glob("*/manifest.json"))


def split_ids(ids, seed: int, validation: float, test: float) -> dict:
    """Split ``ids`` once: shares ``validation`` and ``test`` of them, the rest standard.

    The ids are shuffled with ``seed`` (after sorting, so the split does not
    depend on their order); each set keeps the shuffled order.

    Raises
    ------
    FameError
        If a share is outside [0, 1], the shares leave no standard shape, or
        a set would be empty.
    """
    for key, share in (("validation", validation), ("test", test)):
        if not 0 <= share <= 1:
            raise FameError(f"{share} is outside [0, 1]", "config", f"augment/real/{key}")
    ids = sorted(ids)
    order = [ids[i] for i in np.random.default_rng(seed).permutation(len(ids))]
    n_val, n_test = round(validation * len(ids)), round(test * len(ids))
    out = {"validation": order[:n_val], "test": order[n_val:n_val + n_test],
           "standard": order[n_val + n_test:]}
    empty = [k for k in SPLIT_SETS if not out[k]]
    if empty:
        raise FameError(f"the split of {len(ids)} shapes (validation {validation}, test "
                        f"{test}, standard the rest) leaves {', '.join(empty)} empty",
                        "config", "augment/real")
    return {k: out[k] for k in SPLIT_SETS}


def import_split(source, out_dir, category: str, seed: int, validation: float, test: float,
                 parents: int, params, log=print) -> dict:
    """Import every model of ``source`` with its truth labels, split them, choose the parents.

    Parameters
    ----------
    source : path
        The real source (:func:`real_source`).
    out_dir : path
        Written: ``shapes/ID.json`` + ``ID.ply`` for every model, and ``split.json``.
    category : str
        The shapes' category (every model is imported as one).
    parents : int
        Real standard shapes to breed from: the first this many of the
        standard set whose relation graph is connected.
    params : fame.geometry.preprocess.PreprocessParams
        For the parents' contacts.

    Returns
    -------
    dict
        ``split.json``: the format, source, seed, shares, the three sets'
        ids, ``parents`` and ``not_parents`` (standard shapes passed over, and
        why).

    Raises
    ------
    FameError
        For a model that does not import (a truth file naming missing parts,
        an unreadable mesh): nothing is split then.
    """
    from ..atomic import write_json
    from ..importer import import_shape
    from ..geometry.preprocess import contacts
    from ..geometry.shape import load_shape

    out_dir = Path(out_dir)
    shapes_dir = out_dir / "shapes"
    folders = model_folders(source)
    files = {}
    for k, folder in enumerate(folders):
        path = import_shape(folder, shapes_dir, category=category)
        files[path.stem] = path
        if log and (k + 1) % 50 == 0:
            log(f"imported {k + 1}/{len(folders)} real shapes")
    split = split_ids(files, seed, validation, test)
    chosen, passed = [], {}
    for sid in split["standard"]:
        if len(chosen) == parents:
            break
        graph = contacts(load_shape(files[sid]), params)["graph"]
        if graph["connected"]:
            chosen.append(sid)
        else:
            passed[sid] = f"relation graph of {len(graph['components'])} components"
    summary = {"format": SPLIT_FORMAT, "source": str(source), "category": category,
               "seed": seed, "shares": {"validation": validation, "test": test},
               **split, "parents": chosen, "not_parents": passed}
    write_json(out_dir / "split.json", summary)
    if log:
        log(f"{len(files)} real shapes: {', '.join(f'{len(split[k])} {k}' for k in SPLIT_SETS)}; "
            f"parents {', '.join(chosen)}")
    return summary


def read_split(split_dir) -> dict:
    """``split.json`` of a split folder, with ``shapes``: id -> shape file.

    Raises
    ------
    FameError
        If it is missing or not a split.
    """
    path = Path(split_dir) / "split.json"
    try:
        data = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise FameError(f"unreadable split ({exc})", path) from None
    if data.get("format") != SPLIT_FORMAT:
        raise FameError(f"not a split ({SPLIT_FORMAT})", path)
    data["shapes"] = {sid: Path(split_dir) / "shapes" / f"{sid}.json"
                      for k in SPLIT_SETS for sid in data[k]}
    return data


def split_shapes(split_dir, which: str) -> list:
    """The shapes of one set of the split (``standard``, ``validation`` or ``test``)."""
    from ..geometry.shape import load_shape

    split = read_split(split_dir)
    return [load_shape(split["shapes"][sid]) for sid in split[which]]


def parent_sources(split_dir) -> dict:
    """The split's real parents as evolution parent sources (id -> ``{"kind": "file"}``)."""
    split = read_split(split_dir)
    return {sid: {"kind": "file", "path": str(split["shapes"][sid])} for sid in split["parents"]}
