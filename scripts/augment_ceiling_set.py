"""Snakemake adapter: the ceiling set of one standard set and category, partial copies of its
standard shapes made as the test shapes are."""
from fame.workflow import run


def job(smk, log):
    from fame.atomic import write_json
    from fame.augment.experiment import read_tests, standard_set, write_ceiling_set

    p, std = smk.params, smk.wildcards.std
    shapes = standard_set(std, smk.input.get("library"), smk.input.get("split"))
    views = any(v["kind"] == "single view" for v in read_tests(smk.input.tests)["sets"].values())
    summary = write_ceiling_set(smk.wildcards.acat, std, shapes, smk.output.ceiling, p.copies,
                                p.max_removed, p.points, p.seed, views, log)
    write_json(smk.output.summary, summary)


run(snakemake, job)  # noqa: F821
