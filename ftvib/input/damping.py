"""The ``[damping]`` table and the ``--damping`` option, read into a :class:`Damping`.

The syntax and the precedence of the entries are given in :mod:`ftvib.forced.damping`;
ratios are numbers (``0.02``) or percentages (``"2 %"``), frequencies ``"<number> Hz"`` or
``"<number> rad/s"``.
"""

from __future__ import annotations

import math
import re

from ftvib.forced.damping import Damping, check_ratio
from ftvib.input.fields import reject_unknown
from ftvib.model.errors import InputError

_KEYS = ("ratio", "rayleigh", "vertical", "coupled")
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_PERCENT = re.compile(rf"^\s*({_NUMBER})\s*%\s*$")
_FREQ = re.compile(rf"^\s*({_NUMBER})\s*(Hz|rad/s)\s*$")


def parse_ratio(value: object, field: str) -> float:
    """Parse a ratio: a number (``0.02``) or a percentage string (``"2 %"``)."""
    if isinstance(value, bool):
        raise InputError(field, "must be a number such as 0.02 or a string such as '2 %'")
    if isinstance(value, (int, float)):
        return check_ratio(float(value), field)
    if isinstance(value, str):
        match = _PERCENT.match(value)
        if match is None:
            raise InputError(field, f"cannot read {value!r}: write 0.02 or '2 %'")
        return check_ratio(float(match.group(1)) / 100.0, field)
    raise InputError(field, "must be a number such as 0.02 or a string such as '2 %'")


def damping_option(text: str, field: str = "--damping") -> Damping:
    """Parse the ``--damping RATIO`` command-line option: one ratio for every mode.

    ``RATIO`` is a number (``0.02``) or a percentage (``"2 %"``, ``2%``).
    """
    stripped = text.strip()
    try:
        value: object = float(stripped)
    except ValueError:
        value = stripped
    return Damping(ratio=parse_ratio(value, field))


def parse_frequency(value: object, field: str) -> float:
    """Parse ``"<number> Hz"`` or ``"<number> rad/s"`` -> circular frequency in rad/s."""
    match = _FREQ.match(value) if isinstance(value, str) else None
    if match is None:
        raise InputError(field, f"must be a string such as '0.5 Hz' or '3 rad/s' (got {value!r})")
    f = float(match.group(1))
    omega = 2 * math.pi * f if match.group(2) == "Hz" else f
    if not (math.isfinite(omega) and omega > 0):
        raise InputError(field, "must be a positive frequency")
    return omega


def _ratio_list(value: object, field: str) -> tuple[float, ...]:
    if not isinstance(value, list):
        raise InputError(field, "must be a list of ratios, e.g. [0.01, '1.5 %']")
    return tuple(parse_ratio(z, f"{field}[{i}]") for i, z in enumerate(value, 1))


def _rayleigh(value: object) -> tuple[tuple[float, float], tuple[float, float]]:
    field = "damping.rayleigh"
    if not isinstance(value, list) or len(value) != 2:
        raise InputError(
            field,
            "must be two pairs, e.g. [{frequency = '0.5 Hz', ratio = 0.02}, "
            "{frequency = '5 Hz', ratio = 0.03}]",
        )
    pairs = []
    for i, item in enumerate(value, 1):
        f = f"{field}[{i}]"
        if not isinstance(item, dict):
            raise InputError(f, "must be a table {frequency = '...', ratio = ...}")
        reject_unknown(f, item, ("frequency", "ratio"), "key", prefix=f"{f}.")
        for key in ("frequency", "ratio"):
            if key not in item:
                raise InputError(f"{f}.{key}", "is missing")
        pairs.append(
            (
                parse_frequency(item["frequency"], f"{f}.frequency"),
                parse_ratio(item["ratio"], f"{f}.ratio"),
            )
        )
    return pairs[0], pairs[1]


def parse_damping(table: object) -> Damping:
    """Parse the ``[damping]`` table of an input file (syntax in the module docstring).

    Raises
    ------
    InputError
        Naming the key (``damping.ratio``, ``damping.rayleigh[1].frequency``, ...).
    """
    if not isinstance(table, dict):
        raise InputError("damping", "must be a table: write [damping] followed by key = value")
    reject_unknown("damping", table, tuple(_KEYS), "key", prefix="damping.")
    if "ratio" in table and "rayleigh" in table:
        raise InputError("damping", "give either ratio or rayleigh, not both")
    ratio = parse_ratio(table["ratio"], "damping.ratio") if "ratio" in table else 0.0
    rayleigh = _rayleigh(table["rayleigh"]) if "rayleigh" in table else None
    vertical = _ratio_list(table["vertical"], "damping.vertical") if "vertical" in table else ()
    coupled = _ratio_list(table["coupled"], "damping.coupled") if "coupled" in table else ()
    return Damping(ratio=ratio, rayleigh=rayleigh, vertical=vertical, coupled=coupled)
