"""Simulated interaction scenes of training shapes: functional patches and spaces.

Hu et al. learn from scenes in which an object is used: a person sits on the
chair, books stand on the shelf, a hand holds the cart's handle, the floor
carries the legs. We simulate those interactions on each labelled training
shape. Every interaction has a *type* (the functionality label it serves, which
gives the correspondence between patches of different shapes), a *patch* (a
weight field over the shape's points, summing to 1) and a *functional space*
(the box the interacting agent occupies, relative to the patch):

================  ==============================================  ===================
interaction       where the agent touches (weights)                agent's space
================  ==============================================  ===================
sitting           upward faces of the seat                         seated body above
leaning           front (−Y) faces of the back                     torso in front
lying             upward faces of the mattress                     lying body above
placement         upward faces of tops and open boards             objects above
storage           upward faces inside drawers, baskets, bays       the stored goods
grasping          the handle, all round                            a hand around it
rolling           the lower quarter of the wheels                  the floor below
rocking           the lower quarter of the rockers                 the floor below
hanging           the hooks                                        a hanging coat below
support           the lower quarter of the floor-standing parts    the floor below
================  ==============================================  ===================

Spaces are stored in units of the shape's bounding-box diagonal, so they apply
to shapes of any scale.
"""

from __future__ import annotations

import numpy as np

from ..vocab import LABELS

#: How each interaction weighs the points of its parts.
CONTACT = {
    "sitting": "up", "lying": "up", "placement": "up", "storage": "up",
    "leaning": "front", "grasping": "all", "hanging": "all",
    "rolling": "bottom", "rocking": "bottom", "support": "bottom",
}

#: The agent's space relative to the patch: (direction, depth as a fraction of the
#: diagonal). "above": from the patch's top upwards; "front": towards −Y; "below":
#: under a hook; "none": no space beyond the floor.
SPACE = {
    "sitting": ("above", 0.25), "lying": ("above", 0.12), "placement": ("above", 0.06),
    "storage": ("above", 0.04), "leaning": ("front", 0.15), "grasping": ("around", 0.02),
    "hanging": ("below", 0.1), "rolling": ("none", 0.0), "rocking": ("none", 0.0),
    "support": ("none", 0.0),
}

#: Interactions whose space has a direction of its own (towards the shape's centre from
#: the patch); the others' spaces are centred on their patches horizontally.
INWARD_SPACES = frozenset(t for t, (direction, _) in SPACE.items() if direction == "front")


def contact_weights(kind, points, normals):
    """Unnormalised weights of an interaction on the points of its parts."""
    if kind == "up":
        w = normals[:, 2].clip(min=0) ** 2
        w[normals[:, 2] < 0.7] = 0
    elif kind == "front":
        w = (-normals[:, 1]).clip(min=0) ** 2
        w[-normals[:, 1] < 0.5] = 0
    elif kind == "bottom":
        z = points[:, 2]
        w = (z <= z.min() + 0.25 * max(np.ptp(z), 1e-9)).astype(float)
    else:
        w = np.ones(len(points))
    return w if w.sum() > 0 else np.ones(len(points))


#: A point shapes its patch's space when its weight is at least this share of the
#: patch's largest weight.
HEAVY = 0.25
#: The space is inset by this share of the heavy points' extent on every side.
INSET = 0.15
#: The space starts this share of the diagonal away from the patch.
GAP = 0.01


def space_box(direction, depth, patch_points, weights, diag):
    """The agent's box ``(lo, hi)`` next to a patch, in absolute coordinates.

    ``None`` for an interaction without a space (``direction`` "none").
    """
    heavy = patch_points[weights >= HEAVY * weights.max()]
    lo, hi = heavy.min(axis=0), heavy.max(axis=0)
    inset = INSET * (hi - lo)
    lo, hi = lo + inset, hi - inset
    gap, reach = GAP * diag, depth * diag
    if direction == "above":
        return np.r_[lo[:2], hi[2] + gap], np.r_[hi[:2], hi[2] + gap + reach]
    if direction == "front":
        return np.r_[lo[0], lo[1] - gap - reach, lo[2]], np.r_[hi[0], lo[1] - gap, hi[2]]
    if direction == "below":
        return np.r_[lo[:2], lo[2] - gap - reach], np.r_[hi[:2], lo[2] - gap]
    if direction == "around":
        return lo - reach, hi + reach
    return None


