"""Snakemake adapter: the standard and evolved cloud sets of one standard set and category."""
from fame.workflow import run


def job(smk, log):
    from fame.atomic import write_json
    from fame.augment.experiment import standard_set, write_sets

    p, std = smk.params, smk.wildcards.std
    shapes = standard_set(std, smk.input.get("library"), smk.input.get("split"))
    summary = write_sets(smk.wildcards.acat, std, shapes, smk.input.evolution, smk.output,
                         p.points, p.seed, log, p.min_score)
    write_json(smk.output.summary, summary)


run(snakemake, job)  # noqa: F821
