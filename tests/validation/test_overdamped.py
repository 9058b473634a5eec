"""Validation of the heavy, critical and overdamped closed forms (:mod:`ftvib.derivation.overdamped`).

Sources: the damped oscillator's free responses in the three regimes (Chopra, *Dynamics of
Structures*, 4th ed., 2012, Eqs. 2.2.4, 2.2.8, 2.2.9; Clough & Penzien, *Dynamics of
Structures*, 2nd ed., 1993, Eqs. 2-46, 2-53) and its harmonic steady state (Chopra Eq.
3.2.4).  Symbolic identities are exact (``simplify(...) == 0``); the reference of the
numerical checks is Chopra's Eq. 3.2.4 evaluated in 60-digit mpmath with a complex
``omega_D`` (so ``sin`` continues to ``sinh`` for ``zeta > 1``), and ``solve_ivp`` of the
modal ODE as an independent integrator.

Coverage:
- each regime's ``E_p, E_s`` solve ``x'' + 2 zeta omega x' + omega^2 x = 0`` with unit initial
  displacement / velocity, and ``dE_s/dt`` is their derivative;
- the passage form solves the forced modal equation from rest in each regime, and in the
  underdamped regime equals :func:`ftvib.derivation.damped.damped_exact`;
- the under- and overdamped branches tend to the critical one as ``zeta -> 1`` from both sides;
- the double-precision kernels against mpmath on hard cases (``zeta = 1`` exactly, ``1 +-
  1e-12``, ``1e3``, ``1e6``, long times, slow and fast loads) and against ``solve_ivp``.
"""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp
from mpref import damped_kernel_pairs
from sympy.codegen.cfunctions import expm1

from ftvib.codegen import kernel
from ftvib.derivation import damped, overdamped
from ftvib.derivation.symbols import Omega, omega, t

zeta = damped.zeta
u = sp.Symbol("u", positive=True)  # overdamped: zeta = (u + 1/u)/2, sqrt(zeta^2 - 1) = (u - 1/u)/2
phi = sp.Symbol("phi", positive=True)  # underdamped: zeta = cos(phi), sqrt(1 - zeta^2) = sin(phi)

PARAM = {
    "under": ({zeta: sp.cos(phi)}, sp.sin(phi)),
    "critical": ({zeta: sp.Integer(1)}, None),
    "over": ({zeta: (u + 1 / u) / 2}, (u - 1 / u) / 2),
}


def _responses(regime: str) -> tuple[dict, list[sp.Expr]]:
    sub, root = PARAM[regime]
    exprs = overdamped.free_responses(regime, root)
    return sub, [e.replace(expm1, lambda z: sp.exp(z) - 1) for e in exprs]


@pytest.mark.parametrize("regime", overdamped.REGIMES)
def test_free_responses_solve_the_homogeneous_equation(regime: str) -> None:
    sub, (Ep, Es, Esd) = _responses(regime)
    for e in (Ep, Es):
        assert sp.simplify(damped.modal_operator(e).subs(sub)) == 0
    assert sp.simplify((sp.diff(Es, t) - Esd).subs(sub)) == 0
    initial = [Ep.subs(t, 0), sp.diff(Ep, t).subs(t, 0), Es.subs(t, 0), sp.diff(Es, t).subs(t, 0)]
    assert [sp.simplify(v.subs(sub)) for v in initial] == [1, 0, 0, 1]


@pytest.mark.parametrize("regime", overdamped.REGIMES)
def test_passage_form_solves_the_forced_equation_from_rest(regime: str) -> None:
    sub, free = _responses(regime)
    I, dI = overdamped.forced_from(tuple(free))  # type: ignore[arg-type]
    residual = damped.modal_operator(I) - omega * sp.sin(Omega * t)
    assert sp.simplify(residual.subs(sub)) == 0
    assert sp.simplify(I.subs(t, 0).subs(sub)) == 0
    assert sp.simplify(dI.subs(t, 0).subs(sub)) == 0
    assert sp.simplify((sp.diff(I, t) - dI).subs(sub)) == 0


