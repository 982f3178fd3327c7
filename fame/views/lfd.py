"""The light field descriptor (LFD) of Chen et al. 2003, in numpy.

Chen, Tian, Shen and Ouhyoung, "On visual similarity based 3D model retrieval"
(Eurographics 2003): two shapes are similar if they look alike from all sides.

Method
------
1. **Normalise.** The shape is translated so that its area-weighted surface
   centroid is at the origin and scaled so that its farthest vertex lies at
   distance 1. Both are rotation-equivariant, so a turned shape gives turned
   silhouettes, never different ones.
2. **Views.** Cameras sit on the 20 vertices of a regular dodecahedron looking
   at the origin. A parallel projection from a vertex and from the opposite
   vertex gives mirror-image silhouettes, and every feature below is invariant
   to mirroring, so one *light field* is :data:`VIEWS` = 10 silhouettes. The
   dodecahedron is turned so that one of its 5-fold axes is the vertical axis.
3. **Light fields.** Every shape gets :data:`LIGHT_FIELDS` light fields (10,
   as in Chen), the camera system of light field ``l`` turned by
   ``72 degrees * l / LIGHT_FIELDS`` about the vertical axis. Chen turns the
   light fields in all of SO(3); FAME shapes are upright (+Z up, standing on
   the floor), so the poses two shapes differ by are turns about Z, and the
   light fields are spent there. The dodecahedron's own rotations include the
   turns by multiples of 72 degrees about its vertical 5-fold axis and the
   light-field offsets split that step, so the relative turns compared are
   the multiples of 7.2 degrees: a turn about Z is matched to within 3.6
   degrees. (A quarter turn is such a worst case: 90 = 12.5 x 7.2.)
4. **Rendering** (our own rasteriser, no OpenGL): dense deterministic surface
   sampling and splatting. Every triangle is covered by its vertices plus a
   lattice of points (:func:`surface_samples`): rows parallel to its shortest
   edge at most :data:`SAMPLE_SPACING` pixels apart, points on a row at most
   that far apart, so lattice cells are about 0.7 pixel square and every
   point of the triangle is about half a pixel or less from a sample;
   orthographic projection only shrinks distances. A pixel whose centre lies
   in a projected triangle thus receives a sample (checked: no holes in a
   single square sheet seen in 20 random orientations x 100 views; library
   silhouettes have about as many enclosed one-pixel holes, real gaps between
   slats and wires, as with half the spacing), and so do the pixels crossed
   by parts thinner than a pixel (chair rods, coat-stand hooks), which a
   centre-sampling scanline fill would drop.
   Splatting was chosen over a scanline fill because it is a few vectorised
   numpy operations for all 100 images at once (one small matrix product
   projects a block of samples into every view, one fancy-index assignment
   fills the pixels), and its cost grows with the surface area, not with the
   number or shape of the triangles: a long thin cylinder-side triangle gets
   one row of samples, not a big bounding box of pixels to test. Images are
   :data:`RESOLUTION` pixels square over ``[-1, 1]^2``; 64 was enough (48 and
   96 gave the same precision on the library; the sample count, hence the
   rendering time, grows with the square of the resolution).
5. **Features per image**, each from precomputed bases by matrix products over
   all images of a shape at once:

   * magnitudes of the Zernike moments up to order :data:`ZERNIKE_ORDER` (36
     coefficients with ``n - m`` even, ``0 <= m <= n <= 10``) over the unit
     disk, which holds the whole silhouette after normalisation; invariant to
     rotations and reflections of the image;
   * magnitudes of the first :data:`FOURIER_COEFFICIENTS` Fourier coefficients
     of the centroid-distance function of the outer contour (the largest
     distance from the silhouette's centroid to its boundary pixels, in
     :data:`CONTOUR_BINS` angular bins); also rotation/reflection invariant.

   The two groups are weighted by :data:`ZERNIKE_WEIGHT` and
   :data:`FOURIER_WEIGHT` (L1 distance, as in Chen). With both 1, the
   Zernike group makes about 85% of the distance between different library
   shapes; precision on the library hardly changes for Fourier weights from
   0 to 2, so the plain choice is kept.
6. **Distance.** For two descriptors, the distance of light field ``i`` of one
   to light field ``j`` of the other under a rotation ``g`` of the dodecahedron
   is the sum over the 10 views of the L1 distance between view ``v`` and view
   ``g(v)``; the LFD distance is the minimum over all light-field pairs and all
   60 rotations. The 60 view permutations are derived from the geometry
   (:func:`view_permutations`). The 60 sums of one light-field pair are a
   single matrix product of the flattened 10x10 image-distance table with a
   fixed 0/1 matrix (:func:`permutation_matrix`). :func:`pairwise` therefore
   computes, for each row of the upper triangle, one L1 table between all
   images of a shape and all images of the later shapes
   (:func:`scipy.spatial.distance.cdist`, which releases the GIL, so rows run
   in a thread per core), one matrix product and a minimum. The L1 table
   (``(n * 100)**2 / 2`` image pairs) is the cost that bounds the number of
   light fields.

The pieces live in their own modules, re-exported here: the camera geometry
(:mod:`fame.views.lfd_cameras`), the mesh checks, surface sampling and
silhouette rendering (:mod:`fame.views.lfd_silhouettes`), the image features
(:mod:`fame.views.lfd_features`) and the descriptor files
(:mod:`fame.views.lfd_files`); this module computes descriptors and their
distances.

:func:`fame.bench.bench_lfd` measures speed and retrieval quality on the
procedural library.
"""

