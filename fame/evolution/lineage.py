"""The lineage picture of an evolution: a family tree of some shapes back to the initial parents.

Every shape of an evolution is a node ``id -> {"generation": int, "parents": [ids]}``
(the initial parents are generation 0, with no parents). :func:`ancestry` keeps
the shown shapes and all their ancestors; :func:`layout` gives each of them a
row (its generation among those present, generation 0 on top) and a column,
ordering every row by the mean position of its parents (and, in one sweep
back up, of its children) so that lines cross little; :func:`lineage_picture`
draws the tree as a PNG with one band per generation, a thumbnail of every
shape (parts coloured by label, see :mod:`fame.views.render`), straight lines from
each parent to its children under the thumbnails, the shown shapes framed and
the label legend at the bottom.
"""

from __future__ import annotations

import math

from ..views import render
from ..errors import FameError

#: Colour of the frame around a shown shape.
SHOWN_COLOUR = (200, 30, 60)
#: Colour of the lines from parents to children.
EDGE_COLOUR = (120, 120, 120)
#: Most pixels of the supersampled mask the lines are drawn into.
EDGE_MASK_PIXELS = 40_000_000


# --------------------------------------------------------------------------- tree

def _shown_ids(shown) -> list:
    """The shown ids as a list without repeats (a single string is one id)."""
    if isinstance(shown, str):
        shown = [shown]
    return list(dict.fromkeys(shown))


def _generation(nodes: dict, sid) -> int:
    """The generation of node ``sid``, checked."""
    node = nodes[sid]
    if not isinstance(node, dict) or "generation" not in node:
        raise FameError(f"lineage node {sid!r} has no generation", field=f"{sid}/generation")
    try:
        return int(node["generation"])
    except (TypeError, ValueError):
        raise FameError(f"lineage node {sid!r}: generation {node['generation']!r} is not an "
                        "integer", field=f"{sid}/generation") from None


def _parents(nodes: dict, sid) -> list:
    """The parents of node ``sid`` that are nodes too (unknown ids are ignored)."""
    return [p for p in dict.fromkeys(nodes[sid].get("parents") or []) if p in nodes]


def ancestry(nodes: dict, shown) -> dict:
    """Keep the shown shapes and all their ancestors.

    Parameters
    ----------
    nodes : dict
        ``id -> {"generation": int, "parents": [ids]}`` for every shape of the
        evolution; the initial parents (generation 0) have ``parents == []``.
    shown : iterable of str
        The ids whose family tree is drawn.

    Returns
    -------
    dict
        The sub-dict of ``nodes`` (same values, in the order of ``nodes``) of
        the shown ids and their ancestors. Parents whose id is not in
        ``nodes`` are ignored.

    Raises
    ------
    FameError
        If a shown id is not in ``nodes``.
    """
    todo = _shown_ids(shown)
    missing = [sid for sid in todo if sid not in nodes]
    if missing:
        raise FameError(f"shown shapes not in the evolution: {', '.join(map(str, missing))}")
    keep = set()
    while todo:
        sid = todo.pop()
        if sid not in keep:
            keep.add(sid)
            todo.extend(_parents(nodes, sid))
    return {sid: node for sid, node in nodes.items() if sid in keep}


def edges(tree: dict) -> list:
    """The ``(parent, child)`` pairs of a tree whose parent is in the tree too."""
    return [(p, sid) for sid in tree for p in _parents(tree, sid)]


# --------------------------------------------------------------------------- layout

def _rows(tree: dict) -> list:
    """The ids of each generation present, generation order, each row sorted by id."""
    gens = {sid: _generation(tree, sid) for sid in tree}
    order = sorted(set(gens.values()))
    return [sorted((sid for sid in tree if gens[sid] == g), key=str) for g in order]


def _centred(rows: list) -> dict:
    """Id -> horizontal position, each row centred on 0 (columns one apart)."""
    return {sid: c - (len(row) - 1) / 2 for row in rows for c, sid in enumerate(row)}


def _reorder(row: list, neighbours: dict, pos: dict) -> list:
    """Sort a row by the mean position of its neighbours, ties by id.

    Ids without neighbours keep their current position as key.
    """
    def key(sid):
        near = [pos[n] for n in neighbours.get(sid, ()) if n in pos]
        return (sum(near) / len(near) if near else pos[sid], str(sid))

    return sorted(row, key=key)


def _sweep(rows: list, neighbours: dict, indices) -> None:
    """Reorder ``rows[i]`` for every ``i`` of ``indices`` in turn (in place)."""
    for i in indices:
        pos = _centred(rows)
        rows[i] = _reorder(rows[i], neighbours, pos)


