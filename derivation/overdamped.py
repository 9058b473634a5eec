r"""Heavy, critical and over-damping in the closed-form Duhamel solutions of Eqs. (18)-(19).

Beyond the paper: the damped modal equation of :mod:`ftvib.derivation.damped`,

.. math::

    \ddot I + 2\zeta\omega\dot I + \omega^2 I = \omega\sin\Omega t,\qquad
    I(0) = \dot I(0) = 0,

for any ratio ``zeta > 0``, including the critically damped (``zeta = 1``) and overdamped
(``zeta > 1``) modes that Rayleigh damping gives to the upper modes of a long series.  Its
solution is the steady state ``A sin Omega t + B cos Omega t`` (undetermined coefficients,
Chopra, *Dynamics of Structures*, 4th ed., 2012, Eq. 3.2.4) plus the free vibration that
cancels its initial state,

.. math::

    I = A\sin\Omega t + B\cos\Omega t - B\,E_p(t) - \Omega A\,E_s(t),

where ``E_p`` and ``E_s`` are the free responses to a unit initial displacement and a unit
initial velocity (Chopra Eqs. 2.2.4, 2.2.8 and 2.2.9; Clough & Penzien, *Dynamics of
Structures*, 2nd ed., 1993, Eqs. 2-46 and 2-53).  With ``a = zeta omega``:

* underdamped, ``b = omega sqrt((1 - zeta)(1 + zeta))``: ``E_s = e^{-at} sin(bt)/b``,
  ``E_p = e^{-at}(cos bt + a sin(bt)/b)``, ``dE_s/dt = E_p - 2 a E_s``;
* critical: ``E_s = t e^{-omega t}``, ``E_p = (1 + omega t) e^{-omega t}``,
  ``dE_s/dt = (1 - omega t) e^{-omega t}``;
* overdamped, ``s = sqrt((zeta - 1)(zeta + 1))``, the roots ``lambda_1 = -omega/(zeta + s)``
  (slow) and ``lambda_2 = -omega (zeta + s)`` (fast), ``e_i = exp(lambda_i t)`` and
  ``Delta = lambda_1 - lambda_2 = 2 omega s``: ``E_s = -e_1 expm1(-Delta t)/Delta`` (the
  divided difference ``(e_1 - e_2)/Delta``), ``E_p = e_1 - lambda_1 E_s``,
  ``dE_s/dt = e_2 + lambda_1 E_s``.

All three are the same entire function of ``b^2 = omega^2 (1 - zeta^2)`` (``sin(bt)/b``
continues to ``sinh``); the branches only choose a form free of cancellation and overflow:
every exponent is ``<= 0`` for ``t >= 0`` (the fast exponential underflows harmlessly), the
slow root is written without the difference ``zeta - s``, ``1 - zeta^2`` is factored so that
it keeps its relative accuracy at ``zeta = 1 +- 1e-12``, and ``expm1`` keeps ``E_s``
accurate when the two roots coalesce.  With ``zeta >= 1/2`` the steady state has no small
denominator (``D >= 3 omega^4 / 4``), which is where ftvib uses these forms; lighter modes use
the form of :mod:`ftvib.derivation.damped`, which is stable at resonance.

After the load left at ``t_e`` (``s = t - t_e``): ``I = I_e E_p(s) + I'_e E_s(s)`` and
``dI/dt = -omega^2 I_e E_s(s) + I'_e dE_s/ds(s)``.
"""

from __future__ import annotations

from functools import cache

import sympy as sp
from sympy.codegen.cfunctions import expm1

from ftvib.derivation.damped import modal_operator, zeta
from ftvib.derivation.forced import t_e
from ftvib.derivation.symbols import Omega, omega, t

#: The regimes of the free response, in the order of the kernels' branches.
REGIMES = ("under", "critical", "over")


