"""``fame audit``'s measures on small shapes whose answers are known: overlapping parts of two
original shapes, a part scaled or squashed against its source, a board over a seat, a clone."""

import pytest

from fame.evolution import audit as A
from fame.library.primitives import box
from fame.geometry.shape import Part, Shape


def shape_of(sid, boxes, sources=None, labels=None):
    """A shape of boxes; ``sources`` maps a part to its original ``(shape, part)``."""
    parts = []
    for k in range(len(boxes)):
        meta = {}
        if sources and k in sources:
            meta["source"] = {"shape": sources[k][0], "part": sources[k][1]}
        parts.append(Part(k, "board", (labels or {}).get(k), None, meta))
    return Shape.from_part_meshes(sid, [], parts, [box(lo, hi) for lo, hi in boxes])


def test_overlap_is_the_share_of_the_smaller_part_inside_a_part_of_another_origin():
    a = ([0, 0, 0], [1, 1, 1])
    half_in = ([0.5, 0, 0], [1.5, 1, 1])  # half of it inside a
    s = shape_of("x", [a, half_in], {0: ("p", 0), 1: ("q", 0)})
    worst = A.worst_overlap(s, A.solids(s))
    assert sorted(worst["parts"]) == [0, 1] and worst["share"] == pytest.approx(0.5, abs=0.03)
    same = shape_of("y", [a, half_in], {0: ("p", 0), 1: ("p", 1)})  # one origin: no check
    assert A.worst_overlap(same, A.solids(same))["share"] == 0
    touching = shape_of("z", [a, ([1, 0, 0], [2, 1, 1])], {0: ("p", 0), 1: ("q", 0)})
    assert A.worst_overlap(touching, A.solids(touching))["share"] == 0
    panel = shape_of("w", [a, ([0.2, 0.2, 0.5], [0.8, 0.8, 0.51])], {0: ("p", 0), 1: ("q", 0)})
    assert A.worst_overlap(panel, A.solids(panel))["share"] == 1.0  # a thin panel sunk inside


def test_scale_and_aspect_against_the_source_part():
    source = shape_of("p", [([0, 0, 0], [1, 1, 0.1]), ([0, 0, 0], [0.1, 0.1, 1])])
    child = shape_of("c", [([0, 0, 0], [3, 3, 0.3]), ([0, 0, 0], [0.1, 0.1, 0.2])],
                     {0: ("p", 0), 1: ("p", 1)})
    out = {c["part"]: c for c in A.scale_changes(child, {"p": source}.get)}
    assert out[0]["uniform"] == pytest.approx(3.0, rel=1e-6) and out[0]["aspect"] == pytest.approx(1)
    assert out[1]["uniform"] == pytest.approx(0.2 ** (1 / 3), rel=1e-3)
    assert out[1]["aspect"] == pytest.approx(5.0, rel=1e-6)  # squashed: only its height


def test_the_space_above_a_seat_counts_what_fills_it():
    seat = ([0, 0, 0.4], [0.5, 0.5, 0.45])
    legs = ([0, 0, 0], [0.05, 0.05, 0.4])
    free = shape_of("free", [seat, legs], labels={0: "sitting"})
    board = shape_of("board", [seat, legs, ([0, 0, 0.6], [0.5, 0.5, 1.2])],
                     labels={0: "sitting"})
    thin = shape_of("thin", [seat, legs, ([0, 0, 0.8], [0.5, 0.25, 0.805])],  # half covered
                    labels={0: "sitting"})
    for s, low, high in ((free, 0.0, 0.0), (board, 1.0, 1.0), (thin, 0.4, 0.6)):
        fill = A.seat_spaces(s, A.solids(s))
        assert len(fill) == 1 and low <= fill[0]["fill"] <= high, fill


def test_a_clone_is_near_and_another_shape_is_not():
    chair = shape_of("a", [([0, 0, 0], [1, 1, 0.1]), ([0, 0, 0], [0.1, 1, 1])])
    moved = shape_of("b", [([0, 0, 0], [1, 1, 0.1]), ([0, 0, 0], [0.1, 1, 1.01])])
    other = shape_of("c", [([0, 0, 0], [1, 1, 0.1]), ([0.9, 0, 0], [1, 1, 1])])
    from fame.evolution.clones import chamfer, dense_points, diagonal

    pa, pb, pc = (dense_points(s) for s in (chair, moved, other))
    diag = diagonal(pa)
    assert chamfer(pa, pb, diag) < A.LIMITS["chamfer"] < chamfer(pa, pc, diag)
    m, _ = A.measure(moved, {}.get, {"a": (chair, pa)}, {})
    assert m["nearest_parent"]["id"] == "a" and not m["passes"]["distinct"] and not m["pass"]


