"""Model input: the beam and the moving load, in SI units.

The axes are the paper's (Fig. 1): ``x`` along the span, ``y`` horizontal (lateral), ``z``
vertical.  ``w`` is the vertical deflection, ``v`` the lateral deflection of the centroid S
and ``theta`` the rotation of the cross-section; the shear centre M lies at distance ``zM``
from S.  All fields are floats in SI units (m, Pa, kg); the paper's technical units are read
and written by :mod:`ftvib.input.config`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from fractions import Fraction

from ftvib.derivation.cases import ZERO_FIELDS, admissible
from ftvib.model.errors import InputError
from ftvib.model.units import KP

#: Each beam field, its unit kind (see :data:`ftvib.model.units.DIMENSIONS`), the unit the paper
#: prints it in, and its meaning.
BEAM_FIELDS: dict[str, tuple[str, str, str]] = {
    "span": ("length", "m", "span l of the simply supported beam"),
    "E": ("stress", "kp/m^2", "Young's modulus"),
    "G": ("stress", "kp/m^2", "shear modulus"),
    "Jy": ("area_moment", "m^4", "second moment of area about the horizontal y axis (bending w)"),
    "Jz": ("area_moment", "m^4", "second moment of area about the vertical z axis (bending v)"),
    "Jd": ("area_moment", "m^4", "Saint-Venant torsion constant"),
    "CM": ("warping", "m^6", "warping constant about the shear centre M"),
    "zM": ("length", "m", "distance from the centroid S to the shear centre M (signed)"),
    "m": ("line_mass", "kp*s^2/m^2", "mass per unit length"),
    "ThetaM": ("line_inertia", "kp*s^2", "polar mass moment of inertia per unit length"),
}

#: Fields that must be strictly positive (zM is a signed offset and may be zero).
POSITIVE_FIELDS = ("span", "E", "G", "Jy", "Jz", "m", "ThetaM")

#: Fields that may be zero (a degenerate section, ``ftvib.derivation.degenerate``) but not
#: negative; not both: with ``CM = Jd = 0`` the rotation about the shear centre has no
#: stiffness (its strain energy vanishes for every ``theta(x)`` with ``v = -zM theta``).
NON_NEGATIVE_FIELDS = ("Jd", "CM")

#: Smallest magnitude of a non-zero input: below it a double is subnormal (fewer than 16
#: significant digits) and every result computed from it loses digits.
SMALLEST_NORMAL = 2.2250738585072014e-308


def _check_not_subnormal(value: float, field: str) -> None:
    if value != 0 and abs(value) < SMALLEST_NORMAL:
        raise InputError(
            field, f"{value!r} is too small to compute with (0, or at least 2.2e-308 in magnitude)"
        )


#: Fields not printed by the paper: their default values are assumptions.
ASSUMED_FIELDS = ("E", "G")


@dataclass(frozen=True)
class Beam:
    """A simply supported thin-walled beam with a monosymmetric open cross-section (SI units).

    Attributes
    ----------
    span : float
        Span ``l`` in m.
    E, G : float
        Young's and shear moduli in Pa.
    Jy, Jz : float
        Principal second moments of area in m^4 (``Jy`` for vertical bending ``w``,
        ``Jz`` for lateral bending ``v``).
    Jd : float
        Saint-Venant torsion constant in m^4 (may be 0 if ``CM > 0``).
    CM : float
        Warping constant about the shear centre in m^6 (may be 0 if ``Jd > 0``).
    zM : float
        Signed distance from centroid S to shear centre M in m.
    m : float
        Mass per unit length in kg/m.
    ThetaM : float
        Polar mass moment of inertia per unit length in kg m (= kg m^2 / m).
    """

    span: float
    E: float
    G: float
    Jy: float
    Jz: float
    Jd: float
    CM: float
    zM: float
    m: float
    ThetaM: float
    #: The exact values of the fields as the input wrote them (decimal numbers times exact
    #: unit factors), for the high-precision routes; a field without one is the double.
    exact: Mapping[str, Fraction] = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self) -> None:
        """Check the fields (finite real numbers, positive where required) and the exact values."""
        for name in BEAM_FIELDS:
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise InputError(f"beam.{name}", "must be a real number")
            if not math.isfinite(value):
                raise InputError(f"beam.{name}", "must be finite")
            if name in POSITIVE_FIELDS and value <= 0:
                raise InputError(f"beam.{name}", "must be positive")
            if name in NON_NEGATIVE_FIELDS and value < 0:
                raise InputError(f"beam.{name}", "must not be negative")
            _check_not_subnormal(value, f"beam.{name}")
        if not admissible(frozenset(n for n in ZERO_FIELDS if getattr(self, n) == 0)):
            raise InputError(
                "beam.Jd",
                "must be positive when CM = 0: with CM = Jd = 0 the section has no torsional "
                "stiffness (a rotation about the shear centre costs no strain energy)",
            )
        for name, value in self.exact.items():
            if name not in BEAM_FIELDS or not isinstance(value, Fraction):
                raise InputError(f"beam.{name}", "exact value must be a Fraction of a field")
            double = getattr(self, name)
            if abs(float(value) - double) > 4 * math.ulp(double):
                raise InputError(f"beam.{name}", "exact value is not the field's value")

    @property
    def CS(self) -> float:
        """Warping constant about the centroid, ``CS = CM + zM**2 Jz`` (paper, after Eq. 8)."""
        return self.CM + self.zM**2 * self.Jz

    def as_dict(self) -> dict[str, float]:
        """Return the fields as a plain dict (SI floats), in the paper's order."""
        return {name: getattr(self, name) for name in BEAM_FIELDS}

    def with_(self, **changes: float) -> Beam:
        """Return a copy with some fields replaced (SI floats; their exact values dropped)."""
        kept = {k: v for k, v in self.exact.items() if k not in changes}
        return replace(self, exact=kept, **changes)

    @property
    def all_exact(self) -> bool:
        """Whether every field has its exact input value (:attr:`exact`)."""
        return set(self.exact) == set(BEAM_FIELDS)


