"""The light field descriptor: invariances, the rotation group, distances, bad input, files."""

import math
from dataclasses import replace

import numpy as np
import pytest

from fame.views import lfd
from fame.errors import FameError
from fame.library import generate
from fame.geometry.shape import Shape


@pytest.fixture(scope="module")
def shapes():
    """A few library shapes of different categories."""
    return {kind: generate(kind, 0, 0) for kind in ("chair", "table", "shelf", "coat_stand")}


@pytest.fixture(scope="module")
def descs(shapes):
    return {kind: lfd.descriptor(s) for kind, s in shapes.items()}


def _moved(shape, scale=1.0, shift=(0.0, 0.0, 0.0), angle=0.0):
    v = shape.vertices @ lfd.rotation_about_z(angle).T * scale + np.asarray(shift)
    return replace(shape, vertices=v)


def _nearest_other(descs, kind):
    return min(lfd.distance(descs[kind], d) for k, d in descs.items() if k != kind)


# ----------------------------------------------------------------- geometry ---


def test_sixty_view_permutations_form_a_group():
    perms = lfd.view_permutations()
    assert perms.shape == (60, 10)
    assert all(sorted(p) == list(range(10)) for p in perms)
    as_set = {tuple(p) for p in perms}
    assert len(as_set) == 60
    assert tuple(range(10)) in as_set
    for p in perms:
        assert tuple(np.argsort(p)) in as_set  # inverse
        for q in perms:
            assert tuple(p[q]) in as_set  # composition


def test_rotations_are_the_symmetries_of_the_dodecahedron():
    rot, vert = lfd.dodecahedron_rotations(), lfd.dodecahedron_vertices()
    assert rot.shape == (60, 3, 3)
    assert np.allclose(rot @ rot.transpose(0, 2, 1), np.eye(3))
    assert np.allclose(np.linalg.det(rot), 1)
    for r in rot:
        assert np.allclose(np.abs((vert @ r.T) @ vert.T).max(axis=1), 1)  # vertices onto vertices
    assert np.allclose(vert[:10], -vert[10:])
    top = np.sort(vert[:, 2])[-5:]
    assert np.allclose(top, top[-1])  # a pentagonal face on top: the vertical axis is 5-fold


def test_permutation_matrix_sums_views_along_each_rotation():
    table = np.random.default_rng(0).random((10, 10))
    expected = [table[np.arange(10), p].sum() for p in lfd.view_permutations()]
    assert np.allclose(table.reshape(-1) @ lfd.permutation_matrix(), expected)


# ---------------------------------------------------------------- rendering ---


def test_splatting_fills_every_pixel_inside_a_projected_sheet():
    corners = np.array([[-0.6, 0, -0.6], [0.6, 0, -0.6], [0.6, 0, 0.6], [-0.6, 0, 0.6]])
    rng = np.random.default_rng(1)
    for _ in range(5):
        q = np.linalg.qr(rng.normal(size=(3, 3)))[0]
        quad = corners @ q.T
        tri = quad[[[0, 1, 2], [0, 2, 3]]]
        points = lfd.surface_samples(tri, quad, lfd.SAMPLE_SPACING * 2 / lfd.RESOLUTION)
        dirs = lfd.camera_directions().reshape(-1, 3)
        images = lfd.render_silhouettes(points, dirs)
        x, y = lfd.pixel_centres()
        for image, axes in zip(images, lfd.image_axes(dirs)):
            poly = quad @ axes.T  # (4, 2) projected corners, in order
            edge = np.roll(poly, -1, axis=0) - poly
            side = edge[:, 0, None] * (y - poly[:, 1, None]) - edge[:, 1, None] * (x - poly[:, 0, None])
            inside = (side > 1e-9).all(axis=0) | (side < -1e-9).all(axis=0)
            assert image.reshape(-1)[inside].all()


def test_rod_thinner_than_a_pixel_stays_a_whole_line():
    from fame.library.primitives import box

    rod = box([-0.001, -0.001, 0.0], [0.001, 0.001, 1.0])  # 1/16 pixel thick after normalising
    shape = _shape("rod", rod.vertices, rod.faces)
    images = lfd.silhouettes(shape).reshape(-1, lfd.RESOLUTION, lfd.RESOLUTION)
    dirs = lfd.camera_directions().reshape(-1, 3)
    ends = np.array([[0.0, 0.0, -1.0], [0.0, 0.0, 1.0]])  # the normalised rod spans the unit ball
    for image, axes in zip(images, lfd.image_axes(dirs)):
        span = np.abs(np.diff(ends @ axes.T, axis=0)).max() * lfd.RESOLUTION / 2
        assert image.sum() >= span - 1  # a gap-free 8-connected line


# --------------------------------------------------------------- invariance ---


def test_descriptor_layout(descs):
    d = descs["chair"]
    assert d.shape == (lfd.LIGHT_FIELDS, 10, lfd.feature_count()) and d.dtype == np.float32
    assert np.isfinite(d).all()


def test_scaled_and_translated_copy_is_at_distance_zero(shapes, descs):
    copy = lfd.descriptor(_moved(shapes["chair"], scale=2.7, shift=(3.0, -1.5, 0.4)))
    assert lfd.distance(descs["chair"], copy) < 0.02 * _nearest_other(descs, "chair")


