"""Shapes as files for other programs: GLB, OBJ (with its MTL), PLY and STL.

:func:`export_shape` writes a shape to a file whose suffix picks the format
(:data:`FORMATS`):

* ``.glb``: binary glTF 2.0 (:func:`shape_glb`, also the studio's 3D view).
  One mesh node per part, named by the part (:func:`node_names`: the part's
  name, ``part_ID`` where it has none, ``NAME_ID`` where several parts share a
  name), its ``extras`` holding the part's name, label, id, symmetry group and
  original shape and part (:func:`part_extras`); the scene's ``extras`` hold
  the shape's id, categories, parents and unit (:func:`scene_extras`). One
  material per functionality label (named after it, ``unlabeled`` for none),
  in the label's colour (:func:`fame.views.render_colours.label_colour`, turned
  into glTF's linear values by :func:`linear`).
* ``.obj``: Wavefront OBJ, one group ``g NAME`` per part (the node names of the
  GLB) using the material of its label (``usemtl LABEL``); the materials are
  written to an ``.mtl`` of the same stem beside it (:func:`shape_obj`).
* ``.ply``: one binary mesh whose faces carry the int property ``part``.
* ``.stl``: one binary STL mesh.

Every format is in metres (:func:`fame.geometry.units.metres_per_unit`) and
centred on the floor point under the shape's middle (:func:`placed_vertices`).
GLB and OBJ are +Y up with the front towards +Z (glTF's frame, and the one OBJ
readers assume); PLY and STL keep the project's +Z up with the front towards
-Y. Faces are flat: no vertex is shared between parts.

``fame import`` of an exported GLB or OBJ gives the same parts in the same
order with the same names and labels (:mod:`fame.importer.meshes` reads them
from the node extras, the group names and the material names).

Every file is written atomically; a bad target (an unknown suffix, a folder
that does not exist, the shape's own files) is one :class:`FameError` and
nothing is written.
"""

from __future__ import annotations

import io
import tempfile
from contextlib import ExitStack
from pathlib import Path

import numpy as np

from ..atomic import atomic_path
from ..errors import FameError

#: The suffixes :func:`export_shape` writes, and what each one is.
FORMATS = {".glb": "binary glTF 2.0", ".obj": "Wavefront OBJ with an MTL beside it",
           ".ply": "binary PLY (one mesh, face property part)", ".stl": "binary STL (one mesh)"}

#: The project's +Z-up, front -Y frame turned into glTF's +Y-up, front +Z frame.
Z_UP_TO_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])

#: The material name of parts without a label.
UNLABELED = "unlabeled"

#: The ``format`` written into a GLB scene's extras.
EXPORT_FORMAT = "fame-export/1"


# --------------------------------------------------------------------------- parts

def linear(rgb) -> list:
    """sRGB colour components (0..1) as the linear values glTF's ``baseColorFactor`` holds,
    so that a viewer's sRGB output shows the sheets' colours.

    Parameters
    ----------
    rgb : sequence of float
        sRGB components in 0..1.

    Returns
    -------
    list of float
        The linear components.
    """
    c = np.asarray(rgb, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4).tolist()


def material_name(label) -> str:
    """The material of a functionality label: the label itself, :data:`UNLABELED` for none."""
    return UNLABELED if label is None else str(label)


def node_names(shape) -> list:
    """Unique names of the parts' nodes (and OBJ groups), in part order.

    A part is named by its name, ``part_ID`` where it has none; where several
    parts share a name each of them is ``NAME_ID`` (``leg_3``), ``ID`` its part
    id, so names never depend on which parts come first.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        The shape.

    Returns
    -------
    list of str
        One name per part of ``shape.parts``.
    """
    bases = [p.name or "part" for p in shape.parts]
    names = [f"{b}_{p.id}" if bases.count(b) > 1 or not p.name else b
             for b, p in zip(bases, shape.parts)]
    used, out = set(), []
    for name in names:  # a name that is also some other part's NAME_ID: keep them apart
        unique, k = name, 1
        while unique in used:
            unique, k = f"{name}_{k}", k + 1
        used.add(unique)
        out.append(unique)
    return out


