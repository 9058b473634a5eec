"""The parametric study of Sec. 3.1 as evidence for the paper's claims.

The paper varies one of ``Jz, Jd, CM, m, ThetaM`` at a time (the other four at their basic
values, ``l``, ``Jy``, ``zM`` fixed) and plots the three first coupled frequencies
``omega_sigma_1..3`` (Fig. 3, not reproduced in the text).  Here they are the three lowest
coupled frequencies over all ``n`` and both roots of Eq. (11), computed by
:func:`ftvib.free.parametric.sweep` on a geometric grid over a range of the parameter.

Ranges: the paper prints one, ``m`` from 2000 to 2740 kp s^2/m^2; the others are not
printed (Fig. 3 is missing from the text).  :data:`RANGE_SETS` are the ranges tried: the
``primary`` set is the parametric study's (:data:`ftvib.free.parametric.PAPER_M_RANGE` for ``m``,
:data:`ftvib.free.parametric.RANGE_FACTORS` times the basic value for the others), the others
are there so that a verdict can be said to hold, or not, for every reasonable range.

Two readings of "``Jz`` varies": ``CM`` held fixed (the paper lists ``CM`` among the basic
values) or ``CS = CM + zM^2 Jz`` held fixed, ``CM = CS0 - zM^2 Jz``; the second needs
``CM > 0`` and so limits ``Jz`` to below ``CS0 / zM^2`` (about 1.28x the basic value for the
paper's bridge): its range is clipped where ``CM`` would fall below :data:`CM_FLOOR` of its
basic value.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ftvib.free.parametric import FIG3_PARAMETERS, PAPER_M_RANGE, RANGE_FACTORS, sweep
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.model.units import KP

#: The parameters varied in Sec. 3.1.
STUDY_PARAMETERS: tuple[str, ...] = FIG3_PARAMETERS

#: Number of coupled frequencies studied (omega_sigma_1..3).
N_FREQUENCIES = 3

#: Grid points over a range (geometric).
N_POINTS = 9

#: In the "CS fixed" reading of a Jz variation, CM may not fall below this fraction of its
#: basic value.
CM_FLOOR = 0.1

#: The paper's printed range of m (kp s^2/m^2), Sec. 3.1.
PAPER_M_RANGE_KP: tuple[float, float] = PAPER_M_RANGE


@dataclass(frozen=True)
class RangeSet:
    """Ranges of the varied parameters, as factors of the basic values.

    Attributes
    ----------
    name : str
        Short name.
    description : str
        What the ranges are and where they come from.
    factors : dict of str to (float, float)
        Parameter -> (low, high) factor of the basic value.
    m_absolute_kp : (float, float) or None
        If given, the range of ``m`` in kp s^2/m^2 (overrides ``factors["m"]``).
    """

    name: str
    description: str
    factors: dict[str, tuple[float, float]]
    m_absolute_kp: tuple[float, float] | None = None

    def bounds(self, beam: Beam, parameter: str) -> tuple[float, float]:
        """Return the (low, high) values of ``parameter`` in SI."""
        if parameter == "m" and self.m_absolute_kp is not None:
            return self.m_absolute_kp[0] * KP, self.m_absolute_kp[1] * KP
        lo, hi = self.factors[parameter]
        base = getattr(beam, parameter)
        return lo * base, hi * base


def _uniform(lo: float, hi: float) -> dict[str, tuple[float, float]]:
    return {p: (lo, hi) for p in STUDY_PARAMETERS}


#: The range sets tried; the first is the primary one.
RANGE_SETS: tuple[RangeSet, ...] = (
    RangeSet(
        "primary",
        f"m {PAPER_M_RANGE_KP[0]:g}..{PAPER_M_RANGE_KP[1]:g} kp s^2/m^2 as printed; the others "
        f"{RANGE_FACTORS[0]:g}x..{RANGE_FACTORS[1]:g}x the basic value (not printed), as in "
        "ftvib.free.parametric",
        _uniform(*RANGE_FACTORS),
        PAPER_M_RANGE_KP,
    ),
    RangeSet("narrow", "every parameter 0.8x..1.25x the basic value", _uniform(0.8, 1.25)),
    RangeSet("wide", "every parameter 0.25x..4x the basic value", _uniform(0.25, 4.0)),
    RangeSet(
        "lower half",
        "every parameter 0.5x..1x the basic value (decreases only)",
        _uniform(0.5, 1.0),
    ),
    RangeSet(
        "upper half", "every parameter 1x..2x the basic value (increases only)", _uniform(1.0, 2.0)
    ),
)


@dataclass(frozen=True)
class Variation:
    """``omega_sigma_1..3`` along a range of one parameter.

    Attributes
    ----------
    parameter : str
        The varied parameter.
    hold : str
        ``"CM"`` (CM fixed) or ``"CS"`` (CS fixed; only for ``Jz``).
    values : ndarray, shape (N_POINTS,)
        Parameter values (SI), increasing.
    omegas : ndarray, shape (N_POINTS, 3)
        ``omega_sigma_1..3`` at each value.
    """

    parameter: str
    hold: str
    values: np.ndarray
    omegas: np.ndarray

    @property
    def change(self) -> np.ndarray:
        """Relative change of each frequency from the low to the high end of the range."""
        return self.omegas[-1] / self.omegas[0] - 1.0

    @property
    def effect(self) -> float:
        """Largest ``|change|`` over the three frequencies."""
        return float(np.max(np.abs(self.change)))

    def monotone(self, i: int) -> int:
        """+1 if frequency ``i`` increases along the whole range, -1 if it decreases, else 0."""
        d = np.diff(self.omegas[:, i])
        return 1 if np.all(d > 0) else -1 if np.all(d < 0) else 0


def check_varied(beam: Beam) -> None:
    """Refuse a beam whose ``Jd`` or ``CM`` is zero: the study varies them by factors.

    Raises
    ------
    InputError
        Naming the zero field: a degenerate section has no range around its value (the
        frequency commands accept it; the audit and the report, which vary it, do not).
    """
    for name in ("Jd", "CM"):
        if getattr(beam, name) == 0.0:
            raise InputError(
                f"beam.{name}",
                f"is 0: the audit and the report vary {name} by factors around its value "
                "(the paper's Fig. 3) and need it positive; the frequency and response "
                "commands accept this degenerate section",
            )


@dataclass
class FrequencyStudy:
    """Cached variations of ``omega_sigma_1..3`` for one beam."""

    beam: Beam
    _cache: dict[tuple, Variation] = field(default_factory=dict)

    def variation(self, parameter: str, ranges: RangeSet, hold: str = "CM") -> Variation:
        """``omega_sigma_1..3`` along ``ranges``' range of ``parameter``."""
        key = (parameter, ranges.name, hold)
        if key not in self._cache:
            lo, hi = ranges.bounds(self.beam, parameter)
            b = self.beam
            if hold == "CS" and parameter != "Jz":
                raise ValueError("the CS-fixed reading applies to Jz only")
            if hold == "CS" and b.zM == 0.0:
                hold = "CM"  # CS = CM: the two readings coincide
            if hold == "CS":
                hi = min(hi, (b.CS - CM_FLOOR * b.CM) / b.zM**2)
            values = np.geomspace(lo, hi, N_POINTS)
            result = sweep(parameter, values, b, N_FREQUENCIES, hold)
            self._cache[key] = Variation(parameter, hold, values, result.omega)
        return self._cache[key]
