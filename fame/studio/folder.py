"""What the studio shows, read from a results folder: generations, shapes, lineage.

Everything here only reads. Ids that a request names are checked against the
folder's own files before any path is built from them, so that no request can
reach outside it.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from ..errors import FameError

#: What a shape id may look like (library ids, import ids, offspring ids ``genN_oNNNN``).
ID_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]{0,99}")
_OFFSPRING = re.compile(r"gen([1-9][0-9]*)_o[0-9]+")


class StudioError(FameError):
    """A request the studio refuses; ``status`` is its HTTP status (4xx)."""

    def __init__(self, message: str, status: int = 400):
        super().__init__(message)
        self.status = status


def _read(path) -> dict:
    try:
        return json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise FameError(f"cannot read {Path(path).name}: {exc}", path) from None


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
        if not (self.root / "gen0").is_dir():
            raise FameError("no evolution here (no gen0/): run the workflow first", self.root)

    # ------------------------------------------------------------------ paths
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

    def shape_generation(self, sid: str) -> int:
        """The generation a shape id belongs to (0: an initial parent); a 4xx if none has it."""
        if not isinstance(sid, str) or not ID_PATTERN.fullmatch(sid):
            raise StudioError(f"{sid!r} is not a shape id", 400)
        match = _OFFSPRING.fullmatch(sid)
        gen = int(match.group(1)) if match else 0
        folder = self.root / f"gen{gen}" / "offspring"
        if not (folder / f"{sid}.json").is_file():
            raise StudioError(f"no valid shape {sid!r} in this evolution", 404)
        return gen

    def shape_path(self, sid: str) -> Path:
        """The part graph ``ID.json`` of a valid shape (checked by :meth:`shape_generation`)."""
        return self.root / f"gen{self.shape_generation(sid)}" / "offspring" / f"{sid}.json"

    def thumbnail(self, gen: int, sid: str) -> Path:
        """A shape's picture in ``genN/thumbs/``; a 404 when it has not been drawn."""
        if self.shape_generation(sid) != gen:
            raise StudioError(f"{sid!r} is not a shape of generation {gen}", 404)
        path = self.root / f"gen{gen}" / "thumbs" / f"{sid}.png"
        if not path.is_file():
            raise StudioError(f"no thumbnail of {sid!r} yet (the workflow draws genN/thumbs/)", 404)
        return path

    # ------------------------------------------------------------------ views
    def _selected(self, n: int) -> dict:
        path = self.root / f"gen{n}" / "selected.json"
        return _read(path) if path.is_file() else {"ids": [], "by": None}

    def _user_file(self, name: str) -> list | None:
        """The entries of a user's file in ``selections/`` (``None`` without one)."""
        from ..evolution.selections import listed

        path = self.selections / name
        return [x for _, x in listed(path, name)] if path.is_file() else None

    def out_of_date(self, n: int) -> list:
        """Why generation ``n`` is not what a run would make now (empty when it is): it was bred
        from other parents than generation n-1's selection, or picks or constraints saved for
        it have not been run yet."""
        from ..evolution.selections import read_constraints

        if n == 0:
            return []
        plan = _read(self.root / f"gen{n}" / "crossover.json")
        parents = self._selected(n - 1).get("ids", [])
        why = []
        if plan.get("selected") != parents:
            why.append(f"it was bred from other parents than generation {n - 1}'s selection")
        picks = self._user_file(f"gen{n - 1}.txt")
        if picks is not None and picks != parents:
            why.append(f"the picks saved for generation {n - 1} have not been run yet")
        path = self.selections / f"gen{n}.constraints.txt"
        if path.is_file():
            try:
                saved = read_constraints(path)
            except FameError:
                saved = None
            if saved != plan.get("constraints"):
                why.append(f"the constraints saved for generation {n} have not been run yet")
        return why

    def generation(self, n: int) -> dict:
        """A generation's page: its valid offspring (ranked first), its picks and constraints."""
        from ..evolution.offspring import shape_ids
        from ..render import label_colour, legend_entries, ordered_labels
        from ..vocab import LABELS

        folder = self.generation_dir(n)
        selected = self._selected(n)
        thumbs = folder / "thumbs"
        if n == 0:
            graphs = {sid: _read(folder / "offspring" / f"{sid}.json")
                      for sid in shape_ids(folder)}  # the part graphs; no mesh is needed here
            entries = [{"id": sid, "rank": None, "status": "parent", "s_p": None, "s_m": None,
                        "labels": sorted({p["label"] for p in g["parts"] if p.get("label")}),
                        "categories": g["categories"], "parents": [], "operation": None,
                        "validity": None} for sid, g in graphs.items()]
            present = ordered_labels(p.get("label") for g in graphs.values() for p in g["parts"])
            constraints, counts = [], {"parents": len(graphs)}
        else:
            summary = _read(folder / "candidates.json")
            ranked = {e["id"]: e for e in _read(folder / "ranked.json")["shapes"]}
            valid = [c for c in summary["shapes"] if c["status"] in ("ranked", "not_diverse")]
            valid.sort(key=lambda c: (ranked[c["id"]]["rank"] if c["id"] in ranked else 10**9,
                                      c["id"]))
            entries = [{"id": c["id"], "rank": ranked.get(c["id"], {}).get("rank"),
                        "status": c["status"], "s_p": c.get("s_p"), "s_m": c.get("s_m"),
                        "labels": c.get("labels", []),
                        "categories": [ranked[c["id"]]["category"]] if c["id"] in ranked else [],
                        "parents": c.get("parents", []), "operation": c.get("operation"),
                        "validity": c.get("validity")} for c in valid]
            present = ordered_labels(x for e in entries for x in e["labels"])
            constraints, counts = summary.get("constraints", []), summary.get("statuses", {})
        chosen = set(selected.get("ids", []))
        for e in entries:
            e["selected"] = e["id"] in chosen
            e["thumbnail"] = (f"/thumb/{n}/{e['id']}.png"
                              if (thumbs / f"{e['id']}.png").is_file() else None)
        pick = self._user_file(f"gen{n}.txt")
        next_constraints = self._user_file(f"gen{n + 1}.constraints.txt")
        made = self.generations()
        return {"generation": n, "generations": made, "constraints": constraints,
                "counts": counts, "selected_by": selected.get("by"),
                "out_of_date": self.out_of_date(n), "offspring": entries,
                "selection_file": pick, "next_constraints": next_constraints,
                "next_made": n + 1 in made,
                "next_out_of_date": self.out_of_date(n + 1) if n + 1 in made else [],
                "labels": [{"name": x, "rgb": list(label_colour(x))} for x in LABELS],
                "legend": [{"name": name, "rgb": list(rgb)}
                           for name, rgb in legend_entries(present)]}

    def shape(self, sid: str) -> dict:
        """A shape's page: its parts with their colours, scores, partial shapes and lineage."""
        from ..render import label_colour, legend_entries, labels_present
        from ..shape import load_shape

        gen = self.shape_generation(sid)
        folder = self.root / f"gen{gen}"
        shape = load_shape(folder / "offspring" / f"{sid}.json")
        scores_path = folder / "scores" / f"{sid}.json"
        scores = _read(scores_path) if scores_path.is_file() else None
        categories = []
        if scores:
            for cat, s in sorted(scores["categories"].items(), key=lambda kv: -kv[1]["score"]):
                categories.append({"category": cat, "score": s["score"],
                                   "parts": s.get("best_parts", []),
                                   "whole": s.get("whole")})
        record_path = folder / "records" / f"{sid}.json"
        record = _read(record_path) if record_path.is_file() else {}
        return {"id": sid, "generation": gen, "categories": shape.categories,
                "parts": [{"id": p.id, "name": p.name, "label": p.label,
                           "rgb": list(label_colour(p.label))} for p in shape.parts],
                "s_p": scores and scores.get("s_p"), "s_m": scores and scores.get("s_m"),
                "theta": scores and scores.get("theta"), "scores": categories,
                "lineage": shape.lineage, "validity": record.get("validity"),
                "legend": [{"name": name, "rgb": list(rgb)}
                           for name, rgb in legend_entries(labels_present([shape]))],
                "model": f"/api/model/{sid}.glb"}

    def glb(self, sid: str) -> bytes:
        """A shape as binary glTF: one node ``part_ID`` per part in its label's colour, +Y up
        (glTF's convention; the project's +Z up turned about x)."""
        from ..shape import load_shape
        from .model import shape_glb

        return shape_glb(load_shape(self.shape_path(sid)))

    def lineage(self) -> dict:
        """The whole evolution as a tree: every valid shape, its parents, and the picks."""
        nodes, edges = [], []
        for n in self.generations():
            view = self.generation(n)
            for e in view["offspring"]:
                nodes.append({"id": e["id"], "generation": n, "rank": e["rank"],
                              "status": e["status"], "selected": e["selected"],
                              "s_p": e["s_p"], "thumbnail": e["thumbnail"]})
                edges += [{"from": p, "to": e["id"]} for p in e["parents"]]
        known = {x["id"] for x in nodes}
        return {"nodes": nodes, "edges": [e for e in edges if e["from"] in known]}
