"""Snakemake adapter: the next generation's parents (selected.json, with the plan's tag; a pick of
an earlier plan is not used, and it says so)."""
from fame.workflow import run


def job(smk, log):
    from fame.evolution import stages

    stages.selected(smk.input.ranked, smk.input.candidates, smk.input.selection,
                    smk.params.keep, smk.output[0], log, smk.params.picks)


run(snakemake, job)  # noqa: F821