def test_quarter_turn_about_z_is_near(shapes, descs):
    for kind in ("chair", "shelf"):
        turned = lfd.descriptor(_moved(shapes[kind], angle=math.pi / 2))
        assert lfd.distance(descs[kind], turned) < 0.5 * _nearest_other(descs, kind)


def test_turn_by_a_light_field_step_is_exact(shapes, descs):
    step = 2 * math.pi / 5 / lfd.LIGHT_FIELDS
    turned = lfd.descriptor(_moved(shapes["chair"], angle=3 * step))
    assert lfd.distance(descs["chair"], turned) < 0.01 * _nearest_other(descs, "chair")


def test_distance_is_symmetric_and_zero_on_self(descs):
    a, b = descs["chair"], descs["table"]
    assert lfd.distance(a, a) == 0
    assert lfd.distance(a, b) == pytest.approx(lfd.distance(b, a), rel=1e-5)
    assert lfd.distance(a, b) > 0


def test_pairwise_is_symmetric_with_zero_diagonal(descs):
    stack = list(descs.values())
    matrix = lfd.pairwise(stack)
    assert matrix.shape == (len(stack), len(stack))
    assert np.array_equal(matrix, matrix.T)
    assert np.all(np.diag(matrix) == 0)
    assert (matrix[~np.eye(len(stack), dtype=bool)] > 0).all()
    assert matrix[0, 1] == pytest.approx(lfd.distance(stack[0], stack[1]), rel=1e-5)
    assert lfd.pairwise([]).shape == (0, 0)


def test_pairwise_does_not_depend_on_block_size(monkeypatch, descs):
    stack = list(descs.values())
    whole = lfd.pairwise(stack)
    monkeypatch.setattr(lfd, "_OTHERS_BLOCK", 1)
    assert np.allclose(lfd.pairwise(stack), whole, rtol=1e-6)


# ---------------------------------------------------------------- bad input ---


def _shape(name, vertices, faces):
    faces = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    return Shape(name, [], [], np.asarray(vertices, float).reshape(-1, 3), faces,
                 np.zeros(len(faces), dtype=np.int64))


@pytest.mark.parametrize(("shape", "message"), [
    (_shape("hollow_1", [], []), "empty mesh"),
    (_shape("hollow_2", [[0, 0, 0], [1, 0, 0], [0, 1, 0]], []), "empty mesh"),
    (_shape("flat_1", [[0, 0, 0.5], [1, 0, 0.5], [0, 1, 0.5], [1, 1, 0.5]], [[0, 1, 2], [1, 3, 2]]),
     "flat"),
    (_shape("dot_1", [[0.3, 0.3, 0.3]] * 3, [[0, 1, 2]]), "single point"),
    (_shape("bad_index_1", [[0, 0, 0], [1, 0, 0], [0, 0, 1]], [[0, 1, 3]]), "out of range"),
    (_shape("nan_1", [[0, 0, 0], [1, 0, np.nan], [0, 0, 1]], [[0, 1, 2]]), "non-finite"),
    (_shape("line_1", [[0, 0, 0], [1, 1, 1], [2, 2, 2]], [[0, 1, 2]]), "zero surface area"),
])
def test_bad_meshes_are_refused_naming_the_shape(shape, message):
    with pytest.raises(FameError, match=message) as info:
        lfd.descriptor(shape)
    assert repr(shape.id) in str(info.value)


def test_bad_descriptors_are_refused(descs):
    with pytest.raises(FameError, match="descriptors differ"):
        lfd.pairwise([descs["chair"], descs["chair"][:5]])
    with pytest.raises(FameError, match="non-finite"):
        lfd.distance(descs["chair"], np.full_like(descs["chair"], np.nan))
    with pytest.raises(FameError, match="not a light field descriptor"):
        lfd.distance(descs["chair"], np.zeros((3, 4)))


# -------------------------------------------------------------------- files ---


def test_save_load_round_trip(tmp_path, descs):
    path = tmp_path / "sub" / "chair.lfd.npy"
    lfd.save_descriptor(descs["chair"], path)
    back = lfd.load_descriptor(path)
    assert back.dtype == np.float32 and np.array_equal(back, descs["chair"])
    lfd.save_descriptor(descs["table"], path)  # overwrite in place
    assert np.array_equal(lfd.load_descriptor(path), descs["table"])
    assert sorted(p.name for p in path.parent.iterdir()) == ["chair.lfd.npy"]  # no temporary left


def test_file_errors(tmp_path, descs):
    with pytest.raises(FameError, match="not found"):
        lfd.load_descriptor(tmp_path / "missing.npy")
    (tmp_path / "junk.npy").write_bytes(b"not a numpy file")
    with pytest.raises(FameError, match="cannot read descriptor"):
        lfd.load_descriptor(tmp_path / "junk.npy")
    np.save(tmp_path / "flat.npy", np.zeros((4, 4)))
    with pytest.raises(FameError, match="not a light field descriptor"):
        lfd.load_descriptor(tmp_path / "flat.npy")
    with pytest.raises(FameError, match=r"\.npy"):
        lfd.save_descriptor(descs["chair"], tmp_path / "chair.bin")
    assert not (tmp_path / "chair.bin").exists()

