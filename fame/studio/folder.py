"""A results folder as the studio reads it: generations, the shapes their plans list, files.

Everything here only reads. A generation's shapes are the ones its plan lists
(``candidates.json``; generation 0: ``selected.json``), never what a folder
listing finds, so a file left by another plan is never served. Ids that a
request names are checked against those lists before any path is built from
them, so that no request can reach outside the folder.
"""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path

from ..errors import FameError

#: What a shape id may look like (library ids, import ids, offspring ids ``genN_TAG_oNNNN``).
ID_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]{0,99}")
#: Offspring ids of a folder made before ids carried their plan's tag (until it is re-run).
UNTAGGED_ID = re.compile(r"gen([1-9][0-9]*)_o[0-9]+")


class StudioError(FameError):
    """A request the studio refuses; ``status`` is its HTTP status (4xx). ``link`` is
    ``(URL, words)`` of a page that says more (a page's answer links to it)."""

    def __init__(self, message: str, status: int = 400, link: tuple | None = None):
        super().__init__(message)
        self.status = status
        self.link = link


class ResultsFolder:
    """A results folder of the evolution workflow (``results/`` by default).

    Parameters
    ----------
    root : path
        The folder that holds ``gen0/``, ``gen1/``, ...
    selections : path
        The user's selections folder (``selections/``): its pick and constraints
        files are shown as the current choice.
    """

    def __init__(self, root, selections="selections"):
        self.root = Path(root).resolve()
        self.selections = Path(selections)
        self._cache = {}
        if not (self.root / "gen0").is_dir():
            raise FameError("no evolution here (no gen0/): run the workflow first", self.root)

    # ------------------------------------------------------------------ reading
    def read(self, path) -> dict:
        """A JSON artefact, parsed once per version of the file (its size and change time).

        Raises
        ------
        FameError
            Naming the file by its place in the results folder.
        """
        path = Path(path)
        try:
            stat = path.stat()
            key = (str(path), stat.st_mtime_ns, stat.st_size)
            if self._cache.get(path, (None,))[0] != key:
                self._cache[path] = (key, json.loads(path.read_text(encoding="utf-8")))
        except (OSError, ValueError) as exc:
            raise FameError(f"cannot read {self.name(path)}: {exc}") from None
        return self._cache[path][1]

    def name(self, path) -> str:
        """A path as the user knows it: relative to the results folder."""
        path = Path(path)
        return str(path.relative_to(self.root)) if path.is_relative_to(self.root) else path.name

    def version(self, *paths) -> str:
        """A short digest of some files' contents (for URLs and ETags), cached per version."""
        h = hashlib.sha256()
        for path in paths:
            stat = Path(path).stat()
            key = ("digest", str(path), stat.st_mtime_ns, stat.st_size)
            if key not in self._cache:
                self._cache[key] = hashlib.sha256(Path(path).read_bytes()).hexdigest()
            h.update(self._cache[key].encode())
        return h.hexdigest()[:16]

    # ------------------------------------------------------------------ generations
    def generation_dir(self, n: int) -> Path:
        """The folder of generation ``n``; a 404 when it has not been made."""
        folder = self.root / f"gen{int(n)}"
        marker = "selected.json" if n == 0 else "candidates.json"
        if n < 0 or not (folder / marker).is_file():
            raise StudioError(f"generation {n} has not been made", 404)
        return folder

    def generations(self) -> list:
        """The numbers of the generations made, in order."""
        numbers = sorted(int(p.name[3:]) for p in self.root.glob("gen*")
                         if p.name[3:].isdigit())
        made = []
        for n in numbers:
            try:
                self.generation_dir(n)
            except StudioError:
                continue
            made.append(n)
        return made

    def selected(self, n: int) -> dict:
        """A generation's ``selected.json`` (an empty one before it is written)."""
        path = self.root / f"gen{n}" / "selected.json"
        return self.read(path) if path.is_file() else {"ids": [], "by": None}

    def summary(self, n: int) -> dict:
        """A generation's ``candidates.json`` (n >= 1)."""
        return self.read(self.generation_dir(n) / "candidates.json")

    def candidates(self, n: int) -> dict:
        """Id -> entry of every shape generation ``n`` lists: the initial parents (status
        ``parent``) or the plan's candidates with their status."""
        from ..evolution.selections import generation_ids

        if n == 0:
            return {sid: {"id": sid, "status": "parent"}
                    for sid in generation_ids(self.read(self.generation_dir(0) / "selected.json"))}
        return {c["id"]: c for c in self.summary(n)["shapes"]}

    # ------------------------------------------------------------------ one shape
    def locate(self, sid: str) -> tuple:
        """``(generation, entry)`` of any shape a plan lists, dropped ones included; a 4xx
        for an id no current plan lists."""
        from ..evolution.plans import OFFSPRING_ID

        if not isinstance(sid, str) or not ID_PATTERN.fullmatch(sid):
            raise StudioError(f"{sid!r} is not a shape id", 400)
        match = OFFSPRING_ID.fullmatch(sid)
        untagged = UNTAGGED_ID.fullmatch(sid)
        gen = int((match or untagged).group(1)) if match or untagged else 0
        try:
            entry = self.candidates(gen).get(sid)
        except StudioError:
            entry = None
        if entry is None:
            name = f"gen{gen}_{match.group(2)}" if match else None
            if name and (self.root / "replaced" / name).is_dir():
                by = self.replaced(name)["replaced_by"]
                which = (f"plan {by['tag']} of generation {by['generation']}" if by
                         else "another plan")
                raise StudioError(
                    f"no shape {sid!r} in this evolution: it belongs to plan {match.group(2)} "
                    f"of generation {gen}, which {which} replaced (see replaced/{name}/)", 404,
                    (f"/replaced/{name}", f"the replaced plan {name}"))
            raise StudioError(f"no shape {sid!r} in this evolution: no plan of it ever had "
                              "that id", 404)
        return gen, entry

    def shape_generation(self, sid: str) -> int:
        """The generation of a valid shape (an initial parent or a valid offspring); a 4xx for
        any other id, a dropped one saying why it was dropped."""
        from ..evolution.selections import VALID

        gen, entry = self.locate(sid)
        if entry["status"] not in (*VALID, "parent"):
            raise StudioError(f"{sid!r} was dropped: {entry.get('reason')}", 404)
        return gen

    def shape_path(self, sid: str) -> Path | None:
        """The part graph ``ID.json`` of a shape: a valid one's, a dropped one's where it was
        composed (``rejected/``); ``None`` for one dropped before it had a shape."""
        from ..evolution.offspring import paths

        gen, entry = self.locate(sid)
        valid = entry["status"] != "dropped"
        path = paths(self.root / f"gen{gen}", sid, valid)["shape"]
        return path if path.is_file() else None

    def thumbnail(self, gen: int, sid: str) -> Path:
        """A shape's picture in ``genN/thumbs/``; a 404 when it has not been drawn."""
        if self.shape_generation(sid) != gen:
            raise StudioError(f"{sid!r} is not a shape of generation {gen}", 404)
        path = self.root / f"gen{gen}" / "thumbs" / f"{sid}.png"
        if not path.is_file():
            raise StudioError(f"no thumbnail of {sid!r} yet (the workflow draws genN/thumbs/)", 404)
        return path

    def thumbnail_url(self, gen: int, sid: str) -> str | None:
        """The URL of a shape's picture, with a digest of the file in it (so that a remade
        picture is never taken from a browser's cache); ``None`` before it is drawn."""
        path = self.root / f"gen{gen}" / "thumbs" / f"{sid}.png"
        return f"/thumb/{gen}/{sid}.png?v={self.version(path)}" if path.is_file() else None

    def model_files(self, sid: str) -> list:
        """The files a shape's GLB is made of (its part graph and mesh); a 404 without them."""
        path = self.shape_path(sid)
        if path is None:
            raise StudioError(f"{sid!r} was dropped before it had a shape", 404)
        return [path, path.with_suffix(".ply")]

    def glb(self, sid: str) -> bytes:
        """A shape as binary glTF: one node ``part_ID`` per part in its label's colour, +Y up
        (glTF's convention; the project's +Z up turned about x)."""
        from ..geometry.shape import load_shape
        from .model import shape_glb

        return shape_glb(load_shape(self.model_files(sid)[0]))

    # ------------------------------------------------------------------ replaced plans
    def replaced_plans(self) -> list:
        """Every replaced plan (:func:`fame.evolution.replaced.listing`)."""
        from ..evolution.replaced import listing

        return listing(self.root)

    def replaced(self, name: str) -> dict:
        """One replaced plan by its folder's name (``genN_TAG``); a 404 for any other name
        (the name is checked against the listing before a path is built from it)."""
        from ..evolution.replaced import describe

        if not isinstance(name, str) or not ID_PATTERN.fullmatch(name) or not (
                self.root / "replaced" / name).is_dir():
            raise StudioError(f"no replaced plan {name!r} in this evolution", 404)
        return describe(self.root / "replaced" / name)

    def replaced_thumbnail(self, name: str, sid: str) -> Path:
        """A valid offspring's picture in a replaced plan's ``thumbs/``; a 404 otherwise."""
        from ..evolution.selections import valid_ids

        self.replaced(name)
        folder = self.root / "replaced" / name
        summary = folder / "candidates.json"
        if not summary.is_file() or sid not in valid_ids(self.read(summary)):
            raise StudioError(f"{sid!r} is not a valid offspring of the replaced plan {name}",
                              404)
        path = folder / "thumbs" / f"{sid}.png"
        if not path.is_file():
            raise StudioError(f"the replaced plan {name} has no picture of {sid!r}", 404)
        return path

    def user_file(self, name: str) -> list | None:
        """The entries of a user's file in ``selections/`` (``None`` without one)."""
        from ..evolution.selections import listed

        path = self.selections / name
        return [x for _, x in listed(path, name)] if path.is_file() else None
