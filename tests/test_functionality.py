"""Category functionality models: point properties, simulated scenes, models, scoring, CLI.

The small training set and its four models are the session fixture
``trained`` of ``conftest.py``; held-out shapes come from library seed 1.
"""

import json

import numpy as np
import pytest

from cli import run
from fame.errors import FameError
from fame.functionality.model import (RECOGNITION_INSIDE_WEIGHT, CategoryModel, load_model,
                                      save_model)
from fame.functionality.properties import NAMES, ShapeProperties, local_shape
from fame.functionality.scoring import label_parts, score_shape
from fame.functionality.train import make_example, train_category
from fame.library import generate
from fame.geometry.sampling import PointCloud, sample_points
from fame.schemas import validate
from fame.geometry.shape import save_shape

from conftest import TRAINED_KINDS as KINDS
from conftest import TRAINED_PER_KIND as PER_KIND
HELD_OUT = 4


@pytest.fixture(scope="module")
def training(trained):
    """Shapes, clouds, scenes and examples of the training set, and the trained models."""
    return trained


@pytest.fixture(scope="module")
def held_out_chairs():
    """Chairs the models never saw, with their properties (1024 points)."""
    out = []
    for i in range(HELD_OUT):
        shape = generate("chair", 1, i)
        out.append((shape, ShapeProperties.from_cloud(sample_points(shape, 1024))))
    return out


@pytest.fixture(scope="module")
def saved(tmp_path_factory, training):
    """A held-out chair saved as a shape file and the four models saved into a folder."""
    root = tmp_path_factory.mktemp("functionality")
    shape = generate("chair", 1, 0)
    save_shape(shape, root / "chair.json")
    for kind, model in training["models"].items():
        save_model(model, root / "models" / f"{kind}.npz")
    return {"shape": shape, "path": root / "chair.json", "models": root / "models"}


def chair_item(training, index=0):
    return [it for it in training["items"] if it[0].categories == ["chair"]][index]




# ---------------------------------------------------------------- properties
def test_local_shape_of_a_line_is_linear():
    rng = np.random.default_rng(0)
    t = np.sort(rng.random(200))
    points = np.outer(t, [0.3, -0.5, 0.8])
    lin, pla, sph = local_shape(points).T
    assert np.allclose(lin, 1, atol=1e-6)
    assert np.allclose(pla, 0, atol=1e-6) and np.allclose(sph, 0, atol=1e-6)


def test_local_shape_of_a_plane_is_planar():
    # A square grid: with 9 neighbours (the point and its 8 around it) an interior
    # point's neighbourhood is isotropic in the plane, so λ1 = λ2 and λ3 = 0.
    g = np.arange(15, dtype=float) * 0.01
    x, y = np.meshgrid(g, g, indexing="ij")
    points = np.column_stack([x.ravel(), y.ravel(), np.zeros(x.size)])
    interior = ((x > 0) & (x < g[-1]) & (y > 0) & (y < g[-1])).ravel()
    lin, pla, sph = local_shape(points, k=9)[interior].T
    assert np.allclose(pla, 1, atol=1e-6)
    assert np.allclose(lin, 0, atol=1e-6) and np.allclose(sph, 0, atol=1e-6)
    # Random points on a tilted plane with the default 12 neighbours: flat
    # (λ3 = 0), so linearity + planarity = 1; which of the two dominates is a
    # matter of how the few neighbours happen to fall, so only the sum is fixed.
    rng = np.random.default_rng(1)
    uv = rng.random((600, 2))
    tilted = uv[:, :1] * [1, 0, 0.5] + uv[:, 1:] * [0, 1, -0.3]
    lin, pla, sph = local_shape(tilted).T
    assert np.allclose(sph, 0, atol=1e-6) and np.allclose(lin + pla, 1, atol=1e-6)
    assert (pla > 0.05).mean() > 0.9  # hardly any neighbourhood looks like a line


