"""Validation of the moving-load response (:mod:`ftvib.forced.response`, paper Eqs. 16-19).

Sources
-------
* Moving force on a simply supported Euler-Bernoulli beam (``zM = 0``, ``e = 0``: only
  Eq. 16a is loaded): Fryba, *Vibration of Solids and Structures under Moving Loads*,
  Noordhoff, 1972, Sec. 1.3 (also Timoshenko 1911, the paper's Ref. [4]), while the force is
  on the span,

  ``w(x,t) = w0 sum_j sin(j pi x / l) [sin(j Omega t) - (alpha / j) sin(omega_j t)]
  / (j^2 (j^2 - alpha^2))``

  with ``w0 = 2 P l^3 / (pi^4 E J)``, ``Omega = pi c / l``, ``omega_j = j^2 omega_1`` and
  ``alpha = Omega / omega_1``; typed here from the book, independent of the package.
* The critical speed ``alpha = 1`` (Fryba, Sec. 1.3): the first term becomes
  ``(w0 / 2)(sin omega_1 t - omega_1 t cos omega_1 t)``, which increases monotonically on
  ``0 <= omega_1 t <= pi`` to ``(pi / 2) w0`` when the force leaves (``t = l / c``).  For
  ``j > 1`` every term vanishes at ``t = l / c`` together with its rate (``sin j pi =
  sin j^2 pi = 0`` and ``cos j pi = cos j^2 pi``), so the whole series is ``(pi/2) w0`` there
  and vibrates in the first mode alone afterwards: the maximum is ``(pi/2) w0`` exactly, a
  dynamic amplification of ``(pi/2)(96/pi^4) = 48/pi^3 = 1.5481`` over ``P l^3/(48 E J)``.
* Uncoupled torsion (``zM = 0``): Eq. (16c) alone is the same problem with ``E J k^4`` replaced
  by ``E CM k^4 + G Jd k^2``, ``m`` by ``ThetaM`` and ``P`` by ``e P``; its series is typed here
  the same way.
* Static limits: see ``test_static_series.py`` (closed forms for ``w`` and ``theta``,
  ``v = -zM theta``).

Coverage: Fryba's series at and off midspan; the resonant amplification ``48/pi^3``;
uncoupled torsion; speed -> 0 tends to the static deflections at the rate ``alpha``;
linearity in ``P`` and ``e``; ``w`` independent of ``e``, ``Jz``, ``CM``, ``Jd``, ``zM``,
``ThetaM``; continuity across a resonant speed; continuity of value and rate at the exit
``t_e``; mode convergence; grid independence of the extremes; the modal ODEs integrated with
``scipy.integrate.solve_ivp``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from ftvib.forced.response import moving_load_response
from ftvib.forced.series import Family, family_sum, modal_series
from ftvib.free.sine_modes import coupled_modes, vertical_omegas
from ftvib.model.beam import MovingLoad, paper_beam
from ftvib.model.units import KP

P = 1500.0 * KP


def fryba_w(beam, c: float, t: np.ndarray, x: float, terms: int) -> np.ndarray:
    """Fryba's moving-force series (module docstring), while the force is on the span."""
    om1 = (math.pi / beam.span) ** 2 * math.sqrt(beam.E * beam.Jy / beam.m)
    Om = math.pi * c / beam.span
    alpha = Om / om1
    w0 = 2 * P * beam.span**3 / (math.pi**4 * beam.E * beam.Jy)
    out = np.zeros_like(t)
    for j in range(1, terms + 1):
        term = np.sin(j * Om * t) - alpha / j * np.sin(j**2 * om1 * t)
        out += np.sin(j * math.pi * x / beam.span) * term / (j**2 * (j**2 - alpha**2))
    return w0 * out


