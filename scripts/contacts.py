"""Snakemake adapter: contact points and relation graph of one shape."""
from fame.workflow import preprocess_params, run


def job(smk, log):
    from fame.atomic import write_json
    from fame.geometry.preprocess import contacts
    from fame.geometry.shape import load_shape

    data = contacts(load_shape(smk.input.shape), preprocess_params(smk))
    write_json(smk.output[0], data)
    log(f"{len(data['pairs'])} contacting pairs; connected: {data['graph']['connected']}")


run(snakemake, job)  # noqa: F821
