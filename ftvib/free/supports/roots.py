r"""The k-th natural frequency of a supported beam, certified by the Wittrick-Williams count.

With ``J(omega)`` of :mod:`ftvib.free.supports.count` (exact: no root is missed or counted
twice), the roots are found in three steps:

1. a trial frequency ``omega_max`` with ``J(omega_max) >= count``, by doubling (the pieces of the
   mesh are cut for it, so ``J_0 = 0`` below it);
2. bisection on ``J`` until each interval ``(lo, hi]`` holds one root (``J(hi) - J(lo) = 1``):
   the k-th root lies in the interval where ``J`` steps from ``k - 1`` to ``k``, however close
   its neighbours are;
3. refinement inside that interval: in double precision by Brent's method
   (``scipy.optimize.brentq``) on the ``k``-th smallest eigenvalue of the dynamic stiffness,
   which is positive at ``lo`` and negative at ``hi`` and has no pole between; with
   ``digits``, by the Illinois method on the sign of the frequency determinant of the span
   transfer matrices in ball arithmetic (:func:`ftvib.free.supports.transfer.certified_root`:
   every printed digit certified), started from the count's interval itself.  Should its
   signs not be certain (a root on the interval's end), the root is refined by the Illinois
   method (:func:`ftvib.free.determinant.roots.illinois`) on the determinant of the
   assembled dynamic stiffness in mpmath (:func:`refine_stiffness_mp`), which changes sign
   once in the interval, from the double-precision root.

Two roots that bisection cannot part in double precision (closer than about ``1e-15``
relative) are reported as a double root, both with the same value.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import mpmath
import numpy as np
import scipy.optimize
from threadpoolctl import threadpool_limits

from ftvib.free.determinant.roots import illinois
from ftvib.free.frequencies import GUARD_DIGITS, format_digits
from ftvib.free.sine_modes import beam_args, exact_beam, mp_beam
from ftvib.free.supports.count import Mesh, assembled, clamped_lower_bound, count_below, make_mesh
from ftvib.free.supports.member import member_model
from ftvib.free.supports.transfer import UncertifiedRootError, certified_root, determinant
from ftvib.model.beam import Beam
from ftvib.model.supports import Supports

#: Most frequencies of one block, and most significant digits, of one call.
MAX_COUNT = 60
MAX_DIGITS = 60

#: Relative width below which bisection stops parting two roots.
MIN_WIDTH = 4e-15


@dataclass(frozen=True)
class SupportedFrequency:
    """One natural frequency of a block on given supports, with its certificate.

    Attributes
    ----------
    rank : int
        Its rank ``k`` among the block's frequencies (1 = lowest).
    omega : float
        Circular frequency in rad/s.
    omega_digits : str or None
        ``omega`` to the requested significant digits (mpmath), or None.
    bracket : tuple of float
        ``(lo, hi)`` with ``J(lo) = k - 1`` and ``J(hi) >= k``: the interval the count
        certifies to hold the k-th root.
    """

    rank: int
    omega: float
    omega_digits: str | None
    bracket: tuple[float, float]


def _first_scale(beam: Beam, supports: Supports, block: str) -> float:
    """Return a frequency below the first root: the clamped bound of the whole beam over 10."""
    return clamped_lower_bound(beam, block, supports.length) / 10.0


def _isolate(
    J: Any, lo: float, jlo: int, hi: float, jhi: int, count: int
) -> list[tuple[int, float, float, int]]:
    """Intervals ``(k, lo, hi, multiplicity)`` holding the roots of rank ``jlo + 1 .. min(jhi, count)``."""
    out: list[tuple[int, float, float, int]] = []
    stack = [(lo, jlo, hi, jhi)]
    while stack:
        a, ja, b, jb = stack.pop()
        if jb == ja or ja >= count:
            continue
        if jb - ja == 1 or b - a <= MIN_WIDTH * b:
            out.append((ja + 1, a, b, jb - ja))
            continue
        mid = 0.5 * (a + b)
        jm = J(mid)
        stack += [(mid, jm, b, jb), (a, ja, mid, jm)]
    return sorted(out)


def certified_frequencies(
    beam: Beam, supports: Supports, block: str, count: int, digits: int | None = None
) -> list[SupportedFrequency]:
    """Return the ``count`` lowest natural frequencies of ``block`` on ``supports``, certified.

    Parameters
    ----------
    beam : Beam
        The beam; its span is the total length of ``supports``.
    supports : Supports
        End supports and spans.
    block : str
        ``"vertical"`` (``w``) or ``"coupled"`` (``v, theta``).
    count : int
        How many frequencies.
    digits : int, optional
        Significant digits of ``omega_digits`` (mpmath); None for double precision only.

    Notes
    -----
    The double-precision matrices are small (``expm`` of 4 x 4 or 8 x 8, a dynamic stiffness
    of a few hundred dofs at most), so BLAS runs on one thread here: more threads only add
    their start and idle spinning (measured by ``benchmarks/bench_supports_frequencies.py``).
    """
    with threadpool_limits(1, user_api="blas"):
        return _certified(beam, supports, block, count, digits)


def _certified(
    beam: Beam, supports: Supports, block: str, count: int, digits: int | None
) -> list[SupportedFrequency]:
    model = member_model(block, beam_args(beam))
    omega_max = _first_scale(beam, supports, block)
    while True:
        mesh = make_mesh(beam, supports, block, omega_max)
        j_max = count_below(model, mesh, omega_max)
        if j_max >= count:
            break
        omega_max *= 2.0

    def J(omega: float) -> int:
        return count_below(model, mesh, omega)

    delta = determinant(exact_beam(beam), supports, block)
    out = []
    for rank, lo, hi, multiplicity in _isolate(J, 0.0, 0, omega_max, j_max, count):
        text, value = None, None
        if digits is not None and multiplicity == 1:
            try:
                value, text = certified_root(delta, lo, hi, digits)
            except UncertifiedRootError:
                value = None
        if value is None:
            # the fewest pieces valid up to hi: short pieces scale K badly
            local = make_mesh(beam, supports, block, hi)
            omega = _refine(model, local, rank, lo, hi) if multiplicity == 1 else 0.5 * (lo + hi)
            if digits is not None:
                value = refine_stiffness_mp(beam, local, block, omega, lo, hi, digits, multiplicity)
                text = format_digits(value, digits)
        if value is not None and digits is not None:
            with mpmath.workdps(digits + GUARD_DIGITS):
                omega = float(value)
        for i in range(multiplicity):
            if rank + i <= count:
                out.append(SupportedFrequency(rank + i, omega, text, (lo, hi)))
    return out[:count]


def _refine(model: Any, mesh: Mesh, rank: int, lo: float, hi: float) -> float:
    """Brent's method on the ``rank``-th smallest eigenvalue of the scaled dynamic stiffness.

    The scaling ``S K S`` with ``S = diag(|K_ii(lo)|^-1/2)`` is a congruence: it keeps the
    inertia and the zero crossings, and it balances forces and moments.
    """
    diag = np.abs(np.diag(assembled(model, mesh, lo)))
    scale = 1.0 / np.sqrt(np.where(diag > 0, diag, 1.0))

    def f(omega: float) -> float:
        K = assembled(model, mesh, omega) * scale[:, None] * scale[None, :]
        return float(np.linalg.eigvalsh(K)[rank - 1])

    fa, fb = f(lo), f(hi)
    if fa == 0.0:
        return lo
    if fb == 0.0 or not fa > 0 > fb:
        return hi
    return float(scipy.optimize.brentq(f, lo, hi, xtol=1e-300, rtol=4 * np.finfo(float).eps))


def refine_stiffness_mp(
    beam: Beam,
    mesh: Mesh,
    block: str,
    omega: float,
    lo: float,
    hi: float,
    digits: int,
    multiplicity: int,
) -> Any:
    """Return the root to ``digits`` digits by the Illinois method on ``det K(omega)`` in mpmath."""
    with mpmath.workdps(digits + GUARD_DIGITS):
        model = member_model(block, mp_beam(beam), "mpmath")
        # one span: its exact input length; several: the doubles of the spans
        spans = (mp_beam(beam)[0],) if len(mesh.pieces) == 1 else None

        def det(w: Any) -> Any:
            return mpmath.det(assembled(model, mesh, w, spans))

        if multiplicity > 1:
            return mpmath.mpf(omega)
        # a bracket around the double root, inside the certified interval
        a = mpmath.mpf(max(lo, omega * (1 - 1e-12)))
        b = mpmath.mpf(min(hi, omega * (1 + 1e-12)))
        fa, fb = det(a), det(b)
        if fa * fb > 0:
            a, b = mpmath.mpf(lo if lo > 0 else omega / 2), mpmath.mpf(hi)
            fa, fb = det(a), det(b)
        return illinois(det, a, fa, b, fb, omega * mpmath.mpf(10) ** (-(digits + GUARD_DIGITS)))
