"""``fame export``: a shape as GLB, OBJ (+ MTL), PLY or STL for other programs."""

from __future__ import annotations

import sys


def cmd_export(args):
    """Write the shape ``args.shape`` to ``args.output`` in the format its suffix names.

    The target is checked before the shape is read, and every file is written
    atomically (:func:`fame.geometry.export.export_shape`), so a bad input
    writes nothing.
    """
    from ..geometry.export import check_target, export_shape, load_exportable

    check_target(args.output, args.shape)
    written = export_shape(load_exportable(args.shape), args.output, args.shape)
    print(f"wrote {', '.join(str(p) for p in written)}", file=sys.stderr)
