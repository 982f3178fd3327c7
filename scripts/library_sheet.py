"""Snakemake adapter: a contact sheet of the first shapes of one library kind."""
from fame.workflow import run


def job(smk, log):
    from fame.views.render import sheet_from_paths

    files = sheet_from_paths([smk.input[0]], smk.output[0], per_folder=smk.params.shown,
                             columns=6, title=f"library: {smk.wildcards.kind}")
    log(f"drew {len(files)} shapes")


run(snakemake, job)  # noqa: F821
