"""Import real part-segmented shapes into the shape format (the *segment* stage).

:func:`import_shape` turns one user model into ``ID.json`` + ``ID.ply``
(see :mod:`fame.geometry.shape`); :func:`import_tree` imports a folder of model
folders, collecting one error per failed model.

Summary
-------
A model is a **folder with one mesh per part** (optionally with a
``manifest.json``) or a **single mesh file** whose parts are found from a
label file, a PLY face property, OBJ groups / scene nodes or, for an
unsegmented mesh, its connected components. The import runs these steps, each
documented in its module:

* :mod:`.sources`: finding the parts of a model folder (the manifest's
  ``parts[].file`` in order, else every mesh file sorted by name; part files
  must stay inside the folder), telling a folder of models from one model,
  and the shape id (folder name or file stem, sanitised to ``[A-Za-z0-9_.-]``);
* :mod:`.meshes`: reading mesh files and finding the parts of a single mesh
  file (label file, PLY face property, OBJ groups / scene nodes, else
  connected components with crumbs merged);
* :mod:`.parts`: checking and cleaning every part mesh on its own
  (:func:`fame.geometry.cleaning.clean_mesh`); parts stay separate meshes;
* :mod:`.upright`: the up axis is the ``up_axis`` argument, else the
  manifest's ``up_axis``, else (or for ``auto``) detected from the geometry;
  a detection below :data:`KEEP_BELOW` confidence keeps the source's z
  (with a warning);
* :mod:`.normalise`: rotation of the up axis to +Z, then uniform scaling to a
  bounding-box diagonal of 1.0, the box centred on ``x = y = 0`` with its
  bottom on ``z = 0`` (recorded in ``meta["normalisation"]``, with the up
  axis, where it came from and, for a detection, its confidence);
* :mod:`.vocabulary`: part names (``data/part_words.yaml``, else ``part``) and
  the category (``category`` argument, else the manifest's word mapped with
  ``data/category_map.yaml``); labels are ``None``, unless
* :mod:`.truth`: the folder that holds a model folder has a ``truth.json``
  naming its parts (as the COSEG chairs do): then every part takes its word as
  its name and its functionality label (``meta.source.labels``: ``truth.json``);
* :mod:`.symmetry`: parts that are symmetric copies share a symmetry group
  ``"sym0"``, ``"sym1"``, ...

Errors
------
Every problem is one :class:`fame.errors.FameError` naming the file (and
field) at fault and what was expected: malformed or invalid manifest, missing
or unreadable part mesh, a manifest file name that points outside its folder,
an empty mesh, a zero-area part, non-finite coordinates, a label file whose
length does not match the face count, or, when the up axis is detected, a
flat shape (all points on a plane or a line). Everything is checked before anything
is written, so nothing is written for a model that fails.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import FameError
from ..geometry.shape import Part, Shape, save_shape
from .meshes import CRUMB_AREA, CRUMB_SIZE, PLY_PART_PROPERTIES, read_mesh_file
from .normalise import UP_ROTATIONS, normalise_meshes, parse_up_axis
from .parts import SourcePart, prepare_part
from .sources import (MANIFEST, MESH_SUFFIXES, is_model_tree, model_folders, read_part_folder,
                      shape_id_for)
from .symmetry import SYMMETRY_TOLERANCE, symmetry_groups
from .truth import TRUTH, model_truth
from .upright import AUTO, KEEP_BELOW, choose_up_axis, detect_up
from .vocabulary import (DATA_DIR, load_category_map, load_part_words, map_category, part_name,
                         resolve_category)

__all__ = [
    "AUTO", "CRUMB_AREA", "CRUMB_SIZE", "DATA_DIR", "KEEP_BELOW", "MANIFEST", "MESH_SUFFIXES",
    "PLY_PART_PROPERTIES", "SYMMETRY_TOLERANCE", "UP_ROTATIONS", "SourcePart", "build_shape",
    "choose_up_axis", "detect_up", "import_shape", "import_tree", "is_model_tree",
    "load_category_map", "load_part_words", "map_category", "parse_up_axis", "part_name",
    "prepare_part", "read_source", "resolve_category", "shape_id_for", "symmetry_groups",
    "TRUTH",
]


def import_shape(src, out_dir, *, shape_id=None, category=None, labels_file=None,
                 up_axis=None) -> Path:
    """Import one segmented model and write ``OUT_DIR/ID.json`` + ``ID.ply``.

    Parameters
    ----------
    src : str or os.PathLike
        A folder with one mesh per part (optionally with ``manifest.json``), or
        a single mesh file (see :mod:`fame.importer.sources` and
        :mod:`fame.importer.meshes` for how parts are found).
    out_dir : str or os.PathLike
        Output folder (created when the model is written).
    shape_id : str, optional
        Shape id; default the folder name or file stem. Sanitised to
        ``[A-Za-z0-9_.-]``.
    category : str, optional
        Category (from :data:`fame.vocab.CATEGORIES`, or a word of
        ``data/category_map.yaml``); overrides the manifest's category word.
    labels_file : str or os.PathLike, optional
        Per-face part labels for a single mesh file.
    up_axis : str, optional
        Up axis of the source (``x, y, z, -x, -y, -z``), or ``auto`` to detect
        it; overrides the manifest's ``up_axis``. Without either it is
        detected (see :func:`fame.importer.upright.choose_up_axis`).

    Returns
    -------
    pathlib.Path
        The written ``ID.json``.

    Raises
    ------
    FameError
        For any bad input; nothing is written then.
    """
    src = Path(src)
    sid = shape_id_for(src, shape_id)
    parts, source, manifest = read_source(src, labels_file)
    truth = model_truth(src, [p.source_file for p in parts]) if src.is_dir() else None
    if up_axis is not None and str(up_axis).strip().lower() != AUTO:
        parse_up_axis(up_axis)  # a bad argument fails before the parts are cleaned
    meshes = [prepare_part(p) for p in parts]
    up = choose_up_axis(up_axis, manifest.get("up_axis"), meshes, src)
    meshes, normalisation = normalise_meshes(meshes, up["up_axis"])
    normalisation.update(up)
    word = manifest.get("category")
    categories = resolve_category(category) if category is not None else map_category(word)
    shape = build_shape(sid, categories, parts, meshes, truth[0] if truth else None)
    source.update({"path": src.name, "category_word": word})
    if truth:
        source["labels"] = TRUTH
    if manifest.get("name") is not None:
        source["name"] = manifest["name"]
    shape.meta = {"source": source, "normalisation": normalisation}
    units = manifest.get("units")
    if units is not None:
        if isinstance(units, bool) or not isinstance(units, (int, float)) or not units > 0:
            raise FameError(f"manifest field 'units' is {units!r}; expected the metres of one "
                            "stored unit, a number > 0 (0.01 for centimetres)", src)
        shape.meta["size"] = {"metres_per_unit": round(float(units) / normalisation["scale"], 9),
                              "from": "manifest units"}
    json_path = Path(out_dir) / f"{sid}.json"
    save_shape(shape, json_path)
    return json_path


def read_source(src, labels_file=None):
    """Read the parts of a model, uncleaned, in source coordinates.

    Parameters
    ----------
    src : str or os.PathLike
        A folder of part meshes or a single mesh file.
    labels_file : str or os.PathLike, optional
        Per-face part labels for a single mesh file.

    Returns
    -------
    parts : list of SourcePart
    source : dict
        ``format`` and ``segmentation`` (and ``labels_file``) for ``meta["source"]``.
    manifest : dict
        The manifest (empty without one).
    """
    src = Path(src)
    if not src.exists():
        raise FameError("source not found; expected a mesh file or a folder of part meshes", src)
    if src.is_dir():
        if labels_file is not None:
            raise FameError("a label file applies to a single mesh file, not to a folder",
                            labels_file)
        return read_part_folder(src)
    parts, source = read_mesh_file(src, labels_file)
    return parts, source, {}


def import_tree(src, out_dir, **kw):
    """Import a folder of model folders, or a single model.

    Parameters
    ----------
    src : str or os.PathLike
        A folder whose sub-folders are models (e.g. the IKEA folder), or one
        model (see :func:`import_shape`).
    out_dir : str or os.PathLike
        Output folder.
    **kw
        Passed to :func:`import_shape` (``shape_id`` only for a single model).

    Returns
    -------
    written : list of pathlib.Path
        The ``ID.json`` of every imported model.
    errors : list of FameError
        One error per model that failed (and wrote nothing).
    """
    src = Path(src)
    if not is_model_tree(src):
        return _import_all([src], out_dir, kw)
    if kw.get("shape_id") is not None:
        raise FameError("a shape id names one model; it cannot be given for a folder of models",
                        src, "shape_id")
    return _import_all(model_folders(src), out_dir, kw)


def _import_all(sources, out_dir, kw):
    """Import each of ``sources``, collecting errors; see :func:`import_tree`."""
    written, errors, used = [], [], {}
    for sub in sources:
        try:
            sid = shape_id_for(sub, kw.get("shape_id"))
            if sid in used:
                raise FameError(f"shape id {sid!r} is already used by {used[sid].name}", sub)
            written.append(import_shape(sub, out_dir, **kw))
            used[sid] = sub
        except FameError as exc:
            errors.append(exc)
        except Exception as exc:  # a broken model must not stop the batch
            errors.append(FameError(f"import failed: {type(exc).__name__}: {exc}", sub))
    return written, errors


def build_shape(shape_id: str, categories: list, parts: list, meshes: list,
                truth=None) -> Shape:
    """Assemble the :class:`Shape` from cleaned, normalised part meshes.

    Parameters
    ----------
    shape_id : str
    categories : list of str
    parts : list of SourcePart
        Source descriptions, one per mesh.
    meshes : list of trimesh.Trimesh
        Normalised part meshes.
    truth : list of dict, optional
        Per part its ``word`` and ``label`` (:func:`fame.importer.truth.model_truth`):
        the part's name is the word's (through the part words) and its label the
        given one. Without it a part takes the name and label its source gives
        (:attr:`SourcePart.name`, :attr:`SourcePart.label`), else a name from its
        words and no label.
    """
    category = categories[0] if categories else None
    symmetry = symmetry_groups(meshes)
    if truth is None:
        truth = [{"word": None, "label": p.label} for p in parts]
    shape_parts = [Part(i, part_name([t["word"]], category) if t["word"]
                        else p.name or part_name(p.words, category),
                        t["label"], symmetry[i],
                        {"source_file": p.source_file, "source_words": list(p.words),
                         "source_group": p.group})
                   for i, (p, t) in enumerate(zip(parts, truth, strict=True))]
    return Shape.from_part_meshes(shape_id, categories, shape_parts, meshes)
