"""Symmetric copies among the parts.

Parts with the same number of triangles whose sorted bounding-box extents
(after normalisation) each agree within :data:`SYMMETRY_TOLERANCE` (2 %) of the
larger one are taken for symmetric copies and share a symmetry group
``"sym0"``, ``"sym1"``, ... (numbered in part order); other parts have
``symmetry = None``.
"""

from __future__ import annotations

import numpy as np


#: Relative tolerance on the sorted box extents of symmetric copies.
SYMMETRY_TOLERANCE = 0.02


def symmetry_groups(meshes, tol: float = SYMMETRY_TOLERANCE) -> list:
    """Find simple symmetric copies among the parts.

    Two parts are copies when they have the same number of triangles and each
    of their sorted bounding-box extents agrees within ``tol`` of the larger
    one (or within 1e-9, for flat parts). Each part joins the first group whose
    first member it matches.

    Parameters
    ----------
    meshes : list of trimesh.Trimesh
        Normalised part meshes.
    tol : float
        Relative tolerance on the extents.

    Returns
    -------
    list of str or None
        ``"sym0"``, ``"sym1"``, ... for parts with at least one copy, numbered
        in part order; ``None`` for the others.
    """
    keys = [(len(m.faces), np.sort(np.ptp(np.asarray(m.vertices), axis=0))) for m in meshes]
    groups = []
    for i, (count, ext) in enumerate(keys):
        for group in groups:
            c0, e0 = keys[group[0]]
            if count == c0 and np.all(np.abs(ext - e0) <= tol * np.maximum(ext, e0) + 1e-9):
                group.append(i)
                break
        else:
            groups.append([i])
    out = [None] * len(meshes)
    copies = [g for g in groups if len(g) > 1]
    for k, group in enumerate(copies):
        for i in group:
            out[i] = f"sym{k}"
    return out
