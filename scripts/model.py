"""Snakemake adapter: learn the functionality model of one category (from the library, and
from prepared real shapes when the rule has them)."""
from fame.workflow import run


def job(smk, log):
    from fame.atomic import write_json
    from fame.functionality.model import save_model
    from fame.functionality.train import load_examples, model_summary, train_category

    examples = load_examples(smk.input.shapes, smk.input.points, smk.input.scenes, log)
    if "real" in smk.input.keys():
        from fame.functionality.realtrain import real_training_examples

        examples += real_training_examples(smk.input.real, smk.params.per_category,
                                           smk.params.seed, log)
    model = train_category(smk.wildcards.category, examples, log,
                           relevance=smk.params.relevance, space=smk.params.space)
    save_model(model, smk.output.model)
    write_json(smk.output.summary, model_summary(model))


run(snakemake, job)  # noqa: F821