def part_extras(shape, part) -> dict:
    """What a part's node ``extras`` hold.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        The shape the part belongs to.
    part : fame.geometry.shape.Part
        The part.

    Returns
    -------
    dict
        ``name``, ``label`` (``None`` for none), ``part`` (its id), ``symmetry``,
        ``shape`` (the shape's id) and ``source_shape`` / ``source_part``: the
        original shape and part it came from (``meta.source`` of an offspring's
        part; a part of an original shape is its own source).
    """
    origin = part.meta.get("source") or {"shape": shape.id, "part": part.id}
    return {"name": part.name, "label": part.label, "part": int(part.id),
            "symmetry": part.symmetry, "shape": shape.id,
            "source_shape": origin.get("shape"), "source_part": origin.get("part")}


def scene_extras(shape) -> dict:
    """What a GLB scene's ``extras`` hold: the shape's id, categories, parents and unit.

    Returns
    -------
    dict
        ``format`` (:data:`EXPORT_FORMAT`), ``shape``, ``categories``,
        ``parents`` and ``operation`` (offspring; empty and ``None`` for an
        original), ``units`` (``metres``) and ``metres_from`` (where the size
        came from, :func:`fame.geometry.units.size_of`).
    """
    from .units import size_of

    lineage = shape.lineage or {}
    return {"format": EXPORT_FORMAT, "shape": shape.id, "categories": list(shape.categories),
            "parents": list(lineage.get("parents", [])), "operation": lineage.get("operation"),
            "units": "metres", "metres_from": size_of(shape)["from"]}


def placed_vertices(shape, y_up: bool = True) -> np.ndarray:
    """The shape's vertices in metres, centred on the floor point under its middle.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        The shape (+Z up, front -Y).
    y_up : bool
        Turn them into glTF's +Y-up, front +Z frame (:data:`Z_UP_TO_Y_UP`);
        else keep the project's frame.

    Returns
    -------
    (v, 3) float
        The vertices.
    """
    from .units import metres_per_unit

    v = np.asarray(shape.vertices, dtype=np.float64) * metres_per_unit(shape)
    low, high = v.min(axis=0), v.max(axis=0)
    v = v - np.array([(low[0] + high[0]) / 2, (low[1] + high[1]) / 2, low[2]])
    return v @ Z_UP_TO_Y_UP.T if y_up else v


def part_pieces(shape, vertices) -> list:
    """Each part's own vertices and triangles, in part order (parts without faces left out).

    Returns
    -------
    list of (Part, str, (n, 3) float, (m, 3) int)
        The part, its node name, its vertices and its triangles (indices into
        its own vertices).
    """
    out = []
    for part, name in zip(shape.parts, node_names(shape)):
        faces = shape.faces[shape.face_part == part.id]
        if len(faces) == 0:
            continue
        used, inverse = np.unique(faces, return_inverse=True)
        out.append((part, name, vertices[used], inverse.reshape(-1, 3)))
    return out


# --------------------------------------------------------------------------- GLB

def shape_glb(shape) -> bytes:
    """A shape as GLB: one named mesh node per part with its extras, coloured by label.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        The shape.

    Returns
    -------
    bytes
        The GLB (see the module docstring for its nodes, extras and frame).

    Raises
    ------
    FameError
        If a part has an unknown label.
    """
    import trimesh

    from ..views.render_colours import label_colour

    scene = trimesh.Scene()
    extras = {}
    for part, name, v, f in part_pieces(shape, placed_vertices(shape)):
        material = trimesh.visual.material.PBRMaterial(
            name=material_name(part.label), baseColorFactor=[*linear(label_colour(part.label)), 1.0],
            metallicFactor=0.0, roughnessFactor=0.8)
        mesh = trimesh.Trimesh(v, f, process=False,
                               visual=trimesh.visual.TextureVisuals(material=material))
        scene.add_geometry(mesh, node_name=name, geom_name=name)
        extras[name] = part_extras(shape, part)
    return with_extras(scene.export(file_type="glb"), extras, scene_extras(shape))


