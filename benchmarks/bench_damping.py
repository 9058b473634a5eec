"""Timing of the damped closed form against the undamped one, in the same process.

Workload: :func:`ftvib.forced.speed_sweep.speed_sweep` of the paper's bridge over 1000 speeds,
5-100 m/s, P = 1500 kp, e = 1 m, 32 half-wave numbers, midspan, passage only (the workload of
``bench_response.py``) and the same with 2 s of free vibration after the exit; each undamped
(the paper's model, kernels ``duhamel*``) and with one ratio of 2 % for every mode (kernels
``duhamel_damped*``, complex-free real form with ``tanh``/``exp``), and with Rayleigh
damping of 2 % at 1 Hz and 5 Hz, which makes the upper modes heavily damped or overdamped
(kernels ``duhamel_heavy*`` for ``zeta >= 1/2``, steady state plus free response).  Warm: kernels generated
and imported, one untimed call first, best of ``REPEAT``.  Also records how much the damping
changes the largest amplification of ``w`` (a sanity figure, not a timing).

Writes ``benchmarks/results/damping.json``.  Run with ``python benchmarks/bench_damping.py``.
"""

from __future__ import annotations

import numpy as np
from _results import best_time, show, write_result

from ftvib import paper_beam
from ftvib.forced.damping import Damping
from ftvib.forced.speed_sweep import speed_sweep
from ftvib.model.units import KP

REPEAT = 3
SWEEP = np.linspace(5.0, 100.0, 1000)
RATIO = 0.02


def main() -> dict:
    """Run the benchmark and write ``benchmarks/results/damping.json``."""
    beam = paper_beam()
    P, e = 1500 * KP, 1.0
    damping = Damping(ratio=RATIO)
    rayleigh = Damping(rayleigh=((2 * np.pi, RATIO), (10 * np.pi, RATIO)))
    result: dict = {"speeds": SWEEP.size, "range_m_s": [5.0, 100.0], "ratio": RATIO, "modes": 32}
    for label, after in (("passage", 0.0), ("passage_and_2s_free", 2.0)):

        def run(d: Damping | None, after: float = after) -> object:
            return speed_sweep(beam, P, e, SWEEP, t_after_exit=after, damping=d)

        undamped = best_time(lambda: run(None), REPEAT)
        damped = best_time(lambda: run(damping), REPEAT)
        with_rayleigh = best_time(lambda: run(rayleigh), REPEAT)
        a0 = np.max(run(None).amplification["w"])  # type: ignore[attr-defined]
        a1 = np.max(run(damping).amplification["w"])  # type: ignore[attr-defined]
        result[label] = {
            "undamped_seconds": undamped,
            "damped_seconds": damped,
            "damped_over_undamped": damped / undamped,
            "rayleigh_seconds": with_rayleigh,
            "rayleigh_over_undamped": with_rayleigh / undamped,
            "max_amplification_w_undamped": float(a0),
            "max_amplification_w_damped": float(a1),
        }
    from ftvib.free.sine_modes import coupled_modes, vertical_omegas

    zc = rayleigh.coupled_ratios(coupled_modes(beam, 32).omega)
    zw = rayleigh.vertical_ratios(vertical_omegas(beam, 32))
    result["rayleigh"] = {
        "pairs_hz_ratio": [[1.0, RATIO], [5.0, RATIO]],
        "modes_heavy_zeta_ge_0.5": int(np.sum(zc >= 0.5) + np.sum(zw >= 0.5)),
        "modes_overdamped_zeta_gt_1": int(np.sum(zc > 1) + np.sum(zw > 1)),
        "modes_total": int(zc.size + zw.size),
        "max_ratio": float(max(zc.max(), zw.max())),
    }
    return write_result("damping", result)


if __name__ == "__main__":
    show(main())
