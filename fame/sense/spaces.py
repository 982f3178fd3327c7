"""People-sized spaces for every function, in metres, and stability in use.

A piece of furniture serves people of a fixed size, whatever its own size: a seat
needs room for a seated adult above it, a bed for a lying one, a table room for
the knees under it, a shelf a hand's way into its compartments, a cart a handle at
hand height; and it stays standing when used, not only when empty. :func:`spaces`
measures all of it on one shape and returns one :class:`~fame.sense.Finding` per
thing measured; a check that does not apply (a seat check on a shape without
seats) returns nothing.

Every size is in metres: a shape's units are turned into metres with
:func:`fame.geometry.units.metres_per_unit` (library shapes are made in metres).
Heights are measured from the floor, the shape's lowest point; +Z is up and fronts
face -Y. A room is *filled* by the share of its volume that other parts hold: the
room is sampled on a grid of points :data:`STEP` (0.02 m) apart, or the shape's
voxel pitch where that is finer, tested against the parts' solids
(:class:`fame.geometry.solids.Solid`, cached in the ``solids`` dict shared with
the other checks).

* ``seated_adult``: for each seat whose top is above the floor, a box
  :data:`SEAT_ROOM`, 0.40 m across (x), 0.36 m deep (y) and 0.80 m high, standing
  on the seat's top and centred on its footprint (the same box on a seat smaller
  than that). A seat is a ``sitting`` part, or a bench's slats side by side
  (:func:`seats`). Other parts fill at most :data:`FILL` (5%) of the box, and none
  cuts it in two: no single part crosses it from one side to the opposite one
  through its middle (:data:`MIDDLE`, :data:`CUT_SLICES`, :data:`CUT_REACH`), as
  a board or a post spanning the whole box does, however thin. Backs, handles and
  canopies belong over a seat and do not count (:data:`~fame.functionality.room.OPEN_LABELS`,
  :data:`~fame.functionality.room.OPEN_NAMES`, as in
  :mod:`fame.functionality.room`). Figure: the filled share.
* ``lying_adult``: for each ``lying`` part, a box :data:`BED_ROOM`, 1.6 m long
  along the part's longer horizontal side (cut to the part's length where it is
  shorter: a crib, a carrycot), 0.45 m across and 0.30 m high, on its top and
  centred on its footprint; at most :data:`FILL` filled. Backs, handles, canopies
  and pillows (:data:`BED_OPEN_NAMES`: the head lies on them) do not count.
  Figure: the filled share.
* ``knee_space``: under the top of a table or a desk (a ``placement`` part whose
  top is more than :data:`KNEE_TOP`, 0.65 m, above the floor, on a shape of a
  :data:`KNEE_KINDS` category; its largest such tops, :data:`KNEE_TOPS`), knee
  room :data:`KNEE_ROOM`: 0.45 m along an edge of the top, 0.40 m in from it (at
  most to the middle of the top: on a small table people sit on both sides), and
  0.60 m high, standing on the floor where a sitter's feet, knees and thighs are
  (at most up to the top's underside; a pencil drawer under a desk's top lies over
  the thighs). The room may lie anywhere along the front (-Y) edge or, where the
  front is closed, along any of the four edges. It is free when other parts fill
  at most :data:`KNEE_FILL` (10%) of it (a small table's legs, a pedestal's column
  and stretchers stand in it) and no single part shadows more than
  :data:`KNEE_WALL` (half) of it, seen from the sitter or from above its lowest
  :data:`KNEE_FEET` (0.15 m, where feet rest on a column's base): a panel or a
  board across the knees, however thin. Figure: the filled share of the best
  room.
* ``placement_room``: above a ``placement`` part with no board over it,
  :data:`PLACEMENT_ROOM` (0.25 m) of room over its footprint less :data:`INSET`
  of each side (as in :mod:`fame.functionality.room`), at most :data:`FILL`
  filled. Figure: the filled share.
* ``compartment_reach``: a ``placement`` part or a thin ``storage`` board (at most
  :data:`BOARD_THICK`, 0.06 m, thick) with another board or surface
  (:data:`COVERS`: ``placement``, ``storage``, ``sitting``, ``lying``) over at
  least :data:`COVER` (half) of its footprint is the floor of a compartment (a
  shelf's boards, a cabinet's, a table's or a bench's lower shelf). The
  compartment, the box from the board's top to the underside of the part over it
  and over the board's footprint, must be at least :data:`HAND` (0.05 m) high and
  open for a hand on at least one vertical side (front, back, left or right): at
  least :data:`OPEN_SIDE` (50%) of that side's face not covered by a part. Doors
  open (:data:`SIDE_OPEN_NAMES`); a compartment closed on every side under a lid
  with nothing over it is a chest, opened from above. Figure: the open share of
  its most open side (1 for a chest).
* ``cart_handle``: a shape with ``rolling`` parts of a :data:`HANDLE_KINDS` category
  (cart, stroller), or with a ``grasping`` part named ``handle``, has a
  ``grasping`` part whose top is :data:`HANDLE_LOW` to :data:`HANDLE_HIGH` (0.7 to
  1.3 m) above the floor and that lies at a side: within :data:`HANDLE_SIDE` (10%)
  of the shape's width or depth of that side of the box of what stands at the
  handle's height and above (a carrycot below a stroller's handle may reach
  farther back). Casters that a cart gave another object, with nothing else of it
  but their axles (:func:`casters_only`), need no handle. Figure: the handle's
  height, metres.
* ``wheels_on_ground``: on a shape with ``rolling`` parts, every wheel touches the
  ground: its lowest point lies within
  :data:`~fame.geometry.validity.GROUND_SHARE` (1%) of the shape's height plus
  :data:`GROUND_SLACK` (0.01 m) of the floor. Figure: the highest wheel bottom
  above the floor, metres.
* ``loaded_stability``: the shape stands in use. Its own mass, :data:`OWN_MASS`
  (15 kg), lies over its parts in proportion to their volumes, at their centroids
  (:func:`part_masses`). One load at a time is added: a seated adult,
  :data:`ADULT` (75 kg), at the front edge of each seat (the middle of that edge, the
  seat's top, :data:`SEAT_EDGE` in from it, where the forward overturning tests of EN
  1022 and ISO 7174 load a seat; the front is the side away from the seat's back,
  :func:`front_edge`, its lowest y where it has none; a seat at least two
  :data:`SEAT_PLACE` wide is loaded at the middle of the place at each end of that edge
  too: a bench on a small base in its middle tips when one sits at an end), and :data:`LOAD` (10 kg) at each corner of
  each ``placement`` part's top in turn (its extreme point towards the corner, a
  round top's too, :data:`LOAD_EDGE` in from both edges: a load rests on a top,
  not on its rim); the empty shape is one more case. The
  centre of mass of every case projects inside the support polygon, within
  :data:`TOLERANCE` (1 cm): the convex hull of the ground-touching vertices
  (those within :data:`~fame.geometry.validity.GROUND_SHARE` of the height plus
  :data:`ROCK` (0.03 m) of the floor: legs, a column stool's base, a sled's runners,
  wheels, and a real model's leg that ends a few centimetres short or a star base's
  raised arm tips, onto which it rocks; :func:`~fame.geometry.validity.inside_hull`). Rockers roll:
  a shape on
  ``rocking`` parts stands on their whole footprint. Figure: the signed distance,
  metres, of the worst case's centre of mass from the hull's edges (positive
  inside), held against 0 with the tolerance.

On the library (:func:`fame.library.generate`, ten shapes of each category of seeds
0 to 5, 7 and 11) every shape passes every check. Of the 217 real COSEG chairs (their
people's labels, sizes from ``data/category_sizes.yaml``) every seat has its room and
182 stand loaded: most of the rest stand on a pedestal far narrower than the seat, or
on three legs, and tip with an adult at the seat's front.
"""

