"""Snakemake adapter: rank the experiment's hybrids, keep the most distinct, draw the gallery."""
from fame.workflow import run


def job(smk, log):
    from fame.views.gallery import experiment_gallery

    ranked = experiment_gallery(smk.input.hybrids, smk.input.scores, smk.params.run,
                                smk.params.rank_by, smk.params.fraction, smk.params.seed,
                                smk.output)
    log("ranked: " + ", ".join(f"{e['rank']}. {e['id']} ({e['s_p']:.3f})"
                               for e in ranked["shapes"]))


run(snakemake, job)  # noqa: F821
