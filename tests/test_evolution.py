"""Evolution's pieces on real library shapes: the pool, Algorithm 1's plan, replay, selection."""

import copy

import numpy as np
import pytest

from fame.errors import FameError
from fame.evolution import crossover as X
from fame.evolution.evolved import breaks_symmetry
from fame.evolution.generation import reason_kind, varied_best
from fame.evolution.selections import (check_selections, read_constraints, read_selection,
                                       stale_pick, write_constraints)
from fame.evolution.pool import Group, labels_of, signature
from fame.evolution.settings import constraints_schedule
from fame.library import generate
from fame.geometry.preprocess import groups

from shapes import MEMBER_PARAMS as PARAMS  # noqa: E402
from shapes import parent_member as member  # noqa: E402


def test_pool_is_small_whole_symmetry_groups_and_never_the_whole_shape(population):
    chair = population["chair_0000"]
    full = groups(chair.shape, chair.contacts, PARAMS)["groups"]
    assert 5 <= len(chair.groups) < len(full) / 3
    sym = {}
    for p in chair.shape.parts:
        if p.symmetry:
            sym.setdefault(p.symmetry, set()).add(p.id)
    for g in chair.groups:
        parts = set(g.parts)
        assert parts != set(chair.shape.part_ids)
        for members in sym.values():
            inside = parts & members
            assert not inside or inside == members or parts == {min(members)}, g
    legs = sym["legs"]
    assert any(set(g.parts) == legs for g in chair.groups)
    assert any(g.parts == (min(legs),) for g in chair.groups)  # the symmetry breaker


def test_unconstrained_plan_tries_moves_until_the_budget_is_composed_in_one_piece(population):
    data, shapes = X.plan(population, 1, [], 40, 0, 14, params=PARAMS, sense=False)
    assert data["moves"] > 40 and 40 <= data["drawn"] <= X.TRIES * 40
    # the budget is met, or every try was spent (these four parents give many clones)
    assert len(shapes) == 40 or data["drawn"] == X.TRIES * 40
    assert len(shapes) >= 25
    assert data["drawn"] == len(data["candidates"])
    reasons = [c["reason"] for c in data["candidates"] if c["status"] == "dropped"]
    assert any(r.startswith("disconnected") for r in reasons)
    assert any("composed before it" in r for r in reasons)
    from fame.evolution import clones

    before = {}  # target -> the composed candidates on it so far
    for c in data["candidates"]:  # in one piece, no clone of a parent or of another
        if c["status"] != "composed":
            continue
        shape = shapes[c["id"]]
        assert X.pieces(shape, PARAMS) == 1
        points = clones.dense_points(shape)
        mine = before.setdefault(c["target"], {})
        assert X.clone_of(points, shape.lineage["parents"], population, {}, mine) is None
        mine[c["id"]] = points
    ids = [c["id"] for c in data["candidates"]]
    tag = data["tag"]
    assert len(tag) == 6 and data["digest"].startswith(tag)
    assert ids == [f"gen1_{tag}_o{k:04d}" for k in range(len(ids))]
    assert all(s.id == cid for cid, s in shapes.items())
    sigs = [c["signature"] for c in data["candidates"] if c["status"] == "composed"]
    assert len(sigs) == len(set(sigs))
    for c in data["candidates"]:
        assert c["status"] in ("composed", "dropped")
        assert (c["reason"] is None) == (c["status"] == "composed")
    again, _ = X.plan(population, 1, [], 40, 0, 14, params=PARAMS, sense=False)
    assert again == data  # the seed fixes every draw
    other, _ = X.plan(population, 1, [], 40, 1, 14, params=PARAMS, sense=False)
    assert [c["move"] for c in other["candidates"]] != [c["move"] for c in data["candidates"]]
    assert other["tag"] != tag  # another plan, other ids
    remade, _ = X.plan(population, 1, [], 40, 0, 14, inputs="a parent was remade", sense=False,
                       params=PARAMS)
    assert remade["candidates"][0]["move"] == data["candidates"][0]["move"]
    assert remade["tag"] != tag


