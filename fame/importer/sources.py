"""Finding the parts of a model: folders, manifests and shape ids.

A model is either

* a **folder with one mesh per part** (any format trimesh reads: obj, ply, stl,
  off, glb, gltf), with an optional ``manifest.json`` (format:
  ``schemas/manifest.schema.json``, as in the IKEA real data). With a manifest
  the parts are exactly the manifest's ``parts[].file``, in order; without one,
  every mesh file of the folder, sorted by name, is one part; or
* a **single mesh file**, whose parts are found as :mod:`fame.importer.meshes`
  describes.

A part file name must stay inside its model folder: absolute names, drive
letters, ``..`` components and links that resolve outside the folder are
errors. A folder without a manifest and without mesh files of its own, with
at least one non-hidden sub-folder, is a folder of models
(:func:`is_model_tree`).

**Shape id**: the ``shape_id`` argument, else the folder name or file stem,
with every character outside ``[A-Za-z0-9_.-]`` replaced by ``_``
(:func:`shape_id_for`).
"""

from __future__ import annotations

import os
import re
from pathlib import Path

from ..errors import FameError
from ..schemas import read_json
from .meshes import load_mesh
from .parts import SourcePart


#: Mesh file suffixes that make a part (lower case).
MESH_SUFFIXES = (".obj", ".ply", ".stl", ".off", ".glb", ".gltf")

#: Name of the optional part manifest of a model folder.
MANIFEST = "manifest.json"


def is_model_tree(src) -> bool:
    """Return whether ``src`` is a folder of model folders.

    It is when it is a folder without ``manifest.json`` and without mesh files
    of its own that has at least one (non-hidden) sub-folder.
    """
    src = Path(src)
    if not src.is_dir() or (src / MANIFEST).exists() or mesh_files(src):
        return False
    return bool(model_folders(src))


def model_folders(folder) -> list:
    """Return the non-hidden sub-folders of ``folder``, sorted by name."""
    return sorted(p for p in Path(folder).iterdir() if p.is_dir() and not p.name.startswith("."))


def shape_id_for(src, shape_id=None) -> str:
    """Return the sanitised shape id of a source.

    Parameters
    ----------
    src : str or os.PathLike
        The model folder or mesh file.
    shape_id : str, optional
        Explicit id; default the folder name or file stem.
    """
    src = Path(src)
    raw = shape_id if shape_id is not None else (src.name if src.is_dir() else src.stem)
    clean = re.sub(r"[^A-Za-z0-9_.-]+", "_", str(raw)).strip("._-")
    return clean or "shape"


def mesh_files(folder) -> list:
    """Return the mesh files directly in ``folder``, sorted by name.

    Returns
    -------
    list of pathlib.Path
        Non-hidden files whose suffix is in :data:`MESH_SUFFIXES`.
    """
    return sorted(p for p in Path(folder).iterdir()
                  if p.is_file() and p.suffix.lower() in MESH_SUFFIXES
                  and not p.name.startswith("."))


def read_manifest(folder):
    """Read and validate ``folder/manifest.json``.

    Returns
    -------
    dict or None
        The manifest, or ``None`` when the folder has none.

    Raises
    ------
    FameError
        If it is malformed JSON or violates ``schemas/manifest.schema.json``.
    """
    path = Path(folder) / MANIFEST
    if not path.exists():
        return None
    return read_json(path, "manifest")


def read_part_folder(folder):
    """Read a folder with one mesh per part.

    Returns
    -------
    parts : list of SourcePart
        The parts, in manifest order or sorted by file name.
    source : dict
        ``format`` and ``segmentation`` for ``meta["source"]``.
    manifest : dict
        The manifest (empty without one).
    """
    folder = Path(folder)
    manifest = read_manifest(folder)
    if manifest is None:
        files = mesh_files(folder)
        if not files:
            raise FameError(f"no mesh files ({', '.join(s[1:] for s in MESH_SUFFIXES)}) "
                            "and no manifest.json in folder", folder)
        entries = [(part_file(folder, f.name, folder), {}) for f in files]
        segmentation = "files"
    else:
        path = folder / MANIFEST
        entries = [(manifest_part_file(folder, path, i, e), e)
                   for i, e in enumerate(manifest["parts"])]
        segmentation = "manifest"
    parts = [folder_part(folder, file, entry) for file, entry in entries]
    suffixes = sorted({f.suffix.lower().lstrip(".") for f, _ in entries})
    source = {"format": "folder/" + "+".join(suffixes), "segmentation": segmentation}
    return parts, source, manifest or {}


def manifest_part_file(folder, manifest_path, index, entry) -> Path:
    """Return the checked mesh path of manifest part ``index``.

    Raises
    ------
    FameError
        If the part has no file (marked missing), or its file points outside
        the folder, or does not exist.
    """
    field = f"parts/{index}/file"
    if "file" not in entry:
        src = entry.get("mesh_file")
        named = f"source mesh {src!r}" if src else "no source mesh named"
        raise FameError(f"part {index} has no mesh file: the manifest marks it missing ({named})",
                        manifest_path, field)
    return part_file(folder, entry["file"], manifest_path, field)


def part_file(folder, name: str, listed_in, field=None) -> Path:
    """Return ``folder/name`` after checking it is an existing file inside ``folder``.

    Parameters
    ----------
    folder : pathlib.Path
        The model folder.
    name : str
        File name relative to ``folder``.
    listed_in : pathlib.Path
        File that lists ``name`` (manifest or folder), named in errors.
    field : str, optional
        Field of ``listed_in`` holding ``name``.
    """
    try:
        name.encode("utf-8")
    except UnicodeEncodeError:  # a name whose bytes are not UTF-8 (Python keeps them escaped)
        shown = os.fsencode(name).decode("utf-8", errors="backslashreplace")
        raise FameError(f"part file name {shown!r} is not UTF-8; rename the file",
                        listed_in, field) from None
    rel = Path(name)
    if rel.is_absolute() or re.match(r"([A-Za-z]:)?[/\\]", name) or ".." in rel.parts:
        raise FameError(f"part file {name!r} points outside the model folder; "
                        "expected a file name inside it", listed_in, field)
    path = folder / rel
    if not path.resolve().is_relative_to(folder.resolve()):
        raise FameError(f"part file {name!r} resolves outside the model folder "
                        f"(to {path.resolve()}); expected a file inside it", listed_in, field)
    if not path.is_file():
        where = f" (listed in {Path(listed_in).name} [{field}])" if field else ""
        raise FameError(f"part mesh not found{where}", path)
    return path


def folder_part(folder, path, entry) -> SourcePart:
    """Load one part file of a folder as a :class:`SourcePart`."""
    words = entry["semantic_guess"] if "semantic_guess" in entry else [path.stem]
    if isinstance(words, str):
        words = [words]
    return SourcePart(load_mesh(path), path, "", path.relative_to(folder).as_posix(),
                      list(words or []), entry.get("body"))
