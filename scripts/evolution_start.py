"""Snakemake adapter: generation 0's selected.json (every initial parent as its population, and
the parents taken: all, or the user's pick)."""
from fame.workflow import run


def job(smk, log):
    from fame.evolution import stages

    stages.start(smk.params.ids, smk.input.shapes, smk.input.selection, smk.output[0], log,
                 smk.params.picks)


run(snakemake, job)  # noqa: F821
