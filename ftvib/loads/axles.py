"""Axle groups and convoys of moving loads (superposition of Eqs. 17-19).

A convoy is a row of vehicles, each a group of axles, all moving in the same direction
(from ``x = 0`` to ``x = l``) at one common constant speed ``c``.  Axle ``j`` is a force
``P_j`` with eccentricity ``e_j`` (a torque ``e_j P_j`` about the shear centre, Eq. 16c) at
a fixed distance ``d_j`` (its *offset*) behind the front axle of the convoy.  It enters the
span at ``t_j = d_j / c`` and leaves it at ``(l + d_j) / c``.  Eq. (16) is linear, so the
response at a section is the sum over the axles of the single-load response of the paper
(:mod:`ftvib.forced.series`), each shifted in time by ``t_j``: zero before the axle enters, the
Duhamel integral of Eq. (19) while it is on the span and the free vibration after it left
(:mod:`ftvib.loads.response`).

The ``[loads]`` table of an input file (read by :func:`ftvib.input.loads.parse_loads`)::

    [loads]
    speed = "20 m/s"               # the common speed of every vehicle

    [[loads.vehicle]]              # the front vehicle (its front axle is the convoy's front)
    preset = "tandem"              # a preset of ftvib/data/vehicles.toml or [loads.presets]
    e = "1.5 m"                    # eccentricity of every axle (default 0 m)
    scale = 1.0                    # factor on every axle load (default 1)

    [[loads.vehicle]]
    name = "my truck"              # optional label
    gap = "10 m"                   # from the last axle of the vehicle ahead to its front axle
    e = "-1.5 m"
    axles = [{ P = "35 kN" }, { P = "145 kN", spacing = "4.3 m", e = "-1.2 m" }]

    [[loads.vehicle]]
    preset = "lm1-tandem"
    offset = "0 m"                 # or: its front axle's distance behind the convoy's front
    e = "2 m"                      # (offset = "0 m" puts it side by side with the first)

    [loads.presets.heavy]          # defines (or overrides) a preset, same keys as the file
    description = "..."
    axles = [{ P = "200 kN" }, { P = "200 kN", spacing = "1.35 m" }]

``spacing`` is the distance of an axle to the axle ahead in the same vehicle (omitted or 0
for the front axle); a per-axle ``e`` overrides the vehicle's.  Two wheel lines of one axle
at ``e +- g/2`` with ``P/2`` each are the same force ``P`` and torque ``e P`` as one load at
``e`` (the cross-section is rigid in this model), so an axle is given by its resultant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from ftvib.model.errors import InputError


def _finite(value: float, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(what, f"must be a finite number (got {value!r})")
    return float(value)


@dataclass(frozen=True)
class Axle:
    """One axle: a point force with its eccentricity and position in the convoy.

    Attributes
    ----------
    P : float
        Axle load in N (downward positive, like the paper's ``P``).
    e : float
        Eccentricity in m (the paper's ``e``; the torque is ``e P``).
    offset : float
        Distance behind the front axle of the convoy (or of the vehicle, inside a
        :class:`AxleGroup`) in m, ``>= 0``.
    """

    P: float
    e: float = 0.0
    offset: float = 0.0

    def __post_init__(self) -> None:
        """Check that ``P`` and ``e`` are finite and ``offset`` is finite and >= 0."""
        _finite(self.P, "axle.P")
        _finite(self.e, "axle.e")
        if _finite(self.offset, "axle.offset") < 0:
            raise InputError("axle.offset", f"must be >= 0 m (got {self.offset!r})")


@dataclass(frozen=True)
class AxleGroup:
    """An axle group; the axles' offsets are measured from the vehicle's front axle.

    Attributes
    ----------
    name : str
        A label (a preset name or the user's).
    axles : tuple of Axle
        Front axle first.
    offset : float
        Distance of the vehicle's front axle behind the front of the convoy, m.
    """

    name: str
    axles: tuple[Axle, ...]
    offset: float = 0.0

    def __post_init__(self) -> None:
        """Check that the group has at least one axle."""
        if not self.axles:
            raise InputError("vehicle.axles", "a vehicle needs at least one axle")

    @property
    def length(self) -> float:
        """Distance from the front to the last axle, m."""
        return max(a.offset for a in self.axles)

    @property
    def weight(self) -> float:
        """Sum of the axle loads, N."""
        return sum(a.P for a in self.axles)


@dataclass(frozen=True)
class Convoy:
    """Vehicles moving in the same direction at one common speed.

    Attributes
    ----------
    vehicles : tuple of AxleGroup
        Each with its offset behind the front of the convoy.
    speed : float or None
        The common speed in m/s (``None`` if the input gave none; then every computation
        needs one).
    presets : dict
        The presets known to the input (the package's and the file's ``[loads.presets]``),
        name -> :class:`Preset` (for ``--preset`` and ``--list-presets``).
    """

    vehicles: tuple[AxleGroup, ...]
    speed: float | None = None
    presets: dict[str, Any] = field(default_factory=dict, compare=False, repr=False)

    @classmethod
    def from_axles(cls, axles: list[Axle] | tuple[Axle, ...], speed: float | None = None) -> Convoy:
        """Return a convoy of one vehicle with these axles (offsets from the front)."""
        return cls((AxleGroup("axles", tuple(axles)),), speed)

    @property
    def axles(self) -> tuple[Axle, ...]:
        """Every axle with its offset behind the front of the convoy, in input order."""
        return tuple(Axle(a.P, a.e, v.offset + a.offset) for v in self.vehicles for a in v.axles)

    @property
    def length(self) -> float:
        """Distance from the front to the last axle of the convoy, m."""
        return max(a.offset for a in self.axles)

    @property
    def heaviest(self) -> Axle:
        """The axle with the largest ``|P|`` (the first of equals)."""
        return max(self.axles, key=lambda a: abs(a.P))

    def with_speed(self, speed: float) -> Convoy:
        """Return the same convoy at another speed."""
        return Convoy(self.vehicles, speed, self.presets)

    def describe(self) -> list[dict[str, Any]]:
        """One dict per axle: vehicle, P (N), e (m), offset (m) (JSON-ready)."""
        out = []
        for v in self.vehicles:
            for i, a in enumerate(v.axles):
                out.append(
                    {
                        "vehicle": v.name,
                        "axle": i + 1,
                        "P": a.P,
                        "e": a.e,
                        "offset": v.offset + a.offset,
                    }
                )
        return out


def train(n: int, P: float, spacing: float, e: float = 0.0, speed: float | None = None) -> Convoy:
    """``n`` equal loads ``P`` at equal ``spacing`` (the train of Yang, Yau & Hsu 1997; see docs/convoy.md)."""
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise InputError("n", f"must be an integer >= 1 (got {n!r})")
    return Convoy.from_axles([Axle(P, e, i * spacing) for i in range(n)], speed)
