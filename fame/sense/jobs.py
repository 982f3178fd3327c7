"""Every part has a job: it serves a function, or it carries or joins parts that do.

A part *serves* when it has a functional label (:data:`~fame.sense.base.FUNCTIONAL`:
a seat, a back, a top, a wheel, ...). Another part *carries or joins* when it lies on
the structure between the ground and the functional parts: the relation graph is
pruned, again and again, of the unlabelled or ``support`` parts that are off the
ground and touch at most one remaining part (a post rising out of a top with
nothing on it, a rail that joins nothing, a bar hanging from a leg); and what is
left of the ground's parts must reach a functional part (a leg set standing on its
own beside a cabinet carries nothing). What was pruned is *idle* (:func:`idle_parts`):
the check ``idle_part`` fails and names it.

An *accessory* is spared: a part that touched one part in its original shape too
(a pillow on a mattress, a basket's rim, a stroller's canopy, a stool's footrest)
and still touches a part of that same shape. Such a part was designed to hang off its
host; a part that joined two parts in its source and now joins one has lost its job.
An unlabelled part whose job was to hold parts of some functional labels (a chair's
back frame holds its ``leaning`` slats and stands on its ``sitting`` seat; a cart's posts
hold its ``placement`` board and ``storage`` basket) has *lost its job* where it touches
no part of any of those labels any more (a back frame without its slats standing in a
desk). Legs and other ``support`` parts carry whatever stands on them, and parts that
held no functional part in their source (stretchers, rails between legs) are not judged
so.

A *push handle* (a ``grasping`` part whose original shape rolls: some of its
``rolling`` parts on the floor) has a job only where the offspring rolls too: on a
shape without wheels on the floor it is idle (a cart's handle frame left over a
table, or inside a console).
On the library (seeds 1, 2 and 7, every category) no part is idle.
"""

from __future__ import annotations

import networkx as nx

from . import Finding
from .base import FUNCTIONAL, View


def accessory(view: View, pid: int, neighbours) -> bool:
    """Whether part ``pid`` is an accessory (see the module doc): a leaf in its original
    shape too, and still touching a part of that shape (``neighbours``, its current ones)."""
    origin = view.origins[pid]
    if not any(view.origins[n] == origin for n in neighbours):
        return False
    source = view.source_view(origin)
    if source is None:
        return False
    sp = view.source_parts[pid]
    return sp in source.graph and source.graph.degree(sp) <= 1


def rolls(view: View) -> bool:
    """Whether a shape rolls: some of its ``rolling`` parts stand on the floor."""
    return any(view.label(p) == "rolling" for p in view.grounded)


def push_handles(view: View) -> list:
    """The push handles with nothing to push (see the module doc)."""
    if rolls(view):
        return []
    out = []
    for pid in view.part:
        source = view.source_view(view.origins[pid])
        if view.label(pid) == "grasping" and source is not None and source is not view \
                and rolls(source):
            out.append(pid)
    return out


def lost_jobs(view: View) -> list:
    """The unlabelled parts that no longer touch a part of the functional labels they held
    in their original shape (see the module doc)."""
    out = []
    for pid in view.part:
        source = view.source_view(view.origins[pid])
        sp = view.source_parts[pid]
        if view.label(pid) is not None or source is None or source is view \
                or sp not in source.graph:
            continue
        held = {source.label(q) for q in source.graph[sp]} & set(FUNCTIONAL)
        if held and not held & {view.label(q) for q in view.graph[pid]}:
            out.append(pid)
    return out


def idle_parts(view: View) -> list:
    """The parts of a shape with no job, in the order they were found (see the module doc)."""
    g = view.graph.copy()
    handles = push_handles(view)
    idle = handles + [p for p in lost_jobs(view) if p not in handles]
    functional = {p for p in g if view.label(p) in FUNCTIONAL and p not in idle}
    g.remove_nodes_from(idle)
    while True:
        loose = sorted(p for p in g if p not in functional and p not in view.grounded
                       and g.degree(p) <= 1 and not accessory(view, p, list(g[p])))
        if not loose:
            break
        idle += loose
        g.remove_nodes_from(loose)
    for comp in nx.connected_components(g):
        if not comp & functional:
            idle += sorted(comp)
    return idle


def check(view: View) -> Finding:
    """``idle_part``: fails where some part has no job, naming the parts."""
    idle = idle_parts(view)
    if not idle:
        return Finding("idle_part", True, 0, 0, "every part serves a function or carries "
                       "or joins parts that do")
    one = len(idle) == 1
    names = ", ".join(view.describe(p) for p in idle[:3]) + ("" if len(idle) <= 3 else
                                                             f" and {len(idle) - 3} more")
    return Finding("idle_part", False, len(idle), 0,
                   f"{names} serve{'s' if one else ''} no function and "
                   f"{'carries' if one else 'carry'} or join{'s' if one else ''} nothing "
                   "that does", idle)
