"""Ranking by functionality scores and gallery contact sheets (seed 4.4, 6.1).

Shapes are ranked by their functional plausibility ``s_p`` (or their
multi-functionality ``s_m``) from their score artefacts
(``schemas/scores.schema.json``); ties go to the other score, then to the id,
so a ranking is deterministic. The gallery is a contact sheet of the ranked
shapes: each tile gives the rank and id, ``s_p`` and ``s_m``, and the
functionality labels the shape carries, parts coloured by label with one
legend (:func:`fame.views.render.render_sheet`: one camera and light for every tile).
"""

from __future__ import annotations

from pathlib import Path

from ..errors import FameError

#: Scores a ranking can sort by.
RANK_KEYS = ("s_p", "s_m")


def labels_carried(shape) -> list:
    """The functionality labels a shape's parts carry, sorted by name."""
    from .render import labels_present

    return sorted(label for label in labels_present([shape]) if label)


def rank(entries, by: str = "s_p") -> list:
    """Entries ``{"id", "s_p", "s_m", ...}`` sorted best first, with their ``rank`` (1, 2, ...).

    Raises
    ------
    FameError
        If ``by`` is not a score.
    """
    if by not in RANK_KEYS:
        raise FameError(f"cannot rank by {by!r}; choose from {', '.join(RANK_KEYS)}")
    other = "s_m" if by == "s_p" else "s_p"
    ordered = sorted(entries, key=lambda e: (-e[by], -e[other], e["id"]))
    return [{**e, "rank": k + 1} for k, e in enumerate(ordered)]


def ranked_artefact(shapes, scores, by: str = "s_p") -> dict:
    """The ``ranked.json`` artefact (``schemas/ranked.schema.json``).

    Parameters
    ----------
    shapes : list of fame.geometry.shape.Shape
    scores : dict
        Shape id -> its score artefact.

    Raises
    ------
    FameError
        If a shape has no scores.
    """
    missing = sorted(s.id for s in shapes if s.id not in scores)
    if missing:
        raise FameError(f"no scores for shapes {missing}")
    entries = [{"id": s.id, "s_p": scores[s.id]["s_p"], "s_m": scores[s.id]["s_m"],
                "method": scores[s.id]["method"], "labels": labels_carried(s)} for s in shapes]
    return {"format": "fame-ranked/1", "by": by, "shapes": rank(entries, by)}


def caption(entry) -> str:
    """A gallery caption: ``s_p 0.95 · s_m 2`` and the labels present."""
    labels = ", ".join(entry["labels"]) or "no labels"
    return f"#{entry['rank']}  s_p {entry['s_p']:.2f} · s_m {entry['s_m']}\n{labels}"


def render_gallery(shapes, ranked: dict, png, title: str | None = None,
                   columns: int | None = None, tile: int = 300, limit: int | None = None) -> list:
    """Draw the ranked shapes, best first, as a gallery sheet.

    Parameters
    ----------
    shapes : list of fame.geometry.shape.Shape
        At least the shapes of ``ranked``.
    ranked : dict
        A ``ranked.json`` artefact (:func:`ranked_artefact`).
    limit : int, optional
        Draw only the first shapes of the ranking.

    Returns
    -------
    list of str
        The ids drawn, in order.
    """
    from .render import render_sheet

    by_id = {s.id: s for s in shapes}
    entries = ranked["shapes"][:limit]
    missing = [e["id"] for e in entries if e["id"] not in by_id]
    if missing:
        raise FameError(f"ranked shapes {missing} are not among the shapes given")
    if not entries:
        raise FameError("nothing to draw: the ranking is empty")
    render_sheet([by_id[e["id"]] for e in entries], png, columns=columns, tile=tile,
                 title=title, captions=[caption(e) for e in entries])
    return [e["id"] for e in entries]


def read_scores(directory, ids) -> dict:
    """Score artefacts ``DIR/ID.json`` of some shapes (validated)."""
    from ..schemas import read_json

    out = {}
    for sid in ids:
        path = Path(directory) / f"{sid}.json"
        if not path.is_file():
            raise FameError(f"no score artefact for shape {sid!r}", path)
        out[sid] = read_json(path, "scores")
    return out


def experiment_gallery(hybrids_dir, scores_dir, run: str, rank_by: str, fraction: float,
                       seed: int, output) -> dict:
    """Rank the hybrids of the partial-matching experiment, select the distinct ones, draw them.

    Parameters
    ----------
    hybrids_dir : path
        The hybrids (``ID.json`` + ``ID.ply``).
    scores_dir : path
        Their score artefacts ``ID/RUN.json``; ``run`` picks the search.
    output : object
        With paths ``ranked`` (``ranked.json``), ``diverse`` (``diverse.json``
        of the hybrids) and ``gallery`` (the PNG).
    """
    from . import lfd
    from ..atomic import write_json
    from .diversity import diverse_artefact
    from .render import shape_files
    from ..schemas import read_json, validate
    from ..geometry.shape import load_shape

    shapes = [load_shape(p) for p in shape_files(hybrids_dir)]
    scores = {}
    for s in shapes:
        path = Path(scores_dir) / s.id / f"{run}.json"
        if not path.is_file():
            raise FameError(f"no {run} scores for hybrid {s.id!r}", path)
        scores[s.id] = read_json(path, "scores")
    ranked = ranked_artefact(shapes, scores, rank_by)
    validate(ranked, "ranked")
    write_json(output.ranked, ranked)
    diverse = diverse_artefact([s.id for s in shapes],
                               lfd.pairwise([lfd.descriptor(s) for s in shapes]), fraction, seed)
    validate(diverse, "diverse")
    write_json(output.diverse, diverse)
    render_gallery(shapes, ranked, output.gallery, title=f"Hybrids ranked by {rank_by} ({run})")
    return ranked