@dataclass(frozen=True)
class MovingLoad:
    """A constant vertical force crossing the span at constant speed (paper, Fig. 2).

    Attributes
    ----------
    P : float
        Magnitude in N (positive downwards in the sense of ``w``).
    e : float
        Eccentricity in m: the torque about the shear centre is ``e * P`` (Eq. 16c).
    speed : float
        Speed in m/s (the paper's ``v``); must be positive.
    """

    P: float
    e: float
    speed: float

    def __post_init__(self) -> None:
        """Check ``P``, ``e`` and ``speed``: finite real numbers, and a positive speed."""
        for name in ("P", "e", "speed"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise InputError(f"load.{name}", "must be a real number")
            if not math.isfinite(value):
                raise InputError(f"load.{name}", "must be finite")
            _check_not_subnormal(value, f"load.{name}")
        if self.speed <= 0:
            raise InputError("load.speed", "must be positive")


def paper_beam() -> Beam:
    """Return the paper's bridge (Sec. 3.1) with the assumed steel moduli, in SI units.

    Printed: l = 50 m, Jy = 0.277 m^4, zM = 1.376 m, Jz = 1.654 m^4, Jd = 6e-5 m^4,
    CM = 0.88 m^6, m = 2512 kp s^2/m^2, ThetaM = 1476.6 kp s^2.  Not printed (assumptions):
    E = 2.1e10 kp/m^2 and G = 8.1e9 kp/m^2, the usual steel values of the paper's era.

    Returns
    -------
    Beam
        The bridge in SI units, with the exact decimal values of the inputs.
    """
    kp = Fraction("9.80665")
    exact = {
        "span": Fraction(50),
        "E": Fraction("2.1e10") * kp,
        "G": Fraction("8.1e9") * kp,
        "Jy": Fraction("0.277"),
        "Jz": Fraction("1.654"),
        "Jd": Fraction("6e-5"),
        "CM": Fraction("0.88"),
        "zM": Fraction("1.376"),
        "m": 2512 * kp,
        "ThetaM": Fraction("1476.6") * kp,
    }
    return Beam(
        span=50.0,
        E=2.1e10 * KP,
        G=8.1e9 * KP,
        Jy=0.277,
        Jz=1.654,
        Jd=6e-5,
        CM=0.88,
        zM=1.376,
        m=2512.0 * KP,
        ThetaM=1476.6 * KP,
        exact=exact,
    )
