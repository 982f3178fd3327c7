"""Snakemake adapter: a category's partial test shapes (procedural, and real where there are
real shapes), their cloud sets and their contact sheet."""
from fame.workflow import run


def job(smk, log):
    from pathlib import Path

    from fame.augment.experiment import EVALUATIONS, write_tests
    from fame.augment.figures import sets_gallery

    p, out = smk.params, Path(smk.output[0])
    summary = write_tests(smk.wildcards.acat, out, p.test_seed, p.test_count, p.max_removed,
                          p.points, p.seed, smk.input.get("split"), log)
    primary = summary["primary"]
    sets_gallery([out / f"{s}.npz" for s in summary["evaluations"][primary]], out / "shapes",
                 out / "test.png", p.shown, f"partial {primary} shapes")
    log(f"evaluations: {', '.join(k for k in EVALUATIONS if k in summary['evaluations'])}")


run(snakemake, job)  # noqa: F821
