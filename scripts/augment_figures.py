"""Snakemake adapter: a category's segmentation figure and its training and test galleries."""
from fame.workflow import run


def job(smk, log):
    from fame.atomic import write_json
    from fame.augment.experiment import sets_gallery, segmentation_sheet

    shown = segmentation_sheet(smk.input.test_shapes, smk.input.test,
                               {"standard": smk.input.baseline,
                                "augmented": smk.input.augmented}, smk.output.segmentations)
    write_json(smk.output.shown, shown)
    log(f"segmentations of {', '.join(shown['shown'])}")
    sets_gallery(smk.input.evolved, smk.input.evolution, smk.output.evolved, smk.params.shown,
                 "evolved training shapes")
    sets_gallery(smk.input.test, smk.input.test_shapes, smk.output.test, smk.params.shown,
                 "partial test shapes")


run(snakemake, job)  # noqa: F821
