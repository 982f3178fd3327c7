"""``fame audit``: every shown shape of an evolution measured on its meshes.

The checks are measured on the geometry alone, never on the project's own
flags, so they can judge the evolution's placement and its filters:

* **overlap**: for every pair of parts of different original shapes
  (``meta.source``), the share of the smaller part's volume inside the other,
  measured on 2000 points inside it (:class:`Solid`: exactly for closed parts,
  500 points for closed parts that are not convex, on voxels at 1/64 of the
  shape's longest box side for parts that are not closed). Contacts
  touch, they do not overlap: at most :data:`LIMITS` ``overlap``.
* **scale**: every part against the part it came from (its original shape in
  ``gen0/``): per axis the ratio of box extents (crossover never rotates); the
  uniform scale is their geometric mean, in [0.4, 2.5], and the aspect change
  the largest ratio over the smallest, at most 4 (extents are floored at 2% of
  the part's box diagonal, so a flat panel's thickness does not decide it).
* **seat space**: above every ``sitting`` and ``lying`` part, the box over the
  middle of its footprint (20% off each side) from its top up to the largest of
  half its larger side, 0.3 of the shape's height and 0.6 m: at most 25% of its
  columns crossed by another part.
* **distinct**: the surface Chamfer distance (:func:`fame.evolution.clones.chamfer`:
  2048 points of each surface against 20000 of the other's, the mean of the two
  one-sided mean distances, over the shape's box diagonal) to each of its
  parents and to every shape shown before it is at least 1.2%.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..errors import FameError
from .clones import THRESHOLD

#: Thresholds of the checks (see the module doc).
LIMITS = {"overlap": 0.30, "scale_low": 0.4, "scale_high": 2.5, "aspect": 4.0,
          "seat_fill": 0.25, "chamfer": THRESHOLD}
#: Voxels along the longest side of a shape's box (parts that are not closed are voxelised).
VOXELS = 64
#: Points inside each part that the overlap is measured on (the share is within about 1%).
SAMPLES = 2000
#: Labels of the surfaces whose space above is checked.
SURFACES = ("sitting", "lying")


# ------------------------------------------------------------------ measures
class Solid:
    """One part as a solid: points inside it, its volume, and a test of which points it holds.

    A closed part (watertight once its duplicate vertices are merged) is tested
    exactly: by the half-spaces of its hull where it is convex (most parts:
    boards, legs, cushions), else by ray casting; any other part is voxelised at
    ``pitch`` and filled, and a point is inside when its voxel is.
    """

    def __init__(self, mesh, pitch: float):
        mesh = mesh.copy()
        mesh.merge_vertices()
        self.lo, self.hi = mesh.bounds
        self.closed = bool(mesh.is_watertight) and mesh.volume > 0
        self.mesh = mesh
        self.planes = None
        rng = np.random.default_rng(0)
        if self.closed:  # uniform points in the box, those inside kept
            if mesh.is_convex:
                from scipy.spatial import ConvexHull

                self.planes = ConvexHull(mesh.vertices).equations
            count = SAMPLES if self.planes is not None else SAMPLES // 4
            self.points = np.zeros((0, 3))
            for tries in (4 * count, 40 * count):
                pts = self.lo + rng.random((tries, 3)) * (self.hi - self.lo)
                self.points = pts[self.contains(pts)][:count]
                if len(self.points) >= count // 10:
                    break
            self.volume = float(mesh.volume)
        else:
            self.pitch = pitch
            filled = np.asarray(mesh.voxelized(pitch).fill().points)
            self.cells = {tuple(k) for k in np.round(filled / pitch).astype(np.int64)}
            self.volume = len(filled) * pitch ** 3
            keep = rng.permutation(len(filled))[:SAMPLES]
            self.points = filled[np.sort(keep)]

    def contains(self, points) -> np.ndarray:
        """``(n,) bool``: which points lie inside the part."""
        points = np.asarray(points, float)
        out = np.zeros(len(points), bool)
        near = np.all((points >= self.lo) & (points <= self.hi), axis=1)
        if near.any():
            if self.planes is not None:
                inside = points[near] @ self.planes[:, :3].T + self.planes[:, 3] <= 1e-12
                out[near] = inside.all(axis=1)
            elif self.closed:
                out[near] = self.mesh.contains(points[near])
            else:
                keys = np.round(points[near] / self.pitch).astype(np.int64)
                out[near] = [tuple(k) in self.cells for k in keys]
        return out


def solids(shape) -> dict:
    """Part id -> its :class:`Solid`, at 1/:data:`VOXELS` of the shape's longest box side."""
    pitch = float(np.ptp(shape.vertices, axis=0).max()) / VOXELS
    return {pid: Solid(shape.part_mesh(pid), pitch) for pid in shape.part_ids
            if (shape.face_part == pid).any()}


