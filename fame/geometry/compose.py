"""Composing two-parent hybrids from parts of two shapes: the crossover operators.

:func:`exchange` (part group exchange) and :func:`insert` (part group
insertion) are the thesis's crossover operations (3.2.1), placed by
:mod:`fame.geometry.placement`; :func:`join` also puts one shape's parts beside or on
top of another's, slid until they touch. Every hybrid records in its
``lineage`` the parents, their categories, the operation and which parts came
from which parent (what the simplified search reads).
"""

from __future__ import annotations

import numpy as np

from ..errors import FameError
from .shape import Part, Shape

#: Cell size (share of the larger box diagonal) of the slide-to-contact test.
CELL = 0.01


def _kept(shape, parts):
    """Vertices and faces (reindexed) and face parts of a subset of parts."""
    sub = shape.subset(parts)
    return sub.vertices, sub.faces, sub.face_part


def _surface(vertices, faces, count=20000, seed=0):
    """Area-weighted surface samples of a triangle mesh, plus its vertices."""
    from .solids import surface_points

    return surface_points(vertices, faces, count, seed)


def slide_to_contact(a_points, b_points, cell, axis=0) -> float:
    """The shift along ``axis`` that brings ``b`` against ``a`` from the positive side.

    Points are binned into cells across the other two axes; in every cell both
    occupy, the gap is ``min(b) - max(a)`` along ``axis``; ``b`` moves by minus
    the smallest gap, so the two touch (within one cell) where they come
    closest. If they share no cell, ``b`` is put against ``a``'s bounding box.
    """
    across = [k for k in range(3) if k != axis]

    def extreme(points, pick):
        keys = np.floor(points[:, across] / cell).astype(np.int64)
        order = np.lexsort(keys.T[::-1])
        keys, values = keys[order], points[order, axis]
        starts = np.r_[0, np.flatnonzero((np.diff(keys, axis=0) != 0).any(axis=1)) + 1]
        return {tuple(k): v for k, v in zip(keys[starts], pick.reduceat(values, starts))}

    a_max, b_min = extreme(a_points, np.maximum), extreme(b_points, np.minimum)
    gaps = [b_min[k] - a_max[k] for k in b_min.keys() & a_max.keys()]
    if not gaps:
        return float(a_points[:, axis].max() - b_points[:, axis].min())
    return -float(min(gaps))


#: Where :func:`join` puts the second shape's parts: beside the first (+X) or on top of it.
PLACEMENTS = ("beside", "on_top")


def join(a, parts_a, b, parts_b, shape_id: str, place: str = "beside") -> Shape:
    """A hybrid of ``parts_a`` of shape ``a`` and ``parts_b`` of shape ``b``, side by side.

    ``place="beside"``: ``b``'s parts stand on the floor, centred on ``a`` in
    Y, slid along -X until they touch ``a``. ``place="on_top"``: they are
    centred over ``a`` and lowered until they rest on it. Part ids of ``b`` are
    shifted past those of ``a``; symmetry groups are prefixed by the parent's
    id; the lineage records the parents, their categories and which hybrid
    parts each gave. (The crossover's placements are :func:`exchange` and
    :func:`insert`.)

    Raises
    ------
    FameError
        If a part list is empty or names unknown parts, or the placement is unknown.
    """
    if place not in PLACEMENTS:
        raise FameError(f"unknown placement {place!r}; choose from {', '.join(PLACEMENTS)}")
    va, fa, pa = _kept(a, parts_a)
    vb, fb, pb = _kept(b, parts_b)
    centre_a = (va.min(axis=0) + va.max(axis=0)) / 2
    vb = vb - (vb.min(axis=0) + vb.max(axis=0)) / 2  # b centred on the origin ...
    axis = 0 if place == "beside" else 2
    if place == "beside":  # ... then on the floor, centred on a in y, past a in x
        vb += np.array([va[:, 0].max() - vb[:, 0].min(), centre_a[1],
                        va[:, 2].min() - vb[:, 2].min()])
    else:  # ... then centred over a, above it
        vb += np.array([centre_a[0], centre_a[1], va[:, 2].max() - vb[:, 2].min()])
    diag = max(np.linalg.norm(np.ptp(va, axis=0)), np.linalg.norm(np.ptp(vb, axis=0)))
    vb[:, axis] += slide_to_contact(_surface(va, fa), _surface(vb, fb), CELL * diag, axis)
    return _assemble(a, parts_a, (va, fa, pa), b, parts_b, (vb, fb, pb), shape_id,
                     f"compose-{place.replace('_', '-')}", [])


