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

Modules
-------
This module holds the detector's entry points (:func:`detect_up`,
:func:`turned`, :func:`choose_up_axis`); its pieces live beside it and are
re-exported here: :mod:`fame.importer.upright_geometry` (surface geometry,
samples, symmetry and the support polygon), :mod:`fame.importer.upright_features`
(the candidates' features) and :mod:`fame.importer.upright_model` (the
learned weights and the scores).
"""

from __future__ import annotations

import numpy as np

from .normalise import UP_ROTATIONS
from .upright_features import (CANDIDATES, CONTACT_BAND, FEATURES, GRID, HORIZONTAL, LEVEL_AREA,
                               LEVEL_CAP, LEVEL_SLICES, MASS_BAND, area_below, candidate_features,
                               enclosed, feature_matrix, heightmap_features, level_features,
                               mass_features, projected_area, support_features, symmetry_features)
from .upright_geometry import (FLAT_TOLERANCE, SAMPLES, SYMMETRY_SAMPLES, check_not_flat,
                               convex_polygon, mirror_symmetry, polygon_area, sample_surface,
                               segment_distance, signed_margin, surface_geometry)
from .upright_model import (WEIGHTS_FILE, candidate_scores, expand, load_weights, model_inputs,
                            softmax)

__all__ = ["KEEP_BELOW", "AUTO", "detect_up", "turned", "choose_up_axis", "CANDIDATES", "FEATURES",
           "CONTACT_BAND", "GRID", "MASS_BAND", "HORIZONTAL", "LEVEL_SLICES", "LEVEL_AREA",
           "LEVEL_CAP", "candidate_features", "support_features", "projected_area",
           "mass_features", "area_below", "level_features", "heightmap_features", "enclosed",
           "symmetry_features", "feature_matrix", "SAMPLES", "SYMMETRY_SAMPLES", "FLAT_TOLERANCE",
           "surface_geometry", "check_not_flat", "sample_surface", "mirror_symmetry",
           "convex_polygon", "polygon_area", "segment_distance", "signed_margin", "WEIGHTS_FILE",
           "load_weights", "softmax", "expand", "model_inputs", "candidate_scores"]

#: Below this confidence the importer keeps the source orientation (z).
KEEP_BELOW = 0.6

#: The ``up_axis`` value that asks for detection.
AUTO = "auto"


# --------------------------------------------------------------------------- detector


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
