"""Upright orientation of an imported shape: which axis-aligned direction is up.

In the spirit of Fu et al. 2008, *Upright orientation of man-made objects*
(SIGGRAPH), each of the six axis-aligned candidate up directions (the keys of
:data:`fame.importer.normalise.UP_ROTATIONS`) is described by geometric
features of the shape turned so that the candidate points to +Z, a model
learned on procedural library shapes scores each candidate, and the softmax
of the six scores gives their probabilities. :func:`detect_up` returns the
winner, its probability (the confidence) and every candidate's probability;
:func:`choose_up_axis` is the importer's rule.

Features
--------
Computed on the concatenated part meshes in source units, every length
relative to the bounding-box diagonal ``D``; the centre of mass is the
area-weighted centroid of the surface; :data:`SAMPLES` area-weighted surface
samples are drawn with a fixed seed. For a candidate, the **ground** is the
band of vertices within :data:`CONTACT_BAND` ``* D`` of the lowest one, the
**support polygon** the 2D convex hull of the ground vertices, and the
**footprint** the bounding-box rectangle seen from above.

* static stability: ``stability``, the signed distance from the centre of
  mass (seen from above) to the support polygon's boundary, positive inside,
  over ``D``; ``stability_rel``, the same over half the footprint's smaller
  side (at most 1, clipped below at -1); ``stable``, whether it is inside;
* ground contact: ``support_ratio``, support polygon area over footprint
  area; ``contact_fill``, area of the ground-lying triangles over the support
  polygon's (small for legs spread wide, near 1 for a flat slab);
  ``contact_parts``, share of the parts that touch the ground;
  ``bottom_flat`` and ``top_flat``, area of the triangles lying in the
  lowest and in the highest band over the footprint area;
* mass distribution: ``com_height``, height of the centre of mass over the
  shape's height; ``low_mass`` and ``high_mass``, share of the surface area
  in the lowest and the highest tenth of the height (exact); ``height``, the
  shape's height over ``D``;
* views from above and below (:func:`heightmap_features`, on a
  :data:`GRID` x :data:`GRID` footprint grid): ``top_cover``, ``top_depth``,
  ``under_clearance``, ``well`` (a container's opening facing up) and
  ``cave`` (facing down);
* horizontal surfaces inside the height, such as shelves and seats
  (:func:`level_features`): ``inner_flat`` and ``flat_levels``;
* reflective symmetry (:func:`mirror_symmetry`): ``sym_vertical_max`` and
  ``sym_vertical_min`` about the two vertical planes through the box centre
  (the better and the worse), ``sym_horizontal`` about the horizontal one.

Every feature is invariant under quarter turns about the vertical axis and
under exchanging the horizontal axes, so that a shape turned to any of the six
ups gives the same six feature rows in another order, hence the same answer.

Model and confidence
--------------------
A candidate's score is linear in its standardised features and their pairwise
products (:func:`expand`); the weights are fitted by
:mod:`fame.importer.upright_fit` (``fame eval upright --fit``) on **library
seed 0** shapes only, each turned to each of the six ups, by a conditional
(softmax) logistic regression whose penalty is chosen by cross-validation on
those shapes, and stored in :data:`WEIGHTS_FILE` (``upright_weights.json``
beside this module, with the feature names, the fit's seed and count and its
accuracy). The **confidence** is the softmax probability of the winner. Below
:data:`KEEP_BELOW` the importer keeps the source orientation (z up) and warns:
a cube or a sphere gives about 1/6 (six equal candidates), a flat plate at
most 1/2 (up and down alike). The threshold was set from these ties, above
1/2, and checked on library shapes of seeds 0 and 1
(:func:`fame.evaluate.eval_upright` reports the share of cases below it). No
weight or threshold was fitted or chosen on the IKEA models. One pair of
features was added after seeing which of them failed: ``inner_flat`` and
``flat_levels`` came from IKEA bookcases found lying on their sides, so the
IKEA figure measured after that is not blind to the IKEA set (the weights are
still fitted on library shapes alone).

Degenerate input
----------------
A shape whose points all lie on a plane or a line (e.g. a single flat quad)
has no upright orientation: :func:`detect_up` raises a :class:`FameError`
naming the file.
"""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from ..errors import FameError
from .normalise import UP_ROTATIONS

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

#: Number of area-weighted surface samples of the height maps (drawn with a fixed seed).
SAMPLES = 16384

