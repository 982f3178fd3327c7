"""Benchmarks of real work, printing medians of repeated runs as JSON."""

from __future__ import annotations

import statistics
import sys
import tempfile
import time
from pathlib import Path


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
    from .geometry.shape import load_shape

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
    from .geometry.preprocess import PreprocessParams, preprocess_shape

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


def run(what: str, repeats: int = 5, count: int = 30, multifunctional: bool = False,
        results: str = "results", generation: int | None = None, real: bool = False) -> dict:
    """Run the benchmark ``what`` (``count``, ``multifunctional``: of the ``offspring`` one;
    ``results``: of the ``studio`` and ``export`` ones; ``generation``: of the ``studio`` one;
    ``real``: of the ``training`` and ``score`` ones, with real training shapes)."""
    if what == "studio":
        from .studio.browser import bench_studio

        return bench_studio(results, generation, repeats)
    if what == "offspring":
        return bench_offspring(count, multifunctional=multifunctional)
    if what == "evolved-searches":
        from .evolution.searches import evolved_searches

        return evolved_searches(log=lambda line: print(line, file=sys.stderr))
    if what == "evolution":
        from .evolution.benchmark import bench_evolution

        return bench_evolution(repeats=repeats)
    if what == "training":
        return bench_training(repeats, real=real)
    if what == "score":
        return bench_score(repeats, "results/models_real" if real else "results/models")
    if what == "segment":
        return bench_segment(repeats)
    if what == "export":
        return bench_export(results, repeats)
    return {"preprocess": bench_preprocess, "score": bench_score,
            "matching": bench_matching, "lfd": bench_lfd}[what](repeats)


def bench_export(results: str = "results", repeats: int = 5, shown: int = 24) -> dict:
    """Seconds to export the first ``shown`` shapes of ``RESULTS/evolved/ranked.json`` (the
    evolved gallery's) to GLB, into a temporary folder: reading each shape and writing it.

    Returns
    -------
    dict
        ``total_s`` (the median of ``repeats`` runs, after a warm-up), ``per_shape_s``,
        ``shapes``, ``parts``, ``faces`` and ``bytes`` (of one run's GLBs).

    Raises
    ------
    FameError
        Where the results hold no evolved union, or a ranked shape is missing.
    """
    from .errors import FameError
    from .evolution.offspring import paths
    from .geometry.export import export_shape
    from .geometry.shape import load_shape
    from .schemas import read_json

    ranked = Path(results) / "evolved" / "ranked.json"
    if not ranked.is_file():
        raise FameError("no evolved union here: run the workflow first", ranked)
    entries = read_json(ranked, "ranked")["shapes"][:shown]
    sources = [paths(Path(results) / f"gen{e['generation']}", e["id"])["shape"] for e in entries]
    missing = [p for p in sources if not p.is_file()]
    if missing:
        raise FameError(f"{missing[0].stem} is ranked but its shape is missing", ranked)
    figures = {}
    with tempfile.TemporaryDirectory() as tmp:
        def export_all():
            parts = faces = size = 0
            for source in sources:
                shape = load_shape(source)
                (target,) = export_shape(shape, Path(tmp) / f"{shape.id}.glb", source)
                parts, faces = parts + len(shape.parts), faces + len(shape.faces)
                size += target.stat().st_size
            figures.update(parts=parts, faces=faces, bytes=size)

        total = median_seconds(export_all, repeats)
    return {"total_s": total, "per_shape_s": round(total / max(len(sources), 1), 4),
            "shapes": len(sources), **figures, "results": str(results), "repeats": repeats}


def _train_one(job):
    """One model job of the workflow (``scripts/model.py``): read the examples (the library's,
    and the prepared real sets' where given), learn the model."""
    import time

    from .functionality.train import load_examples, train_category

    category, dirs, real = job
    start = time.perf_counter()
    examples = load_examples(*dirs)
    if real:
        from .functionality.realcv import REAL_PER_CATEGORY
        from .functionality.realtrain import real_training_examples

        examples += real_training_examples(real, REAL_PER_CATEGORY)
    train_category(category, examples)
    return category, len(examples), time.perf_counter() - start


