"""Tests of the upright detector (fame.importer.upright) and its use by the importer."""

from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh

from fame.cli import main
from fame.datasets import ikea_models
from fame.errors import FameError
from fame.importer import KEEP_BELOW, UP_ROTATIONS, import_shape
from fame.importer.upright import (CANDIDATES, FEATURES, WEIGHTS_FILE, area_below, detect_up,
                                   feature_matrix, load_weights, turned)
from fame.importer.upright_fit import (FIT_SEED, fit_weights, shape_meshes, turn_permutation,
                                       turned_cases)
from fame.library import generate
from fame.geometry.shape import load_shape


def library_meshes(kind: str, index: int = 0, seed: int = 1) -> list:
    """Part meshes of a held-out library shape (+Z up)."""
    return shape_meshes(generate(kind, seed, index))


def write_parts(folder, meshes, manifest=None):
    """One OBJ per part (``part_00.obj``, ...) and an optional manifest."""
    folder.mkdir(parents=True, exist_ok=True)
    for i, mesh in enumerate(meshes):
        mesh.export(folder / f"part_{i:02d}.obj")
    if manifest is not None:
        parts = [{"file": f"part_{i:02d}.obj"} for i in range(len(meshes))]
        (folder / "manifest.json").write_text(json.dumps({**manifest, "parts": parts}))
    return folder


# --------------------------------------------------------------------------- detector


@pytest.mark.parametrize("kind, up", [("chair", "y"), ("table", "-x"), ("bench", "-z"),
                                      ("cart", "x")])
def test_turned_library_shapes_are_found(kind, up):
    found = detect_up(turned(library_meshes(kind), up))
    assert found["up_axis"] == up
    assert found["confidence"] >= KEEP_BELOW
    assert set(found["scores"]) == set(CANDIDATES)
    assert np.isclose(sum(found["scores"].values()), 1.0)
    assert found["confidence"] == max(found["scores"].values())


def test_chair_lying_on_its_back():
    shape = generate("chair", 1, 0)
    meshes = shape_meshes(shape)
    is_back = [p.name.startswith("back") for p in shape.parts]
    assert any(is_back), "the library chair has a back"
    back_y = np.concatenate([m.vertices for m, b in zip(meshes, is_back) if b])[:, 1].mean()
    centre_y = np.concatenate([m.vertices for m in meshes])[:, 1].mean()
    front = np.array([0.0, -1.0 if back_y > centre_y else 1.0, 0.0])
    # the turn that points the chair's front to the sky (source +Z) lays it on its back
    up = next(c for c in CANDIDATES if np.allclose(UP_ROTATIONS[c][:, 2], front))
    lying = turned(meshes, up)

    def lowest(parts):
        return min(np.asarray(m.vertices)[:, 2].min() for m in parts)

    assert np.isclose(lowest([m for m, b in zip(lying, is_back) if b]), lowest(lying),
                      atol=0.02), "the back lies on the ground"
    found = detect_up(lying)
    assert found["up_axis"] == up and found["confidence"] >= KEEP_BELOW


@pytest.mark.parametrize("mesh", [trimesh.creation.box((1, 1, 1)),
                                  trimesh.creation.icosphere(subdivisions=3),
                                  trimesh.creation.box((1, 0.02, 0.8))],
                         ids=["cube", "sphere", "plate"])
def test_symmetric_shapes_have_low_confidence(mesh):
    assert detect_up([mesh])["confidence"] < KEEP_BELOW


def test_turning_permutes_the_feature_rows():
    meshes = library_meshes("stroller", 2)
    upright = feature_matrix(meshes)
    for k, up in enumerate(CANDIDATES):
        rows = feature_matrix(turned(meshes, up))
        perm = turn_permutation(up)
        assert perm[k] == 0, "the turned shape's true up is the upright shape's z"
        assert np.allclose(rows, upright[perm], atol=1e-9)
    cases, truth = turned_cases(upright[None])
    assert cases.shape == (6, 6, len(FEATURES)) and list(truth) == list(range(6))


