"""Tests of the offscreen pictures: colours, sizes, fitting, sheets, atomic writes."""

from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image
from shapes import simple_chair, simple_table

from fame.views import render
from fame.errors import FameError
from fame.geometry.shape import save_shape
from fame.vocab import LABELS

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
WHITE = np.array([255, 255, 255])


def labelled_chair(shape_id="chair_test", back_label=None):
    """Box seat (sitting), cylinder legs (support), box back (``back_label``)."""
    return simple_chair(shape_id, back_label)


def labelled_table(shape_id="table_test"):
    """A top (placement) on four box legs (support)."""
    return simple_table(shape_id)


def read_png(path) -> np.ndarray:
    """Return the RGB pixels of a PNG after checking its signature."""
    assert path.read_bytes()[:8] == PNG_SIGNATURE
    with Image.open(path) as im:
        assert im.format == "PNG"
        return np.asarray(im.convert("RGB"))


def colour_mask(pixels, rgb, max_angle_deg=3.0) -> np.ndarray:
    """Pixels whose chromaticity is that of ``rgb`` (0..1), whatever their shading."""
    px = pixels.reshape(-1, 3).astype(float)
    target = np.asarray(rgb, float) / np.linalg.norm(rgb)
    norm = np.linalg.norm(px, axis=1)
    cos = px @ target / np.maximum(norm, 1e-9)
    lit = (norm > 40) & (px.max(axis=1) < 250)
    return (lit & (cos > np.cos(np.radians(max_angle_deg)))).reshape(pixels.shape[:2])


def content_box(pixels):
    """Row and column extent ``(r0, r1, c0, c1)`` of the non-white pixels."""
    rows, cols = np.nonzero((pixels != WHITE).any(axis=2))
    return rows.min(), rows.max(), cols.min(), cols.max()


@pytest.fixture(scope="module")
def chair_png(tmp_path_factory):
    path = tmp_path_factory.mktemp("render") / "chair.png"
    render.render_shape(labelled_chair(), path, size=400)
    return path


@pytest.fixture(scope="module")
def sheet(tmp_path_factory):
    shapes = [labelled_chair("chair_a"), labelled_table("table_b"),
              labelled_chair("chair_c", "leaning"), labelled_table("table_d"),
              labelled_chair("chair_e")]
    captions = ["score 0.91", None, "", "score 0.12", "score 0.50"]
    path = tmp_path_factory.mktemp("sheet") / "sheet.png"
    render.render_sheet(shapes, path, tile=200, title="five shapes", captions=captions)
    return shapes, captions, path


# ----------------------------------------------------------------- colours and camera

def test_label_colours_cover_every_label_and_are_distinct():
    assert set(render.LABEL_COLOURS) == set(LABELS)
    colours = np.array(list(render.LABEL_COLOURS.values()) + [render.UNLABELED_COLOUR])
    assert ((colours >= 0) & (colours <= 1)).all()
    gaps = np.linalg.norm(colours[:, None] - colours[None], axis=2)
    assert gaps[np.triu_indices(len(colours), 1)].min() > 0.15


def test_unknown_label_is_an_error():
    with pytest.raises(FameError, match="unknown label"):
        render.label_colour("flying")


def test_labels_present_in_vocabulary_order_unlabeled_last():
    shapes = [labelled_chair(), labelled_table()]
    assert render.labels_present(shapes) == ["sitting", "placement", "support", None]


def test_view_direction_is_front_left_above():
    d = render.view_direction()
    assert np.isclose(np.linalg.norm(d), 1)
    assert d[0] < 0 and d[1] < 0 and d[2] > 0
    assert np.isclose(np.degrees(np.arcsin(d[2])), render.ELEVATION)
    assert np.isclose(np.degrees(np.arctan2(-d[0], -d[1])), render.AZIMUTH)


