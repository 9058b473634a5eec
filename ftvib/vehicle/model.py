"""The sprung-mass vehicle and the keys of its ``[vehicle]`` input table.

A body of mass ``Mv`` on a suspension (spring ``kv``, viscous dashpot ``cv``) over an
unsprung (wheel/axle) mass ``mw`` that stays in contact with the deck, at eccentricity ``e``
from the beam's axis, driving at constant speed ``c``: the sprung-mass ("quarter-car")
model of Biggs (1964, Ch. 8) and Yang & Yau (1997), here on the flexural-torsional beam
of the paper.  The table syntax is in :mod:`ftvib.vehicle`; :func:`ftvib.input.vehicle.parse_vehicle` reads it.

No equation of the paper is implemented here: ``e`` and ``c`` are the paper's eccentricity
and load speed (Eq. 16), and :meth:`SprungVehicle.weight`, ``(Mv + mw) g``, is the
paper's ``P`` in the moving-force limit (rigid suspension, light vehicle) that the
validation returns to.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ftvib.model.errors import InputError
from ftvib.model.units import KP

#: Standard gravity (m/s^2); the weight of the vehicle is ``(Mv + mw) g``.
G_ACC = KP

#: Keys of the ``[vehicle]`` table: attribute, unit kind, example, meaning.
VEHICLE_KEYS: dict[str, tuple[str, str, str, str]] = {
    "mass": ("Mv", "mass", "5750 kg", "sprung (body) mass Mv"),
    "stiffness": ("kv", "stiffness", "1595 kN/m", "suspension stiffness kv"),
    "damping": ("cv", "damping", "0 N*s/m", "suspension damping cv (default 0)"),
    "unsprung_mass": ("mw", "mass", "0 kg", "unsprung (wheel) mass mw on the deck (default 0)"),
    "e": ("e", "length", "1 m", "eccentricity from the axis, as the paper's e (default 0)"),
    "speed": ("speed", "speed", "20 m/s", "constant speed c"),
}
#: Optional keys that are not quantities of the vehicle.
OPTION_KEYS = ("x", "modes")
#: Keys without a default.
REQUIRED_KEYS = ("mass", "stiffness", "speed")
#: Largest ``modes`` accepted in the table.
MAX_MODES = 200


@dataclass(frozen=True, kw_only=True)
class SprungVehicle:
    """A sprung mass on a spring-dashpot suspension over an unsprung mass, at speed ``c``.

    Keyword arguments only: ``SprungVehicle(Mv=5750.0, kv=1.595e6, speed=27.78)``.

    Attributes
    ----------
    Mv : float
        Sprung mass, kg (> 0).
    kv : float
        Suspension stiffness, N/m (> 0).
    cv : float
        Suspension damping, N s/m (>= 0).
    mw : float
        Unsprung mass, kg (>= 0); it moves with the deck at the contact point.
    e : float
        Eccentricity of the contact point, m (the paper's ``e``: the torque on the beam
        is ``e F``).
    speed : float
        Speed, m/s (> 0).
    """

    Mv: float
    kv: float
    cv: float = 0.0
    mw: float = 0.0
    e: float = 0.0
    speed: float

    def __post_init__(self) -> None:
        """Check the attributes (finite numbers, positive or >= 0) and store them as floats."""
        keys = {attr: key for key, (attr, *_rest) in VEHICLE_KEYS.items()}
        for attr in ("Mv", "kv", "cv", "mw", "e", "speed"):
            value = getattr(self, attr)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise InputError(f"vehicle.{keys[attr]}", f"must be a number (got {value!r})")
            if not math.isfinite(value):
                raise InputError(f"vehicle.{keys[attr]}", "must be finite")
            object.__setattr__(self, attr, float(value))
        for attr in ("Mv", "kv", "speed"):
            if not getattr(self, attr) > 0:
                raise InputError(f"vehicle.{keys[attr]}", "must be positive")
        for attr in ("cv", "mw"):
            if getattr(self, attr) < 0:
                raise InputError(f"vehicle.{keys[attr]}", "must be >= 0")

    @property
    def weight(self) -> float:
        """``(Mv + mw) g`` in N: the static contact force (the moving-force limit's ``P``)."""
        return (self.Mv + self.mw) * G_ACC

    @property
    def omega_v(self) -> float:
        """``sqrt(kv / Mv)``, rad/s: the body's frequency on a rigid road."""
        return math.sqrt(self.kv / self.Mv)

    @property
    def zeta_v(self) -> float:
        """Suspension damping ratio ``cv / (2 sqrt(kv Mv))``."""
        return self.cv / (2.0 * math.sqrt(self.kv * self.Mv))

    def with_(self, **changes: float) -> SprungVehicle:
        """Return a copy with some attributes changed (validated again)."""
        values = {a: getattr(self, a) for a in ("Mv", "kv", "cv", "mw", "e", "speed")}
        values.update(changes)
        return SprungVehicle(**values)


@dataclass(frozen=True)
class VehicleInput:
    """The parsed ``[vehicle]`` table.

    Attributes
    ----------
    vehicle : SprungVehicle
        The vehicle.
    x : float or None
        Section of the reported response, m (``None``: midspan).
    modes : int or None
        Half-wave numbers of the modal beam (``None``: the solver's default).
    """

    vehicle: SprungVehicle
    x: float | None = None
    modes: int | None = None
