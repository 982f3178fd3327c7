"""Scoring a (partial) shape with several category models at once.

The weight-field refinement of :meth:`CategoryModel.evaluate
<fame.functionality.model.CategoryModel.evaluate>` treats every proto-patch
column of ``W`` on its own: the exponentiated-gradient step, its scale and the
normalisation are per column, and the nearest training descriptors are per
proto-patch (or pair of proto-patches). A :class:`ModelBank` therefore stacks
the proto-patches of many models side by side and refines them in one pass of
matrix products, which costs about as much as one model. It gives the same
result as scoring with each model alone (up to floating-point rounding).
"""

from __future__ import annotations

import numpy as np

from .descriptors import BINARY, BINS, DTYPE, STEP_SIZE, STEPS, TEMPERATURE, Evaluation
from .properties import NAMES


def padded(groups, props):
    """Stack lists of training descriptors ``(t_i, props, BINS)`` into one padded array.

    Returns
    -------
    stack : (g, t_max, props, BINS) float
    valid : (g, t_max) bool
        Which rows are real (the others are padding).
    """
    t_max = max((len(g) for g in groups), default=0)
    stack = np.zeros((len(groups), t_max, props, BINS), DTYPE)
    valid = np.zeros((len(groups), t_max), bool)
    for k, g in enumerate(groups):
        stack[k, : len(g)], valid[k, : len(g)] = g, True
    return stack, valid


def squared_norms(stack):
    """Squared norm of every training descriptor of a :func:`padded` stack, ``(g, t_max)``."""
    flat = stack.reshape(stack.shape[0], stack.shape[1], -1)
    return np.einsum("gtk,gtk->gt", flat, flat)


def nearest(stack, valid, current, excluded=(), norms=None):
    """Per group, the training descriptor nearest to ``current`` over all its properties.

    The distance is the sum of the squared histogram differences of every
    property, so one training patch (or pair of patches) answers for the
    whole descriptor: a shape must resemble one training shape's patch, not
    one shape's height histogram and another's normals.

    Parameters
    ----------
    stack, valid : see :func:`padded`
    current : (g, props, BINS) float
    excluded : iterable of (group, row)
        Training rows to leave out (if their group has another row).
    norms : (g, t_max) float, optional
        :func:`squared_norms` of ``stack``, to save computing them.
    """
    g, t = valid.shape
    flat = stack.reshape(g, t, -1)
    norms = squared_norms(stack) if norms is None else norms
    # |row - current|^2 less |current|^2, which is the same for every row of a group
    d = norms - 2 * np.matmul(flat, current.reshape(g, -1, 1))[:, :, 0]
    d[~valid] = np.inf
    for group, row in excluded:
        if valid[group].sum() > 1:
            d[group, row] = np.inf
    return stack[np.arange(g), d.argmin(axis=1)]


