"""Snakemake adapter: the learned recognition route of the models that learn from real shapes."""
from fame.workflow import run


def job(smk, log):
    from fame.functionality.stacking import install

    stacker = install(smk.input[0], smk.output[0], smk.params.categories)
    log(f"learned route for {len(stacker['categories'])} categories (lambda {stacker['lambda']})")


run(snakemake, job)  # noqa: F821
