"""The learned recognition route: shape proportions, learning the weights, choosing the
penalty, reading and installing a stacker, and naming an import with it."""

from __future__ import annotations

import numpy as np
import pytest

from fame.errors import FameError
from fame.functionality import stacking

CATS = ["chair", "shelf", "table"]


def _box_points(size, n=600, seed=0):
    """Points and normals on the surface of an axis-aligned box of ``size`` (one part)."""
    rng = np.random.default_rng(seed)
    size = np.asarray(size, float)
    pts, nrm = [], []
    for axis in range(3):
        for sign in (0, 1):
            p = rng.random((n // 6, 3)) * size
            p[:, axis] = sign * size[axis]
            v = np.zeros((n // 6, 3))
            v[:, axis] = 1 if sign else -1
            pts.append(p)
            nrm.append(v)
    pts, nrm = np.concatenate(pts), np.concatenate(nrm)
    return pts, nrm, np.zeros(len(pts), int)


def test_proportions_see_height_and_footprint_and_ignore_place_and_size():
    tall = stacking.proportions(*_box_points([0.3, 0.2, 1.0]))
    flat = stacking.proportions(*_box_points([1.0, 0.6, 0.2]))
    assert len(tall) == len(flat) == len(stacking.PROPORTIONS)
    names = list(stacking.PROPORTIONS)
    assert tall[names.index("height")] == pytest.approx(1.0)
    assert flat[names.index("height")] == pytest.approx(0.2)
    assert flat[names.index("footprint_aspect")] == pytest.approx(0.6)
    # a box's horizontal faces lie at its bottom and its top eighth only
    up = [flat[names.index(f"up_faces_{i}")] for i in range(8)]
    assert up[0] > 0 and up[7] > 0 and sum(up[1:7]) == 0
    pts, nrm, part = _box_points([1.0, 0.6, 0.2])
    moved = stacking.proportions(pts * 3.0 + [5, -2, 7], nrm, part)
    assert moved == pytest.approx(flat, abs=1e-4)


def _rows(n, seed, informative="proportions", categories=CATS):
    """Synthetic rows: the true category shows in the proportions (uninformative scores)
    or in the scores and the neighbours (uninformative proportions)."""
    rng = np.random.default_rng(seed)
    p = len(stacking.PROPORTIONS)
    rows = []
    for i in range(n):
        c = categories[i % len(categories)]
        props = np.zeros(p)
        props[:4] = rng.normal(0, 0.3, 4)  # one feature tells, three are noise
        scores = {d: float(rng.random()) for d in CATS + ["cart"]}
        near = list(rng.choice(CATS + ["cart"], 9))
        if informative == "proportions":
            props[0] += 1.5 * categories.index(c)
        else:
            scores[c] += 0.6
            near = [c] * 6 + near[:3]
        rows.append({"source": "a" if i % 3 else "b", "group": f"g{i}", "category": c,
                     "scores": scores, "neighbours": near, "proportions": list(props)})
    return rows


def test_the_route_learns_what_the_proportions_say():
    stacker = stacking.fit(_rows(120, 0), CATS + ["cart"], 1.0)
    held = _rows(60, 1)
    assert np.mean([stacking.name(stacker, r) == r["category"] for r in held]) > 0.9
    # the scores carry nothing here: naming by them alone is near chance
    by_scores = [max(r["scores"], key=r["scores"].get) == r["category"] for r in held]
    assert np.mean(by_scores) < 0.5


def test_a_category_no_training_row_shows_is_still_named_by_its_scores_and_neighbours():
    stacker = stacking.fit(_rows(120, 0, "scores", ["chair", "table"]), CATS + ["cart"], 3.0)
    assert stacker["score_weight"] > 0 and stacker["vote_weight"] > 0
    shelf = {"scores": {"chair": 0.2, "table": 0.3, "shelf": 0.95, "cart": 0.1},
             "neighbours": ["shelf"] * 9, "proportions": [0.0] * len(stacking.PROPORTIONS)}
    assert stacking.name(stacker, shelf) == "shelf"


def test_the_penalty_is_chosen_by_grouped_cross_validation_and_every_one_is_reported():
    rows = _rows(90, 2)
    for i, r in enumerate(rows):
        r["fold"] = (i // 3) % 3
    stacker, tried = stacking.choose(rows, CATS, group="fold", lambdas=(1.0, 1000.0))
    assert set(tried) == {"1.0", "1000.0"}
    assert tried["1.0"] > tried["1000.0"]  # a huge penalty flattens what the proportions say
    assert stacker["lambda"] == 1.0 and stacker["categories"] == CATS
    _, by_group = stacking.choose(rows, CATS, lambdas=(1.0,))  # folds by the rows' groups
    assert 0.0 <= by_group["1.0"] <= 1.0


def test_a_stacker_round_trips_and_a_broken_one_is_one_clear_error(tmp_path):
    stacker = stacking.fit(_rows(60, 0), CATS, 1.0)
    stacking.save(tmp_path / "s.json", stacker)
    again = stacking.load(tmp_path / "s.json")
    row = _rows(3, 5)[0]
    assert stacking.logits(again, row) == pytest.approx(stacking.logits(stacker, row))
    with pytest.raises(FameError, match=r"s.json.*does not name \['cart'\]"):
        stacking.install(tmp_path / "s.json", tmp_path / "t.json", CATS + ["cart"])
    assert not (tmp_path / "t.json").exists()
    # kept to fewer categories, the shared weights stay and the others' logits are the same
    two = stacking.install(tmp_path / "s.json", tmp_path / "t.json", ["table", "chair"])
    assert two["categories"] == ["chair", "table"] and stacking.load(tmp_path / "t.json") == two
    full = stacking.logits(stacker, row)
    assert stacking.logits(two, row) == pytest.approx({c: full[c] for c in ("chair", "table")})
    (tmp_path / "bad.json").write_text('{"categories": ["chair"]}')
    with pytest.raises(FameError, match="bad.json.*no mean"):
        stacking.load(tmp_path / "bad.json")
    again["weights"] = again["weights"][:-1]
    stacking.save(tmp_path / "short.json", again)
    with pytest.raises(FameError, match="weights of shape"):
        stacking.load(tmp_path / "short.json")
    with pytest.raises(FameError, match="missing.json"):
        stacking.load(tmp_path / "missing.json")


def test_the_shipped_stacker_reads_and_names_every_category():
    from fame.vocab import CATEGORIES

    shipped = stacking.load(stacking.SHIPPED)
    assert shipped["categories"] == sorted(CATEGORIES)
    assert shipped["score_weight"] > 0 and shipped["vote_weight"] > 0


def test_an_import_named_by_the_learned_route_says_so(trained, tmp_path):
    from fame.views import lfd
    from fame.functionality.predict import predict_category
    from fame.functionality.stacking import proportions
    from fame.library import generate

    bank = (np.stack([lfd.descriptor(s) for s, _, _ in trained["items"]]),
            [s.categories[0] for s, _, _ in trained["items"]])
    models = trained["models"]
    rows = []
    for s, cloud, _ in trained["items"]:
        scores = predict_category(s, models)["scores"]
        rows.append({"source": "library", "category": s.categories[0], "scores": scores,
                     "neighbours": [s.categories[0]] * 9,
                     "proportions": proportions(cloud.points, cloud.normals, cloud.part)})
    stacker = stacking.fit(rows, sorted(models), 1.0)
    shape = generate("cart", 1, 0)  # a held-out cart
    shape.categories = []
    guess = predict_category(shape, models, bank, stacker=stacker)
    assert guess["route"] == {"learned": True, "lambda": 1.0}
    assert len(guess["neighbours"]) == 9 and len(guess["proportions"]) == \
        len(stacking.PROPORTIONS)
    assert guess["category"] == "cart" and guess["margin"] > 0