def bench_training(repeats: int = 1, results="results", config="config.yaml",
                   workers: int = 2, real: bool = False) -> dict:
    """Seconds to learn every category model from the library the workflow built.

    Each category is one job, as in the workflow (read the training examples,
    learn the model), run on ``workers`` single-threaded processes like
    ``snakemake --cores 2`` (:func:`fame.parallel.job_pool`). With ``real``, the
    jobs of ``rule model_real``: the real sets prepared in ``results/real_shapes``
    too (at most :data:`~fame.functionality.realcv.REAL_PER_CATEGORY` real shapes a
    category, the default of ``models.real``).

    Returns
    -------
    dict
        ``wall_s`` (median over repeats), ``job_s`` (each category's median),
        ``examples`` and ``workers``.
    """
    import time

    import yaml

    from .errors import FameError
    from .parallel import job_pool
    from .vocab import CATEGORIES

    kinds = yaml.safe_load(Path(config).read_text())["library"]["kinds"]
    dirs = tuple([f"{results}/{stage}/{k}" for k in kinds]
                 for stage in ("library", "preprocess/library", "scenes"))
    missing = [d for group in dirs for d in group if not Path(d).is_dir()]
    if missing:
        raise FameError("the library is not built (run snakemake first)", missing[0])
    sets = sorted(str(p) for p in Path(results, "real_shapes").glob("*")
                  if (p / "report.json").is_file()) if real else []
    if real and not sets:
        raise FameError("no real sets prepared (run the workflow with models.real.sets first)",
                        Path(results, "real_shapes"))
    jobs = [(c, dirs, sets) for c in CATEGORIES if c in kinds]
    walls, per_job, examples = [], {}, 0
    for _ in range(repeats):
        start = time.perf_counter()
        with job_pool(workers) as pool:
            for category, examples, seconds in pool.map(_train_one, jobs):
                per_job.setdefault(category, []).append(seconds)
        walls.append(time.perf_counter() - start)
    return {"wall_s": round(statistics.median(walls), 1), "repeats": repeats, "workers": workers,
            "examples": examples, "real_sets": [Path(s).name for s in sets],
            "job_s": {c: round(statistics.median(v), 1) for c, v in per_job.items()}}


