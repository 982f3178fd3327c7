"""Shapes as binary glTF for the browser's 3D view."""

from __future__ import annotations

import numpy as np

#: The project's +Z-up, front -Y frame turned into glTF's +Y-up, front +Z frame.
Z_UP_TO_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


def linear(rgb) -> list:
    """sRGB colour components (0..1) as the linear values glTF's ``baseColorFactor`` holds,
    so that a viewer's sRGB output shows the sheets' colours."""
    c = np.asarray(rgb, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4).tolist()


def shape_glb(shape) -> bytes:
    """A shape as GLB: one mesh node ``part_ID`` per part, coloured by its label.

    Faces are flat-shaded (vertices are not shared between parts), centred on
    the floor point under the shape's middle, in glTF's +Y-up frame.

    Raises
    ------
    fame.errors.FameError
        If a part has an unknown label.
    """
    import trimesh

    from ..views.render import label_colour

    vertices = np.asarray(shape.vertices, dtype=np.float64) @ Z_UP_TO_Y_UP.T
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    vertices = vertices - np.array([(low[0] + high[0]) / 2, low[1], (low[2] + high[2]) / 2])
    scene = trimesh.Scene()
    for part in shape.parts:
        faces = shape.faces[shape.face_part == part.id]
        if len(faces) == 0:
            continue
        used, inverse = np.unique(faces, return_inverse=True)
        rgba = [*linear(label_colour(part.label)), 1.0]
        material = trimesh.visual.material.PBRMaterial(
            baseColorFactor=rgba, metallicFactor=0.0, roughnessFactor=0.8)
        mesh = trimesh.Trimesh(vertices[used], inverse.reshape(-1, 3), process=False,
                               visual=trimesh.visual.TextureVisuals(material=material))
        scene.add_geometry(mesh, node_name=f"part_{part.id}", geom_name=f"part_{part.id}")
    return scene.export(file_type="glb")
