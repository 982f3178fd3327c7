"""Rolling and carrying parts of the cart, stroller and basket generators.

Wheels in forks (:func:`fork_caster`, :func:`fork_height`), open-topped
board boxes (:func:`open_box`) and wire baskets of square rods
(:func:`wire_box`). Every helper returns closed trimesh meshes in metres, +Z
up, with the front towards -Y; pieces that join touch face to face.
"""

from __future__ import annotations

import numpy as np

from .furniture_parts import union
from .primitives import box, wheel


def fork_height(radius, plate=0.008):
    """Height of the top of a :func:`fork_caster`'s fork without a stem."""
    return 2 * radius + 0.01 + plate


def fork_caster(x, y, radius, width, z_top, plate=0.008):
    """A wheel rolling along Y in a fork whose top (or stem) ends at ``z_top``.

    The wheel stands on z = 0; the fork's two cheeks touch its flat sides.

    Parameters
    ----------
    x, y : float
        Centre of the wheel in plan.
    radius, width : float
        Wheel size.
    z_top : float
        Height of the underside of what the caster carries; a square stem
        fills the height above :func:`fork_height`.
    plate : float
        Thickness of the fork's cheeks and top plate.

    Returns
    -------
    wheel, fork : trimesh.Trimesh
    """
    w = wheel((x, y, radius), radius, width, "x")
    zf = fork_height(radius, plate) - plate
    half = width / 2
    dy = 0.4 * radius
    pieces = [box((x + sx * half + min(sx, 0) * plate, y - dy, 0.7 * radius),
                  (x + sx * half + max(sx, 0) * plate, y + dy, zf)) for sx in (-1, 1)]
    pieces.append(box((x - half - plate, y - dy, zf), (x + half + plate, y + dy, zf + plate)))
    if z_top > zf + plate + 1e-9:
        s = max(0.6 * width, 0.016) / 2
        pieces.append(box((x - s, y - s, zf + plate), (x + s, y + s, z_top)))
    return w, union(pieces)


def open_box(lo, hi, wall, floor):
    """An open-topped box: a floor board and four walls standing on it.

    Returns
    -------
    floor_board : trimesh.Trimesh
    walls : list of trimesh.Trimesh
        Front, back, left and right; the side walls span the full depth.
    """
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    zf = z0 + floor
    walls = [box((x0 + wall, y0, zf), (x1 - wall, y0 + wall, z1)),
             box((x0 + wall, y1 - wall, zf), (x1 - wall, y1, z1)),
             box((x0, y0, zf), (x0 + wall, y1, z1)),
             box((x1 - wall, y0, zf), (x1, y1, z1))]
    return box((x0, y0, z0), (x1, y1, zf)), walls


def wire_box(lo, hi, wire, pitch):
    """A wire basket: a rim and rows of rods round an open box, a grid below.

    Parameters
    ----------
    lo, hi : (3,) float
        Outer corners of the basket.
    wire : float
        Side of the square rods.
    pitch : float
        Greatest distance between neighbouring rods.

    Returns
    -------
    trimesh.Trimesh
        Crossing rods joined into one closed part.
    """
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    rods = []
    rows = np.linspace(z0, z1 - wire, max(2, int(np.ceil((z1 - z0) / (2 * pitch))) + 1))
    for z in rows:  # rings of four rods
        rods += [box((x0, y0, z), (x1, y0 + wire, z + wire)),
                 box((x0, y1 - wire, z), (x1, y1, z + wire)),
                 box((x0, y0 + wire, z), (x0 + wire, y1 - wire, z + wire)),
                 box((x1 - wire, y0 + wire, z), (x1, y1 - wire, z + wire))]

    def stations(a, b):
        n = max(1, int(np.ceil((b - a) / pitch)))
        return np.linspace(a, b - wire, n + 1)

    for x in stations(x0, x1):  # uprights of the front and back walls, bottom rods along y
        rods += [box((x, y0, z0 + wire), (x + wire, y0 + wire, z1 - wire)),
                 box((x, y1 - wire, z0 + wire), (x + wire, y1, z1 - wire)),
                 box((x, y0 + wire, z0), (x + wire, y1 - wire, z0 + wire))]
    for y in stations(y0, y1)[1:-1]:  # uprights of the side walls, bottom rods along x
        rods += [box((x0, y, z0 + wire), (x0 + wire, y + wire, z1 - wire)),
                 box((x1 - wire, y, z0 + wire), (x1, y + wire, z1 - wire)),
                 box((x0 + wire, y, z0), (x1 - wire, y + wire, z0 + wire))]
    return union(rods)