from __future__ import annotations

import numpy as np

from . import Finding
from ..functionality.room import INSET, OPEN_LABELS, OPEN_NAMES
from ..geometry.units import metres_per_unit
from ..geometry.validity import GROUND_SHARE, inside_hull

#: Largest share of a person's (or a load's) room that other parts may fill.
FILL = 0.05
#: A seated adult's room above a seat, metres: across (x), deep (y), high (z).
SEAT_ROOM = (0.40, 0.36, 0.80)
#: Slats of one seat lie within this many metres of each other, side by side and in height.
SLAT_GAP = 0.03
#: The middle of a room (share of each side about its centre) that a part crossing
#: the room from side to side must pass through to cut it in two.
MIDDLE = 0.5
#: A part cuts a room in two when its points inside the room's middle reach every one
#: of this many slices along the room, from one side to the other.
CUT_SLICES = 8
#: ... and comes within this share of the room's side of both sides.
CUT_REACH = 0.05
#: A lying adult's room above a bed, metres: long (along the bed's longer horizontal
#: side; cut to the bed's length), across, high.
BED_ROOM = (1.6, 0.45, 0.30)
#: Parts that belong on a bed and never block a lying adult's room: pillows.
BED_OPEN_NAMES = ("pillow",)
#: A sitter's knee room under a table's top, metres: along the edge, in from the edge,
#: high (from the floor).
KNEE_ROOM = (0.45, 0.40, 0.60)
#: Largest share of a knee room that other parts may fill: legs, a pedestal's column and
#: stretchers stand in the knee rooms of a small table (the library's fill up to 5%).
KNEE_FILL = 0.10
#: A single part that shadows more than this share of a knee room, seen from the sitter
#: or from above, walls it off (a panel, a board across the knees), however thin.
KNEE_WALL = 0.5
#: Seen from above, a knee room is walled off only by what lies higher than this many
#: metres above the floor: feet rest on a column's base or a low footrest.
KNEE_FEET = 0.15
#: Tops higher than this many metres above the floor are worked at seated.
KNEE_TOP = 0.65
#: The categories whose tops need knee room (not a shelf's, a cabinet's or a TV bench's).
KNEE_KINDS = ("table", "desk")
#: A placement part's footprint area at least this share of the largest high top's is a
#: table's top too (two halves of a top).
KNEE_TOPS = 0.5
#: Free room above a placement part that has no board over it, metres.
PLACEMENT_ROOM = 0.25
#: A storage part at most this many metres thick is a board (a drawer or a basket is not).
BOARD_THICK = 0.06
#: A part with one of these labels (a board or a surface: a bench's seat over its lower
#: shelf) over at least :data:`COVER` of a board's footprint closes a compartment over it.
COVERS = ("placement", "storage", "sitting", "lying")
#: See :data:`COVERS`.
COVER = 0.5
#: Least share of one side of a compartment that must be open for a hand.
OPEN_SIDE = 0.5
#: Least height of a compartment, metres: a hand goes in.
HAND = 0.05
#: Parts that open and never close a compartment's side: doors.
SIDE_OPEN_NAMES = ("door",)
#: The categories that need a push handle.
HANDLE_KINDS = ("cart", "stroller")
#: A push handle's top lies this many metres above the floor: from ...
HANDLE_LOW = 0.7
#: ... to this (a tall adult's standing elbow height, and the library's tallest carts).
HANDLE_HIGH = 1.3
#: A handle lies at a side of the shape when it reaches within this share of the
#: shape's width (or depth) of that side of the box of what stands at the handle's
#: height and above.
HANDLE_SIDE = 0.1
#: A wheel, a foot or any vertex touches the ground when it lies within
#: :data:`~fame.geometry.validity.GROUND_SHARE` of the height plus this many metres of
#: the floor (a real model's legs end a centimetre apart: loaded, it rocks onto the
#: shorter one).
GROUND_SLACK = 0.01
#: A foot that ends this many metres above the floor (with the height's share) still
#: supports a loaded shape: the shape rocks onto it (a real model's short leg, a star
#: base's raised arm tips).
ROCK = 0.03
#: A seated adult, kg, at a seat's front edge.
ADULT = 75.0
#: ... pressing this many metres in from the seat's front edge (the forward overturning
#: test of EN 1022 and ISO 7174 loads a seat 60 mm from its front edge).
SEAT_EDGE = 0.06
#: The width of one sitter's place, metres: a seat at least two places wide (a bench, a
#: sofa) is loaded at the front edge of the place at each end too (EN 16139 and EN 1022
#: load each seating position of a unit for several people).
SEAT_PLACE = 0.5
#: A load on a placement part, kg, at each corner of its top in turn.
LOAD = 10.0
#: ... resting this many metres in from the top's edges, on both sides of the corner.
LOAD_EDGE = 0.05
#: The shape's own mass, kg, over its parts by volume.
OWN_MASS = 15.0
#: A centre of mass this many metres outside the support hull still stands.
TOLERANCE = 0.01
#: Spacing of the points a room is sampled at, metres (finer where the shape's voxels are).
STEP = 0.02
#: Voxels along the longest side of a shape's box (the parts' solids, as
#: :mod:`fame.functionality.room` and :mod:`fame.sense.crossing` make them).
VOXELS = 64
#: Names of the four vertical sides of a box: outward axis and direction.
SIDES = {"front": (1, -1), "back": (1, 1), "left": (0, -1), "right": (0, 1)}