def test_fit_view_keeps_every_point_inside_with_a_margin():
    pts = labelled_table().vertices
    aspect = 1.5
    view = render.fit_view(pts, aspect)
    up = np.asarray(view["up"])
    toward = np.asarray(view["position"]) - view["focal_point"]
    right = np.cross(-toward, up)
    right /= np.linalg.norm(right)
    rel = pts - view["focal_point"]
    half_h = view["parallel_scale"]
    assert np.abs(rel @ up).max() < half_h
    assert np.abs(rel @ right).max() < half_h * aspect
    # tight: the object spans most of the limiting direction
    assert max(np.ptp(rel @ up) / (2 * half_h), np.ptp(rel @ right) / (2 * half_h * aspect)) > 0.8


# ----------------------------------------------------------------- one shape

def test_render_shape_size_and_format(chair_png):
    pixels = read_png(chair_png)
    assert pixels.shape == (400, 400, 3)
    assert (pixels != WHITE).any(axis=2).mean() > 0.05


def test_render_shape_shows_label_colours(chair_png):
    pixels = read_png(chair_png)
    assert colour_mask(pixels, render.LABEL_COLOURS["sitting"]).sum() > 500
    assert colour_mask(pixels, render.LABEL_COLOURS["support"]).sum() > 200
    grey = render.UNLABELED_COLOUR
    assert colour_mask(pixels, render.LABEL_COLOURS["leaning"]).sum() < 20
    neutral = (np.ptp(pixels.astype(int), axis=2) < 6) & (pixels.max(axis=2) < 225) \
        & (pixels.min(axis=2) > 60)
    assert neutral.sum() > 300, f"no shaded {grey} (unlabeled back) pixels"


def test_render_shape_fills_the_picture(chair_png):
    pixels = read_png(chair_png)
    r0, r1, _, _ = content_box(pixels[:300])  # the picture, above the caption band
    assert r0 < 30 and r1 > 270


def test_render_shape_failure_leaves_no_file(tmp_path):
    shape = labelled_chair()
    shape.parts[0].label = "flying"
    out = tmp_path / "bad.png"
    with pytest.raises(FameError):
        render.render_shape(shape, out)
    assert list(tmp_path.iterdir()) == []


def test_render_shape_replaces_existing_file(tmp_path):
    out = tmp_path / "one.png"
    out.write_bytes(b"old")
    render.render_shape(labelled_table(), out, size=128, title="a title")
    assert read_png(out).shape == (128, 128, 3)
    assert [p.name for p in tmp_path.iterdir()] == ["one.png"]


# ----------------------------------------------------------------- sheets

@pytest.mark.parametrize("count, columns, expected", [
    (1, None, (1, 1)), (2, None, (1, 2)), (5, None, (2, 3)), (24, None, (4, 6)),
    (100, None, (8, 13)), (5, 4, (2, 4)), (3, 10, (1, 3)), (7, 1, (7, 1)),
])
def test_sheet_grid(count, columns, expected):
    assert render.sheet_grid(count, columns) == expected


def test_sheet_grid_rejects_bad_columns():
    with pytest.raises(FameError):
        render.sheet_grid(4, 0)


def test_render_sheet_size(sheet):
    shapes, captions, path = sheet
    pixels = read_png(path)
    width, height = render.sheet_size(shapes, tile=200, title="five shapes", captions=captions)
    assert pixels.shape == (height, width, 3)
    assert width == 3 * 200
    assert 2 * 200 < height < 2 * 200 + 120


def test_render_sheet_draws_each_shape_in_its_tile(sheet):
    shapes, _, path = sheet
    pixels = read_png(path)
    title_h = pixels.shape[0] - render.sheet_size(shapes, tile=200)[1]  # the untitled sheet
    assert title_h > 0
    expect = {"chair": "sitting", "table": "placement"}
    for i, shape in enumerate(shapes):
        r, c = divmod(i, 3)
        tile = pixels[title_h + r * 200: title_h + (r + 1) * 200 - 40, c * 200:(c + 1) * 200]
        kind = shape.id.split("_")[0]
        assert colour_mask(tile, render.LABEL_COLOURS[expect[kind]]).sum() > 100, shape.id
        other = expect["table" if kind == "chair" else "chair"]
        assert colour_mask(tile, render.LABEL_COLOURS[other]).sum() < 10, shape.id
        r0, r1, c0, c1 = content_box(tile[5:, 5:-5])
        assert max((r1 - r0) / tile.shape[0], (c1 - c0) / tile.shape[1]) > 0.7, shape.id
    leaning = colour_mask(pixels[:title_h + 2 * 200], render.LABEL_COLOURS["leaning"])
    cols = np.nonzero(leaning.any(axis=0))[0]
    assert 2 * 200 <= cols.min() and cols.max() < 3 * 200  # only chair_c leans