def layout(tree: dict) -> dict:
    """Place every node of a tree in a row and a column.

    Parameters
    ----------
    tree : dict
        ``id -> {"generation": int, "parents": [ids]}``, e.g. from :func:`ancestry`.

    Returns
    -------
    dict
        ``id -> (row, column)``: the row is the index of the node's generation
        among the generations present (0 on top). Within a row, nodes are
        ordered by the mean (row-centred) column of their parents, then once
        bottom-up by that of their children and again top-down (a simple
        barycentre heuristic against line crossings), ties by id; the order
        depends only on the tree.
    """
    rows = _rows(tree)
    row_of = {sid: r for r, row in enumerate(rows) for sid in row}
    up, down = {}, {}
    for p, c in edges(tree):
        if row_of[p] < row_of[c]:
            up.setdefault(c, []).append(p)
            down.setdefault(p, []).append(c)
    top_down = range(1, len(rows))
    _sweep(rows, up, top_down)
    _sweep(rows, down, range(len(rows) - 2, -1, -1))
    _sweep(rows, up, top_down)
    return {sid: (r, c) for r, row in enumerate(rows) for c, sid in enumerate(row)}


# --------------------------------------------------------------------------- picture

def generation_label(generation: int) -> str:
    """The label of a generation's band: ``"G0 (parents)"``, ``"G1"``, ..."""
    return f"G{generation} (parents)" if generation == 0 else f"G{generation}"


