"""Snakemake adapter: a category's ceiling set, partial copies of its standard shapes."""
from fame.workflow import run


def job(smk, log):
    from fame.atomic import write_json
    from fame.augment.experiment import write_ceiling_set

    p = smk.params
    summary = write_ceiling_set(smk.wildcards.acat, smk.input.library, smk.output.ceiling,
                                p.copies, p.max_removed, p.points, p.seed, log)
    write_json(smk.output.summary, summary)


run(snakemake, job)  # noqa: F821
