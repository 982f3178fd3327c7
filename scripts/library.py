"""Snakemake adapter: build one kind of the procedural library."""
from fame.workflow import run


def job(smk, log):
    from fame.library import build_library

    paths = build_library(smk.wildcards.kind, smk.params.n_shapes, smk.params.seed, smk.output[0])
    log(f"{len(paths)} {smk.wildcards.kind} shapes written to {smk.output[0]}")


run(snakemake, job)  # noqa: F821