def with_extras(glb: bytes, node_extras: dict, scene: dict | None = None) -> bytes:
    """Add ``extras`` to the nodes (and the scene) of a GLB (trimesh writes none on nodes).

    pygltflib leaves out keys whose value is ``None`` or empty (an unlabeled
    part's ``label``, an original's ``parents``). The buffer views of vertex and
    index data are marked as such (``target``), as the glTF validator advises.

    Parameters
    ----------
    glb : bytes
        A GLB.
    node_extras : dict
        Node name -> its extras.
    scene : dict, optional
        The extras of the default scene.

    Returns
    -------
    bytes
        The GLB with the extras.
    """
    from pygltflib import ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER, GLTF2

    gltf = GLTF2.load_from_bytes(glb)
    for mesh in gltf.meshes:
        for primitive in mesh.primitives:
            views = [(a, ARRAY_BUFFER) for a in vars(primitive.attributes).values()
                     if isinstance(a, int)]
            if primitive.indices is not None:
                views.append((primitive.indices, ELEMENT_ARRAY_BUFFER))
            for accessor, target in views:
                view = gltf.accessors[accessor].bufferView
                if view is not None:
                    gltf.bufferViews[view].target = target
    for node in gltf.nodes:
        if node.name in node_extras:
            node.extras = node_extras[node.name]
    if scene is not None and gltf.scenes:
        gltf.scenes[gltf.scene or 0].extras = scene
    return b"".join(gltf.save_to_bytes())


# --------------------------------------------------------------------------- OBJ, PLY, STL

def shape_obj(shape, mtl_name: str) -> tuple:
    """A shape as OBJ text with one group per part, and its MTL text.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        The shape.
    mtl_name : str
        File name of the MTL, as the OBJ's ``mtllib`` names it.

    Returns
    -------
    (str, str)
        The OBJ and the MTL.
    """
    pieces = part_pieces(shape, placed_vertices(shape))
    obj = io.StringIO()
    obj.write(f"# {shape.id}: one group per part, one material per functionality label; "
              "metres, +Y up, front +Z\n")
    obj.write(f"mtllib {mtl_name}\n")
    offset = 1
    for part, name, v, f in pieces:
        obj.write(f"g {name}\nusemtl {material_name(part.label)}\n")
        np.savetxt(obj, v, fmt="v %.9g %.9g %.9g")
        np.savetxt(obj, f + offset, fmt="f %d %d %d")
        offset += len(v)
    labels = list(dict.fromkeys(part.label for part, *_ in pieces))
    return obj.getvalue(), obj_materials(labels)


def obj_materials(labels) -> str:
    """The MTL of some labels: one diffuse material per label, in its (sRGB) colour."""
    from ..views.render_colours import label_colour

    lines = ["# one material per functionality label (FAME's label colours)"]
    for label in labels:
        r, g, b = label_colour(label)
        lines += [f"newmtl {material_name(label)}", f"Kd {r:.4f} {g:.4f} {b:.4f}",
                  "Ka 0 0 0", "Ks 0 0 0", "d 1", "illum 1"]
    return "\n".join(lines) + "\n"


def shape_ply(shape) -> bytes:
    """A shape as one binary PLY mesh (double vertices, face property ``part``), +Z up."""
    from .shape import write_mesh_ply

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "shape.ply"
        write_mesh_ply(path, placed_vertices(shape, y_up=False), shape.faces, shape.face_part)
        return path.read_bytes()


def shape_stl(shape) -> bytes:
    """A shape as one binary STL mesh, +Z up."""
    import trimesh

    mesh = trimesh.Trimesh(placed_vertices(shape, y_up=False), shape.faces, process=False)
    return mesh.export(file_type="stl")


# --------------------------------------------------------------------------- files

def export_format(path) -> str:
    """The format of an export target: its lower-case suffix, one of :data:`FORMATS`.

    Raises
    ------
    FameError
        For any other suffix.
    """
    suffix = Path(path).suffix.lower()
    if suffix not in FORMATS:
        *most, last = FORMATS
        raise FameError(f"unknown export format {suffix or '(no suffix)'!r}; expected a file "
                        f"ending in {', '.join(most)} or {last}", path)
    return suffix


