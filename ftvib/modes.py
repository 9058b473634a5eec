"""Closed-form modes of the simply supported beam: Eqs. (7), (11), (14), (5b).

For each ``n`` the vertical mode ``X_n = sin(n pi x / l)`` has ``omega_kn`` of Eq. (7),
and the coupled lateral-torsional problem has two modes ``Psi_n = sin(n pi x / l)``,
``Z_n = r Psi_n`` with ``omega_sigma_n^2`` the two roots of Eq. (11) at ``rho = i n pi / l``.
The branch is named by where the mode's kinetic energy sits: ``lateral`` if
``m r^2 > ThetaM`` (more in the lateral motion of S), else ``torsional``.  All evaluation
goes through generated kernels (:mod:`ftvib.codegen`); nothing here is retyped.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ftvib.codegen import kernel
from ftvib.model import Beam


def beam_args(beam: Beam) -> tuple[float, ...]:
    """The packed beam tuple every kernel takes: ``(l, E, G, Jy, Jz, Jd, CM, zM, m, ThetaM)``."""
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
    return np.sqrt(kernel("omega_k2")(n, beam_args(beam)))


def coupled_modes(beam: Beam, n_max: int) -> CoupledModes:
    """Closed-form coupled modes for ``n = 1..n_max`` (both roots of Eq. 11 per ``n``)."""
    n = np.arange(1, n_max + 1)
    args = beam_args(beam)
    lower, upper = kernel("omega2_coupled")(n, args)
    omega2 = np.stack([lower, upper], axis=1)
    nn = np.stack([n, n], axis=1)
    if beam.zM == 0.0:
        # Decoupled limit: the lateral mode has no rotation (r infinite); the torsional none
        # of v.  Report r = inf for the pure lateral root and 0 for the torsional root.
        lat2 = np.asarray(kernel("omega_k2")(n, args)) * beam.Jz / beam.Jy
        is_lat = np.isclose(omega2, lat2[:, None], rtol=1e-12, atol=0.0)
        r = np.where(is_lat, np.inf, 0.0)
    else:
        r = np.asarray(kernel("ratio_r")(nn, omega2, args), dtype=float)
        is_lat = beam.m * r**2 > beam.ThetaM
    with np.errstate(invalid="ignore"):
        norm = np.sqrt(1.0 + r**2)
        v_part = np.where(np.isinf(r), 1.0, r / norm)
        theta_part = np.where(np.isinf(r), 0.0, 1.0 / norm)
    return CoupledModes(
        n=n, omega=np.sqrt(omega2), r=r, lateral=is_lat, v_part=v_part, theta_part=theta_part
    )


def ranked_coupled(beam: Beam, count: int) -> list[tuple[int, str, float, float]]:
    """The ``count`` lowest coupled modes over all ``n`` and both branches.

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
