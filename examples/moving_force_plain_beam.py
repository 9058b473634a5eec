"""The classic moving force on a simply supported beam: dynamic amplification against speed
========================================================================================

A constant force ``P`` crosses a simply supported Euler-Bernoulli beam at constant speed ``c``
(Fryba, *Vibration of Solids and Structures under Moving Loads*, 1972, Ch. 1; Olsson, J. Sound
Vib. 145 (1991) 299-307).  With ``omega_1`` the first natural frequency, Fryba's speed
parameter is ``alpha = c / c_cr``, ``c_cr = omega_1 l / pi``, and the dynamic amplification
(Fryba's dynamic coefficient) is the largest midspan deflection during the passage over the
static one, ``P l^3 / (48 E Jy)``.  Only the vertical family of ftvib's model is loaded here
(eccentricity 0), which is exactly this beam.

Result shown (undamped, the teaching baseline):

* at ``alpha = 1`` the amplification is ``48 / pi^3 = 1.5481`` (the first term of Fryba's
  series at resonance dominates; all modes give 1.5481 too);
* the largest amplification over the speed is about 1.74: 1.7429 at ``alpha = 0.617`` with
  the first mode only (the value usually quoted, 1.743) and 1.7317 at ``alpha = 0.62`` with
  32 modes.  The peak lies near ``alpha = 0.6``, not at 0.5.
* as ``alpha -> 0`` the amplification tends to 1 (quasi-static crossing).

The value 1.743 is the one usually quoted for this problem, but it was not found in a source
checked here: Fryba's book (1st English ed., Noordhoff 1972; 3rd ed., Thomas Telford 1999)
and Olsson's paper could be seen only by title and introduction, so the test asserts the
numbers this code computes (one-term series 1.743 to 3 digits) rather than a transcription.
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from ftvib.forced.speed_sweep import speed_sweep
from ftvib.free.sine_modes import vertical_omegas
from ftvib.model.beam import Beam

#: A plain steel girder: 20 m span, E = 210 GPa, Jy = 0.01 m^4, 5 t/m (the lateral and
#: torsional data are placeholders; with e = 0 they are not loaded).
BEAM = Beam(
    span=20.0,
    E=2.1e11,
    G=8.1e10,
    Jy=0.01,
    Jz=0.002,
    Jd=1e-5,
    CM=1e-4,
    zM=0.1,
    m=5000.0,
    ThetaM=2000.0,
)
P = 100e3  # N (the amplification does not depend on it)


def amplification(alpha: np.ndarray, modes: int = 32) -> np.ndarray:
    """Midspan dynamic amplification of ``w`` during the passage at speed parameters ``alpha``."""
    c_cr = float(vertical_omegas(BEAM, 1)[0]) * BEAM.span / math.pi
    sweep = speed_sweep(BEAM, P, 0.0, np.asarray(alpha) * c_cr, modes=modes)
    return np.asarray(sweep.amplification["w"])


def _peak(modes: int) -> tuple[float, float]:
    alpha = np.linspace(0.55, 0.70, 151)
    a = amplification(alpha, modes)
    i = int(np.argmax(a))
    return float(a[i]), float(alpha[i])


def main() -> dict[str, float]:
    """The amplification at ``alpha = 1``, the peak (one mode and 32 modes) and the slow limit."""
    peak_1, alpha_1 = _peak(1)
    peak_32, alpha_32 = _peak(32)
    return {
        "daf_alpha_1": float(amplification(np.array([1.0]))[0]),
        "daf_alpha_1_expected": 48 / math.pi**3,
        "max_daf_one_mode": peak_1,
        "alpha_at_max_one_mode": alpha_1,
        "max_daf": peak_32,
        "alpha_at_max": alpha_32,
        "daf_alpha_0.02": float(amplification(np.array([0.02]))[0]),
    }


def figure() -> Figure:
    """Draw the midspan amplification against the speed parameter ``alpha``."""
    alpha = np.linspace(0.02, 1.5, 75)
    fig, ax = plt.subplots(layout="constrained")
    ax.plot(alpha, amplification(alpha), "-", label="32 modes")
    ax.plot(alpha, amplification(alpha, modes=1), "--", label="one mode")
    ax.set_xlabel("speed parameter alpha = c / c_cr")
    ax.set_ylabel("dynamic amplification of w at midspan")
    ax.legend()
    return fig


if __name__ == "__main__":
    for key, value in main().items():
        print(f"{key}: {value:.4f}")
    figure()
    plt.show()