def _boxes_meet(a, b) -> bool:
    return bool(np.all(a.lo <= b.hi) and np.all(b.lo <= a.hi))


def worst_overlap(shape, parts: dict) -> dict:
    """The pair of parts of different original shapes that overlap most: the share of the
    smaller one's volume inside the other."""
    from .compose import source

    origins = {p.id: source(p, shape.id)["shape"] for p in shape.parts}
    worst = {"share": 0.0, "parts": None}
    ids = [pid for pid in shape.part_ids if pid in parts and len(parts[pid].points)]
    for i, a in enumerate(ids):
        for b in ids[i + 1:]:
            if origins[a] == origins[b] or not _boxes_meet(parts[a], parts[b]):
                continue
            small, big = (a, b) if parts[a].volume <= parts[b].volume else (b, a)
            share = float(parts[big].contains(parts[small].points).mean())
            if share > worst["share"]:
                worst = {"share": round(share, 4), "parts": [small, big],
                         "origins": [origins[small], origins[big]]}
    return worst


def _extents(vertices) -> np.ndarray:
    ext = np.ptp(vertices, axis=0)
    return np.maximum(ext, 0.02 * float(np.linalg.norm(ext)))


def scale_changes(shape, originals) -> list:
    """Per part: its uniform scale and aspect change against the part it came from.

    ``originals(shape_id)`` gives an original shape, or ``None`` when unknown.
    """
    from .compose import source

    out = []
    for part in shape.parts:
        origin = source(part, shape.id)
        source_id, source_part = origin["shape"], origin["part"]
        original = originals(source_id)
        if original is None or source_part not in original.part_ids:
            continue
        mine = _extents(shape.part_mesh(part.id).vertices)
        theirs = _extents(original.part_mesh(source_part).vertices)
        ratio = mine / theirs
        out.append({"part": part.id, "source": [source_id, source_part],
                    "uniform": round(float(np.prod(ratio) ** (1 / 3)), 4),
                    "aspect": round(float(ratio.max() / ratio.min()), 4)})
    return out


def seat_spaces(shape, parts: dict) -> list:
    """Per sitting or lying part: the share of the middle of its footprint that other parts
    cover above it (a column counts as covered when any other part crosses it in the space:
    a board over a seat blocks it, however thin)."""
    height = float(np.ptp(shape.vertices[:, 2]))
    pitch = float(np.ptp(shape.vertices, axis=0).max()) / VOXELS
    out = []
    for part in shape.parts:
        if part.label not in SURFACES or part.id not in parts:
            continue
        lo, hi = parts[part.id].lo, parts[part.id].hi
        side = hi[:2] - lo[:2]
        top = hi[2] + max(0.5 * float(side.max()), 0.3 * height, 0.6)
        axes = [np.arange(a + pitch / 2, b, pitch) for a, b in
                zip(lo[:2] + 0.2 * side, hi[:2] - 0.2 * side)]
        axes.append(np.arange(hi[2] + pitch / 8, top, pitch / 4))  # thin boards are met
        if any(len(a) == 0 for a in axes):
            continue
        cells = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
        filled = np.zeros(len(cells), bool)
        for pid, solid in parts.items():
            if pid != part.id:
                filled |= solid.contains(cells)
        covered = filled.reshape(len(axes[0]), len(axes[1]), len(axes[2])).any(axis=2)
        out.append({"part": part.id, "label": part.label,
                    "fill": round(float(covered.mean()), 4)})
    return out


