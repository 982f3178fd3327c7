"""Snakemake adapter: contact sheets of the best partial shapes of the experiment."""
from fame.workflow import run


def job(smk, log):
    from fame.functionality import experiment

    written = experiment.sheets_from_files(smk.input.report, smk.input.hybrids, smk.output[0])
    log(f"drew {len(written)} sheets")


run(snakemake, job)  # noqa: F821
