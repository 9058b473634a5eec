"""Frequency tables: vertical ``omega_kn`` (Eq. 7) and coupled ``omega_sigma`` (Eq. 11).

Two routes for the coupled lateral-torsional frequencies:

``closed-form``
    For the simply supported beam ``thetabar = sin(n pi x / l)`` satisfies the boundary
    conditions (12), and Eq. (11) at ``rho = i n pi / l`` is a quadratic in ``omega^2``
    per ``n`` (kernel ``omega2_coupled``; :mod:`ftvib.free.sine_modes`).
``determinant``
    The roots in ``omega`` of the 8x8 boundary-condition determinant of Eqs. (12)-(13)
    (:mod:`ftvib.free.determinant`), which does not assume the mode shape; needs ``zM != 0``.

Both are ranked by ``omega`` over all ``n`` and both branches.  With the optional energy
terms of ``[model]`` (``model=``, a :class:`~ftvib.model.terms.ModelTerms` with terms in force)
both routes use the model's own kernels: the sine modes of :mod:`ftvib.free.model_modes` and
the determinant of the extended Eq. (11) (:func:`ftvib.free.determinant.problems.model_problem`).  With ``digits`` the
frequencies are also computed with mpmath (kernels' ``mpmath`` backend at
``digits + 10`` decimal digits) and given as decimal strings with ``digits`` significant
digits, and the float ``omega`` is the double nearest to the mpmath value (without
``digits``: the double-precision kernel's value).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import mpmath

from ftvib.codegen import kernel
from ftvib.free import model_modes
from ftvib.free.determinant.modes import energy_branch
from ftvib.free.determinant.roots import DEFAULT_DIGITS, find_roots
from ftvib.free.determinant.roots import MAX_COUNT as DET_MAX_COUNT
from ftvib.free.determinant.roots import MAX_DIGITS as DET_MAX_DIGITS
from ftvib.free.sine_modes import coupled_modes, mp_beam, vertical_omegas
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.model.terms import ModelTerms
from ftvib.model.validate import check_int

#: The two routes to the coupled frequencies.
METHODS = ("closed-form", "determinant")

#: Largest number of modes per table.
MAX_COUNT = 1000

#: Largest number of significant digits for the closed form.
MAX_DIGITS = 1000

#: Guard digits: mpmath works at ``digits + GUARD_DIGITS`` decimal digits.
GUARD_DIGITS = 10


@dataclass(frozen=True)
class VerticalFrequency:
    """One vertical bending frequency, Eq. (7).

    Attributes
    ----------
    n : int
        Half-wave number of the mode shape ``sin(n pi x / l)``.
    omega : float
        Circular frequency (rad/s), double precision.
    omega_digits : str or None
        ``omega`` with the requested significant digits (mpmath), or None.
    """

    n: int
    omega: float
    omega_digits: str | None = None


@dataclass(frozen=True)
class CoupledFrequency:
    """One coupled lateral-torsional mode, ranked by ``omega`` over all ``n`` and branches.

    Attributes
    ----------
    rank : int
        1 for the lowest.
    n : int
        Half-wave number of the mode shape ``sin(n pi x / l)``.
    branch : str
        ``"lateral"`` or ``"torsional"`` (where the mode's kinetic energy mostly is).
    omega : float
        Circular frequency (rad/s), double precision.
    omega_digits : str or None
        ``omega`` with the requested significant digits (mpmath), or None.
    lateral_per_rotation : float
        ``Z_n / Psi_n`` (m/rad); infinite for a pure lateral mode (``zM = 0``).
    """

    rank: int
    n: int
    branch: str
    omega: float
    omega_digits: str | None
    lateral_per_rotation: float


def check_count(count: object, field: str = "count", limit: int = MAX_COUNT) -> int:
    """Validate a number of modes (1..``limit``)."""
    return check_int(count, field, 1, limit)


def check_digits(digits: object, field: str = "digits", limit: int = MAX_DIGITS) -> int:
    """Validate a number of significant digits (1..``limit``)."""
    return check_int(digits, field, 1, limit)


def format_digits(value: object, digits: int) -> str:
    """Return ``value`` (an mpmath number) as a fixed-point decimal string.

    It has ``digits`` significant digits (trailing zeros kept).
    """
    return mpmath.nstr(
        value, digits, strip_zeros=False, min_fixed=-mpmath.inf, max_fixed=mpmath.inf
    )


def _in_force(model: ModelTerms | None) -> ModelTerms | None:
    """``model`` if it has a term in force, else None (the paper's model, its kernels)."""
    return model if model is not None and model.names else None


def vertical_frequencies(
    beam: Beam, count: int, digits: int | None = None, model: ModelTerms | None = None
) -> list[VerticalFrequency]:
    """Return the first ``count`` vertical frequencies ``omega_kn``, Eq. (7).

    Parameters
    ----------
    beam
        The beam.
    count
        Number of modes (``n = 1..count``).
    digits
        If given, also compute each with mpmath to this many significant digits.
    model
        The optional energy terms (None: the paper's model).
    """
    check_count(count)
    model = _in_force(model)
    omegas = (
        vertical_omegas(beam, count)
        if model is None
        else model_modes.vertical_omegas(beam, model, count)
    )
    strings: list[str | None] = [None] * count
    if digits is not None:
        check_digits(digits)
        k = kernel("omega_k2", "mpmath")
        with mpmath.workdps(digits + GUARD_DIGITS):
            if model is None:
                B = mp_beam(beam)
                exact = [mpmath.sqrt(k(n, B)) for n in range(1, count + 1)]
            else:
                exact = [model_modes.vertical_omega_mp(beam, model, n) for n in range(1, count + 1)]
            strings = [format_digits(w, digits) for w in exact]
    return [
        VerticalFrequency(n=n, omega=float(w), omega_digits=s)
        for n, w, s in zip(range(1, count + 1), omegas, strings, strict=True)
    ]


def coupled_frequencies(
    beam: Beam,
    count: int,
    digits: int | None = None,
    method: str = "closed-form",
    model: ModelTerms | None = None,
) -> list[CoupledFrequency]:
    """Return the ``count`` lowest coupled frequencies ``omega_sigma``.

    They are ranked over all ``n`` and both branches.

    Parameters
    ----------
    beam
        The beam.
    count
        Number of modes.
    digits
        Significant digits of ``omega_digits`` (closed form: None skips mpmath; the
        determinant always works in mpmath, default 30).
    method
        ``"closed-form"`` or ``"determinant"``.
    model
        The optional energy terms (None: the paper's model).

    Raises
    ------
    InputError
        For a bad ``count``, ``digits`` or ``method``, or ``zM = 0`` with the determinant.
    """
    model = _in_force(model)
    if method == "closed-form":
        return _closed_form(beam, check_count(count), digits, model)
    if method == "determinant":
        return _determinant(beam, count, digits, model)
    raise InputError("method", f"unknown method {method!r}; choose one of {', '.join(METHODS)}")


def _closed_form(
    beam: Beam, count: int, digits: int | None, model: ModelTerms | None = None
) -> list[CoupledFrequency]:
    # The count lowest modes have n <= count (the lower branch increases with n and
    # lies below the upper one), so n = 1..count + 2 holds them with a margin for ties.
    if model is None:
        modes = coupled_modes(beam, count + 2)
    else:
        modes = model_modes.coupled_modes(beam, model, count + 2)
    cand = sorted((float(modes.omega[i, j]), i, j) for i in range(len(modes.n)) for j in range(2))[
        : count + 2
    ]
    strings: dict[tuple[int, int], str] = {}
    exact: dict[tuple[int, int], Any] = {}
    if digits is not None:
        check_digits(digits)
        k = kernel("omega2_coupled", "mpmath")
        with mpmath.workdps(digits + GUARD_DIGITS):
            B = mp_beam(beam)
            if model is None:
                roots = {i: k(int(modes.n[i]), B) for _, i, _ in cand}
            else:
                roots = {
                    i: model_modes.coupled_omega2_mp(beam, model, int(modes.n[i]))
                    for _, i, _ in cand
                }
            exact = {(i, j): mpmath.sqrt(roots[i][j]) for _, i, j in cand}
            cand.sort(key=lambda c: exact[(c[1], c[2])])
            strings = {key: format_digits(v, digits) for key, v in exact.items()}
    out = []
    for rank, (w, i, j) in enumerate(cand[:count], start=1):
        out.append(
            CoupledFrequency(
                rank=rank,
                n=int(modes.n[i]),
                branch=modes.branch(i, j),
                omega=float(exact[(i, j)]) if digits is not None else w,
                omega_digits=strings.get((i, j)),
                lateral_per_rotation=float(modes.r[i, j]),
            )
        )
    return out


def _determinant(
    beam: Beam, count: int, digits: int | None, model: ModelTerms | None = None
) -> list[CoupledFrequency]:
    check_count(count, limit=DET_MAX_COUNT)
    digits = DEFAULT_DIGITS if digits is None else check_digits(digits, limit=DET_MAX_DIGITS)
    modes = find_roots(beam, count, digits, model)
    out = []
    for rank, mode in enumerate(modes, start=1):
        branch, ratio = energy_branch(mode, beam)
        out.append(
            CoupledFrequency(
                rank=rank,
                n=mode.n,
                branch=branch,
                omega=float(mode.omega),
                omega_digits=format_digits(mode.omega, digits),
                lateral_per_rotation=ratio,
            )
        )
    return out


def frequency_hz(omega: float) -> float:
    """``f = omega / (2 pi)`` in Hz."""
    return omega / (2.0 * math.pi)