def test_a_new_plan_moves_the_old_one_and_every_later_generation_away(tmp_path):
    from fame.atomic import write_json
    from fame.evolution import plans

    root = tmp_path / "results"

    def made(n, tag):  # a generation's folder as its jobs leave it
        gen = root / f"gen{n}"
        plans.adopt(gen, n, tag, tag * 2)
        for sid in (f"gen{n}_{tag}_o0000", f"gen{n}_{tag}_o0001"):
            write_json(gen / "records" / f"{sid}.json", {"id": sid})
        write_json(gen / "candidates.json", {"tag": tag})

    made(1, "aaaaaa"), made(2, "bbbbbb"), made(3, "cccccc")
    write_json(root / "evolved" / "ranked.json", {})
    assert plans.adopt(root / "gen2", 2, "bbbbbb", "bbbbbb" * 2) == []  # the same plan: kept
    assert (root / "gen3" / "candidates.json").is_file()
    moved = plans.adopt(root / "gen2", 2, "dddddd", "dddddd" * 2)
    assert moved == ["gen3", "gen2"]
    assert sorted(p.name for p in (root / "gen2").iterdir()) == ["plan.json"]
    assert not (root / "gen3").exists() and not (root / "evolved").exists()
    assert (root / "replaced" / "gen2_bbbbbb" / "records" / "gen2_bbbbbb_o0001.json").is_file()
    assert (root / "replaced" / "gen3_cccccc" / "candidates.json").is_file()
    assert (root / "gen1" / "candidates.json").is_file()  # earlier generations untouched
    assert plans.id_generation("gen2_dddddd_o0001") == 2
    assert plans.id_generation("gen2_o0001") is None and plans.id_generation("chair_0000") is None


def test_a_crash_while_moving_leaves_whole_folders_and_the_next_run_finishes(tmp_path,
                                                                             monkeypatch):
    import os

    from fame.atomic import write_json
    from fame.evolution import plans

    root = tmp_path / "results"
    for n, tag in ((2, "bbbbbb"), (3, "cccccc")):
        plans.adopt(root / f"gen{n}", n, tag, tag * 2)
        write_json(root / f"gen{n}" / "records" / f"gen{n}_{tag}_o0000.json", {})
    real, calls = os.replace, []

    def dying(src, dst):  # the process dies after the first folder moved
        calls.append(src)
        if len(calls) > 1:
            raise KeyboardInterrupt
        return real(src, dst)
    monkeypatch.setattr(os, "replace", dying)
    with pytest.raises(KeyboardInterrupt):
        plans.adopt(root / "gen2", 2, "dddddd", "dddddd" * 2)
    monkeypatch.setattr(os, "replace", real)
    # generation 3 (the later one) went first; generation 2 still holds its old plan, whole
    assert not (root / "gen3").exists()
    assert plans.marker(root / "gen2")["tag"] == "bbbbbb"
    assert (root / "gen2" / "records" / "gen2_bbbbbb_o0000.json").is_file()
    assert plans.adopt(root / "gen2", 2, "dddddd", "dddddd" * 2) == ["gen2"]
    assert sorted(p.name for p in (root / "gen2").iterdir()) == ["plan.json"]


def test_a_tag_that_names_another_plan_in_the_folder_is_lengthened(tmp_path):
    from fame.evolution import plans

    gen = tmp_path / "gen2"
    digest = "ab" * 32
    assert plans.choose_tag(digest, gen) == "ababab"
    plans.adopt(gen, 2, "ababab", "ab" * 30 + "cdcd")  # another plan with the same short tag
    assert plans.choose_tag(digest, gen) == "abababababab"
    assert plans.id_generation(plans.offspring_id(2, "abababababab", 3)) == 2


def test_offspring_carry_labels_and_sources_of_their_parents(population):
    data, shapes = X.plan(population, 1, [], 20, 0, 14, params=PARAMS)
    for cid, shape in shapes.items():
        lineage = shape.lineage
        assert lineage["generation"] == 1 and lineage["parents"][0] in population
        given = {p: population[p].shape for p in lineage["parents"]}
        for part in shape.parts:
            src = part.meta["source"]
            original = given[src["shape"]].part(src["part"])
            assert part.label == original.label and part.name == original.name
        owned = sorted(k for ps in lineage["parent_parts"].values() for k in ps)
        assert owned == sorted(shape.part_ids)


def test_replay_rebuilds_the_planned_offspring_exactly(population):
    data, shapes = X.plan(population, 1, [], 12, 3, 14, params=PARAMS)
    for c in data["candidates"]:
        if c["status"] != "composed":
            continue
        again = X.replay(c, population, 1)
        np.testing.assert_array_equal(again.vertices, shapes[c["id"]].vertices)
        assert again.to_json() == shapes[c["id"]].to_json()