def export_files(shape, path) -> dict:
    """The files an export to ``path`` writes, and their contents.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        The shape.
    path : str or os.PathLike
        The target; its suffix picks the format (an OBJ's MTL goes beside it,
        same stem, suffix ``.mtl``).

    Returns
    -------
    dict
        :class:`pathlib.Path` -> bytes, the main file first.
    """
    path = Path(path)
    fmt = export_format(path)
    if fmt == ".obj":
        mtl = path.with_suffix(".mtl")
        obj, materials = shape_obj(shape, mtl.name)
        return {path: obj.encode("utf-8"), mtl: materials.encode("utf-8")}
    make = {".glb": shape_glb, ".ply": shape_ply, ".stl": shape_stl}[fmt]
    return {path: make(shape)}


def check_target(path, source=None) -> Path:
    """Check an export target before anything is made or written.

    Parameters
    ----------
    path : str or os.PathLike
        The target file.
    source : str or os.PathLike, optional
        The shape's ``ID.json``: the export may not overwrite it or its mesh.

    Returns
    -------
    pathlib.Path
        The target.

    Raises
    ------
    FameError
        For an unknown suffix, a folder that does not exist, a target that is a
        folder, or one of the shape's own files.
    """
    path = Path(path)
    fmt = export_format(path)
    folder = path.parent
    if not folder.is_dir():
        raise FameError("output folder does not exist; expected an existing folder to write "
                        f"the {FORMATS[fmt]} into", folder)
    targets = [path, path.with_suffix(".mtl")] if fmt == ".obj" else [path]
    for target in targets:
        if target.is_dir():
            raise FameError("is a folder; expected a file name to write", target)
    if source is not None:
        from .shape import mesh_path

        own = {Path(source).resolve(), mesh_path(source).resolve()}
        clash = [t for t in targets if t.resolve() in own]
        if clash:
            raise FameError("is one of the shape's own files; expected another name to export "
                            "to", clash[0])
    return path


def export_shape(shape, path, source=None) -> list:
    """Write a shape to ``path`` in the format its suffix names, every file atomically.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        The shape.
    path : str or os.PathLike
        The target (``.glb``, ``.obj``, ``.ply`` or ``.stl``); an OBJ's MTL goes
        beside it.
    source : str or os.PathLike, optional
        The shape's ``ID.json``, which the export may not overwrite.

    Returns
    -------
    list of pathlib.Path
        The files written, the main file first.

    Raises
    ------
    FameError
        For a bad target (:func:`check_target`) or an unknown label; nothing
        is written then.
    """
    check_target(path, source)
    files = export_files(shape, path)
    with ExitStack() as stack:  # every file is renamed into place only when all are written
        for target, data in files.items():
            stack.enter_context(atomic_path(target)).write_bytes(data)
    return list(files)


def load_exportable(path):
    """Read the shape to export: an ``ID.json`` with its ``ID.ply`` beside it.

    Raises
    ------
    FameError
        Naming the file when it is not a shape, and what was expected.
    """
    from .shape import load_shape

    path = Path(path)
    expected = "expected a shape's part graph ID.json with its mesh ID.ply beside it"
    if path.suffix.lower() != ".json":
        raise FameError(f"is not a shape; {expected}", path)
    try:
        return load_shape(path)
    except FameError as exc:
        raise FameError(f"is not a shape ({exc.message}); {expected}", exc.path or path,
                        exc.field) from None


#: The media type of each download (:func:`download`).
MEDIA_TYPES = {".glb": "model/gltf-binary", ".obj": "application/zip",
               ".ply": "application/octet-stream", ".stl": "model/stl"}


def download(shape, fmt: str) -> tuple:
    """A shape as one file to download: ``fmt`` is ``glb``, ``obj``, ``ply`` or ``stl``.

    An OBJ comes as a zip of ``ID.obj`` and its ``ID.mtl`` (OBJ keeps its
    materials in a file of their own); the other formats as the file itself.

    Returns
    -------
    (str, str, bytes)
        The file name (``ID.glb``, ``ID.obj.zip``, ...), its media type and its
        contents.

    Raises
    ------
    FameError
        For an unknown format.
    """
    import zipfile

    fmt = export_format(f"{shape.id}.{fmt}")
    files = export_files(shape, f"{shape.id}{fmt}")
    if len(files) == 1:
        return f"{shape.id}{fmt}", MEDIA_TYPES[fmt], next(iter(files.values()))
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as archive:
        for path, data in files.items():
            archive.writestr(path.name, data)
    return f"{shape.id}{fmt}.zip", MEDIA_TYPES[fmt], out.getvalue()
