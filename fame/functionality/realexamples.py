"""The examples of the real-furniture cross-validation (:mod:`fame.functionality.realcv`).

What a fold learns from and scores: the real models imported from the real
sets (:class:`RealModel`, :func:`import_real`), the library shapes scored
beside them for the learned recognition route (:class:`LibraryShape`,
:func:`library_shapes`), both computing their points, properties and
descriptor once (:class:`Scored`); the training examples of real models on
their labelled parts (:func:`labelled`, :func:`real_examples`), the library's
training examples (:func:`library_examples`) and the descriptor banks of the
library and of real models (:func:`library_bank`, :func:`bank_of`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from ..errors import FameError


class Scored:
    """What :func:`score_real` reads of a scored shape, computed once from :meth:`loaded`
    when first asked for and shared by every fold: its analysis points, their
    properties and its light field descriptor."""

    def loaded(self):
        """The shape itself (:class:`fame.geometry.shape.Shape`)."""
        raise NotImplementedError

    @cached_property
    def cloud(self):
        """The shape's analysis points (:func:`fame.geometry.preprocess.sample`, default parameters)."""
        from ..geometry.preprocess import PreprocessParams, sample

        return sample(self.loaded(), PreprocessParams())

    @cached_property
    def props(self):
        """The :class:`~fame.functionality.properties.ShapeProperties` of :attr:`cloud`."""
        from .properties import ShapeProperties

        return ShapeProperties.from_cloud(self.cloud)

    @cached_property
    def lfd(self):
        """Its light field descriptor (:func:`fame.views.lfd.descriptor`)."""
        from ..views.lfd import descriptor

        return descriptor(self.loaded())


@dataclass
class RealModel(Scored):
    """One imported real model.

    Attributes
    ----------
    source : str
        Its data set (a name of :data:`fame.datasets.REAL_SETS`).
    name : str
        Its folder's name.
    group : str
        Its cross-validation group (:func:`fame.datasets.product_of`).
    category : str
        Its mapped FAME category.
    path : pathlib.Path
        The imported ``ID.json``.
    truth : bool
        Whether its part labels came from a ``truth.json``.
    folder : pathlib.Path
        The source model folder.

    Its points, properties, descriptor (:class:`Scored`) and upright features are
    computed once, when first asked for, and shared by every fold.
    """

    source: str
    name: str
    group: str
    category: str
    path: Path
    truth: bool
    folder: Path

    def loaded(self):
        """The imported shape."""
        from ..geometry.shape import load_shape

        return load_shape(self.path)

    @cached_property
    def upright(self):
        """Its upright features (:func:`fame.importer.upright_fit.model_features`)."""
        from ..importer.upright_fit import model_features

        return model_features(self.folder)

    @cached_property
    def standing(self):
        """The candidate ups that stand it as its true up does
        (:func:`fame.importer.upright_fit.standing_equivalents` of its meshes turned up)."""
        from ..importer.upright_fit import standing_equivalents, stored_and_upright

        return standing_equivalents(stored_and_upright(self.folder)[2])


#: Library seed of the shapes the learned recognition route also learns from (seed 0 trains
#: the models, seed 1 measures them, :func:`fame.functionality.evaluation.heldout`).
LIBRARY_ROWS_SEED = 2

#: Library shapes per category the learned route learns from (:func:`library_shapes`).
LIBRARY_ROWS = 10


@dataclass
class LibraryShape(Scored):
    """A library shape scored beside the real models, so that the learned recognition
    route (:mod:`fame.functionality.stacking`) also sees every category the real sets
    lack. It has the attributes :func:`score_real` reads."""

    name: str
    category: str
    shape: object
    source: str = "library"
    truth: bool = False

    @property
    def group(self) -> str:
        """Its own cross-validation group."""
        return f"library:{self.name}"

    def loaded(self):
        """The generated shape."""
        return self.shape


def library_shapes(categories, seed: int = LIBRARY_ROWS_SEED,
                   count: int = LIBRARY_ROWS) -> list:
    """``count`` library shapes of library ``seed`` per category, as :class:`LibraryShape`."""
    from ..library import generate

    out = []
    for c in categories:
        for i in range(count):
            shape = generate(c, seed, i)
            out.append(LibraryShape(f"{shape.id}_seed{seed}", c, shape))
    return out