def exchange(target, outgoing, donor, incoming, shape_id: str, contacts_target=None,
             contacts_donor=None, bounds=None, snapping: bool = True,
             span: bool = True) -> Shape:
    """Part group exchange: ``incoming`` parts of ``donor`` replace ``outgoing`` of ``target``.

    The incoming group is placed by :mod:`fame.geometry.placement` (box alignment, then
    contact refinement, the first fit whose scales stay in bounds) and, where it touches
    no kept part, moved against the nearest (:func:`snap`); it is not rotated. An incoming
    board (:func:`~fame.geometry.placement.is_board`) is first stretched across the gap
    between the kept parts that held the outgoing group (``span``,
    :func:`~fame.geometry.placement.span_fit`: a board in a cart's basket's place meets the
    posts that held the basket), unless that takes it out of bounds or ``bounds`` are the
    seed's own.

    Parameters
    ----------
    target, donor : fame.geometry.shape.Shape
    outgoing, incoming : iterable of int
        Part ids of the group leaving ``target`` and of the group coming from ``donor``.
    contacts_target, contacts_donor : dict, optional
        Their contacts artefacts (computed with the default parameters if not given).
    bounds : fame.geometry.placement.Bounds, optional
        How far a part may change against its source (the default bounds if not given;
        :data:`fame.geometry.placement.THESIS` is the seed's own placement).
    snapping : bool
        Move a group that touches no kept part against the nearest (:func:`snap`).

    Returns
    -------
    fame.geometry.shape.Shape
        The offspring; ``lineage.placement`` records whether the refinement held,
        how many contact pairs it matched and which fit was kept.

    Raises
    ------
    FameError
        If no part leaves, every part would leave, or a part id is unknown.
    """
    from . import placement
    from .preprocess import PreprocessParams, contacts

    outgoing = sorted(set(outgoing))
    keep = sorted(set(target.part_ids) - set(outgoing))
    if not outgoing:
        raise FameError("an exchange needs parts to replace", target.id)
    if not keep:
        raise FameError(f"exchanging parts {outgoing} would leave nothing of {target.id}",
                        target.id)
    if contacts_target is None:
        contacts_target = contacts(target, PreprocessParams())
    if contacts_donor is None:
        contacts_donor = contacts(donor, PreprocessParams())
    va, fa, pa = _kept(target, keep)
    vb, fb, pb = _kept(donor, incoming)
    vout = _kept(target, outgoing)[0]
    diagonal = float(np.linalg.norm(np.ptp(target.vertices, axis=0)))
    first = placement.initial_alignment(vb, vout)
    refined = placement.refine(first, placement.group_contacts(contacts_donor, incoming),
                               placement.group_contacts(contacts_target, outgoing), diagonal,
                               placement.box_ratio(vb, vout))
    priors = {pid: placement.prior_scale(donor.part(pid)) for pid in incoming}
    fits = ([("refined", refined)] if refined.refined else []) + [("initial", first)]
    fallback = ("source size", placement.source_size(first, refined, list(priors.values())))
    bounds = bounds or placement.BOUNDS
    if span and not bounds.restore and placement.is_board(vb):
        held = sorted({b if a in set(outgoing) else a for a, b in
                       (p["parts"] for p in contacts_target["pairs"])
                       if (a in set(outgoing)) != (b in set(outgoing))} - set(outgoing))
        spanned = placement.span_fit(vb, fits[0][1], placement.carriers(target, held))
        if spanned is not None:
            fits.insert(0, ("span", spanned))
    fit_name, placed = placement.choose_fit(fits, list(priors.values()), bounds, fallback)
    vb, scales = _place(vb, fb, pb, placed, priors,
                        placement.part_anchors(contacts_donor, incoming), bounds,
                        [p.id for p in donor.parts if p.label is not None])
    shift = snap(va, fa, vb, fb) if snapping else np.zeros(3)
    vb = vb + shift
    shape = _assemble(target, keep, (va, fa, pa), donor, incoming, (vb, fb, pb), shape_id,
                      "exchange", outgoing, scales)
    shape.lineage["placement"] = {"refined": placed.refined, "matched_contacts": placed.matched,
                                  "fit": fit_name, "transform": placed.to_json(),
                                  "snap": [round(float(x), 6) for x in shift]}
    return shape


