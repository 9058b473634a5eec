"""The paper's printed equations, transcribed once as SymPy objects.

Each function returns the equation as printed in the paper (J. Sound Vib. 280 (2005)
479-494), in the paper's notation (``C_S`` where the paper writes it, ``Phi`` where the
paper writes an un-indexed ``Phi(t)``), so that :mod:`~ftvib.derivation.compare_printed` can compare it
with the derived one.  The speed ``v`` of the paper is ``c`` here (see
:mod:`~ftvib.derivation.symbols`).  Transcription choices are stated per equation.
"""

from __future__ import annotations

import sympy as sp

from ftvib.derivation.span import integrate_terms
from ftvib.derivation.symbols import (
    CM,
    CS,
    E,
    G,
    Jd,
    Jy,
    Jz,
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
    rho,
    t,
    tau,
    thb,
    theta,
    v,
    vb,
    w,
    x,
    zM,
)


def _d(f: sp.Expr, var: sp.Symbol, order: int) -> sp.Expr:
    return sp.Derivative(f, (var, order))


def eq5() -> list[sp.Eq]:
    """Eq. (5a-c), free vibration."""
    return [
        sp.Eq(E * Jy * _d(w, x, 4) + m * _d(w, t, 2), 0),
        sp.Eq(E * Jz * _d(v, x, 4) + E * Jz * zM * _d(theta, x, 4) + m * _d(v, t, 2), 0),
        sp.Eq(
            E * CS * _d(theta, x, 4)
            + E * Jz * zM * _d(v, x, 4)
            - G * Jd * _d(theta, x, 2)
            + ThetaM * _d(theta, t, 2),
            0,
        ),
    ]


def eq8() -> sp.Expr:
    """Eq. (8): ``vbar`` in terms of ``thetabar``."""
    return (
        -E * CS * _d(thb, x, 4)
        + E * Jz * zM**2 * _d(thb, x, 4)
        + G * Jd * _d(thb, x, 2)
        + ThetaM * omega**2 * thb
    ) / (m * zM * omega**2)


def eq10() -> dict[str, sp.Expr]:
    """Eq. (10): the coefficients of Eq. (9)."""
    return {
        "alpha": -(E**2) * Jz * CM,
        "beta": E * G * Jz * Jd,
        "gamma": E * Jz * ThetaM * omega**2 + E * CM * m * omega**2 + E * Jz * zM**2 * m * omega**2,
        "delta": -G * Jd * m * omega**2,
        "epsilon": -ThetaM * m * omega**4,
    }


def eq9() -> sp.Expr:
    """Eq. (9): left side of the eighth-order equation, with the coefficients (10)."""
    co = eq10()
    return (
        co["alpha"] * _d(thb, x, 8)
        + co["beta"] * _d(thb, x, 6)
        + co["gamma"] * _d(thb, x, 4)
        + co["delta"] * _d(thb, x, 2)
        + co["epsilon"] * thb
    )


def eq11() -> sp.Expr:
    """Eq. (11): the characteristic polynomial."""
    co = eq10()
    return (
        co["alpha"] * rho**8
        + co["beta"] * rho**6
        + co["gamma"] * rho**4
        + co["delta"] * rho**2
        + co["epsilon"]
    )


def eq12_terms() -> list[tuple[sp.Expr, int, sp.Expr]]:
    """Eq. (12) as ``(function, derivative order, end)`` triples: each term vanishes."""
    return [(f, order, at) for f in (thb, vb) for at in (sp.Integer(0), l) for order in (0, 2)]


def eq12() -> list[sp.Eq]:
    """Eq. (12): theta, theta'', v, v'' vanish at both ends (shape functions)."""
    return [sp.Eq(sp.diff(f, x, order).subs(x, at), 0) for f, order, at in eq12_terms()]


def eq16() -> list[sp.Eq]:
    """Eq. (16a-c), the forced vibration (the extracted text's ``EJ_{zzM}`` read as ``E J_z z_M``)."""
    delta = sp.DiracDelta(x - c * t)
    free = eq5()
    return [
        sp.Eq(free[0].lhs, P * delta),
        sp.Eq(free[1].lhs, 0),
        sp.Eq(free[2].lhs, e * P * delta),
    ]


def eq18(r: sp.Symbol) -> list[sp.Eq]:
    """Eq. (18a, b) with ``X_n = Psi_n = sin(k x)``, ``Z_n = r Psi_n``, ``k = n pi / l``.

    Printed (18b) has ``omega_sigma_n^2 Phi(t)`` (no index) in the stiffness term; it is
    transcribed as printed, with ``Phi`` a function different from ``Phi_n``.  The
    frequency ``omega_sigma_n`` is written ``omega``.
    """
    Phi = sp.Function("Phi")(t)
    Psi = sp.sin(k * x)
    denom = m * integrate_terms((r * Psi) ** 2, x, 0, l) + ThetaM * integrate_terms(Psi**2, x, 0, l)
    return [
        sp.Eq(_d(T_n, t, 2) + omega**2 * T_n, 2 * P / (m * l) * sp.sin(k * c * t)),
        sp.Eq(_d(Phi_n, t, 2) + omega**2 * Phi, e * P / denom * Psi.subs(x, c * t)),
    ]


def eq19(r: sp.Symbol) -> list[sp.Expr]:
    """Eq. (19a, b): ``T_n(t)`` and ``Phi_n(t)`` as Duhamel integrals (unevaluated)."""
    Psi = sp.sin(k * x)
    denom = m * integrate_terms((r * Psi) ** 2, x, 0, l) + ThetaM * integrate_terms(Psi**2, x, 0, l)
    kern = sp.sin(omega * (t - tau))
    return [
        2 * P / (m * l * omega) * sp.Integral(sp.sin(k * c * tau) * kern, (tau, 0, t)),
        e * P / (omega * denom) * sp.Integral(Psi.subs(x, c * tau) * kern, (tau, 0, t)),
    ]
