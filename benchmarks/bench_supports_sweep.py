"""Timing of the speed sweep on the exact modes of a three-span beam against the fork sine sweep.

Workload: :func:`ftvib.forced.supported.supported_speed_sweep` of 1000 speeds, 5-100 m/s,
P = 1500 kp, e = 1 m, 32 modes (32 vertical and 64 coupled exact modes), the paper's section
on three spans of 15 + 20 + 15 m with forks, section at midspan; warm: the kernels generated
and the modes computed (one untimed call first; the modes, about 1.3 s CPU, are cached in the
process).  Goal: under 2 s.

Baseline, in the same run: the paper's fork-supported 50 m span through today's sine series
(:func:`ftvib.forced.speed_sweep.speed_sweep`, the same speeds, load and 32 half-wave
numbers), the same work on sine modes whose Duhamel integrals are one kernel call.

Both are timed in CPU (user + sys of this process) and wall seconds, best of the repeats.
BLAS threads are limited to one (``OPENBLAS_NUM_THREADS=1``): on a shared two-core machine
OpenBLAS's own threads made the small dense algebra of the exact modes 70 times slower.

Writes ``benchmarks/results/supports_sweep.json``.  Run with
``python benchmarks/bench_supports_sweep.py``.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse  # noqa: E402
from dataclasses import replace  # noqa: E402
from typing import Any  # noqa: E402

import numpy as np  # noqa: E402
from _results import cpu_wall_best_of, row, show, write_result  # noqa: E402

from ftvib.forced.speed_sweep import speed_sweep  # noqa: E402
from ftvib.forced.supported import Options, supported_series, supported_speed_sweep  # noqa: E402
from ftvib.model.beam import paper_beam  # noqa: E402
from ftvib.model.supports import Supports  # noqa: E402
from ftvib.model.units import KP  # noqa: E402

SPEEDS = np.linspace(5.0, 100.0, 1000)
SUPPORTS = Supports("fork", "fork", (15.0, 20.0, 15.0))
MODES = 32
REPEAT = 2


def rows(result: dict[str, Any]) -> list[dict[str, Any]]:
    """The README row of a result: the three-span sweep against the fork sine sweep."""
    ours, base = result["ftvib"], result["baseline"]
    return [
        row(
            "supports-sweep",
            cpu_s=ours["cpu_seconds"],
            wall_s=ours["wall_seconds"],
            baseline="the fork sine sweep of the same size (one span)",
            baseline_cpu_s=base["cpu_seconds"],
            baseline_wall_s=base["wall_seconds"],
            repeats=result["repeat"],
            statistic="best",
        )
    ]


def main(argv: list[str] | None = None) -> dict:
    """Run the benchmark and write ``benchmarks/results/supports_sweep.json``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=REPEAT)
    args = parser.parse_args(argv)
    beam = replace(paper_beam(), span=SUPPORTS.length, exact={})
    P = 1500.0 * KP
    supported_series(beam, SUPPORTS, MODES, SUPPORTS.length / 2)  # the modes, cached

    def ours() -> object:
        return supported_speed_sweep(beam, SUPPORTS, (P, 1.0), SPEEDS, Options(modes=MODES))

    def baseline() -> object:
        return speed_sweep(paper_beam(), P, 1.0, SPEEDS, modes=MODES)

    ours()
    baseline()
    cpu, wall, sweep = cpu_wall_best_of(ours, args.repeat)
    base_cpu, base_wall, _ = cpu_wall_best_of(baseline, args.repeat)
    result: dict[str, Any] = {
        "case": "speed sweep, 1000 speeds 5-100 m/s, 32 modes, three spans 15+20+15 m, warm",
        "goal_cpu_seconds": 2.0,
        "repeat": args.repeat,
        "ftvib": {"cpu_seconds": cpu, "wall_seconds": wall},
        "baseline": {"cpu_seconds": base_cpu, "wall_seconds": base_wall},
        "peaks": {q: len(p) for q, p in sweep.peaks.items()},  # type: ignore[attr-defined]
    }
    timing = "CPU (time.process_time) and wall (time.perf_counter), best of the repeats"
    return write_result("supports_sweep", result, timing, rows=rows(result))


if __name__ == "__main__":
    show(main())
