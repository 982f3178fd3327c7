"""Partial test shapes: standard shapes with random parts removed (seed section 6.2).

A shape's removable units (:func:`fame.functionality.search_space.shape_units`)
are its symmetry groups (all the parts sharing a
symmetry, such as four legs or two arms) and its parts without symmetry. A
partial shape drops between 1 and :data:`MAX_REMOVED` units at random, never
all of them, so a chair may lose its back, its arms or its legs.
"""

from __future__ import annotations

import numpy as np

#: Most units a partial shape loses.
MAX_REMOVED = 2


def partial_shape(shape, seed: int, max_removed: int = MAX_REMOVED, shape_id=None):
    """``shape`` with 1 to ``max_removed`` random units removed (the same for the same seed).

    The partial shape's id is ``shape_id``, by default ``ID_partial``;
    ``meta.removed`` lists the removed part ids. A shape of one unit is
    returned whole.
    """
    from ..functionality.search_space import shape_units

    rng = np.random.default_rng(seed)
    units = shape_units(shape)
    count = int(rng.integers(1, min(max_removed, len(units) - 1) + 1)) if len(units) > 1 else 0
    drop = {pid for i in rng.choice(len(units), size=count, replace=False) for pid in units[i]}
    kept = [pid for pid in shape.part_ids if pid not in drop]
    part = shape.subset(kept, shape_id=shape_id or f"{shape.id}_partial")
    part.meta = {**part.meta, "removed": sorted(drop), "source": shape.id}
    return part


def partial_copies(shapes, copies: int, seed: int, max_removed: int = MAX_REMOVED) -> list:
    """``copies`` partial shapes of each of ``shapes``, ids ``ID_partialK``.

    Copy ``k`` of shape ``i`` loses its parts with seed ``seed + k * 100000 + i``,
    so every copy differs; the list is ordered copy by copy.
    """
    return [partial_shape(s, seed + k * 100000 + i, max_removed, f"{s.id}_partial{k}")
            for k in range(copies) for i, s in enumerate(shapes)]


#: Elevation range of a single view's camera, in degrees above the floor.
VIEW_ELEVATION = (10.0, 60.0)
#: A single view's camera distance, in radii of the shape's bounding sphere.
VIEW_DISTANCE = 2.5
#: Surface points sampled per kept point of a single view, before the hidden ones go.
VIEW_OVERSAMPLE = 4


def view_camera(shape, seed: int) -> np.ndarray:
    """A camera position around ``shape``: any azimuth, 10 to 60 degrees up, 2.5 radii away.

    The same seed gives the same camera.
    """
    rng = np.random.default_rng(seed)
    lo, hi = shape.vertices.min(0), shape.vertices.max(0)
    centre, radius = (lo + hi) / 2, float(np.linalg.norm(hi - lo)) / 2
    azimuth = rng.uniform(0, 2 * np.pi)
    elevation = np.radians(rng.uniform(*VIEW_ELEVATION))
    direction = np.array([np.cos(elevation) * np.cos(azimuth),
                          np.cos(elevation) * np.sin(azimuth), np.sin(elevation)])
    return centre + VIEW_DISTANCE * radius * direction


def visible_from(shape, points, camera) -> np.ndarray:
    """Which surface ``points`` of ``shape`` a camera at ``camera`` sees (a boolean mask).

    A point is seen when the ray from the camera towards it first meets the
    shape's surface at the point itself (within 0.1% of the shape's size),
    not in front of it. The rays meet every triangle at once (Möller and
    Trumbore's test), in blocks of rays that keep memory to about 50 MB.
    """
    v, f = np.asarray(shape.vertices, float), np.asarray(shape.faces)
    a, e1, e2 = v[f[:, 0]], v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]
    origin = np.asarray(camera, float)
    rays = np.asarray(points, float) - origin
    dist = np.linalg.norm(rays, axis=1)
    rays /= dist[:, None]
    to_origin = origin - a
    q = np.cross(to_origin, e1)
    along = np.einsum("fk,fk->f", e2, q)
    first = np.empty(len(rays))
    block = max(1, 2_000_000 // max(len(f), 1))
    with np.errstate(divide="ignore", invalid="ignore"):
        for s in range(0, len(rays), block):
            d = rays[s:s + block]
            p = np.cross(d[:, None, :], e2[None])
            inv = 1.0 / np.einsum("rfk,fk->rf", p, e1)
            u = np.einsum("rfk,fk->rf", p, to_origin) * inv
            w = np.einsum("rk,fk->rf", d, q) * inv
            t = along[None] * inv
            hit = np.isfinite(inv) & (u >= 0) & (w >= 0) & (u + w <= 1) & (t > 0)
            first[s:s + block] = np.where(hit, t, np.inf).min(axis=1)
    tolerance = 1e-3 * float(np.linalg.norm(np.ptp(v, axis=0)))
    return first >= dist - tolerance


def view_cloud(shape, category: str, count: int, seed: int):
    """What one camera sees of ``shape``: ``count`` visible points and their classes.

    :data:`VIEW_OVERSAMPLE` times ``count`` points are sampled over the whole
    shape (every part gets some), the ones hidden from the camera of
    :func:`view_camera` are removed, and ``count`` of the visible ones are
    kept (drawn again when fewer are visible).

    Returns
    -------
    points : (count, 3) float32
    labels : (count,) int16
    seen : float
        The share of the sampled points the camera sees.
    """
    from .clouds import shape_cloud

    points, labels = shape_cloud(shape, category, VIEW_OVERSAMPLE * count, seed)
    seen = visible_from(shape, points, view_camera(shape, seed))
    index = np.flatnonzero(seen) if seen.any() else np.arange(len(points))
    rng = np.random.default_rng(seed)
    keep = rng.choice(index, size=count, replace=len(index) < count)
    return points[keep], labels[keep], float(seen.mean())


def view_cloud_set(shapes, category: str, count: int, seed: int, suffix: str = "_view") -> dict:
    """The single-view cloud set of ``shapes``: ids ``ID`` + ``suffix``, shape ``i`` seen
    with seed ``seed + i`` (:func:`view_cloud`); ``seen`` holds each shape's visible share."""
    from .classes import class_names

    clouds = [view_cloud(s, category, count, seed + i) for i, s in enumerate(shapes)]
    return {"points": np.stack([c[0] for c in clouds]),
            "labels": np.stack([c[1] for c in clouds]),
            "label_names": np.array(class_names(category)),
            "shape_ids": np.array([f"{s.id}{suffix}" for s in shapes]),
            "category": np.array(category),
            "seen": np.array([round(c[2], 4) for c in clouds])}