def torsion_theta(beam, e: float, c: float, t: np.ndarray, x: float, terms: int) -> np.ndarray:
    """Uncoupled torsion (zM = 0) by the same modal solution, typed independently."""
    out = np.zeros_like(t)
    for j in range(1, terms + 1):
        k = j * math.pi / beam.span
        om2 = (beam.E * beam.CM * k**4 + beam.G * beam.Jd * k**2) / beam.ThetaM
        Om = k * c
        F = 2 * e * P / (beam.ThetaM * beam.span)
        T = F * (np.sin(Om * t) - Om / math.sqrt(om2) * np.sin(math.sqrt(om2) * t)) / (om2 - Om**2)
        out += np.sin(k * x) * T
    return out


@pytest.mark.parametrize("x", [25.0, 12.5, 40.0])
def test_classical_moving_force_series(x: float) -> None:
    beam = paper_beam().with_(zM=0.0)
    om1 = vertical_omegas(beam, 1)[0]
    c = 0.5 * om1 * beam.span / math.pi  # alpha = 0.5
    r = moving_load_response(beam, MovingLoad(P, 0.0, c), x=x, modes=32, n_times=301)
    ref = fryba_w(beam, c, r.t, x, terms=32)
    # Same 32 terms, two independent writings of the same closed form: only rounding differs.
    assert np.max(np.abs(r.w - ref)) <= 1e-11 * np.max(np.abs(ref))
    assert np.all(r.v == 0) and np.all(r.theta == 0)


def test_resonant_amplification_is_48_over_pi_cubed() -> None:
    beam = paper_beam().with_(zM=0.0)
    om1 = vertical_omegas(beam, 1)[0]
    c = om1 * beam.span / math.pi  # alpha = 1
    w_static = P * beam.span**3 / (48 * beam.E * beam.Jy)
    for modes in (1, 8, 32):
        for after in (0.0, 4 * 2 * math.pi / om1):
            r = moving_load_response(beam, MovingLoad(P, 0.0, c), modes=modes, t_after_exit=after)
            amp = r.extremes["w"].max.value / w_static
            # Exact for every truncation (module docstring); 1e-12 is rounding.
            assert amp == pytest.approx(48 / math.pi**3, rel=1e-12)


def test_uncoupled_torsion_series() -> None:
    beam = paper_beam().with_(zM=0.0)
    c = 30.0
    r = moving_load_response(beam, MovingLoad(P, 2.0, c), modes=24, n_times=401)
    ref = torsion_theta(beam, 2.0, c, r.t, beam.span / 2, terms=24)
    assert np.max(np.abs(r.theta - ref)) <= 1e-11 * np.max(np.abs(ref))
    # zM = 0: the lateral equation (16b) is not loaded.
    assert np.max(np.abs(r.v)) == 0.0


def _static_closed_forms(beam, P: float, e: float) -> tuple[float, float, float]:
    kappa = math.sqrt(beam.G * beam.Jd / (beam.E * beam.CM))
    u = kappa * beam.span / 2
    th = e * P / (2 * beam.G * beam.Jd * kappa) * (u - math.tanh(u))
    return P * beam.span**3 / (48 * beam.E * beam.Jy), -beam.zM * th, th


def test_low_speed_tends_to_static() -> None:
    beam = paper_beam()
    e = 1.5
    w_s, v_s, th_s = _static_closed_forms(beam, P, e)
    om1 = min(vertical_omegas(beam, 1)[0], coupled_modes(beam, 1).omega[0, 0])
    errors = []
    for c in (1.0, 0.1):
        r = moving_load_response(beam, MovingLoad(P, e, c))
        err = np.array(
            [
                r.extremes["w"].max.value / w_s - 1,
                r.extremes["v"].min.value / v_s - 1,
                r.extremes["theta"].max.value / th_s - 1,
            ]
        )
        alpha = math.pi * c / (om1 * beam.span)
        # Quasi-static theory: the free vibration excited by the moving load has an amplitude
        # of order alpha times the static value, so the overshoot is O(alpha) and positive.
        assert np.all(err > 0)
        assert np.all(err < 1.5 * alpha)
        errors.append(err)
    # Linear convergence in the speed: a ten times slower load, about ten times closer.
    ratio = errors[1] / errors[0]
    assert np.all((ratio > 0.05) & (ratio < 0.2))