def test_deletions_remove_an_allowed_group_and_replay_exactly(population):
    """The null group on the partner's side: the offspring is its target less one group."""
    required = ["sitting"]
    plain = X.moves(population, required)
    with_deletions = X.moves(population, required, deletions=True)
    deleted = [m for m in with_deletions if m["operation"] == "deletion"]
    assert not [m for m in plain if m["operation"] == "deletion"]
    assert len(with_deletions) == len(plain) + len(deleted) and deleted
    assert all(m["incoming"] == [] for m in deleted)
    made = {}
    for k, move in enumerate(deleted):
        cid = f"gen1_test_o{k:04d}"
        builder = X.build(move, cid, population, required, np.random.default_rng(k), [], 1)
        shape, target = builder.shape, population[move["target"]].shape
        shape.lineage = builder.lineage(1, population)
        assert set(shape.part_ids) == set(target.part_ids) - set(move["outgoing"])
        assert shape.lineage["parents"][0] == move["target"]
        assert "sitting" in labels_of(shape)
        assert all(p.meta["source"]["shape"] for p in shape.parts)
        entry = {"id": cid, "target": move["target"], "steps": shape.lineage["steps"]}
        assert X.replay(entry, population, 1).to_json() == shape.to_json()
        made.setdefault((move["target"], tuple(move["outgoing"])), []).append(signature(shape))
    # the same deletion drawn for two partners is one offspring (the plan drops the second
    # as a duplicate, by its signature)
    repeated = [sigs for sigs in made.values() if len(sigs) > 1]
    assert repeated and all(len(set(sigs)) == 1 for sigs in repeated)


def test_constrained_plan_adds_missing_labels_to_every_offspring(population):
    required = ["grasping", "placement"]
    assert not set(required) <= labels_of(population["chair_0000"].shape)
    data, shapes = X.plan(population, 1, required, 48, 0, 14, params=PARAMS, sense=False)
    assert len(shapes) >= 15
    from_chair = [s for s in shapes.values() if s.lineage["parents"][0] == "chair_0000"]
    assert from_chair
    for shape in shapes.values():
        assert set(required) <= labels_of(shape), shape.id
    for c in data["candidates"]:
        for step in c["steps"]:
            assert step["operation"] in ("exchange", "insertion")
            if step["outgoing"]:  # an exchanged group never carries a required label
                target = population[c["target"]].shape
                gone = {target.part(p).label for p in step["outgoing"]
                        if p in target.part_ids}
                assert not gone & set(required)


def test_constraints_no_shape_can_meet_give_an_empty_generation(population):
    data, shapes = X.plan(population, 1, ["rocking"], 30, 0, 14, params=PARAMS)
    assert shapes == {} and data["candidates"] == []
    assert "rocking" in data["message"] and "empty" in data["message"]


def test_duplicates_of_the_population_are_dropped():
    a = member("chair_0000")
    copy = member("chair_0000")
    copy.shape.id = "chair_copy"
    for p in copy.shape.parts:  # made of chair_0000's own parts
        p.meta["source"] = {"shape": "chair_0000", "part": p.id, "symmetry": p.symmetry}
    copy.groups = [Group("chair_copy", g.parts, g.labels, g.kind) for g in a.groups]
    population = {"chair_0000": a, "chair_copy": copy}
    data, _ = X.plan(population, 1, [], 10_000, 0, 14, params=PARAMS)
    reasons = [c["reason"] for c in data["candidates"] if c["status"] == "dropped"]
    assert any(r.startswith(("duplicate of chair_0000", "duplicate of chair_copy")) for r in reasons)
    assert signature(a.shape) == signature(copy.shape)


def test_a_taken_place_is_found():
    chair = generate("chair", 2, 0)
    seat = chair.subset([0]).vertices
    assert X.occupying_part(chair, seat) == 0
    above = seat + np.array([0, 0, 5.0])
    assert X.occupying_part(chair, above) is None


def test_symmetry_breaking_counts_partial_symmetry_groups(population):
    data, shapes = X.plan(population, 1, [], 60, 0, 14, params=PARAMS, sense=False)
    parents = {sid: m.shape.to_json() for sid, m in population.items()}
    flags = {cid: breaks_symmetry(s.to_json(), parents) for cid, s in shapes.items()}
    assert any(flags.values()) and not all(flags.values())
    for cid, broken in flags.items():
        steps = shapes[cid].lineage["steps"]
        single = any(len(s["outgoing"] or []) == 1 and
                     population[data_target(data, cid)].shape.part(s["outgoing"][0]).symmetry
                     for s in steps[:1])
        if single:
            assert broken, cid


def data_target(data, cid):
    return next(c["target"] for c in data["candidates"] if c["id"] == cid)


