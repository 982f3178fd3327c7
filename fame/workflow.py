"""Glue between Snakemake's ``script:`` jobs and the package.

Each script in ``scripts/`` is a thin adapter: it passes the ``snakemake``
object and one function to :func:`run`, which sends progress to the rule's
log, turns a :class:`fame.errors.FameError` into one clear line and a non-zero
exit, and hands the function the config's parameters.
"""

from __future__ import annotations

import sys
import time

from .errors import FameError


def run(smk, job) -> None:
    """Run ``job(smk, log)`` for a Snakemake script job.

    Parameters
    ----------
    smk : snakemake.script.Snakemake
        The ``snakemake`` object of the script.
    job : callable
        ``job(smk, log)``; ``log(str)`` writes one line to the rule's log.
    """
    log_path = smk.log[0] if len(smk.log) else None
    stream = open(log_path, "w") if log_path else sys.stderr
    start = time.perf_counter()

    def log(line: str) -> None:
        stream.write(line + "\n")
        stream.flush()

    try:
        job(smk, log)
        log(f"done in {time.perf_counter() - start:.2f} s")
    except FameError as exc:
        log(f"error: {exc}")
        print(f"fame: error: {exc}", file=sys.stderr)
        sys.exit(1)
    finally:
        if log_path:
            stream.close()


def preprocess_params(smk):
    """The :class:`fame.geometry.preprocess.PreprocessParams` of the run's config."""
    from .geometry.preprocess import PreprocessParams

    return PreprocessParams.from_config(smk.config.get("preprocess"), smk.config.get("seed", 0))


def lock_holder(workdir=".") -> str | None:
    """Why the workflow in ``workdir`` is busy: a sentence naming Snakemake's lock while a run
    holds it (``.snakemake/locks/``), else ``None``. Saves of picks and restores of replaced
    plans are refused then, so that a run breeds from what was saved when it was asked for."""
    from pathlib import Path

    locks = Path(workdir) / ".snakemake" / "locks"
    if locks.is_dir() and any(locks.iterdir()):
        return ("a Snakemake run holds the workflow's lock (.snakemake/locks/); wait for it to "
                "end (or, if no run is going, remove a stale lock with snakemake --unlock)")
    return None
