"""Sampling, contacts and part groups on small shapes with known structure."""

import numpy as np
from shapes import simple_chair, simple_table

from fame.geometry.contacts import contact_points, find_contacts, relation_graph
from fame.geometry.groups import part_groups
from fame.geometry.preprocess import PreprocessParams, preprocess_shape
from fame.geometry.sampling import allocate, load_points, sample_points, save_points
from fame.schemas import validate


def test_allocate_minimum_and_total():
    counts = allocate([100.0, 1.0, 0.001], 2048, 16)
    assert counts.sum() == 2048 and counts.min() >= 16
    assert counts[0] > counts[1] >= counts[2]
    assert allocate([1, 1, 1], 30, 16).sum() == 48  # raised to parts x minimum


def test_sampling_area_uniform_and_deterministic(tmp_path):
    shape = simple_table()
    cloud = sample_points(shape, 2048, 16, seed=3)
    assert len(cloud) == 2048
    again = sample_points(shape, 2048, 16, seed=3)
    assert np.array_equal(cloud.points, again.points)
    # points lie on the table top's surface where the part is the top
    top = cloud.points[cloud.part == 0]
    assert np.all((top[:, 2] >= 0.72 - 1e-9) & (top[:, 2] <= 0.75 + 1e-9))
    # the top has ~ (2*1.2*0.8 + sides) / total area of the points
    areas = [shape.part_mesh(p).area for p in shape.part_ids]
    share = (cloud.part == 0).mean()
    assert abs(share - areas[0] / sum(areas)) < 0.03
    assert np.allclose(np.linalg.norm(cloud.normals, axis=1), 1)
    save_points(cloud, tmp_path / "t.points.ply")
    back = load_points(tmp_path / "t.points.ply")
    assert np.allclose(back.points, cloud.points, atol=1e-6)
    assert np.array_equal(back.part, cloud.part)


def test_small_part_gets_minimum_points():
    shape = simple_chair()
    cloud = sample_points(shape, 100, 16)
    assert all((cloud.part == pid).sum() >= 16 for pid in shape.part_ids)


def test_contacts_of_chair():
    shape = simple_chair()
    data = find_contacts(shape)
    validate(data, "contacts")
    pairs = {tuple(p["parts"]): p for p in data["pairs"]}
    assert set(pairs) == {(0, 1), (0, 2), (0, 3), (0, 4), (0, 5)}
    assert data["graph"]["connected"]
    assert pairs[(0, 1)]["kind"] == "extremities"  # the back along the seat's edge
    for leg in (2, 3, 4, 5):
        assert pairs[(0, leg)]["kind"] == "single"
        point = np.array(pairs[(0, leg)]["points"][0])
        leg_axis = shape.part_mesh(leg).bounds.mean(axis=0)[:2]
        assert abs(point[2] - 0.42) < 0.01 and np.linalg.norm(point[:2] - leg_axis) < 0.03
    ends = np.array(pairs[(0, 1)]["points"])
    assert np.ptp(ends[:, 0]) > 0.3  # one contact at each end of the joint


def test_contact_kinds_from_region_shape():
    rng = np.random.default_rng(0)
    plane = np.c_[rng.uniform(0, 1, (500, 2)), np.zeros(500)]
    kind, pts = contact_points(plane, plane + [0, 0, 0.001], spread=0.1)
    assert kind == "corners" and len(pts) == 4
    line = np.c_[rng.uniform(0, 1, 300), np.zeros((300, 2))]
    assert contact_points(line, line, spread=0.1)[0] == "extremities"
    blob = rng.normal(0, 0.01, (50, 3))
    assert contact_points(blob, blob, spread=0.1)[0] == "single"


def test_disconnected_shape_graph():
    shape = simple_table()
    shape.vertices[shape.faces[shape.face_part == 4].ravel()] += [0, 0, -0.1]  # drop one leg
    data = find_contacts(shape)
    assert not data["graph"]["connected"]
    assert [4] in data["graph"]["components"]


def test_groups_follow_labels_and_symmetry():
    shape = simple_chair()
    data = part_groups(shape, relation_graph(find_contacts(shape)))
    validate(data, "groups")
    sets = {tuple(g["parts"]): g for g in data["groups"]}
    assert (0,) in sets and (1,) in sets  # label base groups
    assert sets[(2, 3, 4, 5)]["kind"] == "symmetry" and not sets[(2, 3, 4, 5)]["connected"]
    assert (0, 2, 3, 4, 5) in sets  # seat grown by the whole leg set
    for g in data["groups"]:
        added = set(g["parts"]) - set(g["base"])
        assert len({shape.part(p).label for p in added}) <= 1


def test_preprocess_shape_is_deterministic():
    params = PreprocessParams(points=512, contact_samples=5000)
    a = preprocess_shape(simple_chair(), params)
    b = preprocess_shape(simple_chair(), params)
    assert np.array_equal(a[0].points, b[0].points) and a[1] == b[1] and a[2] == b[2]


def test_small_knob_on_large_face_is_found():
    from fame.library.primitives import box, cylinder
    from fame.geometry.shape import Part, Shape

    parts = [Part(0, "door", None), Part(1, "handle", "grasping")]
    meshes = [box([-1.0, 0.0, 0.0], [1.0, 0.02, 2.0]),  # a 2 m x 2 m panel
              cylinder([0.3, 0.0, 1.0], [0.3, -0.02, 1.0], 0.008)]  # a 16 mm knob on it
    shape = Shape.from_part_meshes("door", [], parts, meshes)
    data = find_contacts(shape, samples=2000)  # far too sparse to see the knob's joint
    assert data["graph"]["edges"] == [[0, 1]]
    point = np.array(data["pairs"][0]["points"][0])
    assert np.linalg.norm(point - [0.3, 0.0, 1.0]) < 0.02
