"""Snakemake adapter: the real labelled shapes imported and split into standard, validation
and test shapes."""
from fame.workflow import preprocess_params, run


def job(smk, log):
    from fame.augment.real import import_split

    r = smk.params.real
    import_split(smk.input.source, smk.output[0], r["category"], r["split_seed"],
                 r["validation"], r["test"], r["parents"], preprocess_params(smk), log)


run(snakemake, job)  # noqa: F821