def test_local_shape_of_a_blob_is_spherical():
    # A cubic grid, 7 neighbours (the point and its 6 face neighbours): isotropic.
    g = np.arange(7, dtype=float) * 0.01
    x, y, z = np.meshgrid(g, g, g, indexing="ij")
    points = np.column_stack([x.ravel(), y.ravel(), z.ravel()])
    interior = ((points > 0) & (points < g[-1])).all(axis=1)
    lin, pla, sph = local_shape(points, k=7)[interior].T
    assert np.allclose(sph, 1, atol=1e-6)
    # A random Gaussian blob with the default neighbourhood: clearly 3-D.
    blob = np.random.default_rng(2).normal(size=(800, 3))
    sph = local_shape(blob)[:, 2]
    assert np.median(sph) > 0.2


def test_local_shape_of_tiny_parts():
    assert local_shape(np.zeros((2, 3))).tolist() == [[0, 0, 1], [0, 0, 1]]
    assert local_shape(np.zeros((0, 3))).shape == (0, 3)


def test_features_lie_in_the_unit_interval(training):
    for ex in training["examples"]:
        assert ex.features.shape == (len(ex.props.points), len(NAMES))
        assert np.isfinite(ex.features).all()
        assert ex.features.min() >= 0 and ex.features.max() <= 1
        _, feats = ex.props.features([int(ex.props.part[0])])
        assert feats.min() >= 0 and feats.max() <= 1


def test_partial_features_renormalise_height_and_keep_fixed_properties(training):
    shape, cloud, _ = chair_item(training)
    props = ShapeProperties.from_cloud(cloud)
    _, whole = props.features()
    assert whole[:, 0].min() == 0 and whole[:, 0].max() == pytest.approx(1)
    seat = [p.id for p in shape.parts if p.name == "seat"]
    back = [p.id for p in shape.parts if p.label == "leaning"]
    subset = seat + back
    mask, part = props.features(subset)
    assert mask.tolist() == np.isin(cloud.part, subset).tolist()
    assert len(part) == mask.sum() < len(cloud)
    height = part[:, NAMES.index("height")]
    assert height.min() == 0 and height.max() == pytest.approx(1)
    # The subset's height is relative to its own extent, not the whole shape's.
    assert not np.allclose(height, whole[mask, 0])
    fixed = [NAMES.index(n) for n in ("normal_up", "linearity", "planarity", "sphericity")]
    assert np.array_equal(part[:, fixed], whole[mask][:, fixed])
    assert np.array_equal(part[:, fixed], props.fixed[mask])
    # The local shape of a part's points does not depend on the other parts.
    alone = ShapeProperties.from_cloud(cloud.subset(subset))
    assert np.allclose(alone.fixed, props.fixed[mask])


def test_up_height_tells_a_closed_top_from_an_open_floor():
    """Upward faces at the top (a lid) and at the bottom (a floor) give other up_height bins."""
    import trimesh

    col = NAMES.index("up_height")

    def up_height_of(mesh):
        points, faces = trimesh.sample.sample_surface_even(mesh, 3000, seed=0)
        cloud = PointCloud(points, mesh.face_normals[faces], np.zeros(len(points), int))
        _, feats = ShapeProperties.from_cloud(cloud).features()
        return feats[:, col], mesh.face_normals[faces][:, 2]

    lid = trimesh.creation.box((1, 1, 1))
    values, nz = up_height_of(lid)
    assert set(np.round(values * 8 - 0.5).astype(int)) <= set(range(8))
    assert np.all(np.isclose(values[nz > 0.9], 7.5 / 8)), "the lid faces up in the top quarter"
    floor = trimesh.creation.box((1, 1, 0.02))
    floor.apply_translation((0, 0, -0.49))
    wall = trimesh.creation.box((0.02, 1, 1))
    open_box = trimesh.util.concatenate([floor, wall])
    values, nz = up_height_of(open_box)
    up = values[nz > 0.9]
    assert np.mean(up < 2 / 8) > 0.9, "the floor faces up in the bottom quarter"


