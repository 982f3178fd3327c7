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


#: The evolved union's artefacts a studio run asks for with its generation's.
EVOLVED = ("ranked.json", "stats.json", "gallery.png", "lineage.png", "audit.json")


def generation_targets(results: str, generation: int, last: int | None = None) -> list:
    """The files a studio run asks Snakemake for: the pages and pictures of generation
    ``generation`` and of every later one up to ``last`` (the union's last generation, which
    the run breeds again too), and the evolved union with its audit (:data:`EVOLVED`), so that
    no shape its gallery shows is left unmeasured on its page (:meth:`Runner.command` says
    which generations the union holds)."""
    return [*(f"{results}/gen{n}/{name}" for n in range(generation, max(generation, last or 0) + 1)
              for name in ("ranked.json", "selected.json", "gallery.png", "thumbs")),
            *(f"{results}/evolved/{name}" for name in EVOLVED)]


def configured_generations(workdir, configfile=None) -> int | None:
    """``evolution.generations`` of a run's config: the workflow's ``config.yaml`` with
    ``configfile`` over it, merged as Snakemake merges them (the schema's default where
    neither sets it); ``None`` where they cannot be read."""
    import yaml
    from snakemake.utils import update_config

    from ..schemas import load_schema

    config = {}
    try:
        for path in (Path(workdir) / "config.yaml",
                     None if configfile is None else Path(workdir) / configfile):
            if path is not None and path.is_file():
                update_config(config, yaml.safe_load(path.read_text()) or {})
        given = (config.get("evolution") or {}).get("generations")
        schema = load_schema("config")["properties"]["evolution"]["properties"]
        return int(schema["generations"]["default"] if given is None else given)
    except (OSError, ValueError, TypeError, AttributeError, yaml.YAMLError):
        return None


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
        configured = configured_generations(self.workdir, self.configfile)
        cmd = [sys.executable, "-m", "snakemake",
               *generation_targets(self.results, generation, configured),
               "--cores", str(self.cores), "--directory", str(self.workdir),
               "--rerun-incomplete"]
        # The evolved union (and so its audit) holds every generation the config counts,
        # 1 to G: asked for with generation N <= G, Snakemake also breeds the generations after
        # N (from the saved picks, else the best ranked), as `snakemake` would, and leaves the
        # results whole. With N > G the config's union would leave generation N out, Snakemake
        # would find it up to date and N's shapes would never be measured: the run counts N
        # generations instead, so that the union and its audit take generation N in (a later
        # run with the config alone makes the union of its G again). The pages and pictures
        # of N to G are asked for too, so that each generation bred again has its thumbnails.
        if configured is not None and generation > configured:
            cmd += ["--config", f"evolution={{generations: {generation}}}"]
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