#: A placed group farther than this share of the box diagonal from every kept part is
#: moved to meet the nearest one (:func:`snap`); what is nearer already touches.
SNAP_GAP = 0.005
#: The gap a snapped group keeps (share of the diagonal; contacts are found within 1%).
SNAP_LEFT = 0.002


def snap(kept_vertices, kept_faces, vertices, faces) -> np.ndarray:
    """The shift that brings a placed group against the kept parts, where it touches none.

    The closest pair of surface points of the group and of the kept parts gives the
    direction; the group moves along it until :data:`SNAP_LEFT` of the diagonal is
    left. A group already within :data:`SNAP_GAP` is not moved (zero shift).
    """
    from scipy.spatial import cKDTree

    kept = _surface(kept_vertices, kept_faces, 2000)
    moved = _surface(vertices, faces, 2000)
    diagonal = float(np.linalg.norm(np.ptp(np.concatenate([kept, moved]), axis=0)))
    distance, index = cKDTree(kept).query(moved)
    k = int(np.argmin(distance))
    if distance[k] <= SNAP_GAP * diagonal:
        return np.zeros(3)
    step = kept[index[k]] - moved[k]
    return step * (1 - SNAP_LEFT * diagonal / distance[k])


def _place(vertices, faces, face_part, placed, priors, anchors=None, bounds=None,
           labeled=()) -> tuple:
    """A group's vertices placed part by part (:func:`fame.geometry.placement.place_part`,
    about each part's ``anchors`` entry; ``labeled``: the parts with a label), and each
    part's new scale against its source."""
    from . import placement

    out, scales, anchors = vertices.copy(), {}, anchors or {}
    for pid in np.unique(face_part):
        used = np.unique(faces[face_part == pid])
        out[used], applied = placement.place_part(vertices[used], placed, priors[int(pid)],
                                                  anchors.get(int(pid)),
                                                  bounds or placement.BOUNDS,
                                                  int(pid) in set(labeled))
        scales[int(pid)] = priors[int(pid)] * applied
    return out, scales