def test_linear_in_P_and_e() -> None:
    beam = paper_beam()
    base = moving_load_response(beam, MovingLoad(P, 1.0, 25.0), n_times=401)
    scaled = moving_load_response(beam, MovingLoad(3 * P, -2.0, 25.0), n_times=401)
    # Exactly linear: the same modal sums times P or e P (rounding only).
    np.testing.assert_allclose(scaled.w, 3 * base.w, rtol=1e-13, atol=1e-20)
    np.testing.assert_allclose(scaled.v, -6 * base.v, rtol=1e-13, atol=1e-20)
    np.testing.assert_allclose(scaled.theta, -6 * base.theta, rtol=1e-13, atol=1e-20)
    # A negative factor swaps the extremes.
    assert scaled.extremes["theta"].min.value == pytest.approx(
        -6 * base.extremes["theta"].max.value, rel=1e-12
    )


def test_w_independent_of_lateral_torsional_properties() -> None:
    beam = paper_beam()
    ref = moving_load_response(beam, MovingLoad(P, 1.0, 30.0), n_times=401).w
    other = beam.with_(
        Jz=2 * beam.Jz, CM=0.5 * beam.CM, Jd=10 * beam.Jd, zM=-0.7, ThetaM=3 * beam.ThetaM
    )
    for b, e in [(beam, 2.0), (beam, 0.0), (other, 1.0)]:
        w = moving_load_response(b, MovingLoad(P, e, 30.0), n_times=401).w
        np.testing.assert_array_equal(w, ref)


def test_continuous_across_resonance() -> None:
    beam = paper_beam()
    om = vertical_omegas(beam, 1)[0]
    c_res = om * beam.span / math.pi  # Omega_1 = omega_k1
    vals = []
    for c in (c_res * (1 - 1e-9), c_res, c_res * (1 + 1e-9)):
        r = moving_load_response(beam, MovingLoad(P, 1.0, c), t_after_exit=1.0, n_times=501)
        vals.append(
            [r.extremes[q].of(k).value for q in ("w", "v", "theta") for k in ("max", "min")]
        )
    vals = np.array(vals)
    assert np.all(np.isfinite(vals))
    # A relative change of 1e-9 in speed changes the response by O(1e-9) (the stable form
    # loses no digits near resonance); the naive form would lose ~9 digits here.
    np.testing.assert_allclose(vals[0], vals[1], rtol=1e-7)
    np.testing.assert_allclose(vals[2], vals[1], rtol=1e-7)


def test_free_phase_continuous_at_exit() -> None:
    beam = paper_beam()
    c = 35.0
    s = modal_series(beam, 32, 20.0)
    t_e = beam.span / c
    eps = 1e-9 * t_e
    t = np.array([[t_e - eps, t_e, t_e + eps]])
    for fam, a in ((Family.VERTICAL, s.a_w), (Family.COUPLED, s.a_v), (Family.COUPLED, s.a_theta)):
        for rate in (False, True):
            f = family_sum(s, fam, a[None], np.array([c]), t, rate=rate)[0, 0]
            scale = np.max(
                np.abs(
                    family_sum(
                        s, fam, a[None], np.array([c]), np.linspace(0, t_e, 50)[None], rate=rate
                    )
                )
            )
            # Value and velocity are continuous at t_e (the free vibration starts from the
            # state at t_e); the step eps changes them by O(eps * rate).
            assert abs(f[0] - f[1]) < 1e-7 * scale
            assert abs(f[2] - f[1]) < 1e-7 * scale


def _printed_extremes(r) -> np.ndarray:
    """max w, min v, max theta: the columns of the paper's Table 1."""
    return np.array(
        [
            r.extremes["w"].max.value,
            r.extremes["v"].min.value,
            r.extremes["theta"].max.value,
        ]
    )


