"""Units: one pint registry with the paper's technical units.

The paper works in the technical (MKS-force) system: kilopond ``kp`` (kilogram-force),
metre and second, so a line mass is in ``kp s^2/m^2`` and a polar mass moment per length in
``kp s^2``.  pint has no ``kp``; it is defined here as ``kilogram_force``.  Everything is
converted to SI internally; outputs say their units.
"""

from __future__ import annotations

import math
from functools import lru_cache

import pint

from ftvib.errors import InputError

#: The dimension each model quantity must have (pint dimensionality strings).
DIMENSIONS: dict[str, str] = {
    "length": "[length]",
    "stress": "[mass] / [length] / [time] ** 2",
    "area_moment": "[length] ** 4",
    "warping": "[length] ** 6",
    "line_mass": "[mass] / [length]",
    "line_inertia": "[mass] * [length]",
    "force": "[mass] * [length] / [time] ** 2",
    "speed": "[length] / [time]",
    "time": "[time]",
}

#: The SI unit each dimension is stored in.
SI_UNITS: dict[str, str] = {
    "length": "m",
    "stress": "Pa",
    "area_moment": "m**4",
    "warping": "m**6",
    "line_mass": "kg/m",
    "line_inertia": "kg*m",
    "force": "N",
    "speed": "m/s",
    "time": "s",
}

#: kilopond in newton (exact, by definition of the kilogram-force).
KP = 9.80665


@lru_cache(maxsize=1)
def registry() -> pint.UnitRegistry:
    """Return the shared unit registry with ``kp`` (kilopond) defined."""
    ureg = pint.UnitRegistry()
    ureg.define("kilopond = kilogram_force = kp")
    return ureg


def parse_quantity(text: object, kind: str, field: str) -> float:
    """Parse a string such as ``"50 m"`` or ``"2512 kp*s^2/m^2"`` to a float in SI.

    Parameters
    ----------
    text
        The value as given by the user; must be a string holding a number and a unit.
    kind
        A key of :data:`DIMENSIONS` naming the expected physical quantity.
    field
        The name of the input, used in error messages.

    Returns
    -------
    float
        The magnitude in the SI unit of :data:`SI_UNITS` ``[kind]``.

    Raises
    ------
    InputError
        If the value is not a string, has no unit, has a unit of the wrong dimension, or is
        not a finite number.
    """
    expected = SI_UNITS[kind]
    if not isinstance(text, str):
        raise InputError(field, f"expected a string with a number and a unit (e.g. '1 {expected}')")
    if len(text) > 200:
        raise InputError(field, "value is too long to be a quantity")
    ureg = registry()
    try:
        q = ureg.Quantity(text)
    except Exception as exc:  # pint raises many types for malformed strings
        raise InputError(
            field, f"cannot read {text!r} as a quantity ({type(exc).__name__})"
        ) from None
    if not isinstance(q, pint.Quantity):
        raise InputError(
            field, f"{text!r} has no unit; expected a unit of {kind} such as {expected}"
        )
    if q.dimensionless and kind != "dimensionless":
        raise InputError(
            field, f"{text!r} has no unit; expected a unit of {kind} such as {expected}"
        )
    if q.dimensionality != ureg.get_dimensionality(DIMENSIONS[kind]):
        raise InputError(
            field, f"unit of {text!r} does not fit a {kind} (expected e.g. {expected})"
        )
    try:
        value = float(q.to(expected).magnitude)
    except (TypeError, ValueError, pint.errors.PintError):
        raise InputError(field, f"cannot convert {text!r} to {expected}") from None
    if not math.isfinite(value):
        raise InputError(field, f"{text!r} is not a finite number")
    return value


def format_quantity(value_si: float, kind: str, unit: str | None = None, digits: int = 6) -> str:
    """Format an SI magnitude as ``"<number> <unit>"``, converted to ``unit`` if given."""
    ureg = registry()
    q = ureg.Quantity(value_si, SI_UNITS[kind])
    if unit is not None:
        q = q.to(unit)
    return f"{q.magnitude:.{digits}g} {unit or SI_UNITS[kind]}"
