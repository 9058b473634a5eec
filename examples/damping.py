"""Damping and the resonance of a moving force on a plain beam
===========================================================

The moving force of ``moving_force_plain_beam.py`` (Fryba 1972, Ch. 1) with viscous modal
damping ``zeta`` in every mode (Chopra, *Dynamics of Structures*, 2012, Ch. 4, chapter-level; the damped
closed form of :mod:`ftvib.derivation.damped`).

Result shown:

* the largest midspan amplification over the speed falls from 1.732 (undamped) to 1.682 at
  ``zeta = 2 %`` and 1.613 at ``zeta = 5 %``; at the resonant speed ``alpha = 1`` from
  ``48 / pi^3 = 1.548`` to 1.501 and 1.434.  One passage never builds up a large resonance,
  so damping changes the peak by a few per cent only;
* after the force has left, the free vibration decays as ``exp(-zeta omega_1 t)``: ten
  periods later its amplitude is ``exp(-20 pi zeta) = 0.285`` of what it was at 2 %,
  while the undamped beam keeps ringing (ratio 1).
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from ftvib.forced.damping import Damping
from ftvib.forced.response import moving_load_response
from ftvib.forced.speed_sweep import speed_sweep
from ftvib.free.sine_modes import vertical_omegas
from ftvib.model.beam import MovingLoad

try:  # run as a script: examples/ is on sys.path
    from moving_force_plain_beam import BEAM, P
except ImportError:  # imported by file path (tests/example_tools.py): examples/ not on sys.path
    import importlib.util
    from pathlib import Path

    _spec = importlib.util.spec_from_file_location(
        "moving_force_plain_beam", Path(__file__).with_name("moving_force_plain_beam.py")
    )
    assert _spec is not None and _spec.loader is not None
    _mod = importlib.util.module_from_spec(_spec)
    _spec.loader.exec_module(_mod)
    BEAM, P = _mod.BEAM, _mod.P

RATIOS = (0.0, 0.02, 0.05)


def _free_decay(zeta: float, periods: int = 10) -> float:
    """Amplitude of the midspan free vibration ``periods`` periods after exit, over at exit."""
    omega_1 = float(vertical_omegas(BEAM, 1)[0])
    c = 0.5 * omega_1 * BEAM.span / math.pi
    T = 2 * math.pi / omega_1
    r = moving_load_response(
        BEAM,
        MovingLoad(P, 0.0, c),
        modes=1,  # the first mode alone: its envelope is exactly exponential
        t_after_exit=(periods + 1) * T,
        damping=Damping(ratio=zeta),
    )
    free = r.t > BEAM.span / c
    t, w = r.t[free], r.w[free]
    first = np.abs(w[t <= t[0] + T]).max()
    last = np.abs(w[t >= t[0] + periods * T]).max()
    return float(last / first)


def main() -> dict[str, float]:
    """Peak and resonant amplification per ratio, and the free-vibration decay."""
    omega_1 = float(vertical_omegas(BEAM, 1)[0])
    c_cr = omega_1 * BEAM.span / math.pi
    alpha = np.linspace(0.5, 0.75, 51)
    out: dict[str, float] = {}
    for zeta in RATIOS:
        d = Damping(ratio=zeta)
        sweep = speed_sweep(BEAM, P, 0.0, alpha * c_cr, damping=d)
        out[f"max_daf_zeta_{zeta:g}"] = float(np.max(sweep.amplification["w"]))
        res = speed_sweep(BEAM, P, 0.0, np.array([c_cr]), damping=d)
        out[f"daf_alpha_1_zeta_{zeta:g}"] = float(res.amplification["w"][0])
    out["free_decay_10_periods_zeta_0"] = _free_decay(0.0)
    out["free_decay_10_periods_zeta_0.02"] = _free_decay(0.02)
    out["free_decay_expected_zeta_0.02"] = math.exp(-20 * math.pi * 0.02 / math.sqrt(1 - 0.02**2))
    return out


def figure() -> Figure:
    """Draw the amplification against the speed parameter for each damping ratio."""
    c_cr = float(vertical_omegas(BEAM, 1)[0]) * BEAM.span / math.pi
    alpha = np.linspace(0.05, 1.5, 59)
    fig, ax = plt.subplots(layout="constrained")
    for zeta in RATIOS:
        sweep = speed_sweep(BEAM, P, 0.0, alpha * c_cr, damping=Damping(ratio=zeta))
        ax.plot(alpha, sweep.amplification["w"], label=f"damping ratio {zeta:g}")
    ax.set_xlabel("speed parameter alpha = c / c_cr")
    ax.set_ylabel("dynamic amplification of w at midspan")
    ax.legend()
    return fig


if __name__ == "__main__":
    for key, value in main().items():
        print(f"{key}: {value:.4f}")
    figure()
    plt.show()
