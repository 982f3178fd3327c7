"""All the sense checks of one shape, in one fixed order (:data:`ORDER`).

:func:`geometric` runs the checks that need only the shape and the original shapes
its parts came from (every one of :mod:`fame.sense` but the arrangement prior);
:func:`arrangement` judges the partial shape of each category an offspring is scored
on under that category's prior, and the meetings of groups of different origin.
:func:`first_failure` gives the reason an offspring is dropped for.
"""

from __future__ import annotations

from . import Finding
from .base import View

#: The checks, in the order they are run and reported.
ORDER = ("crossing", "floor_part", "dangling_support", "doubled_structure", "two_objects",
         "unsupported_board", "overhanging_board", "loose_end", "standing_on_board",
         "idle_part", "seat_height", "seat_depth", "back_width", "back_depth", "back_place",
         "back_contact", "doubled_back", "seated_adult", "lying_adult", "knee_space",
         "placement_room", "compartment_reach", "cart_handle", "wheels_on_ground",
         "loaded_stability", "arrangement", "meeting")


def geometric(shape, graph=None, sources=None, solids=None, stop: bool = False) -> list:
    """The findings of every check but the arrangement prior's, in :data:`ORDER`.

    Parameters
    ----------
    shape : fame.geometry.shape.Shape
        With its parts' labels.
    graph : networkx.Graph, optional
        Its relation graph (from its contacts); box adjacency where not given.
    sources : dict, optional
        Original shape id -> shape: the originals its parts came from.
    solids : dict, optional
        Part id -> :class:`~fame.geometry.solids.Solid`, shared with other checks.
    stop : bool
        Stop at the first family of checks that fails (a dropped candidate needs
        one reason, a shown shape every figure).

    Returns
    -------
    list of Finding
    """
    from . import backs, crossing, ends, heights, jobs, spaces, structure

    view = View(shape, graph, sources)
    solids = {} if solids is None else solids
    out = []
    for run in (lambda: crossing.check(view, solids), lambda: structure.check(view),
                lambda: ends.check(view),
                lambda: [jobs.check(view)],
                lambda: [heights.check(view), heights.depth_check(view)],
                lambda: backs.check(view),
                lambda: spaces.spaces(shape, solids)):
        found = run()
        out += found
        if stop and any(not f.passed for f in found):
            break
    return sorted(out, key=lambda f: ORDER.index(f.check) if f.check in ORDER else len(ORDER))


def arrangement(shape, priors: dict, partials: dict, sources=None) -> list:
    """The arrangement prior's findings: per category scored (``partials``: category ->
    the part ids of its best partial shape), the partial shape under that category's
    prior (``priors``: category -> prior), then the meetings of groups of different
    origin."""
    from . import prior

    out = []
    judged = [c for c in sorted(partials) if c in priors]
    for category in judged:
        f = prior.check(shape, priors[category], partials[category])
        f.detail = f"as a {category}: {f.detail}"
        out.append(f)
    if sources:  # the meetings' ranges come from the prior of the first category judged
        out += prior.meetings(shape, sources, priors[judged[0]] if judged else None)
    return out


def first_failure(findings) -> Finding | None:
    """The first failed finding (in :data:`ORDER`), or ``None``."""
    return next((f for f in findings if not f.passed), None)


def summary(findings) -> list:
    """The findings as JSON-ready dicts, for ``candidates.json``, records and the audit."""
    return [f.as_dict() for f in findings]


__all__ = ["ORDER", "geometric", "arrangement", "first_failure", "summary", "Finding"]
