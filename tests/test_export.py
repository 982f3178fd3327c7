"""``fame export`` on a library shape and on a hybrid of two: GLB and OBJ read back by
``fame import`` with the same parts, names and labels in the same order; the GLB's nodes,
names and extras; the Khronos validator's report (skipped without node and the validator);
PLY and STL; bad inputs; and the studio's four downloads."""

from __future__ import annotations

import io
import json
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
import trimesh

from fame.cli import main
from fame.geometry.compose import join
from fame.geometry.export import linear, node_names
from fame.geometry.shape import load_shape, save_shape
from fame.library import generate
from fame.views.render_colours import label_colour

ROOT = Path(__file__).resolve().parents[1]
VALIDATOR = ROOT / ".ci" / "node" / "node_modules" / "gltf-validator"


@pytest.fixture(scope="module")
def shapes(tmp_path_factory):
    """A library chair and a hybrid (the chair's seat, legs and stretchers beside a table's
    top and side panels), saved as ``ID.json`` + ``ID.ply``: name -> path."""
    folder = tmp_path_factory.mktemp("shapes")
    chair, table = generate("chair", 0, 0), generate("table", 0, 1)
    hybrid = join(chair, chair.part_ids[:7], table, table.part_ids[:3], "hybrid_0000")
    out = {}
    for name, shape in (("library", chair), ("hybrid", hybrid)):
        out[name] = folder / f"{shape.id}.json"
        save_shape(shape, out[name])
    return out


def run_cli(capsys, *argv) -> tuple:
    """``fame ARGV``: its exit status and its stderr."""
    try:
        main([str(a) for a in argv])
        code = 0
    except SystemExit as exc:
        code = exc.code
    return code, capsys.readouterr().err


def test_hybrid_has_unlabeled_parts_and_origins(shapes):
    """The hybrid is a fair test: names not in text order, an unlabeled part, two parents."""
    hybrid = load_shape(shapes["hybrid"])
    names = [p.name for p in hybrid.parts]
    assert names != sorted(names) and None in {p.label for p in hybrid.parts}
    assert {p.meta["source"]["shape"] for p in hybrid.parts} == {"chair_0000", "table_0001"}


@pytest.mark.parametrize("fmt", ["glb", "obj"])
@pytest.mark.parametrize("which", ["library", "hybrid"])
def test_round_trip_through_fame_import(shapes, tmp_path, capsys, fmt, which):
    shape = load_shape(shapes[which])
    target = tmp_path / f"{shape.id}.{fmt}"
    code, err = run_cli(capsys, "export", shapes[which], "-o", target)
    assert code == 0, err
    code, err = run_cli(capsys, "import", target, "-o", tmp_path / "back", "--up", "y")
    assert code == 0, err
    back = load_shape(tmp_path / "back" / f"{shape.id}.json")
    assert [(p.name, p.label) for p in back.parts] == [(p.name, p.label) for p in shape.parts]
    assert [p.meta["source_group"] for p in back.parts] == node_names(shape)
    assert [len(back.part_mesh(i).faces) for i in back.part_ids] == \
        [len(shape.part_mesh(i).faces) for i in shape.part_ids]
    assert back.meta["source"]["labels"] == "groups"
    # metres and +Y up read back as the same proportions, +Z up
    ratio = np.ptp(back.vertices, axis=0) / np.ptp(shape.vertices, axis=0)
    assert np.allclose(ratio, ratio[0], rtol=1e-4)


