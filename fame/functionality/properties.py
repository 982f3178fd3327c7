"""Point-level properties of a shape, or of any subset of its parts.

Local-shape properties (linearity, planarity, sphericity from the covariance of
each point's nearest neighbours *within its own part*) and the normal's
direction are computed once per shape; they do not change when other parts are
removed, so a partial shape only re-normalises its height and radial distance.
Every property lies in [0, 1], so histograms share fixed bins.

One property is joint: ``up_height`` tells, for each point, in which quarter
of the height it lies and whether it faces up. A histogram of one property at
a time cannot tell an upward face at the top (a closed cabinet's top) from one
at the bottom inside (a basket's floor): the height and normal histograms are
the same; ``up_height`` tells them apart.

The horizontal properties are taken in the shape's footprint frame: ``lateral``
along the longer side of the kept points' footprint, ``depth`` along the
shorter (:func:`footprint_axes`). Real files put a bookcase's width along x or
along y as it happens; in this frame a quarter turn about the up axis leaves
every property, and so every score, unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

#: Names of the per-point properties, in column order.
NAMES = ("height", "normal_up", "linearity", "planarity", "sphericity", "radial", "lateral",
         "depth", "up_height")

#: Height quarters of ``up_height``, and the vertical normal part above which a point faces up.
UP_HEIGHT_QUARTERS, FACING_UP = 4, 0.5

#: Neighbours used for the local shape of each point.
NEIGHBOURS = 12


def local_shape(points, k=NEIGHBOURS):
    """Linearity, planarity and sphericity of every point from its ``k`` neighbours.

    Parameters
    ----------
    points : (n, 3) float
        Points of one part.

    Returns
    -------
    (n, 3) float
        Columns (λ1 − λ2)/λ1, (λ2 − λ3)/λ1, λ3/λ1 of the local covariance.
    """
    n = len(points)
    if n < 3:
        return np.tile([0.0, 0.0, 1.0], (n, 1))
    k = min(k, n)
    _, idx = cKDTree(points).query(points, k)
    nb = points[idx] - points[idx].mean(axis=1, keepdims=True)
    cov = np.einsum("nki,nkj->nij", nb, nb) / k
    lam = np.linalg.eigvalsh(cov)[:, ::-1].clip(min=0)  # descending
    top = np.maximum(lam[:, 0], 1e-18)
    return np.stack([(lam[:, 0] - lam[:, 1]) / top, (lam[:, 1] - lam[:, 2]) / top,
                     lam[:, 2] / top], axis=1)


def footprint_axes(extent) -> list:
    """The horizontal axes, the longer side of the footprint first.

    Parameters
    ----------
    extent : (3,) float
        The bounding-box size of the points (``max - min`` per axis).

    Returns
    -------
    list of int
        ``[0, 1]`` if the x extent is at least the y extent, else ``[1, 0]``.
    """
    return [1, 0] if extent[1] > extent[0] else [0, 1]


@dataclass
class ShapeProperties:
    """Properties of a sampled shape that do not depend on which parts are kept.

    Attributes
    ----------
    points : (n, 3) float
    normals : (n, 3) float
    part : (n,) int
    fixed : (n, 4) float
        normal_up, linearity, planarity, sphericity.
    """

    points: np.ndarray
    normals: np.ndarray
    part: np.ndarray
    fixed: np.ndarray

    @classmethod
    def of_shape(cls, shape) -> "ShapeProperties":
        """Properties of a shape's default analysis points (see :mod:`fame.geometry.preprocess`)."""
        from ..geometry.preprocess import PreprocessParams, sample

        return cls.from_cloud(sample(shape, PreprocessParams()))

    @classmethod
    def from_cloud(cls, cloud) -> "ShapeProperties":
        """Compute the part-wise properties of a :class:`fame.geometry.sampling.PointCloud`."""
        fixed = np.empty((len(cloud), 4))
        fixed[:, 0] = (cloud.normals[:, 2] + 1) / 2
        for pid in np.unique(cloud.part):
            mask = cloud.part == pid
            fixed[mask, 1:] = local_shape(cloud.points[mask])
        return cls(cloud.points, cloud.normals, cloud.part, fixed)

    def mask(self, parts=None) -> np.ndarray:
        """Boolean mask of the points of ``parts`` (all points if ``None``)."""
        if parts is None:
            return np.ones(len(self.points), bool)
        return np.isin(self.part, list(parts))

    def features(self, parts=None):
        """Properties of the (partial) shape made of ``parts``.

        Returns
        -------
        mask : (n,) bool
            Which points of the shape are kept.
        features : (k, len(NAMES)) float
            Columns :data:`NAMES` for the kept points; height is relative to the
            kept points' vertical extent; radial, lateral and depth distances
            from the vertical axis through their centre are relative to half
            their bounding-box diagonal, lateral along the longer side of the
            footprint and depth along the shorter (:func:`footprint_axes`);
            ``up_height`` is one of eight values, ``(2 q + u + 1/2) / 8`` for the height quarter ``q`` and
            ``u`` = 1 when the normal's vertical part exceeds :data:`FACING_UP`
            (one bin each when ``BINS`` is 8).
        """
        mask = self.mask(parts)
        pts = self.points[mask]
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        height = (pts[:, 2] - lo[2]) / max(hi[2] - lo[2], 1e-12)
        diag = max(float(np.linalg.norm(hi - lo)), 1e-12)
        centre = (lo[:2] + hi[:2]) / 2
        offset = (np.abs(pts[:, :2] - centre) / diag * 2)[:, footprint_axes(hi - lo)]
        radial = np.linalg.norm(offset, axis=1)
        quarter = np.minimum((height * UP_HEIGHT_QUARTERS).astype(int), UP_HEIGHT_QUARTERS - 1)
        up = self.normals[mask][:, 2] > FACING_UP
        up_height = (2 * quarter + up + 0.5) / (2 * UP_HEIGHT_QUARTERS)
        feats = np.column_stack([height, self.fixed[mask], radial.clip(0, 1),
                                 offset.clip(0, 1), up_height])
        return mask, feats
