"""Validation of integer options (counts, digits, steps) with :class:`InputError`."""

from __future__ import annotations

from ftvib.model.errors import InputError


def check_int(value: object, field: str, low: int, high: int) -> int:
    """Return ``value`` if it is an integer in ``[low, high]``, else raise :class:`InputError`."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise InputError(field, "must be an integer")
    if not low <= value <= high:
        raise InputError(field, f"must be between {low} and {high} (got {value})")
    return value