#: Number of those samples (the first ones) that measure symmetry.
SYMMETRY_SAMPLES = 4096

#: Cells per side of the footprint grid of the height maps.
GRID = 16

#: Share of the height in which ``low_mass`` and ``high_mass`` are counted.
MASS_BAND = 0.1

#: Below this confidence the importer keeps the source orientation (z).
KEEP_BELOW = 0.6

#: The ``up_axis`` value that asks for detection.
AUTO = "auto"

#: Relative size of the smallest singular value of a degenerate point set.
FLAT_TOLERANCE = 1e-6

#: The committed weights file.
WEIGHTS_FILE = Path(__file__).with_name("upright_weights.json")


# --------------------------------------------------------------------------- geometry


def surface_geometry(meshes, path=None) -> SimpleNamespace:
    """Gather what the features need from the part meshes.

    Parameters
    ----------
    meshes : list of trimesh.Trimesh
        Part meshes in source coordinates.
    path : str or os.PathLike, optional
        File named in errors.

    Returns
    -------
    types.SimpleNamespace
        ``vertices`` (n, 3), ``vertex_part`` (n,), ``triangles`` (f, 3, 3),
        ``areas`` (f,), ``samples`` (SAMPLES, 3), ``parts`` (count),
        ``diagonal``, ``centre`` (box centre), ``com`` (area-weighted centroid)
        and ``symmetry`` (mirror symmetry about the planes through the centre
        across source x, y and z; see :func:`mirror_symmetry`).

    Raises
    ------
    FameError
        If there are no triangles or all points lie on a plane or a line.
    """
    vertices = [np.asarray(m.vertices, dtype=float) for m in meshes]
    triangles = [v[np.asarray(m.faces)] for v, m in zip(vertices, meshes) if len(m.faces)]
    if not triangles:
        raise FameError("no triangles to find the upright orientation from", path)
    allv = np.concatenate(vertices)
    check_not_flat(allv, path)
    tri = np.concatenate(triangles)
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    areas = 0.5 * np.linalg.norm(cross, axis=1)
    lo, hi = allv.min(axis=0), allv.max(axis=0)
    samples = sample_surface(tri, areas)
    reference = sample_surface(tri, areas, SYMMETRY_SAMPLES, seed=1)
    diagonal, centre = float(np.linalg.norm(hi - lo)), (lo + hi) / 2
    return SimpleNamespace(
        vertices=allv, vertex_part=np.repeat(np.arange(len(vertices)), [len(v) for v in vertices]),
        triangles=tri, areas=areas, normals=cross / np.maximum(2 * areas, 1e-300)[:, None],
        samples=samples, parts=len(meshes), diagonal=diagonal,
        centre=centre, com=(areas[:, None] * tri.mean(axis=1)).sum(axis=0) / areas.sum(),
        symmetry=[mirror_symmetry(samples[:SYMMETRY_SAMPLES], reference, centre, i)
                  for i in range(3)])


def check_not_flat(points, path=None) -> None:
    """Raise if ``points`` lie on a plane or a line (a degenerate convex hull).

    Raises
    ------
    FameError
        Naming ``path``, when the smallest spread of the points is below
        :data:`FLAT_TOLERANCE` of the largest.
    """
    centred = points - points.mean(axis=0)
    spread = np.linalg.svd(centred, compute_uv=False) if len(points) >= 3 else np.zeros(3)
    if len(spread) < 3 or spread[0] <= 0 or spread[2] <= FLAT_TOLERANCE * spread[0]:
        kind = "a line or a point" if len(spread) < 2 or spread[1] <= FLAT_TOLERANCE * \
            max(spread[0], 1e-300) else "a plane"
        raise FameError(f"all points of the shape lie on {kind} (degenerate convex hull): no "
                        "upright orientation can be found; give the up axis (--up or "
                        "up_axis) or a solid model", path)


def sample_surface(triangles, areas, count: int = SAMPLES, seed: int = 0) -> np.ndarray:
    """Area-weighted surface samples, drawn with a fixed seed.

    The draw depends only on the triangle order and areas, so a rotated mesh
    gives the rotated samples.
    """
    rng = np.random.default_rng(seed)
    faces = rng.choice(len(areas), size=count, p=areas / areas.sum())
    u, v = rng.random((2, count))
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    t = triangles[faces]
    return t[:, 0] + u[:, None] * (t[:, 1] - t[:, 0]) + v[:, None] * (t[:, 2] - t[:, 0])


