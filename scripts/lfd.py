"""Snakemake adapter: light field descriptors of a folder of shapes."""
from fame.workflow import run


def job(smk, log):
    from fame.views.lfd import descriptors_of_folder

    descriptors_of_folder(smk.input[0], smk.output[0], log)


run(snakemake, job)  # noqa: F821