def test_constraint_schedule():
    assert constraints_schedule([], 3) == [[], [], []]
    assert constraints_schedule(["rolling", "sitting"], 2) == [["rolling", "sitting"]] * 2
    assert constraints_schedule([["placement"], []], 3) == [["placement"], [], []]
    with pytest.raises(FameError, match="unknown labels"):
        constraints_schedule(["flying"], 2)
    with pytest.raises(FameError, match="3 constraint lists for 2"):
        constraints_schedule([[], [], []], 2)


def test_selection_files_are_checked(tmp_path):
    f = tmp_path / "gen1.txt"
    f.write_text("gen1_0a0b0c_o0003\n# a comment\ngen1_0a0b0c_o0007  # why\n\n")
    assert read_selection(f, 1) == ["gen1_0a0b0c_o0003", "gen1_0a0b0c_o0007"]
    with pytest.raises(FameError, match="not a shape of generation 2"):
        read_selection(f, 2)
    with pytest.raises(FameError, match="no offspring 'gen1_0a0b0c_o0007'"):
        read_selection(f, 1, known={"gen1_0a0b0c_o0003"})
    assert stale_pick(f, 1, "0a0b0c") is None and stale_pick(f, 1, "ffffff") == "0a0b0c"
    f.write_text("gen1_0a0b0c_o0003\ngen1_0a0b0c_o0003\n")
    with pytest.raises(FameError, match="named twice"):
        read_selection(f, 1)
    f.write_text("gen1_o0003\n")  # an id without its plan tag
    with pytest.raises(FameError, match="not a shape of generation 1"):
        read_selection(f, 1)
    f.write_text("\n# nothing\n")
    with pytest.raises(FameError, match="names no shape"):
        read_selection(f, 1)


def test_constraints_files_are_checked_and_written_whole(tmp_path):
    f = write_constraints(3, ["support", "sitting", "support"], tmp_path)
    assert f == tmp_path / "gen3.constraints.txt"
    assert read_constraints(f) == ["sitting", "support"]
    assert read_constraints(write_constraints(2, [], tmp_path)) == []  # unconstrained
    with pytest.raises(FameError, match="generations 1 and later"):
        write_constraints(0, ["sitting"], tmp_path)
    with pytest.raises(FameError, match="unknown label 'flying'"):
        write_constraints(3, ["sitting", "flying"], tmp_path)
    assert read_constraints(f) == ["sitting", "support"]  # a refused write leaves it as it was
    f.write_text("sitting\nflying  # no such label\n")
    with pytest.raises(FameError, match=r"gen3.constraints.txt.*line 2.*unknown label 'flying'"):
        read_constraints(f)
    with pytest.raises(FameError, match="unknown label 'flying'"):
        check_selections(tmp_path, 1, [])  # the workflow's check, before any work


def test_reason_kinds():
    assert reason_kind("duplicate of gen1_o0002 (same parts)") == "duplicate"
    assert reason_kind("unstable: the centre") == "unstable"
    assert reason_kind("cannot add missing label rolling (x)") == "label_not_added"
    assert reason_kind("no function: nothing is left but support parts") == "no_function"
    assert reason_kind("too low: it stands 0.08 m high") == "too_low"
    assert reason_kind("something else") == "other"


def test_a_reason_naming_a_shape_not_kept_follows_the_chain_to_one_kept():
    from fame.evolution.generation import name_kept_twins, reason_kind

    far = ": its surface lies 0.80% of its box diagonal from a candidate's composed before it"
    cands = [
        {"id": "a", "status": "ranked", "reason": None},
        {"id": "b", "status": "not_diverse", "clone_of": "a",
         "reason": "clone of a, which ranks higher: their surfaces lie 0.5% apart"},
        {"id": "c", "status": "dropped", "reason": "clone of b" + far},  # b is a clone of a
        {"id": "d", "status": "dropped", "reason": "duplicate of c (same parts)"},  # c of b of a
        {"id": "e", "status": "dropped", "reason": "unstable: the centre of mass"},
        {"id": "f", "status": "dropped", "reason": "clone of e" + far},  # e was never kept
        {"id": "g", "status": "dropped", "reason": "clone of chair_0000" + far},  # a parent
        {"id": "h", "status": "not_diverse", "reason": None},  # left out by diversity alone
        {"id": "i", "status": "dropped", "reason": "clone of h" + far},
        {"id": "j", "status": "not_diverse", "clone_of": "h", "reason": "clone of h, which..."},
        {"id": "k", "status": "dropped", "reason": "clone of j" + far},
        {"id": "l", "status": "dropped", "reason": "room blocked: a board over the seat"},
        {"id": "m", "status": "dropped", "reason": "duplicate of l (same parts)"},
    ]
    before = {c["id"]: c["reason"] for c in cands}
    name_kept_twins(cands)
    after = {c["id"]: c["reason"] for c in cands}
    assert after["c"] == before["c"] + ("; b was not kept either (it repeats a), so this one "
                                        "repeats a, which is ranked")
    assert after["d"] == before["d"] + ("; c was not kept either (it repeats b, b repeats a), "
                                        "so this one repeats a, which is ranked")
    assert after["f"] == before["f"] + ("; e was not kept either (it was dropped: unstable), so "
                                        "no shape this one repeats was kept")
    assert after["k"].endswith("; j was not kept either (it repeats h), so this one repeats h, "
                               "a valid offspring the diversity selection left out")
    assert after["m"].endswith("(it was dropped: room blocked), so no shape this one repeats "
                               "was kept")
    for same in "abeghijl":  # kept, set aside as a clone of a kept shape, or naming one kept
        assert after[same] == before[same]
    assert [reason_kind(after[k]) for k in "cdf"] == ["clone", "duplicate", "clone"]


