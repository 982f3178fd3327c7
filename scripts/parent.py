"""Snakemake adapter: validate a parent shape and copy it into results/shapes/."""
from fame.workflow import run


def job(smk, log):
    from fame.geometry.shape import load_shape, save_shape

    shape = load_shape(smk.input.shape)
    save_shape(shape, smk.output.shape)
    log(f"{shape.id}: {len(shape.parts)} parts, categories {shape.categories}")


run(snakemake, job)  # noqa: F821
