"""Snakemake adapter: a category's standard, evolved and partial test cloud sets."""
from fame.workflow import run


def job(smk, log):
    from fame.atomic import write_json
    from fame.augment.experiment import write_sets

    p = smk.params
    summary = write_sets(smk.wildcards.acat, smk.input.library, smk.input.evolution, smk.output,
                         p.test_seed, p.test_count, p.max_removed, p.points, p.seed, log,
                         p.min_score)
    write_json(smk.output.summary, summary)


run(snakemake, job)  # noqa: F821