def test_underdamped_branch_is_the_textbook_form() -> None:
    I, _ = overdamped.forced_from(overdamped.free_responses("under"))
    assert sp.simplify(I - damped.damped_exact()) == 0


def test_both_sides_tend_to_critical_damping() -> None:
    eps = sp.Symbol("epsilon", positive=True)
    critical = overdamped.free_responses("critical")
    for e, c in zip(overdamped.free_responses("under"), critical, strict=True):
        assert sp.simplify(sp.limit(e.subs(zeta, 1 - eps), eps, 0, "+") - c) == 0
    _, over = _responses("over")
    for e, c in zip(over, critical, strict=True):
        assert sp.simplify(sp.limit(e.subs(PARAM["over"][0]), u, 1, "+") - c) == 0


def _reference(Om: float, om: float, z: float, tt: float, te: float | None) -> tuple[float, float]:
    """``(I, dI/dt)`` from Chopra Eq. 3.2.4 (and 2.2.4 after ``te``) in 60 digits.

    ``omega_D`` is complex for ``zeta > 1``; at ``zeta = 1`` exactly the reference uses ``1 +
    1e-40`` (a change of order 1e-40 in a function of order 1).
    """
    with mp.workdps(60):
        Om, om, z, tt = (mp.mpf(v) for v in (Om, om, z, tt))
        if z == 1:
            z = 1 + mp.mpf(10) ** -40
        a = z * om
        wd = om * mp.sqrt(mp.mpc(1 - z * z))
        D = (om**2 - Om**2) ** 2 + (2 * a * Om) ** 2
        A, B = om * (om**2 - Om**2) / D, -om * 2 * a * Om / D
        C2 = (a * (-B) - A * Om) / wd

        def forced(T: mp.mpf) -> tuple:
            E, c, s = mp.exp(-a * T), mp.cos(wd * T), mp.sin(wd * T)
            I = A * mp.sin(Om * T) + B * mp.cos(Om * T) + E * (-B * c + C2 * s)
            dI = (
                A * Om * mp.cos(Om * T)
                - B * Om * mp.sin(Om * T)
                + E * (-a * (-B * c + C2 * s) + wd * (B * s + C2 * c))
            )
            return I, dI

        if te is None:
            I, dI = forced(tt)
        else:
            Ie, dIe = forced(mp.mpf(te))
            s = tt - mp.mpf(te)
            E, c, sn = mp.exp(-a * s), mp.cos(wd * s), mp.sin(wd * s) / wd
            I = E * (Ie * c + (dIe + a * Ie) * sn)
            dI = E * (dIe * c - (om**2 * Ie + a * dIe) * sn)
        return float(mp.re(I)), float(mp.re(dI))


ZETAS = [0.5, 0.999, 1 - 1e-12, 1.0, 1 + 1e-12, 1.001, 3.0, 1e3, 1e6]
LOADS = [(10.0, 10.0), (1.0, 10.0), (30.0, 3.0), (1e3, 1.0), (1e-3, 50.0)]
TIMES = [1e-3, 0.37, 100.0, 1e5]


@pytest.mark.parametrize("z", ZETAS)
def test_kernels_against_mpmath_on_hard_cases(z: float) -> None:
    names = ("duhamel_heavy", "duhamel_heavy_rate", "duhamel_heavy_free", "duhamel_heavy_free_rate")
    kI, kR, kF, kFR = (kernel(n) for n in names)
    for Om, om in LOADS:
        for tt in TIMES:
            I, dI = _reference(Om, om, z, tt, None)
            F, dF = _reference(Om, om, z, tt, tt / 2)
            got = [float(kI(Om, om, z, tt)), float(kR(Om, om, z, tt))]
            got += [float(kF(Om, om, z, tt, tt / 2)), float(kFR(Om, om, z, tt, tt / 2))]
            assert all(math.isfinite(g) for g in got)
            # Size of the terms: the steady state is at most omega / sqrt(D) <= 2 omega /
            # (omega^2 + Omega^2) for zeta >= 1/2, plus the value itself.  The inputs are exact
            # doubles; the error is the rounding of the phases (Omega + omega) t, about 1e-16
            # per radian, plus a few units of rounding of the terms (measured at most 1.2e-13
            # (1 + phase) of the scale over this grid; 1e-14 per radian would catch a lost digit).
            phase = 1.0 + (Om + om) * tt
            for g, ref, rate in zip(got, (I, dI, F, dF), (False, True, False, True), strict=True):
                scale = 2 * om / (om**2 + Om**2) * ((Om + om) if rate else 1.0) + abs(ref)
                assert abs(g - ref) <= 1e-15 * phase * scale + 1e-14 * scale, (z, Om, om, tt)


