"""The modal closed form (:mod:`ftvib.forced.response`) against the finite-element model (:mod:`ftvib.checks.beam_fe`).

An independent second method -- Hermite-cubic thin-walled beam elements for
``w``, ``v`` and ``theta`` with warping and consistent mass, integrated with Newmark's
average-acceleration method (Newmark, *J. Eng. Mech. Div. ASCE* 85 (1959) 67-94) -- must agree
with the closed form on the paper's cases within 1 % on the extremes, more closely as the
mesh and the time step are refined.  The FE model uses no modal expansion, sine series or
Duhamel integral; the two share only the beam and load data.

Coverage: all 18 load cases of Table 1 (passage extremes, 40 elements, 2000 steps per
passage); convergence of the whole history under simultaneous mesh and step refinement; the
free vibration after the load has left.
"""

from __future__ import annotations

import numpy as np
import pytest

from ftvib.forced.response import moving_load_response
from ftvib.model.beam import MovingLoad, paper_beam
from ftvib.model.units import KP
from ftvib.paper.table1 import compute_table1

fem = pytest.importorskip("ftvib.checks.beam_fe")


def test_table1_cases_agree_within_one_percent() -> None:
    beam = paper_beam()
    worst = 0.0
    for r in compute_table1(beam):
        f = fem.fem_extremes(beam, MovingLoad(r.P_kp * KP, r.e, r.speed), 40, 2000)
        for q, key in (("w", "max_w"), ("v", "min_v"), ("theta", "max_theta")):
            dev = abs(f[key] / r.computed[q] - 1)
            worst = max(worst, dev)
            # The acceptance criterion of the FE check.  (Measured: below 1e-4 for every case.)
            assert dev < 0.01, (r.P_kp, r.e, r.speed, q, dev)
    # The FE discretisation error at this resolution is ~1e-4 (see the convergence test);
    # 1e-3 is a tenfold margin that still catches a wrong amplitude or frequency.
    assert worst < 1e-3


def test_history_converges_with_mesh_and_step() -> None:
    beam = paper_beam()
    load = MovingLoad(1500 * KP, 1.0, 25.0)
    errors = []
    for n_el, steps in ((5, 250), (10, 500), (20, 1000), (40, 2000)):
        f = fem.fem_response(beam, load, n_elements=n_el, steps_per_pass=steps)
        # Same sample times: t_k = k l / (c steps).
        r = moving_load_response(beam, load, n_times=steps + 1)
        errors.append(
            max(
                np.max(np.abs(getattr(f, q) - getattr(r, q))) / np.max(np.abs(getattr(r, q)))
                for q in ("w", "v", "theta")
            )
        )
    # Newmark is second order in the step and cubic Hermite elements converge fast; the
    # combined error falls by more than 1.5 per halving (measured ~2-3).
    assert all(b < a / 1.5 for a, b in zip(errors, errors[1:], strict=False)), errors
    assert errors[-1] < 5e-4


def test_free_vibration_after_exit() -> None:
    beam = paper_beam()
    load = MovingLoad(50000 * KP, 2.0, 20.0)
    after = 2.0
    f = fem.fem_response(beam, load, n_elements=40, steps_per_pass=2000, t_after_exit=after)
    r = moving_load_response(beam, load, t_after_exit=after)
    free = f.t > beam.span / load.speed
    for q in ("w", "v", "theta"):
        scale = max(abs(r.extremes[q].max.value), abs(r.extremes[q].min.value))
        fq = getattr(f, q)[free]
        # Closed-form free phase on a ~1e-4 accurate FE history: 1 % of the range.
        rq = r.t > beam.span / load.speed
        assert np.max(fq) == pytest.approx(np.max(getattr(r, q)[rq]), abs=0.01 * scale)
        assert np.min(fq) == pytest.approx(np.min(getattr(r, q)[rq]), abs=0.01 * scale)
