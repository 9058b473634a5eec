"""Validation of the speed sweep (:mod:`ftvib.forced.speed_sweep`).

Sources: the static references of ``test_static_series.py`` (``P l^3 / (48 E Jy)`` and the
fork-supported torsion closed form); Fryba 1972, Sec. 1.3: the moving force's amplification
tends to 1 as the speed tends to 0 and equals ``48 / pi^3`` at the critical speed
``alpha = 1``, ``c = omega_1 l / pi`` (derived in ``test_response.py``).

Coverage: static reference and amplification definition; amplification at ``alpha = 1``;
low-speed limit; the resonant speed list; the sweep agrees with single responses; peaks of
a curve; input checks.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from ftvib.forced.response import moving_load_response
from ftvib.forced.speed_sweep import _peaks, speed_sweep
from ftvib.free.sine_modes import vertical_omegas
from ftvib.model.beam import MovingLoad, paper_beam
from ftvib.model.errors import InputError
from ftvib.model.units import KP

P = 1500 * KP


def test_static_reference_and_amplification() -> None:
    beam = paper_beam()
    sw = speed_sweep(beam, P, 1.0, np.linspace(10, 40, 7))
    w_s = P * beam.span**3 / (48 * beam.E * beam.Jy)
    assert sw.static["w"]["value"] == pytest.approx(w_s, rel=1e-8)  # series, 2000 terms
    assert sw.static["v"]["value"] < 0 < sw.static["theta"]["value"]
    np.testing.assert_allclose(sw.amplification["w"], sw.extremes["w"].max / w_s, rtol=1e-8)
    # v is negative: its amplification uses min v.
    np.testing.assert_allclose(
        sw.amplification["v"], sw.extremes["v"].min / sw.static["v"]["value"], rtol=1e-14
    )


def test_alpha_one_and_low_speed() -> None:
    beam = paper_beam()
    om1 = vertical_omegas(beam, 1)[0]
    c_cr = om1 * beam.span / math.pi
    sw = speed_sweep(beam, P, 0.0, [0.05, c_cr])
    # alpha = 1: exact 48/pi^3 (test_response.py); the static series adds ~1e-10.
    assert sw.amplification["w"][1] == pytest.approx(48 / math.pi**3, rel=1e-8)
    # alpha = 5e-4: overshoot O(alpha).
    assert 1.0 < sw.amplification["w"][0] < 1.001
    # e = 0: no lateral-torsional response, no amplification defined.
    assert sw.amplification["v"] is None and sw.amplification["theta"] is None
    first = [r for r in sw.resonant_speeds if r["mode"] == "vertical" and r["n"] == 1][0]
    assert first["speed"] == pytest.approx(c_cr, rel=1e-14)


def test_sweep_matches_single_responses() -> None:
    beam = paper_beam()
    speeds = np.array([12.0, 33.0, 71.0])
    sw = speed_sweep(beam, P, 2.0, speeds, x=18.0, t_after_exit=1.0)
    for i, c in enumerate(speeds):
        r = moving_load_response(beam, MovingLoad(P, 2.0, c), x=18.0, t_after_exit=1.0)
        for q in ("w", "v", "theta"):
            scale = abs(r.extremes[q].max.value) + abs(r.extremes[q].min.value)
            for k in ("max", "min"):
                # Different grids: agreement to the ~1e-6 ripple level (test_response.py).
                assert sw.extremes[q].of(k)[i] == pytest.approx(
                    r.extremes[q].of(k).value, abs=1e-6 * scale
                )


def test_peaks_of_a_parabola() -> None:
    x = np.linspace(0, 10, 11)
    y = -((x - 4.3) ** 2)
    peaks, warnings = _peaks(x, y, lambda c: -((c - 4.3) ** 2))
    assert len(peaks) == 1
    # Brent's search of the function itself, to its tolerance 1e-5 x 5 in speed.
    assert peaks[0]["speed"] == pytest.approx(4.3, abs=1e-4)
    assert peaks[0]["amplification"] == pytest.approx(0.0, abs=1e-8)
    assert peaks[0]["grid_amplification"] == pytest.approx(-0.09, abs=1e-12)
    assert len(warnings) == 1  # the grid misses the peak by 0.09


def test_bad_speeds() -> None:
    with pytest.raises(InputError):
        speed_sweep(paper_beam(), P, 1.0, [10.0, 0.0])
    with pytest.raises(InputError):
        speed_sweep(paper_beam(), P, 1.0, [])
