"""Snakemake adapter: simulated interaction scenes of one library kind."""
from fame.workflow import run


def job(smk, log):
    from fame.functionality.scenes import write_scenes

    write_scenes(smk.input.shapes, smk.input.points, smk.output[0], log)


run(snakemake, job)  # noqa: F821
