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

The pieces live in their own modules, re-exported here: the colours and labels
(:mod:`fame.views.render_colours`), the camera and the render window
(:mod:`fame.views.render_tiles`), the lettering and the legend
(:mod:`fame.views.render_text`) and the layout of a contact sheet
(:mod:`fame.views.render_layout`); this module draws and writes the pictures
and finds the shapes of a folder.
"""

from __future__ import annotations

import json
from pathlib import Path

from ..atomic import atomic_path
from ..errors import FameError
from ..geometry.shape import FORMAT, load_shape
from .render_colours import (LABEL_COLOURS, UNLABELED_COLOUR, _BACKGROUND, _INK, _MUTED,
                             label_colour, labels_present, legend_entries, ordered_labels)
from .render_layout import (_caption_lines, _check_pixels, _draw_caption, _draw_grid_lines,
                            _sheet_layout, sheet_grid, sheet_size)
from .render_text import (_draw_centred, _draw_legend, _fit_text, _font, _font_size,
                          _legend_height, _line_height)
from .render_tiles import AZIMUTH, ELEVATION, MARGIN, TileRenderer, fit_view, view_direction

__all__ = [
    # colours and labels (render_colours)
    "LABEL_COLOURS", "UNLABELED_COLOUR", "label_colour", "labels_present", "ordered_labels",
    "legend_entries", "_BACKGROUND", "_INK", "_MUTED",
    # camera and render window (render_tiles)
    "AZIMUTH", "ELEVATION", "MARGIN", "view_direction", "fit_view", "TileRenderer",
    # lettering and legend (render_text)
    "_font_size", "_font", "_line_height", "_fit_text", "_draw_centred", "_legend_height",
    "_draw_legend",
    # contact-sheet layout (render_layout)
    "sheet_grid", "sheet_size", "_sheet_layout", "_check_pixels", "_draw_caption",
    # this module
    "render_message", "render_shape", "thumbnails", "render_sheet", "is_shape_file",
    "shape_files", "sheet_from_paths", "sheet_from_dir", "_save_png",
]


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