def bench_segment(repeats: int = 3, shapes: int = 1000,
                  model="results/augment/library/chair/augmented.pt",
                  library="results/library/chair") -> dict:
    """Seconds for ``fame segment`` on ``shapes`` shapes of 2048 points (CPU unless a GPU is
    present): reading the set, normalising, predicting and writing the predictions.

    The set is the library's chairs sampled again and again with new seeds
    until it has ``shapes`` shapes; the model is the experiment's augmented
    chair model of the library standard set (``snakemake augment`` makes it).
    """
    import numpy as np

    from .augment.clouds import cloud_set, write_set
    from .augment.pointnet import device_of
    from .augment.segment import segment_file
    from .errors import FameError
    from .views.render import shape_files
    from .geometry.shape import load_shape

    if not Path(model).is_file():
        raise FameError("no model to benchmark (run snakemake augment first)", model)
    base = [load_shape(f) for f in shape_files(library)]
    rounds = -(-shapes // len(base))
    parts = [cloud_set(base, "chair", 2048, seed=k * len(base)) for k in range(rounds)]
    data = {k: np.concatenate([p[k] for p in parts])[:shapes] for k in ("points", "labels")}
    data.update(label_names=parts[0]["label_names"], category=parts[0]["category"],
                shape_ids=np.array([f"s{i:05d}" for i in range(shapes)]))
    times, result = [], None
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench.npz"
        write_set(data, path, h5=False)
        for _ in range(repeats):
            start = time.perf_counter()
            result = segment_file(model, path)
            times.append(time.perf_counter() - start)
    return {"segment_s": round(statistics.median(times), 2), "predict_s": result["seconds"],
            "shapes": shapes, "points": 2048, "repeats": repeats,
            "accuracy_on_library_chairs": result["accuracy"],
            "device": device_of()}


def bench_score(repeats: int = 5, models_dir="results/models") -> dict:
    """Milliseconds to score a 2048-point shape (and a partial shape) with the models.

    Returns
    -------
    dict
        ``one_category_ms`` (median over categories and repeats, whole and
        partial shapes), ``all_categories_ms`` (all models on one shape, one
        after the other) and ``all_categories_together_ms`` (all models refined
        together in a :class:`~fame.functionality.bank.ModelBank`, as partial
        matching does).
    """
    from .functionality.bank import ModelBank
    from .functionality.model import prepare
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

    bank = ModelBank(list(models.values()))

    def all_categories_together():
        mask, feats = props.features()
        bank.evaluate(prepare(feats, props.points[mask]))

    return {"one_category_ms": round(statistics.median(one) * 1000, 2),
            "one_category_max_ms": round(max(one) * 1000, 2),
            "all_categories_ms": round(median_seconds(all_categories, repeats) * 1000, 2),
            "all_categories_together_ms": round(
                median_seconds(all_categories_together, repeats) * 1000, 2),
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
    from .geometry.preprocess import PreprocessParams

    models = load_models(models_dir)
    hybrids = experiment.make_hybrids(experiment.load_recipes(recipes), parents)
    return experiment.run(hybrids, models, PreprocessParams(), repeats)


def bench_offspring(count: int = 30, models_dir="results/models", parents="data/parents",
                    seed: int = 0, multifunctional: bool = False) -> dict:
    """The searches on ``count`` random part group exchange offspring of the default parents.

    See :func:`fame.functionality.experiment.offspring_benchmark`: each search
    runs once per child (seconds are single runs, their median is reported).
    """
    from .functionality import experiment
    from .functionality.scoring import load_models
    from .geometry.preprocess import PreprocessParams
    from .geometry.shape import load_shape

    shapes = {p.stem: load_shape(p) for p in sorted(Path(parents).glob("*.json"))}
    return experiment.offspring_benchmark(shapes, load_models(models_dir), PreprocessParams(),
                                          count, seed, log=lambda m: print(m, file=sys.stderr),
                                          multifunctional=multifunctional)


def dense_shape(faces: int = 20_000):
    """A library stroller with its largest triangles split until it has ``faces`` faces."""
    import numpy as np
    import trimesh.remesh

    from .library import generate
    from .geometry.shape import Shape

    base = generate("stroller", 0, 0)
    v, f, fpart = base.vertices, base.faces, base.face_part
    while len(f) < faces:
        tri = v[f]
        areas = np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
        split = np.zeros(len(f), dtype=bool)
        split[np.argsort(-areas)[: -(-(faces - len(f)) // 3)]] = True
        v, f = trimesh.remesh.subdivide(v, f, face_index=np.nonzero(split)[0])
        fpart = np.concatenate([fpart[~split], np.repeat(fpart[split], 4)])  # trimesh's face order
    return Shape(f"{base.id}_dense", list(base.categories), list(base.parts), v, f, fpart)


def turned(shape, angle: float):
    """A copy of ``shape`` turned by ``angle`` radians about the vertical axis."""
    from dataclasses import replace

    from .views.lfd import rotation_about_z

    return replace(shape, id=f"{shape.id}_turned", vertices=shape.vertices @ rotation_about_z(angle).T)


def real_rotation(descs_of) -> dict:
    """The rotation check on the real IKEA models (``None`` values without real data).

    Every model that imports is compared with a copy of itself turned 90 degrees
    about Z: the distance ratio to the median distance between different
    models, and whether the turned copy is nearer than every other model.
    """
    import math

    import numpy as np

    from .views import lfd
    from .datasets import ikea_models
    from .errors import FameError
    from .importer import import_shape
    from .geometry.shape import load_shape

    shapes = []
    with tempfile.TemporaryDirectory() as tmp:
        for model in ikea_models():
            try:
                shapes.append(load_shape(import_shape(model, tmp)))
            except FameError:
                continue
    if len(shapes) < 3:
        return {"real_rotation_ratio": None, "real_rotation_nearest": None, "real_shapes": 0}
    descs = [descs_of(s) for s in shapes]
    dist = lfd.pairwise(descs).astype(float)
    median = float(np.median(dist[np.triu_indices(len(dist), 1)]))
    off = dist + np.diag(np.full(len(dist), np.inf))
    turns = [lfd.distance(d, descs_of(turned(s, math.pi / 2))) for s, d in zip(shapes, descs)]
    return {"real_rotation_ratio": round(float(np.mean(turns)) / median, 4),
            "real_rotation_ratio_max": round(float(np.max(turns)) / median, 4),
            "real_rotation_nearest": round(float(np.mean([t < off[k].min()
                                                          for k, t in enumerate(turns)])), 4),
            "real_shapes": len(shapes)}


def bench_lfd(repeats: int = 3, per_category: int = 20, seed: int = 0,
              rotation_shapes: int = 30, sheet_shapes: int = 24) -> dict:
    """Speed and retrieval quality of the light field descriptor on the procedural library.

    Returns
    -------
    dict
        ``descriptor_s`` (median, one stroller split to 20k faces),
        ``pairwise_200_s`` (median, descriptors precomputed), ``sheet_24_s``
        (median, a gallery contact sheet of 24 library shapes; its captions carry
        placeholder scores, the cost measured is the rendering),
        ``precision_at_1`` (share of the library shapes whose nearest other
        shape is of the same category), ``rotation_ratio`` (mean over shapes of
        the distance to a copy turned 90 degrees about Z over the median
        distance between different shapes), ``rotation_nearest`` (share whose
        turned copy is nearer than every other shape), the same on the real IKEA
        models when present (``real_rotation_ratio``, ``real_rotation_nearest``),
        and details.
    """
    import math

    import numpy as np

    from .views import lfd
    from .views.gallery import ranked_artefact, render_gallery
    from .library import generate
    from .vocab import CATEGORIES

    dense = dense_shape()
    descriptor_s = median_seconds(lambda: lfd.descriptor(dense), repeats)
    shapes = [generate(c, seed, i) for c in CATEGORIES for i in range(per_category)]
    labels = np.repeat(np.arange(len(CATEGORIES)), per_category)
    start = time.perf_counter()
    descs = np.stack([lfd.descriptor(s) for s in shapes])
    library_descriptor_s = (time.perf_counter() - start) / len(shapes)
    pairwise_200_s = median_seconds(lambda: lfd.pairwise(descs[:200]), repeats)
    dist = lfd.pairwise(descs).astype(float)
    off = dist + np.diag(np.full(len(dist), np.inf))
    retrieval = lfd.precision_at_1(dist, [CATEGORIES[k] for k in labels])
    median_other = float(np.median(dist[np.triu_indices(len(dist), 1)]))
    picks = np.linspace(0, len(shapes) - 1, rotation_shapes).round().astype(int)
    ratios, nearer = [], []
    for i in picks:
        d_turn = lfd.distance(descs[i], lfd.descriptor(turned(shapes[i], math.pi / 2)))
        ratios.append(d_turn / median_other)
        nearer.append(d_turn < off[i].min())
    real = real_rotation(descs_of=lfd.descriptor)
    sheet = shapes[:: max(1, len(shapes) // sheet_shapes)][:sheet_shapes]
    fake_scores = {s.id: {"s_p": 1.0, "s_m": 1, "method": "none"} for s in sheet}
    ranked = ranked_artefact(sheet, fake_scores)
    with tempfile.TemporaryDirectory() as tmp:
        sheet_24_s = median_seconds(
            lambda: render_gallery(sheet, ranked, f"{tmp}/gallery.png", title="gallery"), repeats)
    return {
        "descriptor_s": round(descriptor_s, 4), "descriptor_faces": len(dense.faces),
        "library_descriptor_s": round(library_descriptor_s, 4),
        "pairwise_200_s": round(pairwise_200_s, 4), "sheet_24_s": round(sheet_24_s, 4),
        "precision_at_1": retrieval["precision_at_1"],
        "precision_by_category": retrieval["by_label"],
        "rotation_ratio": round(float(np.mean(ratios)), 4),
        "rotation_ratio_max": round(float(np.max(ratios)), 4),
        "rotation_nearest": float(np.mean(nearer)), "median_distance": round(median_other, 4),
        **real, "light_fields": lfd.LIGHT_FIELDS, "resolution": lfd.RESOLUTION,
        "features": lfd.feature_count(), "shapes": len(shapes), "repeats": repeats,
    }
