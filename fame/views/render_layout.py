"""Contact-sheet layout for :mod:`fame.views.render`: grid, captions and sizes.

The rows and columns of a sheet, the checked captions and pixel sizes, the
geometry of a sheet (tile, caption, title and legend heights, fonts, total
size) and the drawing of the captions under the tiles and the lines between
them.
"""

from __future__ import annotations

import math

from ..errors import FameError
from .render_colours import _INK, _MUTED, labels_present, legend_entries
from .render_text import _draw_centred, _fit_text, _font, _font_size, _legend_height, _line_height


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

