"""Contact points between adjacent parts and the relation graph (seed 3.1.2).

Boundary points of a part pair are the points of one part that lie within
``threshold`` (1% of the shape's bounding-box diagonal) of the other part; their
union is the pair's boundary region. The spread of that region decides how many
contact points the pair gets, following the thesis's three kinds: four
(``corners``: the region spreads in two directions, e.g. a drawer in its
unit), two (``extremities``: it spreads in one, e.g. a back along the seat's
edge) or one (``single``: a leg under a seat). Each contact point is the
midpoint of the closest pair of points of the two parts in its piece of the
region (the centre, each end, or each corner quadrant).

Detection runs on a dense, deterministic sample of the mesh (``samples``
points, default 20000) rather than on the 2048 analysis points: at 1% of the
diagonal, 2048 points are too sparse to see thin joints reliably. Where the
boxes of two parts meet but that sample finds no close pair (a knob on a large
drawer front can fall between samples), the faces inside the boxes' overlap
are sampled again, densely, before the pair is declared apart.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from .sampling import sample_points

#: Samples per part in the overlap box of a pair that the dense sample missed.
REFINE_SAMPLES = 4000

#: Number of contact points of each kind.
KIND_POINTS = {"corners": 4, "extremities": 2, "single": 1}


def _pair_region(pa, pb, tree_a, tree_b, threshold):
    """Close point pairs between two parts, as ``(points of a, points of b)`` arrays."""
    da, ib = tree_b.query(pa, distance_upper_bound=threshold)
    db, ia = tree_a.query(pb, distance_upper_bound=threshold)
    near_a, near_b = np.isfinite(da), np.isfinite(db)
    first = np.concatenate([pa[near_a], pa[ia[near_b]]])
    second = np.concatenate([pb[ib[near_a]], pb[near_b]])
    return first, second


def _faces_in_box(vertices, faces, lo, hi):
    """Faces whose bounding boxes meet the box ``lo``-``hi``."""
    tri = vertices[faces]
    meet = (tri.max(axis=1) >= lo).all(axis=1) & (tri.min(axis=1) <= hi).all(axis=1)
    return faces[meet]


def _sample_in_box(vertices, faces, lo, hi, count, rng):
    """Area-uniform samples of the faces meeting a box, kept inside the box."""
    faces = _faces_in_box(vertices, faces, lo, hi)
    if len(faces) == 0:
        return np.empty((0, 3))
    tri = vertices[faces]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    if area.sum() <= 0:
        return np.empty((0, 3))
    pick = rng.choice(len(faces), size=count, p=area / area.sum())
    r = rng.random((count, 2))
    flip = r.sum(axis=1) > 1
    r[flip] = 1 - r[flip]
    t = tri[pick]
    pts = t[:, 0] + r[:, :1] * (t[:, 1] - t[:, 0]) + r[:, 1:] * (t[:, 2] - t[:, 0])
    return pts[((pts >= lo) & (pts <= hi)).all(axis=1)]


def _refined_region(shape, a, b, lo, hi, threshold, count, seed):
    """Close point pairs of parts ``a`` and ``b`` from a dense sample of their overlap box.

    Used when the shape-wide sample finds no close pair although the parts'
    boxes meet: a small part (a knob) on a large face can fall between samples.
    """
    rng = np.random.default_rng([seed, a, b])
    v, f = shape.vertices, shape.faces
    pa = _sample_in_box(v, f[shape.face_part == a], lo, hi, count, rng)
    pb = _sample_in_box(v, f[shape.face_part == b], lo, hi, count, rng)
    if len(pa) == 0 or len(pb) == 0:
        return pa[:0], pb[:0]
    return _pair_region(pa, pb, cKDTree(pa), cKDTree(pb), threshold)


def _kind(mid, spread):
    """Kind of contact from the principal extents of the boundary region."""
    centred = mid - mid.mean(axis=0)
    _, _, axes = np.linalg.svd(centred, full_matrices=False)
    proj = centred @ axes[:2].T
    extent = np.percentile(proj, 97, axis=0) - np.percentile(proj, 3, axis=0)
    if extent[1] > spread:
        return "corners", proj, extent
    if extent[0] > spread:
        return "extremities", proj, extent
    return "single", proj, extent


def _closest_midpoint(first, second, mask):
    """Midpoint of the closest pair among the masked pairs."""
    d = np.linalg.norm(first[mask] - second[mask], axis=1)
    i = int(np.argmin(d))
    return ((first[mask][i] + second[mask][i]) / 2), float(d[i])


def contact_points(first, second, spread):
    """Contact points of one part pair from its close point pairs.

    Parameters
    ----------
    first, second : (k, 3) float
        Matched close points on the two parts.
    spread : float
        Extent above which the boundary region counts as spread along a direction.

    Returns
    -------
    kind : str
        ``corners``, ``extremities`` or ``single``.
    points : (c, 3) float
        The contact points (4, 2 or 1).
    """
    mid = (first + second) / 2
    if len(mid) < 3:
        return "single", np.array([_closest_midpoint(first, second, np.ones(len(mid), bool))[0]])
    kind, proj, extent = _kind(mid, spread)
    if kind == "single":
        masks = [np.ones(len(mid), bool)]
    elif kind == "extremities":
        t = proj[:, 0]
        lo, hi = np.percentile(t, [15, 85])
        masks = [t <= lo, t >= hi]
    else:
        u = proj / np.maximum(extent / 2, 1e-12)
        outer = np.abs(u).min(axis=1) >= np.percentile(np.abs(u).min(axis=1), 50)
        masks = [outer & (np.sign(u[:, 0]) == sx) & (np.sign(u[:, 1]) == sy)
                 for sx in (-1, 1) for sy in (-1, 1)]
        if not all(m.any() for m in masks):  # a ring or an odd region: fall back to ends
            t = proj[:, 0]
            lo, hi = np.percentile(t, [15, 85])
            kind, masks = "extremities", [t <= lo, t >= hi]
    pts = [_closest_midpoint(first, second, m)[0] for m in masks if m.any()]
    return kind, np.array(pts)


def find_contacts(shape, threshold_fraction=0.01, spread_fraction=0.05, samples=20000, seed=0):
    """Detect contacts between all part pairs of a shape.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        The shape.
    threshold_fraction : float
        Boundary threshold as a fraction of the bounding-box diagonal (thesis: 1%).
    spread_fraction : float
        Extent of a boundary region, as a fraction of the diagonal, above which
        it counts as spread along a direction (decides 4 / 2 / 1 contact points).
    samples : int
        Dense sample size used for detection.
    seed : int
        Seed of the dense sample.

    Returns
    -------
    dict
        The contacts artefact (see ``schemas/contacts.schema.json``).
    """
    lo, hi = shape.vertices.min(axis=0), shape.vertices.max(axis=0)
    diag = float(np.linalg.norm(hi - lo))
    threshold = threshold_fraction * diag
    cloud = sample_points(shape, samples, min_per_part=64, seed=seed)
    ids = shape.part_ids
    pts = {pid: cloud.points[cloud.part == pid] for pid in ids}
    box = {pid: (p.min(axis=0) - threshold, p.max(axis=0) + threshold) for pid, p in pts.items()}
    trees = {}
    pairs = []
    for i, a in enumerate(ids):
        for b in ids[i + 1:]:
            if (np.maximum(box[a][0], box[b][0]) > np.minimum(box[a][1], box[b][1])).any():
                continue
            for pid in (a, b):
                if pid not in trees:
                    trees[pid] = cKDTree(pts[pid])
            first, second = _pair_region(pts[a], pts[b], trees[a], trees[b], threshold)
            if len(first) == 0:
                lo = np.maximum(box[a][0], box[b][0])
                hi = np.minimum(box[a][1], box[b][1])
                first, second = _refined_region(shape, a, b, lo, hi, threshold, REFINE_SAMPLES,
                                                seed)
            if len(first) == 0:
                continue
            kind, cpts = contact_points(first, second, spread_fraction * diag)
            gap = float(np.linalg.norm(first - second, axis=1).min())
            pairs.append({"parts": [a, b], "kind": kind, "boundary_points": int(len(first)),
                          "gap": round(gap, 6), "points": np.round(cpts, 6).tolist()})
    return {
        "format": "fame-contacts/1",
        "id": shape.id,
        "threshold": round(threshold, 8),
        "diagonal": round(diag, 8),
        "pairs": pairs,
        "graph": relation_graph_json(ids, pairs),
    }


def relation_graph_json(ids, pairs):
    """The relation graph as JSON: nodes, edges and whether it is connected."""
    g = relation_graph({"graph": {"nodes": list(ids), "edges": [p["parts"] for p in pairs]}})
    import networkx as nx

    comps = sorted(sorted(c) for c in nx.connected_components(g))
    return {"nodes": list(ids), "edges": [list(p["parts"]) for p in pairs],
            "connected": len(comps) == 1, "components": comps}


def relation_graph(contacts):
    """Build the relation graph (a :class:`networkx.Graph` over part ids) from a contacts artefact."""
    import networkx as nx

    g = nx.Graph()
    g.add_nodes_from(contacts["graph"]["nodes"])
    g.add_edges_from(tuple(e) for e in contacts["graph"]["edges"])
    return g


def box_pieces(boxes: dict, grow: float) -> int:
    """How many pieces parts fall into when two meet where their boxes, each grown by
    ``grow``, overlap (``boxes``: part id -> ``(lo, hi)``).

    A contact needs the two parts' boxes, grown by the threshold, to meet
    (:func:`find_contacts`), so where this is more than one the relation graph has more
    than one component too: a cheap test before the contacts are looked for.
    """
    import networkx as nx

    g = nx.Graph()
    g.add_nodes_from(boxes)
    ids = list(boxes)
    lo = {pid: np.asarray(boxes[pid][0], float) - grow for pid in ids}
    hi = {pid: np.asarray(boxes[pid][1], float) + grow for pid in ids}
    for i, a in enumerate(ids):
        for b in ids[i + 1:]:
            if not (np.maximum(lo[a], lo[b]) > np.minimum(hi[a], hi[b])).any():
                g.add_edge(a, b)
    return nx.number_connected_components(g)
