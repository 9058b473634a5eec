"""Validation of modal damping in the moving-load response.

Sources: Chopra, *Dynamics of Structures*, 4th ed. (2012): the damped free vibration decays
as ``exp(-zeta omega t)`` with the logarithmic decrement ``2 pi zeta / sqrt(1 - zeta^2)``
per damped period (Ch. 2), Rayleigh damping ``zeta = a / (2 omega) + b omega / 2`` fitted
to two ratios (Ch. 11, Part B; chapter-level, equation numbers not checked); the damped
modal equation integrated by ``scipy.integrate.solve_ivp``; the finite-element model of :mod:`ftvib.checks.beam_fe` with ``C = a M +
b K`` (exactly modal Rayleigh damping); the paper's undamped model (Michaltsos et al., J.
Sound Vib. 280 (2005) 479-494, Eqs. 17-19) as the limit.

Coverage: logarithmic decrement of the free phase; the modal ODE by an independent
integrator (passage and free phase); ``zeta -> 0`` returns the paper's model (and ``zeta =
0`` is bit-identical); the largest amplification near resonance is finite and decreases
monotonically with ``zeta``; the Rayleigh fit reproduces its two ratios; damping never
increases the free-phase energy; closed form against the damped FE model.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from ftvib.codegen import kernel
from ftvib.forced.damping import Damping
from ftvib.forced.response import moving_load_response
from ftvib.forced.series import Family, family_sum, modal_series
from ftvib.forced.speed_sweep import speed_sweep
from ftvib.free.sine_modes import vertical_omegas
from ftvib.model.beam import MovingLoad, paper_beam
from ftvib.model.units import KP

LOAD = MovingLoad(1500 * KP, 1.0, 25.0)


@pytest.mark.parametrize("zeta", [0.005, 0.05, 0.3])
def test_logarithmic_decrement_of_the_free_phase(zeta: float) -> None:
    """Chopra Ch. 2 (logarithmic decrement): one damped period later a single mode is ``exp(-2 pi zeta/sqrt(1-zeta^2))`` smaller."""
    beam = paper_beam()
    series = modal_series(beam, 1, 0.5 * beam.span, Damping(ratio=zeta))
    omega = series.omega_w[0]
    T_D = 2 * math.pi / (omega * math.sqrt(1 - zeta**2))
    c = np.array([LOAD.speed])
    t_e = beam.span / LOAD.speed
    t0 = t_e + np.array([0.1, 0.37, 0.8]) * T_D
    t = np.concatenate([t0, t0 + T_D, t0 + 5 * T_D])[None, :]
    w = family_sum(series, Family.VERTICAL, series.a_w[None, :], c, t)[0, 0]
    decrement = 2 * math.pi * zeta / math.sqrt(1 - zeta**2)
    # Exact for one mode at any phase; 1e-10 allows the rounding of the phase omega_D t.
    np.testing.assert_allclose(w[3:6] / w[:3], math.exp(-decrement), rtol=1e-10)
    np.testing.assert_allclose(w[6:] / w[:3], math.exp(-5 * decrement), rtol=1e-10)


@pytest.mark.parametrize(
    ("Omega", "omega", "zeta"), [(6.0, 6.0, 0.02), (3.0, 25.0, 0.1), (40.0, 6.3, 0.01)]
)
def test_modal_equation_against_solve_ivp(Omega: float, omega: float, zeta: float) -> None:
    """``I'' + 2 zeta omega I' + omega^2 I = omega sin(Omega t)`` (load on) then free, from rest."""
    integrate = pytest.importorskip("scipy.integrate")
    t_e = 2.0

    def rhs(tt: float, y: np.ndarray) -> list[float]:
        force = omega * math.sin(Omega * tt) if tt <= t_e else 0.0
        return [y[1], force - 2 * zeta * omega * y[1] - omega**2 * y[0]]

    t = np.linspace(0.0, 2 * t_e, 401)
    sol = integrate.solve_ivp(
        rhs, (0.0, 2 * t_e), [0.0, 0.0], t_eval=t, rtol=1e-11, atol=1e-13, max_step=0.01
    )
    on = t <= t_e
    closed = np.where(
        on,
        kernel("duhamel_damped")(Omega, omega, zeta, np.minimum(t, t_e)),
        kernel("duhamel_damped_free")(Omega, omega, zeta, np.maximum(t, t_e), t_e),
    )
    scale = np.max(np.abs(closed))
    # solve_ivp's local tolerance 1e-11 accumulates over ~10^3 steps (and the kink of the
    # forcing at t_e): 1e-7 of the response's range is well above that, far below any error
    # of the closed form's amplitude or phase.
    np.testing.assert_allclose(sol.y[0], closed, atol=1e-7 * scale)


