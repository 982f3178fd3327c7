"""Worker pools that run like Snakemake's one-thread jobs."""

import os

from fame.parallel import JOB_THREAD_VARS, job_pool


def test_job_pool_workers_are_single_threaded_and_the_environment_is_restored(monkeypatch):
    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "8")
    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    with job_pool(2) as pool:
        seen = list(pool.map(os.getenv, JOB_THREAD_VARS))
    assert seen == ["1"] * len(JOB_THREAD_VARS)
    assert os.environ["OPENBLAS_NUM_THREADS"] == "8"
    assert "OMP_NUM_THREADS" not in os.environ
