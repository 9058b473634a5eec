"""Units: one pint registry with the paper's technical units.

The paper works in the technical (MKS-force) system: kilopond ``kp`` (kilogram-force),
metre and second, so a line mass is in ``kp s^2/m^2`` and a polar mass moment per length in
``kp s^2``.  pint has no ``kp``; the registry (:func:`registry`) defines it as ``kilogram_force``.  Everything is
converted to SI internally; outputs say their units.

pint is imported when it is first needed: a quantity text read before comes from
:mod:`ftvib.model.unit_memo` without it.
"""

from __future__ import annotations

import math
import re
from fractions import Fraction
from functools import lru_cache
from importlib import resources
from typing import TYPE_CHECKING

from ftvib.model import unit_memo
from ftvib.model.errors import InputError

if TYPE_CHECKING:  # pint is imported when a unit is first parsed (it costs ~0.2 s)
    import pint

#: The dimension each model quantity must have (pint dimensionality strings).
DIMENSIONS: dict[str, str] = {
    "length": "[length]",
    "area": "[length] ** 2",
    "stress": "[mass] / [length] / [time] ** 2",
    "area_moment": "[length] ** 4",
    "warping": "[length] ** 6",
    "line_mass": "[mass] / [length]",
    "line_inertia": "[mass] * [length]",
    "force": "[mass] * [length] / [time] ** 2",
    "speed": "[length] / [time]",
    "time": "[time]",
    "density": "[mass] / [length] ** 3",
    "mass": "[mass]",
    "stiffness": "[mass] / [time] ** 2",
    "damping": "[mass] / [time]",
}

#: The SI unit each dimension is stored in.
SI_UNITS: dict[str, str] = {
    "length": "m",
    "area": "m**2",
    "stress": "Pa",
    "area_moment": "m**4",
    "warping": "m**6",
    "line_mass": "kg/m",
    "line_inertia": "kg*m",
    "force": "N",
    "speed": "m/s",
    "time": "s",
    "density": "kg/m**3",
    "mass": "kg",
    "stiffness": "N/m",
    "damping": "N*s/m",
}

#: kilopond in newton (exact, by definition of the kilogram-force).
KP = 9.80665

#: A quantity is one decimal number (sign, digits, optional exponent; ``nan``/``inf`` are
#: matched only to be rejected as non-finite) followed by a unit expression.  No arithmetic:
#: ``"2*3 m"`` or ``"50 m / 2"`` are rejected instead of being evaluated.
_NUMBER = r"[+-]?(?:(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?|(?:nan|inf(?:inity)?)(?![a-z]))"
_UNIT = r"(?:[^\W\d_]|\().*"  # starts with a letter or "(": no second number, no operator
_NUMBER_UNIT = re.compile(
    rf"\s*(?P<number>{_NUMBER})(?P<unit>\s*{_UNIT}|\s*)$", re.IGNORECASE | re.DOTALL
)


#: Tokens of a unit expression: unit names, small integer exponents, operators.
_UNIT_TOKEN = re.compile(
    r"(?P<num>\d+(?:\.\d*)?)|(?P<name>[^\W\d]+)|(?P<op>\*\*|[*/^()\-])|(?P<ws>\s+)|(?P<bad>.)",
    re.DOTALL,
)

#: Largest magnitude of an exponent in a unit expression (``m^6`` is the largest needed).
MAX_UNIT_EXPONENT = 12


def _check_unit_syntax(unit_text: str, field: str) -> None:
    """Refuse unit text that is not unit names, operators and small integer exponents.

    pint's parser evaluates arithmetic, so ``m**(10**10**10)`` would run for ever and
    ``pi*m`` or ``m%`` would scale the number.  Accepted: unit names, ``*``, ``/``,
    whitespace, parentheses, and after a unit name or ``)`` one exponent ``^k``, ``**k``,
    ``^-k`` or ``^(-k)`` with an integer ``k <= MAX_UNIT_EXPONENT`` (no exponent of an
    exponent).
    """
    toks = [(t.lastgroup, t.group()) for t in _UNIT_TOKEN.finditer(unit_text)]
    toks = [t for t in toks if t[0] != "ws"]

    def refuse(why: str) -> InputError:
        return InputError(field, f"unit {unit_text!r}: {why} (e.g. m^4, kp*s^2/m^2)")

    i = 0
    while i < len(toks):
        kind, text = toks[i]
        if kind == "bad":
            raise refuse(f"unexpected character {text!r}")
        if kind == "num" or text == "-":
            raise refuse("numbers are allowed only as integer exponents")
        if text in ("^", "**"):
            if i == 0 or not (toks[i - 1][0] == "name" or toks[i - 1][1] == ")"):
                raise refuse("an exponent needs a unit before it")
            j = i + 1
            paren = j < len(toks) and toks[j][1] == "("
            j += paren
            j += j < len(toks) and toks[j][1] == "-"
            if not (j < len(toks) and toks[j][0] == "num" and toks[j][1].isdigit()):
                raise refuse("an exponent must be an integer")
            if int(toks[j][1]) > MAX_UNIT_EXPONENT:
                raise refuse(f"exponents are at most {MAX_UNIT_EXPONENT}")
            if paren:
                j += 1
                if not (j < len(toks) and toks[j][1] == ")"):
                    raise refuse("an exponent must be an integer")
            i = j + 1
            if i < len(toks) and toks[i][1] in ("^", "**"):
                raise refuse("no exponent of an exponent")
            continue
        i += 1


#: The accepted units: pint definitions, a subset of pint's own (package data).
UNITS_RESOURCE = "data/units.txt"


