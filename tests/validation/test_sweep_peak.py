"""A coarse speed sweep finds the true amplification peak by refining between grid points.

Reference: the moving constant force on a simply supported Euler-Bernoulli beam (Fryba,
*Vibration of Solids and Structures under Moving Loads*, 1972, Ch. 1: the modal series;
written out here from the modal equations, not taken from ftvib): with ``omega_n = n^2
omega_1``, ``Omega = pi c / l``, ``alpha = Omega / omega_1``, the midspan deflection during
the passage ``0 <= t <= l / c`` over the static ``P l^3 / (48 E Jy)`` is

    (96 / pi^4) sum_n sin(n pi / 2) / n^4 (sin(n Omega t) - (alpha / n) sin(omega_n t))
                                          / (1 - alpha^2 / n^2),

maximised over ``t`` and then over ``alpha`` (SciPy's bounded Brent on a fine grid's best
point).  The paper's bridge with ``e = 0`` loads exactly this beam (vertical family only).

Coverage: the issue's example, 4 speeds from 10 to 100 m/s, whose grid alone gave 1.7164 at
63.07 m/s: the refined peak matches the reference to 1e-4 (it is computed with the same 32
modes as the series; the extremes are refined in time to rounding) and the coarse grid is
reported; a fine grid gives no warning.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import minimize_scalar

from ftvib.forced.speed_sweep import speed_sweep
from ftvib.model.beam import paper_beam
from ftvib.model.units import KP

MODES = 32


def _daf(alpha: float, modes: int = MODES) -> float:
    """Largest midspan deflection over the static one during the passage (the series)."""
    n = np.arange(1, modes + 1, 2, dtype=float)  # even n give sin(n pi / 2) = 0
    sign = np.sin(n * math.pi / 2)

    def w(tau: float) -> float:  # tau = Omega t in [0, pi]
        terms = sign / n**4 * (np.sin(n * tau) - alpha / n * np.sin(n**2 * tau / alpha))
        return float(96 / math.pi**4 * np.sum(terms / (1 - alpha**2 / n**2)))

    grid = np.linspace(0.0, math.pi, 20001)
    values = [w(t) for t in grid]
    k = int(np.argmax(values))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
    res = minimize_scalar(lambda t: -w(t), bounds=(lo, hi), method="bounded",
                          options={"xatol": 1e-12})  # fmt: skip
    return max(-float(res.fun), values[k])


def _reference_peak() -> tuple[float, float]:
    res = minimize_scalar(lambda a: -_daf(a), bounds=(0.55, 0.70), method="bounded",
                          options={"xatol": 1e-8})  # fmt: skip
    return float(res.x), -float(res.fun)


def test_four_steps_find_the_true_peak() -> None:
    beam = paper_beam()
    alpha, peak = _reference_peak()
    omega_1 = math.pi**2 / beam.span**2 * math.sqrt(beam.E * beam.Jy / beam.m)
    c_peak = alpha * omega_1 * beam.span / math.pi
    sw = speed_sweep(beam, 1500 * KP, 0.0, np.linspace(10.0, 100.0, 4), modes=MODES)
    (found,) = sw.peaks["w"]
    assert abs(found["amplification"] / peak - 1) < 1e-4, (found, peak)
    assert abs(found["speed"] / c_peak - 1) < 1e-2, (found, c_peak)  # a flat maximum
    assert found["grid_amplification"] < found["amplification"] * (1 - 1e-3)
    assert any("too coarse" in w for w in sw.warnings)


def test_a_fine_grid_needs_no_warning() -> None:
    sw = speed_sweep(paper_beam(), 1500 * KP, 0.0, np.linspace(50.0, 70.0, 41), modes=MODES)
    (found,) = sw.peaks["w"]
    assert sw.warnings == ()
    assert abs(found["amplification"] / found["grid_amplification"] - 1) < 1e-3
