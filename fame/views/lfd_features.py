"""Per-image features of the light field descriptor (:mod:`fame.views.lfd`).

Magnitudes of the Zernike moments of a silhouette and of the Fourier
coefficients of its contour's centroid-distance function, each from a
precomputed basis by one matrix product over all images at once, weighted and
concatenated into one feature vector per image. Numpy only.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from .lfd_silhouettes import RESOLUTION, pixel_centres

#: Highest order of the Zernike moments.
ZERNIKE_ORDER = 10
#: Angular bins of the centroid-distance function of a contour.
CONTOUR_BINS = 64
#: Fourier coefficients kept of the centroid-distance function (orders 0, 1, ...).
FOURIER_COEFFICIENTS = 10
#: Weight of the Zernike magnitudes in the L1 image distance.
ZERNIKE_WEIGHT = 1.0
#: Weight of the Fourier magnitudes in the L1 image distance.
FOURIER_WEIGHT = 1.0


# ----------------------------------------------------------------- features ---


def zernike_indices(order: int = ZERNIKE_ORDER) -> list:
    """The ``(n, m)`` of the Zernike moments used: ``0 <= m <= n <= order``, ``n - m`` even."""
    return [(n, m) for n in range(order + 1) for m in range(n % 2, n + 1, 2)]


def _zernike_radial(n: int, m: int, rho: np.ndarray) -> np.ndarray:
    """Zernike radial polynomial ``R_nm(rho)``."""
    out = np.zeros_like(rho)
    for s in range((n - m) // 2 + 1):
        coef = (-1) ** s * math.factorial(n - s) / (
            math.factorial(s) * math.factorial((n + m) // 2 - s) * math.factorial((n - m) // 2 - s))
        out += coef * rho ** (n - 2 * s)
    return out


@lru_cache(maxsize=4)
def zernike_basis(resolution: int = RESOLUTION, order: int = ZERNIKE_ORDER) -> np.ndarray:
    """Real and imaginary parts of the conjugate Zernike functions on the pixel grid.

    ``images.reshape(k, -1) @ basis`` gives the moments
    ``A_nm = (n + 1) / pi * sum f(x, y) conj(V_nm(x, y)) dA`` over the unit disk,
    as ``[Re A_0, Im A_0, Re A_1, ...]`` (the sign of the imaginary part is
    irrelevant for magnitudes).

    Returns
    -------
    (resolution**2, 2 * n_moments) float32
    """
    x, y = pixel_centres(resolution)
    rho, theta = np.hypot(x, y), np.arctan2(y, x)
    inside = rho <= 1
    area = (2 / resolution) ** 2
    columns = []
    for n, m in zernike_indices(order):
        radial = _zernike_radial(n, m, rho) * inside * ((n + 1) / math.pi * area)
        columns += [radial * np.cos(m * theta), radial * np.sin(m * theta)]
    out = np.stack(columns, axis=1).astype(np.float32)
    out.flags.writeable = False
    return out


def zernike_features(images: np.ndarray) -> np.ndarray:
    """Zernike moment magnitudes of binary images, ``(k, n_moments)`` float32."""
    k, resolution = len(images), images.shape[-1]
    moments = images.reshape(k, -1).astype(np.float32) @ zernike_basis(resolution)
    return np.hypot(moments[:, 0::2], moments[:, 1::2])


def boundary(images: np.ndarray) -> np.ndarray:
    """Pixels of the silhouettes with a background 4-neighbour (or on the image border)."""
    padded = np.pad(images, ((0, 0), (1, 1), (1, 1)))
    inner = (padded[:, :-2, 1:-1] & padded[:, 2:, 1:-1] & padded[:, 1:-1, :-2] & padded[:, 1:-1, 2:])
    return images & ~inner


def contour_radii(images: np.ndarray, bins: int = CONTOUR_BINS) -> np.ndarray:
    """Centroid-distance function of each silhouette's outer contour.

    For each of ``bins`` equal angular sectors around the silhouette's
    centroid, the largest distance from the centroid to a boundary pixel in the
    sector (0 for an empty sector), in image units (the image spans ``[-1, 1]``).

    Returns
    -------
    (k, bins) float32
    """
    k, resolution = len(images), images.shape[-1]
    x, y = pixel_centres(resolution)
    flat = images.reshape(k, -1).astype(np.float32)
    centroid = (flat @ np.stack([x, y, np.ones_like(x)], axis=1).astype(np.float32))
    centroid = centroid[:, :2] / centroid[:, 2:]
    image, pixel = np.nonzero(boundary(images).reshape(k, -1))
    dx, dy = x[pixel] - centroid[image, 0], y[pixel] - centroid[image, 1]
    sector = ((np.arctan2(dy, dx) + math.pi) * (bins / (2 * math.pi))).astype(np.int64) % bins
    radii = np.zeros(k * bins, dtype=np.float32)
    np.maximum.at(radii, image * bins + sector, np.hypot(dx, dy).astype(np.float32))
    return radii.reshape(k, bins)


@lru_cache(maxsize=4)
def fourier_basis(bins: int = CONTOUR_BINS, count: int = FOURIER_COEFFICIENTS) -> np.ndarray:
    """Cosine and sine columns of the discrete Fourier transform, divided by ``bins``.

    Returns
    -------
    (bins, 2 * count) float32
        ``radii @ basis`` gives ``[Re F_0, Im F_0, Re F_1, ...]``.
    """
    angle = 2 * math.pi * np.outer(np.arange(bins), np.arange(count)) / bins
    out = np.empty((bins, 2 * count), dtype=np.float32)
    out[:, 0::2], out[:, 1::2] = np.cos(angle) / bins, np.sin(angle) / bins
    out.flags.writeable = False
    return out


def fourier_features(images: np.ndarray) -> np.ndarray:
    """Magnitudes of the Fourier coefficients of the contours' centroid distance, ``(k, count)``."""
    coef = contour_radii(images) @ fourier_basis()
    return np.hypot(coef[:, 0::2], coef[:, 1::2])


def image_features(images: np.ndarray) -> np.ndarray:
    """The weighted feature vector of every silhouette: Zernike, then Fourier, ``(k, features)``."""
    return np.concatenate([ZERNIKE_WEIGHT * zernike_features(images),
                           FOURIER_WEIGHT * fourier_features(images)], axis=1).astype(np.float32)


def feature_count() -> int:
    """Length of one image's feature vector."""
    return len(zernike_indices()) + FOURIER_COEFFICIENTS
