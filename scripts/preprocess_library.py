"""Snakemake adapter: points, contacts and groups of every shape of one library kind."""
from fame.workflow import preprocess_params, run


def job(smk, log):
    from fame.geometry.preprocess import preprocess_folder

    preprocess_folder(smk.input[0], smk.output[0], preprocess_params(smk), log)


run(snakemake, job)  # noqa: F821
