"""Tests of the importer (segment stage) on small synthetic inputs and the IKEA data."""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import pytest
import trimesh

from fame.geometry.cleaning import clean_mesh
from fame.errors import FameError
from fame.importer import (UP_ROTATIONS, import_shape, import_tree, load_category_map,
                           load_part_words, part_name, shape_id_for)
from fame.geometry.shape import load_shape
from fame.vocab import CATEGORIES, PART_NAMES


def realdata_ikea() -> Path:
    """The IKEA real data folder (env ``FAME_REALDATA`` points at ``realdata``)."""
    root = os.environ.get("FAME_REALDATA")
    base = Path(root) if root else Path(__file__).resolve().parents[2] / "shared" / "realdata"
    return base / "ikea"


def box(extents, centre=(0.0, 0.0, 0.0)) -> trimesh.Trimesh:
    """An axis-aligned box mesh, 8 vertices and 12 triangles."""
    mesh = trimesh.creation.box(extents=extents)
    mesh.apply_translation(centre)
    return mesh


def chair_meshes() -> dict:
    """A seat and two legs, z up, in source units of a few tenths."""
    return {
        "part_00.obj": box((0.4, 0.4, 0.05), (0, 0, 0.45)),
        "part_01.obj": box((0.04, 0.04, 0.43), (-0.15, 0, 0.215)),
        "part_02.obj": box((0.04, 0.04, 0.43), (0.15, 0, 0.215)),
    }


