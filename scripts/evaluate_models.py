"""Snakemake adapter: evaluate the category models (held-out, hybrids, real data)."""
from fame.workflow import run


def job(smk, log):
    from pathlib import Path

    from fame.atomic import write_json
    from fame.functionality.evaluation import evaluate_models
    from fame.functionality.recognition import load_bank
    from fame.functionality.scoring import load_models

    models = load_models(Path(smk.input.models[0]).parent)
    cfg = smk.params.settings
    result = evaluate_models(models, Path(smk.output.report).parent, count=cfg["heldout_count"],
                             seed=cfg["heldout_seed"], real_data=cfg["real_data"], log=log,
                             bank=load_bank(smk.input.bank))
    write_json(smk.output.report, result)
    log(f"top1 {result['top1']:.3f} (named by the recognition route "
        f"{result['named_top1']:.3f}), margin median {result['margin_median']}, "
        f"p10 {result['margin_p10']}, ceiling {result['margin_ceiling_median']}, AUC median {result['auc_median']:.3f}, "
        f"labels {result['label_accuracy']:.3f}, hybrids {result['hybrid_partial_wins']:.3f}, "
        f"ikea {result['ikea_top1']} (strict {result['ikea_top1_strict']}, "
        f"margin median {result['ikea_margin_median']}); under the thesis's weights top1 "
        f"{result['thesis_top1']:.3f}, margin median {result['thesis_margin_median']}, "
        f"ikea {result['ikea_thesis_top1']} (strict {result['ikea_thesis_top1_strict']})")


run(snakemake, job)  # noqa: F821
