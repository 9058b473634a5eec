"""Coupled frequencies as the roots in omega of the 8x8 determinant of Eqs. (9)-(13).

The matrix and its real normalised determinant are :mod:`ftvib.free.determinant.matrix`;
the acceptance test of a root is :func:`ftvib.free.determinant.modes.accept`.

Canonical order and phase.  The ``s``-roots are sorted by real part (then imaginary part),
real roots are snapped to the real axis and each gives the pair ``(-sqrt(s), +sqrt(s))``
with the principal square root (for ``s < 0``: ``(-i k, +i k)``, ``k > 0``).  For the
simply supported beam the rows at ``x = 0`` and ``x = l`` involve only even powers of
``rho``, so the determinant factorises into a Vandermonde-like factor in the ``s_j``
(real, squared), ``2 i sin(k_j l)`` for each negative root ``s_j = -k_j^2`` and
``1 - exp(-2 r_j l) > 0`` for each positive root ``s_j = r_j^2``.  Dividing by
``i^N`` (``N`` = number of negative roots) therefore gives a real function,
:func:`normalised_determinant`, that changes sign at every simple root.

Spurious zeros.  The determinant also vanishes when two ``s``-roots coincide (two equal
columns) and at ``omega = 0`` (``s = 0`` is a double root and Eq. 8 is singular); there the
null vector gives ``thetabar = 0`` and the root is rejected.  For positive stiffnesses and
masses and ``zM != 0`` the four ``s``-roots are real and distinct for every ``omega > 0``
(two negative: the two branches of the dispersion relation ``det(K(k) - omega^2 M) = 0``
are strictly increasing in ``k``; two positive: each eigenvalue of
``r^4 A - r^2 B`` relative to the mass crosses ``omega^2`` once, and Descartes' rule
allows at most two positive roots), so rejections should not occur; the test guards
the numerics and non-physical input.

Degenerate sections.  A section with ``zM``, ``CM`` or ``Jd`` zero is solved by its reduced
problems (:mod:`ftvib.free.determinant.problems`): the same scan, refinement, acceptance and
completeness count for each, on its own polynomial in ``s`` and ``2N x 2N`` matrix (fork rows
of even order only, so the same real normalisation), and the roots of all merged.

Scan.  The double-precision scan (numpy kernels, vectorised over a grid of ``omega``)
uses a grid on which each ``k_j l / pi`` changes by at most :data:`MAX_PHASE_STEP` between
neighbours; candidates are the sign changes of :func:`normalised_determinant` and the
interior local minima of ``log |det|`` (two close roots give no sign change); each is
refined with :func:`mpmath.findroot` at ``digits + 10`` decimal digits and certified by a
sign change across ``omega (1 -+ 10^-(digits + 1))``.  The number of accepted roots below
the top of the scan is checked against the count of integers passed by the ``k_j l / pi``
(the number of zeros of the sine factors); a mismatch raises :class:`UnresolvedError`.

Limits.  The scan is in double precision.  A beam is refused with :class:`UnresolvedError`
(an :class:`~ftvib.model.errors.InputError` naming ``beam``, "use the closed form") after a bounded
amount of work when the scan cannot resolve its roots: a dimensionless group outside the
envelope of :mod:`ftvib.free.closed_form`; roots ``s`` of Eq. (11) spanning more than
:data:`MAX_ROOT_RATIO` at the top of the scan (a warping constant so small that the small
roots drown in the rounding of the large ones: about ``CM < 1e-15`` m^6 for the paper's
bridge); non-finite scan values; a scan grid that does not converge; a completeness
mismatch; or no complete set of roots after :data:`MAX_DOUBLINGS` doublings of the scan
range.  A candidate bracket that does not certify (a near-zero of ``|det|`` without a root,
as found for very weak coupling, ``zM < 1e-8`` m) is skipped; the completeness check
guarantees that no root was skipped.

"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import mpmath
import numpy as np

from ftvib.codegen import kernel
from ftvib.free import model_modes
from ftvib.free.closed_form import ENVELOPE_HIGH, ENVELOPE_LOW, in_envelope, natural_groups
from ftvib.free.determinant.matrix import normalised_determinant
from ftvib.free.determinant.modes import accept, null_mode
from ftvib.free.determinant.problems import PAPER, Problem, problems_for
from ftvib.free.sine_modes import beam_args, mp_beam
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.model.terms import ModelTerms
from ftvib.model.validate import check_int

#: Default number of significant digits of the determinant roots.
DEFAULT_DIGITS = 30

#: Largest ``digits`` accepted (working precision grows with it; 200 digits take minutes).
MAX_DIGITS = 200

#: Largest number of roots accepted in one call.
MAX_COUNT = 200

#: Guard digits: the working precision is ``digits + GUARD_DIGITS``.
GUARD_DIGITS = 10

#: Largest change of any ``k_j l / pi`` between neighbouring scan points.
MAX_PHASE_STEP = 0.125

#: Doublings of the scan range after the first scan before the beam is refused.
MAX_DOUBLINGS = 4

#: Largest ratio of the largest to the smallest ``|s|`` root of Eq. (11) at the top of the
#: scan (a warping constant ~1e-15 of the paper's gives 6e12 and is still resolved).
MAX_ROOT_RATIO = 1e14

#: Most points of one scan grid.
MAX_SCAN_POINTS = 200_000


class UnresolvedError(InputError):
    """The double-precision scan cannot resolve the determinant's roots for this beam."""

    def __init__(self, detail: str) -> None:
        super().__init__(
            "beam",
            f"the determinant method cannot resolve this beam's roots in double precision "
            f"({detail}); use the closed form",
        )


