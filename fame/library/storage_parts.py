"""Building blocks of the storage, rolling and hanging generators.

Tubes swept along paths (handles, hooks, frames), lofts between rings, bent
plates (canopies, saddles), fork casters, open boxes and wire baskets, and the
board-built case of shelves, cabinets and tv benches with the zones that fill
its columns (open shelves, doors, drawers, with or without handles), grids of
square compartments and frames of corner posts. Every helper returns closed
trimesh meshes in metres, +Z up, with the front towards -Y; pieces that join
touch face to face unless a docstring says otherwise.

The pieces live in modules beside this one and are re-exported here:
:mod:`fame.library.swept_parts` (tubes, lofts, arcs, hooks, push handles,
bent plates), :mod:`fame.library.carrier_parts` (fork casters, open boxes,
wire baskets), :mod:`fame.library.case_parts` (the case, its shell and base,
columns, grids and corner posts) and :mod:`fame.library.zone_parts` (open
shelves, doors and drawers in a column's zones).
"""

from __future__ import annotations

from .carrier_parts import fork_caster, fork_height, open_box, wire_box
from .case_parts import (BASES, LEG_STYLES, Case, add_base, add_grid, add_shell, base_height,
                         case_shell, corner_posts, even_heights, split_columns)
from .swept_parts import arc_points, bent_plate, j_hook, loft, push_handle, rounded, tube
from .zone_parts import GAP, HANDLE_STYLES, PROUD, add_zone

__all__ = ["fork_caster", "fork_height", "open_box", "wire_box", "BASES", "LEG_STYLES", "Case",
           "add_base", "add_grid", "add_shell", "base_height", "case_shell", "corner_posts",
           "even_heights", "split_columns", "arc_points", "bent_plate", "j_hook", "loft",
           "push_handle", "rounded", "tube", "GAP", "HANDLE_STYLES", "PROUD", "add_zone"]
