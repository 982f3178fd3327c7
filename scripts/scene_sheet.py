"""Snakemake adapter: a contact sheet of the simulated interaction patches."""
from fame.workflow import run


def job(smk, log):
    from fame.functionality.scenes import scene_sheet

    n = scene_sheet(smk.input.shapes, smk.input.points, smk.input.scenes, smk.output[0])
    log(f"drew {n} scenes")


run(snakemake, job)  # noqa: F821
