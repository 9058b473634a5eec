"""Timing of the convoy response against the single-load response, in the same process.

Workloads on the paper's bridge, midspan, 32 half-wave numbers, automatic time grid,
passage only, warm (kernels generated; one untimed call first), best of ``REPEAT``:

* baseline: :func:`ftvib.forced.response.moving_load_response`, one 145 kN axle at e = 1 m, 20 m/s;
* :func:`ftvib.loads.response.convoy_response` for 1 axle (the overhead of the convoy
  code), the LRFD design tandem (2 axles), the HL-93 truck (3) and two HL-93 trucks 15 m
  apart (6 axles), at 20 m/s; ratio to the baseline;
* a speed sweep of the 6-axle convoy, 100 speeds 5-50 m/s
  (:func:`ftvib.loads.speed_sweep.convoy_speed_sweep`), against the single-load sweep
  (:func:`ftvib.forced.speed_sweep.speed_sweep`) over the same speeds.

The convoy's cost grows with the number of (distinct-offset) axles and with the length of
its passage, ``(l + L) / c`` against ``l / c``.  Writes ``benchmarks/results/convoy.json``.
Run with ``python benchmarks/bench_convoy.py``.
"""

from __future__ import annotations

import numpy as np
from _results import best_time, show, write_result

from ftvib import MovingLoad, paper_beam
from ftvib.forced.response import moving_load_response
from ftvib.forced.series import DEFAULT_MODES
from ftvib.forced.speed_sweep import speed_sweep
from ftvib.input.loads import packaged_presets
from ftvib.loads.axles import Axle, AxleGroup, Convoy
from ftvib.loads.response import convoy_response
from ftvib.loads.speed_sweep import convoy_speed_sweep

REPEAT = 5
SPEED = 20.0
SWEEP = np.linspace(5.0, 50.0, 100)


def convoys() -> dict[str, Convoy]:
    """The timed convoys, by label."""
    p = packaged_presets()

    def of(name: str, offset: float = 0.0) -> AxleGroup:
        return AxleGroup(name, tuple(Axle(a.P, 1.0, a.offset) for a in p[name].axles), offset)

    truck = of("hl93-truck")
    second = of("hl93-truck", truck.length + 15.0)
    return {
        "1 axle": Convoy.from_axles([Axle(145e3, 1.0, 0.0)]),
        "tandem (2 axles)": Convoy((of("tandem"),)),
        "HL-93 truck (3 axles)": Convoy((truck,)),
        "two HL-93 trucks (6 axles)": Convoy((truck, second)),
    }


def main() -> dict:
    """Run the benchmark and write ``benchmarks/results/convoy.json``."""
    beam = paper_beam()
    load = MovingLoad(P=145e3, e=1.0, speed=SPEED)
    t_single = best_time(lambda: moving_load_response(beam, load), REPEAT)
    runs = []
    for label, cv in convoys().items():
        sec = best_time(lambda cv=cv: convoy_response(beam, cv, speed=SPEED), REPEAT)
        runs.append(
            {
                "convoy": label,
                "axles": len(cv.axles),
                "length_m": cv.length,
                "passage_ratio": (beam.span + cv.length) / beam.span,
                "seconds": sec,
                "ratio_to_single_load": sec / t_single,
            }
        )
    six = convoys()["two HL-93 trucks (6 axles)"]
    t_sweep = best_time(lambda: convoy_speed_sweep(beam, six, SWEEP), repeat=3)
    t_sweep_single = best_time(lambda: speed_sweep(beam, 145e3, 1.0, SWEEP), repeat=3)
    result = {
        "single_load": {"case": "145 kN, e = 1 m, 20 m/s", "seconds": t_single},
        "convoy_response": runs,
        "speed_sweep_6_axles": {
            "speeds": int(SWEEP.size),
            "range_m_s": [float(SWEEP[0]), float(SWEEP[-1])],
            "seconds": t_sweep,
            "single_load_sweep_seconds": t_sweep_single,
            "ratio_to_single_load_sweep": t_sweep / t_sweep_single,
        },
        "modes": DEFAULT_MODES,
        "repeat": REPEAT,
    }
    return write_result("convoy", result)


if __name__ == "__main__":
    show(main())