def test_a_quarter_turn_about_the_up_axis_changes_no_score(training):
    """Horizontal properties follow the footprint, so a shelf turned 90 degrees scores the same."""
    shape = generate("shelf", 1, 0)
    cloud = sample_points(shape, 1024)
    turn = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])
    turned = PointCloud(cloud.points @ turn.T, cloud.normals @ turn.T, cloud.part)
    props, props_turned = ShapeProperties.from_cloud(cloud), ShapeProperties.from_cloud(turned)
    extent = np.ptp(cloud.points[:, :2], axis=0)
    assert extent[0] > extent[1], "the shelf is wider along x, so the turn swaps the axes"
    assert np.allclose(props.features()[1], props_turned.features()[1])
    before = score_shape(training["models"], props)["categories"]
    after = score_shape(training["models"], props_turned)["categories"]
    for category, result in before.items():
        assert after[category]["raw"] == pytest.approx(result["raw"], abs=1e-4), category


def test_functional_spaces_turn_and_mirror_with_the_shape(training):
    """The space in front of a chair's back lies in front of it however the chair faces."""
    from fame.functionality.spaces import CENTRAL, footprint, space_frame

    chair = training["models"]["chair"]
    leaning = chair.patch_types.index("leaning")
    cloud = sample_points(generate("chair", 1, 0), 1024)
    props = ShapeProperties.from_cloud(cloud)
    ev = chair.evaluate(props.features()[1], props.points)
    centre = ev.W[:, leaning].astype(float) @ cloud.points
    mid = (cloud.points[:, :2].min(axis=0) + cloud.points[:, :2].max(axis=0)) / 2
    assert centre[1] - mid[1] > CENTRAL * np.ptp(cloud.points[:, 1]) / 2, "the back is at the rear"
    assert space_frame(centre, footprint(cloud.points), inward=True)[0] == (0, 1)  # depth along y
    assert space_frame(centre, footprint(cloud.points), inward=True)[1][1] == -1  # towards −y, the front
    # a board just in front of the back, across the whole seat, blocks the leaning space
    span = cloud.points[:, :2].min(axis=0), cloud.points[:, :2].max(axis=0)
    rng = np.random.default_rng(0)
    board = np.c_[rng.uniform(span[0][0], span[1][0], 2000),
                  np.full(2000, centre[1] - 0.08 * np.linalg.norm(np.ptp(cloud.points, axis=0))),
                  rng.uniform(cloud.points[:, 2].min(), cloud.points[:, 2].max(), 2000)]
    turns = {"as built": np.eye(3), "quarter turn": np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]),
             "half turn": np.diag([-1.0, -1, 1]), "mirrored": np.diag([1.0, -1, 1])}
    free, blocked = {}, {}
    for name, turn in turns.items():
        points = cloud.points @ turn.T
        occupancy = chair.space_occupancy(ev.W, points)
        free[name] = occupancy
        blocked[name] = chair.space_occupancy(ev.W, points, np.r_[points, board @ turn.T])
        assert chair.space_free(ev.W, points)[leaning], name
        assert not chair.space_free(ev.W, points, np.r_[points, board @ turn.T])[leaning], name
    for name in turns:
        assert np.allclose(free[name], free["as built"], equal_nan=True), name
        assert np.allclose(blocked[name], blocked["as built"], equal_nan=True), name


def test_a_region_space_follows_the_patch_outline():
    """Above a round seat the region is a round prism; the box spans its bounding square."""
    from fame.functionality.spaces import place_space

    rng = np.random.default_rng(0)
    angle, radius = rng.uniform(0, 2 * np.pi, 800), np.sqrt(rng.uniform(0, 1, 800)) * 0.3
    seat = np.c_[radius * np.cos(angle), radius * np.sin(angle), np.full(800, 0.45)]
    legs = np.c_[rng.uniform(-0.3, 0.3, (400, 2)), rng.uniform(0, 0.45, 400)]
    points = np.r_[seat, legs]
    W = np.r_[np.full(800, 1 / 800), np.zeros(400)]
    region = place_space("region", "sitting", None, W, points)
    diag = np.linalg.norm(np.ptp(points, axis=0))
    above = 0.45 + 0.1 * diag
    assert region.contains(np.array([[0.0, 0.0, above]]))[0], "above the seat's centre"
    corner = np.array([[0.19, 0.19, above]])  # inside the inset square, outside the inset disc
    assert not region.contains(corner)[0]
    assert not region.contains(np.array([[0.0, 0.0, 0.3]]))[0], "below the seat"
    box = place_space("box", "sitting", np.array([[-0.21, -0.21, 0.01], [0.21, 0.21, 0.25]]) / diag,
                      W, points)
    assert box.contains(corner)[0], "the box's corner"


