"""End supports and spans of the beam: the kinds of support and a continuous beam's spans.

The paper's beam (Sec. 2, Eq. 12) has fork supports at both ends: ``w = v = theta = 0``,
the bending rotations free and warping free, so that the natural conditions give
``w'' = v'' = theta'' = 0``.  The other kinds fix more of the six end quantities
``w, w', v, v', theta, theta'`` (:data:`FIXED`); what a kind leaves free is governed by the
natural boundary condition of the energy (shear force, bending moment, torque, bimoment):

============================  ==========================================================
kind                          fixed at the end
============================  ==========================================================
``fork``                      ``w = v = theta = 0`` (the paper's support)
``clamped``                   ``w = w' = v = v' = theta = theta' = 0`` (warping restrained)
``fork-warping-fixed``        ``w = v = theta = theta' = 0`` (a fork with warping restrained)
``free``                      nothing
============================  ==========================================================

The intermediate supports of a continuous beam are forks across which ``w', v'``,
``theta'`` (the slopes and warping) are continuous.  No equation is solved here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ftvib.derivation import cases
from ftvib.model.errors import InputError

#: The support kinds of an end, in the order messages list them
#: (:data:`ftvib.derivation.cases.SUPPORT_KINDS`, the table the derivation reads).
SUPPORT_KINDS: tuple[str, ...] = tuple(cases.SUPPORT_KINDS)

#: The end quantities each kind fixes, named as the dof components of the finite-element check
#: (``w``, ``dw`` = w', ``v``, ``dv`` = v', ``theta``, ``dtheta`` = theta', the warping).
FIXED: dict[str, tuple[str, ...]] = {
    kind: tuple(
        f"d{name[:-1]}" if name.endswith("'") else name
        for name in cases.END_DISPLACEMENTS
        if name in kinematic
    )
    for kind, kinematic in cases.SUPPORT_KINDS.items()
}

#: Most spans of a continuous beam accepted.
MAX_SPANS = 20


@dataclass(frozen=True)
class Supports:
    """The end supports and the spans of a beam (SI units).

    Attributes
    ----------
    left, right : str
        The kind of support at ``x = 0`` and at the far end, one of :data:`SUPPORT_KINDS`.
    spans : tuple of float
        The span lengths in m, left to right; one entry for a single span.  Intermediate
        supports are forks with continuous slopes and warping.

    Raises
    ------
    InputError
        Naming ``supports.left``, ``supports.right`` or ``supports.spans[i]`` for an unknown
        kind, a beam that is not held (free at both ends, or one span held by one fork, which
        turns about it), or a span that is not a positive finite length.
    """

    left: str = "fork"
    right: str = "fork"
    spans: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        """Check the kinds, their combination and the spans."""
        for end in ("left", "right"):
            kind = getattr(self, end)
            if kind not in SUPPORT_KINDS:
                raise InputError(
                    f"supports.{end}",
                    f"unknown support {str(kind)[:40]!r}; allowed: {', '.join(SUPPORT_KINDS)}",
                )
        if not self.spans:
            raise InputError("supports.spans", "needs at least one span")
        if len(self.spans) > MAX_SPANS:
            raise InputError(
                "supports.spans", f"has {len(self.spans)} spans; at most {MAX_SPANS} allowed"
            )
        for i, length in enumerate(self.spans, 1):
            field = f"supports.spans[{i}]"
            if isinstance(length, bool) or not isinstance(length, (int, float)):
                raise InputError(field, "must be a length")
            if not (math.isfinite(length) and length > 0):
                raise InputError(field, f"must be a positive length (got {length!r} m)")
        if self.left == "free" and self.right == "free":
            raise InputError(
                "supports.right", "a beam free at both ends is not supported; fix one end"
            )
        free_end = "left" if self.left == "free" else "right" if self.right == "free" else None
        other = self.right if free_end == "left" else self.left
        if free_end and len(self.spans) == 1 and other != "clamped":
            raise InputError(
                f"supports.{free_end}",
                f"a single span free at one end and {other!r} at the other turns about the "
                "fork (a mechanism); clamp the other end or add a span",
            )

    @property
    def length(self) -> float:
        """Total length of the beam in m (the sum of the spans)."""
        return math.fsum(self.spans)

    @property
    def piers(self) -> tuple[float, ...]:
        """Positions in m of the intermediate supports (empty for a single span)."""
        edges: list[float] = []
        total = 0.0
        for length in self.spans[:-1]:
            total += length
            edges.append(total)
        return tuple(edges)

    @property
    def is_paper(self) -> bool:
        """Whether these are the paper's supports: one span with forks at both ends."""
        return self.left == "fork" and self.right == "fork" and len(self.spans) == 1

    def describe(self) -> str:
        """One line for messages and text output, e.g. ``clamped-fork, spans 20 + 30 m``."""
        spans = " + ".join(f"{s:g}" for s in self.spans)
        return f"{self.left}-{self.right}, span{'s' if len(self.spans) > 1 else ''} {spans} m"
