"""Time and accuracy of the sprung-mass integration against the moving-force closed form.

Workload: the paper's bridge, midspan, speed 20 m/s, e = 1 m, passage only.  In the limit
case the vehicle has ``Mv / (m l) = 1e-12`` (body frequency 24 rad/s; the interaction is
then 1e-12 relative), so the difference from the closed form
(:func:`ftvib.forced.response.moving_load_response` with ``P = Mv g``, the same modes and time
grid) is the integrator's error.  For each method, number of half-wave numbers ``N`` and
``rtol`` (``atol = rtol`` relative to the component scales) the benchmark records the wall
time of :func:`ftvib.vehicle.integrate.vehicle_response`, the largest history difference
of ``w``, ``v``, ``theta`` relative to the closed form's peak, the relative error of the
largest extreme of each, and the number of right-hand-side evaluations.  The closed form's
time for the same ``N`` and grid is measured in the same process (best of 5, warm) as the
baseline; ``ratio`` = integration time / closed-form time.

A second block times a realistic vehicle (20 t body, 2 t unsprung mass, suspension
10 rad/s with 20 kN s/m) at the default tolerance for each ``N``, and a third gives the
truncation error of the closed form's extremes at ``N`` against ``N = 32`` (which is why
the default is ``N = 16``).

Writes ``benchmarks/results/vehicle.json``.  Run with ``python benchmarks/bench_vehicle.py``.
"""

from __future__ import annotations

import numpy as np
from _results import best_time, show, timed, write_result

from ftvib import MovingLoad, paper_beam
from ftvib.forced.response import moving_load_response
from ftvib.vehicle.integrate import DEFAULT_ATOL, DEFAULT_RTOL, vehicle_response
from ftvib.vehicle.model import SprungVehicle

RTOLS = (1e-4, 1e-6, 1e-8, 1e-10)
MODES = (4, 8, 16)
RADAU = ((8, 1e-6), (8, 1e-8))
REPEAT = 5
SPEED, ECC = 20.0, 1.0


def limit_case(beam, N: int, rtol: float, method: str) -> dict:
    """One integration of the negligible-mass vehicle and its errors."""
    Mv = 1e-12 * beam.m * beam.span
    veh = SprungVehicle(Mv=Mv, kv=Mv * 24.0**2, e=ECC, speed=SPEED)
    resp, seconds = timed(
        lambda: vehicle_response(beam, veh, modes=N, rtol=rtol, atol=rtol, method=method)
    )
    load = MovingLoad(P=veh.weight, e=ECC, speed=SPEED)
    cf = moving_load_response(beam, load, modes=N, n_times=resp.t.size)
    t_cf = best_time(lambda: moving_load_response(beam, load, modes=N, n_times=resp.t.size), REPEAT)
    hist, ext = {}, {}
    for q in ("w", "v", "theta"):
        a, b = getattr(resp, q), getattr(cf, q)
        hist[q] = float(np.max(np.abs(a - b)) / np.max(np.abs(b)))
        kind = "max" if cf.extremes[q].max.value >= -cf.extremes[q].min.value else "min"
        ext[q] = abs(resp.extremes[q].of(kind).value / cf.extremes[q].of(kind).value - 1)
    return {
        "method": method,
        "modes": N,
        "rtol": rtol,
        "atol": rtol,
        "seconds": seconds,
        "closed_form_seconds": t_cf,
        "ratio": seconds / t_cf,
        "nfev": resp.solver["nfev"],
        "max_history_difference": hist,
        "extreme_relative_error": ext,
        "samples": int(resp.t.size),
    }


def main() -> dict:
    """Run the benchmark and write ``benchmarks/results/vehicle.json``."""
    beam = paper_beam()
    moving_load_response(beam, MovingLoad(1.0, 1.0, SPEED), modes=4)  # kernels warm
    runs = [limit_case(beam, N, r, "DOP853") for N in MODES for r in RTOLS]
    runs += [limit_case(beam, N, r, "Radau") for N, r in RADAU]

    truck = SprungVehicle(Mv=20000.0, kv=20000.0 * 10.0**2, cv=2e4, mw=2000.0, e=2.0, speed=SPEED)
    realistic = []
    for N in MODES:
        resp, seconds = timed(lambda N=N: vehicle_response(beam, truck, modes=N))
        load = MovingLoad(P=truck.weight, e=truck.e, speed=SPEED)
        n_t = resp.t.size
        t_cf = best_time(
            lambda N=N, ld=load, n_t=n_t: moving_load_response(beam, ld, modes=N, n_times=n_t),
            REPEAT,
        )
        realistic.append(
            {
                "modes": N,
                "seconds": seconds,
                "closed_form_seconds": t_cf,
                "ratio": seconds / t_cf,
                "nfev": resp.solver["nfev"],
                "max_w": resp.extremes["w"].max.value,
                "min_v": resp.extremes["v"].min.value,
                "max_theta": resp.extremes["theta"].max.value,
            }
        )
    ref = moving_load_response(beam, MovingLoad(1.0, ECC, SPEED), modes=32)
    truncation = {}
    for N in MODES:
        r = moving_load_response(beam, MovingLoad(1.0, ECC, SPEED), modes=N)
        truncation[str(N)] = {
            q: abs(r.extremes[q].of(k).value / ref.extremes[q].of(k).value - 1)
            for q, k in (("w", "max"), ("v", "min"), ("theta", "max"))
        }
    result = {
        "case": {
            "beam": "paper_beam()",
            "section": "midspan",
            "speed_m_s": SPEED,
            "e_m": ECC,
            "limit_mass_ratio": 1e-12,
            "body_frequency_rad_s": 24.0,
        },
        "limit_runs": runs,
        "realistic_vehicle": {
            "vehicle": "Mv 20 t, kv 2000 kN/m, cv 20 kN s/m, mw 2 t, e 2 m",
            "rtol": DEFAULT_RTOL,
            "atol": DEFAULT_ATOL,
            "runs": realistic,
        },
        "closed_form_truncation_vs_32": truncation,
        "repeat_closed_form": REPEAT,
    }
    return write_result("vehicle", result)


if __name__ == "__main__":
    show(main())
