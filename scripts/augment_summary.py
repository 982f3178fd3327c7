"""Snakemake adapter: the experiment's summary.json and its accuracy plot."""
from fame.workflow import run


def job(smk, log):
    from fame.atomic import write_json
    from fame.augment.experiment import plot_accuracy, summarise
    from fame.schemas import read_json

    summary = summarise([read_json(p) for p in smk.input.runs],
                        [read_json(p) for p in smk.input.ceiling])
    write_json(smk.output.summary, summary)
    plot_accuracy(summary, smk.output.plot)
    for cat, s in summary["categories"].items():
        log(f"{cat}: accuracy {s['accuracy_mean']} (std {s['accuracy_std']}) at fractions "
            f"{s['fractions']}; gain {s['gain']:+.4f}"
            + (f"; ceiling {s['ceiling']['accuracy_mean']}" if "ceiling" in s else ""))


run(snakemake, job)  # noqa: F821
