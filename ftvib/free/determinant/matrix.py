"""The 8x8 boundary-condition matrix of Eqs. (9)-(13) at a trial omega, and its determinant.

For a trial ``omega`` the characteristic equation (11),
``alpha rho^8 + beta rho^6 + gamma rho^4 + delta rho^2 + epsilon = 0`` with the
coefficients (10), is a quartic in ``s = rho^2``; its four roots give the eight
``rho_j = -+sqrt(s)``, the general solution of Eq. (9) is
``thetabar = sum_j k_j exp(rho_j (x - x0_j))`` (Eq. 13 in exponential form) and the eight
boundary conditions (12) give ``M(omega) k = 0``.  The coupled frequencies are the
``omega > 0`` at which ``M`` is singular with a non-trivial mode (see
:mod:`ftvib.free.determinant.modes` for the acceptance test).  Everything numeric comes from the
generated kernels ``charpoly`` and ``bc_column`` (:mod:`ftvib.codegen`).

Scaling.  A column uses the basis ``exp(rho x)`` (``x0 = 0``) if ``Re rho <= 0`` and
``exp(rho (x - l))`` (``x0 = l``) if ``Re rho > 0``, so no entry grows like
``exp(|rho| l)``; rows are then scaled to unit max-norm and columns to unit 2-norm.
These scalings are positive and continuous in ``omega``, so they move no root.

Degenerate sections.  Every function takes the :class:`~ftvib.free.determinant.problems.Problem`
to solve (default: the paper's); a reduced problem of order ``2N`` (``zM``, ``CM`` or ``Jd``
zero, :mod:`ftvib.free.determinant.problems`) has a polynomial of degree ``N`` in ``s`` and a
``2N x 2N`` matrix, built the same way from its own kernels.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import mpmath
import numpy as np

from ftvib.codegen import kernel
from ftvib.free.determinant.problems import PAPER, Problem

# ------------------------------------------------------------------ roots of Eq. (11)


def _snap_tolerance() -> Any:
    return mpmath.mpf(10) ** (-(mpmath.mp.dps // 2))


def _polished_roots(coeffs: Sequence[Any]) -> list[Any] | None:
    """Return the roots of the polynomial ``coeffs`` (highest power first) at the working precision.

    Double-precision eigenvalues of the companion matrix (:func:`numpy.roots`), each
    polished by Newton's iteration in mpmath (quadratic convergence: a few steps from 16
    digits to the working precision).  ``None`` if that does not give distinct, converged
    roots (the coefficients overflow a double, or two roots are close); the caller then
    uses :func:`mpmath.polyroots`.
    """
    as_float = np.array([float(mpmath.re(c)) for c in coeffs])
    if not (np.all(np.isfinite(as_float)) and as_float[0] != 0):
        return None
    try:
        start = np.roots(as_float)
    except np.linalg.LinAlgError:
        return None
    if start.size != len(coeffs) - 1 or not np.all(np.isfinite(start)):
        return None
    dcoeffs = [c * (len(coeffs) - 1 - i) for i, c in enumerate(coeffs[:-1])]
    eps = mpmath.mpf(2) ** (-mpmath.mp.prec + 4)
    roots = []
    for z0 in start:
        z = mpmath.mpc(complex(z0)) if z0.imag else mpmath.mpf(float(z0.real))
        for _ in range(2 * mpmath.mp.prec.bit_length() + 8):
            slope = mpmath.polyval(dcoeffs, z)
            if slope == 0:
                return None  # a multiple root
            step = mpmath.polyval(coeffs, z) / slope
            z -= step
            if abs(step) <= eps * abs(z):
                break
        else:
            return None
        roots.append(z)
    if len(roots) < 2:
        return roots
    sep = min(abs(a - b) for i, a in enumerate(roots) for b in roots[i + 1 :])
    if not sep > mpmath.mpf(10) ** (-(mpmath.mp.dps // 4)) * max(abs(r) for r in roots):
        return None  # close roots: Newton may have converged twice to one of them
    return roots


def characteristic_roots(omega: Any, B: Sequence[Any], problem: Problem = PAPER) -> list[Any]:
    """Return the eight roots ``rho_j`` of Eq. (11) at ``omega``, in canonical order (mpmath).

    (``2N`` roots of the polynomial of ``problem``.)  The four roots ``s = rho^2`` of the
    quartic (11) come from :func:`_polished_roots`
    (:func:`mpmath.polyroots` where that declines); roots whose imaginary part is below
    half the working precision are snapped to the real axis; then they are sorted.

    Parameters
    ----------
    omega
        Circular frequency (rad/s), an mpmath number (current precision is used).
    B
        Packed beam tuple as mpmath numbers (:func:`ftvib.free.sine_modes.mp_beam`).
    problem
        The problem (:mod:`ftvib.free.determinant.problems`).
    """
    coeffs = kernel(problem.charpoly, "mpmath")(omega, B)
    s_roots = _polished_roots(coeffs)
    if s_roots is None:
        s_roots = mpmath.polyroots(coeffs, maxsteps=200, extraprec=mpmath.mp.prec)
    tol = _snap_tolerance()
    snapped = []
    for s in s_roots:
        s = mpmath.mpc(s)
        snapped.append(mpmath.mpf(s.real) if abs(s.imag) <= tol * abs(s) else s)
    snapped.sort(key=lambda z: (mpmath.re(z), mpmath.im(z)))
    rho: list[Any] = []
    for s in snapped:
        if isinstance(s, mpmath.mpf) and s < 0:
            k = mpmath.sqrt(-s)
            rho += [mpmath.mpc(0, -k), mpmath.mpc(0, k)]
        else:
            r = mpmath.sqrt(s)
            rho += [-r, r]
    return rho


def basis_origin(rho: Any, span: Any) -> Any:
    """``x0`` of the scaled basis ``exp(rho (x - x0))``: ``l`` if ``Re rho > 0`` else 0."""
    return span if mpmath.re(rho) > 0 else 0


def boundary_matrix(
    omega: Any, B: Sequence[Any], rho: Sequence[Any] | None = None, problem: Problem = PAPER
) -> Any:
    """Return the 8x8 matrix of Eqs. (12)-(13) in the scaled basis (mpmath, not equilibrated).

    Column ``j`` holds the eight boundary operators (``theta, theta'', v, v''`` at 0, then
    at ``l``) applied to ``exp(rho_j (x - x0_j))`` (kernel ``bc_column``); for a reduced
    ``problem`` the ``2N`` operators of its kernel.
    """
    if rho is None:
        rho = characteristic_roots(omega, B, problem)
    col = kernel(problem.column, "mpmath")
    size = 2 * problem.size
    M = mpmath.matrix(size, size)
    for j, r in enumerate(rho):
        entries = col(r, omega, B)
        part = entries[size : 2 * size] if mpmath.re(r) > 0 else entries[:size]
        for i in range(size):
            M[i, j] = part[i]
    return M


def equilibrate(M: Any) -> tuple[Any, list[Any]]:
    """Scale rows to unit max-norm, then columns to unit 2-norm; return ``(M', col_scale)``.

    ``M' = R M C^-1`` with ``C = diag(col_scale)``: a null vector ``k'`` of ``M'`` gives
    ``k = C^-1 k'`` for ``M``.
    """
    A = M.copy()
    for i in range(A.rows):
        s = max(abs(A[i, j]) for j in range(A.cols))
        for j in range(A.cols):
            A[i, j] /= s
    scale = []
    for j in range(A.cols):
        s = mpmath.sqrt(mpmath.fsum(abs(A[i, j]) ** 2 for i in range(A.rows)))
        scale.append(s)
        for i in range(A.rows):
            A[i, j] /= s
    return A, scale


def normalised_determinant(omega: Any, B: Sequence[Any], problem: Problem = PAPER) -> Any:
    """Real, phase-normalised determinant ``Re(det(M') / i^N)`` (mpmath); see module notes."""
    rho = characteristic_roots(omega, B, problem)
    A, _ = equilibrate(boundary_matrix(omega, B, rho, problem))
    n_neg = sum(1 for r in rho if mpmath.re(r) == 0 and mpmath.im(r) > 0)
    try:
        det = mpmath.det(A)
    except (TypeError, ZeroDivisionError):
        # mpmath's LU finds no pivot in an exactly singular matrix (omega is a root to
        # the last bit) and fails instead of returning 0.
        return mpmath.mpf(0)
    return mpmath.re(det / mpmath.mpc(0, 1) ** n_neg)
