"""Snakemake adapter: the experiment's summary.json and its accuracy figure."""
from fame.workflow import run


def job(smk, log):
    from fame.atomic import write_json
    from fame.augment.summary import plot_accuracy, summarise
    from fame.schemas import read_json

    summary = summarise([read_json(p) for p in smk.input.runs],
                        [read_json(p) for p in smk.input.ceiling])
    write_json(smk.output.summary, summary)
    plot_accuracy(summary, smk.output.plot)
    for std, cats in summary["standard_sets"].items():
        for cat, s in cats.items():
            for name, e in s["evaluations"].items():
                ceiling = s.get("ceiling", {}).get("evaluations", {}).get(name)
                log(f"{std} {cat} {name}: accuracy {e['accuracy_mean']} (std "
                    f"{e['accuracy_std']}) at fractions {s['fractions']}; gain {e['gain']:+.4f}"
                    + (f"; ceiling {ceiling['accuracy_mean']}" if ceiling else ""))


run(snakemake, job)  # noqa: F821
