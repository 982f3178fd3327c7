"""Evaluations on real data: how well preprocessing recovers what the source knows."""

from __future__ import annotations

import tempfile

from .errors import FameError


def eval_contacts(data=None) -> dict:
    """Relation graphs of real models against their manifests' connections.

    Imports every model under ``data`` (default: the IKEA folder), detects
    contacts with default parameters, and reports how many relation graphs are
    connected and how many manifest connections are edges of the graph.
    """
    from .importer import import_shape
    from .preprocess import PreprocessParams, contacts
    from .datasets import ikea_models, manifest_connections
    from .shape import load_shape

    models = ikea_models(data)
    if not models:
        raise FameError("no models with manifest.json found (real data absent?)", data)
    params = PreprocessParams()
    rows, failed = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for model in models:
            try:
                shape = load_shape(import_shape(model, tmp))
            except FameError as exc:
                failed.append({"model": model.name, "error": str(exc)})
                continue
            c = contacts(shape, params)
            edges = {tuple(sorted(e)) for e in c["graph"]["edges"]}
            truth = manifest_connections(model)
            rows.append({"model": model.name, "parts": len(shape.parts),
                         "connected": c["graph"]["connected"],
                         "connections": len(truth), "recovered": len(truth & edges),
                         "missed": sorted(truth - edges), "extra_edges": len(edges - truth)})
    n_conn = sum(r["connections"] for r in rows)
    n_rec = sum(r["recovered"] for r in rows)
    return {"models": len(rows), "failed": failed,
            "connected": sum(r["connected"] for r in rows),
            "connected_share": round(sum(r["connected"] for r in rows) / max(len(rows), 1), 4),
            "connections": n_conn, "recovered": n_rec,
            "recovered_share": round(n_rec / max(n_conn, 1), 4), "per_model": rows}


def eval_models(models_dir, out_dir=None, data=None) -> dict:
    """Held-out, hybrid and IKEA evaluation of a folder of category models."""
    import sys

    from .functionality.evaluation import evaluate_models
    from .functionality.scoring import load_models

    result = evaluate_models(load_models(models_dir), out_dir, data,
                             log=lambda line: print(line, file=sys.stderr))
    result.pop("raw_scores")
    return result


def run(what: str, data=None, models=None, out=None) -> dict:
    """Run the evaluation ``what``."""
    if what == "models":
        if models is None:
            raise FameError("fame eval models needs --models DIR")
        return eval_models(models, out, data)
    return eval_contacts(data)
