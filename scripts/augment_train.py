"""Snakemake adapter: one PointNet training of the augmentation experiment, and its tests."""
from fame.workflow import run


def job(smk, log):
    from fame.atomic import write_json
    from fame.augment.experiment import train_run
    from fame.augment.pointnet import Settings, save_model, set_threads

    set_threads(smk.threads)
    model, result = train_run(smk.input.standard, smk.input.evolved, smk.input.tests,
                              int(smk.wildcards.pct) / 100, int(smk.wildcards.tseed),
                              Settings.from_dict(smk.params.settings), smk.params.device, log)
    save_model(model, smk.output.model)
    write_json(smk.output.result, result)


run(snakemake, job)  # noqa: F821