def _ids(ids) -> str:
    """``part 3`` or ``parts 3, 5``."""
    ids = list(ids)
    return ("part " if len(ids) == 1 else "parts ") + ", ".join(str(int(i)) for i in ids)


def _fill(ids) -> str:
    """``part 3 fills`` or ``parts 3, 5 fill`` (``other parts fill`` for none)."""
    ids = list(ids)
    if not ids:
        return "other parts fill"
    return _ids(ids) + (" fills" if len(ids) == 1 else " fill")


def _pct(share) -> str:
    """A share as a whole percentage."""
    return f"{100 * share:.0f}%"


def _axis(a: float, b: float, step: float) -> np.ndarray:
    """Cell centres of ``[a, b]`` cut into cells about ``step`` long (at least one)."""
    n = max(1, int(np.ceil((b - a) / step - 1e-9)))
    return a + (np.arange(n) + 0.5) * (b - a) / n


class _Scene:
    """What every check of one shape measures with: boxes, units, floor, solids.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
    solids : dict or None
        Part id -> :class:`~fame.geometry.solids.Solid`, filled in as needed.
    """

    def __init__(self, shape, solids=None):
        self.shape = shape
        self.solids = {} if solids is None else solids
        v = shape.vertices
        self.lo, self.hi = v.min(axis=0), v.max(axis=0)
        self.floor = float(self.lo[2])
        self.height = float(self.hi[2] - self.lo[2])
        self.metres = metres_per_unit(shape)
        self.pitch = float((self.hi - self.lo).max()) / VOXELS or 1.0
        self.step = min(STEP / self.metres, self.pitch)
        self.part, self.verts, self.boxes = {}, {}, {}
        for p in shape.parts:
            mine = shape.face_part == p.id
            if not mine.any():
                continue
            pv = v[np.unique(shape.faces[mine])]
            self.part[p.id], self.verts[p.id] = p, pv
            self.boxes[p.id] = (pv.min(axis=0), pv.max(axis=0))

    def units(self, metres: float) -> float:
        """``metres`` in the shape's units."""
        return metres / self.metres

    def up(self, z: float) -> float:
        """Metres of height ``z`` above the floor."""
        return (float(z) - self.floor) * self.metres

    def ground(self) -> float:
        """How far above the floor a point still touches the ground, in the shape's units
        (:data:`~fame.geometry.validity.GROUND_SHARE` of the height plus
        :data:`GROUND_SLACK`)."""
        return GROUND_SHARE * self.height + self.units(GROUND_SLACK)

    def labelled(self, label) -> list:
        """The present parts with ``label``."""
        return [p for p in self.part.values() if p.label == label]

    def solid(self, pid):
        """The part's solid (made and cached where missing)."""
        if pid not in self.solids:
            from ..geometry.solids import Solid

            self.solids[pid] = Solid(self.shape.part_mesh(pid), self.pitch)
        return self.solids[pid]

    def overlapping(self, lo, hi, skip=()) -> list:
        """Ids of the parts (not in ``skip``) whose boxes reach into the box ``lo``-``hi``."""
        return [pid for pid, (plo, phi) in self.boxes.items() if pid not in skip
                and np.all(plo < hi) and np.all(phi > lo)]

    def occupancy(self, lo, hi, skip=()) -> tuple:
        """The box ``lo``-``hi`` sampled at :attr:`step`, and which samples each part holds.

        Returns
        -------
        points : (n, 3) float
            The cell centres, in C order over the grid.
        dims : tuple of int
            The grid's shape.
        masks : dict
            Part id -> ``(n,) bool`` for the parts (not in ``skip``) that hold any;
            only the samples inside a part's box are tested against its solid.
        """
        axes = [_axis(a, b, self.step) for a, b in zip(lo, hi)]
        dims = tuple(len(a) for a in axes)
        points = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
        masks = {}
        for pid in self.overlapping(lo, hi, skip):
            plo, phi = self.boxes[pid]
            cut = tuple(slice(int(np.searchsorted(a, plo[k], "left")),
                              int(np.searchsorted(a, phi[k], "right")))
                        for k, a in enumerate(axes))
            sub = [a[c] for a, c in zip(axes, cut)]
            if any(len(a) == 0 for a in sub):
                continue
            pts = np.stack(np.meshgrid(*sub, indexing="ij"), axis=-1).reshape(-1, 3)
            inside = self.solid(pid).contains(pts)
            if inside.any():
                full = np.zeros(dims, bool)
                full[cut] = inside.reshape([len(a) for a in sub])
                masks[pid] = full.ravel()
        return points, dims, masks


def _filled(masks: dict, count: int) -> tuple:
    """The share of ``count`` points that any part holds, and the parts, most first."""
    if not masks:
        return 0.0, []
    union = np.any(np.stack(list(masks.values())), axis=0)
    order = sorted(masks, key=lambda pid: (-int(masks[pid].sum()), pid))
    return float(union.sum()) / count, order


