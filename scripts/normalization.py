"""Snakemake adapter: gather the score-normalisation distributions of all models."""
from fame.workflow import run


def job(smk, log):
    from fame.atomic import write_json
    from fame.functionality.train import normalization_table

    write_json(smk.output[0], normalization_table(smk.input))
    log(f"{len(smk.input)} categories")


run(snakemake, job)  # noqa: F821
