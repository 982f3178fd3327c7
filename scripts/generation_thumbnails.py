"""Snakemake adapter: one picture per valid offspring of a generation (the studio's thumbnails)."""
from fame.workflow import run


def job(smk, log):
    from fame.evolution import stages

    stages.thumbnails(smk.input.shapes, smk.output[0], smk.params.size, log)


run(snakemake, job)  # noqa: F821