def _ignored(scene, names=()) -> set:
    """Parts that belong over a person: backs, handles, canopies (and ``names``)."""
    return {pid for pid, p in scene.part.items()
            if p.label in OPEN_LABELS or p.name in OPEN_NAMES or p.name in names}


def _cuts(scene, pid, inside_pts, lo, hi) -> bool:
    """Whether part ``pid`` crosses the box ``lo``-``hi`` from one side to the opposite
    one through its middle (:data:`MIDDLE`, :data:`CUT_SLICES`, :data:`CUT_REACH`)."""
    solid = scene.solid(pid)
    pts = np.concatenate([inside_pts, solid.points])
    u = (pts - lo) / np.maximum(hi - lo, 1e-12)
    pts = u[np.all((u >= 0) & (u <= 1), axis=1)]
    for a in range(3):
        b, c = [k for k in range(3) if k != a]
        mid = (np.abs(pts[:, b] - 0.5) <= MIDDLE / 2) & (np.abs(pts[:, c] - 0.5) <= MIDDLE / 2)
        along = pts[mid, a]
        if len(along) == 0 or along.min() > CUT_REACH or along.max() < 1 - CUT_REACH:
            continue  # it stops short of a side
        slices = np.unique(np.minimum((along * CUT_SLICES).astype(int), CUT_SLICES - 1))
        if len(slices) == CUT_SLICES:
            return True
    return False


def seats(scene) -> list:
    """The seats of a shape: ``(part ids, lo (3,), hi (3,))`` each.

    A ``sitting`` part is a seat of its own; slats (parts narrower or shallower than
    :data:`SEAT_ROOM`) whose tops lie within :data:`SLAT_GAP` metres of each other's,
    side by side within :data:`SLAT_GAP` metres, make one seat together (a bench's
    slats).
    """
    w, d = scene.units(SEAT_ROOM[0]), scene.units(SEAT_ROOM[1])
    gap = scene.units(SLAT_GAP)
    parts = [p.id for p in scene.labelled("sitting")]
    slat = {q: bool(np.any(scene.boxes[q][1][:2] - scene.boxes[q][0][:2] < (w, d)))
            for q in parts}
    group = {q: q for q in parts}

    def root(q):
        while group[q] != q:
            q = group[q]
        return q

    for i, a in enumerate(parts):
        for b in parts[i + 1:]:
            (alo, ahi), (blo, bhi) = scene.boxes[a], scene.boxes[b]
            apart = np.maximum(0.0, np.maximum(alo[:2] - bhi[:2], blo[:2] - ahi[:2]))
            if slat[a] and slat[b] and abs(ahi[2] - bhi[2]) <= gap and np.all(apart <= gap):
                group[root(b)] = root(a)
    out = {}
    for q in parts:
        out.setdefault(root(q), []).append(q)
    found = []
    for ids in sorted(out.values()):
        lo = np.min([scene.boxes[q][0] for q in ids], axis=0)
        hi = np.max([scene.boxes[q][1] for q in ids], axis=0)
        found.append((ids, lo, hi))
    return found


def _seat_name(ids) -> str:
    """``seat part 3`` or ``seat parts 0, 1``."""
    return "seat " + _ids(ids)


def seated_adult(scene) -> list:
    """``seated_adult`` findings: a seated adult's room above each seat (module doc)."""
    out = []
    w, d, h = (scene.units(s) for s in SEAT_ROOM)
    skip = _ignored(scene)
    for ids, slo, shi in seats(scene):
        if shi[2] <= scene.floor + scene.ground():
            continue  # a seat on the floor: no one sits in it
        cx, cy = (slo[:2] + shi[:2]) / 2
        lo = np.array([cx - w / 2, cy - d / 2, shi[2]])
        hi = np.array([cx + w / 2, cy + d / 2, shi[2] + h])
        pts, _, masks = scene.occupancy(lo, hi, skip | set(ids))
        fill, by = _filled(masks, len(pts))
        cut = [pid for pid in by if _cuts(scene, pid, pts[masks[pid]], lo, hi)]
        passed = fill <= FILL and not cut
        room = f"the seated adult's room above {_seat_name(ids)}"
        if cut:
            detail = (f"{_ids(cut)} cut{'s' if len(cut) == 1 else ''} {room} in two, "
                      f"crossing it from side to side through its middle ({_pct(fill)} of "
                      f"it filled, at most {_pct(FILL)})")
        elif not passed:
            detail = f"{_fill(by)} {_pct(fill)} of {room} (at most {_pct(FILL)})"
        else:
            detail = (f"other parts fill {_pct(fill)} of {room} "
                      f"({SEAT_ROOM[0]:.2f} x {SEAT_ROOM[1]:.2f} x {SEAT_ROOM[2]:.2f} m; "
                      f"at most {_pct(FILL)})")
        out.append(Finding("seated_adult", passed, fill, FILL, detail,
                           cut + [p for p in by if p not in cut] if not passed else []))
    return out


def lying_adult(scene) -> list:
    """``lying_adult`` findings: a lying adult's room above each bed (module doc)."""
    out = []
    skip = _ignored(scene, BED_OPEN_NAMES)
    for bed in scene.labelled("lying"):
        blo, bhi = scene.boxes[bed.id]
        long = int(np.argmax(bhi[:2] - blo[:2]))
        size = np.zeros(3)
        size[long] = min(scene.units(BED_ROOM[0]), float(bhi[long] - blo[long]))
        size[1 - long] = scene.units(BED_ROOM[1])
        size[2] = scene.units(BED_ROOM[2])
        centre = np.array([*(blo[:2] + bhi[:2]) / 2, bhi[2] + size[2] / 2])
        lo, hi = centre - size / 2, centre + size / 2
        pts, _, masks = scene.occupancy(lo, hi, skip | {bed.id})
        fill, by = _filled(masks, len(pts))
        passed = fill <= FILL
        room = (f"the lying adult's room ({size[long] * scene.metres:.2f} x {BED_ROOM[1]:.2f}"
                f" x {BED_ROOM[2]:.2f} m) above {bed.name} part {bed.id}")
        who = _fill(by if not passed else [])
        out.append(Finding("lying_adult", passed, fill, FILL,
                           f"{who} {_pct(fill)} of {room} (at most {_pct(FILL)})",
                           by if not passed else []))
    return out


