"""Segmentation classes of the augmentation experiment, and which class a part has.

A part segmentation network learns a few classes per category (as the ShapeNet
part benchmark does), not FAME's part names or functionality labels:

* **chair**: ``back``, ``seat``, ``leg``, ``arm`` (``leg`` covers legs, bases,
  columns, sleds, rockers, wheels and stretchers);
* **table**: ``top``, ``leg`` (``leg`` covers legs, columns, bases, aprons,
  stretchers and side panels).

A part's class comes first from its functionality label, which evolution carries
from the parent the part came from, so a part of another category's parent gets
the class of what it is for: ``sitting`` is a seat, ``leaning`` a back,
``support``, ``rolling`` and ``rocking`` a leg (chairs); ``placement`` a top,
``support``, ``rolling`` and ``rocking`` a leg (tables). A part whose label
gives no class (no label, or a label such as ``storage``) takes the class of
its part name where the category lists the name (:data:`NAME_CLASSES`: a
chair's ``arm``, ``back_frame`` or ``stretcher``; a ``rail`` is a back's rail,
as every rail of the library's chairs is, though a bench's seat rails bear the
name too). Every other part (a shelf
board on a chair, a mattress) has no class: its points get :data:`NO_CLASS`,
which training ignores and accuracy does not count.
"""

from __future__ import annotations

from ..errors import FameError

#: The label of points whose part has no class of the category.
NO_CLASS = -1

#: Per category, the segmentation classes in their index order.
CLASSES = {
    "chair": ("back", "seat", "leg", "arm"),
    "table": ("top", "leg"),
}

#: Per category, the class a functionality label gives.
LABEL_CLASSES = {
    "chair": {"sitting": "seat", "leaning": "back", "support": "leg", "rolling": "leg",
              "rocking": "leg"},
    "table": {"placement": "top", "support": "leg", "rolling": "leg", "rocking": "leg"},
}

#: Per category, the class of a part name, for parts whose label gives none.
NAME_CLASSES = {
    "chair": {"seat": "seat", "seat_slat": "seat", "cushion": "seat",
              "back": "back", "back_slat": "back", "back_frame": "back", "rail": "back",
              "arm": "arm", "arm_support": "arm",
              "leg": "leg", "star_leg": "leg", "column": "leg", "base": "leg", "sled": "leg",
              "rocker": "leg", "wheel": "leg", "stretcher": "leg", "ring": "leg",
              "footrest": "leg"},
    "table": {"top": "top", "leg": "leg", "column": "leg", "base": "leg", "apron": "leg",
              "stretcher": "leg", "side_panel": "leg"},
}


def class_names(category: str) -> tuple:
    """The segmentation classes of ``category``.

    Raises
    ------
    FameError
        If the category has no class scheme.
    """
    if category not in CLASSES:
        raise FameError(f"no segmentation classes for category {category!r}; "
                        f"expected one of {', '.join(CLASSES)}")
    return CLASSES[category]


def part_class(category: str, part) -> str | None:
    """The class of one part (a :class:`fame.geometry.shape.Part`), or ``None``."""
    cls = LABEL_CLASSES[category].get(part.label)
    return cls if cls is not None else NAME_CLASSES[category].get(part.name)


def part_classes(category: str, shape) -> dict:
    """Per part id, the class index of ``category`` (or :data:`NO_CLASS`)."""
    names = class_names(category)
    out = {}
    for p in shape.parts:
        cls = part_class(category, p)
        out[p.id] = names.index(cls) if cls is not None else NO_CLASS
    return out
