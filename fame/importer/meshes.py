"""Reading mesh files and finding the parts of a single mesh file.

The parts of a single mesh file are found by, in this order:

1. a per-face label file (``labels_file``): one integer per triangle, as
   trimesh loads the mesh (quads count as two triangles), whitespace
   separated; each distinct value is one part;
2. for PLY, a face property ``part``, ``label``, ``segment`` or
   ``component`` (the first present, read with plyfile);
3. the objects / groups of an OBJ (``o`` / ``g``) or the nodes of a scene
   (glb), when there are at least two, in the file's order (an OBJ's groups
   in the order they first appear, a scene's meshes in the order it lists
   them). A part takes its name and label from the file where it gives them
   (:func:`group_identity`): a scene node's ``extras`` (``name``, ``label``,
   as ``fame export`` writes them), else a group named after a part name
   (``leg``, or ``leg_3`` as exported) and a material named after a
   functionality label (``usemtl support``); ``meta.source.labels`` is then
   ``groups``;
4. **fallback for an unsegmented mesh**: after welding duplicate vertices,
   its connected components. Crumbs, components with less than
   :data:`CRUMB_AREA` (0.5 %) of the total area or less than
   :data:`CRUMB_SIZE` (1 %) of the whole bounding-box diagonal across, are
   merged into the non-crumb component with the nearest vertex. If every
   component is a crumb, none is merged.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from ..geometry.cleaning import clean_mesh
from ..errors import FameError
from ..vocab import LABELS, PART_NAMES
from .parts import SourcePart, check_raw, empty_mesh, submesh, triangle_areas


#: PLY face properties that hold a part id, in order of preference.
PLY_PART_PROPERTIES = ("part", "label", "segment", "component")

#: A component with less than this fraction of the total area is a crumb.
CRUMB_AREA = 0.005

#: A component less than this fraction of the whole box diagonal across is a crumb.
CRUMB_SIZE = 0.01

# Keywords for trimesh's OBJ loader: one geometry per object / group, file order
# of faces kept. Older trimesh spells the first one ``split_object``.
_OBJ_SPLIT = {"split_object": True, "split_objects": True, "split_groups": True,
              "group_material": False, "maintain_order": True}


def unreadable(exc, path, what="mesh") -> FameError:
    """Return the error for a mesh file that its reader failed on with ``exc``."""
    return FameError(f"cannot read {what}: {type(exc).__name__}: {exc}", path)


def load_mesh(path):
    """Load a mesh file as one :class:`trimesh.Trimesh` (scenes concatenated).

    Raises
    ------
    FameError
        If the file is missing or trimesh cannot read it.
    """
    import trimesh

    path = Path(path)
    if not path.is_file():
        raise FameError("mesh file not found", path)
    kw = {"maintain_order": True} if path.suffix.lower() == ".obj" else {}
    try:
        mesh = trimesh.load(str(path), force="mesh", process=False, **kw)
    except Exception as exc:  # trimesh raises many kinds on unreadable input
        raise unreadable(exc, path) from None
    if not isinstance(mesh, trimesh.Trimesh):
        return empty_mesh()
    return mesh


def read_mesh_file(path, labels_file=None):
    """Read a single mesh file and find its parts.

    Returns
    -------
    parts : list of SourcePart
        The parts found (see the module docstring for the order of methods).
    source : dict
        ``format`` and ``segmentation`` (and ``labels_file``) for ``meta``.
    """
    path = Path(path)
    source = {"format": path.suffix.lower().lstrip(".")}
    if labels_file is not None:
        mesh = load_mesh(path)
        check_raw(SourcePart(mesh, path))
        labels = read_label_file(labels_file, len(mesh.faces))
        source.update(segmentation="label file", labels_file=Path(labels_file).name)
        return split_by_labels(mesh, labels, path, "label"), source
    if path.suffix.lower() == ".ply":
        found = read_ply_face_labels(path)
        if found is not None:
            mesh, labels, prop = found
            check_raw(SourcePart(mesh, path))
            source["segmentation"] = f"face property {prop}"
            return split_by_labels(mesh, labels, path, prop), source
    groups = read_groups(path)
    if len(groups) >= 2:
        source["segmentation"] = "groups"
        parts = [SourcePart(m, path, f"group {name!r}", path.name, [name], name, *named)
                 for name, m, named in groups]
        if any(p.label is not None for p in parts):
            source["labels"] = "groups"
        return parts, source
    mesh = groups[0][1] if groups else empty_mesh()
    check_raw(SourcePart(mesh, path))
    source["segmentation"] = "connected components"
    return split_components(mesh, path), source


def read_groups(path) -> list:
    """Return the named geometries of an OBJ (objects / groups) or scene file.

    Returns
    -------
    list of (str, trimesh.Trimesh, (str or None, str or None))
        One entry per scene node, in the file's order (:func:`file_order`),
        transforms applied, unused vertices dropped, with the part name and
        label the file gives it (:func:`group_identity`).
    """
    import trimesh

    obj = path.suffix.lower() == ".obj"
    try:
        scene = trimesh.load_scene(str(path), process=False, **(_OBJ_SPLIT if obj else {}))
    except Exception as exc:  # trimesh raises many kinds on unreadable input
        raise unreadable(exc, path) from None
    node_meta = {child: data.get("metadata") or {}
                 for (_, child), data in scene.graph.transforms.edge_data.items()}
    out = []
    for name in file_order(scene, path if obj else None):
        geom = scene.geometry[name]
        if not isinstance(geom, trimesh.Trimesh):
            continue
        for node in sorted(scene.graph.geometry_nodes.get(name, [])):
            transform, _ = scene.graph[node]
            mesh = submesh(np.asarray(geom.vertices), np.asarray(geom.faces))
            mesh.apply_transform(transform)
            named = group_identity(node, node_meta.get(node, {}), geom)
            out.append((name if node == name else f"{name}/{node}", mesh, named))
    return out


def file_order(scene, obj_path=None) -> list:
    """The geometry names of a loaded scene in the order of its file.

    A scene file's meshes come in the order it lists them (trimesh keeps it).
    trimesh gives an OBJ's groups in another order, so for an OBJ
    (``obj_path``) the names are ordered by where their object / group
    directives (``o``, ``g``) first appear in the text; names found nowhere
    follow, sorted.
    """
    names = list(scene.geometry)
    if obj_path is None:
        return names
    seen, current = {}, {"o": None, "g": None}
    text = Path(obj_path).read_text(encoding="utf-8", errors="replace")
    for match in re.finditer(r"^[ \t]*([og])[ \t]+(.*?)[ \t]*$", text, re.MULTILINE):
        current[match.group(1)] = match.group(2)
        key = "_".join(n for n in (current["o"], current["g"]) if n is not None)
        seen.setdefault(key, len(seen))
    return sorted(names, key=lambda n: (n not in seen, seen.get(n, 0), n))


def group_identity(node: str, extras: dict, geom) -> tuple:
    """The part name and functionality label a file gives one of its groups / nodes.

    Parameters
    ----------
    node : str
        The node's (or OBJ group's) name.
    extras : dict
        The node's ``extras`` (empty for an OBJ).
    geom : trimesh.Trimesh
        Its geometry, whose material name may be a label.

    Returns
    -------
    (str or None, str or None)
        The name: ``extras["name"]``, else the node's name, or the node's name
        less a ``_N`` suffix, where that is one of :data:`fame.vocab.PART_NAMES`;
        the label: ``extras["label"]``, else the material's name, where that is
        one of :data:`fame.vocab.LABELS`. ``None`` where the file gives none.
    """
    material = getattr(getattr(geom.visual, "material", None), "name", None)
    names = [extras.get("name"), node, re.sub(r"_\d+$", "", str(node))]
    name = next((n for n in names if n in PART_NAMES), None)
    label = next((x for x in (extras.get("label"), material) if x in LABELS), None)
    return name, label


def read_label_file(path, n_faces: int) -> np.ndarray:
    """Read a per-face label file: one integer per face, whitespace separated.

    Parameters
    ----------
    path : str or os.PathLike
        The label file.
    n_faces : int
        Number of triangles of the mesh.

    Returns
    -------
    (n_faces,) int
        The label of every face.

    Raises
    ------
    FameError
        If the file is missing, holds a non-integer, or its length differs
        from ``n_faces``.
    """
    path = Path(path)
    try:
        tokens = path.read_text().split()
    except OSError as exc:
        raise FameError(f"cannot read label file: {exc.strerror or exc}", path) from None
    try:
        labels = np.array([int(t) for t in tokens], dtype=np.int64)
    except ValueError:
        bad = next(t for t in tokens if not re.fullmatch(r"[+-]?\d+", t))
        raise FameError(f"label {bad!r} is not an integer; expected one integer per face",
                        path) from None
    if len(labels) != n_faces:
        raise FameError(f"has {len(labels)} labels but the mesh has {n_faces} faces; "
                        "expected one integer per face", path)
    return labels


def read_ply_face_labels(path):
    """Read a PLY whose faces carry a part property.

    Returns
    -------
    tuple of (trimesh.Trimesh, (f,) int, str) or None
        The triangulated mesh, the label of every triangle and the property
        name; ``None`` when the faces have none of :data:`PLY_PART_PROPERTIES`.
    """
    import trimesh
    from plyfile import PlyData

    try:
        ply = PlyData.read(str(path))
        if "face" not in ply or "vertex" not in ply:
            return None
        face = ply["face"].data
        prop = next((p for p in PLY_PART_PROPERTIES if p in face.dtype.names), None)
        if prop is None:
            return None
        vert = ply["vertex"].data
        vertices = np.stack([vert["x"], vert["y"], vert["z"]], axis=1).astype(np.float64)
        key = "vertex_indices" if "vertex_indices" in face.dtype.names else "vertex_index"
        faces, labels = triangulate(face[key], np.asarray(face[prop]).astype(np.int64))
    except Exception as exc:  # plyfile raises many kinds on corrupt input
        raise unreadable(exc, path, "PLY mesh") from None
    if len(faces) and (faces.min() < 0 or faces.max() >= len(vertices)):
        raise FameError("face index out of range of the vertices", path)
    return trimesh.Trimesh(vertices, faces, process=False), labels, prop


def triangulate(polygons, values):
    """Fan-triangulate polygons, repeating each polygon's value per triangle.

    Parameters
    ----------
    polygons : sequence of (k,) int
        Vertex indices of each polygon (any ``k``; ``k < 3`` is dropped).
    values : (p,) int
        One value per polygon.

    Returns
    -------
    faces : (f, 3) int
        Triangles, grouped by polygon size.
    labels : (f,) int
        The value of each triangle's polygon.
    """
    polygons = list(polygons)
    sizes = np.array([len(p) for p in polygons], dtype=np.int64)
    faces, labels = [np.zeros((0, 3), dtype=np.int64)], [np.zeros(0, dtype=np.int64)]
    for k in np.unique(sizes[sizes >= 3]):
        idx = np.nonzero(sizes == k)[0]
        poly = np.stack([polygons[i] for i in idx]).astype(np.int64)
        for j in range(1, k - 1):
            faces.append(poly[:, [0, j, j + 1]])
            labels.append(values[idx])
    return np.concatenate(faces), np.concatenate(labels)


def split_by_labels(mesh, labels, path, kind) -> list:
    """Split a mesh into one :class:`SourcePart` per distinct face label.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The whole mesh.
    labels : (f,) int
        Label of every face.
    path : pathlib.Path
        The source file.
    kind : str
        What the labels are (``"part"``, ``"label"``, ...), for group names.
    """
    faces = np.asarray(mesh.faces)
    vertices = np.asarray(mesh.vertices)
    return [SourcePart(submesh(vertices, faces[labels == value]), path, f"{kind} {value}",
                       path.name, [], f"{kind} {value}")
            for value in np.unique(labels).tolist()]


def component_labels(faces, n_vertices: int) -> np.ndarray:
    """Return the connected component of every face (faces sharing a vertex connect).

    Returns
    -------
    (f,) int
        Component id of every face.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    rows = faces.reshape(-1)
    cols = np.roll(faces, 1, axis=1).reshape(-1)
    graph = coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(n_vertices, n_vertices))
    _, vertex_label = connected_components(graph, directed=False)
    return vertex_label[faces[:, 0]]


