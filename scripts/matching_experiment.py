"""Snakemake adapter: the partial-matching experiment on the default hybrids."""
from fame.workflow import run


def job(smk, log):
    from pathlib import Path

    from fame.functionality import experiment
    from fame.functionality.scoring import load_models
    from fame.workflow import preprocess_params

    models = load_models(Path(smk.input.models[0]).parent)
    hybrids = experiment.make_hybrids(experiment.load_recipes(smk.input.recipes),
                                      Path(smk.input.parents[0]).parent)
    result = experiment.write(hybrids, models, preprocess_params(smk), smk.params.repeats,
                              smk.output, log)
    log(f"summary: {result['summary']}")


run(snakemake, job)  # noqa: F821
