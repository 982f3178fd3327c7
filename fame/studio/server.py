"""The studio's web server (Flask): pages, a JSON API over a results folder, and runs.

Pages (``/generation/N``, ``/shape/ID``, ``/lineage``) are HTML templates
whose scripts fetch the API; every asset is in the package, so the studio works offline.
The only files it writes are the user's ``selections/genN.txt`` and
``selections/genN.constraints.txt`` (through :mod:`fame.evolution.selections`,
which checks them first) and the logs of its runs under ``RESULTS/studio/``.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import FameError
from .folder import ResultsFolder, StudioError
from .runner import Runner

STATIC = Path(__file__).parent / "static"
TEMPLATES = Path(__file__).parent / "templates"


def create_app(results="results", selections="selections", workdir=".", snakefile=None,
               configfile=None, cores: int = 2):
    """The studio as a Flask application.

    Parameters
    ----------
    results : path
        The evolution's results folder, relative to ``workdir`` unless absolute.
    selections : path
        The user's selections folder (``evolution.selections``), likewise.
    workdir : path
        Where the workflow runs.
    snakefile, configfile : path, optional
        Passed on to Snakemake for runs.
    cores : int
        ``--cores`` of each run.
    """
    from flask import Flask, jsonify, redirect, render_template, request, send_file

    from ..evolution.selections import check_labels, write_constraints, write_selection

    workdir = Path(workdir).resolve()
    results_path = Path(results) if Path(results).is_absolute() else workdir / results
    selections_path = (Path(selections) if Path(selections).is_absolute()
                       else workdir / selections)
    folder = ResultsFolder(results_path, selections_path)
    runner = Runner(workdir, str(results), folder.root / "studio", snakefile, configfile, cores)
    app = Flask(__name__, static_folder=str(STATIC), static_url_path="/static",
                template_folder=str(TEMPLATES))
    app.config.update(folder=folder, runner=runner)

    @app.errorhandler(StudioError)
    def refused(exc):
        return jsonify(error=str(exc)), exc.status

    @app.errorhandler(FameError)
    def bad_input(exc):
        return jsonify(error=str(exc)), 400

    @app.errorhandler(404)
    def not_found(exc):
        return jsonify(error=f"no such page: {request.path}"), 404

    @app.errorhandler(405)
    def not_allowed(exc):
        return jsonify(error=f"{request.method} is not allowed on {request.path}"), 405

    def body() -> dict:
        """The JSON object of a POST (only JSON, so no other site's form can post here)."""
        data = request.get_json(silent=True) if request.is_json else None
        if not isinstance(data, dict):
            raise StudioError("expected a JSON object (Content-Type: application/json)", 415
                              if not request.is_json else 400)
        return data

    # ------------------------------------------------------------------ pages
    @app.get("/")
    def index():
        made = folder.generations()
        return redirect(f"/generation/{made[-1]}")

    @app.get("/generation/<int:n>")
    def generation_page(n):
        folder.generation_dir(n)
        return render_template("generation.html")

    @app.get("/shape/<sid>")
    def shape_page(sid):
        folder.shape_generation(sid)
        return render_template("shape.html")

    @app.get("/lineage")
    def lineage_page():
        return render_template("lineage.html")

    # ------------------------------------------------------------------ API
    @app.get("/api/generations")
    def generations():
        return jsonify(generations=folder.generations())

    @app.get("/api/generation/<int:n>")
    def generation(n):
        return jsonify(folder.generation(n))

    @app.get("/api/shape/<sid>")
    def shape(sid):
        return jsonify(folder.shape(sid))

    @app.get("/api/model/<sid>.glb")
    def model(sid):
        from io import BytesIO

        return send_file(BytesIO(folder.glb(sid)), mimetype="model/gltf-binary",
                         download_name=f"{sid}.glb")

    @app.get("/api/lineage")
    def lineage():
        return jsonify(folder.lineage())

    @app.get("/thumb/<int:n>/<sid>.png")
    def thumbnail(n, sid):
        return send_file(folder.thumbnail(n, sid), mimetype="image/png", max_age=60)

    @app.post("/api/generation/<int:n>/selection")
    def select(n):
        """Write the picks of generation ``n`` (the next one's parents) and, when given, the
        next generation's label constraints; nothing is written unless both are valid."""
        folder.generation_dir(n)
        data = body()
        ids = data.get("ids")
        if not isinstance(ids, list) or not ids or not all(isinstance(i, str) for i in ids):
            raise StudioError("'ids' must be a non-empty list of shape ids")
        for sid in ids:
            if folder.shape_generation(sid) != n:
                raise StudioError(f"{sid!r} is not a shape of generation {n}")
        constraints = data.get("constraints")
        if constraints is not None:
            constraints = check_labels(constraints, f"gen{n + 1}.constraints.txt")
        written = [write_selection(n, ids, selections_path, folder.root)]
        if constraints is not None:
            written.append(write_constraints(n + 1, constraints, selections_path))
        return jsonify(written=[str(p.relative_to(workdir)) if p.is_relative_to(workdir)
                                else str(p) for p in written], ids=ids,
                       constraints=constraints)

    @app.post("/api/run")
    def run():
        data = body()
        n = data.get("generation")
        made = folder.generations()
        if not isinstance(n, int) or isinstance(n, bool) or n < 1 or n > made[-1] + 1:
            raise StudioError(f"'generation' must be a whole number from 1 to {made[-1] + 1} "
                              f"(the generations made are {made})")
        return jsonify(runner.start(n)), 202

    @app.get("/api/run")
    def run_status():
        return jsonify(runner.status())

    return app


def serve(app, host: str = "127.0.0.1", port: int = 8765):
    """A threaded HTTP server for ``app`` (call ``serve_forever`` or ``shutdown`` on it).

    Requests are not logged (a generation page asks for one picture per offspring); errors are.
    """
    from werkzeug.serving import WSGIRequestHandler, make_server

    class Quiet(WSGIRequestHandler):
        def log_request(self, *args, **kwargs):
            pass

    try:
        return make_server(host, port, app, threaded=True, request_handler=Quiet)
    except OSError as exc:
        raise FameError(f"cannot serve on {host}:{port}: {exc.strerror or exc}") from None
