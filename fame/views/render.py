"""Offscreen pictures of shapes: one shape, or a contact sheet of many.

Parts are coloured by functionality label (:data:`LABEL_COLOURS`); unlabeled
parts are light grey (:data:`UNLABELED_COLOUR`). Every picture uses the same
camera: from the front-left and above (the front of an object faces -Y, +Z is
up), parallel projection, fitted to the object with a margin, so that shapes
can be compared at a glance.

Geometry is drawn with pyvista/VTK through EGL (no display needed), at twice
the final resolution and averaged down for smooth edges; captions, legends and
the layout of a sheet are drawn with Pillow (a dependency of pyvista). One
render window is made per picture or sheet and reused for every tile.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np

from ..atomic import atomic_path
from ..errors import FameError
from ..geometry.shape import FORMAT, load_shape
from ..vocab import LABELS


def _rgb(hex_colour: str) -> tuple:
    """Return ``'#RRGGBB'`` as an RGB tuple in 0..1."""
    return tuple(round(int(hex_colour[i:i + 2], 16) / 255, 4) for i in (1, 3, 5))


#: Colour of each functionality label, RGB in 0..1. Mostly the Okabe-Ito
#: palette, which stays distinct for the common kinds of colour blindness,
#: completed with colours of Paul Tol's schemes.
LABEL_COLOURS = {
    "sitting": _rgb("#E69F00"),    # orange
    "leaning": _rgb("#56B4E9"),    # sky blue
    "lying": _rgb("#CC79A7"),      # reddish purple
    "placement": _rgb("#009E73"),  # bluish green
    "storage": _rgb("#0072B2"),    # blue
    "grasping": _rgb("#D55E00"),   # vermillion
    "rolling": _rgb("#F0E442"),    # yellow
    "rocking": _rgb("#882255"),    # wine
    "hanging": _rgb("#8A63C9"),    # violet
    "support": _rgb("#6F7F94"),    # slate
}

#: Colour of parts without a label.
UNLABELED_COLOUR = _rgb("#CCCCCC")

#: Camera azimuth in degrees, from -Y (the front) toward -X (the left).
AZIMUTH = 35.0
#: Camera elevation above the floor plane, in degrees.
ELEVATION = 25.0
#: Empty border around a fitted object, as a fraction of its projected size.
MARGIN = 0.06

_BACKGROUND = (255, 255, 255)
_FLOOR = (236, 236, 236)
_INK = (25, 25, 25)
_MUTED = (85, 85, 85)
_SUPERSAMPLE = 2


# --------------------------------------------------------------------------- colours

def label_colour(label) -> tuple:
    """Return the RGB colour (0..1) of a label, or of ``None`` (unlabeled).

    Raises
    ------
    FameError
        If the label is not one of :data:`fame.vocab.LABELS`.
    """
    if label is None:
        return UNLABELED_COLOUR
    if label not in LABEL_COLOURS:
        raise FameError(f"unknown label {label!r}; expected one of {', '.join(LABELS)} or null")
    return LABEL_COLOURS[label]


def labels_present(shapes) -> list:
    """Return the labels used by the parts of ``shapes``.

    In the order of :data:`fame.vocab.LABELS`, with ``None`` (unlabeled) last.
    """
    return ordered_labels({p.label for s in shapes for p in s.parts})


def ordered_labels(used) -> list:
    """The labels of ``used`` in the order of :data:`fame.vocab.LABELS`, ``None`` last."""
    used = set(used)
    return [lab for lab in LABELS if lab in used] + ([None] if None in used else [])


def _face_colours(shape) -> np.ndarray:
    """Return the ``(f, 3) uint8`` colour of every face of ``shape``."""
    ids = np.array(shape.part_ids, dtype=np.int64)
    table = np.array([label_colour(p.label) for p in shape.parts]) * 255
    order = np.argsort(ids)
    pos = np.searchsorted(ids[order], shape.face_part)
    pos = np.clip(pos, 0, len(ids) - 1)
    if not (ids[order][pos] == shape.face_part).all():
        raise FameError(f"shape {shape.id}: faces carry part ids that the part graph does not list")
    return np.round(table[order][pos]).astype(np.uint8)


# --------------------------------------------------------------------------- camera

def view_direction(azimuth: float = AZIMUTH, elevation: float = ELEVATION) -> np.ndarray:
    """Return the unit vector from the object toward the camera.

    Parameters
    ----------
    azimuth : float
        Degrees from -Y (the front) toward -X (the object's left side).
    elevation : float
        Degrees above the floor.
    """
    az, el = math.radians(azimuth), math.radians(elevation)
    return np.array([-math.sin(az) * math.cos(el), -math.cos(az) * math.cos(el), math.sin(el)])


def fit_view(points, aspect: float, margin: float = MARGIN) -> dict:
    """Fit the standard parallel-projection camera to a point set.

    Parameters
    ----------
    points : (n, 3) float
        Points that must be in view (the shape's vertices and its floor).
    aspect : float
        Width over height of the picture.
    margin : float
        Empty border, as a fraction of the projected size.

    Returns
    -------
    dict
        ``focal_point``, ``position``, ``up`` (3-tuples) and
        ``parallel_scale`` (half the visible height).
    """
    pts = np.asarray(points, dtype=np.float64)
    toward = view_direction()
    right = np.cross(-toward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, -toward)
    centre = 0.5 * (pts.min(0) + pts.max(0))
    x, y = (pts - centre) @ right, (pts - centre) @ up
    focal = centre + right * 0.5 * (x.min() + x.max()) + up * 0.5 * (y.min() + y.max())
    half = max(0.5 * np.ptp(y), 0.5 * np.ptp(x) / aspect, 1e-6)
    diag = max(float(np.linalg.norm(np.ptp(pts, axis=0))), 1e-3)
    return {"focal_point": tuple(focal), "position": tuple(focal + toward * 4 * diag),
            "up": tuple(up), "parallel_scale": half * (1 + 2 * margin)}


# --------------------------------------------------------------------------- geometry

def _pyvista():
    """Import pyvista for offscreen EGL rendering and return the module."""
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    import pyvista

    pyvista.OFF_SCREEN = True
    return pyvista


def _shape_mesh(pv, shape):
    """Return the shape as :class:`pyvista.PolyData` ready for smooth shading.

    Point normals are split at sharp edges (boxes stay crisp, cylinders round);
    the face colours are the cell array ``rgb``.
    """
    mesh = pv.PolyData.from_regular_faces(np.asarray(shape.vertices, dtype=np.float64),
                                          np.asarray(shape.faces, dtype=np.int64))
    mesh.cell_data["rgb"] = _face_colours(shape)
    mesh = mesh.compute_normals(cell_normals=False, point_normals=True, split_vertices=True,
                                feature_angle=30.0, auto_orient_normals=False)
    mesh.set_active_scalars("rgb", preference="cell")
    return mesh


def _floor_corners(vertices) -> np.ndarray:
    """Return the 4 corners of a floor rectangle a little larger than the footprint."""
    lo, hi = vertices.min(0), vertices.max(0)
    pad = 0.06 * max(hi[0] - lo[0], hi[1] - lo[1], 1e-3)
    z = lo[2] - 1e-3 * max(float(np.linalg.norm(hi - lo)), 1e-3)
    (x0, y0), (x1, y1) = lo[:2] - pad, hi[:2] + pad
    return np.array([[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]])


def _floor_mesh(pv, corners):
    """Return the floor rectangle as :class:`pyvista.PolyData`."""
    return pv.PolyData(corners, faces=np.array([4, 0, 1, 2, 3]))


class TileRenderer:
    """One offscreen render window that draws shapes one after another.

    Parameters
    ----------
    width, height : int
        Size of the returned pictures in pixels.
    supersample : int
        The window is this many times larger; pictures are averaged down.
    floor : bool
        Draw a light floor rectangle under each shape.
    """

    #: Surface material of the shapes (pyvista ``add_mesh`` keywords).
    material = {"ambient": 0.25, "diffuse": 0.75, "specular": 0.12, "specular_power": 20}

    def __init__(self, width: int, height: int, supersample: int = _SUPERSAMPLE,
                 floor: bool = True):
        pv = _pyvista()
        self._pv = pv
        self.width, self.height, self.supersample, self.floor = width, height, supersample, floor
        try:
            self._plotter = pv.Plotter(off_screen=True, lighting="none",
                                       window_size=(width * supersample, height * supersample))
        except Exception as exc:  # VTK reports a missing EGL/OpenGL in many ways
            raise FameError(f"cannot open an offscreen render window: {exc}") from None
        self._add_lights()
        self._plotter.set_background(_BACKGROUND)
        self._plotter.enable_parallel_projection()
        self._actors = []

    def _add_lights(self) -> None:
        """A headlight and a key light from above the front-left.

        Balanced so that top faces show their label colour at full brightness,
        front faces a little darker and left faces darker still.
        """
        pv = self._pv
        self._plotter.add_light(pv.Light(light_type="headlight", intensity=0.7))
        self._plotter.add_light(pv.Light(position=(-0.3, -0.5, 1.0), focal_point=(0, 0, 0),
                                         light_type="scene light", intensity=0.82))

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self) -> None:
        """Release the render window."""
        if self._plotter is not None:
            self._plotter.close()
            self._plotter = None

    def _clear(self) -> None:
        for actor in self._actors:
            self._plotter.remove_actor(actor, render=False)
        self._actors = []

    def _add_shape(self, shape) -> None:
        actor = self._plotter.add_mesh(
            _shape_mesh(self._pv, shape), scalars="rgb", rgb=True, preference="cell",
            show_scalar_bar=False, render=False, **self.material)
        actor.prop.interpolation = "phong"  # uses the split point normals
        self._actors.append(actor)

    def _add_ghost(self, shape) -> None:
        actor = self._plotter.add_mesh(
            _shape_mesh(self._pv, shape), color=UNLABELED_COLOUR, opacity=0.35,
            show_scalar_bar=False, render=False, **self.material)
        self._actors.append(actor)

    def _add_points(self, points, rgb) -> None:
        cloud = self._pv.PolyData(np.asarray(points, dtype=np.float64))
        cloud.point_data["rgb"] = np.asarray(np.clip(rgb, 0, 1) * 255, dtype=np.uint8)
        actor = self._plotter.add_mesh(
            cloud, scalars="rgb", rgb=True, render_points_as_spheres=True,
            point_size=3.5 * self.supersample, show_scalar_bar=False, render=False)
        self._actors.append(actor)

    def _add_floor(self, corners) -> None:
        actor = self._plotter.add_mesh(
            _floor_mesh(self._pv, corners), color=_FLOOR, lighting=False,
            show_scalar_bar=False, render=False)
        self._actors.append(actor)

    def _place_camera(self, points) -> None:
        view = fit_view(points, self.width / self.height)
        cam = self._plotter.camera
        cam.focal_point, cam.position, cam.up = view["focal_point"], view["position"], view["up"]
        cam.parallel_projection = True
        cam.parallel_scale = view["parallel_scale"]
        self._plotter.camera_set = True
        self._plotter.renderer.ResetCameraClippingRange()

    def render(self, shape, overlay=None) -> np.ndarray:
        """Draw one shape with the standard camera.

        Parameters
        ----------
        shape : fame.geometry.shape.Shape
        overlay : tuple of ((k, 3) float, (k, 3) float), optional
            Points and their RGB colours (0..1) to draw as dots over the shape,
            which is then drawn as a translucent grey ghost.

        Returns
        -------
        (height, width, 3) uint8
            The picture.
        """
        if len(shape.vertices) == 0 or len(shape.faces) == 0:
            raise FameError(f"shape {shape.id} has an empty mesh")
        self._clear()
        if overlay is None:
            self._add_shape(shape)
        else:
            self._add_ghost(shape)
            self._add_points(*overlay)
        points = np.asarray(shape.vertices, dtype=np.float64)[np.unique(shape.faces)]
        if self.floor:
            corners = _floor_corners(points)
            self._add_floor(corners)
            points = np.concatenate([points, corners])
        self._place_camera(points)
        self._plotter.render()  # pyvista renders by itself only for the first screenshot
        img = np.asarray(self._plotter.screenshot(None, return_img=True))[..., :3]
        return _downsample(img, self.supersample, self.height, self.width)


def _downsample(img: np.ndarray, factor: int, height: int, width: int) -> np.ndarray:
    """Average ``factor x factor`` pixel blocks of ``img`` into a ``height x width`` picture."""
    img = img[:height * factor, :width * factor].astype(np.float32)
    img = img.reshape(height, factor, width, factor, 3).mean(axis=(1, 3))
    return np.round(img).astype(np.uint8)


# --------------------------------------------------------------------------- text

def _font_size(width: int) -> int:
    """Return the caption font size (pixels) for a tile or picture ``width``."""
    return int(min(20, max(11, round(width * 0.04))))


def _font(size: int):
    """Return Pillow's built-in scalable font at ``size`` pixels."""
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size=size)
    except (TypeError, OSError, ImportError):  # old Pillow or no FreeType
        return ImageFont.load_default()


def _line_height(font) -> int:
    """Return the line spacing of ``font`` in pixels."""
    top, bottom = font.getbbox("Ag|")[1::2]
    return int(math.ceil((bottom - top) * 1.35)) + 1


def _fit_text(font, text: str, width: float, middle: bool = False) -> str:
    """Shorten ``text`` with an ellipsis until it fits in ``width`` pixels.

    Parameters
    ----------
    font : PIL.ImageFont.FreeTypeFont
        The font it is drawn with.
    text : str
        The text.
    width : float
        Available width in pixels.
    middle : bool
        Cut in the middle (keeps both ends of an id) instead of at the end.
    """
    if font.getlength(text) <= width:
        return text
    for keep in range(len(text) - 1, 0, -1):
        if middle:
            head = (keep + 1) // 2
            short = text[:head] + "\u2026" + text[len(text) - (keep - head):]
        else:
            short = text[:keep] + "\u2026"
        if font.getlength(short) <= width:
            return short
    return "\u2026"


def _draw_centred(draw, text: str, centre_x: float, top: float, font, fill) -> None:
    """Draw one line of text horizontally centred on ``centre_x``, its top at ``top``."""
    draw.text((centre_x, top), text, font=font, fill=fill, anchor="ma")


# --------------------------------------------------------------------------- legend

def _legend_name(label) -> str:
    return "unlabeled" if label is None else label


def legend_entries(labels) -> list:
    """Legend entries ``(name, rgb)`` of functionality labels (``None``: unlabeled)."""
    return [(_legend_name(label), label_colour(label)) for label in labels]


def _legend_rows(entries, width: float, font) -> list:
    """Split legend entries ``(name, rgb)`` into rows that fit in ``width`` pixels.

    Returns
    -------
    list of list of ((name, rgb), float)
        Each entry with its width (swatch, gap and text).
    """
    swatch = _line_height(font) * 0.7
    gap = swatch * 1.6
    rows, row, used = [], [], 0.0
    for entry in entries:
        w = swatch * 1.4 + font.getlength(entry[0])
        if row and used + gap + w > width:
            rows.append(row)
            row, used = [], 0.0
        used += (gap if row else 0.0) + w
        row.append((entry, w))
    if row:
        rows.append(row)
    return rows


def _legend_height(entries, width: float, font) -> int:
    """Return the height in pixels of the legend strip for ``entries``."""
    if not entries:
        return 0
    rows = _legend_rows(entries, width - 2 * _line_height(font), font)
    return len(rows) * _line_height(font) + _line_height(font) // 2


def _draw_legend(draw, entries, left: float, top: float, width: float, font) -> None:
    """Draw the legend entries ``(name, rgb)`` centred in a strip of ``width`` pixels
    starting at ``(left, top)``."""
    lh = _line_height(font)
    swatch = lh * 0.7
    gap = swatch * 1.6
    for r, row in enumerate(_legend_rows(entries, width - 2 * lh, font)):
        total = sum(w for _, w in row) + gap * (len(row) - 1)
        x = left + (width - total) / 2
        mid = top + lh // 4 + r * lh + lh / 2
        for (name, rgb), w in row:
            colour = tuple(int(round(c * 255)) for c in rgb)
            draw.rectangle([x, mid - swatch / 2, x + swatch, mid + swatch / 2], fill=colour,
                           outline=_MUTED)
            draw.text((x + swatch * 1.4, mid), name, font=font, fill=_INK, anchor="lm")
            x += w + gap


# --------------------------------------------------------------------------- layout

def sheet_grid(count: int, columns: int | None = None) -> tuple:
    """Return ``(rows, columns)`` of a contact sheet of ``count`` tiles.

    ``columns`` defaults to ``ceil(sqrt(1.5 * count))`` (a landscape sheet),
    never more than ``count``.

    Raises
    ------
    FameError
        If ``count`` or ``columns`` is below 1.
    """
    if count < 1:
        raise FameError("no shapes to draw")
    if columns is None:
        columns = math.ceil(math.sqrt(1.5 * count))
    if int(columns) < 1:
        raise FameError(f"columns must be at least 1, got {columns}")
    columns = min(int(columns), count)
    return math.ceil(count / columns), columns


def _has_text(caption) -> bool:
    return caption is not None and str(caption) != ""


def _caption_lines(caption) -> list:
    """The extra lines of a caption (``"\\n"`` separates lines)."""
    return str(caption).split("\n") if _has_text(caption) else []


def _check_captions(captions, count: int) -> list:
    """Return one caption (or ``None``) per shape."""
    if captions is None:
        return [None] * count
    captions = list(captions)
    if len(captions) != count:
        raise FameError(f"{len(captions)} captions for {count} shapes")
    return captions


def _check_pixels(value, name: str) -> int:
    value = int(value)
    if value < 96:
        raise FameError(f"{name} must be at least 96 pixels, got {value}")
    return value


def _sheet_layout(shapes, columns, tile, title, captions, legend=None) -> dict:
    """Compute the geometry of a contact sheet (see :func:`render_sheet`)."""
    rows, cols = sheet_grid(len(shapes), columns)
    tile = _check_pixels(tile, "tile")
    captions = _check_captions(captions, len(shapes))
    fonts = (_font(_font_size(tile)), _font(max(10, _font_size(tile) - 1)))
    title_font = _font(round(_font_size(tile) * 1.5))
    caption_h = _line_height(fonts[0]) + 4
    extra = max((len(_caption_lines(c)) for c in captions), default=0)
    caption_h += extra * _line_height(fonts[1])
    labels = legend_entries(labels_present(shapes)) if legend is None else list(legend)
    title_h = _line_height(title_font) + 8 if title else 0
    legend_h = _legend_height(labels, cols * tile, fonts[0]) + 4
    return {"rows": rows, "cols": cols, "tile": tile, "captions": captions, "fonts": fonts,
            "title_font": title_font, "labels": labels, "caption_h": caption_h,
            "title_h": title_h, "legend_h": legend_h,
            "size": (cols * tile, title_h + rows * tile + legend_h)}


def sheet_size(shapes, columns: int | None = None, tile: int = 300, title: str | None = None,
               captions=None) -> tuple:
    """Return the ``(width, height)`` in pixels of the sheet :func:`render_sheet` draws.

    The width is ``columns * tile``; the height ``rows * tile`` plus the title
    band (if any) and the legend strip.
    """
    return _sheet_layout(list(shapes), columns, tile, title, captions)["size"]


def _draw_caption(draw, lines, left: float, top: float, width: float, fonts) -> None:
    """Draw the id (and extra lines) centred under a tile."""
    id_font, small = fonts
    room = width - 12
    _draw_centred(draw, _fit_text(id_font, lines[0], room, middle=True), left + width / 2,
                  top + 1, id_font, _INK)
    y = top + 1 + _line_height(id_font)
    for extra in lines[1:]:
        _draw_centred(draw, _fit_text(small, extra, room), left + width / 2, y, small, _MUTED)
        y += _line_height(small)


def _draw_grid_lines(draw, layout: dict, count: int) -> None:
    """Separate the tiles with thin light lines."""
    tile, cols, top = layout["tile"], layout["cols"], layout["title_h"]
    colour = (222, 222, 222)
    for i in range(count):
        r, c = divmod(i, cols)
        x0, y0 = c * tile, top + r * tile
        if c > 0:
            draw.line([(x0, y0 + 6), (x0, y0 + tile - 6)], fill=colour)
        if r > 0:
            draw.line([(x0 + 6, y0), (x0 + tile - 6, y0)], fill=colour)


def _save_png(image, png) -> None:
    """Write a Pillow image as PNG, atomically."""
    with atomic_path(png) as tmp:
        image.save(tmp, format="PNG")


# --------------------------------------------------------------------------- public

def render_message(png, title: str, message: str, width: int = 900, height: int = 240) -> None:
    """A PNG that says why there is nothing to draw: a title and a line of text.

    Where a gallery would be empty (a generation whose constraints no
    candidate meets), the workflow still writes its picture, and this says why.
    """
    from PIL import Image, ImageDraw

    image = Image.new("RGB", (width, height), _BACKGROUND)
    draw = ImageDraw.Draw(image)
    big, small = _font(_font_size(width) + 4), _font(_font_size(width))
    _draw_centred(draw, _fit_text(big, title, width - 16), width / 2, height / 3, big, _INK)
    _draw_centred(draw, _fit_text(small, message, width - 16), width / 2,
                  height / 3 + _line_height(big) + 8, small, _INK)
    _save_png(image, png)


def render_shape(shape, png, size: int = 800, title: str | None = None) -> None:
    """Draw one shape, parts coloured by label, into a ``size x size`` PNG.

    Under the picture: the shape id (or ``title``) and a legend of the labels
    present.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        The shape.
    png : str or os.PathLike
        Output file, written atomically.
    size : int
        Width and height of the picture in pixels (at least 96).
    title : str, optional
        Text under the picture; the shape id by default.

    Raises
    ------
    FameError
        If the shape has no mesh, a part has an unknown label or rendering fails.
    """
    from PIL import Image, ImageDraw

    size = _check_pixels(size, "size")
    font = _font(_font_size(size))
    labels = legend_entries(labels_present([shape]))
    band = min(_line_height(font) + _legend_height(labels, size, font) + 6, size // 2)
    with TileRenderer(size, size - band) as tiles:
        view = tiles.render(shape)
    image = Image.new("RGB", (size, size), _BACKGROUND)
    image.paste(Image.fromarray(view), (0, 0))
    draw = ImageDraw.Draw(image)
    text = _fit_text(font, shape.id if title is None else title, size - 16, middle=True)
    _draw_centred(draw, text, size / 2, size - band + 2, font, _INK)
    _draw_legend(draw, labels, 0, size - band + 2 + _line_height(font), size, font)
    _save_png(image, png)


def thumbnails(shapes, pngs, size: int = 220) -> None:
    """Draw each shape alone, parts coloured by label, into its own ``size x size`` PNG.

    No caption and no legend (a page shows them beside the picture); one render
    window draws them all.

    Raises
    ------
    FameError
        If ``pngs`` does not match ``shapes``, a shape has no mesh or rendering fails.
    """
    from PIL import Image

    shapes, pngs = list(shapes), list(pngs)
    if len(shapes) != len(pngs):
        raise FameError(f"{len(shapes)} shapes but {len(pngs)} picture files")
    size = _check_pixels(size, "size")
    with TileRenderer(size, size) as tiles:
        for shape, png in zip(shapes, pngs):
            _save_png(Image.fromarray(tiles.render(shape)), png)


def render_sheet(shapes, png, columns: int | None = None, tile: int = 300,
                 title: str | None = None, captions=None, overlays=None,
                 legend=None) -> None:
    """Draw many shapes as a grid contact sheet with one legend.

    Every tile is ``tile x tile`` pixels: the shape, fitted to the tile with the
    standard camera, and its id (plus ``captions[i]``) underneath. The legend of
    every label present is a strip at the bottom, ``title`` a band at the top
    (:func:`sheet_size` gives the size). One render window draws every tile.

    Parameters
    ----------
    shapes : list of fame.geometry.shape.Shape
        The shapes, drawn row by row.
    png : str or os.PathLike
        Output file, written atomically.
    columns : int, optional
        Tiles per row; by default :func:`sheet_grid` chooses.
    tile : int
        Tile size in pixels (at least 96).
    title : str, optional
        Title above the grid.
    captions : list of str, optional
        Extra lines per shape (``None`` or ``""`` for none; ``"\\n"`` starts a
        new line), e.g. scores.
    overlays : list, optional
        Per shape, ``(points, rgb)`` dots drawn over a ghost of it (see
        :meth:`TileRenderer.render`), e.g. functional patches; the legend still
        lists the shapes' labels unless ``legend`` is given.
    legend : list of (str, tuple), optional
        The legend's entries, ``(name, rgb)`` with RGB in 0..1, instead of the
        shapes' labels (e.g. the classes the overlays' colours stand for).

    Raises
    ------
    FameError
        If there are no shapes, ``captions`` does not match ``shapes``, or
        rendering fails.
    """
    from PIL import Image, ImageDraw

    shapes = list(shapes)
    lay = _sheet_layout(shapes, columns, tile, title, captions, legend)
    tile, cols, top = lay["tile"], lay["cols"], lay["title_h"]
    image = Image.new("RGB", lay["size"], _BACKGROUND)
    with TileRenderer(tile, tile - lay["caption_h"]) as tiles:
        for i, shape in enumerate(shapes):
            r, c = divmod(i, cols)
            overlay = overlays[i] if overlays is not None else None
            image.paste(Image.fromarray(tiles.render(shape, overlay)), (c * tile, top + r * tile))
    draw = ImageDraw.Draw(image)
    width = cols * tile
    if title:
        _draw_centred(draw, _fit_text(lay["title_font"], title, width - 16), width / 2, 5,
                      lay["title_font"], _INK)
    for i, (shape, caption) in enumerate(zip(shapes, lay["captions"])):
        r, c = divmod(i, cols)
        lines = [shape.id] + _caption_lines(caption)
        _draw_caption(draw, lines, c * tile, top + (r + 1) * tile - lay["caption_h"], tile,
                      lay["fonts"])
    _draw_grid_lines(draw, lay, len(shapes))
    _draw_legend(draw, lay["labels"], 0, top + lay["rows"] * tile + 2, width, lay["fonts"][0])
    _save_png(image, png)


def is_shape_file(path) -> bool:
    """Return whether a JSON file is a part graph (``"format": "fame-shape/1"``).

    Raises
    ------
    FameError
        If the file is not readable JSON.
    """
    try:
        data = json.loads(Path(path).read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise FameError(f"cannot read JSON: {exc}", path) from None
    return isinstance(data, dict) and data.get("format") == FORMAT


def shape_files(path, pattern: str = "*.json", limit: int | None = None) -> list:
    """Part-graph files of a folder (file-name order, at most ``limit``), or the file itself.

    Files matching ``pattern`` that are not part graphs (``*.contacts.json``,
    ``*.groups.json``, ...) are skipped.

    Raises
    ------
    FameError
        If the path does not exist or a folder holds no shapes.
    """
    path = Path(path)
    if path.is_file():
        return [path]
    if not path.is_dir():
        raise FameError("no such file or folder", path)
    files = [p for p in sorted(path.glob(pattern), key=lambda p: p.name)
             if p.is_file() and is_shape_file(p)]
    if not files:
        raise FameError(f"no shapes (files {pattern} with \"format\": \"{FORMAT}\")", path)
    return files[:limit]


def sheet_from_paths(paths, png, pattern: str = "*.json", per_folder: int | None = None,
                     **kw) -> list:
    """Draw the shapes of several folders and/or part-graph files as one contact sheet.

    Parameters
    ----------
    paths : list of str or os.PathLike
        Folders of ``ID.json`` + ``ID.ply`` shapes, or single ``ID.json`` files.
    png : str or os.PathLike
        Output file.
    pattern : str
        Glob pattern of the part-graph files in a folder.
    per_folder : int, optional
        Draw only the first shapes of each folder.
    **kw
        Passed to :func:`render_sheet`.

    Returns
    -------
    list of pathlib.Path
        The part-graph files drawn, in sheet order.
    """
    files = [f for p in paths for f in shape_files(p, pattern, per_folder)]
    render_sheet([load_shape(p) for p in files], png, **kw)
    return files


def sheet_from_dir(directory, png, pattern: str = "*.json", **kw) -> list:
    """Draw every shape of one folder as a contact sheet (see :func:`sheet_from_paths`)."""
    return sheet_from_paths([directory], png, pattern, **kw)