def test_region_spaces_train_save_and_block_like_boxes(training, tmp_path):
    """``models.space: region``: trained tolerances, saved kind, free as built, a board blocks."""
    from fame.functionality.train import train_category

    chair = train_category("chair", training["examples"], space="region")
    assert chair.space_kind == "region" and len(chair.space_tolerance) == len(chair.patch_types)
    save_model(chair, tmp_path / "chair.npz")
    assert load_model(tmp_path / "chair.npz").space_kind == "region"
    sitting = chair.patch_types.index("sitting")
    cloud = sample_points(generate("chair", 1, 0), 1024)
    props = ShapeProperties.from_cloud(cloud)
    W = chair.evaluate(props.features()[1], props.points).W
    assert chair.space_free(W, props.points)[sitting]
    seat = W[:, sitting] >= 0.25 * W[:, sitting].max()
    lo, hi = props.points[seat].min(axis=0), props.points[seat].max(axis=0)
    diag = np.linalg.norm(np.ptp(props.points, axis=0))
    grid = np.stack(np.meshgrid(np.linspace(lo[0], hi[0], 40), np.linspace(lo[1], hi[1], 40)),
                    -1).reshape(-1, 2)
    board = np.c_[grid, np.full(len(grid), hi[2] + 0.12 * diag)]
    assert not chair.space_free(W, props.points, np.r_[props.points, board])[sitting]
    with pytest.raises(ValueError, match="space kind"):
        train_category("chair", training["examples"], space="sphere")


def test_a_model_file_with_an_unknown_space_kind_is_refused(training, tmp_path):
    save_model(training["models"]["chair"], tmp_path / "good.npz")
    with np.load(tmp_path / "good.npz") as z:
        arrays = {k: z[k] for k in z.files}
    arrays["space_kind"] = np.array("sphere")
    with open(tmp_path / "odd.npz", "wb") as fh:
        np.savez(fh, **arrays)
    with pytest.raises(FameError, match="space kind 'sphere'") as info:
        load_model(tmp_path / "odd.npz")
    assert "odd.npz" in str(info.value)


def test_nearest_takes_one_training_descriptor_per_group():
    from fame.functionality.bank import nearest

    # two training rows; property 0 is nearer in row 0, property 1 in row 1, row 1 overall
    stack = np.zeros((1, 2, 2, 2), np.float32)
    stack[0, 0] = [[1, 0], [1, 0]]
    stack[0, 1] = [[0.5, 0.5], [0, 1]]
    current = np.array([[[0.9, 0.1], [0, 1]]], np.float32)
    valid = np.ones((1, 2), bool)
    assert np.array_equal(nearest(stack, valid, current)[0], stack[0, 1])
    assert np.array_equal(nearest(stack, valid, current, [(0, 1)])[0], stack[0, 0])


# -------------------------------------------------------------------- scenes
def test_scenes_match_the_schema(training, tmp_path):
    from fame.atomic import write_json
    from fame.schemas import read_json

    for shape, _, scene in training["items"]:
        validate(scene, "scene")
        assert scene["id"] == shape.id and scene["interactions"]
    # ... and survive a round trip through a file.
    shape, cloud, scene = chair_item(training)
    write_json(tmp_path / "s.json", scene)
    again = read_json(tmp_path / "s.json", "scene")
    example = make_example(shape, cloud, again)
    original = make_example(shape, cloud, scene)
    for t in original.patches:
        assert np.array_equal(example.patches[t], original.patches[t])


