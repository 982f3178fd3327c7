"""Snakemake adapter: retrieval check and diversity selection on the library."""
from fame.workflow import run


def job(smk, log):
    from fame.views.diversity import library_selection

    result = library_selection(smk.input.shapes, smk.input.lfd, smk.params.fraction,
                               smk.params.seed, smk.output, smk.params.shown)
    log(f"kept {len(result['kept'])} of {len(result['ids'])}; "
        f"precision at 1 {result['retrieval']['precision_at_1']}")


run(snakemake, job)  # noqa: F821
