"""Snakemake adapter: part groups of one shape."""
from fame.workflow import preprocess_params, run


def job(smk, log):
    from fame.atomic import write_json
    from fame.preprocess import groups, read_contacts
    from fame.shape import load_shape

    data = groups(load_shape(smk.input.shape), read_contacts(smk.input.contacts),
                  preprocess_params(smk))
    write_json(smk.output[0], data)
    log(f"{len(data['groups'])} part groups")


run(snakemake, job)  # noqa: F821
