"""Snakemake adapter: the segmentation figure and the evolved set's gallery of one standard
set and category."""
from fame.workflow import run


def job(smk, log):
    from pathlib import Path

    from fame.atomic import write_json
    from fame.augment.experiment import read_tests
    from fame.augment.figures import segmentation_sheet, sets_gallery

    tests = Path(smk.input.tests)
    listed = read_tests(tests)
    primary = listed["evaluations"][listed["primary"]]
    shown = segmentation_sheet(tests / "shapes", [tests / f"{s}.npz" for s in primary],
                               {"standard": smk.input.baseline,
                                "augmented": smk.input.augmented}, smk.output.segmentations)
    write_json(smk.output.shown, shown)
    log(f"segmentations of {', '.join(shown['shown'])}")
    sets_gallery([smk.input.evolved], smk.input.evolution, smk.output.evolved, smk.params.shown,
                 "evolved training shapes")


run(snakemake, job)  # noqa: F821
