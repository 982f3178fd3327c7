"""``fame replaced``: the plans a new pick or constraint replaced, listed and restored."""

from __future__ import annotations

import json


def cmd_replaced_list(args):
    from ..evolution.replaced import listing

    plans = listing(args.results)
    if args.json:
        print(json.dumps(plans))
        return
    if not plans:
        print(f"no replaced plans in {args.results}/replaced/")
        return
    for e in plans:
        by = e["replaced_by"]
        by = f"by plan {by['tag']} of generation {by['generation']}" if by else "by another plan"
        picks = ", ".join(e["selected"] or []) or "unknown"
        print(f"{e['name']}: generation {e['generation']}, plan {e['tag']}, replaced "
              f"{e['replaced_at'] or 'at an unknown time'} {by}; {e['offspring']} valid "
              f"offspring of {e['candidates']} candidates; bred from {picks} "
              f"({e['selected_by'] or 'picked by an unknown rule'}); constraints "
              f"{', '.join(e['constraints'] or []) or 'none'}"
              + ("" if e["whole"] else "; not whole (no crossover.json): cannot be restored"))


def cmd_replaced_restore(args):
    from ..evolution.replaced import restore

    extra = []
    if args.snakefile:
        extra += ["--snakefile", args.snakefile]
    if args.configfile:  # last: it takes every value that follows
        extra += ["--configfile", args.configfile]
    done = restore(args.name, args.results, args.selections, args.workdir, extra, args.cores)
    print(f"restored {', '.join(done['restored'])}"
          + (f"; the plans in their place are now under replaced/ ({', '.join(done['set_aside'])})"
             if done["set_aside"] else ""))
