r"""Modal damping in the closed-form Duhamel solutions of Eqs. (18)-(19) (beyond the paper).

With a viscous modal damping ratio ``zeta`` (``0 < zeta < 1``) each modal equation (18)
becomes, in the normalisation of Eq. (19) (``I`` is ``omega`` times the response to a unit
``sin Omega t``, so that the amplitudes ``amp_vertical``/``amp_coupled`` are unchanged),

.. math::

    \ddot I + 2\zeta\omega\dot I + \omega^2 I = \omega\sin\Omega t,\qquad
    I(0) = \dot I(0) = 0,

whose solution is Duhamel's integral with the damped impulse response (Chopra, *Dynamics of
Structures*, 4th ed., 2012, Ch. 4 (Duhamel's integral) and Ch. 3 (harmonic excitation);
Clough & Penzien, *Dynamics of Structures*, 2nd ed., 1993, Sec. 3-2 and the Duhamel
integral; chapter-level citations, equation numbers not checked against the books),

.. math::

    I_\zeta(\Omega,\omega,t) = \frac{\omega}{\omega_D}\int_0^t \sin\Omega\tau\,
        e^{-\zeta\omega(t-\tau)}\sin\omega_D(t-\tau)\,d\tau,\qquad
    \omega_D = \omega\sqrt{1-\zeta^2}.

:func:`damped_exact` is its closed form (steady state plus transient, by undetermined
coefficients; Chopra Ch. 3), with ``D = (omega^2 - Omega^2)^2 + (2 zeta omega Omega)^2``.
That form loses all its digits for small ``zeta`` near resonance (a steady state of size
``1/zeta`` cancels a transient of the same size) and overflows nowhere but cancels
everywhere for ``zeta omega t << 1``.  :func:`damped_stable` is the same function written
without cancellation or overflow: with ``a = zeta omega``, ``b = omega_D`` and ``lambda =
-a + i b``, ``I_zeta = -(omega / 2 b) Re[F(Omega) - F(-Omega)]`` where

.. math::

    F(\nu) = \int_0^t e^{i\nu\tau}e^{\lambda(t-\tau)}d\tau
      = \frac{2\,C\,e^{i\varphi}\,(\tanh p\cos q + i\sin q)}{a + i\delta},\quad
    \delta = \nu - b,\ p = \frac{a t}{2},\ q = \frac{\delta t}{2},\
    \varphi = \frac{(\nu + b)t}{2},\ C = \frac{1 + e^{-a t}}{2},

(the divided difference of ``exp`` between ``-a t`` and ``i delta t``, with ``1 - e^{-at} =
(1 + e^{-at}) tanh(at/2)``): every factor is bounded (``1/2 <= C <= 1``, ``tanh`` saturates),
and near ``a = delta = 0`` the numerator is ``O(t |a + i delta|)`` with relative accuracy, so
nothing cancels.  The rate is ``dI/dt = -(omega / 2 b) Re[lambda (F(Omega) - F(-Omega))]``
(from ``dF/dt = e^{i nu t} + lambda F``).  After the load leaves at ``t_e`` each mode
vibrates freely, damped, from its state at ``t_e`` (Chopra Ch. 2, damped free vibration;
Clough & Penzien Sec. 2-6):

.. math::

    I = e^{-a s}\Big[I_e\cos bs + \frac{\dot I_e + a I_e}{b}\sin bs\Big],\quad s = t - t_e.

At ``zeta = 0`` every expression reduces to the undamped one of :mod:`forced`.  These forms
divide by ``omega_D`` and so lose digits as ``zeta -> 1``; ftvib uses them for ``0 < zeta <
1/2`` and the steady-state-plus-free-response forms of :mod:`overdamped` (valid for every
``zeta > 0``, including critical and overdamped modes) above.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ftvib.derivation.forced import t_e
from ftvib.derivation.symbols import Omega, omega, t, tau

#: The modal damping ratio (fraction of critical damping), zeta > 0 (the forms of this module
#: need zeta < 1; :mod:`ftvib.derivation.overdamped` covers zeta >= 1).
zeta = sp.Symbol("zeta", positive=True)


def damped_frequency() -> sp.Expr:
    """``omega_D = omega sqrt(1 - zeta^2)``, the damped natural frequency."""
    return omega * sp.sqrt(1 - zeta**2)


def damped_integrand() -> sp.Expr:
    """Return the integrand of ``I_zeta`` (load at ``tau`` times the damped impulse response)."""
    wd = damped_frequency()
    return (
        omega
        / wd
        * sp.sin(Omega * tau)
        * sp.exp(-zeta * omega * (t - tau))
        * sp.sin(wd * (t - tau))
    )


def modal_operator(expr: sp.Expr) -> sp.Expr:
    """``I'' + 2 zeta omega I' + omega^2 I`` of ``expr(t)`` (left side of the damped Eq. 18)."""
    return sp.diff(expr, t, 2) + 2 * zeta * omega * sp.diff(expr, t) + omega**2 * expr


