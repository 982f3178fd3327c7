"""Whether an offspring makes sense as one piece of furniture, beyond its geometry.

Each check of this package looks at a whole shape (or at the partial shape of one
category) and returns :class:`Finding` objects, one per thing it measured, each
with its figure, the limit it is held against and, where it fails, a reason that
names the part or parts to blame. :mod:`fame.sense.checks` runs them all on an
offspring, in a fixed order, and the first failure drops it with that reason.

The checks:

* :mod:`fame.sense.prior`: the arrangement prior learned from real furniture
  (``arrangement``);
* :mod:`fame.sense.ends`: every long part's ends meet what they met in their source,
  and nothing that stood on the floor stands on another object's board
  (``loose_end``, ``standing_on_board``);
* :mod:`fame.sense.heights`: a seat at a height people sit at, with room to sit on
  (``seat_height``, ``seat_depth``);
* :mod:`fame.sense.backs`: a back that fits its seat, as wide, as deep and where it
  stood in its source, and one back per seat (``back_width``, ``back_depth``,
  ``back_place``, ``doubled_back``);
* :mod:`fame.sense.jobs`: every part has a job (``idle_part``);
* :mod:`fame.sense.structure`: one support structure per piece
  (``doubled_structure``, ``two_objects``, ``unsupported_board``,
  ``overhanging_board``);
* :mod:`fame.sense.spaces`: people-sized spaces for every function, in metres,
  and stability in use;
* :mod:`fame.sense.crossing`: nothing passes through anything, and only parts
  meant to stand on the floor do (``crossing``, ``floor_part``).
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class Finding:
    """One measured check on one shape.

    Attributes
    ----------
    check : str
        The check's name, e.g. ``seated_adult`` or ``arrangement``.
    passed : bool
        Whether the shape passes it.
    figure : float or None
        What was measured (a share, metres, a log-likelihood, ...).
    limit : float or None
        What ``figure`` is held against.
    detail : str
        One sentence: what was measured; where it fails, why, naming the parts.
    parts : list of int
        The parts it names (the culprits where it fails).
    """

    check: str
    passed: bool
    figure: float | None = None
    limit: float | None = None
    detail: str = ""
    parts: list = field(default_factory=list)

    def as_dict(self) -> dict:
        """The finding as a JSON-ready dict (figures rounded to 4 decimals)."""
        def r(x):
            return None if x is None else round(float(x), 4)

        return {"check": self.check, "passed": bool(self.passed), "figure": r(self.figure),
                "limit": r(self.limit), "detail": self.detail,
                "parts": [int(p) for p in self.parts]}

    @property
    def reason(self) -> str:
        """The drop reason of a failed finding: ``CHECK: detail``."""
        return f"{self.check}: {self.detail}"
