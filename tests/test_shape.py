"""The shape format: exact round trip, and one clear error per kind of bad input."""

import json

import numpy as np
import pytest
from shapes import simple_chair

from fame.errors import FameError
from fame.geometry.shape import load_shape, save_shape


def test_round_trip_is_exact(tmp_path):
    shape = simple_chair()
    shape.meta = {"note": "x"}
    save_shape(shape, tmp_path / "c.json")
    back = load_shape(tmp_path / "c.json")
    assert np.array_equal(back.vertices, shape.vertices)
    assert np.array_equal(back.faces, shape.faces)
    assert np.array_equal(back.face_part, shape.face_part)
    assert back.parts == shape.parts and back.meta == shape.meta
    save_shape(back, tmp_path / "d.json")
    assert (tmp_path / "d.ply").read_bytes() == (tmp_path / "c.ply").read_bytes()


def _saved(tmp_path):
    save_shape(simple_chair(), tmp_path / "c.json")
    return tmp_path / "c.json"


def _edit(path, fn):
    data = json.loads(path.read_text())
    fn(data)
    path.write_text(json.dumps(data))


def test_malformed_json(tmp_path):
    path = _saved(tmp_path)
    path.write_text("{ not json")
    with pytest.raises(FameError, match=r"c\.json: malformed JSON at line 1"):
        load_shape(path)


def test_schema_violation_names_field(tmp_path):
    path = _saved(tmp_path)
    _edit(path, lambda d: d["parts"][1].update(label="flying"))
    with pytest.raises(FameError, match=r"\[parts/1/label\]"):
        load_shape(path)


def test_duplicate_part_ids(tmp_path):
    path = _saved(tmp_path)
    _edit(path, lambda d: d["parts"][1].update(id=0))
    with pytest.raises(FameError, match="duplicate part id 0"):
        load_shape(path)


def test_missing_mesh(tmp_path):
    path = _saved(tmp_path)
    (tmp_path / "c.ply").unlink()
    with pytest.raises(FameError, match=r"c\.ply: mesh file not found"):
        load_shape(path)


def test_non_finite_coordinates_not_saved(tmp_path):
    shape = simple_chair()
    shape.vertices[3, 2] = np.nan
    with pytest.raises(FameError, match="non-finite"):
        save_shape(shape, tmp_path / "c.json")
    assert list(tmp_path.iterdir()) == []


def test_zero_area_part(tmp_path):
    shape = simple_chair()
    keep = shape.face_part == 1
    shape.vertices[np.unique(shape.faces[keep])] = shape.vertices[shape.faces[keep][0, 0]]
    with pytest.raises(FameError, match=r"part 1 \(back\) has zero area"):
        save_shape(shape, tmp_path / "c.json")


def test_part_without_faces(tmp_path):
    path = _saved(tmp_path)
    _edit(path, lambda d: d["parts"].append({"id": 9, "name": "arm", "label": None,
                                            "symmetry": None}))
    with pytest.raises(FameError, match="part 9 .* has no faces"):
        load_shape(path)


def test_failed_save_keeps_previous_files(tmp_path):
    path = _saved(tmp_path)
    before = path.read_bytes(), (tmp_path / "c.ply").read_bytes()
    bad = simple_chair()
    bad.parts[0].label = "unknown"
    with pytest.raises(FameError):
        save_shape(bad, path)
    assert (path.read_bytes(), (tmp_path / "c.ply").read_bytes()) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["c.json", "c.ply"]