def test_bookcase_boards_are_levels_only_when_upright():
    shape = next(s for s in (generate("shelf", 1, i) for i in range(10))
                 if s.meta["variant"].get("boards", 0) >= 3)
    rows = dict(zip(CANDIDATES, feature_matrix(shape_meshes(shape))))
    levels, inner = FEATURES.index("flat_levels"), FEATURES.index("inner_flat")
    assert rows["z"][levels] >= 3 / 8 and rows["z"][inner] > 0.1
    for side in ("x", "-x", "y", "-y"):
        assert rows[side][levels] < rows["z"][levels]


def test_area_below_is_exact():
    sphere = trimesh.creation.icosphere(subdivisions=4)
    heights, areas = sphere.vertices[sphere.faces][:, :, 2], sphere.area_faces
    for level in (-0.5, 0.0, 0.3):  # a sphere's zone area grows linearly with height
        assert np.isclose(area_below(heights, areas, level) / areas.sum(), (level + 1) / 2,
                          atol=2e-3)
    cube = trimesh.creation.box((1, 1, 1))
    heights, areas = cube.vertices[cube.faces][:, :, 2], cube.area_faces
    assert np.isclose(area_below(heights, areas, -0.5), 1.0)  # the bottom face counts
    assert area_below(heights, areas, -0.5, strict=True) == 0.0


def test_flat_quad_is_an_error(tmp_path):
    quad = trimesh.Trimesh([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2], [0, 2, 3]])
    with pytest.raises(FameError, match="plane"):
        detect_up([quad], path="quad.obj")
    src = tmp_path / "quad.obj"
    quad.export(src)
    with pytest.raises(FameError, match="degenerate convex hull") as info:
        import_shape(src, tmp_path / "out")
    assert "quad.obj" in str(info.value)
    assert not (tmp_path / "out").exists()
    line = trimesh.Trimesh([[0, 0, 0], [1, 1, 1], [2, 2, 2]], [[0, 1, 2]], process=False)
    with pytest.raises(FameError, match="line"):
        detect_up([line])


def test_weights_file():
    weights = load_weights()
    assert WEIGHTS_FILE.name == "upright_weights.json"
    assert tuple(weights["features"]) == FEATURES
    assert weights["seed"] == FIT_SEED == 0
    assert weights["cases"] == 6 * weights["shapes"]
    assert 0.9 <= weights["training_accuracy"] <= 1.0
    k = len(FEATURES)
    assert len(weights["weights"]) == k + k * (k + 1) // 2


def test_small_fit_is_deterministic():
    one = fit_weights(count=1, kinds=["chair", "table", "shelf"], l2=0.1)
    two = fit_weights(count=1, kinds=["chair", "table", "shelf"], l2=0.1)
    assert one["weights"] == two["weights"]
    assert one["shapes"] == 3 and one["cases"] == 18 and one["training_accuracy"] == 1.0


# --------------------------------------------------------------------------- importer


def test_import_detects_the_up_axis(tmp_path):
    meshes = library_meshes("chair")
    src = write_parts(tmp_path / "lying_chair", turned(meshes, "y"))
    shape = load_shape(import_shape(src, tmp_path / "out"))
    norm = shape.meta["normalisation"]
    assert norm["up_axis"] == "y" and norm["up_source"] == "detected"
    assert norm["up_confidence"] >= KEEP_BELOW
    assert set(norm["up_scores"]) == set(CANDIDATES)
    assert norm["up_confidence"] == max(norm["up_scores"].values())
    assert np.allclose(norm["rotation"], UP_ROTATIONS["y"])
    # standing again: as tall (relative to the diagonal) as the library chair
    upright = np.concatenate([m.vertices for m in meshes])
    height = np.ptp(upright[:, 2]) / np.linalg.norm(np.ptp(upright, axis=0))
    assert np.isclose(np.ptp(shape.vertices[:, 2]), height, rtol=1e-6)


