"""Mode shapes of the coupled problem: Eqs. (8), (13), (14).

Two kinds of mode, each giving ``Psi_n(x) = thetabar(x)`` (rad) and ``Z_n(x) = vbar(x)``
(m) as functions of ``x`` for the orthogonality check (15):

* :class:`SineMode`: the closed form ``(Z_n, Psi_n) = (v_part, theta_part) sin(n pi x / l)``
  (:func:`ftvib.free.sine_modes.coupled_modes`).
* :class:`DeterminantMode`: from the null vector ``k`` of the 8x8 matrix
  (:mod:`ftvib.free.determinant`), ``thetabar = sum_j k_j exp(rho_j (x - x0_j))`` (Eq. 13) and
  ``vbar = sum_j k_j B_v(rho_j) exp(rho_j (x - x0_j))`` (Eq. 8), where
  ``B_v(rho)`` is entry 3 of kernel ``bc_column`` (the Eq. 8 operator applied to
  ``exp(rho x)``, divided by it).  For a reduced problem of a degenerate section
  (:mod:`ftvib.free.determinant.problems`) the unknown is ``thetabar`` or ``vbar`` and both
  shapes come from the shape entries of its column kernel (``thetabar = sum_j k_j
  B_theta(rho_j) exp(...)``; ``B_theta = 0`` for the lateral problem of ``zM = 0``).

Acceptance test of a determinant root (:func:`accept`), documented here because it decides
what counts as an eigenvalue:

1. *Boundary conditions*: the smallest singular value of the equilibrated matrix (unit
   columns) is below ``10^-(dps/2)``: the null vector satisfies the eight conditions (12)
   to half the working precision.
2. *Non-trivial shape*: ``max_x |thetabar(x)|`` (the unknown of the problem) over 65 points of ``[0, l]`` is at least
   :data:`MIN_SHAPE_RATIO` times ``sum_j |k_j|``.  Each scaled basis function has modulus
   at most 1 on ``[0, l]``, so the ratio is at most 1; a genuine mode (a sine) gives about
   0.5-1, while a degenerate null vector (two equal roots ``rho_i = rho_j`` give
   ``k_i = -k_j`` and ``thetabar = 0``; at ``omega -> 0`` the roots merge at 0) gives
   about ``10^-dps``.
3. *Real shape*: after removing a constant phase the imaginary part of ``thetabar`` is
   below ``10^-(dps/2)`` of its maximum (a simply supported mode is real up to a factor).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import mpmath
import numpy as np

from ftvib.codegen import kernel
from ftvib.free.determinant.matrix import (
    basis_origin,
    boundary_matrix,
    characteristic_roots,
    equilibrate,
)
from ftvib.free.determinant.problems import PAPER, Problem
from ftvib.model.beam import Beam

#: Smallest ``max |thetabar| / sum |k_j|`` of an accepted mode (criterion 2).
MIN_SHAPE_RATIO = 1e-6

#: Points on ``[0, l]`` at which the shape is sampled for criteria 2 and 3.
SAMPLE_POINTS = 65


@dataclass(frozen=True)
class SineMode:
    """A closed-form coupled mode: ``(Z_n, Psi_n) = (v_part, theta_part) sin(n pi x / l)``."""

    n: int
    span: float
    v_part: float
    theta_part: float
    omega: float

    def theta(self, x: np.ndarray) -> np.ndarray:
        """``Psi_n(x)`` (rad)."""
        return self.theta_part * np.sin(self.n * np.pi * np.asarray(x) / self.span)

    def v(self, x: np.ndarray) -> np.ndarray:
        """``Z_n(x)`` (m)."""
        return self.v_part * np.sin(self.n * np.pi * np.asarray(x) / self.span)


@dataclass(frozen=True)
class DeterminantMode:
    """A mode from the null vector of the boundary-condition matrix at a root ``omega``.

    Attributes
    ----------
    omega : mpmath.mpf
        The root (rad/s).
    span : mpmath.mpf
        ``l`` (m).
    rho, k, bv, x0 : tuple
        Characteristic roots, coefficients (scaled so that the unknown is real with
        maximum 1 on the sample points), ``B_v(rho_j)`` and basis origins.
    sigma_min : mpmath.mpf
        Smallest singular value of the equilibrated matrix (criterion 1).
    shape_ratio : mpmath.mpf
        ``max |thetabar| / sum |k_j|`` before scaling (criterion 2).
    imag_ratio : mpmath.mpf
        ``max |Im thetabar| / max |thetabar|`` after removing the phase (criterion 3).
    dps : int
        Working precision (decimal digits) it was computed at.
    bt : tuple or None
        ``B_theta(rho_j)`` of a reduced problem; None for the paper's (``thetabar`` is the
        unknown, ``B_theta = 1``).
    """

    omega: Any
    span: Any
    rho: tuple[Any, ...]
    k: tuple[Any, ...]
    bv: tuple[Any, ...]
    x0: tuple[Any, ...]
    sigma_min: Any
    shape_ratio: Any
    imag_ratio: Any
    dps: int
    bt: tuple[Any, ...] | None = None

    def _theta_weights(self) -> list[Any]:
        if self.bt is None:
            return list(self.k)
        return [kj * b for kj, b in zip(self.k, self.bt, strict=True)]

    def theta_mp(self, x: Any) -> Any:
        """``thetabar(x)`` at one point, mpmath (complex; real up to rounding)."""
        return mpmath.fsum(
            kj * mpmath.exp(r * (x - x0))
            for kj, r, x0 in zip(self._theta_weights(), self.rho, self.x0, strict=True)
        )

    def v_mp(self, x: Any) -> Any:
        """``vbar(x)`` at one point, mpmath (Eq. 8)."""
        return mpmath.fsum(
            kj * b * mpmath.exp(r * (x - x0))
            for kj, b, r, x0 in zip(self.k, self.bv, self.rho, self.x0, strict=True)
        )

    def _eval(self, x: np.ndarray, weights: Sequence[Any]) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        out = np.zeros(x.shape, dtype=complex)
        for w, r, x0 in zip(weights, self.rho, self.x0, strict=True):
            out += complex(w) * np.exp(complex(r) * (x - float(x0)))
        return out.real

    def theta(self, x: np.ndarray) -> np.ndarray:
        """``Psi(x) = thetabar(x)`` (rad), double precision."""
        return self._eval(x, self._theta_weights())

    def v(self, x: np.ndarray) -> np.ndarray:
        """``Z(x) = vbar(x)`` (m), double precision (Eq. 8)."""
        return self._eval(x, [kj * b for kj, b in zip(self.k, self.bv, strict=True)])

    @property
    def n(self) -> int:
        """Half-wave number: ``Im(rho_j) l / pi`` of the root pair carrying the mode."""
        j = max(
            (i for i, r in enumerate(self.rho) if mpmath.re(r) == 0),
            key=lambda i: abs(self.k[i]),
        )
        return int(mpmath.nint(abs(mpmath.im(self.rho[j])) * self.span / mpmath.pi))


def _null_vector(A: Any) -> tuple[list[Any], Any]:
    """Return the unit null vector of the (nearly singular, equilibrated) matrix ``A`` and ``|A k|``.

    Two steps of inverse iteration from a vector of ones (each an LU solve): at a root the
    smallest singular value is ``10^-digits`` or less and the next one is of order 1, so
    each step gains the whole working precision.  ``|A k|`` (unit ``k``) bounds the smallest
    singular value from above, which is what criterion 1 needs.  A matrix singular to the
    last bit (two equal columns), or one where the iteration leaves a residual above half
    the working precision (the small matrices of degenerate sections, whose null vectors
    can be orthogonal to the starting vector), falls back to the SVD.
    """
    k = mpmath.matrix([mpmath.mpc(1)] * A.rows)
    try:
        for _ in range(2):
            k = mpmath.lu_solve(A, k)
            k = k / mpmath.norm(k)
        residual = mpmath.norm(A * k)
        if residual < mpmath.mpf(10) ** (-(mpmath.mp.dps // 2)):
            return [k[i] for i in range(A.rows)], residual
    except (TypeError, ZeroDivisionError):
        pass  # exactly singular to the last bit: mpmath's LU finds no pivot
    # the SVD's last right singular vector
    _, S, V = mpmath.svd_c(A)
    return [mpmath.conj(V[V.rows - 1, j]) for j in range(A.cols)], S[len(S) - 1]


def null_mode(
    omega: Any, B: Sequence[Any], rho: Sequence[Any] | None = None, problem: Problem = PAPER
) -> DeterminantMode:
    """Return the mode of the null vector of the matrix at ``omega`` (mpmath; :func:`_null_vector`).

    Parameters
    ----------
    omega
        A root of the determinant (rad/s), mpmath number.
    B
        Packed beam tuple (:func:`ftvib.free.determinant.matrix.mp_beam`).
    rho
        The characteristic roots to use (default: :func:`ftvib.free.determinant.matrix.characteristic_roots`);
        given explicitly only to exercise the acceptance test on degenerate input.
    problem
        The problem (:mod:`ftvib.free.determinant.problems`; default the paper's).
    """
    if rho is None:
        rho = characteristic_roots(omega, B, problem)
    rho = tuple(rho)
    A, scale = equilibrate(boundary_matrix(omega, B, rho, problem))
    kprime, sigma_min = _null_vector(A)
    k = [kp / s for kp, s in zip(kprime, scale, strict=True)]
    span = B[0]
    x0 = tuple(basis_origin(r, span) for r in rho)
    xs = [span * i / (SAMPLE_POINTS - 1) for i in range(SAMPLE_POINTS)]
    vals = [
        mpmath.fsum(kj * mpmath.exp(r * (x - o)) for kj, r, o in zip(k, rho, x0, strict=True))
        for x in xs
    ]
    peak = max(vals, key=abs)
    total = mpmath.fsum(abs(kj) for kj in k)
    shape_ratio = abs(peak) / total if total else mpmath.mpf(0)
    if peak == 0:
        imag_ratio = mpmath.mpf(1)
        factor = mpmath.mpf(1)
    else:
        factor = mpmath.conj(peak) / abs(peak) ** 2
        imag_ratio = max(abs(mpmath.im(v * factor)) for v in vals)
    k_scaled = tuple(kj * factor for kj in k)
    col = kernel(problem.column, "mpmath")
    entries = [col(r, omega, B) for r in rho]
    bv = tuple(e[problem.v_entry] for e in entries)
    t = problem.theta_entry
    bt = None if t is None else tuple(e[t] for e in entries)
    return DeterminantMode(
        omega=omega,
        span=span,
        rho=rho,
        k=k_scaled,
        bv=bv,
        x0=x0,
        sigma_min=sigma_min,
        shape_ratio=shape_ratio,
        imag_ratio=imag_ratio,
        dps=mpmath.mp.dps,
        bt=bt,
    )


def accept(mode: DeterminantMode) -> bool:
    """Apply the acceptance test of the module docstring (criteria 1-3)."""
    half = mpmath.mpf(10) ** (-(mode.dps // 2))
    return bool(
        mode.omega > 0
        and mode.sigma_min < half
        and mode.shape_ratio >= MIN_SHAPE_RATIO
        and mode.imag_ratio < half
    )


def energy_branch(mode: Any, beam: Beam, nodes: int = 96) -> tuple[str, float]:
    """``("lateral"|"torsional", Z/Psi)`` of a mode from its kinetic energy split.

    ``lateral`` if ``m int Z^2 > ThetaM int Psi^2`` (as :mod:`ftvib.free.sine_modes`); the ratio is the
    least-squares ``int Z Psi / int Psi^2`` (m/rad), ``Z_n / Psi_n`` for a sine mode.
    """
    x, w = _gauss(beam.span, nodes)
    z, psi = mode.v(x), mode.theta(x)
    zz, pp, zp = (np.sum(w * a * b) for a, b in ((z, z), (psi, psi), (z, psi)))
    branch = "lateral" if beam.m * zz > beam.ThetaM * pp else "torsional"
    return branch, float(zp / pp) if pp > 0 else float("inf")


def _gauss(span: float, nodes: int) -> tuple[np.ndarray, np.ndarray]:
    t, w = np.polynomial.legendre.leggauss(nodes)
    return 0.5 * span * (t + 1.0), 0.5 * span * w