from __future__ import annotations

import math
import os
import threading
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from ..errors import FameError
from .lfd_cameras import (LIGHT_FIELDS, ROTATIONS, VIEWS, _permutation_matrix64, camera_directions,
                          dodecahedron_rotations, dodecahedron_vertices, image_axes,
                          permutation_matrix, rotation_about_z, view_directions,
                          view_permutations)
from .lfd_features import (CONTOUR_BINS, FOURIER_COEFFICIENTS, FOURIER_WEIGHT, ZERNIKE_ORDER,
                           ZERNIKE_WEIGHT, boundary, contour_radii, feature_count, fourier_basis,
                           fourier_features, image_features, zernike_basis, zernike_features,
                           zernike_indices)
from .lfd_files import _check_descriptor, load_descriptor, save_descriptor
from .lfd_silhouettes import (RESOLUTION, SAMPLE_SPACING, mesh_triangles, normalise,
                              pixel_centres, projection_matrix, render_silhouettes,
                              silhouettes, surface_samples)

__all__ = [
    # camera geometry (lfd_cameras)
    "VIEWS", "LIGHT_FIELDS", "ROTATIONS", "rotation_about_z", "dodecahedron_vertices",
    "view_directions", "dodecahedron_rotations", "view_permutations", "permutation_matrix",
    "camera_directions", "image_axes",
    # silhouettes (lfd_silhouettes)
    "RESOLUTION", "SAMPLE_SPACING", "mesh_triangles", "normalise", "surface_samples",
    "projection_matrix", "render_silhouettes", "pixel_centres", "silhouettes",
    # image features (lfd_features)
    "ZERNIKE_ORDER", "CONTOUR_BINS", "FOURIER_COEFFICIENTS", "ZERNIKE_WEIGHT", "FOURIER_WEIGHT",
    "zernike_indices", "zernike_basis", "zernike_features", "boundary", "contour_radii",
    "fourier_basis", "fourier_features", "image_features", "feature_count",
    # descriptor files (lfd_files)
    "save_descriptor", "load_descriptor",
    # this module
    "descriptor", "distances_from", "distance", "pairwise", "precision_at_1",
    "descriptors_of_folder",
]

#: Descriptors compared with one query at a time (bounds the work buffers to ~40 MB a thread).
_OTHERS_BLOCK = 256


# --------------------------------------------------------------- descriptor ---


def descriptor(shape) -> np.ndarray:
    """The light field descriptor of a shape.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        Any shape; only ``vertices``, ``faces`` and ``id`` are used.

    Returns
    -------
    (LIGHT_FIELDS, 10, features) float32
        Feature vector of every view of every light field.

    Raises
    ------
    FameError
        If the mesh is empty, flat (zero height), collapsed to a point or degenerate.
    """
    images = silhouettes(shape)
    features = image_features(images.reshape(-1, RESOLUTION, RESOLUTION))
    return features.reshape(LIGHT_FIELDS, VIEWS, -1)


# ----------------------------------------------------------------- distance ---


class _Scratch(threading.local):
    """Per-thread work buffers, grown on demand and reused (fresh memory is slow to touch)."""

    def get(self, name: str, shape: tuple) -> np.ndarray:
        """A float64 array of ``shape`` backed by this thread's buffer ``name``."""
        size = math.prod(shape)
        buffer = getattr(self, name, None)
        if buffer is None or buffer.size < size:
            buffer = np.empty(size)
            setattr(self, name, buffer)
        return buffer[:size].reshape(shape)


_SCRATCH = _Scratch()


def _distances_from(query: np.ndarray, others: np.ndarray) -> np.ndarray:
    """LFD distances from one descriptor to each of several.

    Parameters
    ----------
    query : (L, 10, F) float
    others : (q, L, 10, F) float

    Returns
    -------
    (q,) float64
        For each other descriptor, the minimum over light-field pairs ``(i, j)``
        and rotations ``r`` of ``sum_v |query[i, v] - other[j, perm_r(v)]|_1``.
    """
    query = np.asarray(query, np.float64)
    others = np.asarray(others, np.float64)
    blocks = [_block_distances_from(query, others[s:s + _OTHERS_BLOCK])
              for s in range(0, len(others), _OTHERS_BLOCK)]
    return np.concatenate(blocks) if blocks else np.zeros(0)


