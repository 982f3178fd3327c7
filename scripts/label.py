"""Snakemake adapter: the functionality labels of one shape (given, or predicted)."""
from fame.workflow import run


def job(smk, log):
    from pathlib import Path

    from fame.atomic import write_json
    from fame.functionality.properties import ShapeProperties
    from fame.functionality.scoring import load_models, shape_labels
    from fame.geometry.sampling import load_points
    from fame.schemas import validate
    from fame.geometry.shape import load_shape

    shape = load_shape(smk.input.shape)
    props = ShapeProperties.from_cloud(load_points(smk.input.points))
    data = shape_labels(shape, props, load_models(Path(smk.input.models[0]).parent))
    validate(data, "labels")
    write_json(smk.output[0], data)
    log(f"{data['source']} labels: {data['labels']}")


run(snakemake, job)  # noqa: F821
