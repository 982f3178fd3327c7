"""Small hand-built shapes for the tests."""

from __future__ import annotations

from fame.geometry.preprocess import PreprocessParams
from fame.library.primitives import box, cylinder
from fame.geometry.shape import Part, Shape

#: The preprocessing of the tests' population members (fewer contact samples than a run's).
MEMBER_PARAMS = PreprocessParams(contact_samples=5000)


def simple_chair(shape_id="simple_chair", back_label="leaning"):
    """A six-part chair: seat, back (``back_label``), four legs (symmetric), all touching."""
    parts = [Part(0, "seat", "sitting"), Part(1, "back", back_label)]
    meshes = [box([-0.22, -0.22, 0.42], [0.22, 0.22, 0.46]),
              box([-0.22, 0.19, 0.46], [0.22, 0.22, 0.9])]
    for i, (x, y) in enumerate([(-0.19, -0.19), (0.19, -0.19), (-0.19, 0.19), (0.19, 0.19)]):
        parts.append(Part(2 + i, "leg", "support", "legs"))
        meshes.append(cylinder([x, y, 0], [x, y, 0.42], 0.02))
    return Shape.from_part_meshes(shape_id, ["chair"], parts, meshes)


def simple_table(shape_id="simple_table"):
    """A five-part table: a top on four legs."""
    parts = [Part(0, "top", "placement")]
    meshes = [box([-0.6, -0.4, 0.72], [0.6, 0.4, 0.75])]
    for i, (x, y) in enumerate([(-0.55, -0.35), (0.55, -0.35), (-0.55, 0.35), (0.55, 0.35)]):
        parts.append(Part(1 + i, "leg", "support", "legs"))
        meshes.append(box([x - 0.025, y - 0.025, 0], [x + 0.025, y + 0.025, 0.72]))
    return Shape.from_part_meshes(shape_id, ["table"], parts, meshes)


def export_model(shape, folder, word: str, up="z"):
    """Write a library shape as a real model folder: one OBJ per part and a manifest."""
    import json

    import numpy as np

    folder.mkdir(parents=True)
    parts = []
    turn = {"z": np.eye(3), "y": np.array([[1.0, 0, 0], [0, 0, 1], [0, -1, 0]])}[up]
    for i, pid in enumerate(shape.part_ids):
        mesh = shape.part_mesh(pid).copy()
        mesh.vertices = np.asarray(mesh.vertices) @ turn.T  # +Z up becomes +UP up
        mesh.export(folder / f"part_{i:02d}.obj")
        parts.append({"index": i, "file": f"part_{i:02d}.obj", "semantic_guess": []})
    (folder / "manifest.json").write_text(json.dumps(
        {"name": folder.name, "category": word, "up_axis": up, "parts": parts}))
    return folder


#: The default run's four parents (library seed 2), and the contacts the tests find them with.
PARENTS = ["chair_0000", "desk_0007", "cart_0000", "shelf_0004"]


def library_member(sid, params, seed=2):
    """The population member of library shape ``sid`` (seed ``seed``), preprocessed with
    ``params``."""
    from fame.evolution.crossover import Member
    from fame.geometry.preprocess import contacts, groups
    from fame.library import generate

    kind, index = sid.rsplit("_", 1)
    shape = generate(kind, seed, int(index))
    shape.id = sid
    c = contacts(shape, params)
    return Member.of(shape, c, groups(shape, c, params), 2)


def parent_member(sid, seed=2):
    """:func:`library_member` with :data:`MEMBER_PARAMS`."""
    return library_member(sid, MEMBER_PARAMS, seed)