def steady_coefficients() -> tuple[sp.Expr, sp.Expr]:
    """Return ``(A, B)`` of the steady state ``A sin Omega t + B cos Omega t``.

    By undetermined coefficients.
    """
    A, B = sp.symbols("A B")
    steady = A * sp.sin(Omega * t) + B * sp.cos(Omega * t)
    res = sp.expand(modal_operator(steady) - omega * sp.sin(Omega * t))
    eqs = [res.coeff(sp.sin(Omega * t)), res.coeff(sp.cos(Omega * t))]
    sol = sp.solve(eqs, [A, B], dict=True)[0]
    return sp.factor(sol[A]), sp.factor(sol[B])


def free_responses(
    regime: str, root: sp.Expr | None = None, x: sp.Expr = t
) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """``(E_p, E_s, dE_s/dt)`` of one regime at time ``x`` (module docstring).

    Parameters
    ----------
    regime : {"under", "critical", "over"}
    root : sympy expression, optional
        ``sqrt((1 - zeta)(1 + zeta))`` (under) or ``sqrt((zeta - 1)(zeta + 1))`` (over); the
        default is that square root.  The symbolic checks pass a parametrisation instead.
    x : sympy expression
        The time argument (``t`` or ``t - t_e``).
    """
    a = zeta * omega
    if regime == "under":
        r = sp.sqrt((1 - zeta) * (1 + zeta)) if root is None else root
        b = omega * r
        Es = sp.exp(-a * x) * sp.sin(b * x) / b
        Ep = sp.exp(-a * x) * (sp.cos(b * x) + a * sp.sin(b * x) / b)
        return Ep, Es, Ep - 2 * a * Es
    if regime == "critical":
        E = sp.exp(-omega * x)
        return (1 + omega * x) * E, x * E, (1 - omega * x) * E
    if regime == "over":
        s = sp.sqrt((zeta - 1) * (zeta + 1)) if root is None else root
        lam1, lam2 = -omega / (zeta + s), -omega * (zeta + s)
        e1, e2 = sp.exp(lam1 * x), sp.exp(lam2 * x)
        Delta = 2 * omega * s
        Es = -e1 * expm1(-Delta * x) / Delta
        return e1 - lam1 * Es, Es, e2 + lam1 * Es
    raise ValueError(f"unknown regime {regime!r}")


def _piecewise(x: sp.Expr) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """``(E_p, E_s, dE_s/dt)`` valid for every ``zeta > 0`` (a Piecewise in ``zeta``)."""
    under, crit, over = (free_responses(r, x=x) for r in REGIMES)
    return tuple(  # type: ignore[return-value]
        sp.Piecewise((u, zeta < 1), (o, zeta > 1), (c, True))
        for u, c, o in zip(under, crit, over, strict=True)
    )


def forced_from(free: tuple[sp.Expr, sp.Expr, sp.Expr], x: sp.Expr = t) -> tuple[sp.Expr, sp.Expr]:
    """``(I, dI/dt)`` during the passage from the free responses ``free`` at time ``x``."""
    A, B = steady_coefficients()
    Ep, Es, Esd = free
    sin, cos = sp.sin(Omega * x), sp.cos(Omega * x)
    I = A * sin + B * cos - B * Ep - Omega * A * Es
    dI = Omega * A * cos - Omega * B * sin + omega**2 * B * Es - Omega * A * Esd
    return I, dI


@cache
def heavy_forced() -> tuple[sp.Expr, sp.Expr]:
    """``(I_zeta, dI_zeta/dt)`` during the passage, every ``zeta > 0``."""
    return forced_from(_piecewise(t))


@cache
def heavy_free() -> tuple[sp.Expr, sp.Expr]:
    """``(I_zeta, dI_zeta/dt)`` after the load left at ``t_e``, every ``zeta > 0``."""
    I_e, dI_e = (e.subs(t, t_e) for e in heavy_forced())
    Ep, Es, Esd = _piecewise(t - t_e)
    return I_e * Ep + dI_e * Es, -(omega**2) * I_e * Es + dI_e * Esd
