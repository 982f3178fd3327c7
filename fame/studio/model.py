"""Shapes as binary glTF for the browser's 3D view: the GLB that ``fame export`` writes
(:func:`fame.geometry.export.shape_glb`), so the view and the download are one file."""

from __future__ import annotations

from ..geometry.export import Z_UP_TO_Y_UP, linear

__all__ = ["Z_UP_TO_Y_UP", "linear", "shape_glb"]


def shape_glb(shape) -> bytes:
    """A shape as GLB: one named mesh node per part, coloured by its label.

    The node's ``extras`` hold the part's id (``part``), name and label, which
    the studio's view reads (``userData.part``); see
    :func:`fame.geometry.export.shape_glb` for the nodes, the materials and the
    frame (metres, +Y up, centred on the floor point under the shape's middle).

    Raises
    ------
    fame.errors.FameError
        If a part has an unknown label.
    """
    from ..geometry.export import shape_glb as export_glb

    return export_glb(shape)
