r"""The frequency determinant of a supported beam from its span transfer matrices, in Arb.

Over span ``i`` of length ``L_i`` the state ``y`` of a block (:data:`~ftvib.free.supports.member.BLOCKS`)
obeys ``y(L_i) = T_i c_i`` with ``T_i = exp(A(omega) L_i)`` and ``c_i`` the state at the span's
left end (:mod:`ftvib.free.supports.member`, from Eqs. 5a-c).  With the end displacements
``D y`` and their conjugate forces ``F y`` (the boundary terms of the energy), the ``n`` spans
are at rest in a free vibration exactly when the ``n N`` unknowns ``c_i`` (``N`` states a
block) satisfy

* at each end, for each end displacement ``d`` of the block: ``D_d y = 0`` where the support
  fixes ``d`` (:data:`ftvib.model.supports.FIXED`), else its natural condition ``F_d y = 0``;
* at each intermediate support (a fork: :data:`~ftvib.model.supports.FIXED` ``["fork"]``),
  between ``y_L = T_i c_i`` and ``y_R = c_{i+1}``: ``D_d y_L = D_d y_R = 0`` for the fixed
  displacements (their reactions are free), ``D_d y_L = D_d y_R`` and ``F_d y_L = F_d y_R``
  for the others (continuous slopes and warping, moments and bimoment in equilibrium).

These are ``n N`` homogeneous equations ``M(omega) c = 0``; the natural frequencies are the
zeros of ``Delta(omega) = det M(omega)``, an entire real function of ``omega`` (``T_i`` is
entire in ``omega``; there are no poles, unlike the dynamic stiffness; the transfer-matrix
form is Pilkey, *Analysis and design of elastic beams*, 2002, Ch. 4).  For a self-adjoint
problem a simple frequency is a simple zero of the characteristic determinant (Naimark,
*Linear differential operators*, 1967, Ch. II), so ``Delta`` changes sign there; the
certificate below does not rest on it: a sign change proves a zero of odd order, i.e. a
frequency, and without one the caller falls back.

Everything is evaluated in ball arithmetic (Arb, Johansson, *IEEE Trans. Comput.* 66 (2017)
1281-1292, through python-flint): ``exp`` of the 4 x 4 or 8 x 8 state matrix (``arb_mat.exp``,
scaling and squaring of a Taylor series with a rigorous remainder) and the determinant
return intervals that contain the exact values for the given input numbers, so the sign of
``Delta`` is known for certain whenever its ball excludes zero; else the precision is doubled.

:func:`certified_root` finds the root in a bracket ``(lo, hi]`` that the Wittrick-Williams
count (:mod:`ftvib.free.supports.count`) certifies to hold exactly one simple frequency: the
Illinois method (regula falsi with the retained end halved; superlinear) on certain signs,
keeping a bracket ``[a, b]`` with ``Delta(a) Delta(b) < 0``, until both ends round to the
same ``digits`` significant digits.  The root lies in ``[a, b]`` (one sign change, one
root in the count's bracket), so every printed digit is true.
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction
from typing import Any

import mpmath
from flint import arb, arb_mat, ctx, fmpq

from ftvib.free.frequencies import GUARD_DIGITS, format_digits
from ftvib.free.supports.member import BLOCK_DOFS, member_model
from ftvib.model.supports import FIXED, Supports

#: Decimal digits of working precision beyond ``digits + GUARD_DIGITS`` at the start (the
#: transfer matrices grow like ``exp(r L)`` with the real roots ``r`` of Eq. 11; Arb's
#: radii show the loss, and the precision is doubled when a sign is not certain).
EXTRA_DIGITS = 20

#: Doublings of the precision before a sign is given up as undecidable.
MAX_DOUBLINGS = 4

#: Most Illinois steps of one root.
MAX_STEPS = 400


class UncertifiedRootError(ArithmeticError):
    """The determinant's signs do not bracket one root (the caller falls back)."""


def _ball(value: Fraction | float | int) -> arb:
    """Return an Arb ball holding ``value`` (a double exactly; a fraction to the working precision)."""
    if isinstance(value, Fraction):
        return arb(fmpq(value.numerator, value.denominator))
    return arb(value)