def measure(shape, originals, parents: dict, shown: dict) -> tuple:
    """Every check of one shape, and its dense surface points: ``parents`` and ``shown`` map
    ids to ``(shape, points)``."""
    from . import clones

    parts = solids(shape)
    points = clones.dense_points(shape)
    scales = scale_changes(shape, originals)
    seats = seat_spaces(shape, parts)

    def nearest(group):
        sid, d = clones.nearest(points, {k: pts for k, (_, pts) in group.items()})
        return None if sid is None else {"id": sid, "chamfer": round(d, 5)}

    out = {"id": shape.id, "overlap": worst_overlap(shape, parts),
           "scale": {"parts": scales,
                     "lowest": min((s["uniform"] for s in scales), default=None),
                     "highest": max((s["uniform"] for s in scales), default=None),
                     "aspect": max((s["aspect"] for s in scales), default=None)},
           "seat_space": {"parts": seats, "worst": max((s["fill"] for s in seats),
                                                       default=None)},
           "nearest_parent": nearest(parents), "nearest_shown": nearest(shown)}
    out["passes"] = passes(out)
    out["pass"] = all(out["passes"].values())
    return out, points


def passes(m: dict) -> dict:
    """Which checks a measured shape passes (see :data:`LIMITS`)."""
    s, seat = m["scale"], m["seat_space"]["worst"]
    near = [x["chamfer"] for x in (m["nearest_parent"], m["nearest_shown"]) if x]
    return {"overlap": m["overlap"]["share"] <= LIMITS["overlap"],
            "scale": s["lowest"] is None or (LIMITS["scale_low"] <= s["lowest"]
                                             and s["highest"] <= LIMITS["scale_high"]
                                             and s["aspect"] <= LIMITS["aspect"]),
            "seat_space": seat is None or seat <= LIMITS["seat_fill"],
            "distinct": not near or min(near) >= LIMITS["chamfer"]}


def audit(results, shown: int = 24, log=print) -> dict:
    """Measure the first ``shown`` shapes of ``RESULTS/evolved/ranked.json`` (see module doc).

    Raises
    ------
    FameError
        Where the evolution has no union yet, or a shape it lists is missing.
    """
    from ..schemas import read_json
    from ..shape import load_shape
    from .offspring import paths

    results = Path(results)
    ranked_path = results / "evolved" / "ranked.json"
    if not ranked_path.is_file():
        raise FameError("no evolved union here: run the workflow first", ranked_path)
    entries = read_json(ranked_path, "ranked")["shapes"][:shown]
    cache = {}

    def load(sid, generation):
        if sid not in cache:
            path = paths(results / f"gen{generation}", sid)["shape"]
            cache[sid] = load_shape(path) if path.is_file() else None
        return cache[sid]

    def originals(sid):
        return load(sid, 0)

    from .clones import dense_points

    measured, seen, sampled = [], {}, {}
    for k, e in enumerate(entries, 1):
        shape = load(e["id"], e["generation"])
        if shape is None:
            raise FameError(f"{e['id']} is ranked but its shape is missing", ranked_path)
        parents = {}
        for pid in e.get("parents", []):
            parent = load(pid, e["generation"] - 1)
            if parent is not None:
                if pid not in sampled:  # parents are shared: each is sampled once
                    sampled[pid] = dense_points(parent)
                parents[pid] = (parent, sampled[pid])
        m, points = measure(shape, originals, parents, seen)
        m.update(rank=k, generation=e["generation"], s_p=e.get("s_p"))
        measured.append(m)
        seen[e["id"]] = (shape, points)
        failed = [c for c, ok in m["passes"].items() if not ok]
        log(f"[{k}/{len(entries)}] {e['id']}: {'passes' if m['pass'] else 'fails ' + ', '.join(failed)}")
    counts = {c: sum(not m["passes"][c] for m in measured) for c in
              ("overlap", "scale", "seat_space", "distinct")}
    import hashlib

    ranked_digest = hashlib.sha256(ranked_path.read_bytes()).hexdigest()
    return {"format": "fame-audit/1", "results": str(results), "ranked": ranked_digest,
            "shown": len(measured),
            "limits": LIMITS, "voxels": VOXELS,
            "pass": sum(m["pass"] for m in measured), "failed_by_check": counts,
            "shapes": measured}


def write_audit(results, out=None, shown: int = 24, log=print) -> dict:
    """:func:`audit`, written to ``RESULTS/evolved/audit.json`` (or ``out``)."""
    from ..atomic import write_json

    data = audit(results, shown, log)
    write_json(out or Path(results) / "evolved" / "audit.json", data)
    return data


def summary_line(data: dict) -> str:
    """One line of an audit's figures."""
    return (f"{data['pass']} of {data['shown']} shown shapes pass every check; failed: "
            + json.dumps(data["failed_by_check"]))