@pytest.mark.parametrize("which", ["library", "hybrid"])
def test_glb_holds_a_named_node_per_part_with_its_extras(shapes, tmp_path, which):
    from pygltflib import GLTF2

    shape = load_shape(shapes[which])
    target = tmp_path / "shape.glb"
    main(["export", str(shapes[which]), "-o", str(target)])
    gltf = GLTF2().load(str(target))
    names = node_names(shape)
    assert len(set(names)) == len(names) == len(shape.parts)
    assert [n.name for n in gltf.nodes] == names
    for node, part in zip(gltf.nodes, shape.parts):
        origin = part.meta.get("source", {"shape": shape.id, "part": part.id})
        expected = {"name": part.name, "label": part.label, "part": part.id,
                    "symmetry": part.symmetry, "shape": shape.id,
                    "source_shape": origin["shape"], "source_part": origin["part"]}
        assert node.extras == {k: v for k, v in expected.items() if v is not None}
        material = gltf.materials[gltf.meshes[node.mesh].primitives[0].material]
        assert material.name == (part.label or "unlabeled")
        assert np.allclose(material.pbrMetallicRoughness.baseColorFactor,  # in 8 bits
                           [*linear(label_colour(part.label)), 1.0], atol=1 / 255)
    assert len(gltf.materials) == len({p.label for p in shape.parts})
    scene = gltf.scenes[gltf.scene]
    assert scene.extras["shape"] == shape.id and scene.extras["units"] == "metres"
    if which == "hybrid":
        assert scene.extras["parents"] == ["chair_0000", "table_0001"]
    # in metres (library shapes are made in metres), +Y up, standing on y = 0
    loaded = trimesh.load(target, file_type="glb")
    low, high = loaded.bounds
    size = np.ptp(shape.vertices, axis=0)
    assert np.allclose(high - low, [size[0], size[2], size[1]], atol=1e-6)
    assert abs(low[1]) < 1e-9 and np.allclose((low + high)[[0, 2]], 0, atol=1e-9)


@pytest.mark.skipif(shutil.which("node") is None or not VALIDATOR.is_dir(),
                    reason="node or the glTF validator (.ci/run installs it into .ci/node/) "
                           "is not installed")
