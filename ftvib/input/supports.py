"""The ``[supports]`` table of an input file, read into a :class:`~ftvib.model.supports.Supports`.

Syntax (every key optional; the kinds and what they fix are in :mod:`ftvib.model.supports`)::

    [supports]
    left = "clamped"            # fork | clamped | free | fork-warping-fixed (default fork)
    right = "fork"
    spans = ["20 m", "30 m"]    # a continuous beam; then [beam] has no span key

Without ``spans`` the beam has the one span of ``[beam]``.  :func:`require_paper_supports` is
the one refusal of the commands that solve only the paper's fork-supported single span;
:func:`parse_point` reads a point of such a beam (``[report] at``).
"""

from __future__ import annotations

from fractions import Fraction

from ftvib.input.fields import quantity, reject_unknown, toml_type
from ftvib.model.errors import InputError
from ftvib.model.supports import FIXED, MAX_SPANS, SUPPORT_KINDS, Supports
from ftvib.model.units import exact_quantity

_KEYS = ("left", "right", "spans")


def parse_spans(table: object) -> tuple[tuple[float, ...], Fraction] | None:
    """Return the spans of a ``[supports]`` table in m and their exact total, or ``None``.

    ``None`` means the table has no ``spans`` key (the beam's span is ``[beam]``'s).

    Raises
    ------
    InputError
        Naming ``supports`` (not a table), ``supports.spans`` or ``supports.spans[i]``.
    """
    if not isinstance(table, dict):
        raise InputError(
            "supports", "must be a table: write [supports] followed by key = value lines"
        )
    if "spans" not in table:
        return None
    value = table["spans"]
    if not isinstance(value, list) or not value:
        raise InputError(
            "supports.spans",
            f'must be a list of lengths, e.g. spans = ["20 m", "30 m"] (got a TOML '
            f"{toml_type(value)})",
        )
    if len(value) > MAX_SPANS:
        raise InputError("supports.spans", f"has {len(value)} spans; at most {MAX_SPANS} allowed")
    spans = []
    total = Fraction(0)
    for i, item in enumerate(value, 1):
        field = f"supports.spans[{i}]"
        length = quantity(item, "length", field, '"20 m"', "with a unit of length")
        if length <= 0:
            raise InputError(field, f"must be a positive length (got {item!r})")
        spans.append(length)
        total += exact_quantity(item, "length", field)
    return tuple(spans), total


def parse_supports(table: object, span: float) -> Supports:
    """Parse the ``[supports]`` table of an input file (syntax: module docstring).

    Parameters
    ----------
    table
        The TOML table.
    span
        The beam's span in m: the one span when the table has no ``spans``.

    Raises
    ------
    InputError
        Naming the key: an unknown kind, a beam that is not held (free at both ends, one span
        free at one end and not clamped at the other), a span that is not a positive length.
    """
    if not isinstance(table, dict):
        raise InputError(
            "supports", "must be a table: write [supports] followed by key = value lines"
        )
    reject_unknown("supports", table, _KEYS, "key", prefix="supports.")
    kinds = {}
    for end in ("left", "right"):
        kind = table.get(end, "fork")
        if not isinstance(kind, str):
            raise InputError(
                f"supports.{end}",
                f"must be a string, one of {', '.join(SUPPORT_KINDS)} (got a TOML {toml_type(kind)})",
            )
        kinds[end] = kind.strip()
    parsed = parse_spans(table)
    spans = parsed[0] if parsed is not None else (span,)
    return Supports(left=kinds["left"], right=kinds["right"], spans=spans)


def require_paper_supports(supports: Supports | None, command: str) -> None:
    """Refuse supports other than the paper's (one span, forks at both ends) for ``command``.

    Raises
    ------
    InputError
        With field ``supports``: the command solves only the paper's fork-supported single
        span (its sine modes, Eqs. 7 and 11).
    """
    if supports is None or supports.is_paper:
        return
    raise InputError(
        "supports",
        f"`ftvib {command}` solves only one span with fork supports (the paper's sine modes); "
        f"it cannot yet use {supports.describe()}",
    )


#: Relative distance (of the beam's length) within which a point is on a support.
ON_SUPPORT = 1e-9


def parse_point(value: object, supports: Supports | None, field: str) -> float:
    """Return a point of a beam with ``supports`` in m, from ``x = 0`` (e.g. ``"35 m"``).

    The point must lie on the beam and not on a support that fixes ``w``, ``v`` and
    ``theta`` (there every response is zero): a free end is allowed, a fork, clamped end or
    pier is not.

    Raises
    ------
    InputError
        Naming ``field``: not a length, outside the beam, on a support, or given without
        ``[supports]`` other than the paper's (whose report shows the midspan, as the paper).
    """
    if supports is None or supports.is_paper:
        raise InputError(
            field,
            "is the point of interest of a beam with [supports] other than forks on one "
            "span; the paper's report shows the midspan (its Figs. 4-12)",
        )
    x = quantity(
        value, "length", field, f'{field.rsplit(".", 1)[-1]} = "10 m"', "with a unit of length"
    )
    length = supports.length
    if not 0.0 <= x <= length:
        raise InputError(field, f"must lie on the beam, from 0 m to {length:g} m (got {x:g} m)")
    held = list(supports.piers)
    held += [0.0] if FIXED[supports.left] else []
    held += [length] if FIXED[supports.right] else []
    near = [p for p in held if abs(x - p) <= ON_SUPPORT * length]
    if near:
        raise InputError(
            field, f"is on the support at {near[0]:g} m, where w, v and theta are zero; move it"
        )
    return x
