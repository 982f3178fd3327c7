"""Source parts: checking and cleaning every part mesh on its own.

Every part mesh is checked (triangles present, finite coordinates, non-zero
area) and cleaned on its own (:func:`fame.geometry.cleaning.clean_mesh`); parts stay
separate meshes.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..geometry.cleaning import clean_mesh
from ..errors import FameError

#: Largest coordinate magnitude accepted (a kilometre in millimetres is 1e6; beyond 1e9 the
#: geometry loses precision and areas overflow).
MAX_COORDINATE = 1e9


@dataclass
class SourcePart:
    """One part as read from the source, before cleaning and normalisation.

    Attributes
    ----------
    mesh : trimesh.Trimesh
        The part's triangles in source coordinates.
    origin : pathlib.Path
        File that error messages about this part name.
    where : str
        Which part of ``origin`` it is (e.g. ``"group 'seat'"``), or ``""``.
    source_file : str
        Source file name, relative to the model folder.
    words : list of str
        Free-text source part words.
    group : str or None
        Source group, body or label of the part.
    name : str or None
        The part's name where the source gives one from
        :data:`fame.vocab.PART_NAMES` (a scene node's extras, a group named so).
    label : str or None
        The part's functionality label where the source gives one (a scene
        node's extras, a material named after a label).
    """

    mesh: object
    origin: Path
    where: str = ""
    source_file: str = ""
    words: list = field(default_factory=list)
    group: str | None = None
    name: str | None = None
    label: str | None = None

    def error(self, message: str) -> FameError:
        """Return a :class:`FameError` about this part."""
        prefix = f"{self.where}: " if self.where else ""
        return FameError(prefix + message, self.origin)


def empty_mesh():
    """Return a mesh with no vertices and no faces."""
    import trimesh

    return trimesh.Trimesh(np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64), process=False)


def submesh(vertices, faces):
    """Return the mesh of some faces, keeping only the vertices they use."""
    import trimesh

    used, inverse = np.unique(faces, return_inverse=True)
    return trimesh.Trimesh(vertices[used], inverse.reshape(-1, 3), process=False)


def triangle_areas(tri) -> np.ndarray:
    """Return the area of every triangle of a ``(f, 3, 3)`` array of corners."""
    return 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)


def triangle_area(mesh) -> float:
    """Return the total triangle area of a mesh."""
    return float(triangle_areas(np.asarray(mesh.vertices)[np.asarray(mesh.faces)]).sum())


def is_zero_area(mesh) -> bool:
    """Return whether a mesh's area is zero relative to its box diagonal."""
    v = np.asarray(mesh.vertices)
    diag = float(np.linalg.norm(v.max(axis=0) - v.min(axis=0))) if len(v) else 0.0
    return len(mesh.faces) == 0 or triangle_area(mesh) <= 1e-12 * max(diag, 1e-300) ** 2


def check_area(part: SourcePart, mesh) -> None:
    """Raise a zero-area error about ``part`` if ``mesh`` (the part, raw or cleaned) has none."""
    if is_zero_area(mesh):
        raise part.error(f"zero-area part: all {len(part.mesh.faces)} triangles are degenerate")


def check_raw(part: SourcePart) -> None:
    """Check a source part before cleaning.

    Raises
    ------
    FameError
        If it has no triangles, non-finite coordinates or zero area.
    """
    v, f = np.asarray(part.mesh.vertices), np.asarray(part.mesh.faces)
    if len(v) == 0 or len(f) == 0:
        raise part.error("empty mesh: no triangles; expected a triangle mesh")
    finite = np.isfinite(v).all(axis=1)
    if not finite.all():
        bad = int(np.nonzero(~finite)[0][0])
        raise part.error(f"non-finite vertex coordinates (first at vertex {bad}); "
                         "expected finite numbers")
    big = np.abs(v).max(axis=1) > MAX_COORDINATE
    if big.any():
        bad = int(np.nonzero(big)[0][0])
        raise part.error(f"vertex {bad} has coordinates of {np.abs(v[bad]).max():.3g}; expected "
                         f"coordinates of at most {MAX_COORDINATE:.0e} in magnitude (wrong units "
                         "or a broken file?)")
    check_area(part, part.mesh)


def prepare_part(part: SourcePart):
    """Check and clean one source part.

    Returns
    -------
    trimesh.Trimesh
        The cleaned part mesh, in source coordinates.
    """
    check_raw(part)
    mesh = clean_mesh(part.mesh)
    check_area(part, mesh)
    return mesh
