"""Run a generation through Snakemake from the studio, one run at a time, with its progress."""

from __future__ import annotations

import collections
import os
import re
import subprocess
import sys
import threading
import time
from pathlib import Path

from .folder import StudioError

#: Snakemake's progress line, "12 of 40 steps (30%) done".
PROGRESS = re.compile(r"(\d+) of (\d+) steps? \(\d+%\) done")
#: Lines of the log kept for the page.
TAIL = 40
#: What Snakemake prints once it has taken an interrupt and is stopping its jobs.
STOPPING = "Terminating processes on user request"
#: Seconds between interrupts while Snakemake has not yet said it is stopping: an interrupt
#: that lands while Snakemake runs an event loop of its own, or waits on a solver, can be lost.
RESEND = 2.0


def generation_targets(results: str, generation: int) -> list:
    """The files a studio run asks Snakemake for: one generation's pages and pictures."""
    return [f"{results}/gen{generation}/{name}"
            for name in ("ranked.json", "selected.json", "gallery.png", "thumbs")]


def _interruptible() -> None:
    """In the child before it starts: Ctrl-C's signal does its default again, even where the
    studio was started with it ignored (``nohup``, a background job), so that :meth:`Runner.stop`
    interrupts Snakemake."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_DFL)


class Runner:
    """Runs ``snakemake`` for one generation at a time and follows its progress.

    Parameters
    ----------
    workdir : path
        The workflow's folder (where ``snakemake`` runs; its ``Snakefile`` unless
        ``snakefile`` is given).
    results : str
        The results folder as the workflow names it (``evolution.results``).
    log_dir : path
        Where each run's whole log goes (``RESULTS/studio/``).
    snakefile, configfile : path, optional
        Passed on to Snakemake.
    cores : int
        ``--cores`` of the run.
    """

    def __init__(self, workdir, results: str, log_dir, snakefile=None, configfile=None,
                 cores: int = 2):
        self.workdir = Path(workdir)
        self.results = results
        self.log_dir = Path(log_dir)
        self.snakefile, self.configfile, self.cores = snakefile, configfile, cores
        self._lock = threading.Lock()
        self._process = None
        self._state = {"state": "idle", "generation": None, "done": 0, "total": 0,
                       "progress": 0.0, "returncode": None, "started": None, "seconds": None,
                       "log": None}
        self._tail = collections.deque(maxlen=TAIL)

    def command(self, generation: int) -> list:
        """The Snakemake command line of a run of ``generation``."""
        # --rerun-incomplete: a run stopped half-way leaves Snakemake's marks of incomplete
        # files, which the next run remakes (artefacts are written atomically, so nothing
        # half-written is ever taken as finished)
        cmd = [sys.executable, "-m", "snakemake", *generation_targets(self.results, generation),
               "--cores", str(self.cores), "--directory", str(self.workdir),
               "--rerun-incomplete"]
        if self.snakefile:
            cmd += ["--snakefile", str(self.snakefile)]
        if self.configfile:  # last: it takes every value that follows
            cmd += ["--configfile", str(self.configfile)]
        return cmd

    def start(self, generation: int) -> dict:
        """Start a run of ``generation``.

        Raises
        ------
        StudioError
            409 while another run is going.
        """
        with self._lock:
            if self._process is not None and self._process.poll() is None:
                raise StudioError(f"generation {self._state['generation']} is still running; "
                                  "wait for it to end", 409)
            self.log_dir.mkdir(parents=True, exist_ok=True)
            log_path = self.log_dir / f"gen{generation}.log"
            env = {**os.environ, "PYTHONUNBUFFERED": "1"}
            log = open(log_path, "w", encoding="utf-8")
            self._process = subprocess.Popen(  # its own process group, for stop()
                self.command(generation), cwd=self.workdir, stdout=subprocess.PIPE,
                stderr=subprocess.STDOUT, text=True, errors="replace", env=env,
                start_new_session=True, preexec_fn=_interruptible)
            self._tail.clear()
            self._state = {"state": "running", "generation": generation, "done": 0, "total": 0,
                           "progress": 0.0, "returncode": None, "started": time.time(),
                           "seconds": None, "log": str(log_path)}
            threading.Thread(target=self._follow, args=(self._process, log), daemon=True).start()
        return self.status()

    def _follow(self, process, log) -> None:
        with log:
            for line in process.stdout:
                log.write(line)
                log.flush()
                with self._lock:
                    self._tail.append(line.rstrip("\n"))
                    if STOPPING in line:
                        self._state["acknowledged"] = True
                    match = PROGRESS.search(line)
                    if match:
                        done, total = map(int, match.groups())
                        # the total grows once a generation's plan says how many offspring
                        # jobs it has: the share shown never goes back
                        self._state.update(done=done, total=total, progress=max(
                            self._state["progress"], done / max(total, 1)))
            code = process.wait()
        with self._lock:
            self._state.pop("acknowledged", None)
            ended = ("stopped" if self._state.pop("stopping", False)
                     else "finished" if code == 0 else "failed")
            self._state.update(state=ended, returncode=code,
                               seconds=round(time.time() - self._state["started"], 1))
            if code == 0 and self._state["total"] == 0:  # nothing was left to do
                self._state["done"] = self._state["total"] = 1
            if code == 0:
                self._state["progress"] = 1.0

    def status(self) -> dict:
        """The run's state (``idle``, ``running``, ``finished``, ``failed`` or ``stopped``),
        jobs done and total, ``progress`` (the share done, which never goes back, though the
        total grows once a plan is made) and the last lines of its log."""
        with self._lock:
            state = dict(self._state)
            state["tail"] = list(self._tail)
        return state

    def stop(self, grace: float = 20.0) -> bool:
        """Interrupt a run that is going, as Ctrl-C would: SIGINT to Snakemake and its jobs
        (Snakemake removes their incomplete outputs), again every :data:`RESEND` seconds
        until Snakemake says it is stopping (an interrupt can be lost), then SIGTERM and
        SIGKILL to whatever is still running after ``grace`` seconds each. The run ends as
        ``stopped``; returns whether there was one."""
        import signal

        process = self._process
        if process is None or process.poll() is not None:
            return False
        with self._lock:
            self._state["stopping"] = True
            self._state.pop("acknowledged", None)
        if self._signal(process, signal.SIGINT):
            end = time.time() + grace
            while process.poll() is None and time.time() < end:
                try:
                    process.wait(min(RESEND, max(end - time.time(), 0.01)))
                except subprocess.TimeoutExpired:
                    with self._lock:
                        heard = self._state.get("acknowledged", False)
                    if not heard and not self._signal(process, signal.SIGINT):
                        break
        for sig in (signal.SIGTERM, signal.SIGKILL):
            if process.poll() is not None or not self._signal(process, sig):
                break
            try:
                process.wait(grace)
            except subprocess.TimeoutExpired:
                continue
        return True

    @staticmethod
    def _signal(process, sig) -> bool:
        """Send ``sig`` to the run's process group; whether it was still there."""
        try:
            os.killpg(process.pid, sig)
            return True
        except ProcessLookupError:
            return False

    def wait(self, timeout: float | None = None) -> dict:
        """Block until the current run ends (for scripts and tests); its final status."""
        end = None if timeout is None else time.time() + timeout
        while self.status()["state"] == "running":
            if end is not None and time.time() > end:
                raise TimeoutError("the run did not end in time")
            time.sleep(0.2)
        return self.status()