def _work_tops(scene) -> list:
    """The tops of a table or desk that people sit at (``knee_space``, module doc)."""
    if not set(scene.shape.categories) & set(KNEE_KINDS):
        return []
    high = [p for p in scene.labelled("placement")
            if scene.up(scene.boxes[p.id][1][2]) > KNEE_TOP]
    area = {p.id: float(np.prod(scene.boxes[p.id][1][:2] - scene.boxes[p.id][0][:2]))
            for p in high}
    return [p for p in high if area[p.id] >= KNEE_TOPS * max(area.values())]


def _windows(counts, cells: int) -> np.ndarray:
    """Sums of ``counts`` over every run of ``cells`` consecutive entries."""
    return np.convolve(counts, np.ones(cells), mode="valid")


def _knee_side(scene, top, side) -> dict:
    """The best knee room along one edge of a top: the window along the edge that no
    part walls off and that is least filled (:func:`knee_space`).

    Returns
    -------
    dict
        ``fill`` (share of the room's volume filled), ``wall`` (the part that shadows
        more than :data:`KNEE_WALL` of it, or ``None``), ``by`` (the parts in it,
        most first) and ``high`` (metres of height the room has).
    """
    tlo, thi = scene.boxes[top.id]
    axis, sign = SIDES[side]
    along = 1 - axis
    width, deep, high = (scene.units(s) for s in KNEE_ROOM)
    deep = min(deep, 0.5 * float(thi[axis] - tlo[axis]))
    under = max(min(float(tlo[2]), scene.floor + high), scene.floor + scene.step)
    lo, hi = np.array(tlo, float), np.array(thi, float)
    lo[2], hi[2] = scene.floor, under
    if sign < 0:
        hi[axis] = tlo[axis] + deep
    else:
        lo[axis] = thi[axis] - deep
    if hi[along] - lo[along] < width:  # a narrow edge: the room, centred, reaches past it
        mid = (lo[along] + hi[along]) / 2
        lo[along], hi[along] = mid - width / 2, mid + width / 2
    _, dims, masks = scene.occupancy(lo, hi)  # the top too, where it reaches down
    grid = {pid: m.reshape(dims) for pid, m in masks.items()}
    cells = max(1, min(dims[along], int(round(dims[along] * width / (hi[along] - lo[along])))))
    starts = dims[along] - cells + 1
    if not grid:
        return {"fill": 0.0, "wall": None, "by": [], "high": scene.up(under)}
    other = tuple(k for k in range(3) if k != along)
    union = np.any(np.stack(list(grid.values())), axis=0)
    fill = _windows(union.sum(axis=other), cells) / (cells * dims[other[0]] * dims[other[1]])
    shadow = np.zeros(starts)  # the largest share of the room one part shadows
    owner = np.full(starts, -1)
    feet = int(np.searchsorted(_axis(lo[2], hi[2], scene.step),
                               scene.floor + scene.units(KNEE_FEET)))
    for pid, g in grid.items():
        for k in other:  # seen from the sitter (along the depth) and from above the feet
            seen = (g if k != 2 else g[:, :, feet:]).any(axis=k)  # the edge's axis, one left
            left = 3 - k - along
            per = seen.sum(axis=1 if along < left else 0)
            rest = dims[left]
            share = _windows(per, cells) / (cells * rest)
            better = share > shadow
            shadow[better], owner[better] = share[better], pid
    walled = shadow > KNEE_WALL
    best = int(np.lexsort((fill, walled))[0])
    window = range(best, best + cells)
    by = {pid: int(np.take(g, window, axis=along).sum()) for pid, g in grid.items()}
    return {"fill": float(fill[best]), "wall": int(owner[best]) if walled[best] else None,
            "by": [q for q in sorted(by, key=lambda q: (-by[q], q)) if by[q]],
            "high": scene.up(under)}


def knee_space(scene) -> list:
    """``knee_space`` findings: knee room under each table or desk top (module doc)."""
    out = []
    for top in _work_tops(scene):
        sides = {side: _knee_side(scene, top, side) for side in SIDES}

        def rank(side):
            m = sides[side]
            return (m["wall"] is not None or m["fill"] > KNEE_FILL, m["fill"],
                    list(SIDES).index(side))

        best = min(sides, key=rank)
        m = sides[best]
        passed = not rank(best)[0]
        room = (f"the knee room ({KNEE_ROOM[0]:.2f} x {KNEE_ROOM[1]:.2f} x "
                f"{min(m['high'], KNEE_ROOM[2]):.2f} m) under {top.name} part {top.id}")
        if passed:
            detail = (f"{room} is {_pct(m['fill'])} filled at its {best} edge "
                      f"(at most {_pct(KNEE_FILL)}) and no part walls it off")
            culprits = []
        elif m["wall"] is not None:
            culprits = [m["wall"]] + [q for q in m["by"] if q != m["wall"]]
            detail = (f"{room} is walled off at every edge: at the least blocked, the "
                      f"{best}, part {m['wall']} shadows more than {_pct(KNEE_WALL)} of it "
                      f"and {_fill(m['by'])} {_pct(m['fill'])}")
        else:
            culprits = m["by"]
            detail = (f"{room} is filled at every edge: {_fill(m['by'])} "
                      f"{_pct(m['fill'])} of it at the least filled, the {best} "
                      f"(at most {_pct(KNEE_FILL)})")
        out.append(Finding("knee_space", passed, m["fill"], KNEE_FILL, detail, culprits))
    return out


def _is_board(scene, part) -> bool:
    """Whether a placement or storage part is a board a compartment stands on (module
    doc): any placement part, a thin storage part with a floor-like footprint."""
    if part.label == "placement":
        return True
    if part.label != "storage":
        return False
    lo, hi = scene.boxes[part.id]
    side = np.sort(hi[:2] - lo[:2])
    return bool((hi[2] - lo[2]) * scene.metres <= BOARD_THICK and side[0] >= 0.25 * side[1])


