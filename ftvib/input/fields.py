"""Checks shared by every table of an input file: unknown keys, TOML types, quantities.

No equation of the paper is implemented here.  Each table parser (``[beam]`` in
:mod:`ftvib.input.config`, ``[section]``, ``[loads]``, ``[vehicle]``, ``[damping]``) uses these so
that every table answers bad input the same way: an :class:`~ftvib.model.errors.InputError`
naming the key, with a did-you-mean hint for a misspelt key and an example for a value
without a unit.
"""

from __future__ import annotations

import difflib

from ftvib.model.errors import InputError
from ftvib.model.units import parse_quantity


def toml_type(value: object) -> str:
    """Return the TOML name of ``value``'s type, for messages (``"table"``, ``"array"``, ...)."""
    if isinstance(value, bool):
        return "boolean"
    if isinstance(value, dict):
        return "table"
    if isinstance(value, list):
        return "array"
    if isinstance(value, (int, float)):
        return "number"
    return type(value).__name__


def names(keys: list[str]) -> str:
    """At most ten keys, quoted and shortened, for a message."""
    shown = ", ".join(repr(k[:40]) for k in keys[:10])
    return shown + (f" and {len(keys) - 10} more" if len(keys) > 10 else "")


def reject_unknown(
    field: str, table: dict[str, object], allowed: tuple[str, ...], what: str, prefix: str
) -> None:
    """Raise :class:`InputError` if ``table`` has keys outside ``allowed``.

    Parameters
    ----------
    field
        The field named when several keys are unknown (or ``prefix`` is empty).
    table
        The parsed TOML table.
    allowed
        The keys allowed, in the order the message lists them.
    what
        ``"key"`` or ``"table"``.
    prefix
        Prepended to a single unknown key to name it (e.g. ``"beam."``).
    """
    unknown = [k for k in table if k not in allowed]
    if not unknown:
        return
    hints = []
    lowered = {a.lower(): a for a in allowed}
    for k in unknown:
        close = [lowered[k.lower()]] if k.lower() in lowered else []
        close = close or difflib.get_close_matches(k, allowed, n=1)
        if close:
            hints.append(f"{k!r} -> did you mean {close[0]!r}?")
    plural = "s" if len(unknown) > 1 else ""
    problem = f"unknown {what}{plural} {names(unknown)}; allowed: {', '.join(allowed)}"
    if hints:
        problem += f" ({'; '.join(hints)})"
    raise InputError(f"{prefix}{unknown[0]}" if len(unknown) == 1 and prefix else field, problem)


def quantity(value: object, kind: str, field: str, example: str, hint: str = "") -> float:
    """Parse a ``"<number> <unit>"`` string of unit kind ``kind`` in SI.

    Parameters
    ----------
    value
        The TOML value.
    kind
        A unit kind of :data:`ftvib.model.units.DIMENSIONS`.
    field
        The key named in messages (``"loads.speed"``).
    example
        A correct value shown in messages, e.g. ``'speed = "20 m/s"'``.
    hint
        Extra words for a bare number (e.g. ``"with a unit of length"``).

    Raises
    ------
    InputError
        For a bare number (no unit), a value that is not a string, or what
        :func:`ftvib.model.units.parse_quantity` refuses.
    """
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        words = f"write a string {hint}, " if hint else "write "
        raise InputError(field, f"bare number {value!r} has no unit; {words}e.g. {example}")
    if not isinstance(value, str):
        raise InputError(
            field,
            f"must be a string with a number and a unit, e.g. {example} "
            f"(got a TOML {toml_type(value)})",
        )
    return parse_quantity(value, kind, field)