# ------------------------------------------------------------------ double-precision scan


def _s_roots_np(omega: np.ndarray, args: tuple[float, ...], problem: Problem = PAPER) -> np.ndarray:
    """Sorted, snapped roots ``s`` of Eq. (11) for each omega: shape (N, 4) complex.

    (Shape ``(N, problem.size)`` for a reduced problem.)
    """
    c = [
        np.broadcast_to(np.asarray(ci, dtype=float), omega.shape)
        for ci in kernel(problem.charpoly)(omega, [np.float64(x) for x in args])
    ]
    a = [ci / c[0] for ci in c]
    if not all(np.all(np.isfinite(ai)) for ai in a):
        raise UnresolvedError("the coefficients of Eq. (10) overflow")
    size = problem.size
    comp = np.zeros(omega.shape + (size, size))
    comp[:, 0, :] = -np.stack(a[1:], axis=-1)
    for i in range(1, size):
        comp[:, i, i - 1] = 1.0
    s = np.linalg.eigvals(comp).astype(complex)
    real = np.abs(s.imag) <= 1e-9 * np.abs(s)
    s = np.where(real, s.real + 0j, s)
    order = np.lexsort((s.imag, s.real), axis=-1)
    return np.take_along_axis(s, order, axis=-1)


def _scan_values(
    omega: np.ndarray, args: tuple[float, ...], problem: Problem = PAPER
) -> tuple[np.ndarray, np.ndarray]:
    """Normalised determinant (N,) and phases ``k_j l / pi`` (N, 4) on a grid (numpy)."""
    # Both bases are evaluated and one is picked per column: the other one may overflow
    # (exp(rho l) for Re rho > 0), which is harmless, so floating-point warnings are off.
    with np.errstate(all="ignore"):
        s = _s_roots_np(omega, args, problem)
        size = 2 * problem.size
        root = np.sqrt(s)
        rho = np.stack([-root, root], axis=-1).reshape(omega.shape + (size,))
        entries = kernel(problem.column)(rho, omega[:, None], [np.float64(x) for x in args])
        full = np.stack(
            [np.broadcast_to(np.asarray(e, dtype=complex), rho.shape) for e in entries[: 2 * size]]
        )
        right = rho.real > 0
        M = np.where(right[None], full[size:], full[:size])  # (rows, N, cols)
        M = np.moveaxis(M, 0, 1)  # (N, rows, cols)
        if not np.all(np.isfinite(M)):
            raise UnresolvedError("boundary-condition entries overflow")
        M = M / np.max(np.abs(M), axis=2, keepdims=True)
        M = M / np.linalg.norm(M, axis=1, keepdims=True)
        if not np.all(np.isfinite(M)):
            raise UnresolvedError("a boundary-condition row or column vanishes")
        is_neg = (s.imag == 0) & (s.real < 0)
        det = np.linalg.det(M) / (1j ** np.sum(is_neg, axis=-1))
        phase = np.where(is_neg, np.sqrt(np.where(is_neg, -s.real, 0.0)) * args[0] / np.pi, 0.0)
    return det.real, phase