def mirror_symmetry(points, reference, centre, axis: int) -> float:
    """Symmetry of the surface about the plane ``x[axis] = centre[axis]``, in [0, 1].

    The mean distance from a mirrored sample to the nearest sample, compared
    with the same distance for a second, independent sample set
    (``reference``), which is what an exactly symmetric surface gives:
    ``min(1, reference distance / mirrored distance)``.
    """
    from scipy.spatial import cKDTree

    tree = cKDTree(points)
    mirrored = points.copy()
    mirrored[:, axis] = 2 * centre[axis] - mirrored[:, axis]
    base = tree.query(reference)[0].mean()
    dist = tree.query(mirrored)[0].mean()
    return float(min(1.0, base / dist)) if dist > 0 else 1.0


# --------------------------------------------------------------------------- support


def convex_polygon(points2d):
    """Return the 2D convex hull of ``points2d`` as ``(m, 2)`` corners, CCW.

    Degenerate sets give one point (``m = 1``) or the two ends of a segment
    (``m = 2``).
    """
    pts = np.unique(np.round(points2d, 12), axis=0)
    if len(pts) >= 3:
        from scipy.spatial import ConvexHull, QhullError

        try:
            return pts[ConvexHull(pts).vertices]
        except QhullError:
            pass
    if len(pts) == 1:
        return pts
    _, _, vt = np.linalg.svd(pts - pts.mean(axis=0))
    t = (pts - pts.mean(axis=0)) @ vt[0]
    return pts[[int(np.argmin(t)), int(np.argmax(t))]]


