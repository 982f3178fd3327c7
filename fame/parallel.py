"""Worker processes that run like Snakemake jobs of one thread each.

Snakemake runs every job of ``threads: 1`` with the linear-algebra libraries
limited to one thread (its shell sets :data:`JOB_THREAD_VARS`). Benchmarks
that stand in for such jobs with a process pool must do the same: two
workers whose BLAS each starts two threads on two cores slow each other
down by several times, and erratically.
"""

from __future__ import annotations

import os
from contextlib import contextmanager

#: The thread limits Snakemake sets for a job (``snakemake/shell.py``).
JOB_THREAD_VARS = ("OMP_NUM_THREADS", "GOTO_NUM_THREADS", "OPENBLAS_NUM_THREADS",
                   "MKL_NUM_THREADS", "VECLIB_MAXIMUM_THREADS", "NUMEXPR_NUM_THREADS")


@contextmanager
def job_pool(workers: int, threads: int = 1):
    """A process pool of ``workers`` fresh (spawned) processes of ``threads`` threads each.

    The limits are set in this process's environment while the pool lives (the
    workers inherit it when they start) and restored afterwards.

    Yields
    ------
    concurrent.futures.ProcessPoolExecutor
    """
    from concurrent.futures import ProcessPoolExecutor
    from multiprocessing import get_context

    saved = {var: os.environ.get(var) for var in JOB_THREAD_VARS}
    os.environ.update({var: str(threads) for var in JOB_THREAD_VARS})
    try:
        with ProcessPoolExecutor(max(1, workers), mp_context=get_context("spawn")) as pool:
            yield pool
    finally:
        for var, value in saved.items():
            if value is None:
                os.environ.pop(var, None)
            else:
                os.environ[var] = value
