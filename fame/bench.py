"""Benchmarks of real work, printing medians of repeated runs as JSON."""

from __future__ import annotations

import statistics
import tempfile
import time


def median_seconds(fn, repeats: int) -> float:
    """Median wall time of ``repeats`` calls of ``fn`` (after one warm-up call)."""
    fn()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return round(statistics.median(times), 4)


def chair_with_parts(n_parts: int = 10, seed: int = 0):
    """The first library chair (by index) with ``n_parts`` parts, else the closest."""
    from .library import generate

    best = None
    for i in range(200):
        shape = generate("chair", seed, i)
        if len(shape.parts) == n_parts:
            return shape
        if best is None or abs(len(shape.parts) - n_parts) < abs(len(best.parts) - n_parts):
            best = shape
    return best


def largest_ikea_bookcase():
    """The IKEA bookcase with the most faces, imported to a temporary folder, or ``None``."""
    import json

    from .importer import import_shape
    from .datasets import ikea_models
    from .shape import load_shape

    models = [m for m in ikea_models()
              if json.loads((m / "manifest.json").read_text()).get("category") == "bookcase"]
    if not models:
        return None

    def faces(model):
        manifest = json.loads((model / "manifest.json").read_text())
        return sum(p.get("n_faces", 0) for p in manifest["parts"])

    model = max(models, key=faces)
    with tempfile.TemporaryDirectory() as tmp:
        return load_shape(import_shape(model, tmp))


def bench_preprocess(repeats: int = 5) -> dict:
    """Seconds of sampling + contacts + part groups (default parameters).

    Returns
    -------
    dict
        ``chair_10part_s`` for a 10-part library chair and ``ikea_bookcase_s``
        for the largest IKEA bookcase (``None`` without real data), medians.
    """
    from .preprocess import PreprocessParams, preprocess_shape

    params = PreprocessParams()
    chair = chair_with_parts(10)
    out = {"chair_10part_s": median_seconds(lambda: preprocess_shape(chair, params), repeats),
           "chair_parts": len(chair.parts), "chair_id": chair.id}
    bookcase = largest_ikea_bookcase()
    if bookcase is None:
        out.update(ikea_bookcase_s=None)
    else:
        out.update(ikea_bookcase_s=median_seconds(lambda: preprocess_shape(bookcase, params), repeats),
                   ikea_bookcase_id=bookcase.id, ikea_bookcase_parts=len(bookcase.parts),
                   ikea_bookcase_faces=int(len(bookcase.faces)))
    out["repeats"] = repeats
    return out


def run(what: str, repeats: int = 5) -> dict:
    """Run the benchmark ``what``."""
    return {"preprocess": bench_preprocess, "score": bench_score,
            "matching": bench_matching}[what](repeats)


def bench_score(repeats: int = 5, models_dir="results/models") -> dict:
    """Milliseconds to score a 2048-point shape (and a partial shape) with the models.

    Returns
    -------
    dict
        ``one_category_ms`` (median over categories and repeats, whole and
        partial shapes) and ``all_categories_ms`` (all models on one shape).
    """
    from .functionality.properties import ShapeProperties
    from .functionality.scoring import load_models
    from .library import generate

    models = load_models(models_dir)
    shape = generate("chair", 1, 0)
    props = ShapeProperties.of_shape(shape)
    partial = shape.part_ids[: max(2, len(shape.part_ids) // 2)]
    one = []
    for parts in (None, partial):
        mask, feats = props.features(parts)
        pts = props.points[mask]
        for m in models.values():
            one.append(median_seconds(lambda: m.evaluate(feats, pts), repeats))

    def all_categories():
        mask, feats = props.features()
        for m in models.values():
            m.evaluate(feats, props.points[mask])

    return {"one_category_ms": round(statistics.median(one) * 1000, 2),
            "one_category_max_ms": round(max(one) * 1000, 2),
            "all_categories_ms": round(median_seconds(all_categories, repeats) * 1000, 2),
            "categories": len(models), "points": int(len(props.points)), "repeats": repeats}


def bench_matching(repeats: int = 5, models_dir="results/models", recipes="data/hybrids.yaml",
                   parents="data/parents") -> dict:
    """The partial-matching experiment (:mod:`fame.functionality.experiment`) as a benchmark.

    Returns
    -------
    dict
        ``shapes`` (per hybrid and search: s_p, s_m, seconds as medians of
        ``repeats`` runs, evaluations, best partial shapes) and ``summary``
        (the targets, measured).
    """
    from .functionality import experiment
    from .functionality.scoring import load_models
    from .preprocess import PreprocessParams

    models = load_models(models_dir)
    hybrids = experiment.make_hybrids(experiment.load_recipes(recipes), parents)
    return experiment.run(hybrids, models, PreprocessParams(), repeats)