@pytest.mark.parametrize("which", ["library", "hybrid"])
def test_khronos_validator_reports_no_error(shapes, tmp_path, which):
    target = tmp_path / "shape.glb"
    main(["export", str(shapes[which]), "-o", str(target)])
    run = subprocess.run(["node", str(ROOT / "tests" / "gltf_validate.mjs"), str(target)],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    report = json.loads(run.stdout)
    assert report["mimeType"] == "model/gltf-binary"
    issues = report["issues"]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"]


def test_ply_and_stl_are_one_mesh_in_metres_z_up(shapes, tmp_path):
    from plyfile import PlyData

    shape = load_shape(shapes["hybrid"])
    main(["export", str(shapes["hybrid"]), "-o", str(tmp_path / "h.ply")])
    main(["export", str(shapes["hybrid"]), "-o", str(tmp_path / "h.stl")])
    ply = PlyData.read(str(tmp_path / "h.ply"))
    assert np.array_equal(ply["face"].data["part"], shape.face_part)
    z = ply["vertex"].data["z"]
    assert np.isclose(z.min(), 0) and np.isclose(np.ptp(z), np.ptp(shape.vertices[:, 2]))
    stl = trimesh.load(tmp_path / "h.stl", process=False)
    assert len(stl.faces) == len(shape.faces)
    assert np.allclose(np.ptp(stl.vertices, axis=0), np.ptp(shape.vertices, axis=0), atol=1e-6)


def test_obj_groups_use_a_material_per_label(shapes, tmp_path):
    shape = load_shape(shapes["hybrid"])
    main(["export", str(shapes["hybrid"]), "-o", str(tmp_path / "h.obj")])
    lines = (tmp_path / "h.obj").read_text().splitlines()
    assert "mtllib h.mtl" in lines
    groups = [line[2:] for line in lines if line.startswith("g ")]
    used = [line[7:] for line in lines if line.startswith("usemtl ")]
    assert groups == node_names(shape)
    assert used == [p.label or "unlabeled" for p in shape.parts]
    mtl = (tmp_path / "h.mtl").read_text()
    assert sorted(line[7:] for line in mtl.splitlines() if line.startswith("newmtl ")) == \
        sorted(set(used))


def not_a_shape(folder: Path) -> Path:
    """A JSON file of another kind (a labels artefact), not a shape."""
    path = folder / "notes.json"
    path.write_text(json.dumps({"format": "fame-labels/1", "id": "x"}))
    return path


@pytest.mark.parametrize("case, target, says", [
    ("unknown suffix", "out/shape.fbx", "unknown export format '.fbx'"),
    ("missing folder", "nowhere/shape.glb", "output folder does not exist"),
    ("not a shape", "out/shape.glb", "is not a shape"),
    ("a mesh, not a shape", "out/shape.obj", "is not a shape"),
    ("its own mesh", "own", "is one of the shape's own files"),
])
def test_bad_input_is_one_clear_error_and_writes_nothing(shapes, tmp_path, capsys, case,
                                                         target, says):
    (tmp_path / "out").mkdir()
    source = shapes["library"]
    if case == "not a shape":
        source = not_a_shape(tmp_path)
    elif case == "a mesh, not a shape":
        source = source.with_suffix(".ply")
    before = {p: p.stat().st_mtime_ns for p in source.parent.iterdir()}
    out = source.with_suffix(".ply") if target == "own" else tmp_path / target
    code, err = run_cli(capsys, "export", source, "-o", out)
    assert code == 1
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("fame: error: ") and says in lines[0], err
    named = {"missing folder": out.parent, "not a shape": source,
             "a mesh, not a shape": source}.get(case, out)
    assert str(named) in lines[0]
    assert not any((tmp_path / "out").iterdir())
    assert {p: p.stat().st_mtime_ns for p in source.parent.iterdir()} == before


def test_studio_offers_the_four_downloads(shapes, tmp_path):
    from fame.studio.server import create_app

    gen0 = tmp_path / "results" / "gen0"
    (gen0 / "offspring").mkdir(parents=True)
    for path in shapes.values():
        for suffix in (".json", ".ply"):
            shutil.copy(path.with_suffix(suffix), gen0 / "offspring")
    ids = [p.stem for p in shapes.values()]
    (gen0 / "selected.json").write_text(json.dumps({"format": "fame-selected/1", "ids": ids}))
    client = create_app("results", "selections", tmp_path).test_client()
    sid = shapes["hybrid"].stem
    shape = load_shape(shapes["hybrid"])
    got = {}
    for fmt in ("glb", "obj", "ply", "stl"):
        response = client.get(f"/api/export/{sid}.{fmt}")
        assert response.status_code == 200, response.data[:300]
        assert response.headers["Content-Disposition"].startswith("attachment; filename=")
        got[fmt] = response
    assert got["glb"].mimetype == "model/gltf-binary"
    assert got["glb"].data == client.get(f"/api/model/{sid}.glb").data  # the view's GLB
    scene = trimesh.load(io.BytesIO(got["glb"].data), file_type="glb")
    assert sorted(scene.graph.nodes_geometry) == sorted(node_names(shape))
    assert got["obj"].headers["Content-Disposition"].endswith(f"{sid}.obj.zip")
    with zipfile.ZipFile(io.BytesIO(got["obj"].data)) as archive:
        assert sorted(archive.namelist()) == [f"{sid}.mtl", f"{sid}.obj"]
        assert f"mtllib {sid}.mtl" in archive.read(f"{sid}.obj").decode()
    assert got["ply"].data.startswith(b"ply\n")
    stl = trimesh.load(io.BytesIO(got["stl"].data), file_type="stl")
    assert len(stl.faces) == len(shape.faces)
    assert client.get(f"/api/export/{sid}.fbx").status_code == 404
    assert client.get("/api/export/nobody.glb").status_code == 404
    page = client.get(f"/shape/{sid}").get_data(as_text=True)
    assert all(f'data-format="{fmt}"' in page for fmt in ("glb", "obj", "ply", "stl"))