def insert(target, donor, incoming, shape_id: str, contacts_donor=None, bounds=None,
           snapping: bool = True, span: bool = True) -> Shape:
    """Part group insertion: ``incoming`` parts of ``donor`` join the whole ``target``.

    The group goes where its offset to its labeled neighbours in ``donor``
    matches the offset to the parts of ``target`` with the same labels
    (:func:`fame.geometry.placement.insertion_placement`); where parts with those labels
    stand on both sides of it (legs, posts, side panels), it is stretched across the gap
    between them first (``span``, :func:`fame.geometry.placement.span_fit`: a board between
    a chair's legs meets them), unless that takes it out of bounds or ``bounds`` are the
    seed's own (:data:`~fame.geometry.placement.THESIS`). Its parts' scales are kept in
    ``bounds`` and the group is moved against the target where it touches nothing (as for
    :func:`exchange`); it is not rotated.

    Raises
    ------
    FameError
        If ``target`` has none of the labels of the group's neighbours (the
        insertion is impossible; the crossover drops such a candidate).
    """
    from . import placement
    from .preprocess import PreprocessParams, contacts

    if contacts_donor is None:
        contacts_donor = contacts(donor, PreprocessParams())
    if placement.is_casters(donor, incoming, contacts_donor) and not placement.rolls(target):
        return on_casters(target, donor, incoming, shape_id, contacts_donor, bounds)
    vb, fb, pb = _kept(donor, incoming)
    offsets = placement.context_offsets(donor, incoming, contacts_donor)
    placed = placement.insertion_placement(vb, offsets, target)
    if placed is None:
        raise FameError(f"cannot insert parts {sorted(incoming)} of {donor.id}: {target.id} has "
                        f"none of their neighbours' labels {sorted(offsets)}", target.id)
    priors = {pid: placement.prior_scale(donor.part(pid)) for pid in incoming}
    bounds = bounds or placement.BOUNDS
    fits = [("context", placed)]
    spanned = placement.span_fit(vb, placed, placement.carriers(
        target, [p.id for p in target.parts if p.label in offsets])) \
        if span and not bounds.restore else None
    if spanned is not None:
        fits.insert(0, ("span", spanned))
    fit_name, placed = placement.choose_fit(fits, list(priors.values()), bounds)
    vb, scales = _place(vb, fb, pb, placed, priors,
                        placement.part_anchors(contacts_donor, incoming), bounds)
    kept = _kept(target, target.part_ids)
    shift = snap(kept[0], kept[1], vb, fb) if snapping else np.zeros(3)
    vb = vb + shift
    shape = _assemble(target, target.part_ids, kept, donor, incoming,
                      (vb, fb, pb), shape_id, "insertion", [], scales)
    shape.lineage["placement"] = {"refined": False, "matched_contacts": 0,
                                  "anchors": placed.matched, "fit": fit_name,
                                  "transform": placed.to_json(),
                                  "snap": [round(float(x), 6) for x in shift]}
    return shape


def on_casters(target, donor, incoming, shape_id: str, contacts_donor: dict,
               bounds=None) -> Shape:
    """A set of casters (``incoming`` parts of ``donor``) put under ``target``, which is
    lifted onto them: an insertion whose contacts land on the parts the target stands on.

    Each caster (a connected piece of the set in its donor: a wheel and its axle) keeps its
    size in metres, the set no taller than
    :data:`~fame.geometry.placement.CASTER_HEIGHT`, within ``bounds``, and goes under one of the target's feet
    (:func:`~fame.geometry.placement.caster_places`); the target is lifted by the set's
    height, so that its feet rest on the casters. ``lineage.placement`` records the fit
    ``casters``, the number of casters and the lift.
    """
    import networkx as nx

    from . import placement
    from .units import metres_per_unit

    bounds = bounds or placement.BOUNDS
    incoming = sorted(set(incoming))
    graph = nx.Graph()
    graph.add_nodes_from(incoming)
    graph.add_edges_from(e for e in contacts_donor["graph"]["edges"]
                         if e[0] in graph and e[1] in graph)
    units = sorted(sorted(u) for u in nx.connected_components(graph))
    priors = {pid: placement.prior_scale(donor.part(pid)) for pid in incoming}
    lo_s, hi_s = bounds.scale
    uniform = {pid: float(np.prod(p)) ** (1 / 3) for pid, p in priors.items()}
    vb, fb, pb = _kept(donor, incoming)
    bottom = float(vb[:, 2].min())
    scale = metres_per_unit(donor) / metres_per_unit(target)
    height = float(vb[:, 2].max() - bottom) * metres_per_unit(donor)
    scale *= min(1.0, placement.CASTER_HEIGHT / max(height, 1e-9))
    scale = float(np.clip(scale, max(lo_s / u for u in uniform.values()),
                          min(hi_s / u for u in uniform.values())))
    unit_vertices = [np.unique(fb[np.isin(pb, u)]) for u in units]
    unit_boxes = [placement.box(vb[k]) for k in unit_vertices]
    floor = float(target.vertices[:, 2].min())
    places = placement.caster_places(unit_boxes, placement.grounded_boxes(target), scale)
    placed = vb.copy()
    for mine, (ulo, uhi), where in zip(unit_vertices, unit_boxes, places):
        middle = np.array([(ulo[0] + uhi[0]) / 2, (ulo[1] + uhi[1]) / 2, bottom])
        placed[mine] = np.array([where[0], where[1], floor]) + scale * (vb[mine] - middle)
    lift = scale * float(vb[:, 2].max() - bottom)
    va, fa, pa = _kept(target, target.part_ids)
    va = va + np.array([0.0, 0.0, lift])
    scales = {pid: priors[pid] * scale for pid in incoming}
    shape = _assemble(target, target.part_ids, (va, fa, pa), donor, incoming,
                      (placed, fb, pb), shape_id, "insertion", [], scales)
    shape.lineage["placement"] = {"refined": False, "matched_contacts": 0,
                                  "anchors": len(units), "fit": "casters",
                                  "transform": placement.Placement(
                                      np.zeros(3), np.zeros(3), np.full(3, scale)).to_json(),
                                  "lift": round(lift, 6), "snap": [0.0, 0.0, 0.0]}
    return shape


