"""Timing of the finite-element/Newmark moving-load check (:func:`ftvib.checks.beam_fe.fem_response`).

The paper's case: ``paper_beam()``, P = 1500 kp, e = 1 m, c = 20 m/s (Table 1, first row),
at the default resolution (40 elements, 2000 steps per pass) and at twice the mesh and step
count.  Cost per step is one dense matrix-vector product with the ``(n, n)`` matrix
``(K + 4 M / dt^2)^-1 M`` per block, so doubling both costs between 2 times (Python loop
overhead per step dominates, small meshes) and 2 x 4 = 8 times (the matrix-vector product
dominates, large meshes).

Writes ``benchmarks/results/fem.json``: best-of-``repeat`` wall times, their ratio, and the
extremes at both resolutions.  Run with ``python benchmarks/bench_fem.py``.
"""

from __future__ import annotations

import numpy as np
from _results import best_of, show, write_result

from ftvib import MovingLoad, paper_beam
from ftvib.checks.beam_fe import fem_response
from ftvib.model.units import KP

RESOLUTIONS = ((40, 2000), (80, 4000))
REPEAT = 5


def time_case(n_elements: int, steps: int, repeat: int = REPEAT) -> tuple[float, dict]:
    """Best wall time of ``repeat`` runs and the midspan extremes."""
    beam = paper_beam()
    load = MovingLoad(1500.0 * KP, 1.0, 20.0)
    best, res = best_of(
        lambda: fem_response(beam, load, n_elements=n_elements, steps_per_pass=steps), repeat
    )
    extremes = {
        "max_w": float(np.max(res.w)),
        "min_v": float(np.min(res.v)),
        "max_theta": float(np.max(res.theta)),
    }
    return best, extremes


def main() -> dict:
    """Run the benchmark and write ``benchmarks/results/fem.json``."""
    runs = []
    for n, s in RESOLUTIONS:
        seconds, extremes = time_case(n, s)
        runs.append(
            {"n_elements": n, "steps_per_pass": s, "seconds": seconds, "extremes": extremes}
        )
    result = {
        "case": "paper_beam, P = 1500 kp, e = 1 m, c = 20 m/s, midspan",
        "runs": runs,
        "time_ratio": runs[1]["seconds"] / runs[0]["seconds"],
        "repeat": REPEAT,
    }
    return write_result("fem", result)


if __name__ == "__main__":
    show(main())