def _cover(scene, board):
    """The lowest placement or storage part that holds points over at least
    :data:`COVER` of a board's footprint (the compartment's ceiling): ``(part id, its
    underside)``, or ``None`` (a basket's wall round its bottom covers nothing)."""
    blo, bhi = scene.boxes[board.id]
    area = float(np.prod(bhi[:2] - blo[:2])) or 1e-300
    columns = np.stack(np.meshgrid(_axis(blo[0], bhi[0], scene.step),
                                   _axis(blo[1], bhi[1], scene.step), indexing="ij"),
                       axis=-1).reshape(-1, 2)
    found = []
    for pid, p in scene.part.items():
        if pid == board.id or p.label not in COVERS:
            continue
        plo, phi = scene.boxes[pid]
        over = np.clip(np.minimum(bhi[:2], phi[:2]) - np.maximum(blo[:2], plo[:2]), 0, None)
        if plo[2] >= bhi[2] - 0.5 * scene.step and float(np.prod(over)) >= COVER * area:
            found.append((float(plo[2]), pid))
    for bottom, pid in sorted(found):
        plo, phi = scene.boxes[pid]
        zs = _axis(plo[2], phi[2], scene.step)
        pts = np.column_stack([np.repeat(columns, len(zs), axis=0),
                               np.tile(zs, len(columns))])
        held = scene.solid(pid).contains(pts).reshape(len(columns), len(zs)).any(axis=1)
        if held.mean() >= COVER:
            return pid, bottom
    return None


def _free_top(scene, pid) -> bool:
    """Whether nothing but handles lies over a part (a chest's lid, which lifts)."""
    lo, hi = scene.boxes[pid]
    skip = _ignored(scene) | {pid}
    for q, (qlo, qhi) in scene.boxes.items():
        if q not in skip and qlo[2] >= hi[2] - 0.5 * scene.step \
                and np.all(qlo[:2] < hi[:2]) and np.all(qhi[:2] > lo[:2]):
            return False
    return True


def _side_open(scene, lo, hi, side, skip) -> tuple:
    """The open share of one vertical side of the box ``lo``-``hi`` and the parts that
    cover it: a point of the face is covered where a part holds it or a point half a
    step or one and a half steps outside it or half a step inside."""
    axis, sign = SIDES[side]
    flo, fhi = np.array(lo, float), np.array(hi, float)
    face = hi[axis] if sign > 0 else lo[axis]
    flo[axis] = fhi[axis] = face
    axes = [_axis(a, b, scene.step) if k != axis else np.array([face])
            for k, (a, b) in enumerate(zip(flo, fhi))]
    pts = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    covered = np.zeros(len(pts), bool)
    by = {}
    for offset in (-0.5, 0.5, 1.5):
        shifted = pts.copy()
        shifted[:, axis] += sign * offset * scene.step
        blo, bhi = shifted.min(axis=0) - 1e-12, shifted.max(axis=0) + 1e-12
        for pid in scene.overlapping(blo, bhi, skip):
            mine = scene.solid(pid).contains(shifted)
            if mine.any():
                by[pid] = by.get(pid, 0) + int(mine.sum())
                covered |= mine
    return 1.0 - float(covered.mean()), sorted(by, key=lambda q: (-by[q], q))


def _compartment(scene, board, cover) -> Finding:
    """The ``compartment_reach`` finding of a board under ``cover`` (module doc)."""
    cid, ceiling = cover
    blo, bhi = scene.boxes[board.id]
    lo = np.array([blo[0], blo[1], bhi[2]])
    hi = np.array([bhi[0], bhi[1], ceiling])
    gap = (ceiling - float(bhi[2])) * scene.metres
    where = (f"the compartment over {board.name} part {board.id} (under part {cid}, "
             f"{gap:.2f} m high)")
    if gap < HAND:
        return Finding("compartment_reach", False, 0.0, OPEN_SIDE,
                       f"{where} is too low for a hand (at least {HAND:.2f} m)", [board.id, cid])
    skip = {board.id, cid} | {pid for pid, p in scene.part.items()
                              if p.name in SIDE_OPEN_NAMES or p.label in OPEN_LABELS}
    sides = {side: _side_open(scene, lo, hi, side, skip) for side in SIDES}
    best = max(sides, key=lambda s: (sides[s][0], -list(SIDES).index(s)))
    share = sides[best][0]
    passed = share >= OPEN_SIDE
    if passed:
        detail = f"{where} is {_pct(share)} open at its {best} (at least {_pct(OPEN_SIDE)})"
        culprits = []
    elif _free_top(scene, cid):
        share, passed, culprits = 1.0, True, []
        detail = (f"{where} is closed on every side under a lid, {scene.part[cid].name} "
                  f"part {cid}, with nothing over it: a chest, opened from above")
    else:
        # what closes the most open side first: the part whose removal would open it
        culprits = list(sides[best][1])
        culprits += sorted({p for s in sides.values() for p in s[1]} - set(culprits))
        detail = (f"{where} is closed on every side by {_ids(culprits)}: its most open side, "
                  f"the {best}, closed by {_ids(sides[best][1])}, is {_pct(share)} open "
                  f"(at least {_pct(OPEN_SIDE)})")
    return Finding("compartment_reach", passed, share, OPEN_SIDE, detail, culprits)


def _placement_room(scene, top) -> Finding:
    """The ``placement_room`` finding of a placement part with no board over it."""
    tlo, thi = scene.boxes[top.id]
    side = thi[:2] - tlo[:2]
    lo = np.array([*(tlo[:2] + INSET * side), thi[2]])
    hi = np.array([*(thi[:2] - INSET * side), thi[2] + scene.units(PLACEMENT_ROOM)])
    pts, _, masks = scene.occupancy(lo, hi, _ignored(scene) | {top.id})
    fill, by = _filled(masks, len(pts))
    passed = fill <= FILL
    who = _fill(by if not passed else [])
    return Finding("placement_room", passed, fill, FILL,
                   f"{who} {_pct(fill)} of the {PLACEMENT_ROOM:.2f} m of room above "
                   f"{top.name} part {top.id} (at most {_pct(FILL)})", by if not passed else [])


