"""The category functionality model: proto-patches, relevance weights and scores.

A model (seed 4.1.1, Appendix A) holds, per *proto-patch* (one interaction type
common to the category), the unary descriptors of the training patches (one
histogram per point property) and, per pair of proto-patches, their binary
descriptors (histograms of the relative height and horizontal distance of point
pairs), also between each proto-patch and the whole shape (index ``m``, a
fixed context patch of uniform weight). On a new (partial) shape a weight field ``W`` (n points × m
proto-patches, columns on the simplex) is first predicted from point properties
by per-proto-patch likelihood ratios, then refined by exponentiated gradient
descent of ``d = d_u + d_b`` against the nearest training descriptors. The
relevance weights Ω (``alpha``) are learned from the training shapes so that
shapes of the category are close and the others far (a Fisher criterion per
property). The category score is ``s = 1 − d`` in [0, 1].
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .properties import NAMES

#: Histogram bins per property.
BINS = 8
#: Binary properties: relative height of point pairs, their horizontal distance.
BINARY = ("delta_height", "horizontal_distance", "delta_lateral", "delta_depth")
#: Points sub-sampled for binary descriptors.
PAIR_SAMPLES = 48
#: Refinement steps and step size of the exponentiated gradient.
STEPS, STEP_SIZE = 6, 0.5
#: Temperature of the initial prediction: higher spreads a patch more evenly.
TEMPERATURE = 2.0
#: Share of training shapes of a category that must show an interaction for it
#: to become a proto-patch.
PATCH_SHARE = 0.5
#: Model format version.
VERSION = 5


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
    """One-hot bins ``(s * s, len(BINARY) * BINS)`` of the binary properties of sampled pairs."""
    p = points[sample]
    lo, hi = points.min(axis=0), points.max(axis=0)
    height = max(hi[2] - lo[2], 1e-12)
    diag = max(float(np.linalg.norm(hi - lo)), 1e-12)
    dz = (p[None, :, 2] - p[:, None, 2]) / height  # in [-1, 1]
    delta = np.abs(p[None, :, :2] - p[:, None, :2]) / diag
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
class Evaluation:
    """What a model finds on one (partial) shape.

    Attributes
    ----------
    score : float
        ``1 − d`` in [0, 1].
    W : (k, m) float
        Patch weights on the kept points.
    unary_terms : (m, F) float
        Unary distance per proto-patch and property (before Ω).
    binary_terms : (pairs, len(BINARY)) float
        Binary distance per proto-patch pair and property (before Ω).
    """

    score: float
    W: np.ndarray
    unary_terms: np.ndarray
    binary_terms: np.ndarray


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
        diagonal units (NaN where the interaction has none).
    inside, outside : (k,) float
        Sorted scores of the training shapes inside / outside the category.
    label_threshold : float
        Share of a patch's largest part sum that labels a part (chosen on the
        training shapes; the thesis's 0.5 by default).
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
    label_threshold: float = 0.5

    # ----------------------------------------------------------------- scoring
    def predict_initial(self, onehot):
        """Initial patch weights ``(k, m)`` from the per-proto-patch likelihood ratios."""
        logits = onehot @ self.ratio.T / TEMPERATURE
        logits -= logits.max(axis=0, keepdims=True)
        w = np.exp(logits)
        return w / w.sum(axis=0, keepdims=True)

    def _nearest(self, descriptors, current, exclude):
        """Per property, the training descriptor nearest to ``current``."""
        d = ((descriptors - current[None]) ** 2).sum(axis=2)  # (t, props)
        if exclude is not None and len(descriptors) > 1:  # leave one training shape out
            d[exclude] = np.inf
        best = d.argmin(axis=0)
        return descriptors[best, np.arange(descriptors.shape[1])]

    def evaluate(self, features, points, exclude=None) -> Evaluation:
        """Locate the proto-patches on a (partial) shape and score it.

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
        """
        m, nf = len(self.patch_types), len(NAMES)
        exclude = exclude or {}
        onehot = unary_onehot(features)
        W = self.predict_initial(onehot)
        sample = pair_sample(len(points))
        pairs_onehot = pair_onehot(points, sample)
        s = len(sample)
        pairs = list(self.binary)
        au, ab = self.term_weights()
        for step in range(STEPS + 1):
            grad = np.zeros_like(W)
            uterms = np.zeros((len(self.unary), nf))
            for i in range(len(self.unary)):
                whole = i == m  # the whole (partial) shape as a fixed context patch
                w = np.full(len(onehot), 1 / len(onehot)) if whole else W[:, i]
                H = (w @ onehot).reshape(nf, BINS)
                N = self._nearest(self.unary[i], H, exclude.get(("u", i)))
                diff = H - N
                uterms[i] = (diff ** 2).sum(axis=1) / 2
                if not whole:
                    grad[:, i] += onehot @ (2 * au[i][:, None] * diff).ravel()
            bterms = np.zeros((len(pairs), len(BINARY)))
            for p, (i, j) in enumerate(pairs):
                whole = j == m  # the whole (partial) shape as a fixed context patch
                wi, wj = W[sample, i], (np.ones(s) if whole else W[sample, j])
                D = binary_descriptor(pairs_onehot, wi, wj)
                N = self._nearest(self.binary[i, j], D, exclude.get(("b", i, j)))
                diff = D - N
                bterms[p] = (diff ** 2).sum(axis=1) / 2
                g = (2 * ab[p][:, None] * diff).ravel()
                si, sj = max(wi.sum(), 1e-12), max(wj.sum(), 1e-12)
                G = (pairs_onehot @ g).reshape(s, s)  # d(distance)/d(pair weight)
                grad[sample, i] += G @ (wj / sj) / si
                if not whole:
                    grad[sample, j] += G.T @ (wi / si) / sj
            if step == STEPS:
                break
            scale = np.abs(grad).max(axis=0, keepdims=True) + 1e-12
            W = W * np.exp(-STEP_SIZE * grad / scale)  # at most a factor e^STEP_SIZE per step
            W /= W.sum(axis=0, keepdims=True)
        d = float((au * uterms).sum() + (ab * bterms).sum())
        return Evaluation(float(np.clip(1 - d, 0, 1)), W, uterms, bterms)

    def term_weights(self):
        """Ω split into unary ``(m, F)`` and binary ``(pairs, len(BINARY))`` weights."""
        m, nf = len(self.unary), len(NAMES)
        return (self.alpha[: m * nf].reshape(m, nf),
                self.alpha[m * nf:].reshape(len(self.binary), len(BINARY)))

    def normalise(self, score: float) -> float:
        """Normalised score ``w1 p1 + w2 p2`` (seed 4.1.2)."""
        n1, n2 = len(self.inside), len(self.outside)
        if n1 + n2 == 0:
            return score
        p1 = np.searchsorted(self.inside, score, side="right") / max(n1, 1)
        p2 = np.searchsorted(self.outside, score, side="right") / max(n2, 1)
        return float((n1 * p1 + n2 * p2) / (n1 + n2))

    def space_free(self, W, points, tolerance=0.03):
        """Per proto-patch, whether its functional space is free of the shape's points."""
        diag = max(float(np.linalg.norm(np.ptp(points, axis=0))), 1e-12)
        free = []
        for i in range(len(self.patch_types)):
            rel = self.spaces[i]
            if np.isnan(rel).any():
                free.append(True)
                continue
            centre = W[:, i] @ points
            lo, hi = centre + rel[0] * diag, centre + rel[1] * diag
            inside = ((points >= lo) & (points <= hi)).all(axis=1)
            free.append(bool(inside.mean() <= tolerance))
        return free


