r"""Forced vibration under the eccentric moving load: Eqs. (17), (18a-b) and (19a-b).

Modal expansion (17) with ``X_n = Psi_n = sin(n pi x / l)`` and ``Z_n = r_n Psi_n``;
Galerkin projection of Eq. (16) on each mode (the Dirac load sifts to the load position
``x = c t``, valid while the load is on the span, ``0 <= t <= l / c``) gives the uncoupled
modal equations (18),

.. math::

    \ddot T_n + \omega_{kn}^2 T_n = \frac{2P}{m l}\sin\Omega_n t, \qquad
    \ddot\Phi_n + \omega_{\sigma n}^2 \Phi_n =
        \frac{e P}{m\int Z_n^2 + \Theta_M\int\Psi_n^2}\,\Psi_n(ct),

with ``Omega_n = n pi c / l``, and Duhamel's integral (19) of ``sin(Omega tau)`` against
``sin(omega (t - tau))`` in closed form,

.. math::

    I(\Omega,\omega,t) = \int_0^t \sin\Omega\tau\,\sin\omega(t-\tau)\,d\tau
      = \frac{\Omega\sin\omega t - \omega\sin\Omega t}{\Omega^2 - \omega^2}.

At resonance ``Omega = omega`` this has the finite limit
``(sin omega t - omega t cos omega t) / (2 omega)``.  The form used by the kernels,

.. math::

    I = \frac{\sin\omega t - \omega t\cos(\bar\sigma t)\,\mathrm{sinc}(d t / 2)}{\Omega + \omega},
    \quad d = \Omega - \omega,\ \bar\sigma = (\Omega + \omega)/2,

is the same function written without the removable singularity: it is exact for every
``Omega``, equal to the limit at resonance, and loses no digits near it.  After the load
has left the span (``t > t_e = l / c``) each mode vibrates freely from its state at
``t_e``.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ftvib.derivation.motion import equations_of_motion
from ftvib.derivation.span import integrate_terms
from ftvib.derivation.symbols import (
    Omega,
    P,
    Phi_n,
    T_n,
    ThetaM,
    c,
    e,
    k,
    l,
    m,
    omega,
    t,
    tau,
    theta,
    v,
    w,
    x,
)

r = sp.Symbol("r", real=True)  # Z_n / Psi_n of the mode (m/rad)
d = sp.Symbol("d", real=True)  # detuning Omega - omega
t_e = sp.Symbol("t_e", positive=True)  # the time the load leaves the span, l / c


def _sift(expr: sp.Expr, kl: dict[sp.Symbol, sp.Expr]) -> sp.Expr:
    """Integrate ``expr`` over ``0 < x < l``, sifting ``DiracDelta(x - c t)`` to ``x = c t``.

    The other terms are integrated with ``k = n pi / l`` (``kl``) by linearity and known
    antiderivatives (:func:`~ftvib.derivation.span.integrate_terms`), so that ``sin(n pi) = 0``
    and ``cos(n pi) = (-1)^n`` cancel as they appear.
    """
    sifted, rest = sp.Integer(0), sp.Integer(0)
    for term in sp.Add.make_args(sp.expand(expr)):
        if term.has(sp.DiracDelta):
            sifted += term.subs(sp.DiracDelta(x - c * t), 1).subs(x, c * t)
        else:
            rest += term
    return sifted.subs(kl) + integrate_terms(rest.subs(kl), x, 0, l)


@cache
def modal_equations() -> tuple[sp.Eq, sp.Eq]:
    """Eqs. (18a, b): the modal equations of one vertical and one coupled mode.

    Returns
    -------
    (Eq, Eq)
        ``Tddot + omega_kn^2 T = 2P/(m l) sin(k c t)`` and
        ``Phiddot + (K_n/M_n) Phi = e P sin(k c t) / M_n`` with ``M_n = m int Z^2 +
        ThetaM int Psi^2``; ``K_n / M_n`` is ``omega_sigma_n^2`` when ``r`` is the mode's
        ratio (the Rayleigh quotient of an eigenvector).
    """
    eq_a, eq_b, eq_c = equations_of_motion(loaded=True)
    X = sp.sin(k * x)
    # k = n pi / l makes the integrals over the span exact: sin(k l) = 0, cos(k l) = +-1.
    nn = sp.Symbol("n", positive=True, integer=True)
    kl = {k: nn * sp.pi / l}
    vert = _sift(((eq_a.lhs - eq_a.rhs).subs(w, X * T_n).doit()) * X, kl)
    mode = {v: r * X * Phi_n, theta: X * Phi_n}
    coupled = _sift(
        (eq_b.lhs - eq_b.rhs).subs(mode).doit() * r * X
        + (eq_c.lhs - eq_c.rhs).subs(mode).doit() * X,
        kl,
    )
    Mv = integrate_terms((m * X**2).subs(kl), x, 0, l)
    Mc = integrate_terms((m * (r * X) ** 2 + ThetaM * X**2).subs(kl), x, 0, l)
    back = {nn: k * l / sp.pi}
    vert = sp.expand(sp.cancel(vert / Mv)).subs(back)
    coupled = sp.expand(sp.cancel(coupled / Mc)).subs(back)
    split = []
    for expr, amp in ((vert, T_n), (coupled, Phi_n)):
        load = sum((a for a in sp.Add.make_args(expr) if not a.has(amp)), sp.Integer(0))
        split.append(sp.Eq(sp.simplify(expr - load), sp.simplify(-load)))
    return split[0], split[1]


@cache
def duhamel_integral() -> sp.Expr:
    """``I(Omega, omega, t)``: Duhamel's integral of Eq. (19) for ``Omega != omega``.

    By the product-to-sum identity and known antiderivatives, verified by differentiation
    (:func:`~ftvib.derivation.span.integrate_terms`).
    """
    expr = integrate_terms(sp.sin(Omega * tau) * sp.sin(omega * (t - tau)), tau, 0, t)
    return sp.simplify(expr)


@cache
def duhamel_resonant() -> sp.Expr:
    """Return the resonant limit ``Omega -> omega`` of :func:`duhamel_integral`."""
    return sp.simplify(sp.limit(duhamel_integral(), Omega, omega))


def duhamel_stable() -> sp.Expr:
    """``I`` without the removable singularity at ``Omega = omega`` (see module docstring)."""
    sig = (Omega + omega) / 2
    return (sp.sin(omega * t) - omega * t * sp.cos(sig * t) * sp.sinc((Omega - omega) * t / 2)) / (
        Omega + omega
    )


def duhamel_rate_stable() -> sp.Expr:
    """``dI/dt = omega Omega (cos omega t - cos Omega t)/(Omega^2 - omega^2)``, stable form."""
    sig = (Omega + omega) / 2
    return omega * Omega * t * sp.sin(sig * t) * sp.sinc((Omega - omega) * t / 2) / (Omega + omega)


def duhamel_free() -> sp.Expr:
    """``I`` after the load leaves at ``t_e``: free vibration from the state at ``t_e``."""
    I_e = duhamel_stable().subs(t, t_e)
    Idot_e = duhamel_rate_stable().subs(t, t_e)
    return I_e * sp.cos(omega * (t - t_e)) + Idot_e / omega * sp.sin(omega * (t - t_e))


def vertical_amplitude() -> sp.Expr:
    """Eq. (19a): ``T_n = (2 P / (m l omega_kn)) I(Omega_n, omega_kn, t)`` -- the factor."""
    return 2 * P / (m * l * omega)


def coupled_amplitude() -> sp.Expr:
    """Eq. (19b): the factor ``e P / (omega M_n)`` of ``I`` with ``M_n = (l/2)(m r^2 + ThetaM)``."""
    return e * P / (omega * (l / 2) * (m * r**2 + ThetaM))
