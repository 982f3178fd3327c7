"""Snakemake adapter: the descriptor bank of a models folder's training shapes."""
from fame.workflow import run


def job(smk, log):
    from fame.functionality.realtrain import real_bank_rows
    from fame.functionality.recognition import bank_rows, save_bank

    rows = bank_rows(smk.input.shapes, smk.input.lfd)
    log(f"{len(rows)} library shapes")
    if smk.input.real:
        real = real_bank_rows(smk.input.real, smk.params.per_category, smk.params.seed)
        log(f"{len(real)} real shapes (at most {smk.params.per_category} per category)")
        rows += real
    save_bank(smk.output[0], rows)


run(snakemake, job)  # noqa: F821