def test_render_sheet_legend_lists_every_label_present(sheet):
    shapes, _, path = sheet
    pixels = read_png(path)
    title_h = pixels.shape[0] - render.sheet_size(shapes, tile=200)[1]
    strip = pixels[title_h + 2 * 200:]
    for label in ("sitting", "leaning", "placement", "support"):
        assert colour_mask(strip, render.LABEL_COLOURS[label]).sum() > 10, label
    assert colour_mask(strip, render.LABEL_COLOURS["storage"]).sum() == 0


def test_render_sheet_single_shape(tmp_path):
    out = tmp_path / "one.png"
    render.render_sheet([labelled_table()], out, tile=160)
    pixels = read_png(out)
    assert pixels.shape[1] == 160
    assert pixels.shape[0] == render.sheet_size([labelled_table()], tile=160)[1]


def test_render_sheet_empty_raises_and_writes_nothing(tmp_path):
    out = tmp_path / "empty.png"
    with pytest.raises(FameError):
        render.render_sheet([], out)
    assert not out.exists()
    assert list(tmp_path.iterdir()) == []


def test_render_sheet_caption_count_must_match(tmp_path):
    with pytest.raises(FameError, match="captions"):
        render.render_sheet([labelled_chair()], tmp_path / "x.png", captions=["a", "b"])
    assert list(tmp_path.iterdir()) == []


def test_fit_text_shortens_long_ids():
    font = render._font(12)
    long_id = "bench_0001_x_chair_0004__crossover_g12_child_0003"
    short = render._fit_text(font, long_id, 150, middle=True)
    assert font.getlength(short) <= 150
    assert short.startswith("bench") and short.endswith("0003") and "\u2026" in short
    assert render._fit_text(font, "chair_0001", 150) == "chair_0001"


# ----------------------------------------------------------------- folders

def test_sheet_from_dir_skips_files_that_are_not_shapes(tmp_path):
    save_shape(labelled_table("b_table"), tmp_path / "b_table.json")
    save_shape(labelled_chair("a_chair"), tmp_path / "a_chair.json")
    (tmp_path / "a_chair.contacts.json").write_text(json.dumps({"pairs": []}))
    (tmp_path / "run.groups.json").write_text(json.dumps([1, 2]))
    out = tmp_path / "sheets" / "all.png"
    drawn = render.sheet_from_dir(tmp_path, out, tile=128, title="folder")
    assert [p.name for p in drawn] == ["a_chair.json", "b_table.json"]
    pixels = read_png(out)
    assert pixels.shape[1] == 2 * 128


def test_sheet_from_dir_without_shapes_raises(tmp_path):
    (tmp_path / "x.contacts.json").write_text("{}")
    with pytest.raises(FameError, match="no shapes"):
        render.sheet_from_dir(tmp_path, tmp_path / "out.png")
    assert not (tmp_path / "out.png").exists()
    with pytest.raises(FameError):
        render.sheet_from_dir(tmp_path / "missing", tmp_path / "out.png")


def test_sheet_overlay_draws_dots_in_their_colour(tmp_path):
    shape = simple_chair("overlay")
    seat_top = shape.part_mesh(0).vertices
    dots = (seat_top, np.tile(render.LABEL_COLOURS["hanging"], (len(seat_top), 1)))
    out = tmp_path / "o.png"
    render.render_sheet([shape], out, tile=200, overlays=[dots])
    pixels = read_png(out)[:150]  # the tile's picture, above its caption and the legend
    assert colour_mask(pixels, render.LABEL_COLOURS["hanging"], 6).sum() > 20
    assert colour_mask(pixels, render.LABEL_COLOURS["sitting"], 3).sum() == 0  # ghost is grey
