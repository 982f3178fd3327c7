"""Features of the upright detector's six candidate up directions.

For each candidate of :data:`CANDIDATES` the shape (its
:func:`fame.importer.upright_geometry.surface_geometry`) is turned so that the
candidate points to +Z and described by the :data:`FEATURES` (see
:mod:`fame.importer.upright` for what each means): ground contact and static
stability (:func:`support_features`), mass distribution
(:func:`mass_features`, :func:`area_below`), views from above and below
(:func:`heightmap_features`), horizontal inner surfaces
(:func:`level_features`) and reflective symmetry
(:func:`symmetry_features`). :func:`feature_matrix` gives the six rows.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from .normalise import UP_ROTATIONS
from .upright_geometry import convex_polygon, polygon_area, signed_margin, surface_geometry

#: The candidate up directions, in the order of the feature rows.
CANDIDATES = ("z", "-z", "y", "-y", "x", "-x")

#: Names of the per-candidate features, in column order.
FEATURES = ("stability", "stability_rel", "stable", "support_ratio", "contact_fill",
            "contact_parts", "bottom_flat", "top_flat", "com_height", "low_mass", "high_mass",
            "height", "top_cover", "top_depth", "under_clearance", "well", "cave",
            "sym_vertical_max", "sym_vertical_min", "sym_horizontal", "inner_flat",
            "flat_levels")

#: Height of the ground band, as a share of the box diagonal.
CONTACT_BAND = 0.01

#: Cells per side of the footprint grid of the height maps.
GRID = 16

#: Share of the height in which ``low_mass`` and ``high_mass`` are counted.
MASS_BAND = 0.1


# --------------------------------------------------------------------------- features


def candidate_features(geom, axis: str) -> np.ndarray:
    """The features (:data:`FEATURES`) of one candidate up direction.

    Parameters
    ----------
    geom : types.SimpleNamespace
        From :func:`surface_geometry`.
    axis : str
        A key of :data:`UP_ROTATIONS`.
    """
    rot = UP_ROTATIONS[axis]
    v = geom.vertices @ rot.T
    lo, hi = v.min(axis=0), v.max(axis=0)
    width = np.sort(hi[:2] - lo[:2])
    frame = SimpleNamespace(lo=lo, hi=hi, height=max(hi[2] - lo[2], 1e-300), diag=geom.diagonal,
                            width=width,
                            footprint=max(width[0] * width[1], 1e-12 * geom.diagonal ** 2))
    tri = geom.triangles @ rot.T
    heights = tri[:, :, 2]
    values = {**support_features(geom, v, tri, rot @ geom.com, frame),
              **mass_features(heights, geom.areas, rot @ geom.com, frame),
              **heightmap_features(geom.samples @ rot.T, frame),
              **level_features(heights, geom.normals @ rot[2], geom.areas, frame),
              **symmetry_features(geom.symmetry, rot)}
    return np.array([values[name] for name in FEATURES])


def support_features(geom, v, tri, com, frame) -> dict:
    """Ground contact and static stability of one candidate (see the module docstring).

    Parameters
    ----------
    geom : types.SimpleNamespace
        From :func:`surface_geometry`.
    v, tri : numpy.ndarray
        Vertices and triangles turned to the candidate.
    com : numpy.ndarray
        Turned centre of mass.
    frame : types.SimpleNamespace
        ``lo``, ``hi``, ``height``, ``diag``, sorted footprint ``width`` and
        ``footprint`` (its area, at least ``1e-12 * diag ** 2``).
    """
    diag = frame.diag
    band = frame.lo[2] + CONTACT_BAND * diag
    ground = v[:, 2] <= band
    poly = convex_polygon(v[ground, :2])
    hull_area = polygon_area(poly)
    footprint = frame.footprint
    margin = signed_margin(com[:2], poly)
    bottom = projected_area(tri[(tri[:, :, 2] <= band).all(axis=1)])
    top = projected_area(tri[(tri[:, :, 2] >= frame.hi[2] - CONTACT_BAND * diag).all(axis=1)])
    return {"stability": margin / diag,
            "stability_rel": max(margin / max(frame.width[0] / 2, 1e-12 * diag), -1.0),
            "stable": float(margin > 0),
            "support_ratio": min(hull_area / footprint, 1.0),
            "contact_fill": min(bottom / hull_area, 1.0) if hull_area > 1e-9 * diag ** 2 else 0.0,
            "contact_parts": len(np.unique(geom.vertex_part[ground])) / geom.parts,
            "bottom_flat": min(bottom / footprint, 1.0),
            "top_flat": min(top / footprint, 1.0)}


def projected_area(tri) -> float:
    """Total area of triangles ``(f, 3, 3)`` seen from above."""
    d1, d2 = tri[:, 1, :2] - tri[:, 0, :2], tri[:, 2, :2] - tri[:, 0, :2]
    return float(0.5 * np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]).sum())


def mass_features(heights, areas, com, frame) -> dict:
    """Height of the centre of mass and the surface's share near the bottom and the top.

    Parameters
    ----------
    heights : numpy.ndarray
        ``(f, 3)`` heights of the triangles' corners under the candidate.
    areas : numpy.ndarray
        Triangle areas.
    com : numpy.ndarray
        Turned centre of mass.
    frame : types.SimpleNamespace
        See :func:`support_features`.
    """
    low = frame.lo[2] + MASS_BAND * frame.height
    high = frame.hi[2] - MASS_BAND * frame.height
    total = areas.sum()
    return {"com_height": (com[2] - frame.lo[2]) / frame.height,
            "low_mass": float(area_below(heights, areas, low) / total),
            "high_mass": float(1 - area_below(heights, areas, high, strict=True) / total),
            "height": frame.height / frame.diag}


def area_below(heights, areas, level: float, strict: bool = False) -> float:
    """Exact surface area below the height ``level``.

    The height of a uniform point of a triangle with sorted corner heights
    ``a <= b <= c`` has the distribution function ``(t - a)^2 / ((b - a)(c - a))``
    on ``[a, b]`` and ``1 - (c - t)^2 / ((c - b)(c - a))`` on ``[b, c]``.

    Parameters
    ----------
    heights : numpy.ndarray
        ``(f, 3)`` corner heights.
    areas : numpy.ndarray
        Triangle areas.
    level : float
    strict : bool
        Count a horizontal triangle lying exactly at ``level`` as above it
        (``False``: as below).
    """
    a, b, c = np.sort(heights, axis=1).T
    t = level
    safe = lambda d: np.where(d > 0, d, 1.0)  # noqa: E731
    rising = (t - a) ** 2 / safe((b - a) * (c - a))
    falling = 1 - (c - t) ** 2 / safe((c - b) * (c - a))
    share = np.where(t < b, rising, falling)
    share = np.where(t <= a, 0.0, np.where(t >= c, 1.0, share))
    flat = c <= a
    share = np.where(flat, (t > a) | ((t == a) & (not strict)), share)
    return float((share * areas).sum())


#: A triangle is horizontal when its unit normal's vertical part exceeds this.
HORIZONTAL = 0.95

#: Height slices in which ``flat_levels`` looks for horizontal surfaces.
LEVEL_SLICES = 20

#: Least horizontal area of a level, as a share of the footprint.
LEVEL_AREA = 0.05

#: Levels at which ``flat_levels`` saturates.
LEVEL_CAP = 8


def level_features(heights, normal_z, areas, frame) -> dict:
    """Horizontal surfaces inside the shape's height: shelves, seats, inner boards.

    Parameters
    ----------
    heights : numpy.ndarray
        ``(f, 3)`` heights of the triangles' corners under the candidate.
    normal_z : numpy.ndarray
        Vertical part of the triangles' unit normals under the candidate.
    areas : numpy.ndarray
        Triangle areas.
    frame : types.SimpleNamespace
        See :func:`support_features`.

    Returns
    -------
    dict
        ``inner_flat``, the area of horizontal triangles (:data:`HORIZONTAL`)
        whose centre lies between the lowest and the highest
        :data:`MASS_BAND` of the height, over the footprint area, over 4 and
        at most 1; ``flat_levels``, the number of separate runs of the
        :data:`LEVEL_SLICES` height slices holding such area of at least
        :data:`LEVEL_AREA` of the footprint, over :data:`LEVEL_CAP` and at
        most 1. An upright bookcase has several levels; on its side its
        boards stand vertical and it has none.
    """
    footprint = frame.footprint
    h = (heights.mean(axis=1) - frame.lo[2]) / frame.height
    inner = (np.abs(normal_z) > HORIZONTAL) & (h > MASS_BAND) & (h < 1 - MASS_BAND)
    slices = np.bincount(np.minimum((h[inner] * LEVEL_SLICES).astype(int), LEVEL_SLICES - 1),
                         areas[inner], minlength=LEVEL_SLICES) / footprint
    full = np.r_[False, slices >= LEVEL_AREA]
    runs = int(np.sum(full[1:] & ~full[:-1]))
    return {"inner_flat": min(float(areas[inner].sum()) / footprint / 4, 1.0),
            "flat_levels": min(runs / LEVEL_CAP, 1.0)}


def heightmap_features(samples, frame) -> dict:
    """What the shape shows from above and from below, on a footprint grid.

    The footprint is cut into :data:`GRID` x :data:`GRID` cells; ``upper`` is
    the highest and ``lower`` the lowest sample of each cell, as a share of
    the height (an empty cell shows the ground: upper 0, lower 1).

    Returns
    -------
    dict
        ``top_cover`` (share of cells whose upper envelope is in the top tenth),
        ``top_depth`` (mean depth of the upper envelope below the top, over
        occupied cells), ``under_clearance`` (mean height of the lower
        envelope over occupied cells), ``well`` (share of cells whose upper
        envelope is below half the height, enclosed in the four grid
        directions by cells in the top tenth: a container's opening) and
        ``cave`` (the same from below: cells whose lower envelope is above half
        the height enclosed by cells in the bottom tenth).
    """
    span = np.maximum(frame.hi[:2] - frame.lo[:2], 1e-12 * frame.diag)
    cell = np.clip(((samples[:, :2] - frame.lo[:2]) / span * GRID).astype(int), 0, GRID - 1)
    flat = cell[:, 0] * GRID + cell[:, 1]
    z = (samples[:, 2] - frame.lo[2]) / frame.height
    upper, lower = np.full(GRID * GRID, -np.inf), np.full(GRID * GRID, np.inf)
    np.maximum.at(upper, flat, z)
    np.minimum.at(lower, flat, z)
    occupied = np.isfinite(upper)
    upper, lower = np.where(occupied, upper, 0.0), np.where(occupied, lower, 1.0)
    upper, lower = upper.reshape(GRID, GRID), lower.reshape(GRID, GRID)
    occupied = occupied.reshape(GRID, GRID)
    return {"top_cover": float(np.mean(upper >= 1 - MASS_BAND)),
            "top_depth": float(np.mean(1 - upper[occupied])),
            "under_clearance": float(np.mean(lower[occupied])),
            "well": float(np.mean(enclosed(upper >= 1 - MASS_BAND) & (upper < 0.5))),
            "cave": float(np.mean(enclosed(lower <= MASS_BAND) & (lower > 0.5)))}


def enclosed(walls) -> np.ndarray:
    """Cells of a boolean grid with a wall cell on their row and column on both sides."""
    def before(a, axis):
        return np.maximum.accumulate(a, axis=axis)

    def after(a, axis):
        return np.flip(np.maximum.accumulate(np.flip(a, axis), axis=axis), axis)

    return before(walls, 0) & after(walls, 0) & before(walls, 1) & after(walls, 1)


def symmetry_features(symmetry, rot) -> dict:
    """Mirror symmetry about the two vertical planes and the horizontal one.

    Parameters
    ----------
    symmetry : list of float
        Symmetry about the planes across source x, y and z.
    rot : numpy.ndarray
        The candidate's rotation.
    """
    up = int(np.argmax(np.abs(rot[2])))
    vertical = sorted(symmetry[i] for i in range(3) if i != up)
    return {"sym_vertical_max": vertical[1], "sym_vertical_min": vertical[0],
            "sym_horizontal": symmetry[up]}


def feature_matrix(meshes, path=None) -> np.ndarray:
    """Features of the six candidates, ``(6, len(FEATURES))``, rows in :data:`CANDIDATES` order.

    Raises
    ------
    FameError
        For a degenerate shape (see :func:`surface_geometry`).
    """
    geom = surface_geometry(meshes, path)
    return np.stack([candidate_features(geom, c) for c in CANDIDATES])
