"""Colours and labels of the pictures of :mod:`fame.views.render`.

The colour of every functionality label (:data:`LABEL_COLOURS`, unlabeled parts
:data:`UNLABELED_COLOUR`), the colours of the page (background, floor, ink), the
labels a set of shapes uses in the vocabulary's order, the colour of every face
of a shape and the legend entries of labels. Numpy only, no drawing.
"""

from __future__ import annotations

import numpy as np

from ..errors import FameError
from ..vocab import LABELS


def _rgb(hex_colour: str) -> tuple:
    """Return ``'#RRGGBB'`` as an RGB tuple in 0..1."""
    return tuple(round(int(hex_colour[i:i + 2], 16) / 255, 4) for i in (1, 3, 5))


#: Colour of each functionality label, RGB in 0..1. Mostly the Okabe-Ito
#: palette, which stays distinct for the common kinds of colour blindness,
#: completed with colours of Paul Tol's schemes.
LABEL_COLOURS = {
    "sitting": _rgb("#E69F00"),    # orange
    "leaning": _rgb("#56B4E9"),    # sky blue
    "lying": _rgb("#CC79A7"),      # reddish purple
    "placement": _rgb("#009E73"),  # bluish green
    "storage": _rgb("#0072B2"),    # blue
    "grasping": _rgb("#D55E00"),   # vermillion
    "rolling": _rgb("#F0E442"),    # yellow
    "rocking": _rgb("#882255"),    # wine
    "hanging": _rgb("#8A63C9"),    # violet
    "support": _rgb("#6F7F94"),    # slate
}

#: Colour of parts without a label.
UNLABELED_COLOUR = _rgb("#CCCCCC")

_BACKGROUND = (255, 255, 255)
_FLOOR = (236, 236, 236)
_INK = (25, 25, 25)
_MUTED = (85, 85, 85)


# --------------------------------------------------------------------------- colours

def label_colour(label) -> tuple:
    """Return the RGB colour (0..1) of a label, or of ``None`` (unlabeled).

    Raises
    ------
    FameError
        If the label is not one of :data:`fame.vocab.LABELS`.
    """
    if label is None:
        return UNLABELED_COLOUR
    if label not in LABEL_COLOURS:
        raise FameError(f"unknown label {label!r}; expected one of {', '.join(LABELS)} or null")
    return LABEL_COLOURS[label]


def labels_present(shapes) -> list:
    """Return the labels used by the parts of ``shapes``.

    In the order of :data:`fame.vocab.LABELS`, with ``None`` (unlabeled) last.
    """
    return ordered_labels({p.label for s in shapes for p in s.parts})


def ordered_labels(used) -> list:
    """The labels of ``used`` in the order of :data:`fame.vocab.LABELS`, ``None`` last."""
    used = set(used)
    return [lab for lab in LABELS if lab in used] + ([None] if None in used else [])


def _face_colours(shape) -> np.ndarray:
    """Return the ``(f, 3) uint8`` colour of every face of ``shape``."""
    ids = np.array(shape.part_ids, dtype=np.int64)
    table = np.array([label_colour(p.label) for p in shape.parts]) * 255
    order = np.argsort(ids)
    pos = np.searchsorted(ids[order], shape.face_part)
    pos = np.clip(pos, 0, len(ids) - 1)
    if not (ids[order][pos] == shape.face_part).all():
        raise FameError(f"shape {shape.id}: faces carry part ids that the part graph does not list")
    return np.round(table[order][pos]).astype(np.uint8)


# --------------------------------------------------------------------------- legend

def _legend_name(label) -> str:
    return "unlabeled" if label is None else label


def legend_entries(labels) -> list:
    """Legend entries ``(name, rgb)`` of functionality labels (``None``: unlabeled)."""
    return [(_legend_name(label), label_colour(label)) for label in labels]
