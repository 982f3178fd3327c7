"""Snakemake adapter: the evolved union (ranked, without clones of a parent or of a better
ranked shape), its gallery, lineage picture and statistics."""
from fame.workflow import run


def job(smk, log):
    from fame.evolution.evolved import write_evolved

    p = smk.params
    write_evolved(smk.input.start, smk.input.candidates, smk.input.ranked, smk.input.selected,
                  smk.output, p.shown, p.lineage_shown, p.rank_by, p.group_max_added, log)


run(snakemake, job)  # noqa: F821