def simulate(shape, cloud) -> dict:
    """The interaction scene of a labelled shape.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        A training shape whose parts carry functionality labels.
    cloud : fame.geometry.sampling.PointCloud
        Its sampled points.

    Returns
    -------
    dict
        ``{"id", "interactions": [{"type", "parts", "weights": {point: w}, "space"}]}``;
        weights are sparse (points with non-zero weight) and sum to 1; ``space``
        is ``{"lo", "hi"}`` relative to the patch centroid in diagonal units, or null.
    """
    diag = float(np.linalg.norm(np.ptp(cloud.points, axis=0)))
    interactions = []
    for label in LABELS:
        parts = [p.id for p in shape.parts if p.label == label]
        if not parts:
            continue
        idx = np.nonzero(np.isin(cloud.part, parts))[0]
        w = contact_weights(CONTACT[label], cloud.points[idx], cloud.normals[idx])
        w = w / w.sum()
        keep = w > 0
        centroid = w @ cloud.points[idx]
        box = space_box(*SPACE[label], cloud.points[idx], w, diag)
        space = None if box is None else {"lo": np.round((box[0] - centroid) / diag, 5).tolist(),
                                          "hi": np.round((box[1] - centroid) / diag, 5).tolist()}
        interactions.append({
            "type": label, "parts": parts,
            "weights": {str(int(i)): round(float(x), 7) for i, x in zip(idx[keep], w[keep])},
            "space": space,
        })
    return {"format": "fame-scene/1", "id": shape.id, "interactions": interactions}


def dense_weights(interaction, n) -> np.ndarray:
    """An interaction's patch as a dense ``(n,)`` weight field."""
    w = np.zeros(n)
    for i, x in interaction["weights"].items():
        w[int(i)] = x
    return w


def write_scenes(shape_dir, points_dir, out_dir, log=print) -> int:
    """Simulate and write the scene (``ID.json``) of every shape of a folder."""
    from pathlib import Path

    from ..atomic import write_json
    from ..geometry.sampling import load_points
    from ..schemas import validate
    from ..geometry.shape import load_shape

    files = sorted(Path(shape_dir).glob("*.json"))
    for path in files:
        scene = simulate(load_shape(path), load_points(Path(points_dir) / f"{path.stem}.points.ply"))
        validate(scene, "scene")
        write_json(Path(out_dir) / f"{path.stem}.json", scene)
        log(f"{scene['id']}: {[it['type'] for it in scene['interactions']]}")
    return len(files)


def scene_overlay(scene, cloud):
    """Points of a scene's patches and their colours (label colour, darker for low weight)."""
    from ..views.render import label_colour

    pts, rgb = [], []
    for it in scene["interactions"]:
        w = dense_weights(it, len(cloud))
        keep = w > 0
        strength = (w[keep] / w[keep].max()) ** 0.5
        colour = np.asarray(label_colour(it["type"]))
        pts.append(cloud.points[keep])
        rgb.append(0.25 + (colour - 0.25) * strength[:, None])
    return np.concatenate(pts), np.concatenate(rgb)


def scene_sheet(shape_dirs, points_dirs, scene_dirs, png, per_kind=2) -> int:
    """A contact sheet of the first scenes of every kind: patches as coloured dots."""
    from pathlib import Path

    from ..views.render import render_sheet
    from ..geometry.sampling import load_points
    from ..schemas import read_json
    from ..geometry.shape import load_shape

    shapes, overlays = [], []
    for sdir, pdir, cdir in zip(shape_dirs, points_dirs, scene_dirs, strict=True):
        for path in sorted(Path(sdir).glob("*.json"))[:per_kind]:
            shapes.append(load_shape(path))
            cloud = load_points(Path(pdir) / f"{path.stem}.points.ply")
            overlays.append(scene_overlay(read_json(Path(cdir) / f"{path.stem}.json", "scene"),
                                          cloud))
    render_sheet(shapes, png, columns=6, title="simulated interactions: functional patches",
                 overlays=overlays)
    return len(shapes)
