"""A convoy on the paper's bridge: two lanes cancel torsion, a train of axles resonates
====================================================================================

Two results of the superposition of the paper's single-load solution (Eqs. 17-19):

1. **Two lanes.**  Two Eurocode LM1 tandems (2 x 300 kN at 1.2 m, EN 1991-2, 4.3.2)
   side by side at ``e = +2 m`` and ``e = -2 m`` cross the 50 m bridge at 20 m/s.  Their
   torques cancel: the midspan rotation and lateral deflection are exactly zero, and ``w``
   is exactly twice that of one tandem (60.2 mm instead of 30.1 mm).  One tandem alone at
   ``e = 2 m`` twists the section by 17.7 mrad.
2. **Resonance of a train.**  Eight equal 100 kN axles at ``d = 10 m``: at
   ``c = omega_1 d / (2 pi)`` = 9.56 m/s (``omega_1`` = 6.01 rad/s, the first vertical
   mode) each axle adds its free vibration in phase (the resonance of a train of Yang, Yau &
   Hsu, Eng. Struct. 19 (1997) 936-944, pages not checked; also Xia et al., J. Eng. Mech.
   ASCE 2014), so the vibration left after the train is 8 times that of one axle
   (to 0.1 %); at 1.1 times that speed it is only 2.7 times.
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from ftvib import paper_beam
from ftvib.free.sine_modes import vertical_omegas
from ftvib.input.loads import packaged_presets
from ftvib.loads.axles import Axle, Convoy, train
from ftvib.loads.response import convoy_response


def _free_amplitude(beam, convoy: Convoy, c: float) -> float:  # noqa: ANN001
    """Largest ``|w|`` at midspan in 3 s of free vibration after the last axle left."""
    r = convoy_response(beam, convoy, speed=c, t_after_exit=3.0)
    return float(np.max(np.abs(r.w[r.phase == "free"])))


def main() -> dict[str, float]:
    """Compute both results; return the numbers quoted in the docstring (SI units)."""
    beam = paper_beam()
    tandem = packaged_presets()["lm1-tandem"].axles
    lanes = Convoy.from_axles([Axle(a.P, s * 2.0, a.offset) for s in (1, -1) for a in tandem])
    one = Convoy.from_axles([Axle(a.P, 2.0, a.offset) for a in tandem])
    r2 = convoy_response(beam, lanes, speed=20.0)
    r1 = convoy_response(beam, one, speed=20.0)

    omega_1 = float(vertical_omegas(beam, 1)[0])
    d = 10.0
    c_res = omega_1 * d / (2 * math.pi)
    single = _free_amplitude(beam, train(1, 1e5, d), c_res)
    build_up = _free_amplitude(beam, train(8, 1e5, d), c_res) / single
    off = _free_amplitude(beam, train(8, 1e5, d), 1.1 * c_res) / _free_amplitude(
        beam, train(1, 1e5, d), 1.1 * c_res
    )
    return {
        "two_lanes_max_w": r2.extremes["w"].max.value,
        "one_tandem_max_w": r1.extremes["w"].max.value,
        "two_lanes_max_abs_theta": float(np.max(np.abs(r2.theta))),
        "two_lanes_max_abs_v": float(np.max(np.abs(r2.v))),
        "one_tandem_max_theta": r1.extremes["theta"].max.value,
        "omega_1": omega_1,
        "resonant_speed": c_res,
        "build_up_8_axles": build_up,
        "build_up_off_resonance": off,
    }


def figure() -> Figure:
    """Draw the midspan ``w`` and ``theta`` of one LM1 tandem and of two in opposite lanes."""
    beam = paper_beam()
    tandem = packaged_presets()["lm1-tandem"].axles
    cases = {
        "one tandem, e = 2 m": Convoy.from_axles([Axle(a.P, 2.0, a.offset) for a in tandem]),
        "two tandems, e = +2 m and -2 m": Convoy.from_axles(
            [Axle(a.P, s * 2.0, a.offset) for s in (1, -1) for a in tandem]
        ),
    }
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, layout="constrained")
    for label, convoy in cases.items():
        r = convoy_response(beam, convoy, speed=20.0)
        top.plot(r.t, r.w, label=label)
        bottom.plot(r.t, r.theta, label=label)
    top.set_ylabel("w [m]")
    bottom.set_ylabel("theta [rad]")
    bottom.set_xlabel("t [s]")
    top.legend()
    return fig


if __name__ == "__main__":
    for key, value in main().items():
        print(f"{key:>26} = {value:.6g}")
    figure()
    plt.show()