def phase_count(omega: float, args: tuple[float, ...], problem: Problem = PAPER) -> int:
    """Return the number of integers passed by the ``k_j l / pi`` up to ``omega`` (zeros of the sines)."""
    _, phase = _scan_values(np.array([float(omega)]), args, problem)
    return int(np.sum(np.floor(phase[0])))


def scan_grid(
    omega_max: float, args: tuple[float, ...], problem: Problem = PAPER
) -> tuple[np.ndarray, np.ndarray]:
    """Return a grid on ``(0, omega_max]`` with phase steps below :data:`MAX_PHASE_STEP`.

    Returns
    -------
    omega, det : ndarray
        The grid and the normalised determinant on it.
    """
    n = 64
    omega = omega_max * (np.arange(1, n + 1) / n) ** 2  # uniform in sqrt(omega)
    for _ in range(40):
        det, phase = _scan_values(omega, args, problem)
        step = np.max(np.abs(np.diff(phase, axis=0)), axis=1)
        bad = np.nonzero(step > MAX_PHASE_STEP)[0]
        if bad.size == 0:
            return omega, det
        if omega.size + bad.size > MAX_SCAN_POINTS:
            break
        omega = np.sort(np.concatenate([omega, 0.5 * (omega[bad] + omega[bad + 1])]))
    raise UnresolvedError(f"the scan grid up to {omega_max:.6g} rad/s does not converge")


def candidate_brackets(
    omega: np.ndarray, det: np.ndarray, args: tuple[float, ...], problem: Problem = PAPER
) -> list[tuple[float, float]]:
    """Return the intervals with a sign change of the determinant.

    They include those found by subdividing the neighbourhood of each interior local minimum
    of ``log |det|`` without a sign change.
    """
    brackets = []
    sign = np.sign(det)
    for k in np.nonzero(sign[:-1] * sign[1:] < 0)[0]:
        brackets.append((float(omega[k]), float(omega[k + 1])))
    logd = np.log(np.abs(det) + np.finfo(float).tiny)
    for i in range(1, len(omega) - 1):
        if (
            logd[i] < logd[i - 1]
            and logd[i] < logd[i + 1]
            and sign[i - 1] == sign[i] == sign[i + 1]
        ):
            brackets += _subdivide(
                float(omega[i - 1]), float(omega[i + 1]), args, depth=3, problem=problem
            )
    return sorted(set(brackets))


def _subdivide(
    a: float, b: float, args: tuple[float, ...], depth: int, problem: Problem = PAPER
) -> list[tuple[float, float]]:
    w = np.linspace(a, b, 33)
    d, _ = _scan_values(w, args, problem)
    sign = np.sign(d)
    found = [(float(w[i]), float(w[i + 1])) for i in np.nonzero(sign[:-1] * sign[1:] < 0)[0]]
    if found or depth == 0:
        return found
    j = int(np.argmin(np.abs(d[1:-1]))) + 1
    return _subdivide(float(w[j - 1]), float(w[j + 1]), args, depth - 1, problem)


# ------------------------------------------------------------------ roots


