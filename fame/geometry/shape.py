"""The shape format: ``ID.json`` (part graph) + ``ID.ply`` (mesh, face property ``part``).

A :class:`Shape` holds the part graph and one triangle mesh whose faces carry
the id of the part they belong to. :func:`save_shape` and :func:`load_shape`
round-trip exactly (vertices are stored as doubles).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..atomic import atomic_path, write_json
from ..errors import FameError
from ..schemas import read_json, validate

FORMAT = "fame-shape/1"


@dataclass
class Part:
    """One part of a shape.

    Attributes
    ----------
    id : int
        Part id, equal to the mesh's face property ``part``.
    name : str
        Semantic name from :data:`fame.vocab.PART_NAMES`.
    label : str or None
        Functionality label from :data:`fame.vocab.LABELS`, or ``None``.
    symmetry : str or None
        Symmetry group; parts sharing it are symmetric copies.
    meta : dict
        Free metadata (source file, source part words, ...).
    """

    id: int
    name: str
    label: str | None = None
    symmetry: str | None = None
    meta: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        """Return the part as its JSON object."""
        out = {"id": self.id, "name": self.name, "label": self.label, "symmetry": self.symmetry}
        if self.meta:
            out["meta"] = self.meta
        return out


@dataclass
class Shape:
    """A part-segmented shape.

    Attributes
    ----------
    id : str
        Stable, readable id.
    categories : list of str
        Functional categories (may be empty).
    parts : list of Part
        The parts, in file order.
    vertices : (v, 3) float
        Mesh vertices, +Z up, the object standing on ``z = min z``.
    faces : (f, 3) int
        Triangles, indices into ``vertices``.
    face_part : (f,) int
        Part id of every face.
    lineage : dict or None
        For offspring: parents, operation, part groups, transforms.
    meta : dict
        Free metadata.
    """

    id: str
    categories: list
    parts: list
    vertices: np.ndarray
    faces: np.ndarray
    face_part: np.ndarray
    lineage: dict | None = None
    meta: dict = field(default_factory=dict)

    @property
    def part_ids(self) -> list:
        """Ids of the parts, in file order."""
        return [p.id for p in self.parts]

    def part(self, pid: int) -> Part:
        """Return the part with id ``pid``."""
        for p in self.parts:
            if p.id == pid:
                return p
        raise KeyError(pid)

    def part_mesh(self, pid: int):
        """Return the mesh of one part as a :class:`trimesh.Trimesh`."""
        import trimesh

        faces = self.faces[self.face_part == pid]
        used, inverse = np.unique(faces, return_inverse=True)
        return trimesh.Trimesh(self.vertices[used], inverse.reshape(-1, 3), process=False)

    def subset(self, part_ids, shape_id: str | None = None) -> "Shape":
        """A new shape of some of the parts (a partial shape), vertices reindexed.

        Raises
        ------
        FameError
            If ``part_ids`` is empty or names unknown parts.
        """
        keep_ids = set(part_ids)
        unknown = sorted(keep_ids - set(self.part_ids))
        if unknown or not keep_ids:
            raise FameError(f"parts {sorted(keep_ids)} of {self.id}: unknown {unknown} or none")
        keep = np.isin(self.face_part, list(keep_ids))
        used, inverse = np.unique(self.faces[keep], return_inverse=True)
        return Shape(shape_id or self.id, list(self.categories),
                     [p for p in self.parts if p.id in keep_ids], self.vertices[used],
                     inverse.reshape(-1, 3), self.face_part[keep], self.lineage, dict(self.meta))

    def mesh(self):
        """Return the whole mesh as a :class:`trimesh.Trimesh` (no processing)."""
        import trimesh

        return trimesh.Trimesh(self.vertices, self.faces, process=False)

    def to_json(self) -> dict:
        """Return the part graph as its JSON object."""
        out = {
            "format": FORMAT,
            "id": self.id,
            "categories": list(self.categories),
            "parts": [p.to_json() for p in self.parts],
            "meta": self.meta,
        }
        if self.lineage is not None:
            out["lineage"] = self.lineage
        return out

    @classmethod
    def from_part_meshes(cls, id, categories, parts, meshes, meta=None, lineage=None):
        """Build a shape from one mesh per part.

        Parameters
        ----------
        id : str
            Shape id.
        categories : list of str
            Functional categories.
        parts : list of Part
            Part descriptions, in order.
        meshes : list of trimesh.Trimesh
            One mesh per entry of ``parts``.
        """
        verts, faces, fpart, offset = [], [], [], 0
        for part, m in zip(parts, meshes, strict=True):
            v = np.asarray(m.vertices, dtype=np.float64)
            f = np.asarray(m.faces, dtype=np.int64)
            verts.append(v)
            faces.append(f + offset)
            fpart.append(np.full(len(f), part.id, dtype=np.int64))
            offset += len(v)
        return cls(id, list(categories), list(parts), np.concatenate(verts),
                   np.concatenate(faces), np.concatenate(fpart), lineage, dict(meta or {}))


def mesh_path(json_path) -> Path:
    """Return the mesh file (``ID.ply``) that belongs to a part graph file."""
    json_path = Path(json_path)
    return json_path.with_suffix(".ply")


def check_geometry(shape: Shape, path=None) -> None:
    """Check a shape's mesh against its part graph.

    Raises
    ------
    FameError
        For duplicate part ids, non-finite coordinates, faces of unknown parts,
        parts without faces or with zero area, or bad face indices.
    """
    ids = [p.id for p in shape.parts]
    seen = set()
    for i, pid in enumerate(ids):
        if pid in seen:
            raise FameError(f"duplicate part id {pid}", path, f"parts/{i}/id")
        seen.add(pid)
    v, f = shape.vertices, shape.faces
    if v.ndim != 2 or v.shape[1] != 3 or len(v) == 0:
        raise FameError("mesh has no vertices", path)
    if not np.isfinite(v).all():
        bad = int(np.nonzero(~np.isfinite(v).all(axis=1))[0][0])
        raise FameError(f"non-finite vertex coordinates (first at vertex {bad})", path)
    if f.ndim != 2 or f.shape[1] != 3 or len(f) == 0:
        raise FameError("mesh has no triangles", path)
    if f.min() < 0 or f.max() >= len(v):
        raise FameError("face index out of range", path)
    unknown = set(np.unique(shape.face_part).tolist()) - seen
    if unknown:
        raise FameError(f"faces carry part ids {sorted(unknown)} that the part graph does not list", path)
    tri = v[f]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    per_part = np.bincount(np.searchsorted(sorted(seen), shape.face_part), weights=area,
                           minlength=len(seen))
    diag = float(np.linalg.norm(v.max(0) - v.min(0)))
    for pid, a in zip(sorted(seen), per_part):
        if a <= 1e-12 * max(diag, 1e-12) ** 2:
            i = ids.index(pid)
            kind = "no faces" if not (shape.face_part == pid).any() else "zero area"
            raise FameError(f"part {pid} ({shape.parts[i].name}) has {kind}", path, f"parts/{i}")


def write_mesh_ply(path, vertices, faces, face_part) -> None:
    """Write a binary PLY: double vertices, triangles with an int ``part`` per face.

    Written with numpy in one block (plyfile writes list properties row by row,
    which is slow for large meshes); plyfile and every PLY reader can read it.
    """
    header = (
        "ply\nformat binary_little_endian 1.0\ncomment FAME shape mesh\n"
        f"element vertex {len(vertices)}\n"
        "property double x\nproperty double y\nproperty double z\n"
        f"element face {len(faces)}\n"
        "property list uchar int vertex_indices\nproperty int part\nend_header\n"
    )
    face = np.empty(len(faces), dtype=[("n", "u1"), ("v", "<i4", (3,)), ("part", "<i4")])
    face["n"], face["v"], face["part"] = 3, faces, face_part
    with open(path, "wb") as fh:
        fh.write(header.encode("ascii"))
        fh.write(np.ascontiguousarray(vertices, dtype="<f8").tobytes())
        fh.write(face.tobytes())


def save_shape(shape: Shape, json_path) -> None:
    """Write ``ID.json`` and ``ID.ply``, validated first, each atomically.

    Parameters
    ----------
    shape : Shape
        The shape to save.
    json_path : str or os.PathLike
        Path of the part graph; the mesh goes beside it with suffix ``.ply``.
    """
    data = shape.to_json()
    validate(data, "shape", json_path)
    check_geometry(shape, json_path)
    with atomic_path(mesh_path(json_path)) as tmp:
        write_mesh_ply(tmp, shape.vertices, shape.faces, shape.face_part)
    write_json(json_path, data)


def _read_ply(ply_path):
    """Read a PLY with plyfile, memory-mapping triangle lists when it can."""
    from plyfile import PlyData, PlyElementParseError

    try:
        return PlyData.read(str(ply_path), known_list_len={"face": {"vertex_indices": 3}})
    except PlyElementParseError:  # not all faces are triangles
        return PlyData.read(str(ply_path))


def load_shape(json_path) -> Shape:
    """Read and validate a shape (``ID.json`` + ``ID.ply``).

    Raises
    ------
    FameError
        If either file is missing, malformed, or inconsistent with the other.
    """
    data = read_json(json_path, "shape")
    ply_path = mesh_path(json_path)
    if not ply_path.exists():
        raise FameError("mesh file not found", ply_path)
    try:
        ply = _read_ply(ply_path)
        vert = ply["vertex"].data
        face = ply["face"].data
        vertices = np.stack([vert["x"], vert["y"], vert["z"]], axis=1).astype(np.float64)
        faces = np.asarray(face["vertex_indices"])
        if faces.dtype == object:  # lists of varying length were read row by row
            faces = np.stack(faces)
        faces = faces.astype(np.int64)
        if faces.ndim != 2 or faces.shape[1] != 3:
            raise FameError("mesh faces must be triangles", ply_path)
        if "part" not in face.dtype.names:
            raise FameError("mesh faces have no `part` property", ply_path)
        face_part = np.asarray(face["part"], dtype=np.int64)
    except FameError:
        raise
    except Exception as exc:  # plyfile raises many kinds on corrupt input
        raise FameError(f"cannot read PLY mesh: {exc}", ply_path) from None
    parts = [Part(p["id"], p["name"], p["label"], p["symmetry"], p.get("meta", {}))
             for p in data["parts"]]
    shape = Shape(data["id"], data["categories"], parts, vertices, faces, face_part,
                  data.get("lineage"), data.get("meta", {}))
    check_geometry(shape, json_path)
    return shape