def test_scene_weights_sum_to_one_on_parts_of_their_label(training):
    for shape, cloud, scene in training["items"]:
        label = {p.id: p.label for p in shape.parts}
        types = [it["type"] for it in scene["interactions"]]
        assert len(types) == len(set(types))
        assert set(types) == {p.label for p in shape.parts if p.label is not None}
        for it in scene["interactions"]:
            idx = np.array([int(i) for i in it["weights"]])
            w = np.array(list(it["weights"].values()))
            assert len(idx) > 0 and (w > 0).all() and (w <= 1).all()
            assert w.sum() == pytest.approx(1, abs=1e-4)
            assert sorted(it["parts"]) == sorted(p for p, lab in label.items()
                                                 if lab == it["type"])
            assert set(cloud.part[idx].tolist()) <= set(it["parts"])
            assert all(label[int(p)] == it["type"] for p in cloud.part[idx])


def test_chair_scene_sitting_on_top_of_the_seat(training):
    chairs = [it for it in training["items"] if it[0].categories == ["chair"]]
    for shape, cloud, scene in chairs:
        inter = {it["type"]: it for it in scene["interactions"]}
        assert {"sitting", "leaning", "support"} <= set(inter)
        assert inter["support"]["space"] is None
        sit = inter["sitting"]
        idx = np.array([int(i) for i in sit["weights"]])
        w = np.array(list(sit["weights"].values()))
        assert (cloud.normals[idx, 2] >= 0.7).all()  # up-facing points only
        seat = cloud.points[np.isin(cloud.part, sit["parts"])]
        diag = float(np.linalg.norm(np.ptp(cloud.points, axis=0)))
        centroid = w @ cloud.points[idx]
        lo = centroid + np.array(sit["space"]["lo"]) * diag
        hi = centroid + np.array(sit["space"]["hi"]) * diag
        assert (hi > lo).all()
        assert lo[2] >= cloud.points[idx, 2].max() - 1e-6  # above the sitting surface
        assert lo[2] >= seat[:, 2].max() - 0.01 * diag  # ... and above the seat
        assert (lo[:2] >= seat[:, :2].min(axis=0)).all()
        assert (hi[:2] <= seat[:, :2].max(axis=0)).all()
        lean = inter["leaning"]
        idx = np.array([int(i) for i in lean["weights"]])
        assert (cloud.normals[idx, 1] <= -0.5).all()  # front-facing points of the back
        assert lean["space"]["hi"][1] < 0  # the torso is in front of the back


# --------------------------------------------------------------------- model
def test_chair_model_proto_patches_and_alpha(training):
    models = training["models"]
    chair = models["chair"]
    assert {"sitting", "leaning", "support"} <= set(chair.patch_types)
    assert "placement" in models["table"].patch_types
    assert {"grasping", "rolling"} <= set(models["cart"].patch_types)
    for model in models.values():
        assert model.alpha.min() >= 0 and model.alpha.sum() == pytest.approx(1)
        assert len(model.unary) == len(model.patch_types) + 1  # plus the whole-shape context
        assert len(model.inside) == PER_KIND
        assert len(model.outside) == PER_KIND * (len(KINDS) - 1)
        assert (np.diff(model.inside) >= 0).all() and (np.diff(model.outside) >= 0).all()
    sitting = chair.patch_types.index("sitting")
    assert not np.isnan(chair.spaces[sitting]).any()
    assert np.isnan(chair.spaces[chair.patch_types.index("support")]).all()


def test_unknown_category_cannot_be_trained(training):
    with pytest.raises(FameError, match="no training shapes of category 'bed'"):
        train_category("bed", training["examples"])


def test_held_out_chairs_score_higher_on_the_chair_model(training, held_out_chairs):
    models = training["models"]
    raw_wins = norm_wins = 0
    for _, props in held_out_chairs:
        result = score_shape(models, props)
        cats = result["categories"]
        for c in KINDS:
            assert 0 <= cats[c]["raw"] <= 1 and 0 <= cats[c]["normalised"] <= 1
        raw_wins += cats["chair"]["raw"] > cats["cart"]["raw"]
        norm_wins += cats["chair"]["normalised"] > cats["cart"]["normalised"]
    assert raw_wins >= HELD_OUT - 1 and norm_wins >= HELD_OUT - 1