def test_zero_damping_is_the_paper_model() -> None:
    beam = paper_beam()
    ref = moving_load_response(beam, LOAD, t_after_exit=1.0)
    for d in (Damping(), Damping(ratio=0.0, vertical=(0.0, 0.0))):
        r = moving_load_response(beam, LOAD, t_after_exit=1.0, damping=d)
        for q in ("w", "v", "theta"):
            assert np.array_equal(getattr(r, q), getattr(ref, q))  # bit-identical
    tiny = moving_load_response(beam, LOAD, t_after_exit=1.0, damping=Damping(ratio=1e-9))
    for q in ("w", "v", "theta"):
        scale = np.max(np.abs(getattr(ref, q)))
        # The damped solution differs from the undamped one by O(zeta omega t) ~ 1e-9 x the
        # largest omega t of a mode that matters (~1e2): 1e-6 allows a factor 10 more.
        np.testing.assert_allclose(getattr(tiny, q), getattr(ref, q), atol=1e-6 * scale)


def test_resonance_amplification_finite_and_decreasing_in_zeta() -> None:
    beam = paper_beam()
    omega_1 = vertical_omegas(beam, 1)[0]
    c_res = omega_1 * beam.span / math.pi  # n = 1 vertical resonance (Fryba's alpha = 1)
    speeds = np.linspace(0.3, 1.5, 25) * c_res
    peak = []
    for zeta in (0.0, 0.01, 0.02, 0.05, 0.1, 0.2):
        sw = speed_sweep(beam, LOAD.P, LOAD.e, speeds, modes=4, damping=Damping(ratio=zeta))
        a = sw.amplification["w"]
        assert np.all(np.isfinite(a))
        peak.append(float(a.max()))
    assert all(b < a for a, b in zip(peak, peak[1:], strict=False)), peak


def test_rayleigh_fit_reproduces_its_two_ratios() -> None:
    """Chopra Ch. 11 (Rayleigh damping): ``a, b`` make ``zeta(omega_i) = zeta_i`` at the two frequencies."""
    for (w1, z1), (w2, z2) in (
        ((6.0, 0.02), (60.0, 0.05)),
        ((2 * math.pi * 0.5, 0.03), (31.4, 0.03)),
    ):
        d = Damping(rayleigh=((w1, z1), (w2, z2)))
        np.testing.assert_allclose(d.vertical_ratios(np.array([w1, w2])), [z1, z2], rtol=1e-13)
        # The Rayleigh form zeta = a / (2 w) + b w / 2 through the two pairs, solved here as a
        # 2x2 linear system (independent of the code's closed-form fit): the same curve in
        # between, to rounding (1e-12: a 2x2 solve with condition number ~ w2 / w1 <= 10).
        a, b = np.linalg.solve([[1 / (2 * w1), w1 / 2], [1 / (2 * w2), w2 / 2]], [z1, z2])
        w = np.geomspace(w1, w2, 7)
        np.testing.assert_allclose(d.vertical_ratios(w), a / (2 * w) + b * w / 2, rtol=1e-12)
        # Between the two frequencies the ratio is below the larger one (the Rayleigh curve is convex in omega).
        assert np.all(d.vertical_ratios(w) <= max(z1, z2) * (1 + 1e-12))


def test_damping_never_increases_free_phase_energy() -> None:
    """``E = (I'^2 + omega^2 I^2) / 2`` of each mode: ``dE/dt = -2 zeta omega I'^2 <= 0``."""
    rng = np.random.default_rng(82)
    for _ in range(30):
        Omega, omega = rng.uniform(0.5, 50.0, 2)
        zeta = float(rng.choice([1e-6, 1e-3, 0.05, 0.5, 0.95]))
        t_e = rng.uniform(0.1, 5.0)
        t = t_e + np.linspace(0.0, 20.0 / omega, 400)
        I = kernel("duhamel_damped_free")(Omega, omega, zeta, t, t_e)
        dI = kernel("duhamel_damped_free_rate")(Omega, omega, zeta, t, t_e)
        energy = 0.5 * (dI**2 + omega**2 * I**2)
        # Non-increasing up to rounding of the squares (a few ulps of the largest energy).
        assert np.all(np.diff(energy) <= 1e-12 * energy[0]), (Omega, omega, zeta)