def _geometry(tree: dict, places: dict, tile: int, labels: list) -> dict:
    """Compute the geometry of a lineage picture.

    Returns
    -------
    dict
        ``fonts`` (id font, small font), ``title_font``, ``label_font``,
        ``caption_h``, ``title_h``, ``margin`` (width of the generation labels),
        ``rows`` (``[(generation, top)]``), ``boxes`` (``id -> (x0, y0, x1, y1)``
        of each node's ``tile x tile`` cell), ``legend_top``, ``size``.
    """
    size = render._font_size(tile)
    fonts = (render._font(size), render._font(max(10, size - 1)))
    title_font, label_font = render._font(round(size * 1.5)), render._font(size + 1)
    lh = render._line_height(fonts[0])
    title_h = render._line_height(title_font) + lh + 10
    gens = sorted({_generation(tree, sid) for sid in tree})
    pad = lh
    margin = int(max(label_font.getlength(generation_label(g)) for g in gens) + 2 * pad)
    cols = max(sum(1 for r, _ in places.values() if r == i) for i in range(len(gens)))
    width = margin + cols * tile
    gap = max(36, tile // 3)
    row_tops = [title_h + i * (tile + gap) for i in range(len(gens))]
    counts = [sum(1 for r, _ in places.values() if r == i) for i in range(len(gens))]
    boxes = {}
    for sid, (r, c) in places.items():
        x0 = margin + (cols - counts[r]) * tile / 2 + c * tile
        boxes[sid] = (round(x0), row_tops[r], round(x0) + tile, row_tops[r] + tile)
    legend_top = row_tops[-1] + tile + lh // 2
    legend_h = render._legend_height(labels, width, fonts[0]) + 4
    return {"fonts": fonts, "title_font": title_font, "label_font": label_font,
            "caption_h": lh + 4, "title_h": title_h, "margin": margin, "pad": pad,
            "rows": list(zip(gens, row_tops)), "boxes": boxes, "legend_top": legend_top,
            "size": (width, legend_top + legend_h)}


def _draw_edges(image, tree: dict, boxes: dict, width: int, supersample: int = 4) -> None:
    """Straight lines from the bottom centre of each parent's cell to the top of its child's.

    Drawn up to ``supersample`` times larger (less for a very large picture,
    :data:`EDGE_MASK_PIXELS`) into a mask that is averaged down, for smooth
    lines.
    """
    from PIL import Image, ImageDraw

    k = max(1, min(supersample, int(math.sqrt(EDGE_MASK_PIXELS / (image.width * image.height)))))
    mask = Image.new("L", (image.width * k, image.height * k), 0)
    draw = ImageDraw.Draw(mask)
    for p, c in edges(tree):
        px, py = (boxes[p][0] + boxes[p][2]) / 2, boxes[p][3]
        cx, cy = (boxes[c][0] + boxes[c][2]) / 2, boxes[c][1]
        draw.line([(px * k, py * k), (cx * k, cy * k)], fill=255, width=width * k)
    image.paste(EDGE_COLOUR, (0, 0), mask.resize(image.size, Image.Resampling.BOX))


def _draw_nodes(image, draw, thumbs: dict, geo: dict, shown: list) -> None:
    """Paste the thumbnails, write the ids under them and frame the shown ones."""
    from PIL import Image

    for sid, (x0, y0, x1, y1) in geo["boxes"].items():
        image.paste(Image.fromarray(thumbs[sid]), (x0, y0))
        draw.rectangle([x0, y1 - geo["caption_h"], x1 - 1, y1 - 1], fill=render._BACKGROUND)
        render._draw_caption(draw, [str(sid)], x0, y1 - geo["caption_h"], x1 - x0, geo["fonts"])
    for sid in shown:
        x0, y0, x1, y1 = geo["boxes"][sid]
        frame = max(2, (x1 - x0) // 60)
        draw.rectangle([x0 + 2, y0 + 2, x1 - 3, y1 - 3], outline=SHOWN_COLOUR, width=frame)


def _draw_bands(draw, geo: dict, tile: int) -> None:
    """The generation labels at the left and light rules between the bands."""
    for k, (gen, top) in enumerate(geo["rows"]):
        draw.text((geo["pad"], top + tile / 2), generation_label(gen), font=geo["label_font"],
                  fill=render._INK, anchor="lm")
        if k:
            rule = top - (top - geo["rows"][k - 1][1] - tile) / 2
            draw.line([(geo["pad"] / 2, rule), (geo["margin"] - geo["pad"] / 2, rule)],
                      fill=(215, 215, 215))


def _draw_title(draw, geo: dict, title: str, note: str) -> None:
    """The title and a muted note under it, centred."""
    width = geo["size"][0]
    font, small = geo["title_font"], geo["fonts"][0]
    render._draw_centred(draw, render._fit_text(font, title, width - 16), width / 2, 4, font,
                         render._INK)
    render._draw_centred(draw, render._fit_text(small, note, width - 16), width / 2,
                         4 + render._line_height(font), small, render._MUTED)


def _thumbnails(tree: dict, shapes: dict, tile: int, caption_h: int) -> dict:
    """Render every node's shape once (one render window for all)."""
    missing = [sid for sid in tree if sid not in shapes]
    if missing:
        raise FameError(f"no shape for lineage nodes: {', '.join(map(str, missing))}")
    with render.TileRenderer(tile, tile - caption_h) as tiles:
        return {sid: tiles.render(shapes[sid]) for sid in tree}


def lineage_picture(nodes: dict, shapes: dict, shown, png, title: str | None = None,
                    tile: int = 160) -> dict:
    """Draw the family tree of some shapes back to the initial parents as a PNG.

    One band per generation present (its label, ``"G0 (parents)"``, ``"G1"``,
    ..., at the left; generation 0 on top), each shape a ``tile x tile`` cell
    (its thumbnail, parts coloured by label, and its id under it), straight
    lines from every parent to its children under the thumbnails, the shown
    shapes framed in :data:`SHOWN_COLOUR`, a title band at the top and the
    legend of the labels present at the bottom. The width is the most shapes
    of a generation times ``tile`` plus the label margin; shorter rows are
    centred.

    Parameters
    ----------
    nodes : dict
        ``id -> {"generation": int, "parents": [ids]}`` for every shape of the
        evolution (see :func:`ancestry`).
    shapes : dict
        ``id -> fame.geometry.shape.Shape``, at least for the shown shapes' ancestry.
    shown : iterable of str
        The ids whose family tree is drawn.
    png : str or os.PathLike
        Output file, written atomically.
    title : str, optional
        Title of the picture; ``"Lineage of ID, ..."`` by default.
    tile : int
        Cell size in pixels (at least 96).

    Returns
    -------
    dict
        ``nodes`` (shapes drawn), ``edges`` (lines drawn) and ``size``
        (``(width, height)`` of the PNG).

    Raises
    ------
    FameError
        If ``shown`` is empty, a shown id is not in ``nodes``, a shape is
        missing or rendering fails.
    """
    from PIL import Image, ImageDraw

    shown = _shown_ids(shown)
    if not shown:
        raise FameError("no shapes to show in the lineage picture")
    tile = render._check_pixels(tile, "tile")
    tree = ancestry(nodes, shown)
    labels = render.legend_entries(render.labels_present([shapes[sid] for sid in tree
                                                         if sid in shapes]))
    geo = _geometry(tree, layout(tree), tile, labels)
    thumbs = _thumbnails(tree, shapes, tile, geo["caption_h"])
    links = edges(tree)
    image = Image.new("RGB", geo["size"], render._BACKGROUND)
    draw = ImageDraw.Draw(image)
    _draw_edges(image, tree, geo["boxes"], max(2, tile // 80))
    _draw_nodes(image, draw, thumbs, geo, shown)
    _draw_bands(draw, geo, tile)
    title = title if title else "Lineage of " + ", ".join(map(str, shown))
    note = f"{len(tree)} shapes, {len(links)} parent-child links; the shapes shown are framed"
    _draw_title(draw, geo, title, note)
    render._draw_legend(draw, labels, 0, geo["legend_top"], geo["size"][0], geo["fonts"][0])
    render._save_png(image, png)
    return {"nodes": len(tree), "edges": len(links), "size": tuple(image.size)}