def test_an_offspring_lying_on_the_floor_is_too_low(population):
    from fame.evolution.offspring import LOW_SHARE, lowest_parent, too_low
    from fame.geometry.shape import Shape

    desk = population["desk_0007"].shape
    top = max(desk.parts, key=lambda p: desk.part_mesh(p.id).bounds[1][2])
    board = Shape.from_part_meshes("board", ["desk"], [top], [desk.part_mesh(top.id)])
    board.lineage = {"parents": ["desk_0007", "chair_0000"]}
    why = too_low(board, lowest_parent(board, population))  # the desk's top alone, on the floor
    assert why.startswith("too low:") and reason_kind(why) == "too_low"
    assert f"{LOW_SHARE:.0%}" in why
    whole = copy.copy(desk)
    whole.lineage = {"parents": ["desk_0007", "chair_0000"]}
    assert too_low(whole, lowest_parent(whole, population)) is None


def test_the_ranking_gives_the_best_of_each_category_first():
    ranked = [{"id": "a", "category": "cart"}, {"id": "b", "category": "cart"},
              {"id": "c", "category": "shelf"}, {"id": "d", "category": "cart"},
              {"id": "e", "category": "chair"}]
    assert varied_best(ranked, 3) == ["a", "c", "e"]
    assert varied_best(ranked, 4) == ["a", "c", "e", "b"]
    assert varied_best(ranked[:2], 4) == ["a", "b"]


def test_the_checks_of_the_config_are_refused_out_of_range_with_the_key():
    from fame.geometry.placement import BOUNDS
    from fame.evolution.settings import evolution_checks

    default = evolution_checks(None)
    assert default["bounds"] == BOUNDS and default["interpenetration"] == 0.25
    mine = evolution_checks({"scale_range": [0.6, 1.5], "max_aspect": 2, "interpenetration": 0})
    assert mine["bounds"].scale == (0.6, 1.5) and mine["bounds"].aspect == 2.0
    for bad, key in (({"scale_range": [1.2, 2]}, "scale_range"),
                     ({"scale_range": [0.5]}, "scale_range"),
                     ({"scale_range": [0, 2]}, "scale_range"),
                     ({"max_aspect": 0.5}, "max_aspect"),
                     ({"interpenetration": -0.1}, "interpenetration"),
                     ({"interpenetration": True}, "interpenetration"),
                     ({"overlap": 0.2}, "unknown keys")):
        with pytest.raises(FameError, match=key) as info:
            evolution_checks(bad)
        assert "evolution/checks" in str(info.value)


def test_a_plan_records_its_bounds_and_its_replay_keeps_them(population):
    from fame.geometry.placement import Bounds, in_bounds

    tight = Bounds((0.8, 1.25), 1.5)
    data, shapes = X.plan(population, 1, [], 8, 0, 14, params=PARAMS, bounds=tight,
                          interpenetration=0.1)
    assert data["bounds"] == {"scale": [0.8, 1.25], "aspect": 1.5}
    assert data["interpenetration"] == 0.1 and X.plan_bounds(data) == tight
    loose, _ = X.plan(population, 1, [], 8, 0, 14, params=PARAMS)
    assert loose["tag"] != data["tag"]  # other bounds, another plan
    for c in data["candidates"]:
        if c["status"] != "composed":
            continue
        shape = X.replay(c, population, 1, X.plan_bounds(data))
        assert shape.to_json() == shapes[c["id"]].to_json()
        for part in shape.parts:
            if "scale" in part.meta:
                assert in_bounds(part.meta["scale"], [np.ones(3)], tight), part.meta