@dataclass(frozen=True)
class DeterminantRoot:
    """A certified root of the normalised determinant (before the mode acceptance test).

    Attributes
    ----------
    omega : mpmath.mpf
        The root (rad/s) at the working precision.
    digits : int
        Significant digits it is certified to (sign change across ``omega (1 -+ 10^-digits)``).
    """

    omega: Any
    digits: int


def _refine_double(
    bracket: tuple[float, float], args: tuple[float, ...], problem: Problem = PAPER
) -> float:
    """Illinois (modified regula falsi) on the double-precision determinant, ~1e-15 relative."""
    f = lambda w: float(_scan_values(np.array([w]), args, problem)[0][0])  # noqa: E731
    x0, x1 = bracket
    f0, f1 = f(x0), f(x1)
    for _ in range(100):
        lo, hi = min(x0, x1), max(x0, x1)
        x2 = x1 - f1 * (x1 - x0) / (f1 - f0)
        if not lo < x2 < hi:
            x2 = 0.5 * (x0 + x1)
        f2 = f(x2)
        if f2 == 0.0 or hi - lo <= 4e-16 * hi:
            return x2
        if f2 * f1 < 0:
            x0, f0 = x1, f1
        else:
            f0 *= 0.5  # Illinois: the retained end's value is halved
        x1, f1 = x2, f2
    return x1


def illinois(f: Callable[[Any], Any], a: Any, fa: Any, b: Any, fb: Any, tol: Any) -> Any:
    """Run the Illinois iteration on ``[a, b]`` with ``f(a) f(b) < 0`` (mpmath).

    Regula falsi with the retained end's value halved, until the bracket is narrower than
    ``tol``.
    """
    for _ in range(200):
        c = b - fb * (b - a) / (fb - fa)
        if not min(a, b) < c < max(a, b):
            c = (a + b) / 2
        fc = f(c)
        if fc == 0:
            return c
        if fc * fb < 0:
            a, fa = b, fb
        else:
            fa /= 2
        b, fb = c, fc
        if abs(b - a) <= tol:
            return b
    return b


