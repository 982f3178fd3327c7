"""Lettering for the pictures of :mod:`fame.views.render`, drawn with Pillow.

Font sizes and Pillow's built-in scalable font, line heights, text shortened
with an ellipsis to fit a width, centred lines, and the legend strip (rows of
colour swatches and label names). Pillow is imported only inside functions.
"""

from __future__ import annotations

import math

from .render_colours import _INK, _MUTED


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