def polygon_area(poly) -> float:
    """Area of a convex polygon (0 for a point or a segment)."""
    if len(poly) < 3:
        return 0.0
    x, y = poly[:, 0], poly[:, 1]
    return float(0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def segment_distance(p, a, b) -> float:
    """Distance from point ``p`` to the segment ``ab``."""
    ab = b - a
    t = 0.0 if not ab.any() else float(np.clip(np.dot(p - a, ab) / np.dot(ab, ab), 0, 1))
    return float(np.linalg.norm(p - (a + t * ab)))


def signed_margin(p, poly) -> float:
    """Signed distance from ``p`` to the boundary of a convex polygon, positive inside.

    For a point or segment "polygon" it is minus the distance to it.
    """
    m = len(poly)
    edges = [(poly[i], poly[(i + 1) % m]) for i in range(m)] if m >= 2 else [(poly[0], poly[0])]
    outside = min(segment_distance(p, a, b) for a, b in edges)
    if m < 3:
        return -outside
    e = np.roll(poly, -1, axis=0) - poly
    cross = e[:, 0] * (p[1] - poly[:, 1]) - e[:, 1] * (p[0] - poly[:, 0])
    return outside if np.all(cross >= 0) else -outside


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


# --------------------------------------------------------------------------- model


@lru_cache(maxsize=4)
def _read_weights(path: str) -> dict:
    return json.loads(Path(path).read_text())


def load_weights(path=None) -> dict:
    """Read the fitted weights (default :data:`WEIGHTS_FILE`).

    Raises
    ------
    FameError
        If the file is absent or its feature names differ from :data:`FEATURES`.
    """
    path = Path(path) if path is not None else WEIGHTS_FILE
    if not path.exists():
        raise FameError("upright weights not found; run `fame eval upright --fit`", path)
    data = _read_weights(str(path.resolve()))
    if tuple(data.get("features", ())) != FEATURES:
        raise FameError("upright weights were fitted on other features; run "
                        "`fame eval upright --fit`", path, "features")
    return data


def softmax(scores) -> np.ndarray:
    """Softmax over the last axis."""
    e = np.exp(scores - scores.max(axis=-1, keepdims=True))
    return e / e.sum(axis=-1, keepdims=True)


def expand(z) -> np.ndarray:
    """Model terms of standardised features: the features and their pairwise products.

    Parameters
    ----------
    z : numpy.ndarray
        ``(..., k)`` standardised features.

    Returns
    -------
    numpy.ndarray
        ``(..., k + k (k + 1) / 2)``: ``z`` then ``z_i z_j`` for ``i <= j``.
    """
    i, j = np.triu_indices(z.shape[-1])
    return np.concatenate([z, z[..., i] * z[..., j]], axis=-1)


def model_inputs(features, weights: dict) -> np.ndarray:
    """Standardised model terms of feature rows under fitted ``weights``.

    Features are clipped to their training range (``low``, ``high``), so
    that a shape unlike the training shapes is not scored by extrapolated
    products, standardised (``mean``, ``scale``), expanded (:func:`expand`)
    and the terms standardised again (``term_mean``, ``term_scale``).
    """
    features = np.clip(features, weights["low"], weights["high"])
    z = (features - np.asarray(weights["mean"])) / np.asarray(weights["scale"])
    return (expand(z) - np.asarray(weights["term_mean"])) / np.asarray(weights["term_scale"])


def candidate_scores(features, weights: dict) -> np.ndarray:
    """Linear scores of the model terms of feature rows (``weights["weights"]``)."""
    return model_inputs(features, weights) @ np.asarray(weights["weights"])


def detect_up(meshes, weights=None, path=None) -> dict:
    """Find the up axis of part meshes given in source coordinates.

    Parameters
    ----------
    meshes : list of trimesh.Trimesh
        The parts, in source coordinates.
    weights : dict, optional
        Fitted weights (default :func:`load_weights`).
    path : str or os.PathLike, optional
        File named in errors.

    Returns
    -------
    dict
        ``up_axis`` (a key of :data:`UP_ROTATIONS`), ``confidence`` (the
        winner's probability, in [0, 1]) and ``scores`` (every candidate's
        probability, by axis).

    Raises
    ------
    FameError
        If the shape is flat or a line (degenerate convex hull).
    """
    weights = load_weights() if weights is None else weights
    prob = softmax(candidate_scores(feature_matrix(meshes, path), weights))
    best = int(np.argmax(prob))
    return {"up_axis": CANDIDATES[best], "confidence": float(prob[best]),
            "scores": {c: float(p) for c, p in zip(CANDIDATES, prob)}}


def turned(meshes, axis: str) -> list:
    """The meshes turned so that their +Z points along ``axis``.

    The inverse of the importer's rotation: a +Z-up shape turned to ``axis``
    has the true up axis ``axis``.
    """
    import trimesh

    rot = UP_ROTATIONS[axis]
    return [trimesh.Trimesh(np.asarray(m.vertices) @ rot, np.asarray(m.faces), process=False)
            for m in meshes]


# --------------------------------------------------------------------------- importer


def choose_up_axis(argument, manifest_axis, meshes, path=None, warn=None) -> dict:
    """The importer's up axis: given, else detected, else kept.

    Parameters
    ----------
    argument : str or None
        The ``up_axis`` argument (``fame import --up``); ``auto`` detects.
    manifest_axis : str or None
        The manifest's ``up_axis``; ``auto`` detects.
    meshes : list of trimesh.Trimesh
        Cleaned part meshes in source coordinates.
    path : str or os.PathLike, optional
        The source, named in errors and in the warning.
    warn : callable, optional
        Called with the warning line when the source orientation is kept
        (default: print it to stderr).

    Returns
    -------
    dict
        ``up_axis`` and ``up_source``: ``"argument"`` or ``"manifest"`` when
        given; ``"detected"`` when detected with confidence at least
        :data:`KEEP_BELOW`; ``"kept"`` (``up_axis`` z) below it. Detections
        add ``up_confidence`` and ``up_scores`` (every candidate's
        probability).

    Raises
    ------
    FameError
        For a bad axis, or a flat shape when the axis is detected.
    """
    from .normalise import parse_up_axis

    for given, source in ((argument, "argument"), (manifest_axis, "manifest")):
        if given is not None:
            if str(given).strip().lower() == AUTO:
                break
            return {"up_axis": parse_up_axis(given), "up_source": source}
    found = detect_up(meshes, path=path)
    record = {"up_confidence": round(found["confidence"], 4),
              "up_scores": {c: round(p, 4) for c, p in found["scores"].items()}}
    if found["confidence"] >= KEEP_BELOW:
        return {"up_axis": found["up_axis"], "up_source": "detected", **record}
    line = (f"fame: warning: {path}: upright orientation unclear (best {found['up_axis']} at "
            f"confidence {found['confidence']:.2f} < {KEEP_BELOW}); kept the source "
            "orientation (z up); give --up or up_axis to choose")
    if warn is None:
        import sys

        print(line, file=sys.stderr)
    else:
        warn(line)
    return {"up_axis": "z", "up_source": "kept", **record}
