"""Snakemake adapter: keep the first seed's baseline and fully augmented models."""
from fame.workflow import run


def job(smk, log):
    import shutil

    from fame.atomic import atomic_path

    for name in ("baseline", "augmented"):
        with atomic_path(smk.output[name]) as tmp:
            shutil.copyfile(smk.input[name], tmp)
        log(f"{name}: {smk.input[name]}")


run(snakemake, job)  # noqa: F821