def test_closed_form_against_damped_finite_elements() -> None:
    """The FE model with ``C = a M + b K`` has exactly the closed form's modal ratios."""
    from ftvib.checks import beam_fe as fem

    beam = paper_beam()
    omega_1 = vertical_omegas(beam, 1)[0]
    d = Damping(rayleigh=((omega_1, 0.05), (4 * omega_1, 0.02)))
    steps = 1000
    f = fem.fem_response(
        beam, LOAD, n_elements=20, steps_per_pass=steps, t_after_exit=1.0, rayleigh=d.coefficients
    )
    # modes=8: Rayleigh's stiffness part makes the ratio of higher coupled modes exceed 1.
    r = moving_load_response(beam, LOAD, n_times=steps + 1, modes=8, t_after_exit=1.0, damping=d)
    undamped = moving_load_response(beam, LOAD, n_times=steps + 1, modes=8, t_after_exit=1.0)
    n = min(r.t.size, f.t.size)
    np.testing.assert_allclose(f.t[:n], r.t[:n], rtol=1e-12)
    for q in ("w", "v", "theta"):
        closed, fe = getattr(r, q)[:n], getattr(f, q)[:n]
        scale = np.max(np.abs(closed))
        # Measured 2.5e-4 to 2.8e-4 of the range (at 10, 20 and 40 elements alike: the
        # truncation of the closed form at 8 half-waves, not the FE error); damping changes
        # the history by 15-17 % of the range, so 1e-3 separates the two by a factor > 100.
        assert np.max(np.abs(fe - closed)) < 1e-3 * scale, q
        assert np.max(np.abs(getattr(undamped, q)[:n] - closed)) > 0.1 * scale


def test_rayleigh_with_overdamped_upper_modes_against_finite_elements() -> None:
    """All 32 half-waves with Rayleigh damping: the upper modes are critically/overdamped.

    Same FE model and Rayleigh ``C = a M + b K`` as above; the closed form now keeps the
    modes with ``zeta >= 1`` (:mod:`ftvib.derivation.overdamped`).
    """
    from ftvib.checks import beam_fe as fem
    from ftvib.free.sine_modes import coupled_modes

    beam = paper_beam()
    omega_1 = vertical_omegas(beam, 1)[0]
    d = Damping(rayleigh=((omega_1, 0.05), (4 * omega_1, 0.02)))
    zc = d.coupled_ratios(coupled_modes(beam, 32).omega)
    assert np.sum(zc >= 1) > 20  # the series really contains overdamped modes (measured 34)
    steps = 1000
    f = fem.fem_response(
        beam, LOAD, n_elements=20, steps_per_pass=steps, t_after_exit=1.0, rayleigh=d.coefficients
    )
    r = moving_load_response(beam, LOAD, n_times=steps + 1, modes=32, t_after_exit=1.0, damping=d)
    n = min(r.t.size, f.t.size)
    for q in ("w", "v", "theta"):
        closed, fe = getattr(r, q)[:n], getattr(f, q)[:n]
        scale = np.max(np.abs(closed))
        # Measured 4.0e-5 (w), 4.8e-5 (v), 6.5e-5 (theta) of the range at 20 elements (and
        # 4.1e-5 to 6.6e-5 at 40), five times closer than with 8 half-waves (2.5e-4 to
        # 2.8e-4): the truncation shrinks as modes are added, and what remains is the FE and
        # Newmark discretisation.  2e-4 is three times the measurement and still below the
        # 8-half-wave truncation error, so it fails if the overdamped modes were wrong.
        assert np.max(np.abs(fe - closed)) < 2e-4 * scale, q


def test_rayleigh_1_and_5_hz_on_the_paper_bridge_with_32_modes() -> None:
    """The input of the issue: 2 % at 1 Hz and 5 Hz, default 32 modes, must just work."""
    beam = paper_beam()
    d = Damping(rayleigh=((2 * math.pi, 0.02), (10 * math.pi, 0.02)))
    r = moving_load_response(beam, LOAD, n_times=401, modes=32, t_after_exit=1.0, damping=d)
    undamped = moving_load_response(beam, LOAD, n_times=401, modes=32, t_after_exit=1.0)
    for q in ("w", "v", "theta"):
        got, ref = getattr(r, q), getattr(undamped, q)
        assert np.all(np.isfinite(got))
        # Light damping of the low modes: the histories stay close to the undamped ones
        # (regression bound: 2 % damping changes a single passage by a few per cent).
        assert np.max(np.abs(got - ref)) < 0.2 * np.max(np.abs(ref)), q
