"""Tests of the lineage picture: ancestry, layout and the drawn family tree."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image
from shapes import simple_chair, simple_table

from fame.views import render
from fame.errors import FameError
from fame.evolution import lineage

BACKGROUND = np.array(render._BACKGROUND)
TILE = 120


def evolution() -> dict:
    """Two generations bred from a chair and a table, plus shapes outside the shown tree."""
    return {
        "chair": {"generation": 0, "parents": []},
        "table": {"generation": 0, "parents": []},
        "stool": {"generation": 0, "parents": []},
        "gen1_o0000": {"generation": 1, "parents": ["chair", "table"]},
        "gen1_o0003": {"generation": 1, "parents": ["chair", "not_a_shape"]},
        "gen1_o0005": {"generation": 1, "parents": ["stool"]},
        "gen2_o0001": {"generation": 2, "parents": ["gen1_o0000", "gen1_o0003"]},
    }


def evolution_shapes(nodes) -> dict:
    """A table for the table and its first child, chairs for the rest."""
    return {sid: simple_table(sid) if sid in ("table", "gen1_o0000") else simple_chair(sid)
            for sid in nodes}


# --------------------------------------------------------------------------- ancestry

def test_ancestry_keeps_exactly_the_ancestors():
    nodes = evolution()
    tree = lineage.ancestry(nodes, ["gen2_o0001"])
    assert set(tree) == {"gen2_o0001", "gen1_o0000", "gen1_o0003", "chair", "table"}
    assert all(tree[sid] is nodes[sid] for sid in tree)
    assert list(tree) == [sid for sid in nodes if sid in tree]  # the order of nodes


def test_ancestry_ignores_unknown_parents_and_accepts_one_id():
    tree = lineage.ancestry(evolution(), "gen1_o0003")
    assert set(tree) == {"gen1_o0003", "chair"}
    assert set(lineage.ancestry(evolution(), ["chair", "chair"])) == {"chair"}


def test_ancestry_refuses_unknown_shown_ids():
    with pytest.raises(FameError, match="gen9_o0000"):
        lineage.ancestry(evolution(), ["gen2_o0001", "gen9_o0000"])


def test_edges_are_the_links_inside_the_tree():
    tree = lineage.ancestry(evolution(), ["gen2_o0001"])
    assert sorted(lineage.edges(tree)) == sorted([
        ("chair", "gen1_o0000"), ("table", "gen1_o0000"), ("chair", "gen1_o0003"),
        ("gen1_o0000", "gen2_o0001"), ("gen1_o0003", "gen2_o0001")])


# --------------------------------------------------------------------------- layout

def test_layout_rows_are_generations_with_parents_above_children():
    tree = lineage.ancestry(evolution(), ["gen2_o0001", "gen1_o0005"])
    places = lineage.layout(tree)
    assert set(places) == set(tree)
    for sid, (row, _) in places.items():
        assert row == tree[sid]["generation"]  # generations 0, 1, 2 are all present
    for parent, child in lineage.edges(tree):
        assert places[parent][0] < places[child][0]
    for row in {r for r, _ in places.values()}:
        cols = sorted(c for r, c in places.values() if r == row)
        assert cols == list(range(len(cols)))


def test_layout_rows_skip_missing_generations():
    nodes = {"a": {"generation": 0, "parents": []},
             "b": {"generation": 3, "parents": ["a"]}}
    assert lineage.layout(nodes) == {"a": (0, 0), "b": (1, 0)}


def test_layout_orders_children_under_their_parents():
    # Sorting by id alone would cross the two lines: "x" is b's child, "y" a's.
    nodes = {"a": {"generation": 0, "parents": []}, "b": {"generation": 0, "parents": []},
             "x": {"generation": 1, "parents": ["b"]}, "y": {"generation": 1, "parents": ["a"]}}
    places = lineage.layout(nodes)
    assert places["y"][1] < places["x"][1]
    assert places["a"][1] < places["b"][1]  # ties in row 0 by id
    reverse = dict(reversed(list(nodes.items())))
    assert lineage.layout(reverse) == places  # stable: only the tree matters


def test_generation_labels():
    assert lineage.generation_label(0) == "G0 (parents)"
    assert lineage.generation_label(2) == "G2"


# --------------------------------------------------------------------------- picture

@pytest.fixture(scope="module")
def picture(tmp_path_factory):
    """The drawn lineage of gen2_o0001, its pixels and its geometry."""
    nodes = evolution()
    shapes = evolution_shapes(nodes)
    png = tmp_path_factory.mktemp("lineage") / "lineage.png"
    info = lineage.lineage_picture(nodes, shapes, ["gen2_o0001"], png, title="Lineage", tile=TILE)
    with Image.open(png) as im:
        assert im.format == "PNG"
        pixels = np.asarray(im.convert("RGB"))
    tree = lineage.ancestry(nodes, ["gen2_o0001"])
    labels = render.labels_present([shapes[sid] for sid in tree])
    geo = lineage._geometry(tree, lineage.layout(tree), TILE, labels)
    return {"png": png, "info": info, "pixels": pixels, "tree": tree, "geo": geo}


def not_background(pixels) -> np.ndarray:
    """Mask of the pixels that differ from the background."""
    return (pixels != BACKGROUND).any(axis=-1)


def test_picture_counts_and_size(picture):
    info, pixels = picture["info"], picture["pixels"]
    assert info["nodes"] == 5 and info["edges"] == 5
    assert info["size"] == (pixels.shape[1], pixels.shape[0]) == picture["geo"]["size"]
    assert [p.name for p in picture["png"].parent.iterdir()] == ["lineage.png"]  # atomic


def test_picture_width_is_widest_row_plus_margin(picture):
    geo = picture["geo"]
    assert geo["size"][0] == geo["margin"] + 2 * TILE  # two shapes in G0 and in G1


def test_every_node_is_a_rendered_thumbnail(picture):
    pixels = picture["pixels"]
    assert not_background(pixels).mean() > 0.05
    for sid, (x0, y0, x1, y1) in picture["geo"]["boxes"].items():
        cell = pixels[y0:y1, x0:x1]
        assert not_background(cell).mean() > 0.05, sid
        assert (np.abs(cell.astype(int) - BACKGROUND).sum(axis=-1) > 150).any(), sid  # colour


def test_rows_are_aligned_and_in_generation_order(picture):
    boxes = picture["geo"]["boxes"]
    tops = {sid: boxes[sid][1] for sid in boxes}
    assert tops["chair"] == tops["table"] < tops["gen1_o0000"] == tops["gen1_o0003"]
    assert tops["gen1_o0003"] < tops["gen2_o0001"]


def test_edges_are_drawn_between_parent_and_child(picture):
    pixels, boxes = picture["pixels"], picture["geo"]["boxes"]
    for parent, child in lineage.edges(picture["tree"]):
        px, bottom = (boxes[parent][0] + boxes[parent][2]) / 2, boxes[parent][3]
        cx, top = (boxes[child][0] + boxes[child][2]) / 2, boxes[child][1]
        assert bottom < top
        column = pixels[bottom + 2:top - 2, int(round((px + cx) / 2))]
        assert not_background(column).any(), (parent, child)


def test_gap_band_is_empty_away_from_the_edges(picture):
    pixels, geo = picture["pixels"], picture["geo"]
    boxes = geo["boxes"]
    bottom, top = boxes["chair"][3], boxes["gen1_o0000"][1]
    mid = (bottom + top) // 2
    assert not not_background(pixels[mid, geo["margin"]:geo["margin"] + 4]).any()


def test_shown_shape_is_framed(picture):
    pixels, (x0, y0, x1, y1) = picture["pixels"], picture["geo"]["boxes"]["gen2_o0001"]
    frame = np.array(lineage.SHOWN_COLOUR)
    assert (pixels[y0 + 3, x0 + 10:x1 - 10] == frame).all(axis=-1).mean() > 0.9
    x0, y0, x1, y1 = picture["geo"]["boxes"]["chair"]
    assert not (pixels[y0 + 3, x0 + 10:x1 - 10] == frame).all(axis=-1).any()


def test_picture_refuses_empty_shown_and_missing_shapes(tmp_path):
    nodes = evolution()
    with pytest.raises(FameError, match="no shapes"):
        lineage.lineage_picture(nodes, {}, [], tmp_path / "a.png")
    with pytest.raises(FameError, match="table"):
        lineage.lineage_picture(nodes, {"gen1_o0000": simple_chair("gen1_o0000"),
                                        "chair": simple_chair("chair")},
                                ["gen1_o0000"], tmp_path / "b.png")
    with pytest.raises(FameError, match="nowhere"):
        lineage.lineage_picture(nodes, {}, ["nowhere"], tmp_path / "c.png")
    assert not list(tmp_path.iterdir())
