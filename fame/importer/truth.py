"""Part labels a data set knows: ``truth.json`` beside the model folders.

A data set of model folders may carry one ``truth.json`` in the folder that
holds them (as the COSEG chairs do). It maps a part file, named
``MODEL/FILE`` relative to that folder, to the part's word and functionality
label::

    {"coseg_chair_0002/part_00.obj": {"word": "back", "label": "leaning"}, ...}

When a model folder is imported and the folder above it has a ``truth.json``
with entries for that model, every part of the model must have one: the part
takes the entry's ``word`` as its name and its ``label`` (one of
:data:`fame.vocab.LABELS`) as its label, and ``meta.source.labels`` says
``truth.json``. Labels given this way are kept by the workflow (the labels
artefact's ``source`` is ``given``); without them the category models predict
the labels.

Errors name the truth file and the entry at fault: an entry that is not a
``{"word", "label"}`` object, an unknown label, a model with entries for some
parts but not all, or an entry naming a part file the model does not have.
"""

from __future__ import annotations

import json
from pathlib import Path

from ..errors import FameError
from ..vocab import LABELS

#: Name of a data set's part-label file, in the folder that holds the model folders.
TRUTH = "truth.json"


def truth_file(model_folder) -> Path | None:
    """The ``truth.json`` beside ``model_folder`` (in its parent), or ``None``."""
    path = Path(model_folder).resolve().parent / TRUTH
    return path if path.is_file() else None


def read_truth(path) -> dict:
    """Read and check a truth file: ``{"MODEL/FILE": {"word": str, "label": str}}``.

    Raises
    ------
    FameError
        If it is not JSON, not an object, or an entry is malformed or names an
        unknown label.
    """
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise FameError(f"unreadable truth file ({exc}); expected a JSON object", path) from None
    if not isinstance(data, dict):
        raise FameError("truth file is not a JSON object of part files", path)
    for key, entry in data.items():
        if not isinstance(entry, dict) or not isinstance(entry.get("word"), str) \
                or "label" not in entry:
            raise FameError('entry is not {"word": WORD, "label": LABEL}', path, key)
        if entry["label"] is not None and entry["label"] not in LABELS:
            raise FameError(f"unknown label {entry['label']!r}; expected one of "
                            f"{', '.join(LABELS)} or null", path, f"{key}/label")
    return data


def model_truth(model_folder, part_files) -> tuple | None:
    """The truth of one model's parts, or ``None`` where its data set has none for it.

    Parameters
    ----------
    model_folder : str or os.PathLike
        The model folder.
    part_files : list of str
        The model's part files, relative to its folder, in part order.

    Returns
    -------
    (list of dict, pathlib.Path) or None
        One ``{"word", "label"}`` per part, and the truth file.

    Raises
    ------
    FameError
        If the truth file is bad (:func:`read_truth`), names a part file the
        model lacks, or leaves some of its parts out.
    """
    path = truth_file(model_folder)
    if path is None:
        return None
    name = Path(model_folder).resolve().name
    truth = read_truth(path)
    prefix = name + "/"
    mine = {k[len(prefix):]: v for k, v in truth.items() if k.startswith(prefix)}
    if not mine:
        return None
    unknown = sorted(set(mine) - set(part_files))
    if unknown:
        raise FameError(f"names part file {unknown[0]!r}, which model {name} does not have "
                        f"(its parts: {', '.join(part_files)})", path, prefix + unknown[0])
    missing = [f for f in part_files if f not in mine]
    if missing:
        raise FameError(f"gives labels for some parts of model {name} but not for "
                        f"{', '.join(missing)}; expected every part or none", path, name)
    return [mine[f] for f in part_files], path
