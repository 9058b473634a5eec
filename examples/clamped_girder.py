"""The paper's girder clamped: exact frequencies against the fork girder, and its modes
====================================================================================

The 50 m girder of the paper (Michaltsos, Sarantithou & Sophianopoulos 2005, Sec. 3.1) on
three kinds of end support: the paper's forks, clamped-fork (``clamped_girder.toml``) and
clamped-clamped, each solved exactly (certified roots of the dynamic stiffness,
:mod:`ftvib.free.supports`) with no sine mode.

Result shown:

* the vertical bending frequencies are Euler-Bernoulli's, ``omega = (beta l)^2 / l^2
  sqrt(E Jy / m)``: the first ``beta l`` is ``pi`` on forks, 3.926602 clamped-fork and
  4.730041 clamped-clamped (Blevins, *Formulas for Natural Frequency and Mode Shape*, 1979,
  Table 8-1), so clamping one end raises the first frequency by ``(3.926602 / pi)^2 =
  1.562`` and both ends by ``(4.730041 / pi)^2 = 2.267``;
* the lowest lateral-torsional frequency rises by nearly the same factors (1.560 and
  2.262): its mode is mostly lateral bending of the shear centre, and a clamp fixes ``v'``
  and the warping ``theta'`` together;
* the exact first mode of the clamped-fork girder (a null vector of the dynamic stiffness)
  leaves the clamp with zero slope and reaches the fork with a slope but zero curvature
  (the natural condition: no bending moment), to rounding (below 1e-9 of ``peak / l``).
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from ftvib.free.supports.modes import supported_modes
from ftvib.free.supports.roots import certified_frequencies
from ftvib.model.beam import paper_beam
from ftvib.model.supports import Supports

BEAM = paper_beam()
#: The supports compared: the paper's, clamped-fork and clamped-clamped, on its 50 m span.
CASES: dict[str, Supports] = {
    "fork-fork": Supports("fork", "fork", (BEAM.span,)),
    "clamped-fork": Supports("clamped", "fork", (BEAM.span,)),
    "clamped-clamped": Supports("clamped", "clamped", (BEAM.span,)),
}
COUNT = 4


def beta_l(omega: float) -> float:
    """Return Euler-Bernoulli's ``beta l = l (omega^2 m / (E Jy))^(1/4)`` of a vertical frequency."""
    return BEAM.span * (omega**2 * BEAM.m / (BEAM.E * BEAM.Jy)) ** 0.25


def main() -> dict[str, float]:
    """First ``beta l`` of each case, and the ratios of the first frequencies to the fork girder's."""
    out: dict[str, float] = {}
    first: dict[str, dict[str, float]] = {}
    for name, sup in CASES.items():
        first[name] = {
            block: certified_frequencies(BEAM, sup, block, 1)[0].omega
            for block in ("vertical", "coupled")
        }
        out[f"beta_l_{name}"] = beta_l(first[name]["vertical"])
    for name in ("clamped-fork", "clamped-clamped"):
        for block in ("vertical", "coupled"):
            out[f"ratio_{block}_{name}"] = first[name][block] / first["fork-fork"][block]
    mode = supported_modes(BEAM, CASES["clamped-fork"], 1, "vertical")[0]
    peak = float(np.max(np.abs(mode.shape(np.linspace(0, BEAM.span, 201))[0])))
    # the clamp fixes w and w'; the fork fixes w and frees w' (natural: E Jy w'' = 0)
    out["clamp_slope"] = abs(float(mode.derivative(0.0, 1)[0])) * BEAM.span / peak
    out["fork_slope"] = abs(float(mode.derivative(BEAM.span, 1)[0])) * BEAM.span / peak
    out["fork_curvature"] = abs(float(mode.derivative(BEAM.span, 2)[0])) * BEAM.span**2 / peak
    return out


def figure() -> Figure:
    """Draw the first four vertical and coupled modes of the clamped-fork girder."""
    sup = CASES["clamped-fork"]
    x = np.linspace(0.0, BEAM.span, 401)
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, layout="constrained")
    for mode in supported_modes(BEAM, sup, COUNT, "vertical"):
        w = mode.shape(x)[0]
        top.plot(x, w / np.max(np.abs(w)), label=f"omega = {mode.omega:.3f} rad/s")
    for mode in supported_modes(BEAM, sup, COUNT, "coupled"):
        theta = mode.shape(x)[2]
        bottom.plot(x, theta / np.max(np.abs(theta)), label=f"omega = {mode.omega:.3f} rad/s")
    top.set_ylabel("w / max |w|")
    bottom.set_ylabel("theta / max |theta|")
    bottom.set_xlabel("x (m): clamped at 0, fork at 50 m")
    top.legend(fontsize="small")
    bottom.legend(fontsize="small")
    return fig


if __name__ == "__main__":
    for key, value in main().items():
        print(f"{key}: {value:.6f}")
    print(
        f"(Blevins: 3.926602, 4.730041; (beta l / pi)^2: {(3.926602 / math.pi) ** 2:.4f}, "
        f"{(4.730041 / math.pi) ** 2:.4f})"
    )
    figure()
    plt.show()