def test_evaluation_is_well_formed_and_deterministic(training, held_out_chairs):
    model = training["models"]["chair"]
    _, props = held_out_chairs[0]
    _, feats = props.features()
    a = model.evaluate(feats, props.points)
    b = model.evaluate(feats, props.points)
    assert 0 <= a.score <= 1
    assert a.W.shape == (len(props.points), len(model.patch_types))
    assert a.W.min() >= 0 and np.allclose(a.W.sum(axis=0), 1)
    assert a.score == b.score
    assert np.array_equal(a.W, b.W) and np.array_equal(a.unary_terms, b.unary_terms)
    assert np.array_equal(a.binary_terms, b.binary_terms)


def test_save_and_load_model_round_trip(training, held_out_chairs, tmp_path):
    _, props = held_out_chairs[1]
    _, feats = props.features()
    for kind, model in training["models"].items():
        save_model(model, tmp_path / f"{kind}.npz")
        loaded = load_model(tmp_path / f"{kind}.npz")
        assert isinstance(loaded, CategoryModel)
        assert loaded.category == kind and loaded.patch_types == model.patch_types
        assert all(isinstance(t, str) for t in loaded.patch_types)
        assert sorted(loaded.binary) == sorted(model.binary)
        assert np.array_equal(loaded.alpha, model.alpha)
        assert np.array_equal(loaded.spaces, model.spaces, equal_nan=True)
        a, b = model.evaluate(feats, props.points), loaded.evaluate(feats, props.points)
        assert a.score == b.score and np.array_equal(a.W, b.W)
        assert loaded.normalise(a.score) == model.normalise(a.score)


def test_load_model_errors_name_the_file(training, tmp_path):
    missing = tmp_path / "missing.npz"
    with pytest.raises(FameError, match="not found") as info:
        load_model(missing)
    assert "missing.npz" in str(info.value)

    corrupt = tmp_path / "corrupt.npz"
    corrupt.write_bytes(np.random.default_rng(0).bytes(4096))
    with pytest.raises(FameError, match="cannot read model") as info:
        load_model(corrupt)
    assert "corrupt.npz" in str(info.value)

    model = training["models"]["chair"]
    save_model(model, tmp_path / "good.npz")
    with np.load(tmp_path / "good.npz") as z:
        arrays = {k: z[k] for k in z.files}
    arrays["version"] = np.array(999)
    with open(tmp_path / "future.npz", "wb") as fh:
        np.savez(fh, **arrays)
    with pytest.raises(FameError, match="version 999") as info:
        load_model(tmp_path / "future.npz")
    assert "future.npz" in str(info.value)


# ------------------------------------------------------------------- scoring
def test_score_shape_reports_every_category(training, held_out_chairs):
    shape, props = held_out_chairs[0]
    result = score_shape(training["models"], props)
    assert result["parts"] == shape.part_ids and result["empty_parts"] == []
    assert set(result["categories"]) == set(KINDS)
    for c, s in result["categories"].items():
        assert set(s) == {"raw", "normalised", "recognition", "space_free", "patches"}
        assert isinstance(s["space_free"], bool)
        model = training["models"][c]
        mask, feats = props.features()
        raw = model.evaluate(feats, props.points[mask]).score
        assert s["normalised"] == round(model.normalise(raw), 5)
        assert s["recognition"] == round(model.normalise(raw, RECOGNITION_INSIDE_WEIGHT), 5)
        assert [p["type"] for p in s["patches"]] == model.patch_types
        for p in s["patches"]:
            assert sorted(p["part_weights"]) == shape.part_ids
            assert sum(p["part_weights"].values()) == pytest.approx(1, abs=1e-3)
    json.dumps(result)  # plain JSON types only