def _block_distances_from(query: np.ndarray, others: np.ndarray) -> np.ndarray:
    """:func:`_distances_from` for one block of float64 descriptors (bounded memory)."""
    from scipy.spatial.distance import cdist

    q, lf, views, feat = others.shape
    table = _SCRATCH.get("table", (lf * views, q * lf * views))  # (i, v) x (other, j, w)
    cdist(query.reshape(-1, feat), others.reshape(-1, feat), "cityblock", out=table)
    grouped = _SCRATCH.get("grouped", (q, lf, lf, views, views))  # other, i, j, v, w
    np.copyto(grouped, table.reshape(lf, views, q, lf, views).transpose(2, 0, 3, 1, 4))
    sums = _SCRATCH.get("sums", (q * lf * lf, ROTATIONS))
    np.matmul(grouped.reshape(-1, views * views), _permutation_matrix64(), out=sums)
    return sums.reshape(q, -1).min(axis=1)


def _stack(descriptors) -> np.ndarray:
    """Check descriptors and stack them into ``(n, L, 10, F)`` float32."""
    arrays = [_check_descriptor(d) for d in descriptors]
    if arrays and any(a.shape != arrays[0].shape for a in arrays):
        raise FameError(f"descriptors differ in shape: {sorted({a.shape for a in arrays})}")
    return np.stack(arrays) if arrays else np.zeros((0, LIGHT_FIELDS, VIEWS, feature_count()), np.float32)


def distances_from(query, others) -> np.ndarray:
    """LFD distances from one descriptor to each of ``others`` (a list or a stacked array)."""
    others = others if isinstance(others, np.ndarray) and others.ndim == 4 else _stack(others)
    return _distances_from(_check_descriptor(query), others)


def distance(a, b) -> float:
    """LFD distance between two descriptors.

    The minimum, over all pairs of light fields and all 60 rotations of the
    dodecahedron, of the summed L1 distances between corresponding views.
    """
    pair = _stack([a, b])
    return float(_distances_from(pair[0], pair[1:])[0])


def _workers() -> int:
    """CPU cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def pairwise(descriptors) -> np.ndarray:
    """The symmetric matrix of LFD distances between descriptors.

    Row ``i`` of the upper triangle (descriptor ``i`` against ``i + 1, ...``)
    is one task; tasks run in a thread per core (the L1 table and the matrix
    product release the GIL) and the result is mirrored.

    Parameters
    ----------
    descriptors : sequence of (L, 10, F) arrays, or an (n, L, 10, F) array

    Returns
    -------
    (n, n) float32
        Exactly symmetric, zero diagonal.
    """
    d = _stack(list(descriptors)).astype(np.float64)
    n = len(d)
    upper = np.zeros((n, n))

    def row(i):
        upper[i, i + 1:] = _distances_from(d[i], d[i + 1:])

    with ThreadPoolExecutor(max_workers=_workers()) as pool:
        list(pool.map(row, range(n - 1)))
    return (upper + upper.T).astype(np.float32)


def precision_at_1(distance, labels) -> dict:
    """Retrieval check: the share of shapes whose nearest other shape has their label.

    Parameters
    ----------
    distance : (n, n) float
        Pairwise LFD distances.
    labels : sequence of str
        A label (category) per shape.

    Returns
    -------
    dict
        ``precision_at_1`` overall and ``by_label``.
    """
    d = np.asarray(distance, float) + np.diag(np.full(len(distance), np.inf))
    labels = np.asarray(labels)
    hits = labels[np.argmin(d, axis=1)] == labels if len(labels) > 1 else np.zeros(0, bool)
    return {"precision_at_1": round(float(hits.mean()), 4) if len(hits) else None,
            "by_label": {str(c): round(float(hits[labels == c].mean()), 4)
                         for c in sorted(set(labels.tolist()))} if len(hits) else {}}


def descriptors_of_folder(shape_dir, out_dir, log=None) -> list:
    """Write ``out_dir/ID.npy`` for every shape ``ID.json`` of a folder; return the paths."""
    from .render import shape_files
    from ..geometry.shape import load_shape

    written = []
    for path in shape_files(shape_dir):
        shape = load_shape(path)
        target = Path(out_dir) / f"{shape.id}.npy"
        save_descriptor(descriptor(shape), target)
        written.append(target)
    if log:
        log(f"{len(written)} descriptors in {out_dir}")
    return written