def merge_crumbs(vertices, faces, labels) -> np.ndarray:
    """Merge crumb components into the nearest non-crumb component.

    A crumb has less than :data:`CRUMB_AREA` of the total area or a box
    diagonal under :data:`CRUMB_SIZE` of the whole box diagonal. Each crumb
    joins the non-crumb component holding the vertex nearest to any of its
    vertices.

    Parameters
    ----------
    vertices : (v, 3) float
    faces : (f, 3) int
    labels : (f,) int
        Component of every face.

    Returns
    -------
    (f,) int
        New consecutive component ids (0, 1, ...) of every face.
    """
    from scipy.spatial import cKDTree

    _, labels = np.unique(labels, return_inverse=True)
    count = labels.max() + 1
    tri = vertices[faces]
    area = triangle_areas(tri)
    comp_area = np.bincount(labels, weights=area, minlength=count)
    lo = np.full((count, 3), np.inf)
    hi = np.full((count, 3), -np.inf)
    np.minimum.at(lo, labels, tri.min(axis=1))
    np.maximum.at(hi, labels, tri.max(axis=1))
    whole = np.linalg.norm(hi.max(axis=0) - lo.min(axis=0))
    crumb = (comp_area < CRUMB_AREA * comp_area.sum()) | \
            (np.linalg.norm(hi - lo, axis=1) < CRUMB_SIZE * whole)
    if crumb.all() or not crumb.any():
        return labels
    vertex_comp = np.full(len(vertices), -1)
    vertex_comp[faces.reshape(-1)] = np.repeat(labels, 3)
    used = vertex_comp >= 0
    in_crumb = used & crumb[np.maximum(vertex_comp, 0)]
    keep = np.nonzero(used & ~in_crumb)[0]
    loose = np.nonzero(in_crumb)[0]
    dist, idx = cKDTree(vertices[keep]).query(vertices[loose])
    comp = vertex_comp[loose]
    order = np.lexsort((dist, comp))
    first = order[np.r_[True, comp[order][1:] != comp[order][:-1]]]
    target = np.arange(count)
    target[comp[first]] = vertex_comp[keep[idx[first]]]
    return np.unique(target[labels], return_inverse=True)[1]


def split_components(mesh, path) -> list:
    """Split an unsegmented mesh into connected components, crumbs merged.

    Returns
    -------
    list of SourcePart
        One part per (merged) component, vertices welded.
    """
    welded = clean_mesh(mesh)
    vertices, faces = np.asarray(welded.vertices), np.asarray(welded.faces)
    if len(faces) == 0:
        raise FameError("zero-area mesh: every triangle is degenerate", path)
    labels = merge_crumbs(vertices, faces, component_labels(faces, len(vertices)))
    return split_by_labels(welded, labels, path, "component")