def test_partial_scoring_uses_only_the_kept_parts(training, held_out_chairs):
    shape, props = held_out_chairs[0]
    models = training["models"]
    keep = [p.id for p in shape.parts if p.name in ("seat", "leg")]
    result = score_shape(models, props, parts=keep)
    assert result["parts"] == sorted(keep) and result["empty_parts"] == []
    whole = score_shape(models, props)
    for c, s in result["categories"].items():
        assert 0 <= s["raw"] <= 1 and 0 <= s["normalised"] <= 1
        for p in s["patches"]:
            assert sorted(p["part_weights"]) == sorted(keep)
            assert sum(p["part_weights"].values()) == pytest.approx(1, abs=1e-3)
    # The score is that of the partial shape alone.
    mask, feats = props.features(keep)
    ev = models["chair"].evaluate(feats, props.points[mask])
    assert result["categories"]["chair"]["raw"] == round(ev.score, 5)
    assert result["categories"]["chair"]["raw"] != whole["categories"]["chair"]["raw"]


def test_parts_without_points_are_reported(training, held_out_chairs):
    shape, props = held_out_chairs[0]
    models = training["models"]
    seat = next(p.id for p in shape.parts if p.name == "seat")
    legs = [p.id for p in shape.parts if p.name == "leg"]
    keep = props.part != seat
    cloud = PointCloud(props.points[keep], props.normals[keep], props.part[keep])
    partial = ShapeProperties.from_cloud(cloud)

    result = score_shape(models, partial, parts=[seat] + legs)
    assert result["empty_parts"] == [seat] and result["parts"] == sorted(legs)
    for s in result["categories"].values():
        for p in s["patches"]:
            assert sorted(p["part_weights"]) == sorted(legs)

    # The whole shape, told all its part ids, reports the part without points.
    whole = score_shape(models, partial, part_ids=shape.part_ids)
    assert whole["empty_parts"] == [seat]
    assert whole["parts"] == sorted(set(shape.part_ids) - {seat})

    with pytest.raises(FameError, match="carries points"):
        score_shape(models, partial, parts=[seat])
    with pytest.raises(FameError, match="carries points"):
        score_shape(models, partial, parts=[seat, 999])


def test_label_parts_of_held_out_chairs(training, held_out_chairs):
    model = training["models"]["chair"]
    for shape, props in held_out_chairs:
        result = label_parts(model, props, shape.parts)
        assert result["category"] == "chair"
        labels = result["labels"]
        assert sorted(labels) == shape.part_ids
        assert set(labels.values()) <= set(model.patch_types) | {None}
        for p in shape.parts:
            if p.name == "seat":
                assert labels[p.id] == "sitting", (shape.id, p)
            if p.name in ("leg", "star_leg") and shape.meta["variant"]["base"] != "rockers":
                assert labels[p.id] == "support", (shape.id, p)  # (rockers carry a rocker's legs)
        # Symmetric parts are labelled together.
        groups = {}
        for p in shape.parts:
            if p.symmetry is not None:
                groups.setdefault(p.symmetry, set()).add(labels[p.id])
        assert all(len(g) == 1 for g in groups.values())


def test_each_proto_patch_learns_its_own_label_threshold():
    """Storage spread over a floor and two walls needs a low share; a handle's grasping
    patch that leaks onto a leg needs a high one: no one threshold labels both right."""
    from types import SimpleNamespace

    from fame.functionality.scoring import labels_from_weights
    from fame.functionality.train import _label_accuracy, _label_thresholds
    from fame.geometry.shape import Part

    parts = [Part(0, "bottom", "storage"), Part(1, "wall", "storage", symmetry="walls"),
             Part(2, "wall", "storage", symmetry="walls"), Part(3, "handle", "grasping"),
             Part(4, "leg", None)]
    point_part = np.repeat(np.arange(5), 10)
    per_part = np.array([[0.6, 0.0], [0.075, 0.0], [0.075, 0.0], [0.0, 0.8], [0.0, 0.4]])
    W = np.repeat(per_part / 10, 10, axis=0)  # (50, 2): each part's sum as in per_part
    model = CategoryModel("cabinet", ["storage", "grasping"], [], {}, np.zeros((0, 0)),
                          np.zeros(0), np.zeros((2, 2, 3)))
    pairs = [(SimpleNamespace(props=SimpleNamespace(part=point_part), parts=parts),
              SimpleNamespace(W=W))]
    truth = {p.id: p.label for p in parts}
    best_single = max(_label_accuracy(model, pairs, t) for t in np.arange(0.1, 0.95, 0.1))
    assert best_single == pytest.approx(0.8)  # the two walls or the leg go wrong
    thresholds = _label_thresholds(model, pairs)
    assert thresholds[0] <= 0.25 < 0.5 < thresholds[1]
    assert labels_from_weights(model, W, point_part, parts, thresholds)[0] == truth
    model.label_threshold = thresholds  # the model's own thresholds are the default
    assert labels_from_weights(model, W, point_part, parts)[0] == truth