def test_mode_convergence() -> None:
    beam = paper_beam()
    load = MovingLoad(50000 * KP, 2.0, 15.0)
    ref = moving_load_response(beam, load, modes=64)
    errs = [
        np.max(
            np.abs(
                _printed_extremes(moving_load_response(beam, load, modes=N))
                / _printed_extremes(ref)
                - 1
            )
        )
        for N in (2, 4, 8, 16, 32)
    ]
    # Deflections of a point load converge like N^-3 (terms ~ n^-4): each doubling of N
    # cuts the error at least by 2 (allowing for the even n that vanish at midspan).
    assert all(b < a / 2 for a, b in zip(errs, errs[1:], strict=False))
    assert errs[-1] < 1e-4
    est = ref.truncation_estimate
    assert not est.warning and est.compared_modes == (32, 64)


def test_truncation_warning_with_one_mode() -> None:
    r = moving_load_response(paper_beam(), MovingLoad(P, 1.0, 20.0), modes=1)
    # N // 2 = 0 modes: the estimate is the whole response, far above 1 %.
    assert r.truncation_estimate.warning
    assert r.truncation_estimate.changes["w"].max.relative == pytest.approx(1.0)


def test_extremes_do_not_depend_on_grid() -> None:
    beam = paper_beam()
    load = MovingLoad(P, 1.0, 27.0)
    a = moving_load_response(beam, load, n_times=201, t_after_exit=1.5)
    b = moving_load_response(beam, load, n_times=6001, t_after_exit=1.5)
    for q in ("w", "v", "theta"):
        for k in ("max", "min"):
            scale = abs(b.extremes[q].max.value) + abs(b.extremes[q].min.value)
            # Refined on the analytic function; differences remain only where ripples of high
            # modes make several local extremes within ~1e-6 of each other.
            assert a.extremes[q].of(k).value == pytest.approx(
                b.extremes[q].of(k).value, abs=1e-6 * scale
            )
            # and the refined extremes bound every sample
        assert np.max(getattr(b, q)) <= b.extremes[q].max.value + 1e-15 * scale
        assert np.min(getattr(b, q)) >= b.extremes[q].min.value - 1e-15 * scale


def test_modal_equations_by_solve_ivp() -> None:
    """Integrate the modal ODEs (18) numerically and compare with the closed form (19)."""
    beam = paper_beam()
    load = MovingLoad(P, 1.0, 22.0)
    N = 4
    r = moving_load_response(beam, load, modes=N, n_times=201, t_after_exit=1.0)
    s = modal_series(beam, N, beam.span / 2)
    t_e = beam.span / load.speed
    # T'' + omega^2 T = omega sin(Omega t) on the span (the Duhamel integral I), 0 after.
    k = np.concatenate([s.k_w, s.k_c])
    om = np.concatenate([s.omega_w, s.omega_c])

    def rhs(t, y):
        q, qd = y[: k.size], y[k.size :]
        f = om * np.sin(k * load.speed * t) if t <= t_e else 0.0
        return np.concatenate([qd, f - om**2 * q])

    sol = solve_ivp(
        rhs,
        (0, r.t[-1]),
        np.zeros(2 * k.size),
        t_eval=r.t,
        rtol=1e-11,
        atol=1e-14,
        method="DOP853",
        max_step=t_e / 200,
    )
    Iw, Ic = sol.y[: s.k_w.size], sol.y[s.k_w.size : k.size]
    w = load.P * s.a_w @ Iw
    theta = load.e * load.P * s.a_theta @ Ic
    v = load.e * load.P * s.a_v @ Ic
    # rtol 1e-11 per step; the accumulated error over ~1e3 steps stays below 1e-8.
    for got, ref in ((r.w, w), (r.v, v), (r.theta, theta)):
        assert np.max(np.abs(got - ref)) < 1e-8 * np.max(np.abs(ref))