@lru_cache(maxsize=1)
def registry() -> pint.UnitRegistry:
    """Return the shared unit registry: the units of :data:`UNITS_RESOURCE`, ``kp`` among them.

    SI with the prefixes pico to tera, the kilopond (kilogram-force) of the paper, and the
    common US and metric engineering units (inch, foot, pound, lbf, kip, psi, ksi, tonne,
    knot, mph, kph, bar, ...), with pint's own definitions: the same factors as pint's full
    registry, built in milliseconds instead of about 0.2 s.
    """
    import pint

    ureg: pint.UnitRegistry = pint.UnitRegistry(None)
    text = resources.files("ftvib").joinpath(UNITS_RESOURCE).read_text(encoding="utf-8")
    ureg.load_definitions(text.splitlines())
    return ureg


@lru_cache(maxsize=1)
def exact_registry() -> pint.UnitRegistry:
    """Return the units of :func:`registry` with exact rational factors (``Fraction``)."""
    import pint

    ureg: pint.UnitRegistry = pint.UnitRegistry(None, non_int_type=Fraction)
    text = resources.files("ftvib").joinpath(UNITS_RESOURCE).read_text(encoding="utf-8")
    ureg.load_definitions(text.splitlines())
    return ureg


def exact_quantity(text: str, kind: str, field: str) -> Fraction:
    """Return the exact SI value of a quantity string.

    That is its decimal number as a rational, times the unit's exact factor
    (``"2.1e10 kp/m^2"`` is 2.1e10 x 9.80665 Pa exactly).

    ``text`` is first validated by :func:`parse_quantity` (the same errors);
    ``float(exact_quantity(...))`` is the correctly rounded value, within an ulp or two of
    :func:`parse_quantity`'s double-precision product.
    """
    parse_quantity(text, kind, field)
    remembered = unit_memo.lookup(kind, text, exact=True)
    if remembered is not None:
        return Fraction(remembered)
    match = _NUMBER_UNIT.match(text)
    assert match is not None  # validated above
    ureg = exact_registry()
    unit = ureg.parse_units(match.group("unit").strip())
    factor = ureg.Quantity(Fraction(1), unit).to(SI_UNITS[kind]).magnitude
    value = Fraction(match.group("number")) * Fraction(factor)
    unit_memo.remember(kind, text, str(value), exact=True)
    return value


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

    Notes
    -----
    The grammar is ``<decimal number> <unit expression>``: the number is read by
    :func:`float`, the unit by pint's unit parser (``kp*s^2/m^2``, ``kp s^2 / m^2`` and
    ``kp/cm^2`` are all accepted).  Arithmetic in the number is not.

    Raises
    ------
    InputError
        If the value is not a string, is not a number followed by a unit, has no unit, has a
        unit of the wrong dimension, or is not a finite number.
    """
    expected = SI_UNITS[kind]
    if not isinstance(text, str):
        raise InputError(field, f"expected a string with a number and a unit (e.g. '1 {expected}')")
    if len(text) > 200:
        raise InputError(field, "value is too long to be a quantity")
    remembered = unit_memo.lookup(kind, text)
    if remembered is not None:  # pint accepted this text before (ftvib.model.unit_memo)
        return float(remembered)
    match = _NUMBER_UNIT.match(text)
    if match is None:
        raise InputError(
            field, f"cannot read {text!r} as a number followed by a unit (e.g. '1 {expected}')"
        )
    number, unit_text = match.group("number"), match.group("unit").strip()
    if not unit_text:
        raise InputError(field, _no_unit(text, kind, expected))
    _check_unit_syntax(unit_text, field)
    ureg = registry()
    try:
        unit = ureg.parse_units(unit_text)
    except Exception as exc:  # pint raises many types for malformed unit strings
        raise InputError(
            field, f"cannot read {unit_text!r} as a unit ({type(exc).__name__})"
        ) from None
    if unit.dimensionless:
        raise InputError(field, _no_unit(text, kind, expected))
    for name in re.findall(r"[^\W\d]+", unit_text):
        try:
            # pint cancels "nope/nope" without looking the names up: check each one.
            pure_number = ureg.parse_units(name).dimensionless
        except Exception as exc:  # pint raises many types for malformed unit strings
            raise InputError(
                field, f"cannot read {name!r} in {unit_text!r} as a unit ({type(exc).__name__})"
            ) from None
        if pure_number:
            raise InputError(
                field, f"{name!r} in {unit_text!r} is a pure number, not a unit (no arithmetic)"
            )
    if unit.dimensionality != ureg.get_dimensionality(DIMENSIONS[kind]):
        raise InputError(
            field, f"unit of {text!r} does not fit a {kind} (expected e.g. {expected})"
        )
    magnitude = float(number)
    if not math.isfinite(magnitude):
        raise InputError(field, f"{text!r} is not a finite number")
    import pint

    try:
        value = float(ureg.Quantity(magnitude, unit).to(expected).magnitude)
    except (TypeError, ValueError, pint.errors.PintError):
        raise InputError(field, f"cannot convert {text!r} to {expected}") from None
    if not math.isfinite(value):
        raise InputError(field, f"{text!r} is not a finite number in {expected}")
    unit_memo.remember(kind, text, repr(value))
    return value


def _no_unit(text: str, kind: str, expected: str) -> str:
    return f"{text!r} has no unit; expected a unit of {kind} such as {expected}"


def format_quantity(value_si: float, kind: str, unit: str | None = None, digits: int = 6) -> str:
    """Format an SI magnitude as ``"<number> <unit>"``, converted to ``unit`` if given."""
    ureg = registry()
    q = ureg.Quantity(value_si, SI_UNITS[kind])
    if unit is not None:
        q = q.to(unit)
    return f"{q.magnitude:.{digits}g} {unit or SI_UNITS[kind]}"
