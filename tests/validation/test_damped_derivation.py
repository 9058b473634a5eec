"""Validation of the damped Duhamel closed forms (:mod:`ftvib.derivation.damped`).

Source: the damped single-degree-of-freedom oscillator under a harmonic force from rest,
Chopra, *Dynamics of Structures*, 4th ed. (2012), Ch. 3 (harmonic force: steady state plus
transient) and Ch. 2 (damped free vibration; chapter-level, equation numbers not checked); the undamped limit is the paper's Eq. (19)
(Michaltsos et al., J. Sound Vib. 280 (2005) 479-494).  Symbolic identities are compared by
``simplify(a - b) == 0`` (exact).

Coverage:
- the exact form solves ``I'' + 2 zeta omega I' + omega^2 I = omega sin(Omega t)`` from rest;
- ``zeta -> 0`` gives the undamped integral of Eq. (19) exactly;
- the stable form equals the exact form (50-digit evaluation), its rate is the derivative,
  the free vibration solves the homogeneous equation and continues the state at ``t_e``;
- the generated double-precision kernels against a 60-digit mpmath evaluation of the exact
  form on hard cases (tiny zeta at resonance, long times, heavy damping).
"""

from __future__ import annotations

import mpmath as mp
import numpy as np
import pytest
import sympy as sp
from mpref import damped_kernel_pairs

from ftvib.codegen import kernel
from ftvib.derivation import damped, forced
from ftvib.derivation.results import equations
from ftvib.derivation.symbols import Omega, omega, t

zeta = damped.zeta


def test_exact_form_solves_the_damped_modal_equation() -> None:
    I = damped.damped_exact()
    residual = damped.modal_operator(I) - omega * sp.sin(Omega * t)
    assert sp.simplify(residual) == 0
    assert sp.simplify(I.subs(t, 0)) == 0
    assert sp.simplify(sp.diff(I, t).subs(t, 0)) == 0


def test_undamped_limit_is_eq19() -> None:
    undamped = equations().duhamel  # forced.duhamel_integral(), from the cache
    diff = damped.damped_exact().subs(zeta, 0) - undamped
    assert sp.cancel(sp.together(diff)) == 0


POINTS = [
    # (Omega, omega, zeta, t, t_e): off resonance, near resonance, heavy damping
    (sp.Rational(37, 10), sp.Rational(31, 10), sp.Rational(3, 100), sp.Rational(27, 10), 2),
    (5, sp.Rational(50001, 10000), sp.Rational(1, 1000), 7, 5),
    (sp.Rational(1, 3), 8, sp.Rational(9, 10), sp.Rational(1, 2), sp.Rational(1, 4)),
]


@pytest.mark.parametrize("point", POINTS)
def test_stable_forms_equal_exact_at_50_digits(point: tuple) -> None:
    Om, om, z, tt, te = (mp.mpf(sp.Rational(v).p) / sp.Rational(v).q for v in point)
    args = (Omega, omega, zeta, t, forced.t_e)

    def ev(expr: sp.Expr, time: mp.mpf = tt) -> mp.mpf:
        return sp.lambdify(args, expr, "mpmath")(Om, om, z, time, te)

    exact = damped.damped_exact()
    free = damped.damped_free()
    with mp.workdps(50):
        tol = mp.mpf("1e-40")  # 50-digit evaluation of identical functions of order 1
        pairs = [
            (damped.damped_stable(), exact),
            (damped.damped_rate_stable(), sp.diff(exact, t)),
            (damped.damped_free_rate(), sp.diff(free, t)),
        ]
        for a, b in pairs:
            assert abs(ev(a) - ev(b)) < tol
        # The free vibration solves the homogeneous equation and continues the state at t_e.
        assert abs(ev(damped.modal_operator(free))) < tol
        assert abs(ev(free, te) - ev(exact, te)) < tol
        assert abs(ev(sp.diff(free, t), te) - ev(sp.diff(exact, t), te)) < tol


def _exact_mp(Om: float, om: float, z: float, tt: float) -> mp.mpf:
    """Chopra Ch. 3 closed form (times omega) in 60-digit arithmetic from the double inputs."""
    with mp.workdps(60):
        Om, om, z, tt = (mp.mpf(v) for v in (Om, om, z, tt))
        wd = om * mp.sqrt(1 - z * z)
        D = (om**2 - Om**2) ** 2 + (2 * z * om * Om) ** 2
        A = om * (om**2 - Om**2) / D
        B = -om * 2 * z * om * Om / D
        C2 = (z * om * (-B) - A * Om) / wd
        return (
            A * mp.sin(Om * tt)
            + B * mp.cos(Om * tt)
            + mp.exp(-z * om * tt) * (-B * mp.cos(wd * tt) + C2 * mp.sin(wd * tt))
        )


HARD = [
    (10.0, 10.0, 1e-12, 3.0),  # exact resonance, tiny damping: exact form cancels 1e12-fold
    (10.0, 10.0, 1e-9, 0.5),
    (10.0, 10.0000001, 1e-6, 100.0),
    (1.0, 10.0, 0.05, 2.0),
    (10.0, 10.0, 0.5, 1e5),  # zeta omega t = 5e5: exp(+-zeta omega t) would overflow
    (10.0, 10.0, 0.01, 1e4),
    (3.0, 7.0, 0.999, 2.0),  # nearly critical
    (1e3, 1.0, 0.02, 1.0),  # load far faster than the mode
]


@pytest.mark.parametrize("case", HARD)
def test_kernel_against_mpmath_on_hard_cases(case: tuple) -> None:
    Om, om, z, tt = case
    got = float(kernel("duhamel_damped")(Om, om, z, tt))
    ref = _exact_mp(Om, om, z, tt)
    scale = float(mp.mpf(1) / (Om + om) + min(tt, 1.0 / (z * om)))  # size of the terms
    # The inputs are exact doubles; what remains is the phase error of the rounded omega_D
    # (u omega t, about 1e-16 per radian) plus a few units of rounding of the terms.
    tol = 1e-15 * (1.0 + om * tt) * scale + 1e-15 * abs(float(ref))
    assert abs(got - float(ref)) <= tol, (got, ref)
    assert np.isfinite(float(kernel("duhamel_damped_rate")(Om, om, z, tt)))


def test_numpy_and_mpmath_kernels_agree() -> None:
    rng = np.random.default_rng(8)
    for _ in range(20):
        Om, om = rng.uniform(0.1, 20.0, 2)
        z, tt, te = rng.uniform(1e-4, 0.9), rng.uniform(0.0, 10.0), rng.uniform(0.0, 5.0)
        for name, a, b in damped_kernel_pairs("damped", Om, om, z, tt, te):
            # Same expression in double and 30-digit arithmetic, arguments of order 10.
            assert a == pytest.approx(b, rel=1e-11, abs=1e-12), name