def placement_rooms(scene) -> list:
    """``placement_room`` and ``compartment_reach`` findings (module doc)."""
    out = []
    for part in scene.part.values():
        if not _is_board(scene, part):
            continue
        cover = _cover(scene, part)
        if cover is not None:
            out.append(_compartment(scene, part, cover))
        elif part.label == "placement":
            out.append(_placement_room(scene, part))
    return out


def cart_handle(scene) -> list:
    """The ``cart_handle`` finding of a cart or a stroller (module doc)."""
    grasping = scene.labelled("grasping")
    if not scene.labelled("rolling"):
        return []  # it does not roll: nothing to push (a cart's basket under a chair)
    wheeled = any(p.name == "handle" for p in grasping)
    if not (set(scene.shape.categories) & set(HANDLE_KINDS) or wheeled):
        return []
    if not grasping and casters_only(scene.shape):
        return []  # a cart gave it only its casters: a desk on casters, not a cart
    if not grasping:
        return [Finding("cart_handle", False, None, HANDLE_HIGH,
                        "no grasping part: nothing to push it by")]
    size = np.maximum(scene.hi[:2] - scene.lo[:2], 1e-12)
    v = scene.shape.vertices

    def rank(p):
        plo, phi = scene.boxes[p.id]
        level = v[v[:, 2] >= plo[2], :2]  # what stands at and above the handle's height
        up = scene.up(phi[2])
        near = min(float(np.min((plo[:2] - level.min(axis=0)) / size)),
                   float(np.min((level.max(axis=0) - phi[:2]) / size)))
        miss = max(0.0, HANDLE_LOW - up, up - HANDLE_HIGH)
        return (miss > 0 or near > HANDLE_SIDE, miss, near, p.id), up, near

    (bad, miss, near, _), up, _ = min(rank(p) for p in grasping)
    best = min(grasping, key=lambda p: rank(p)[0])
    at = (f"{best.name} part {best.id}'s top is {up:.2f} m above the floor (from "
          f"{HANDLE_LOW:.2f} to {HANDLE_HIGH:.2f} m) and {_pct(near)} of the shape's size "
          f"in from the side of what stands at its height (at most {_pct(HANDLE_SIDE)})")
    return [Finding("cart_handle", not bad, up, HANDLE_HIGH,
                    at if not bad else f"no handle at hand height at a side: {at}",
                    [] if not bad else [best.id])]


def casters_only(shape) -> bool:
    """Whether the shapes its ``rolling`` parts came from gave it nothing else but
    unlabelled parts (their axles): casters put under another object."""
    from ..geometry.compose import source

    origin = {p.id: source(p, shape.id)["shape"] for p in shape.parts}
    wheels = {origin[p.id] for p in shape.parts if p.label == "rolling"}
    return bool(wheels) and all(p.label in ("rolling", None) for p in shape.parts
                                if origin[p.id] in wheels)


def wheels_on_ground(scene) -> list:
    """The ``wheels_on_ground`` finding of a shape on wheels (module doc)."""
    wheels = scene.labelled("rolling")
    if not wheels:
        return []
    limit = scene.ground() * scene.metres
    bottom = {p.id: scene.up(scene.boxes[p.id][0][2]) for p in wheels}
    worst = max(bottom, key=lambda q: (bottom[q], -q))
    lifted = [q for q in sorted(bottom) if bottom[q] > limit]
    if lifted:
        detail = (f"wheel {_ids(lifted)} stand{'s' if len(lifted) == 1 else ''} off the "
                  f"ground, up to {bottom[worst]:.3f} m above the floor (at most {limit:.3f} m)")
    else:
        detail = (f"all {len(wheels)} wheels touch the ground (the highest bottom "
                  f"{bottom[worst]:.3f} m above the floor, at most {limit:.3f} m)")
    return [Finding("wheels_on_ground", not lifted, bottom[worst], limit, detail, lifted)]


def part_masses(scene) -> tuple:
    """Each part's share of :data:`OWN_MASS` and centre: ``(ids, kg (n,), centres (n, 3))``.

    A part's volume and centroid are its closed mesh's (every edge shared by two
    faces, after merging coincident vertices), else its box's.
    """
    shape = scene.shape
    key = np.round(shape.vertices / (1e-9 * max(scene.height, 1.0) + 1e-12))
    _, merged = np.unique(key, axis=0, return_inverse=True)
    merged = merged.ravel()
    ids, volumes, centres = [], [], []
    for pid in scene.part:
        faces = shape.faces[shape.face_part == pid]
        tri = shape.vertices[faces]
        edges = np.sort(merged[faces][:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
        _, counts = np.unique(edges, axis=0, return_counts=True)
        six = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2]))
        signed = float(six.sum()) / 6  # negative for a closed mesh turned inside out
        lo, hi = scene.boxes[pid]
        box = float(np.prod(np.maximum(hi - lo, 1e-12)))
        if np.all(counts == 2) and 0 < abs(signed) <= 1.01 * box:
            volume = abs(signed)
            centre = (six[:, None] * tri.sum(axis=1)).sum(axis=0) / (24 * signed)
        else:
            volume, centre = box, (lo + hi) / 2
        ids.append(pid)
        volumes.append(volume)
        centres.append(centre)
    volumes = np.asarray(volumes)
    return ids, OWN_MASS * volumes / volumes.sum(), np.asarray(centres)


def front_edge(scene, lo, hi) -> tuple:
    """The front edge of a seat of box ``lo``, ``hi``: ``(axis, -1 or 1)``, the side away
    from the back nearest over it (a ``leaning`` part whose top rises over the seat's);
    -y where it has none (the library's front)."""
    middle = (lo + hi) / 2
    backs = [scene.boxes[p.id] for p in scene.labelled("leaning")
             if scene.boxes[p.id][1][2] > hi[2]]
    if not backs:
        return 1, -1
    near = min(backs, key=lambda b: float(np.linalg.norm(((b[0] + b[1]) / 2 - middle)[:2])))
    away = ((near[0] + near[1]) / 2 - middle)[:2]
    axis = int(np.argmax(np.abs(away)))
    return axis, (-1 if away[axis] > 0 else 1)