@cache
def damped_exact() -> sp.Expr:
    """Return the closed form of ``I_zeta`` by undetermined coefficients (steady state + transient).

    The ansatz ``A sin Omega t + B cos Omega t + e^{-zeta omega t}(C1 cos omega_D t + C2 sin
    omega_D t)`` is put into the damped modal equation and the initial conditions; the four
    linear equations fix ``A, B, C1, C2``.
    """
    A, B, C1, C2 = sp.symbols("A B C1 C2")
    wd = damped_frequency()
    steady = A * sp.sin(Omega * t) + B * sp.cos(Omega * t)
    # Particular part: match sin and cos of the forcing omega sin(Omega t).
    res = sp.expand(modal_operator(steady) - omega * sp.sin(Omega * t))
    eqs = [res.coeff(sp.sin(Omega * t)), res.coeff(sp.cos(Omega * t))]
    ab = sp.solve(eqs, [A, B], dict=True)[0]
    steady = steady.subs(ab)
    transient = sp.exp(-zeta * omega * t) * (C1 * sp.cos(wd * t) + C2 * sp.sin(wd * t))
    full = steady + transient
    ic = [full.subs(t, 0), sp.diff(full, t).subs(t, 0)]
    cc = sp.solve(ic, [C1, C2], dict=True)[0]
    return full.subs(cc)


def _F(nu: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """Real and imaginary parts of ``F(nu)`` in the stable form (module docstring)."""
    a = zeta * omega
    b = damped_frequency()
    delta = nu - b
    p, q, phi = a * t / 2, delta * t / 2, (nu + b) * t / 2
    C = (1 + sp.exp(-a * t)) / 2
    U, V = sp.tanh(p) * sp.cos(q), sp.sin(q)
    X = U * sp.cos(phi) - V * sp.sin(phi)
    Y = U * sp.sin(phi) + V * sp.cos(phi)
    den = a**2 + delta**2
    return 2 * C * (a * X + delta * Y) / den, 2 * C * (a * Y - delta * X) / den


def damped_stable() -> sp.Expr:
    """``I_zeta`` without cancellation or overflow (module docstring)."""
    b = damped_frequency()
    re_p, _ = _F(Omega)
    re_m, _ = _F(-Omega)
    return -omega / (2 * b) * (re_p - re_m)


def damped_rate_stable() -> sp.Expr:
    """``dI_zeta/dt = -(omega / 2 b) Re[lambda (F(Omega) - F(-Omega))]``, stable form."""
    a = zeta * omega
    b = damped_frequency()
    re_p, im_p = _F(Omega)
    re_m, im_m = _F(-Omega)
    re_lf = -a * (re_p - re_m) - b * (im_p - im_m)  # Re[(-a + i b)(F+ - F-)]
    return -omega / (2 * b) * re_lf


def _exit_state() -> tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr, sp.Expr]:
    """Return the exit state ``(a, b, s, I_e, Idot_e)`` of the damped passage.

    ``a, b``: decay rate and damped frequency; ``s``: time since the exit; ``I_e, Idot_e``:
    the state ``I_zeta, dI_zeta/dt`` at ``t_e``, from which the free vibration starts.
    """
    a = zeta * omega
    b = damped_frequency()
    s = t - t_e
    return a, b, s, damped_stable().subs(t, t_e), damped_rate_stable().subs(t, t_e)


def damped_free() -> sp.Expr:
    """``I_zeta`` after the load left at ``t_e``: damped free vibration from the state at ``t_e``."""
    a, b, s, I_e, Idot_e = _exit_state()
    return sp.exp(-a * s) * (I_e * sp.cos(b * s) + (Idot_e + a * I_e) / b * sp.sin(b * s))


def damped_free_rate() -> sp.Expr:
    """``dI_zeta/dt`` after ``t_e`` (closed form of the derivative of :func:`damped_free`)."""
    a, b, s, I_e, Idot_e = _exit_state()
    return sp.exp(-a * s) * (
        Idot_e * sp.cos(b * s) - (omega**2 * I_e + a * Idot_e) / b * sp.sin(b * s)
    )
