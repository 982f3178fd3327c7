"""Snakemake adapter: area-uniform analysis points of one shape."""
from fame.workflow import preprocess_params, run


def job(smk, log):
    from fame.geometry.preprocess import sample
    from fame.geometry.sampling import save_points
    from fame.geometry.shape import load_shape

    cloud = sample(load_shape(smk.input.shape), preprocess_params(smk))
    save_points(cloud, smk.output[0])
    log(f"{len(cloud)} points")


run(snakemake, job)  # noqa: F821