def test_heavy_kernel_beats_the_light_form_near_critical() -> None:
    """``1 - 1e-12``: the light form's ``1/omega_D`` costs digits, the heavy form none."""
    Om, om, z, tt = 3.0, 7.0, 1 - 1e-12, 2.0
    ref, _ = _reference(Om, om, z, tt, None)
    heavy = float(kernel("duhamel_heavy")(Om, om, z, tt))
    light = float(kernel("duhamel_damped")(Om, om, z, tt))
    assert abs(heavy - ref) <= 4e-16 * abs(ref)  # measured 1.3e-16: correctly rounded
    assert abs(light - ref) > 1e-13 * abs(ref)  # measured 3.7e-11 (regression of the old path)


def test_numpy_and_mpmath_kernels_agree_across_regimes() -> None:
    rng = np.random.default_rng(81)
    for z in (0.6, 1.0, 1.0 + 1e-9, 2.5, 40.0):
        Om, om = rng.uniform(0.1, 20.0, 2)
        tt, te = rng.uniform(0.0, 10.0), rng.uniform(0.0, 5.0)
        for name, a, b in damped_kernel_pairs("heavy", Om, om, z, tt, te):
            # Same expression in double and 30-digit arithmetic, arguments of order 10.
            assert a == pytest.approx(b, rel=1e-11, abs=1e-12), (name, z)


def test_kernels_broadcast_over_mixed_regimes() -> None:
    z = np.array([0.7, 1.0, 4.0])[:, None]
    tt = np.linspace(0.0, 3.0, 7)[None, :]
    got = kernel("duhamel_heavy")(5.0, 4.0, z, tt)
    assert got.shape == (3, 7)
    for i in range(3):
        for j in range(7):
            ref, _ = _reference(5.0, 4.0, float(z[i, 0]), float(tt[0, j]), None)
            assert got[i, j] == pytest.approx(ref, rel=1e-13, abs=1e-18)


@pytest.mark.parametrize("z", [0.7, 1.0, 1.5, 30.0])
def test_modal_equation_against_solve_ivp(z: float) -> None:
    """``I'' + 2 zeta omega I' + omega^2 I = omega sin(Omega t)`` (load on) then free."""
    integrate = pytest.importorskip("scipy.integrate")
    Om, om, t_e = 9.0, 6.0, 2.0

    def rhs(tt: float, y: np.ndarray) -> list[float]:
        force = om * math.sin(Om * tt) if tt <= t_e else 0.0
        return [y[1], force - 2 * z * om * y[1] - om**2 * y[0]]

    tt = np.linspace(0.0, 3 * t_e, 301)
    first = tt <= t_e
    # Radau: zeta = 30 makes the ODE stiff (roots -0.1 and -360 1/s).
    opts = {"method": "Radau", "rtol": 1e-10, "atol": 1e-13, "max_step": 0.01}
    on = integrate.solve_ivp(rhs, (0.0, t_e), [0.0, 0.0], t_eval=tt[first], **opts)
    off = integrate.solve_ivp(rhs, (t_e, 3 * t_e), on.y[:, -1], t_eval=tt[~first], **opts)
    y = np.concatenate([on.y[0], off.y[0]])
    closed = np.where(
        first,
        kernel("duhamel_heavy")(Om, om, z, np.minimum(tt, t_e)),
        kernel("duhamel_heavy_free")(Om, om, z, np.maximum(tt, t_e), t_e),
    )
    scale = np.max(np.abs(closed))
    # Radau's local tolerance 1e-10 accumulated over ~600 steps: 1e-7 of the range is above
    # that and far below any wrong amplitude or phase.
    np.testing.assert_allclose(y, closed, atol=1e-7 * scale)