class ModelBank:
    """Several category models, refined together on one (partial) shape.

    Parameters
    ----------
    models : list of fame.functionality.model.CategoryModel
    """

    def __init__(self, models):
        self.models = list(models)
        nf, nb = len(NAMES), len(BINARY)
        sizes = [len(m.patch_types) for m in self.models]
        self.offsets = np.r_[0, np.cumsum(sizes)].astype(int)
        self.columns = int(self.offsets[-1])
        self.ratio = (np.vstack([m.ratio for m in self.models]) if self.columns
                      else np.zeros((0, nf * BINS)))
        unary, u_alpha, whole, w_alpha = [], [], [], []
        pairs, p_alpha, first, second, pair_model = [], [], [], [], []
        for c, m in enumerate(self.models):
            au, ab = m.term_weights()
            k, off = sizes[c], self.offsets[c]
            unary += m.unary[:k]
            u_alpha.append(au[:k])
            whole.append(m.unary[k])
            w_alpha.append(au[k])
            for p, (i, j) in enumerate(m.binary):
                pairs.append(m.binary[i, j])
                p_alpha.append(ab[p])
                first.append(off + i)
                second.append(off + j if j < k else self.columns)  # the shared context column
                pair_model.append(c)
        self.unary, self.unary_valid = padded(unary, nf)
        self.unary_norms = squared_norms(self.unary)
        self.u_alpha = np.vstack(u_alpha).astype(DTYPE) if unary else np.zeros((0, nf), DTYPE)
        self.whole, self.whole_valid = padded(whole, nf)
        self.whole_norms = squared_norms(self.whole)
        self.w_alpha = np.vstack(w_alpha)
        self.pairs, self.pairs_valid = padded(pairs, nb)
        self.pairs_norms = squared_norms(self.pairs)
        self.p_alpha = np.array(p_alpha, DTYPE).reshape(len(pairs), nb)
        self.first, self.second = np.array(first, int), np.array(second, int)
        self.own = self.second < self.columns  # pairs of two proto-patches
        self.patch_model = np.repeat(np.arange(len(self.models)), sizes)
        self.pair_model = np.array(pair_model, int)
        self.pair_rows = [np.flatnonzero(self.pair_model == c) for c in range(len(self.models))]

    def _excluded(self, exclude):
        """Exclusions ``{("u", i) | ("b", i, j): row}`` of a one-model bank as (group, row) lists."""
        if not exclude:
            return (), (), ()
        if len(self.models) != 1:
            raise ValueError("leave-one-out exclusions need a bank of one model")
        model = self.models[0]
        k = len(model.patch_types)
        unary = [(i, exclude[("u", i)]) for i in range(k) if ("u", i) in exclude]
        whole = [(0, exclude[("u", k)])] if ("u", k) in exclude else []
        pairs = [(p, exclude[("b", *ij)]) for p, ij in enumerate(model.binary)
                 if ("b", *ij) in exclude]
        return unary, whole, pairs

    def initial(self, onehot):
        """Initial weights ``(k, columns)`` from each proto-patch's likelihood ratios."""
        logits = onehot @ self.ratio.T.astype(onehot.dtype) / TEMPERATURE
        logits -= logits.max(axis=0, keepdims=True)
        w = np.exp(logits)
        return w / w.sum(axis=0, keepdims=True)

    def evaluate(self, prepared, exclude=None) -> list:
        """Locate every model's proto-patches on a (partial) shape and score it.

        Parameters
        ----------
        prepared : fame.functionality.model.Prepared
            :func:`~fame.functionality.model.prepare` of the (partial) shape.
        exclude : dict, optional
            Leave-one-out exclusions (a bank of one model only), as in
            :meth:`CategoryModel.evaluate <fame.functionality.model.CategoryModel.evaluate>`.

        Returns
        -------
        list of fame.functionality.descriptors.Evaluation
            One per model, in order.
        """
        nf = len(NAMES)
        ex_unary, ex_whole, ex_pairs = self._excluded(exclude)
        onehot, sample, pairs3 = prepared.onehot, prepared.sample, prepared.pairs3
        s, kk, cols = len(sample), pairs3.shape[2], self.columns
        W = self.initial(onehot).astype(onehot.dtype)
        # the whole (partial) shape is a fixed context patch of uniform weight: constant terms
        H_whole = np.broadcast_to(prepared.whole.reshape(nf, BINS), (len(self.models), nf, BINS))
        u_whole = ((H_whole - nearest(self.whole, self.whole_valid, H_whole.astype(DTYPE),
                                      ex_whole, self.whole_norms)) ** 2).sum(axis=2) / 2
        first, second, own = self.first, self.second, self.own
        bterms = np.zeros((len(first), len(BINARY)))
        for step in range(STEPS + 1):
            H = (prepared.onehot_t @ W).T.reshape(cols, nf, BINS)
            udiff = H - nearest(self.unary, self.unary_valid, H, ex_unary, self.unary_norms)
            uterms = (udiff ** 2).sum(axis=2) / 2
            grad = onehot @ (2 * self.u_alpha[:, :, None] * udiff).reshape(cols, -1).T
            if len(first):
                ws = np.hstack([W[sample], np.ones((s, 1), W.dtype)])  # (s, columns + 1)
                sums = np.maximum(ws.sum(axis=0), 1e-12)
                a = ws / sums
                aj = a[:, second].T  # (pairs, s)
                left = (a[:, first].T @ pairs3.reshape(s, s * kk)).reshape(len(first), s, kk)
                D = (left * aj[:, :, None]).sum(axis=1).reshape(len(first), len(BINARY), BINS)
                bdiff = D - nearest(self.pairs, self.pairs_valid, D, ex_pairs, self.pairs_norms)
                bterms = (bdiff ** 2).sum(axis=2) / 2
                g = (2 * self.p_alpha[:, :, None] * bdiff).reshape(len(first), -1)
                G = (g @ pairs3.reshape(s * s, kk).T).reshape(len(first), s, s)  # d(d)/d(pair w)
                gi = (G @ aj[:, :, None])[:, :, 0].T / sums[first]
                np.add.at(grad, (sample[:, None], first[None, :]), gi)
                if own.any():
                    ai = a[:, first[own]].T[:, :, None]
                    gj = (G[own].transpose(0, 2, 1) @ ai)[:, :, 0].T / sums[second[own]]
                    np.add.at(grad, (sample[:, None], second[own][None, :]), gj)
            if step == STEPS:
                break
            scale = np.abs(grad).max(axis=0, keepdims=True) + 1e-12
            W = W * np.exp(-STEP_SIZE * grad / scale)  # at most a factor e^STEP_SIZE per step
            W /= W.sum(axis=0, keepdims=True)
        n = len(self.models)
        d = (np.bincount(self.patch_model, (self.u_alpha * uterms).sum(axis=1, dtype=np.float64),
                         minlength=n)
             + (self.w_alpha * u_whole).sum(axis=1)
             + np.bincount(self.pair_model, (self.p_alpha * bterms).sum(axis=1, dtype=np.float64),
                           minlength=n))
        out = []
        for c in range(n):
            lo, hi = self.offsets[c], self.offsets[c + 1]
            out.append(Evaluation(float(np.clip(1 - d[c], 0, 1)), W[:, lo:hi],
                                  np.vstack([uterms[lo:hi], u_whole[c][None]]).astype(np.float64),
                                  bterms[self.pair_rows[c]].astype(np.float64)))
        return out
