"""The category functionality model: proto-patches, relevance weights and scores.

A model (seed 4.1.1, Appendix A) holds, per *proto-patch* (one interaction type
common to the category), the unary descriptors of the training patches (one
histogram per point property) and, per pair of proto-patches, their binary
descriptors (histograms of the relative height and horizontal distance of point
pairs), also between each proto-patch and the whole shape (index ``m``, a
fixed context patch of uniform weight). On a new (partial) shape a weight field ``W`` (n points × m
proto-patches, columns on the simplex) is first predicted from point properties
by per-proto-patch likelihood ratios, then refined by exponentiated gradient
descent of ``d = d_u + d_b`` against the nearest training descriptors (per
proto-patch, or pair, the one training descriptor nearest over all its
properties together). The
relevance weights Ω (``alpha``) are learned from the training shapes so that
shapes of the category are close and the others far (a Fisher criterion per
property). The category score is ``s = 1 − d`` in [0, 1].
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .bank import ModelBank
from .descriptors import BINARY, BINS, DTYPE, Evaluation
from .properties import NAMES, footprint_axes
from .spaces import SPACE_KINDS, place_space, points_bounds

#: Points sub-sampled for binary descriptors.
PAIR_SAMPLES = 48
#: Share of training shapes of a category that must show an interaction for it
#: to become a proto-patch.
PATCH_SHARE = 0.5
#: Least share of points a functional space may hold and still be free.
SPACE_TOLERANCE = 0.03
#: ``w1`` of the normalisation that names a shape's category (top-1, margins, the
#: category predicted on import): the two training distributions count alike.
#: Partial matching keeps the thesis's shares (see :meth:`CategoryModel.normalise`).
RECOGNITION_INSIDE_WEIGHT = 0.5
#: Model format version.
VERSION = 10


def unary_onehot(features):
    """One-hot bins of every property, ``(n, F * BINS)`` float."""
    bins = np.minimum((features * BINS).astype(int), BINS - 1)
    onehot = np.zeros((len(features), len(NAMES) * BINS))
    cols = bins + np.arange(len(NAMES)) * BINS
    np.put_along_axis(onehot, cols, 1.0, axis=1)
    return onehot


def pair_sample(n, count=PAIR_SAMPLES):
    """Deterministic, evenly spread indices of the points used for binary descriptors."""
    return np.unique(np.linspace(0, n - 1, min(n, count)).astype(int))


def pair_onehot(points, sample):
    """One-hot bins ``(s * s, len(BINARY) * BINS)`` of the binary properties of sampled pairs.

    ``delta_lateral`` and ``delta_depth`` are taken along the longer and the
    shorter side of the footprint of ``points``, as the unary properties are
    (:func:`fame.functionality.properties.footprint_axes`).
    """
    p = points[sample]
    lo, hi = points.min(axis=0), points.max(axis=0)
    height = max(hi[2] - lo[2], 1e-12)
    diag = max(float(np.linalg.norm(hi - lo)), 1e-12)
    dz = (p[None, :, 2] - p[:, None, 2]) / height  # in [-1, 1]
    delta = (np.abs(p[None, :, :2] - p[:, None, :2]) / diag)[..., footprint_axes(hi - lo)]
    values = np.stack([(dz + 1) / 2, np.linalg.norm(delta, axis=2), delta[..., 0],
                       delta[..., 1]], axis=-1).reshape(-1, len(BINARY))
    bins = np.minimum((values.clip(0, 1) * BINS).astype(int), BINS - 1)
    onehot = np.zeros((len(values), len(BINARY) * BINS))
    np.put_along_axis(onehot, bins + np.arange(len(BINARY)) * BINS, 1.0, axis=1)
    return onehot


def binary_descriptor(onehot, wi, wj):
    """Histograms ``(len(BINARY), BINS)`` of the binary properties between two patches."""
    si, sj = wi.sum(), wj.sum()
    if si <= 0 or sj <= 0:
        return np.zeros((len(BINARY), BINS))
    return (np.outer(wi / si, wj / sj).ravel() @ onehot).reshape(len(BINARY), BINS)


@dataclass
class Prepared:
    """What every model needs of one (partial) shape, computed once.

    Attributes
    ----------
    onehot : (k, F * BINS) float
        Property bins of the points (:func:`unary_onehot`).
    onehot_t : (F * BINS, k) float
        Its transpose, contiguous.
    whole : (F * BINS,) float
        Their mean: the unary descriptor of the whole (partial) shape.
    sample : (s,) int
        Points of the binary descriptors (:func:`pair_sample`).
    pairs3 : (s, s, len(BINARY) * BINS) float
        Binary property bins of the sampled point pairs (:func:`pair_onehot`).
    """

    onehot: np.ndarray
    onehot_t: np.ndarray
    whole: np.ndarray
    sample: np.ndarray
    pairs3: np.ndarray


def prepare(features, points) -> Prepared:
    """The model-independent part of scoring a (partial) shape."""
    onehot = unary_onehot(features).astype(DTYPE)
    sample = pair_sample(len(points))
    s = len(sample)
    return Prepared(onehot, np.ascontiguousarray(onehot.T), onehot.mean(axis=0, dtype=np.float64),
                    sample, pair_onehot(points, sample).reshape(s, s, -1).astype(DTYPE))


@dataclass
class CategoryModel:
    """A learned category functionality model.

    Attributes
    ----------
    category : str
    patch_types : list of str
        Interaction type of each proto-patch.
    unary : list of (t, F, BINS) float
        Training unary descriptors per proto-patch, then (index ``m``) of the
        whole training shapes, a fixed context patch.
    binary : dict
        ``(i, j) -> (t, len(BINARY), BINS)`` training binary descriptors per pair.
    ratio : (m, F * BINS) float
        Log likelihood ratio of each property bin for each proto-patch.
    alpha : (m * F + pairs * len(BINARY),) float
        Relevance weights Ω of every unary term (proto-patch × property) then
        every binary term (proto-patch pair × property), summing to 1.
    spaces : (m, 2, 3) float
        Median functional space per proto-patch relative to its centroid, in
        diagonal units and in the patch's :func:`space_frame` (NaN where the
        interaction has none).
    inside, outside : (k,) float
        Sorted scores of the training shapes inside / outside the category.
    label_threshold : float or (m,) float
        Per proto-patch, the share of its largest part sum that labels a part
        (chosen on the training shapes; one value for all, the thesis's 0.5, by
        default).
    space_tolerance : (m,) float
        Per proto-patch, the share of points its functional space may hold and
        still count as free (learned from the category's training shapes, see
        :func:`fame.functionality.train.space_tolerances`).
    space_kind : str
        How the functional spaces are placed on a shape, one of
        :data:`fame.functionality.spaces.SPACE_KINDS`: the median ``box`` of
        ``spaces`` at the patch's centre, or a ``region`` shaped by the patch
        located on the shape (:func:`fame.functionality.spaces.place_space`).
    """

    category: str
    patch_types: list
    unary: list
    binary: dict
    ratio: np.ndarray
    alpha: np.ndarray
    spaces: np.ndarray
    inside: np.ndarray = field(default_factory=lambda: np.zeros(0))
    outside: np.ndarray = field(default_factory=lambda: np.zeros(0))
    label_threshold: float | np.ndarray = 0.5
    space_tolerance: np.ndarray = field(default_factory=lambda: np.zeros(0))
    space_kind: str = "box"

    # ----------------------------------------------------------------- scoring
    def evaluate(self, features, points, exclude=None, prepared=None) -> Evaluation:
        """Locate the proto-patches on a (partial) shape and score it.

        The refinement itself is :meth:`fame.functionality.bank.ModelBank.evaluate`
        (a bank of this one model).

        Parameters
        ----------
        features : (k, F) float
            Point properties of the kept points.
        points : (k, 3) float
            Their positions.
        exclude : dict, optional
            Training descriptors to leave out of the nearest-neighbour search
            when a training shape is scored with its own model:
            ``{("u", i): row, ("b", i, j): row}``.
        prepared : Prepared, optional
            :func:`prepare` of the same features and points, to share the work
            between the models scoring one (partial) shape.
        """
        # The bank stacks the training descriptors once; it is rebuilt when an array it
        # was built from is replaced (as training does with alpha). The cache holds the
        # arrays themselves, so identity comparison is safe.
        parts = (self.alpha, self.ratio, self.unary, self.binary)
        cached = self.__dict__.get("_bank")
        if cached is None or any(a is not b for a, b in zip(cached[0], parts)):
            cached = self.__dict__["_bank"] = (parts, ModelBank([self]))
        bank = cached[1]
        prepared = prepared if prepared is not None else prepare(features, points)
        return bank.evaluate(prepared, exclude)[0]

    def term_weights(self):
        """Ω split into unary ``(m, F)`` and binary ``(pairs, len(BINARY))`` weights."""
        m, nf = len(self.unary), len(NAMES)
        return (self.alpha[: m * nf].reshape(m, nf),
                self.alpha[m * nf:].reshape(len(self.binary), len(BINARY)))

    def ranks(self, score: float) -> tuple:
        """``(p1, p2)``: the shares of the training shapes inside and outside the
        category that score at most ``score`` (seed 4.1.2's two distributions)."""
        n1, n2 = len(self.inside), len(self.outside)
        return (np.searchsorted(self.inside, score, side="right") / max(n1, 1),
                np.searchsorted(self.outside, score, side="right") / max(n2, 1))

    @property
    def outside_weight(self) -> float:
        """``w2``: the share of the training shapes that lie outside the category."""
        n1, n2 = len(self.inside), len(self.outside)
        return n2 / (n1 + n2) if n1 + n2 else 0.0

    def weights(self, inside_weight=None) -> tuple:
        """``(w1, w2)`` of the normalisation.

        Parameters
        ----------
        inside_weight : float, optional
            ``w1``; ``None`` takes the share of the training shapes inside the
            category (seed 4.1.2). ``w2 = 1 - w1``. A distribution without
            shapes gets no weight.
        """
        n1, n2 = len(self.inside), len(self.outside)
        w1 = 1 - self.outside_weight if inside_weight is None else float(inside_weight)
        if n1 == 0 or n2 == 0:
            w1 = float(n1 > 0)
        return w1, 1 - w1

    def normalise(self, score: float, inside_weight=None) -> float:
        """Normalised score ``w1 p1 + w2 p2`` (seed 4.1.2).

        With the default weights (the shares of the training shapes inside and
        outside) this is the thesis's score that partial matching compares
        with ``THETA``; category recognition weighs the two equally
        (:data:`RECOGNITION_INSIDE_WEIGHT`).
        """
        n1, n2 = len(self.inside), len(self.outside)
        if n1 + n2 == 0:
            return score
        p1, p2 = self.ranks(score)
        if inside_weight is None:  # the thesis's shares, computed as they always were
            return float((n1 * p1 + n2 * p2) / (n1 + n2))
        w1, w2 = self.weights(inside_weight)
        return float(w1 * p1 + w2 * p2)

    def space_occupancy(self, W, points, obstacles=None):
        """Per proto-patch, the share of points inside its functional space.

        The space is placed as :attr:`space_kind` says
        (:func:`fame.functionality.spaces.place_space`).

        Parameters
        ----------
        W : (k, m) float
            Patch weights on ``points`` (from :meth:`evaluate`).
        points : (k, 3) float
            The points the patches were located on; their box diagonal sizes
            the space.
        obstacles : (q, 3) float, optional
            Points that may block the space (default ``points``), e.g. all
            points of a hybrid whose partial shape located the patches. The
            share is counted relative to ``len(points)``.

        Returns
        -------
        (m,) float
            NaN for proto-patches without a functional space.
        """
        obstacles = points if obstacles is None else obstacles
        out = np.full(len(self.patch_types), np.nan)
        for i, space in self._placed_spaces(W, points):
            out[i] = space.contains(obstacles).sum() / max(len(points), 1)
        return out

    def _placed_spaces(self, W, points):
        """``(proto-patch index, placed space)`` of every proto-patch with a functional space."""
        bounds = points_bounds(points)
        for i, patch_type in enumerate(self.patch_types):
            if not np.isnan(self.spaces[i]).any():
                yield i, place_space(self.space_kind, patch_type, self.spaces[i], W[:, i],
                                     points, bounds)

    def _tolerances(self, count: int) -> np.ndarray:
        tolerance = np.asarray(self.space_tolerance, float)
        return tolerance if len(tolerance) == count else np.full(count, SPACE_TOLERANCE)

    def space_free(self, W, points, obstacles=None):
        """Per proto-patch, whether its functional space is free (occupancy within tolerance)."""
        occupancy = self.space_occupancy(W, points, obstacles)
        tolerance = self._tolerances(len(occupancy))  # an untrained model has none of its own
        return [bool(np.isnan(o) or o <= t) for o, t in zip(occupancy, tolerance)]

    def blocking(self, W, points, obstacles=None) -> np.ndarray:
        """Which of ``obstacles`` lie inside a functional space that they block (one whose
        occupancy is beyond its tolerance): ``(q,) bool``, all False where every space is free."""
        obstacles = points if obstacles is None else obstacles
        tolerance = self._tolerances(len(self.patch_types))
        out = np.zeros(len(obstacles), bool)
        for i, space in self._placed_spaces(W, points):
            inside = space.contains(obstacles)
            if inside.sum() / max(len(points), 1) > tolerance[i]:
                out |= inside
        return out


def save_model(model: CategoryModel, path) -> None:
    """Write a model as ``.npz`` (atomically)."""
    from ..atomic import atomic_path

    arrays = {"version": np.array(VERSION), "category": np.array(model.category),
              "patch_types": np.array(model.patch_types), "ratio": model.ratio,
              "alpha": model.alpha, "spaces": model.spaces, "inside": model.inside,
              "outside": model.outside, "properties": np.array(NAMES),
              "label_threshold": np.array(model.label_threshold),
              "space_tolerance": np.asarray(model.space_tolerance, float),
              "space_kind": np.array(model.space_kind)}
    for i, u in enumerate(model.unary):
        arrays[f"unary_{i}"] = u
    for (i, j), b in model.binary.items():
        arrays[f"binary_{i}_{j}"] = b
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as fh:
            np.savez_compressed(fh, **arrays)


def load_model(path) -> CategoryModel:
    """Read a model written by :func:`save_model`.

    Raises
    ------
    FameError
        If the file is missing, corrupt, or of another version.
    """
    from ..errors import FameError

    try:
        with np.load(path, allow_pickle=False) as z:
            data = {k: z[k] for k in z.files}
    except FileNotFoundError:
        raise FameError("model file not found", path) from None
    except Exception as exc:
        raise FameError(f"cannot read model (corrupt npz?): {exc}", path) from None
    version = int(data.get("version", -1))
    if version != VERSION:
        raise FameError(f"model version {version}, expected {VERSION}: retrain the models", path)
    missing = [k for k in ("category", "patch_types", "ratio", "alpha", "spaces", "inside",
                           "outside", "properties", "label_threshold", "space_tolerance")
                if k not in data]
    m = len(data.get("patch_types", [])) + 1  # the proto-patches and the whole-shape context
    missing += [f"unary_{i}" for i in range(m) if f"unary_{i}" not in data]
    if missing:
        raise FameError(f"model file lacks {missing}: retrain the models", path)
    if tuple(str(x) for x in data["properties"]) != NAMES:
        raise FameError("model was trained with other point properties: retrain", path)
    space_kind = str(data.get("space_kind", "box"))
    if space_kind not in SPACE_KINDS:
        raise FameError(f"unknown functional space kind {space_kind!r}, expected one of "
                        f"{list(SPACE_KINDS)}: retrain the models", path, "space_kind")
    binary = {}
    for key, value in data.items():
        if key.startswith("binary_"):
            _, i, j = key.split("_")
            binary[int(i), int(j)] = value
    return CategoryModel(str(data["category"]), [str(t) for t in data["patch_types"]],
                         [data[f"unary_{i}"] for i in range(m)], binary, data["ratio"],
                         data["alpha"], data["spaces"], data["inside"], data["outside"],
                         np.asarray(data["label_threshold"], float), data["space_tolerance"],
                         space_kind)