def refine(
    bracket: tuple[float, float],
    args: tuple[float, ...],
    B: Sequence[Any],
    digits: int,
    problem: Problem = PAPER,
) -> DeterminantRoot:
    """Refine a sign-change bracket and certify the root to ``digits`` significant digits.

    Illinois in double precision, then Illinois in mpmath (:func:`illinois`, superlinear:
    three or four steps from 11 to the working precision's digits) on
    ``omega0 (1 -+ 1e-11)`` if the sign changes there, else on the whole bracket, to a
    bracket of ``omega 10^-(digits + GUARD_DIGITS / 2)``; certified when
    :func:`normalised_determinant` changes sign across ``omega (1 -+ 10^-(digits + 1))``.
    """
    f = lambda w: normalised_determinant(w, B, problem)  # noqa: E731
    w0 = mpmath.mpf(_refine_double(bracket, args, problem))
    a, b = w0 * (1 - mpmath.mpf("1e-11")), w0 * (1 + mpmath.mpf("1e-11"))
    fa, fb = (f(a), f(b)) if bracket[0] <= a and b <= bracket[1] else (1, 1)
    if fa * fb > 0:
        a, b = mpmath.mpf(bracket[0]), mpmath.mpf(bracket[1])
        fa, fb = f(a), f(b)
    tol = w0 * mpmath.mpf(10) ** (-(digits + GUARD_DIGITS // 2))
    root = illinois(f, a, fa, b, fb, tol)
    delta = abs(root) * mpmath.mpf(10) ** (-(digits + 1))
    if not (min(a, b) <= root <= max(a, b)) or f(root - delta) * f(root + delta) > 0:
        raise RuntimeError(f"determinant root near {mpmath.nstr(root, 15)} rad/s not certified")
    return DeterminantRoot(omega=root, digits=digits)


def find_roots(
    beam: Beam, count: int, digits: int = DEFAULT_DIGITS, model: ModelTerms | None = None
) -> list[Any]:
    """Return the ``count`` lowest accepted coupled frequencies from the determinant.

    Returns the accepted modes (:class:`ftvib.free.determinant.modes.DeterminantMode`), lowest first,
    computed at ``digits + GUARD_DIGITS`` decimal digits.  A degenerate section (``zM``,
    ``CM`` or ``Jd`` zero) is solved by its reduced problems
    (:mod:`ftvib.free.determinant.problems`), each scanned and checked for completeness on
    its own, and their roots merged; for ``zM = 0`` the lateral and torsional ones.  With
    the optional terms of ``model`` in force, the model's problem
    (:func:`ftvib.free.determinant.problems.model_problem`), its kernels fed the beam and the
    terms' data.
    """
    check_int(digits, "digits", 1, MAX_DIGITS)
    check_int(count, "count", 1, MAX_COUNT)
    args = beam_args(beam)
    groups, _ = natural_groups(args)
    if not bool(in_envelope(groups, np.array(1.0))):
        raise UnresolvedError(
            f"a dimensionless group of the beam (G/E, J/l^4, CM/l^6, zM/l, ThetaM/(m l^2)) "
            f"is outside [{ENVELOPE_LOW:g}, {ENVELOPE_HIGH:g}]"
        )
    modes: list[Any] = []
    problems = problems_for(beam, model)
    if model is not None and model.names:
        packed = model_modes.model_args(beam, model)
        return _find_roots(problems[0], beam, packed, count, digits, model)
    for problem in problems:
        modes += _find_roots(problem, beam, args, count, digits)
    if len(modes) > count:
        modes.sort(key=lambda mode: mode.omega)
    return modes[:count]


def _find_roots(
    problem: Problem,
    beam: Beam,
    args: tuple[float, ...],
    count: int,
    digits: int,
    model: ModelTerms | None = None,
) -> list[Any]:
    """Return the ``count`` lowest accepted roots of one problem (:func:`find_roots`).

    ``args`` is the packed tuple the problem's kernels take (with ``model``: the beam and
    the terms' data).
    """
    omega_max = 1.0
    # The scan's top: the first power of two where the sine factors have passed count + 1
    # zeros (going down first if 1 rad/s is already far above them).
    while omega_max > 1e-300 and phase_count(omega_max / 2.0, args, problem) >= count + 1:
        omega_max /= 2.0
    while phase_count(omega_max, args, problem) < count + 1:
        omega_max *= 2.0
        if not np.isfinite(omega_max):
            raise UnresolvedError("no characteristic root oscillates below 1e308 rad/s")
    s = np.abs(_s_roots_np(np.array([omega_max]), args, problem)[0])
    if not s.min() * MAX_ROOT_RATIO >= s.max():
        raise UnresolvedError(
            f"the roots s of Eq. (11) span {s.max() / s.min():.1e}, more than the "
            f"{MAX_ROOT_RATIO:.0e} a double-precision eigenvalue solver can separate"
        )
    with mpmath.workdps(digits + GUARD_DIGITS):
        B = mp_beam(beam) if model is None else model_modes.mp_model_args(beam, model)
        for _ in range(MAX_DOUBLINGS + 1):
            grid, det = scan_grid(omega_max, args, problem)
            modes: list[Any] = []
            for bracket in candidate_brackets(grid, det, args, problem):
                try:
                    root = refine(bracket, args, B, digits, problem)
                except RuntimeError:
                    continue  # no certified root in it; completeness is checked below
                mode = null_mode(root.omega, B, problem=problem)
                if accept(mode):
                    modes.append(mode)
                if len(modes) == count:
                    # Completeness: one root per sign-change bracket, so exactly ``count``
                    # zeros of the sine factors lie below the end of this bracket.
                    expected = phase_count(bracket[1], args, problem)
                    if expected != count:
                        raise UnresolvedError(
                            f"the scan up to {bracket[1]:.6g} rad/s accepted {count} "
                            f"roots, the characteristic roots say {expected}"
                        )
                    return modes
            omega_max *= 2.0
    raise UnresolvedError(f"fewer than {count} certified roots below {omega_max / 2:.6g} rad/s")
