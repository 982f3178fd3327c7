"""The `fame` command line: real commands on real files, one-line errors with exit 1."""

import json

import pytest
from shapes import simple_chair

from cli import run
from fame.geometry.shape import load_shape, save_shape




def test_library_render_and_inspect(tmp_path, capsys):
    code, _, err = run(capsys, "library", "--category", "stool", "--count", "2", "-o",
                       str(tmp_path / "lib"))
    assert code == 0 and "wrote 2 stool shapes" in err
    shape = load_shape(tmp_path / "lib" / "stool_0001.json")
    assert shape.categories == ["stool"]
    code, out, _ = run(capsys, "inspect", str(tmp_path / "lib" / "stool_0001.json"))
    assert code == 0 and json.loads(out)["id"] == "stool_0001"
    code, _, _ = run(capsys, "render", str(tmp_path / "lib" / "stool_0000.json"), "-o",
                     str(tmp_path / "one.png"), "--size", "200")
    assert code == 0 and (tmp_path / "one.png").read_bytes()[:4] == b"\x89PNG"
    code, _, err = run(capsys, "sheet", str(tmp_path / "lib"), "-o", str(tmp_path / "s.png"))
    assert code == 0 and "drew 2 shapes" in err


def test_preprocess_command(tmp_path, capsys):
    save_shape(simple_chair("c"), tmp_path / "c.json")
    code, out, _ = run(capsys, "preprocess", str(tmp_path / "c.json"), "-o", str(tmp_path / "o"))
    assert code == 0
    summary = json.loads(out)
    assert summary["points"] == 2048 and summary["connected"] and summary["contact_pairs"] == 5
    assert (tmp_path / "o" / "c.groups.json").exists()


@pytest.mark.parametrize("argv, message", [
    (["library", "--category", "spaceship", "-o", "x"], "unknown category 'spaceship'"),
    (["inspect", "missing.json"], "missing.json: file not found"),
])
def test_bad_input_is_one_line_and_exit_1(tmp_path, capsys, monkeypatch, argv, message):
    monkeypatch.chdir(tmp_path)
    code, _, err = run(capsys, *argv)
    assert code == 1
    assert err.startswith("fame: error: ") and message in err and err.count("\n") == 1


def test_import_failure_names_the_file_and_writes_nothing(tmp_path, capsys):
    src = tmp_path / "model"
    src.mkdir()
    (src / "manifest.json").write_text(json.dumps({"parts": [{"file": "../x.obj"}]}))
    code, _, err = run(capsys, "import", str(src), "-o", str(tmp_path / "out"))
    assert code == 1 and "manifest.json" in err and "x.obj" in err
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())
