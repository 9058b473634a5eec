"""Closed-form modes of the simply supported beam: Eqs. (7), (11), (14), (5b).

For each ``n`` the vertical mode ``X_n = sin(n pi x / l)`` has ``omega_kn`` of Eq. (7),
and the coupled lateral-torsional problem has two modes ``Psi_n = sin(n pi x / l)``,
``Z_n = r Psi_n`` with ``omega_sigma_n^2`` the two roots of Eq. (11) at ``rho = i n pi / l``.
The branch is named by where the mode's kinetic energy sits: ``lateral`` if
``m r^2 > ThetaM`` (more in the lateral motion of S), else ``torsional``.  All evaluation
goes through generated kernels (:mod:`ftvib.codegen`); nothing here is retyped.  The
frequencies and mode vectors are evaluated by :mod:`ftvib.free.closed_form` (natural units, an mpmath
fallback outside the verified range of double precision, and a clear error instead of NaN
or infinity).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import mpmath
import numpy as np

from ftvib.codegen import kernel
from ftvib.free.closed_form import coupled, null_vector, vertical_omega2
from ftvib.model.beam import Beam


def beam_args(beam: Beam) -> tuple[float, ...]:
    """Return the packed beam tuple every kernel takes: ``(l, E, G, Jy, Jz, Jd, CM, zM, m, ThetaM)``."""
    return (
        beam.span,
        beam.E,
        beam.G,
        beam.Jy,
        beam.Jz,
        beam.Jd,
        beam.CM,
        beam.zM,
        beam.m,
        beam.ThetaM,
    )


def exact_beam(beam: Beam) -> tuple[Fraction | float, ...]:
    """Return the packed beam tuple with each field's exact input value where it has one.

    A field with an exact input value (:attr:`ftvib.model.beam.Beam.exact`: the decimal
    number as written times the exact unit factor) is that :class:`~fractions.Fraction`;
    any other field is its double.
    """
    names = ("span", "E", "G", "Jy", "Jz", "Jd", "CM", "zM", "m", "ThetaM")
    return tuple(
        beam.exact.get(name, value) for name, value in zip(names, beam_args(beam), strict=True)
    )


def mp_beam(beam: Beam) -> tuple[Any, ...]:
    """Return the packed beam tuple as mpmath numbers at the working precision.

    A field with an exact input value (:func:`exact_beam`) is that value rounded to the
    working precision; any other field is its double's exact binary value.
    """
    return tuple(
        mpmath.mpf(v) if isinstance(v, float) else mpmath.mpf(v.numerator) / v.denominator
        for v in exact_beam(beam)
    )


@dataclass(frozen=True)
class CoupledModes:
    """Coupled lateral-torsional modes for ``n = 1..N``, both branches (arrays of shape (N, 2)).

    Attributes
    ----------
    n : ndarray of int, shape (N,)
        Half-wave numbers.
    omega : ndarray, shape (N, 2)
        Circular frequencies (rad/s); column 0 the lower root, column 1 the upper root.
    r : ndarray, shape (N, 2)
        ``Z_n / Psi_n`` in m/rad (lateral deflection of S per unit rotation).
    lateral : ndarray of bool, shape (N, 2)
        True where the mode is lateral-dominant (``m r^2 > ThetaM``).
    v_part, theta_part : ndarray, shape (N, 2)
        The mode shape as ``(Z_n, Psi_n) = (v_part, theta_part) sin(n pi x / l)``, scaled so
        that ``v_part**2 + theta_part**2 = 1`` (m and rad); finite also for ``zM = 0``,
        where ``r`` is infinite for the pure lateral modes.
    """

    n: np.ndarray
    omega: np.ndarray
    r: np.ndarray
    lateral: np.ndarray
    v_part: np.ndarray
    theta_part: np.ndarray

    def branch(self, i: int, j: int) -> str:
        """``"lateral"`` or ``"torsional"`` for mode ``(n[i], column j)``."""
        return "lateral" if self.lateral[i, j] else "torsional"


def vertical_omegas(beam: Beam, n_max: int) -> np.ndarray:
    """``omega_kn`` (rad/s) for ``n = 1..n_max``, Eq. (7)."""
    n = np.arange(1, n_max + 1)
    return np.sqrt(vertical_omega2(n, beam_args(beam)))


def mode_vectors(n: np.ndarray, omega2: np.ndarray, args: tuple) -> tuple[np.ndarray, np.ndarray]:
    """``(Z_n, Psi_n)`` amplitudes (unnormalised) of the modes at ``omega2``; arrays broadcast.

    The null vector of ``K_n - omega^2 M_n`` (kernel ``modal_KM``) from its better-conditioned
    row, :func:`ftvib.free.closed_form.null_vector`.  Row 1 alone (``r`` of kernel ``ratio_r``) loses
    all accuracy for the lateral root of a weakly coupled section (``zM`` small), where both
    of its entries are rounding noise; choosing the row whose ``K_ii - omega^2 M_ii`` is
    accurate makes ``Z / Psi`` accurate, and at ``zM = 0`` exactly ``inf`` (lateral) or 0
    (torsional).  :func:`coupled_modes` evaluates the same in natural units with the
    guards of :mod:`ftvib.free.closed_form`.
    """
    K11, K12, K22, M11, M22 = kernel("modal_KM")(n, args)
    return null_vector(K11, K12, K22, M11, M22, omega2)


def coupled_modes(beam: Beam, n_max: int) -> CoupledModes:
    """Closed-form coupled modes for ``n = 1..n_max`` (both roots of Eq. 11 per ``n``)."""
    n = np.arange(1, n_max + 1)
    omega2, v_part, theta_part = coupled(n, beam_args(beam))
    # Z / Psi; +inf for a mode without rotation (v_part = 1 by the sign convention).
    r = np.where(theta_part != 0, v_part / np.where(theta_part != 0, theta_part, 1.0), np.inf)
    r = r + 0.0
    is_lat = beam.m * v_part**2 > beam.ThetaM * theta_part**2
    return CoupledModes(
        n=n, omega=np.sqrt(omega2), r=r, lateral=is_lat, v_part=v_part, theta_part=theta_part
    )


def ranked_coupled(beam: Beam, count: int) -> list[tuple[int, str, float, float]]:
    """Return the ``count`` lowest coupled modes over all ``n`` and both branches.

    Returns
    -------
    list of (n, branch, omega, r)
        Ranked by omega (rad/s), ``r = Z_n / Psi_n`` in m/rad.
    """
    n_max = max(count, 4)
    while True:
        modes = coupled_modes(beam, n_max)
        flat = sorted((modes.omega[i, j], i, j) for i in range(n_max) for j in range(2))[:count]
        # Enough n: the highest candidate is below the lowest frequency of n_max + 1.
        if flat[-1][0] < modes.omega[-1, 0] or n_max > 100 * count:
            break
        n_max *= 2
    return [
        (int(modes.n[i]), modes.branch(i, j), float(w), float(modes.r[i, j])) for w, i, j in flat
    ]