def import_real(sets, work, root=None, log=None):
    """Import every model of the real data sets into ``work/SET/``.

    Returns
    -------
    models : list of RealModel
    skipped : list of dict
        ``source``, ``model`` and ``why`` per model not imported or without a
        mapped category.
    """
    from ..datasets import product_of, real_set_models
    from ..importer import import_shape
    from ..geometry.shape import load_shape
    from ..vocab import CATEGORIES

    models, skipped = [], []
    for source in sets:
        folders = real_set_models(source, root)
        for folder in folders:
            try:
                path = import_shape(folder, Path(work) / source)
            except FameError as exc:
                skipped.append({"source": source, "model": folder.name, "why": str(exc)})
                continue
            except Exception as exc:  # a broken model must not stop the evaluation
                skipped.append({"source": source, "model": folder.name,
                                "why": f"import failed: {type(exc).__name__}: {exc}"})
                continue
            shape = load_shape(path)
            known = [c for c in shape.categories if c in CATEGORIES]
            if not known:
                word = shape.meta["source"].get("category_word")
                skipped.append({"source": source, "model": folder.name,
                                "why": f"category word {word!r} is not mapped "
                                       "(data/category_map.yaml)"})
                continue
            models.append(RealModel(source, folder.name, product_of(folder), known[0], path,
                                    shape.meta["source"].get("labels") == "truth.json",
                                    folder))
        if log:
            for s in skipped:
                if s["source"] == source:
                    log(f"warning: {source}/{s['model']} skipped: {s['why']}")
            log(f"{source}: {sum(m.source == source for m in models)} of {len(folders)} "
                "models imported with a category")
    return models, skipped


def labelled(model: RealModel, label_models):
    """The real model's shape with part labels: its truth, else predicted by the model
    of its category (:func:`fame.functionality.scoring.label_parts`)."""
    from ..geometry.shape import load_shape
    from .scoring import label_parts

    shape = load_shape(model.path)
    if not model.truth:
        labels = label_parts(label_models[model.category], model.props, shape.parts)["labels"]
        for p in shape.parts:
            p.label = labels[p.id]
    return shape


def real_examples(models, label_models, cache=None) -> list:
    """Training examples of real models: their simulated scenes on their labelled parts.

    ``cache`` (a dict) keeps each model's example for later calls with the same
    ``label_models``.
    """
    from .scenes import simulate
    from .train import make_example

    cache = {} if cache is None else cache
    out = []
    for m in models:
        key = (m.source, m.name)
        if key not in cache:
            shape = labelled(m, label_models)
            cache[key] = make_example(shape, m.cloud, simulate(shape, m.cloud))
        out.append(cache[key])
    return out


def library_examples(results, log=None) -> list:
    """The library's training examples, from a finished run's ``results`` folder."""
    from .train import load_examples

    results = Path(results)
    kinds = sorted(p.name for p in (results / "scenes").glob("*") if p.is_dir()) \
        if (results / "scenes").is_dir() else []
    if not kinds:
        raise FameError("no simulated scenes of the library; run `snakemake --cores 2` first",
                        results / "scenes")
    return load_examples([results / "library" / k for k in kinds],
                         [results / "preprocess" / "library" / k for k in kinds],
                         [results / "scenes" / k for k in kinds], log)


def library_bank(results, log=None) -> tuple:
    """Light field descriptors and categories of the library's training shapes that have a
    category (:func:`fame.functionality.recognition.bank_rows` of ``results``)."""
    from .recognition import bank_rows

    kinds = sorted(p.name for p in Path(results, "library").iterdir() if p.is_dir())
    rows = bank_rows([Path(results, "library", k) for k in kinds],
                     [Path(results, "lfd", "library", k) for k in kinds])
    if log:
        log(f"recognition: {len(rows)} library shapes in the descriptor bank")
    return [r[0] for r in rows], [r[1] for r in rows]


def bank_of(library_bank_, models) -> tuple:
    """The descriptor bank of the library's shapes and of real ``models``, stacked."""
    descriptors, categories = library_bank_
    return (np.stack(list(descriptors) + [m.lfd for m in models]),
            list(categories) + [m.category for m in models])
