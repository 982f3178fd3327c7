"""The procedural furniture library: varied, part-segmented, labelled shapes.

Each category has a module ``fame.library.<category>`` with a function
``generate(rng, shape_id) -> fame.geometry.shape.Shape`` that draws one shape (structure
and sizes) from the random generator ``rng``. :func:`generate` and
:func:`build_library` are the entry points.
"""

from __future__ import annotations

import importlib
from pathlib import Path

import numpy as np

from ..errors import FameError
from ..vocab import CATEGORIES, UNCATEGORISED

#: Everything the library can make: the categories plus uncategorised objects.
KINDS = CATEGORIES + UNCATEGORISED


def shape_id(kind: str, index: int) -> str:
    """Return the id of the ``index``-th shape of a kind, e.g. ``chair_0003``."""
    return f"{kind}_{index:04d}"


def generate(kind: str, seed: int, index: int = 0):
    """Draw one shape of ``kind``.

    Parameters
    ----------
    kind : str
        A category of :data:`fame.vocab.CATEGORIES` or an uncategorised kind.
    seed : int
        Library seed; with ``index`` it fixes every random choice.
    index : int
        Position of the shape in its library.

    Returns
    -------
    fame.geometry.shape.Shape
    """
    if kind not in KINDS:
        raise FameError(f"unknown category {kind!r}; expected one of {', '.join(KINDS)}")
    module = importlib.import_module(f"fame.library.{kind}")
    rng = np.random.default_rng([seed, KINDS.index(kind), index])
    shape = module.generate(rng, shape_id(kind, index))
    shape.meta.setdefault("generator", {}).update({"kind": kind, "seed": seed, "index": index})
    return shape


def build_library(kind: str, count: int, seed: int, out_dir, start: int = 0) -> list:
    """Generate ``count`` shapes of ``kind`` into ``out_dir`` as ``ID.json`` + ``ID.ply``.

    Returns
    -------
    list of pathlib.Path
        The part-graph files written.
    """
    from ..geometry.shape import save_shape

    out_dir = Path(out_dir)
    written = []
    for i in range(start, start + count):
        shape = generate(kind, seed, i)
        path = out_dir / f"{shape.id}.json"
        save_shape(shape, path)
        written.append(path)
    return written
