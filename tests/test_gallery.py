"""Diversity selection, ranking and gallery sheets, and their command line."""

import json

import numpy as np
import pytest
from PIL import Image
from shapes import simple_chair, simple_table

from cli import run
from fame.views.diversity import diverse_artefact, farthest_point_order, keep_count
from fame.errors import FameError
from fame.views.gallery import caption, labels_carried, rank, ranked_artefact, render_gallery
from fame.views.render import sheet_size
from fame.schemas import validate
from fame.geometry.shape import save_shape


def line_distances(xs):
    """Distances between points on a line."""
    xs = np.asarray(xs, float)
    return np.abs(xs[:, None] - xs[None, :])


def test_keep_count():
    assert keep_count(10, 0.5) == 5 and keep_count(7, 0.5) == 4
    assert keep_count(1, 0.5) == 1 and keep_count(0, 0.5) == 0
    assert keep_count(3, 0.1) == 1
    with pytest.raises(FameError, match="keep fraction"):
        keep_count(4, 0.0)


def test_farthest_point_sampling_takes_the_extremes_first():
    d = line_distances([0, 1, 2, 3, 10])
    order, gaps = farthest_point_order(d, 3, seed=0)
    first = order[0]
    assert gaps[0] is None
    # after the first pick, each next is the farthest from those picked
    assert order[1] == int(np.argmax(d[first]))
    picked = order[:2]
    rest = [i for i in range(5) if i not in picked]
    assert order[2] == max(rest, key=lambda i: min(d[i, j] for j in picked))
    assert gaps[1] >= gaps[2]
    assert farthest_point_order(d, 3, seed=0) == (order, gaps)  # deterministic for a seed


def test_diverse_artefact_records_the_selection():
    ids = ["a", "b", "c", "d"]
    data = diverse_artefact(ids, line_distances([0, 0.1, 5, 9]), 0.5, seed=3)
    validate(data, "diverse")
    assert len(data["kept"]) == 2 and set(data["kept"]) | set(data["dropped"]) == set(ids)
    assert not {"a", "b"} <= set(data["kept"])  # the two nearly equal shapes are not both kept
    whole = diverse_artefact(["x"], np.zeros((1, 1)), 0.5)
    assert whole["kept"] == ["x"] and whole["dropped"] == []
    with pytest.raises(FameError, match="ids for a"):
        diverse_artefact(ids, np.zeros((3, 3)))


def test_ranking_breaks_ties_deterministically():
    entries = [{"id": "b", "s_p": 0.9, "s_m": 1}, {"id": "a", "s_p": 0.9, "s_m": 1},
               {"id": "c", "s_p": 0.9, "s_m": 2}, {"id": "d", "s_p": 0.95, "s_m": 0}]
    assert [e["id"] for e in rank(entries)] == ["d", "c", "a", "b"]
    assert [e["id"] for e in rank(entries, "s_m")] == ["c", "a", "b", "d"]
    assert [e["rank"] for e in rank(entries)] == [1, 2, 3, 4]
    with pytest.raises(FameError, match="cannot rank by"):
        rank(entries, "score")


def scores(sid, s_p, s_m):
    return {"s_p": s_p, "s_m": s_m, "method": "exact", "id": sid}


@pytest.fixture()
def two_shapes():
    return [simple_chair("chair_x"), simple_table("table_y")]


def test_ranked_artefact_and_gallery(two_shapes, tmp_path):
    ranked = ranked_artefact(two_shapes, {"chair_x": scores("chair_x", 0.8, 1),
                                          "table_y": scores("table_y", 0.95, 2)})
    validate(ranked, "ranked")
    assert [e["id"] for e in ranked["shapes"]] == ["table_y", "chair_x"]
    assert ranked["shapes"][1]["labels"] == ["leaning", "sitting", "support"]
    assert caption(ranked["shapes"][0]) == "#1  s_p 0.95 · s_m 2\nplacement, support"
    png = tmp_path / "gallery.png"
    assert render_gallery(two_shapes, ranked, png, title="t", tile=200) == ["table_y", "chair_x"]
    with Image.open(png) as im:
        assert im.size == sheet_size(two_shapes, None, 200, "t",
                                     [caption(e) for e in ranked["shapes"]])
    with pytest.raises(FameError, match="no scores for shapes"):
        ranked_artefact(two_shapes, {"chair_x": scores("chair_x", 0.8, 1)})
    with pytest.raises(FameError, match="not among the shapes"):
        render_gallery(two_shapes[:1], ranked, png)


def test_two_line_captions_take_more_of_the_tile(two_shapes):
    from fame.views.render import _sheet_layout

    one = _sheet_layout(two_shapes, 2, 200, None, ["a", "b"])
    two = _sheet_layout(two_shapes, 2, 200, None, ["a\nb", "c"])
    assert two["caption_h"] > one["caption_h"] and two["size"] == one["size"]


def test_labels_carried(two_shapes):
    assert labels_carried(two_shapes[1]) == ["placement", "support"]




def test_cli_lfd_and_diverse(two_shapes, tmp_path, capsys):
    for s in two_shapes:
        save_shape(s, tmp_path / "shapes" / f"{s.id}.json")
    code, out, _ = run(capsys, "lfd", tmp_path / "shapes", "--json")
    data = json.loads(out)
    assert code == 0 and data["ids"] == ["chair_x", "table_y"]
    d = np.array(data["distance"])
    assert d.shape == (2, 2) and d[0, 0] == 0 and d[0, 1] == d[1, 0] > 0
    code, out, _ = run(capsys, "diverse", tmp_path / "shapes", "--fraction", "0.5", "-o",
                       tmp_path / "diverse.json", "--json")
    assert code == 0 and len(json.loads(out)["kept"]) == 1
    validate(json.loads((tmp_path / "diverse.json").read_text()), "diverse")


def test_cli_sheet_gallery(two_shapes, tmp_path, capsys):
    from fame.atomic import write_json

    for s, (s_p, s_m) in zip(two_shapes, [(0.7, 1), (0.9, 1)]):
        save_shape(s, tmp_path / "shapes" / f"{s.id}.json")
        full = {"format": "fame-scores/1", "id": s.id, "method": "exact", "params": {},
                "theta": 0.9, "parts": len(s.parts), "units": [[p] for p in s.part_ids],
                "validity": {"connected": True, "stable": True}, "relevant": [], "searched": [],
                "categories": {}, "s_p": s_p, "s_m": s_m, "evaluations": 1,
                "category_evaluations": 1, "seconds": 0.1}
        write_json(tmp_path / "scores" / f"{s.id}.json", full)
    code, _, err = run(capsys, "sheet", tmp_path / "shapes", "--scores", tmp_path / "scores",
                       "--tile", "160", "-o", tmp_path / "g.png")
    assert code == 0 and "ranked by s_p" in err and (tmp_path / "g.png").exists()
    (tmp_path / "scores" / "table_y.json").unlink()
    code, _, err = run(capsys, "sheet", tmp_path / "shapes", "--scores", tmp_path / "scores",
                       "-o", tmp_path / "h.png")
    assert code == 1 and "no score artefact for shape 'table_y'" in err
    assert not (tmp_path / "h.png").exists()
