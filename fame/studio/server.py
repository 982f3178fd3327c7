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
from . import views
from .folder import ResultsFolder, StudioError
from .runner import Runner

STATIC = Path(__file__).parent / "static"
TEMPLATES = Path(__file__).parent / "templates"
#: Largest request body accepted (a pick of every shape of a large generation fits many times).
MAX_BODY = 64 * 1024
#: URLs that answer JSON or files; every other URL is a page, and answers HTML even to refuse.
FILE_PREFIXES = ("/api/", "/thumb/", "/static/")


def config_schedule(workdir, configfile=None):
    """The config's label constraints per generation (``evolution.constraints``), as a function
    of the generation number; ``None`` where the config cannot be read."""
    import yaml

    from ..evolution.settings import constraints_schedule

    path = Path(configfile) if configfile else Path(workdir) / "config.yaml"
    try:
        evolution = (yaml.safe_load(path.read_text()) or {}).get("evolution") or {}
        given = evolution.get("constraints", [])
        lists = constraints_schedule(given, max(1, len(given)))
    except (OSError, ValueError, FameError, AttributeError):
        return None
    return lambda gen: list(lists[min(gen, len(lists)) - 1])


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

    from ..evolution.selections import (check_ids, check_labels, pickable, write_constraints,
                                        write_selection)
    from ..workflow import lock_holder

    workdir = Path(workdir).resolve()
    results_path = Path(results) if Path(results).is_absolute() else workdir / results
    selections_path = (Path(selections) if Path(selections).is_absolute()
                       else workdir / selections)
    folder = ResultsFolder(results_path, selections_path)
    runner = Runner(workdir, str(results), folder.root / "studio", snakefile, configfile, cores)
    app = Flask(__name__, static_folder=str(STATIC), static_url_path="/static",
                template_folder=str(TEMPLATES))
    app.config.update(folder=folder, runner=runner, MAX_CONTENT_LENGTH=MAX_BODY)
    schedule = config_schedule(workdir, configfile)
    # the options of `fame replaced restore` for this evolution, as the user would type them
    restore_options = "".join(
        f" --{flag} {value}" for flag, value, default in (
            ("results", results, "results"), ("selections", selections, "selections"),
            ("snakefile", snakefile, None), ("configfile", configfile, None))
        if value is not None and str(value) != default)

    def is_page(path: str) -> bool:
        """Whether a URL is a page a browser shows (every other answer is JSON or a file)."""
        return not path.startswith(FILE_PREFIXES)

    def answer(message: str, status: int, link=None):
        """A refusal: a page that says it for a page's URL, else JSON ``{"error": ...}``."""
        if is_page(request.path):
            return render_template("missing.html", message=message, status=status,
                                   link=link), status
        return jsonify(error=message), status

    @app.errorhandler(StudioError)
    def refused(exc):
        return answer(known(str(exc)), exc.status, exc.link)

    def known(message: str) -> str:
        """An error as the user knows its files: relative to the workflow's folder."""
        for root in (folder.root, workdir):
            message = message.replace(f"{root}/", "")
        return message

    @app.errorhandler(FameError)
    def bad_input(exc):
        return answer(known(str(exc)), 400)

    @app.errorhandler(404)
    def not_found(exc):
        return answer(f"no such page: {request.path}", 404)

    @app.errorhandler(405)
    def not_allowed(exc):
        return answer(f"{request.method} is not allowed on {request.path}", 405)

    @app.errorhandler(413)
    def too_large(exc):
        return answer(f"the request body is larger than {MAX_BODY // 1024} KB", 413)

    def revalidated(response, tag: str):
        """A response the browser keeps but asks about again each time (ETag ``tag``)."""
        response.set_etag(tag)
        response.headers["Cache-Control"] = "no-cache"
        return response.make_conditional(request)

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
        folder.locate(sid)  # dropped candidates have a page too: it says why
        return render_template("shape.html")

    @app.get("/lineage")
    def lineage_page():
        return render_template("lineage.html")

    @app.get("/replaced")
    def replaced_list_page():
        return render_template("replaced.html")

    @app.get("/replaced/<name>")
    def replaced_page(name):
        folder.replaced(name)
        return render_template("replaced.html")

    # ------------------------------------------------------------------ API
    @app.get("/api/generations")
    def generations():
        return jsonify(generations=folder.generations(), replaced=len(folder.replaced_plans()))

    @app.get("/api/replaced")
    def replaced_list():
        return jsonify(views.replaced_plans(folder))

    @app.get("/api/replaced/<name>")
    def replaced(name):
        return jsonify(views.replaced_plan(folder, name, restore_options))

    @app.get("/thumb/replaced/<name>/<sid>.png")
    def replaced_thumbnail(name, sid):
        path = folder.replaced_thumbnail(name, sid)
        return revalidated(send_file(path, mimetype="image/png", etag=False, max_age=0,
                                     conditional=False), folder.version(path))

    @app.get("/api/generation/<int:n>")
    def generation(n):
        return jsonify(views.generation(folder, n, schedule))

    @app.get("/api/shape/<sid>")
    def shape(sid):
        return jsonify(views.shape(folder, sid))

    @app.get("/api/model/<sid>.glb")
    def model(sid):
        from flask import make_response

        tag = folder.version(*folder.model_files(sid))
        if tag in request.if_none_match:
            return revalidated(make_response("", 304), tag)
        response = make_response(folder.glb(sid))
        response.mimetype = "model/gltf-binary"
        response.headers["Content-Disposition"] = f"attachment; filename={sid}.glb"
        return revalidated(response, tag)

    @app.get("/api/export/<sid>.<fmt>")
    def export(sid, fmt):
        """A shape to download as GLB, OBJ (a zip of the OBJ and its MTL), PLY or STL
        (:func:`fame.geometry.export.download`)."""
        from flask import make_response

        from ..geometry.export import FORMATS, download
        from ..geometry.shape import load_shape

        if f".{fmt}" not in FORMATS:
            raise StudioError(f"unknown export format {fmt!r}; expected one of "
                              f"{', '.join(f[1:] for f in FORMATS)}", 404)
        files = folder.model_files(sid)
        tag = f"{folder.version(*files)}-{fmt}"
        if tag in request.if_none_match:
            return revalidated(make_response("", 304), tag)
        name, media_type, data = download(load_shape(files[0]), fmt)
        response = make_response(data)
        response.mimetype = media_type
        response.headers["Content-Disposition"] = f"attachment; filename={name}"
        return revalidated(response, tag)

    @app.get("/api/lineage")
    def lineage():
        return jsonify(views.lineage(folder))

    @app.get("/thumb/<int:n>/<sid>.png")
    def thumbnail(n, sid):
        path = folder.thumbnail(n, sid)
        return revalidated(send_file(path, mimetype="image/png", etag=False, max_age=0,
                                     conditional=False), folder.version(path))

    @app.post("/api/generation/<int:n>/selection")
    def select(n):
        """Write the picks of generation ``n`` (the next one's parents) and, when given, the
        next generation's label constraints; nothing is written unless both are valid."""
        folder.generation_dir(n)
        data = body()
        running = runner.status()
        if running["state"] == "running":
            raise StudioError(
                f"generation {running['generation']} is running: it breeds from the picks and "
                "constraints saved when it was asked for and keeps them; save these after it "
                "ends (the next run then breeds from them)", 409)
        busy = lock_holder(workdir)
        if busy:
            raise StudioError(f"picks are not saved while a run goes on: {busy}", 409)
        ids = data.get("ids")
        try:
            check_ids(ids, n, None, "'ids'")
            unpickable = []  # every id that cannot be picked, each with why
            for sid in ids:
                try:
                    if folder.shape_generation(sid) != n:
                        unpickable.append((f"{sid!r} is not a shape of generation {n}", 400))
                except StudioError as exc:
                    unpickable.append((str(exc), exc.status))
            if unpickable:
                raise StudioError("; ".join(m for m, _ in unpickable),
                                  max(status for _, status in unpickable))
            check_ids(ids, n, pickable(n, folder.root), "'ids'")
        except StudioError:
            raise
        except FameError as exc:
            raise StudioError(str(exc)) from None
        constraints = data.get("constraints")
        if constraints is not None:
            constraints = check_labels(constraints, f"gen{n + 1}.constraints.txt")
        # The constraints go first: a picks file on disk means the whole save is there.
        written = []
        if constraints is not None:
            written.append(write_constraints(n + 1, constraints, selections_path))
        written.insert(0, write_selection(n, ids, selections_path, folder.root))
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
