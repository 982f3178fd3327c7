"""Snakemake adapter: evolve one category's population of the augmentation experiment."""
from fame.workflow import preprocess_params, run


def job(smk, log):
    from fame.evolution.driver import evolve

    evolve(smk.output[0], smk.params.parents, smk.params.settings, smk.input.models,
           preprocess_params(smk), workers=1, log=log)


run(snakemake, job)  # noqa: F821