def determinant(
    beam: tuple[Fraction | float, ...], supports: Supports, block: str
) -> Callable[[arb], arb]:
    """Return ``Delta``: ``omega`` (an Arb ball) to ``det M(omega)`` (module docstring).

    ``beam`` is the packed beam tuple of exact fractions or doubles
    (:func:`ftvib.free.sine_modes.exact_beam`); the beam's spans are ``supports.spans``
    except for one span, which is ``beam[0]`` (its exact input length).  Each call works at
    python-flint's current precision (``ctx.prec``).
    """
    names = BLOCK_DOFS[block]
    per = 2 * len(names)
    spans: tuple[Fraction | float, ...] = (
        (beam[0],) if len(supports.spans) == 1 else tuple(supports.spans)
    )
    n = len(spans) * per
    models: dict[int, Any] = {}

    def delta(omega: arb) -> arb:
        prec = ctx.prec
        if prec not in models:
            models[prec] = member_model(block, tuple(_ball(v) for v in beam), "arb")
        model = models[prec]
        A = model.state_matrix(omega)
        D, F = model.D, model.F
        T = {h: (A * _ball(h)).exp() for h in set(spans)}
        M = arb_mat(n, n)
        row = 0

        def end(span: int, kind: str, Y: Any) -> None:
            nonlocal row
            DY, FY = D * Y, F * Y
            for d, name in enumerate(names):
                rows = DY if name in FIXED[kind] else FY
                for j in range(per):
                    M[row, per * span + j] = rows[d, j]
                row += 1

        identity = arb_mat(per, per, [int(i == j) for i in range(per) for j in range(per)])
        end(0, supports.left, identity)
        for i in range(len(spans) - 1):
            DT, FT = D * T[spans[i]], F * T[spans[i]]
            for d, name in enumerate(names):
                left_rows = [DT, FT] if name not in FIXED["fork"] else [DT, None]
                right_rows = [D, F] if name not in FIXED["fork"] else [None, D]
                for L, R in zip(left_rows, right_rows, strict=True):
                    for j in range(per):
                        if L is not None:
                            M[row, per * i + j] = L[d, j]
                        if R is not None:
                            M[row, per * (i + 1) + j] = -R[d, j]
                    row += 1
        end(len(spans) - 1, supports.right, T[spans[-1]])
        return M.det()

    return delta


def _bits(digits: int) -> int:
    return int(3.33 * (digits + GUARD_DIGITS + EXTRA_DIGITS)) + 16


def _signed(delta: Callable[[arb], arb], x: arb, bits: int) -> tuple[int, arb]:
    """``(sign, value)`` of ``delta(x)``, the precision doubled until the sign is certain.

    The sign is 0 if it is not certain after :data:`MAX_DOUBLINGS` doublings.
    """
    for k in range(MAX_DOUBLINGS + 1):
        with ctx.workprec(bits << k):
            value = delta(x)
        if value > 0:
            return 1, value
        if value < 0:
            return -1, value
    return 0, value


def _mp(x: arb) -> Any:
    """Return the exact binary midpoint of ``x`` as an mpmath number (at any precision)."""
    man, exp = x.mid().man_exp()
    with mpmath.workprec(max(64, int(man).bit_length() + 8)):
        return mpmath.ldexp(mpmath.mpf(int(man)), int(exp))


def certified_root(
    delta: Callable[[arb], arb], lo: float, hi: float, digits: int
) -> tuple[Any, str]:
    """Return ``(omega, text)``: the one root of ``delta`` in ``(lo, hi]`` to ``digits`` digits.

    ``omega`` is an mpmath number at ``digits + GUARD_DIGITS`` digits (the midpoint of the
    final bracket), ``text`` its correctly rounded ``digits`` significant digits, the same
    for both ends of the bracket (module docstring).

    Raises
    ------
    UncertifiedRootError
        If the signs at ``lo`` and ``hi`` are not certain and opposite, or a sign in the
        iteration stays uncertain.
    """
    bits = _bits(digits)
    with ctx.workprec(bits):
        a, b = arb(lo), arb(hi)
    sa, fa = _signed(delta, a, bits)
    sb, fb = _signed(delta, b, bits)
    if sa * sb != -1:
        raise UncertifiedRootError(f"no certain sign change of the determinant in ({lo}, {hi}]")
    with mpmath.workdps(digits + GUARD_DIGITS):
        for _ in range(MAX_STEPS):
            ta, tb = format_digits(_mp(a), digits), format_digits(_mp(b), digits)
            if ta == tb:
                return (_mp(a) + _mp(b)) / 2, ta
            with ctx.workprec(bits):
                fa_mid, fb_mid = fa.mid(), fb.mid()
                x = ((a * fb_mid - b * fa_mid) / (fb_mid - fa_mid)).mid()
                if not (min(a, b) < x < max(a, b)):
                    x = ((a + b) / 2).mid()
            sx, fx = _signed(delta, x, bits)
            if sx == 0:
                raise UncertifiedRootError(f"the determinant's sign at {_mp(x)} is not certain")
            if sx == sb:
                fa = fa / 2  # Illinois: the retained end's value is halved
            else:
                a, fa, sa = b, fb, sb
            b, fb, sb = x, fx, sx
    raise UncertifiedRootError(f"no convergence in ({lo}, {hi}] after {MAX_STEPS} steps")