def source(part, shape_id: str) -> dict:
    """Where a part first came from: ``{"shape", "part", "symmetry"}`` of its original shape.

    A part of an offspring keeps the record it inherited (``meta.source``); a
    part of an original shape is its own source.
    """
    if "source" in part.meta:
        return dict(part.meta["source"])
    return {"shape": shape_id, "part": part.id, "symmetry": part.symmetry}


def inherited(part, shape_id: str, new_id: int) -> Part:
    """A copy of ``part`` of shape ``shape_id`` as a part of an offspring, with id ``new_id``.

    Its label is carried, never re-guessed; ``meta.source`` records the original
    shape and part; its symmetry group is named after the original shape
    (``chair_legs``), so a group keeps one name through every generation.
    """
    origin = source(part, shape_id)
    symmetry = part.symmetry and (part.symmetry if "source" in part.meta
                                  else f"{shape_id}_{part.symmetry}")
    return Part(new_id, part.name, part.label, symmetry, {**part.meta, "source": origin})


def _assemble(a, parts_a, mesh_a, b, parts_b, mesh_b, shape_id, operation, replaced,
              scales=None) -> Shape:
    """The hybrid shape of two placed meshes, with its parts, categories and lineage
    (``scales``: ``b``'s part id -> its new scale against its source, ``meta["scale"]``)."""
    (va, fa, pa), (vb, fb, pb) = mesh_a, mesh_b
    offset = max(a.part_ids) + 1
    key_b = b.id if b.id != a.id else f"{b.id}_b"  # a shape joined to itself
    parts = [inherited(p, a.id, p.id) for p in a.parts if p.id in set(parts_a)]
    parts += [inherited(p, key_b, p.id + offset) for p in b.parts if p.id in set(parts_b)]
    for part in parts[len(parts) - len(set(parts_b)):]:
        if scales and part.id - offset in scales:
            part.meta["scale"] = [round(float(x), 6) for x in scales[part.id - offset]]
    lineage = {"parents": [a.id, key_b], "operation": operation, "replaced": sorted(replaced),
               "parent_categories": {a.id: list(a.categories), key_b: list(b.categories)},
               "parent_parts": {a.id: sorted(parts_a), key_b: sorted(p + offset for p in parts_b)}}
    from .units import size_of

    size = size_of(a)  # an offspring keeps its target's units
    return Shape(shape_id, sorted(set(a.categories) | set(b.categories)), parts,
                 np.concatenate([va, vb]), np.concatenate([fa, fb + len(va)]),
                 np.concatenate([pa, pb + offset]), lineage,
                 {} if size["from"] == "library" else {"size": size})