# ----------------------------------------------------------------------- CLI
def test_cli_score(saved, capsys):
    shape = saved["shape"]
    code, out, err = run(capsys, "score", saved["path"], "--models", saved["models"], "--json")
    assert code == 0, err
    assert out.count("\n") == 1
    result = json.loads(out)
    assert result["id"] == shape.id and result["parts"] == shape.part_ids
    assert result["empty_parts"] == []
    assert set(result["categories"]) == set(KINDS)
    cats = result["categories"]
    assert cats["chair"]["raw"] > cats["cart"]["raw"]
    for s in cats.values():
        assert 0 <= s["raw"] <= 1 and 0 <= s["normalised"] <= 1

    code, out, err = run(capsys, "score", saved["path"], "--models", saved["models"], "--json",
                         "--parts", "0,1")
    assert code == 0, err
    result = json.loads(out)
    assert result["parts"] == [0, 1]
    for s in result["categories"].values():
        for p in s["patches"]:
            assert sorted(int(k) for k in p["part_weights"]) == [0, 1]


@pytest.mark.parametrize("parts, message", [("99", "unknown part ids [99]"),
                                            ("a,b", "comma-separated part ids")])
def test_cli_score_bad_parts(saved, capsys, parts, message):
    code, out, err = run(capsys, "score", saved["path"], "--models", saved["models"],
                         "--parts", parts)
    assert code == 1 and out == ""
    assert err.startswith("fame: error: ") and message in err and err.count("\n") == 1


def test_cli_bad_models_folder(saved, tmp_path, capsys):
    code, _, err = run(capsys, "score", saved["path"], "--models", tmp_path / "nowhere")
    assert code == 1 and "models folder not found" in err and err.count("\n") == 1
    (tmp_path / "broken").mkdir()
    (tmp_path / "broken" / "chair.npz").write_bytes(b"not a model")
    code, _, err = run(capsys, "label", saved["path"], "--models", tmp_path / "broken")
    assert code == 1 and "chair.npz" in err and err.count("\n") == 1


def test_cli_label(saved, capsys):
    shape = saved["shape"]
    code, out, err = run(capsys, "label", saved["path"], "--models", saved["models"], "--json")
    assert code == 0, err
    given = json.loads(out)
    assert given["source"] == "given" and given["labels"]["0"] == shape.parts[0].label
    code, out, err = run(capsys, "label", saved["path"], "--models", saved["models"], "--json",
                         "--predict")
    assert code == 0, err
    result = json.loads(out)
    validate(result, "labels")
    assert result["id"] == shape.id and result["category"] == "chair"
    assert result["source"] == "predicted"
    labels = {int(k): v for k, v in result["labels"].items()}
    assert sorted(labels) == shape.part_ids
    for p in shape.parts:
        if p.name == "seat":
            assert labels[p.id] == "sitting"
        if p.name == "leg":
            assert labels[p.id] == "support"


def test_incomplete_model_file_is_a_clear_error(tmp_path):
    import numpy as np

    from fame.errors import FameError
    from fame.functionality.model import VERSION, load_model

    path = tmp_path / "chair.npz"
    np.savez(path, version=np.array(VERSION))
    with pytest.raises(FameError, match=r"chair\.npz: model file lacks"):
        load_model(path)
