"""Snakemake adapter: the segment stage, importing one real segmented shape."""
from fame.workflow import run


def job(smk, log):
    from pathlib import Path

    from fame.importer import import_shape

    entry = smk.params.entry
    out = Path(smk.output.shape)
    # the importer names its files by the id, which is the output's name
    import_shape(entry["path"], out.parent, shape_id=entry["id"], category=entry.get("category"),
                 labels_file=entry.get("labels"), up_axis=entry.get("up_axis"))
    log(f"imported {entry['path']} as {entry['id']}")
    if "models" in smk.input.keys():  # the source names no category: the models predict one
        from fame.functionality.predict import categorise
        from fame.functionality.recognition import load_bank
        from fame.functionality.scoring import load_models
        from fame.functionality.stacking import load

        stacker = load(smk.input.stacker) if "stacker" in smk.input.keys() else None
        guess = categorise(out, load_models(Path(smk.input.models[0]).parent),
                           load_bank(smk.input.bank), stacker)
        if guess is not None:
            log(f"category predicted: {guess['category']} (margin {guess['margin']}; "
                f"the models alone: {guess['models_category']})")


run(snakemake, job)  # noqa: F821