def save_model(model: CategoryModel, path) -> None:
    """Write a model as ``.npz`` (atomically)."""
    from ..atomic import atomic_path

    arrays = {"version": np.array(VERSION), "category": np.array(model.category),
              "patch_types": np.array(model.patch_types), "ratio": model.ratio,
              "alpha": model.alpha, "spaces": model.spaces, "inside": model.inside,
              "outside": model.outside, "properties": np.array(NAMES),
              "label_threshold": np.array(model.label_threshold)}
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
                           "outside", "properties", "label_threshold") if k not in data]
    m = len(data.get("patch_types", [])) + 1  # the proto-patches and the whole-shape context
    missing += [f"unary_{i}" for i in range(m) if f"unary_{i}" not in data]
    if missing:
        raise FameError(f"model file lacks {missing}: retrain the models", path)
    if tuple(str(x) for x in data["properties"]) != NAMES:
        raise FameError("model was trained with other point properties: retrain", path)
    binary = {}
    for key, value in data.items():
        if key.startswith("binary_"):
            _, i, j = key.split("_")
            binary[int(i), int(j)] = value
    return CategoryModel(str(data["category"]), [str(t) for t in data["patch_types"]],
                         [data[f"unary_{i}"] for i in range(m)], binary, data["ratio"],
                         data["alpha"], data["spaces"], data["inside"], data["outside"],
                         float(data["label_threshold"]))