def _loads(scene) -> list:
    """The load cases: ``(what, part id or None, kg, point (3,))``."""
    cases = [("the empty shape", None, 0.0, np.zeros(3))]
    for ids, lo, hi in seats(scene):
        middle = (lo + hi) / 2
        axis, side = front_edge(scene, lo, hi)
        inset = min(scene.units(SEAT_EDGE), 0.5 * float(hi[axis] - lo[axis]))
        point = np.array([middle[0], middle[1], hi[2]])
        point[axis] = (lo[axis] + inset) if side < 0 else (hi[axis] - inset)
        cases.append((f"a seated adult ({ADULT:.0f} kg) at the front edge of "
                      f"{_seat_name(ids)}", ids, ADULT, point))
        along, place = 1 - axis, scene.units(SEAT_PLACE)
        if hi[along] - lo[along] >= 2 * place:  # a seat for several: one sits at an end
            for end, name in ((lo[along] + place / 2, "one end"),
                              (hi[along] - place / 2, "the other end")):
                at = point.copy()
                at[along] = end
                cases.append((f"a seated adult ({ADULT:.0f} kg) at the front edge of "
                              f"{_seat_name(ids)}, at {name}", ids, ADULT, at))
    inset = scene.units(LOAD_EDGE)
    for top in scene.labelled("placement"):
        v = scene.verts[top.id]
        lo, hi = scene.boxes[top.id]
        centre = (lo + hi) / 2
        for sx, sy, name in ((-1, -1, "front left"), (1, -1, "front right"),
                             (-1, 1, "back left"), (1, 1, "back right")):
            corner = v[np.argmax(sx * v[:, 0] + sy * v[:, 1]), :2]  # a round top's too
            point = np.array([corner[0] - sx * min(inset, abs(corner[0] - centre[0])),
                              corner[1] - sy * min(inset, abs(corner[1] - centre[1])), hi[2]])
            cases.append((f"{LOAD:.0f} kg at the {name} corner of {top.name} part {top.id}",
                          top.id, LOAD, point))
    return cases


def support(scene) -> np.ndarray:
    """The ``(m, 2)`` points whose convex hull supports the shape: its ground-touching
    vertices and, for rockers on the ground, their whole footprint."""
    v = scene.shape.vertices
    level = scene.floor + GROUND_SHARE * scene.height + scene.units(ROCK)
    ground = [v[v[:, 2] <= level][:, :2]]
    for p in scene.labelled("rocking"):
        pv = scene.verts[p.id]
        if pv[:, 2].min() <= level:
            ground.append(pv[:, :2])
    return np.concatenate(ground)


def hull_margin(point, hull_points) -> float:
    """Signed distance of a 2-D point from the edges of the convex hull of
    ``hull_points``: positive inside (to the nearest edge), negative outside (beyond
    the edge line it lies farthest out of), as :func:`~fame.geometry.validity.inside_hull`
    tests; minus the distance to a degenerate hull (a point or a segment)."""
    from scipy.spatial import ConvexHull, QhullError

    pts = np.unique(np.round(hull_points, 12), axis=0)
    if len(pts) >= 3:
        try:
            eq = ConvexHull(pts).equations
        except QhullError:
            pass
        else:
            return float(-(eq[:, :2] @ point + eq[:, 2]).max())
    if len(pts) == 1:
        return -float(np.linalg.norm(point - pts[0]))
    centre = pts.mean(axis=0)
    direction = np.linalg.svd(pts - centre)[2][0]
    t = (pts - centre) @ direction
    a, b = centre + t.min() * direction, centre + t.max() * direction
    s = np.clip((point - a) @ (b - a) / max((b - a) @ (b - a), 1e-300), 0, 1)
    return -float(np.linalg.norm(point - (a + s * (b - a))))


def loaded_stability(scene) -> list:
    """The ``loaded_stability`` finding (module doc)."""
    ids, kg, centres = part_masses(scene)
    own = (kg[:, None] * centres).sum(axis=0)
    ground = support(scene)
    tolerance = scene.units(TOLERANCE)
    worst = None
    for what, pid, mass, point in _loads(scene):
        com = (own + mass * point) / (OWN_MASS + mass)
        margin = hull_margin(com[:2], ground) * scene.metres
        stands = inside_hull(com[:2], ground, tolerance)
        if worst is None or (not stands, -margin) > (not worst[1], -worst[0]):
            worst = (margin, stands, what, pid)
    margin, stands, what, pid = worst
    if stands:
        detail = (f"the centre of mass stays over the support, at worst {margin:.3f} m "
                  f"inside its edge with {what}")
    else:
        detail = (f"it tips with {what}: the centre of mass lies {-margin:.3f} m outside "
                  f"the support (at most {TOLERANCE:.2f} m)")
    culprits = [] if stands or pid is None else [int(q) for q in np.atleast_1d(pid)]
    return [Finding("loaded_stability", stands, margin, 0.0, detail, culprits)]


#: The checks :func:`spaces` runs, in order.
CHECKS = (seated_adult, lying_adult, knee_space, placement_rooms, cart_handle,
          wheels_on_ground, loaded_stability)


def spaces(shape, solids=None) -> list[Finding]:
    """People-sized spaces for every function, and stability in use (module doc).

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        With its parts' labels; in metres or with known units
        (:func:`fame.geometry.units.metres_per_unit`).
    solids : dict, optional
        Part id -> :class:`~fame.geometry.solids.Solid`, shared with other checks;
        the solids made here (at the shape's longest box side over :data:`VOXELS`)
        are added to it.

    Returns
    -------
    list of Finding
        ``seated_adult``, ``lying_adult``, ``knee_space``, ``placement_room``,
        ``compartment_reach``, ``cart_handle``, ``wheels_on_ground`` and
        ``loaded_stability`` findings, one per seat, bed, top, board or shape
        measured.
    """
    if len(shape.vertices) == 0 or len(shape.faces) == 0:
        return []
    scene = _Scene(shape, solids)
    if not scene.part:
        return []
    out = []
    for check in CHECKS:
        out += check(scene)
    return out