def write_folder(folder: Path, meshes: dict, manifest=None) -> Path:
    """Write one mesh file per part (and ``manifest.json``) into ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    for name, mesh in meshes.items():
        mesh.export(folder / name)
    if manifest is not None:
        text = manifest if isinstance(manifest, str) else json.dumps(manifest)
        (folder / "manifest.json").write_text(text)
    return folder


def chair_manifest(**extra) -> dict:
    """An IKEA-style manifest of :func:`chair_meshes`."""
    words = [["seat"], ["leg1"], ["leg2"]]
    parts = [{"index": i, "file": f"part_{i:02d}.obj", "semantic_guess": w, "body": f"{i}_part{i}",
              "n_faces": 12} for i, w in enumerate(words)]
    return {"name": "chair_test", "category": "chair", "up_axis": "z", "parts": parts,
            "connections": [{"bodies": ["0_part0", "1_part1"], "gap": 0.0}], **extra}


def write_obj(path: Path, vertices, faces, groups=None) -> Path:
    """Write an OBJ; ``groups`` is a list of ``(directive, name, face slice)``."""
    lines = ["v %.17g %.17g %.17g" % tuple(p) for p in np.asarray(vertices, dtype=float)]
    faces = np.asarray(faces)
    for directive, name, sl in groups or [(None, None, slice(None))]:
        if directive:
            lines.append(f"{directive} {name}")
        lines += ["f %d %d %d" % tuple(f + 1) for f in faces[sl]]
    path.write_text("\n".join(lines) + "\n")
    return path


def nothing_written(out: Path) -> bool:
    """Whether ``out`` is absent or empty."""
    return not out.exists() or not any(out.iterdir())


def all_vertices(shape) -> np.ndarray:
    """The vertices used by the faces of a shape."""
    return shape.vertices[np.unique(shape.faces)]


# --------------------------------------------------------------------------- folders


def test_folder_with_manifest(tmp_path):
    src = write_folder(tmp_path / "chair_test", chair_meshes(), chair_manifest())
    out = tmp_path / "out"
    path = import_shape(src, out)
    assert path == out / "chair_test.json"
    assert (out / "chair_test.ply").exists()
    shape = load_shape(path)
    assert shape.categories == ["chair"]
    assert [p.name for p in shape.parts] == ["seat", "leg", "leg"]
    assert [p.label for p in shape.parts] == [None, None, None]
    assert shape.parts[0].symmetry is None
    assert shape.parts[1].symmetry == shape.parts[2].symmetry == "sym0"
    assert shape.parts[1].meta == {"source_file": "part_01.obj", "source_words": ["leg1"],
                                   "source_group": "1_part1"}
    assert shape.meta["source"]["path"] == "chair_test"
    assert shape.meta["source"]["category_word"] == "chair"
    assert shape.meta["source"]["segmentation"] == "manifest"
    assert [len(shape.faces[shape.face_part == pid]) for pid in shape.part_ids] == [12, 12, 12]


def test_manifest_lists_exactly_its_files_in_order(tmp_path):
    meshes = chair_meshes()
    meshes["extra.obj"] = box((1, 1, 1), (3, 3, 3))
    manifest = chair_manifest()
    manifest["parts"] = [manifest["parts"][2], manifest["parts"][0]]
    src = write_folder(tmp_path / "m", meshes, manifest)
    shape = load_shape(import_shape(src, tmp_path / "out"))
    assert [p.meta["source_file"] for p in shape.parts] == ["part_02.obj", "part_00.obj"]
    assert [p.name for p in shape.parts] == ["leg", "seat"]


def test_folder_without_manifest(tmp_path):
    meshes = {"b_leg.stl": box((0.1, 0.1, 1), (0, 0, 0.5)),
              "a_table_top.obj": box((1, 1, 0.1), (0, 0, 1.05)),
              "c.ply": box((0.1, 0.1, 0.1), (0.3, 0.3, 0.5))}
    src = write_folder(tmp_path / "model", meshes)
    (src / "notes.txt").write_text("not a mesh")
    shape = load_shape(import_shape(src, tmp_path / "out"))
    assert [p.meta["source_file"] for p in shape.parts] == ["a_table_top.obj", "b_leg.stl", "c.ply"]
    assert [p.name for p in shape.parts] == ["top", "leg", "part"]
    assert shape.categories == []
    assert shape.meta["source"]["category_word"] is None
    assert shape.meta["source"]["format"] == "folder/obj+ply+stl"
    # the STL is triangle soup: cleaning welds it back to 8 vertices
    assert len(shape.part_mesh(1).vertices) == 8


def test_category_argument_and_unknown_word(tmp_path):
    src = write_folder(tmp_path / "m", chair_meshes(), chair_manifest(category="spaceship"))
    shape = load_shape(import_shape(src, tmp_path / "a"))
    assert shape.categories == []
    assert shape.meta["source"]["category_word"] == "spaceship"
    shape = load_shape(import_shape(src, tmp_path / "b", category="bookcase"))
    assert shape.categories == ["shelf"]
    shape = load_shape(import_shape(src, tmp_path / "c", category="bench"))
    assert shape.categories == ["bench"]
    with pytest.raises(FameError, match="unknown category 'rocket'"):
        import_shape(src, tmp_path / "d", category="rocket")
    assert nothing_written(tmp_path / "d")


def test_shape_id(tmp_path):
    src = write_folder(tmp_path / "my chair (v2)!", chair_meshes())
    assert import_shape(src, tmp_path / "out").name == "my_chair_v2.json"
    assert import_shape(src, tmp_path / "out", shape_id="a/b c").name == "a_b_c.json"
    assert shape_id_for(tmp_path / "x.y.obj") == "x.y"


# --------------------------------------------------------------------------- conversion


@pytest.mark.parametrize("axis", sorted(UP_ROTATIONS))
def test_up_rotations_are_proper(axis):
    rot = UP_ROTATIONS[axis]
    up = np.zeros(3)
    up["xyz".index(axis[-1])] = -1.0 if axis.startswith("-") else 1.0
    assert np.allclose(rot @ up, [0, 0, 1])
    assert np.isclose(np.linalg.det(rot), 1.0)


def y_up_meshes() -> dict:
    """A tall post along +y with a flag at its top (+y end, +x side)."""
    return {"post.obj": box((0.1, 1.0, 0.1), (0, 0.5, 0)),
            "flag.obj": box((0.3, 0.1, 0.02), (0.2, 0.95, 0))}


@pytest.mark.parametrize("via", ["argument", "manifest"])
def test_y_up_conversion(tmp_path, via):
    manifest = None
    if via == "manifest":
        manifest = {"up_axis": "y", "parts": [{"file": "post.obj"}, {"file": "flag.obj"}]}
    src = write_folder(tmp_path / "post", y_up_meshes(), manifest)
    kw = {"up_axis": "y"} if via == "argument" else {}
    shape = load_shape(import_shape(src, tmp_path / "out", **kw))
    by_file = {p.meta["source_file"]: shape.part_mesh(p.id) for p in shape.parts}
    post, flag = by_file["post.obj"], by_file["flag.obj"]
    extents = post.vertices.max(0) - post.vertices.min(0)
    assert np.argmax(extents) == 2, "the post's long axis (source y) must become z"
    assert flag.vertices[:, 2].min() > 0.8 * post.vertices[:, 2].max()
    assert flag.vertices[:, 0].mean() > 0, "x must stay x"
    assert shape.meta["normalisation"]["up_axis"] == "y"


def test_bad_up_axis(tmp_path):
    src = write_folder(tmp_path / "post", y_up_meshes())
    with pytest.raises(FameError, match="up axis 'w'"):
        import_shape(src, tmp_path / "out", up_axis="w")
    assert nothing_written(tmp_path / "out")


def test_scale_normalisation(tmp_path):
    meshes = {"a.obj": box((3.0, 1.0, 2.0), (10, -4, 7)), "b.obj": box((1, 1, 1), (12, -4, 5))}
    src = write_folder(tmp_path / "far", meshes)
    shape = load_shape(import_shape(src, tmp_path / "out"))
    v = all_vertices(shape)
    lo, hi = v.min(0), v.max(0)
    assert np.isclose(np.linalg.norm(hi - lo), 1.0)
    assert np.isclose(lo[2], 0.0)
    assert np.allclose((lo[:2] + hi[:2]) / 2, 0.0)
    norm = shape.meta["normalisation"]
    source = np.concatenate([m.vertices for m in meshes.values()])
    mapped = norm["scale"] * source @ np.array(norm["rotation"]).T + norm["translation"]
    assert np.isclose(np.linalg.norm(mapped.max(0) - mapped.min(0)), 1.0)
    assert np.allclose(mapped.min(0), lo) and np.allclose(mapped.max(0), hi)


def test_clean_mesh_welds_soup_and_drops_bad_faces():
    cube = box((1, 1, 1))
    soup_v = cube.vertices[cube.faces].reshape(-1, 3)
    soup_f = np.arange(36).reshape(-1, 3)
    soup_f = np.vstack([soup_f, soup_f[:1], [[0, 0, 1]]])  # a duplicate and a degenerate face
    clean = clean_mesh(trimesh.Trimesh(soup_v, soup_f, process=False))
    assert len(clean.vertices) == 8 and len(clean.faces) == 12
    assert clean.is_watertight


# --------------------------------------------------------------------------- single files


def two_boxes():
    """A seat box and a leg box in one mesh: (vertices, faces, per-face label)."""
    seat, leg = box((1, 1, 0.1), (0, 0, 1)), box((0.1, 0.1, 0.9), (0, 0, 0.45))
    mesh = trimesh.util.concatenate([seat, leg])
    return np.asarray(mesh.vertices), np.asarray(mesh.faces), np.repeat([0, 1], 12)


@pytest.mark.parametrize("directive", ["o", "g"])
def test_obj_with_groups(tmp_path, directive):
    v, f, _ = two_boxes()
    third = box((0.1, 0.1, 0.9), (0.4, 0, 0.45))
    v = np.vstack([v, third.vertices])
    f = np.vstack([f, third.faces + 16])
    src = write_obj(tmp_path / "stool.obj", v, f, [(directive, "seat", slice(0, 12)),
                                                  (directive, "leg_a", slice(12, 24)),
                                                  (directive, "leg_b", slice(24, 36))])
    shape = load_shape(import_shape(src, tmp_path / "out", category="stool"))
    assert shape.id == "stool"
    groups = [p.meta["source_group"] for p in shape.parts]
    assert sorted(groups) == ["leg_a", "leg_b", "seat"]
    names = dict(zip(groups, (p.name for p in shape.parts)))
    assert names == {"seat": "seat", "leg_a": "leg", "leg_b": "leg"}
    assert shape.meta["source"]["segmentation"] == "groups"
    assert all(len(shape.part_mesh(pid).faces) == 12 for pid in shape.part_ids)


def write_ply_with_property(path: Path, vertices, polygons, values, prop: str) -> Path:
    """Write a PLY whose faces (any size) carry an integer property ``prop``."""
    from plyfile import PlyData, PlyElement

    vert = np.array([tuple(p) for p in vertices], dtype=[("x", "f4"), ("y", "f4"), ("z", "f4")])
    face = np.empty(len(polygons), dtype=[("vertex_indices", "O"), (prop, "i4")])
    face["vertex_indices"] = [np.asarray(p, dtype=np.int32) for p in polygons]
    face[prop] = values
    PlyData([PlyElement.describe(vert, "vertex"),
             PlyElement.describe(face, "face", len_types={"vertex_indices": "u1"},
                                 val_types={"vertex_indices": "i4"})], text=True).write(str(path))
    return path


def test_ply_with_face_property(tmp_path):
    v, f, labels = two_boxes()
    labels = labels + 5  # any integer values
    polygons = [list(t) for t in f]
    # one extra quad (two triangles) on the leg's bottom, labelled as the leg
    v = np.vstack([v, [[-0.05, -0.05, -0.01], [0.05, -0.05, -0.01], [0.05, 0.05, -0.01],
                       [-0.05, 0.05, -0.01]]])
    polygons.append([16, 17, 18, 19])
    values = np.append(labels, 6)
    src = write_ply_with_property(tmp_path / "seg.ply", v, polygons, values, "segment")
    shape = load_shape(import_shape(src, tmp_path / "out"))
    assert [p.meta["source_group"] for p in shape.parts] == ["segment 5", "segment 6"]
    assert [len(shape.part_mesh(pid).faces) for pid in shape.part_ids] == [12, 14]
    assert shape.meta["source"]["segmentation"] == "face property segment"


def test_label_file(tmp_path):
    v, f, labels = two_boxes()
    src = tmp_path / "pair.off"
    trimesh.Trimesh(v, f, process=False).export(src)
    lab = tmp_path / "pair.labels"
    lab.write_text(" ".join(str(x) for x in labels[::-1]) + "\n")  # leg first, then seat
    shape = load_shape(import_shape(src, tmp_path / "out", labels_file=lab, up_axis="z"))
    assert len(shape.parts) == 2
    zmin = [shape.part_mesh(pid).vertices[:, 2].min() for pid in shape.part_ids]
    # the reversed labels give the leg label 0 (part 0, on the floor) and the seat label 1
    assert np.isclose(zmin[0], 0.0) and zmin[1] > 0.5
    assert shape.meta["source"]["labels_file"] == "pair.labels"


def test_components_fallback_merges_crumb(tmp_path):
    seat = box((1, 1, 0.1), (0, 0, 1))
    leg = box((0.1, 0.1, 0.8), (0.3, 0, 0.4))
    crumb = box((0.004, 0.004, 0.004), (0, 0, 1.06))  # a speck resting on the seat
    src = tmp_path / "blob.stl"
    trimesh.util.concatenate([seat, leg, crumb]).export(src)  # STL: triangle soup
    shape = load_shape(import_shape(src, tmp_path / "out"))
    assert shape.meta["source"]["segmentation"] == "connected components"
    assert len(shape.parts) == 2
    counts = sorted(len(shape.part_mesh(pid).faces) for pid in shape.part_ids)
    assert counts == [12, 24]
    big = max(shape.part_ids, key=lambda pid: len(shape.part_mesh(pid).faces))
    top = shape.part_mesh(big).vertices[:, 2].max()
    assert np.isclose(top, all_vertices(shape)[:, 2].max()), "the crumb joined the seat"


# --------------------------------------------------------------------------- errors


def expect_error(src, out, match, names, **kw) -> FameError:
    """Import ``src``, expect a FameError matching ``match`` that names ``names``."""
    with pytest.raises(FameError, match=match) as info:
        import_shape(src, out, **kw)
    assert names in str(info.value)
    assert nothing_written(out)
    return info.value


def test_malformed_manifest_json(tmp_path):
    src = write_folder(tmp_path / "m", chair_meshes(), '{"parts": [')
    expect_error(src, tmp_path / "out", "malformed JSON", "manifest.json")


def test_manifest_violating_schema(tmp_path):
    manifest = chair_manifest()
    manifest["parts"][1]["file"] = 3
    src = write_folder(tmp_path / "m", chair_meshes(), manifest)
    err = expect_error(src, tmp_path / "out", "manifest schema", "manifest.json")
    assert err.field == "parts/1/file"


def test_manifest_part_marked_missing(tmp_path):
    manifest = chair_manifest()
    entry = manifest["parts"][0]
    del entry["file"]
    entry.update(missing=True, mesh_file="chair/base.stl")
    src = write_folder(tmp_path / "m", chair_meshes(), manifest)
    err = expect_error(src, tmp_path / "out", "marks it missing", "base.stl")
    assert err.field == "parts/0/file"


def test_missing_part_mesh(tmp_path):
    meshes = chair_meshes()
    del meshes["part_01.obj"]
    src = write_folder(tmp_path / "m", meshes, chair_manifest())
    expect_error(src, tmp_path / "out", "part mesh not found", "part_01.obj")


def test_unreadable_part_mesh(tmp_path):
    src = write_folder(tmp_path / "m", chair_meshes())
    (src / "part_03.ply").write_bytes(b"this is no ply file\n")
    expect_error(src, tmp_path / "out", "cannot read mesh", "part_03.ply")


@pytest.mark.parametrize("kind", ["dotdot", "absolute", "symlink"])
def test_manifest_file_outside_folder(tmp_path, kind):
    outside = tmp_path / "elsewhere.obj"
    box((1, 1, 1)).export(outside)
    manifest = chair_manifest()
    src = write_folder(tmp_path / "m", chair_meshes(), None)
    if kind == "dotdot":
        name = "../elsewhere.obj"
    elif kind == "absolute":
        name = str(outside)
    else:
        name = "link.obj"
        (src / name).symlink_to(outside)
    manifest["parts"][2]["file"] = name
    (src / "manifest.json").write_text(json.dumps(manifest))
    err = expect_error(src, tmp_path / "out", "outside the model folder", name)
    assert err.field == "parts/2/file" and "manifest.json" in err.path


def test_empty_mesh(tmp_path):
    src = write_folder(tmp_path / "m", chair_meshes())
    (src / "part_03.obj").write_text("# no geometry\nv 0 0 0\n")
    expect_error(src, tmp_path / "out", "empty mesh", "part_03.obj")


def test_zero_area_part(tmp_path):
    src = write_folder(tmp_path / "m", chair_meshes())
    write_obj(src / "part_03.obj", [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]],
              [[0, 1, 2], [1, 2, 3]])
    expect_error(src, tmp_path / "out", "zero-area part", "part_03.obj")


def test_non_finite_coordinates(tmp_path):
    src = write_folder(tmp_path / "m", chair_meshes())
    (src / "part_03.obj").write_text("v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    expect_error(src, tmp_path / "out", "non-finite", "part_03.obj")


def test_label_file_length_mismatch(tmp_path):
    v, f, labels = two_boxes()
    src = tmp_path / "pair.off"
    trimesh.Trimesh(v, f, process=False).export(src)
    lab = tmp_path / "pair.labels"
    lab.write_text(" ".join(str(x) for x in labels[:-1]))
    err = expect_error(src, tmp_path / "out", "23 labels but the mesh has 24 faces", "pair.labels",
                       labels_file=lab)
    assert err.path.endswith("pair.labels")


# --------------------------------------------------------------------------- trees and maps


def test_import_tree_collects_errors(tmp_path):
    root = tmp_path / "models"
    write_folder(root / "good", chair_meshes(), chair_manifest())
    broken = chair_manifest()
    broken["parts"][0]["file"] = "nope.obj"
    write_folder(root / "broken", chair_meshes(), broken)
    (root / "README.md").write_text("not a model")
    out = tmp_path / "out"
    written, errors = import_tree(root, out)
    assert [p.name for p in written] == ["good.json"]
    assert len(errors) == 1 and "nope.obj" in str(errors[0])
    assert sorted(p.name for p in out.iterdir()) == ["good.json", "good.ply"]
    # a single model is imported as such
    written, errors = import_tree(root / "good", tmp_path / "one")
    assert [p.name for p in written] == ["good.json"] and errors == []


def test_part_words():
    assert part_name(["table_top"], "table") == "top"
    assert part_name(["leg3"], "table") == "leg"
    assert part_name(["backlegs"], "chair") == "leg"
    assert part_name(["back"], "chair") == "back"
    assert part_name(["back"], "shelf") == "back_panel"
    assert part_name(["shelf"], "shelf") == "shelf_board"
    assert part_name(["leftwall"], "cabinet") == "side_panel"
    assert part_name(["Door"], None) == "door"
    assert part_name(["pole"], None) == "pole"
    assert part_name(["0_part0"], "shelf") == "part"
    assert part_name([], "chair") == "part"
    assert part_name(["0_part0", "drawer"], "desk") == "drawer"
    names = {n for _, candidates in load_part_words() for n in candidates}
    assert names <= set(PART_NAMES)


def test_category_map():
    cmap = load_category_map()
    assert set(cmap.values()) <= set(CATEGORIES)
    expected = {"bookcase": "shelf", "tvunit": "tv_bench", "swivel": "chair", "toy": "table",
                "box": "cabinet", "chair": "chair", "table": "table", "desk": "desk",
                "shelf": "shelf", "cabinet": "cabinet", "bench": "bench", "bed": "bed"}
    assert {k: cmap[k] for k in expected} == expected


# --------------------------------------------------------------------------- real data


@pytest.mark.skipif(not realdata_ikea().is_dir(), reason="IKEA real data absent")
def test_ikea_real_data(tmp_path):
    root = realdata_ikea()
    written, errors = import_tree(root, tmp_path)
    models = sorted(p for p in root.iterdir() if (p / "manifest.json").exists())
    assert len(written) + len(errors) == len(models)
    assert len(errors) == 1, [str(e) for e in errors]
    assert "swivel_chair_0700" in str(errors[0]) and "base.stl" in str(errors[0])
    assert not (tmp_path / "swivel_chair_0700.json").exists()
    for path in written:
        manifest = json.loads((root / path.stem / "manifest.json").read_text())
        shape = load_shape(path)
        assert len(shape.parts) == len(manifest["parts"])
        v = all_vertices(shape)
        assert np.isclose(np.linalg.norm(v.max(0) - v.min(0)), 1.0)
        assert np.isclose(v[:, 2].min(), 0.0, atol=1e-12)


# --------------------------------------------------------------------------- truth.json


def write_truth(root: Path, entries: dict) -> None:
    (root / "truth.json").write_text(json.dumps(entries))


def test_a_data_sets_truth_file_gives_the_parts_their_words_and_labels(tmp_path):
    model = write_folder(tmp_path / "set" / "chair_a", chair_meshes(), chair_manifest())
    write_truth(tmp_path / "set", {
        "chair_a/part_00.obj": {"word": "seat", "label": "sitting"},
        "chair_a/part_01.obj": {"word": "leg", "label": "support"},
        "chair_a/part_02.obj": {"word": "leg", "label": "support"},
        "other/part_00.obj": {"word": "back", "label": "leaning"}})
    shape = load_shape(import_shape(model, tmp_path / "out"))
    assert [(p.name, p.label) for p in shape.parts] == [
        ("seat", "sitting"), ("leg", "support"), ("leg", "support")]
    assert shape.meta["source"]["labels"] == "truth.json"
    # a model the truth file does not name keeps predicted (None) labels
    other = write_folder(tmp_path / "set" / "chair_b", chair_meshes(), chair_manifest())
    shape = load_shape(import_shape(other, tmp_path / "out"))
    assert all(p.label is None for p in shape.parts) and "labels" not in shape.meta["source"]


def test_a_truth_file_that_leaves_parts_out_is_one_error_and_writes_nothing(tmp_path):
    model = write_folder(tmp_path / "set" / "chair_a", chair_meshes(), chair_manifest())
    write_truth(tmp_path / "set", {"chair_a/part_00.obj": {"word": "seat", "label": "sitting"}})
    with pytest.raises(FameError) as err:
        import_shape(model, tmp_path / "out")
    assert "truth.json" in str(err.value) and "part_01.obj" in str(err.value)
    assert not (tmp_path / "out").exists()
    write_truth(tmp_path / "set", {"chair_a/part_00.obj": ["seat"]})
    with pytest.raises(FameError, match="word"):
        import_shape(model, tmp_path / "out")


@pytest.mark.skipif(not (realdata_ikea().parent / "coseg_chairs").is_dir(),
                    reason="COSEG real data absent")
def test_the_coseg_chairs_import_with_their_truth_labels(tmp_path):
    root = realdata_ikea().parent / "coseg_chairs"
    truth = json.loads((root / "truth.json").read_text())
    models = sorted(p for p in root.iterdir() if (p / "manifest.json").exists())[:12]
    for model in models:
        shape = load_shape(import_shape(model, tmp_path))
        assert shape.categories == ["chair"]
        for p in shape.parts:
            entry = truth[f"{model.name}/{p.meta['source_file']}"]
            assert (p.name, p.label) == (entry["word"], entry["label"])
