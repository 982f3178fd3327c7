"""Mesh cleaning of imported parts with pymeshlab.

Real meshes are often triangle soup (every triangle with its own three
vertices), carry duplicate triangles, or triangles of zero area. The importer
cleans every part mesh on its own with :func:`clean_mesh`, so parts stay
separate meshes:

1. merge vertices closer than :data:`MERGE_TOLERANCE` times the part's
   bounding-box diagonal (this also welds triangle soup and exact duplicates);
2. remove duplicate triangles;
3. remove degenerate (zero-area) triangles;
4. remove vertices that no triangle uses.
"""

from __future__ import annotations

import numpy as np

#: Vertices closer than this fraction of the part's bounding-box diagonal are merged.
MERGE_TOLERANCE = 1e-5


def clean_mesh(mesh, merge_tolerance: float = MERGE_TOLERANCE):
    """Return a cleaned copy of one part mesh.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The part mesh; its vertices must be finite.
    merge_tolerance : float
        Merge distance as a fraction of the mesh's bounding-box diagonal.

    Returns
    -------
    trimesh.Trimesh
        The cleaned mesh (``process=False``); it has no faces when every
        triangle of ``mesh`` was degenerate.
    """
    import pymeshlab
    import trimesh

    vertices = np.ascontiguousarray(mesh.vertices, dtype=np.float64)
    faces = np.ascontiguousarray(mesh.faces, dtype=np.int32)
    if len(vertices) == 0 or len(faces) == 0:
        return trimesh.Trimesh(np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64), process=False)
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(vertex_matrix=vertices, face_matrix=faces))
    ms.meshing_merge_close_vertices(threshold=pymeshlab.PercentageValue(100.0 * merge_tolerance))
    ms.meshing_remove_duplicate_faces()
    ms.meshing_remove_null_faces()
    ms.meshing_remove_unreferenced_vertices()
    out = ms.current_mesh()
    return trimesh.Trimesh(np.array(out.vertex_matrix(), dtype=np.float64),
                           np.array(out.face_matrix(), dtype=np.int64).reshape(-1, 3),
                           process=False)
