"""Magnitude guard of the moving-load series (Eqs. 17-19) before it is evaluated.

The modal series computes the response per unit load and multiplies it by ``P`` (``w``) or
``e P`` (``v``, ``theta``, the torque of Eq. 16c); its kernels take ``Omega_n = n pi c / l``,
the passage time ``t_e = l / c`` and products of them with the modal frequencies.  Inputs
that are valid one by one can overflow or underflow together: ``e = 1e305 m`` with
``P = 1500 kp`` makes ``e P = inf``; at ``c = 1e250 m/s`` the passage is so short that the
response (about ``(omega_1 t_e)^2`` times the static one) underflows to an exact 0.  This
guard refuses such inputs with one :class:`~ftvib.model.errors.InputError` naming them,
before any kernel runs:

* ``|P|`` and ``|e P|`` must lie in ``[TINY_LOAD, HUGE_LOAD]`` (or be 0), so that their
  products with the unit-load response (about ``1e-12..1e3`` m per N for any beam ftvib
  accepts) stay normal doubles;
* ``omega_1 t_e``, the first (lowest) frequency times the shortest passage, must be at least
  :data:`MIN_PASSAGE_PHASE`: then the largest response is at least ``1e-100`` of the static
  one, far inside the range of doubles.

What remains -- rounding noise of very fast loads and long histories -- is the a-priori
bound of :mod:`ftvib.forced.error_bound`.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from ftvib.model.beam import Beam
from ftvib.model.errors import InputError

#: Largest ``|P|`` (N) and ``|e P|`` (N m) accepted: 1e150, about 1e144 times a heavy truck.
HUGE_LOAD = 1e150
#: Smallest non-zero ``|P|`` (N) and ``|e P|`` (N m) accepted.
TINY_LOAD = 1e-150
#: Smallest ``omega_1 l / c`` accepted (first frequency times the passage time).
MIN_PASSAGE_PHASE = 1e-50
#: Largest ``omega_1 l / c`` accepted (a slower load is refused long before by the
#: rounding bound; this keeps the time grid finite).
MAX_PASSAGE_PHASE = 1e50


def check_load_size(P: float, e: float, where: str = "load", which: str = "") -> None:
    """Refuse ``P`` and ``e P`` outside ``[TINY_LOAD, HUGE_LOAD]`` (0 is allowed).

    Parameters
    ----------
    P, e : float
        Force in N and eccentricity in m.
    where : str
        The field named in the message (``load``, ``loads``, ``vehicle``).
    which : str
        Words naming the load within it (``"axle 3: "``), or empty.

    Raises
    ------
    InputError
        ``load: P e = 1.5e+309 N m overflows; ...``.
    """
    with_e = abs(P) * abs(e) if P and e else 0.0
    for label, value, unit in (("P", abs(P), "N"), ("P e", with_e, "N m")):
        if not value <= HUGE_LOAD:
            raise InputError(
                where,
                f"{which}{label} = {value:.3g} {unit} overflows: at most {HUGE_LOAD:g} {unit} "
                "can be computed (check the units of the force and the eccentricity)",
            )
        if 0 < value < TINY_LOAD:
            raise InputError(
                where,
                f"{which}{label} = {value:.3g} {unit} underflows: at least {TINY_LOAD:g} {unit} "
                "(or exactly 0) can be computed (check the units)",
            )


def check_speeds(
    beam: Beam, speeds: Iterable[float], field: str = "speed", t_after: float = 0.0
) -> None:
    """Refuse a passage too short for its response to be a double (module docstring).

    Parameters
    ----------
    beam : Beam
        The beam; its first vertical frequency ``omega_1`` is used (coupled ones are of the
        same order or higher, so the check is conservative for them).
    speeds : iterable of float
        The speeds in m/s (only the largest matters).
    field : str
        The input named in the message (``--speed``, ``--to``, ``loads.speed``).
    t_after : float
        Free vibration after the exit, s: ``omega_1 t_after`` is bounded like the passage
        (:data:`MAX_PASSAGE_PHASE`, naming ``--after-exit``).

    Raises
    ------
    InputError
        Naming ``field``.
    """
    cs = [float(s) for s in speeds]
    c, slow = max(cs), min(cs)
    omega_1 = (math.pi / beam.span) ** 2 * math.sqrt(beam.E * beam.Jy / beam.m)
    longest = omega_1 * beam.span / slow if slow > 0 else math.inf
    if not longest <= MAX_PASSAGE_PHASE:
        raise InputError(
            field,
            f"{slow:.3g} m/s takes {beam.span / slow:.3g} s to cross the span, {longest:.3g} rad "
            f"of the first mode (at most {MAX_PASSAGE_PHASE:g} rad); use a faster speed",
        )
    if not omega_1 * t_after <= MAX_PASSAGE_PHASE:
        raise InputError(
            "--after-exit",
            f"{t_after:.3g} s is {omega_1 * t_after:.3g} rad of the first mode (at most "
            f"{MAX_PASSAGE_PHASE:g} rad); use a shorter free vibration",
        )
    phase = omega_1 * beam.span / c if math.isfinite(c) and c > 0 else 0.0
    if not phase >= MIN_PASSAGE_PHASE:
        raise InputError(
            field,
            f"{c:.3g} m/s crosses the span in {beam.span / c:.3g} s, {phase:.3g} rad of the "
            f"first mode (at least {MIN_PASSAGE_PHASE:g} rad): the response would underflow "
            "double precision; use a slower speed",
        )


def check_moving_load(
    beam: Beam,
    P: float,
    e: float,
    speeds: Iterable[float],
    *,
    where: str = "load",
    speed_field: str = "speed",
    t_after: float = 0.0,
) -> None:
    """:func:`check_load_size` and :func:`check_speeds` in one call."""
    check_load_size(P, e, where)
    check_speeds(beam, speeds, speed_field, t_after)