def test_the_evolved_union_leaves_out_clones_of_a_parent_and_of_a_better_shape():
    from fame.evolution.clones import distinct

    table = [([0, 0, 0], [1, 1, 0.1]), ([0, 0, 0], [0.1, 1, 1])]
    shapes = {
        "p": shape_of("p", table),
        "a": shape_of("a", [table[0], ([0, 0, 0], [0.1, 1, 1.005])]),  # its parent, again
        "b": shape_of("b", [table[0], ([0.9, 0, 0], [1, 1, 1])]),
        "c": shape_of("c", [table[0], ([0.9, 0, 0], [1, 1, 1.004])]),  # b, again
    }
    nodes = {"p": {"parents": []}, "a": {"parents": ["p"]}, "b": {"parents": ["p"]},
             "c": {"parents": ["p"]}}
    ranked = [{"id": i, "rank": k + 1} for k, i in enumerate(["a", "b", "c"])]
    kept, clones = distinct(ranked, nodes, shapes.get)
    assert [e["id"] for e in kept] == ["b"] and "rank" not in kept[0]
    assert clones["a"]["clone_of"] == "p" and clones["c"]["clone_of"] == "b"


def test_the_nearest_shape_is_the_one_measuring_every_other_gives():
    from fame.evolution.clones import beyond, chamfer, dense_points, diagonal, nearest

    table = [([0, 0, 0], [1, 1, 0.1]), ([0, 0, 0], [0.1, 1, 1])]
    shapes = {
        "a": shape_of("a", table),
        "b": shape_of("b", [table[0], ([0, 0, 0], [0.1, 1, 1.02])]),  # a, a little taller
        "c": shape_of("c", [table[0], ([0.9, 0, 0], [1, 1, 1])]),
        "d": shape_of("d", [([0, 0, 0], [2, 0.5, 0.1]), ([1.9, 0, 0], [2, 0.5, 0.6])]),
        "e": shape_of("e", [([3, 3, 0], [4, 4, 0.1]), ([3, 3, 0], [3.1, 4, 1])]),  # far away
    }
    points = {k: dense_points(s) for k, s in shapes.items()}
    for k, pts in points.items():
        others = {o: p for o, p in points.items() if o != k}
        diag = diagonal(pts)
        every = min((chamfer(pts, p, diag), o) for o, p in others.items())
        assert nearest(pts, others) == (every[1], every[0])  # the same id, the same distance
        for o, p in others.items():  # the quick look never puts a pair past its own distance
            assert not beyond(pts, p, diag, chamfer(pts, p, diag))
    diag = diagonal(points["a"])
    assert beyond(points["a"], points["e"], diag, chamfer(points["a"], points["b"], diag))
    assert nearest(points["a"], {}) == (None, float("inf"))


def test_a_studio_run_asks_for_the_union_and_its_audit_with_its_generation(tmp_path):
    import yaml

    from fame.studio.runner import Runner, configured_generations

    (tmp_path / "config.yaml").write_text(yaml.safe_dump({"evolution": {"generations": 2}}))
    (tmp_path / "more.yaml").write_text(yaml.safe_dump({"evolution": {"generations": 3}}))
    assert configured_generations(tmp_path) == 2
    assert configured_generations(tmp_path, "more.yaml") == 3  # over config.yaml, as Snakemake
    (tmp_path / "other.yaml").write_text(yaml.safe_dump({"seed": 1}))
    assert configured_generations(tmp_path, "other.yaml") == 2
    assert configured_generations(tmp_path / "elsewhere") == 3  # the schema's default
    runner = Runner(tmp_path, "results", tmp_path / "studio")
    within, beyond = runner.command(2), runner.command(3)
    for cmd, gen in ((within, 2), (beyond, 3)):
        assert {f"results/gen{gen}/ranked.json", "results/evolved/ranked.json",
                "results/evolved/gallery.png", "results/evolved/audit.json"} <= set(cmd)
    assert "--config" not in within  # the config's union: generations 1 and 2
    with_file_first = Runner(tmp_path, "results", tmp_path / "studio", configfile="more.yaml")
    assert {"results/gen2/thumbs", "results/gen3/thumbs"} <= set(with_file_first.command(2))
    assert "results/gen1/thumbs" not in with_file_first.command(2)  # bred again: 2 and 3
    assert beyond[beyond.index("--config") + 1] == "evolution={generations: 3}"
    with_file = Runner(tmp_path, "results", tmp_path / "studio", configfile="more.yaml")
    assert "--config" not in with_file.command(3)
    assert with_file.command(3)[-2:] == ["--configfile", "more.yaml"]  # last, as before