def test_up_argument_and_manifest_win(tmp_path, capsys):
    meshes = turned(library_meshes("chair"), "y")
    src = write_parts(tmp_path / "chair", meshes)
    main(["import", str(src), "-o", str(tmp_path / "a"), "--up", "z"])
    norm = load_shape(tmp_path / "a" / "chair.json").meta["normalisation"]
    assert norm == {**norm, "up_axis": "z", "up_source": "argument"}
    assert "up_confidence" not in norm
    main(["import", str(src), "-o", str(tmp_path / "b"), "--up", "auto"])
    assert load_shape(tmp_path / "b" / "chair.json").meta["normalisation"]["up_source"] == \
        "detected"
    src = write_parts(tmp_path / "chair_m", meshes, {"up_axis": "-x"})
    norm = load_shape(import_shape(src, tmp_path / "c")).meta["normalisation"]
    assert (norm["up_axis"], norm["up_source"]) == ("-x", "manifest")
    norm = load_shape(import_shape(src, tmp_path / "d", up_axis="auto")).meta["normalisation"]
    assert (norm["up_axis"], norm["up_source"]) == ("y", "detected")
    src = write_parts(tmp_path / "chair_auto", meshes, {"up_axis": "auto"})
    norm = load_shape(import_shape(src, tmp_path / "e")).meta["normalisation"]
    assert (norm["up_axis"], norm["up_source"]) == ("y", "detected")
    assert capsys.readouterr().err.count("warning") == 0


def test_unclear_shape_keeps_its_orientation(tmp_path, capsys):
    src = write_parts(tmp_path / "cube", [trimesh.creation.box((1, 1, 1))])
    shape = load_shape(import_shape(src, tmp_path / "out"))
    norm = shape.meta["normalisation"]
    assert (norm["up_axis"], norm["up_source"]) == ("z", "kept")
    assert norm["up_confidence"] < KEEP_BELOW
    assert np.allclose(norm["rotation"], np.eye(3))
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "warning" in err[0] and "cube" in err[0] and "kept" in err[0]


# --------------------------------------------------------------------------- real data


@pytest.mark.skipif(not ikea_models(), reason="IKEA real data absent")
def test_ikea_models_are_measured(tmp_path):
    from fame.evaluate import _real_upright_cases

    data = tmp_path / "ikea"
    data.mkdir()
    for model in ikea_models()[:2]:
        (data / model.name).symlink_to(model, target_is_directory=True)
    rows, failed = _real_upright_cases(data)
    assert failed == []
    assert len(rows) == 12
    assert {r["true_up"] for r in rows} == set(CANDIDATES)
    assert all(r["found_up"] in CANDIDATES and 0 <= r["confidence"] <= 1 for r in rows)


def _box_panels(width=0.8, depth=0.4, height=0.5, t=0.02, shelf=True) -> list:
    """An open-fronted cabinet of boards (top, bottom, two sides, back and a middle shelf):
    the same upside down."""
    def board(lo, hi):
        box = trimesh.creation.box(extents=np.subtract(hi, lo))
        box.apply_translation(np.add(lo, hi) / 2)
        return box

    w, d, h = width / 2, depth / 2, height
    return [board((-w, -d, h - t), (w, d, h)), board((-w, -d, 0), (w, d, t)),
            board((-w, -d, 0), (-w + t, d, h)), board((w - t, -d, 0), (w, d, h)),
            board((-w, d - t, 0), (w, d, h))] + (
        [board((-w, -d, h / 2 - t / 2), (w, d, h / 2 + t / 2))] if shelf else [])


def test_a_shape_stands_the_same_on_its_top_only_when_it_is_symmetric():
    from fame.importer.upright_fit import standing_equivalents

    same = dict(zip(CANDIDATES, standing_equivalents(_box_panels())))
    assert same == {"z": True, "-z": True, "y": False, "-y": False, "x": False, "-x": False}
    # a cube without its shelf stands the same on a side, but not on its open front (y)
    cube = dict(zip(CANDIDATES, standing_equivalents(_box_panels(0.5, 0.5, 0.5, shelf=False))))
    assert cube["x"] and cube["-x"] and not cube["y"] and not cube["-y"]
    shelved = dict(zip(CANDIDATES, standing_equivalents(_box_panels(0.5, 0.5, 0.5))))
    assert shelved["-z"] and not shelved["x"]  # its shelf would stand on edge
    for kind in ("chair", "table", "cart"):
        assert standing_equivalents(library_meshes(kind)).tolist() == [True] + [False] * 5, kind
