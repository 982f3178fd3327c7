"""Snakemake adapter: part groups of one shape."""
from fame.workflow import preprocess_params, run


def job(smk, log):
    from fame.atomic import write_json
    from fame.functionality.scoring import apply_labels
    from fame.geometry.preprocess import groups, read_contacts
    from fame.schemas import read_json
    from fame.geometry.shape import load_shape

    shape = apply_labels(load_shape(smk.input.shape), read_json(smk.input.labels, "labels"))
    data = groups(shape, read_contacts(smk.input.contacts), preprocess_params(smk))
    write_json(smk.output[0], data)
    log(f"{len(data['groups'])} part groups")


run(snakemake, job)  # noqa: F821
