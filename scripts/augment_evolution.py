"""Snakemake adapter: evolve one population of the augmentation experiment (with the real
standard set, from real standard shapes as well as the library parents)."""
from fame.workflow import preprocess_params, run


def job(smk, log):
    from fame.augment.real import parent_sources
    from fame.evolution.driver import evolve

    parents = dict(smk.params.parents)
    if smk.wildcards.std == "real":
        parents.update(parent_sources(smk.input.split))
    settings = {**smk.params.settings, "keep": len(parents)}
    log(f"{len(parents)} parents: {', '.join(sorted(parents))}")
    evolve(smk.output[0], parents, settings, smk.input.models, preprocess_params(smk),
           workers=1, log=log)


run(snakemake, job)  # noqa: F821
