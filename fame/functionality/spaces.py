"""Placing a model's functional spaces on a (partial) shape, and testing what blocks them.

A proto-patch's functional space is where its agent must find room: above a
seat, in front of a back, under a hook (:data:`fame.functionality.scenes.SPACE`).
A model places it on a new shape in one of two ways (:data:`SPACE_KINDS`,
``models.space``):

* ``box``: the median of the training shapes' agent boxes, relative to the
  patch centre in diagonal units and in the patch's :func:`space_frame`,
  put at the centre of the patch located on the shape. Its size is the
  training shapes', whatever the size of this shape's patch.
* ``region``: a closed region shaped by the patch located on the shape (the
  thesis keeps functional spaces as closed surfaces, section 4.1.1): the
  convex hull of the patch's heavy points (weight at least
  :data:`~fame.functionality.scenes.HEAVY` of its largest), seen along the
  agent's direction and shrunk about its centre as the scenes inset their
  boxes (:data:`~fame.functionality.scenes.INSET` on each side), extruded
  from the patch (after the gap :data:`~fame.functionality.scenes.GAP`) as
  far as the agent reaches. Above a round seat it is a round prism, in
  front of a back a prism of the back's outline; a hand's space around a
  handle, which a located patch outlines poorly, stays the median box. The
  direction "front" points from the patch towards the footprint's centre
  along the frame's depth axis (:func:`space_frame`), as the library's backs
  face.

A space is blocked when a larger share of the shape's points than the
proto-patch's tolerance (learned on the category's own training shapes under
the same kind, :func:`fame.functionality.train.space_tolerances`) lies in
it. ``box`` is the default: the region measured no better (see the docs' Functionality models page,
*Functional spaces*, and :func:`fame.functionality.evaluation.spaces`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .properties import footprint_axes
from .scenes import HEAVY, INSET, INWARD_SPACES, SPACE, space_box

#: The ways a model places its functional spaces (see the module docstring).
SPACE_KINDS = ("box", "region")

#: A patch whose centre lies within this share of the footprint's half-sides of the
#: footprint's centre has no inward direction (see :func:`space_frame`).
CENTRAL = 0.25


def space_frame(centre, footprint, inward: bool) -> tuple:
    """The horizontal frame in which a functional space is stored.

    A model keeps its functional spaces in a frame of the (partial) shape, not
    in world axes, so that a quarter turn or a mirror image of a shape about
    the up axis moves each space with the shape. Frame axis 0 is the *across*
    axis, 1 the *depth* axis, 2 stays up.

    * The depth axis of a space with a direction of its own (``inward``, such
      as the torso in front of a chair's back) is the world axis along which
      the patch's ``centre`` lies farthest off the footprint's centre, in
      half-sides: the library's chairs face −Y with their backs at the rear, so
      the space in front of a back lies towards the shape's centre. A patch
      within :data:`CENTRAL` of the centre along both axes, and every other
      space (above a seat, below a hook, around a handle), takes the
      footprint's shorter side as depth
      (:func:`fame.functionality.properties.footprint_axes`).
    * Each frame axis points from the patch towards the footprint's centre
      (positive where the patch lies on the centre).

    Parameters
    ----------
    centre : (3,) float
        The patch's centre.
    footprint : ((2,) float, (2,) float)
        The horizontal box (lo, hi) of the points the patch was located on
        (:func:`footprint`).
    inward : bool
        Whether the space has a direction of its own.

    Returns
    -------
    (tuple of int, tuple of int)
        The world axes of frame axes 0 and 1, and their signs (±1).
    """
    lo, hi = footprint
    offset = ((lo + hi) / 2 - np.asarray(centre)[:2]) / np.maximum((hi - lo) / 2, 1e-12)
    depth = footprint_axes(np.r_[hi - lo, 0.0])[1]
    if inward and np.abs(offset).max() >= CENTRAL:
        depth = int(np.argmax(np.abs(offset)))
    axes = (1 - depth, depth)
    return axes, tuple(1 if offset[a] >= 0 else -1 for a in axes)


def footprint(points) -> tuple:
    """The horizontal bounding box ``(lo, hi)`` of ``points``, as :func:`space_frame` takes it."""
    return points[:, :2].min(axis=0), points[:, :2].max(axis=0)


def box_to_frame(box, axes, signs) -> np.ndarray:
    """A box ``(2, 3)`` (lo, hi) relative to a patch centre, from world axes into a frame."""
    box = np.asarray(box, float)
    out = box.copy()
    for k, (axis, sign) in enumerate(zip(axes, signs)):
        out[:, k] = box[:, axis] if sign > 0 else -box[::-1, axis]
    return out


def box_from_frame(box, axes, signs) -> np.ndarray:
    """The inverse of :func:`box_to_frame`: the same mapping with the inverse signed axes."""
    inverse = {axis: (k, sign) for k, (axis, sign) in enumerate(zip(axes, signs))}
    return box_to_frame(box, *zip(*(inverse[k] for k in range(len(axes)))))


@dataclass
class PlacedSpace:
    """One proto-patch's functional space placed on a shape.

    The space is the box ``lo <= q <= hi``, cut, when it has one, by the
    prism of the convex polygon ``equations`` (half-planes over the axes
    ``cross``, the agent's cross-section). Coordinates are ``q = turn @ x``,
    the patch's frame (across, depth, up, with ``-depth`` towards the
    footprint's centre), or world coordinates ``q = x`` without a ``turn``.
    """

    lo: np.ndarray
    hi: np.ndarray
    turn: np.ndarray | None = None
    cross: tuple = (0, 1)
    equations: np.ndarray | None = None

    def contains(self, points) -> np.ndarray:
        """Which ``points`` ``(q, 3)`` lie in the space, ``(q,)`` bool."""
        q = points if self.turn is None else points @ self.turn.T
        inside = (q >= self.lo).all(axis=1) & (q <= self.hi).all(axis=1)
        if self.equations is not None:
            inside &= _in_convex(q[:, list(self.cross)], self.equations)
        return inside


def place_space(kind, patch_type, box, W_i, points, bounds=None) -> PlacedSpace:
    """One proto-patch's functional space placed on a (partial) shape.

    Parameters
    ----------
    kind : str
        One of :data:`SPACE_KINDS`.
    patch_type : str
        The proto-patch's interaction type.
    box : (2, 3) float
        The model's median space of the proto-patch (:func:`box_to_frame`
        form, diagonal units); ``kind`` "box" places it, and "region" for a
        hand's space around a handle.
    W_i : (k,) float
        The proto-patch's weights on ``points``.
    points : (k, 3) float
        The points the patch was located on; their box diagonal and footprint
        size and orient the space.
    bounds : tuple, optional
        :func:`points_bounds` of ``points``, when already computed (one per
        shape for all its proto-patches).
    """
    if kind not in SPACE_KINDS:
        raise ValueError(f"unknown functional space kind {kind!r}; expected one of {SPACE_KINDS}")
    diag, box_2d = points_bounds(points) if bounds is None else bounds
    centre = W_i.astype(np.float64) @ points
    axes, signs = space_frame(centre, box_2d, patch_type in INWARD_SPACES)
    direction, depth = SPACE[patch_type]
    if kind == "box" or direction == "around":
        rel = box_from_frame(box, axes, signs)
        return PlacedSpace(centre + rel[0] * diag, centre + rel[1] * diag)
    turn = np.zeros((3, 3))
    turn[0, axes[0]], turn[1, axes[1]], turn[2, 2] = signs[0], -signs[1], 1.0
    cross = (0, 2) if direction == "front" else (0, 1)
    heavy = points[W_i >= HEAVY * W_i.max()] @ turn.T
    lo, hi = space_box(direction, depth, heavy, np.ones(len(heavy)), diag)
    return PlacedSpace(lo, hi, turn, cross, _inset_hull(heavy[:, list(cross)]))


def points_bounds(points) -> tuple:
    """The box diagonal (at least 1e-12) and the :func:`footprint` of ``points``."""
    return max(float(np.linalg.norm(np.ptp(points, axis=0))), 1e-12), footprint(points)


def _inset_hull(points2d):
    """Half-planes ``(h, 3)`` of the 2D convex hull of ``points2d`` shrunk about its
    centre by :data:`~fame.functionality.scenes.INSET` on each side; None when the
    points span no area (the box's cross-section is used instead)."""
    from scipy.spatial import ConvexHull, QhullError

    if len(points2d) < 3:
        return None
    try:
        hull = ConvexHull(points2d)
    except QhullError:
        return None
    centre = points2d[hull.vertices].mean(axis=0)
    shrink = 1 - 2 * INSET  # x = c + shrink (y - c) maps the hull onto the inset one
    equations = hull.equations.copy()
    equations[:, 2] = shrink * equations[:, 2] - (1 - shrink) * equations[:, :2] @ centre
    return equations


def _in_convex(points2d, equations) -> np.ndarray:
    """Whether 2D points lie in a convex polygon given by its half-planes."""
    return (points2d @ equations[:, :2].T + equations[:, 2] <= 1e-12).all(axis=1)
