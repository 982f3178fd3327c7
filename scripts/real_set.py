"""Snakemake adapter: one real data set prepared as training shapes (imported, labelled,
sampled, its scenes simulated)."""
from fame.workflow import run


def job(smk, log):
    from pathlib import Path

    from fame.functionality.realtrain import prepare_real_set
    from fame.functionality.scoring import load_models

    prepare_real_set(smk.wildcards.dataset, smk.output[0],
                     load_models(Path(smk.input.models[0]).parent), smk.params.root, smk.params.held_out, log)


run(snakemake, job)  # noqa: F821
