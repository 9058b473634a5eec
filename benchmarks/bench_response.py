"""Timing of the closed-form moving-load response against a direct ODE integration.

Two workloads, both with the defaults (32 half-wave numbers, automatic time grid, passage
only, midspan), warm (kernels generated and imported, one untimed call first):

* Table 1: :func:`ftvib.paper.table1.compute_table1`, the 18 load cases (target < 0.5 s);
* a sweep of 1000 speeds, 5-100 m/s, P = 1500 kp, e = 1 m,
  :func:`ftvib.forced.speed_sweep.speed_sweep` (target < 2 s).

Baseline: the same modal equations (18), ``I'' + omega^2 I = omega sin(Omega t)`` for every
mode of the series kept at midspan (16 vertical + 32 coupled for N = 32), integrated with
``scipy.integrate.solve_ivp`` (DOP853, rtol 1e-8, atol 1e-12; the fastest of DOP853, RK45,
LSODA and Radau in a trial on this problem, whose highest modal frequency is ~3e4 rad/s),
evaluated on the same time grid.  The integration is too slow to run in full, so it is run
for a few cases and its cost per second of simulated time is scaled to the total simulated
time of each workload (stated in the output as ``extrapolated``).  The baseline's extremes
are grid maxima (no refinement); its agreement with the closed form is reported as the
largest history difference relative to the range.

Writes ``benchmarks/results/response.json``.  Run with ``python benchmarks/bench_response.py``.
"""

from __future__ import annotations

import numpy as np
from _results import best_time, show, timed, write_result
from scipy.integrate import solve_ivp

from ftvib import MovingLoad, paper_beam
from ftvib.forced.response import auto_times, moving_load_response
from ftvib.forced.series import DEFAULT_MODES, modal_series
from ftvib.forced.speed_sweep import speed_sweep
from ftvib.model.units import KP
from ftvib.paper.table1 import compute_table1, printed_table1

REPEAT = 5
SWEEP = np.linspace(5.0, 100.0, 1000)
IVP_TABLE_CASES = (0, 10)  # rows of Table 1 integrated with solve_ivp (20 and 10 m/s)
IVP_SWEEP_SPEEDS = (50.0, 100.0)


def ivp_case(beam, load: MovingLoad) -> tuple[float, float, float]:
    """solve_ivp of the modal equations for one load: (seconds, simulated s, rel. difference)."""
    s = modal_series(beam, DEFAULT_MODES, beam.span / 2)
    k = np.concatenate([s.k_w, s.k_c])
    om = np.concatenate([s.omega_w, s.omega_c])
    M = k.size
    t_e = beam.span / load.speed
    t_eval = np.linspace(0.0, t_e, auto_times(s, t_e))

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        return np.concatenate([y[M:], om * np.sin(k * load.speed * t) - om**2 * y[:M]])

    sol, seconds = timed(
        lambda: solve_ivp(
            rhs, (0.0, t_e), np.zeros(2 * M), t_eval=t_eval, method="DOP853", rtol=1e-8, atol=1e-12
        )
    )
    ref = moving_load_response(beam, load, n_times=t_eval.size)
    hist = {
        "w": load.P * s.a_w @ sol.y[: s.k_w.size],
        "v": load.e * load.P * s.a_v @ sol.y[s.k_w.size : M],
        "theta": load.e * load.P * s.a_theta @ sol.y[s.k_w.size : M],
    }
    diff = max(
        float(np.max(np.abs(hist[q] - getattr(ref, q))) / np.ptp(getattr(ref, q))) for q in hist
    )
    return seconds, t_e, diff


def main() -> dict:
    """Run the benchmark and write ``benchmarks/results/response.json``."""
    beam = paper_beam()
    P = 1500.0 * KP
    t_table = best_time(lambda: compute_table1(beam), REPEAT)
    t_sweep = best_time(lambda: speed_sweep(beam, P, 1.0, SWEEP), repeat=3)

    rows = printed_table1()
    table_sim = float(sum(beam.span / r.speed for r in rows))
    sweep_sim = float(np.sum(beam.span / SWEEP))
    ivp_runs = []
    for i in IVP_TABLE_CASES:
        r = rows[i]
        ivp_runs.append((f"table1 row {i}", *ivp_case(beam, MovingLoad(r.P_kp * KP, r.e, r.speed))))
    for c in IVP_SWEEP_SPEEDS:
        ivp_runs.append((f"sweep speed {c:g} m/s", *ivp_case(beam, MovingLoad(P, 1.0, c))))
    rate = sum(x[1] for x in ivp_runs) / sum(x[2] for x in ivp_runs)  # CPU s per simulated s
    ivp_table = rate * table_sim
    ivp_sweep = rate * sweep_sim
    result = {
        "table1": {
            "cases": len(rows),
            "seconds": t_table,
            "target_seconds": 0.5,
            "solve_ivp_seconds": ivp_table,
            "speedup_vs_solve_ivp": ivp_table / t_table,
        },
        "speed_sweep": {
            "speeds": int(SWEEP.size),
            "range_m_s": [float(SWEEP[0]), float(SWEEP[-1])],
            "seconds": t_sweep,
            "target_seconds": 2.0,
            "solve_ivp_seconds": ivp_sweep,
            "speedup_vs_solve_ivp": ivp_sweep / t_sweep,
        },
        "solve_ivp": {
            "method": "DOP853, rtol 1e-8, atol 1e-12",
            "extrapolated": True,
            "note": "measured on the runs below; seconds per simulated second times the "
            "workload's total simulated time (sum of l / c)",
            "seconds_per_simulated_second": rate,
            "runs": [
                {"case": name, "seconds": sec, "simulated_s": sim, "max_history_difference": d}
                for name, sec, sim, d in ivp_runs
            ],
        },
        "modes": DEFAULT_MODES,
        "repeat": REPEAT,
    }
    return write_result("response", result)


if __name__ == "__main__":
    show(main())
