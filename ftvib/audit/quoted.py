"""Quoted percentages whose parameter range the paper does not print (audit step 4).

Sec. 3.1 quotes how much ``omega_sigma_1..3`` change as ``CM``, ``ThetaM`` (and, in one
reading, ``Jz``) increase, but the ranges are in Fig. 3, which the text does not contain.
Judging those amounts over an assumed range would make the verdict an artefact of the
range.  The range-free test used here: find the factor ``f`` by which the parameter must
grow from its basic value for the *first* quoted change to be reproduced exactly, then
compare the *other* quoted changes with the computed ones at that same ``f``.  The pattern
either holds at one range (the statement is consistent with the equations, for a range the
reader is told) or no range reproduces it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ftvib.free.parametric import sweep
from ftvib.model.beam import Beam

#: Largest growth factor searched.
MAX_FACTOR = 10.0


@dataclass(frozen=True)
class Match:
    """Where the first quoted change is reproduced.

    Attributes
    ----------
    factor : float or None
        Growth factor of the parameter (None if no factor up to :data:`MAX_FACTOR` gives it).
    changes : tuple of float
        Computed relative changes of ``omega_sigma_1..3`` from 1x to ``factor`` x.
    """

    factor: float | None
    changes: tuple[float, ...]


def changes_at(beam: Beam, parameter: str, factor: float, hold: str = "CM") -> np.ndarray:
    """Relative change of ``omega_sigma_1..3`` as ``parameter`` grows by ``factor``."""
    basic = float(getattr(beam, parameter))
    s = sweep(parameter, [basic, basic * factor], beam, 3, hold)
    return s.omega[1] / s.omega[0] - 1.0


def match_first(beam: Beam, parameter: str, index: int, target: float, hold: str = "CM") -> Match:
    """Return the growth factor at which ``|change of omega_sigma_(index+1)|`` equals ``target``.

    Bisection on ``ln f`` in ``(0, ln MAX_FACTOR]``; the change is monotone in ``f`` for a
    single stiffness or mass (Rayleigh), which the bracket check confirms.
    """
    limit = MAX_FACTOR
    if hold == "CS" and beam.zM == 0.0:
        hold = "CM"  # CS = CM: the two readings coincide
    if hold == "CS":  # CM = CS - zM^2 Jz must stay positive
        limit = min(limit, 0.999 * beam.CS / (beam.zM**2 * beam.Jz))

    def size(f: float) -> float:
        return abs(float(changes_at(beam, parameter, f, hold)[index]))

    if size(limit) < target:
        return Match(None, tuple(float(c) for c in changes_at(beam, parameter, limit, hold)))
    lo, hi = 0.0, float(np.log(limit))
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if size(float(np.exp(mid))) < target:
            lo = mid
        else:
            hi = mid
    f = float(np.exp(hi))
    return Match(f, tuple(float(c) for c in changes_at(beam, parameter, f, hold)))
