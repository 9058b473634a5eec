"""A three-span continuous girder: certified frequencies, bounds by constraint, modes, FE check
=============================================================================================

The cross-section of the paper's bridge (Michaltsos, Sarantithou & Sophianopoulos 2005,
Sec. 3.1) continuous over three spans of 40 + 50 + 40 m on forks (``three_span_bridge.toml``);
slopes and warping are continuous over the piers.  No mode of it is a sine.

Result shown:

* the first 20 lateral-torsional frequencies, each certified by the Wittrick-Williams count
  (Wittrick & Williams 1971): in every root's bracket ``(lo, hi]`` the count steps from
  ``k - 1`` to ``k``, so no root is missed or counted twice;
* Rayleigh's theorem of constraints bounds each frequency: the k-th lies between the k-th of
  the three spans hinged apart at the piers (slopes and warping free there, each span a fork
  span: the paper's sine modes) and the k-th of the three spans clamped at the piers
  (fork-clamped, clamped-clamped, clamped-fork): the lowest vertical frequency, 7.603 rad/s,
  lies between 6.008 rad/s (the 50 m main span on forks) and 13.62 rad/s (the main span
  clamped at both piers), for all 20 of both blocks;
* the first vertical mode is symmetric about the middle of the main span and has its largest
  deflection there; the second is antisymmetric;
* Hermite-cubic finite elements (32 a span) reproduce the first 8 frequencies of each block
  from above, to 1e-5 relative or better.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from ftvib.checks.fe_frequencies import fem_frequencies
from ftvib.free.sine_modes import beam_args
from ftvib.free.supports.count import count_below, make_mesh
from ftvib.free.supports.member import member_model
from ftvib.free.supports.modes import supported_modes
from ftvib.free.supports.roots import certified_frequencies
from ftvib.input.config import load_config
from ftvib.model.supports import Supports

#: The input file next to this example: the beam and its supports.
try:
    HERE = Path(__file__).resolve().parent
except NameError:  # sphinx-gallery runs the example in its own folder, without __file__
    HERE = Path.cwd()
CONFIG = load_config(HERE / "three_span_bridge.toml")
BEAM, SUPPORTS = CONFIG.beam, CONFIG.supports
assert SUPPORTS is not None
SPANS = SUPPORTS.spans
#: Frequencies certified and bounded.
COUNT = 20
#: The spans apart, hinged (forks) or clamped at the piers: the constraint bounds.
HINGED = tuple(Supports("fork", "fork", (s,)) for s in SPANS)
CLAMPED = (
    Supports("fork", "clamped", (SPANS[0],)),
    Supports("clamped", "clamped", (SPANS[1],)),
    Supports("clamped", "fork", (SPANS[2],)),
)


def _union(parts: tuple[Supports, ...], block: str) -> list[float]:
    """The ``COUNT`` lowest frequencies of the spans apart, merged."""
    omegas = []
    for sup in parts:
        exact = {k: v for k, v in BEAM.exact.items() if k != "span"}
        span = dataclasses.replace(BEAM, span=sup.length, exact=exact)
        omegas += [f.omega for f in certified_frequencies(span, sup, block, COUNT)]
    return sorted(omegas)[:COUNT]


def main() -> dict[str, float]:
    """Certificates, constraint bounds, mode symmetry and the FE check (1.0 = holds)."""
    out: dict[str, float] = {}
    fe = fem_frequencies(BEAM, SUPPORTS, n_per_span=32, count=8)
    for block in ("vertical", "coupled"):
        roots = certified_frequencies(BEAM, SUPPORTS, block, COUNT)
        model = member_model(block, beam_args(BEAM))
        steps = []
        for f in roots:
            mesh = make_mesh(BEAM, SUPPORTS, block, f.bracket[1])
            steps.append(
                (count_below(model, mesh, f.bracket[0]), count_below(model, mesh, f.bracket[1]))
            )
        out[f"{block}_certified"] = float(all(s == (k, k + 1) for k, s in enumerate(steps)))
        lower, upper = _union(HINGED, block), _union(CLAMPED, block)
        omegas = [f.omega for f in roots]
        out[f"{block}_bounded"] = float(
            all(lo <= w <= hi for lo, w, hi in zip(lower, omegas, upper, strict=True))
        )
        out[f"{block}_omega_1"] = omegas[0]
        out[f"{block}_lower_1"], out[f"{block}_upper_1"] = lower[0], upper[0]
        exact = np.array(omegas[:8])
        out[f"{block}_fe_largest"] = float(np.max((getattr(fe, block) - exact) / exact))
        out[f"{block}_fe_smallest"] = float(np.min((getattr(fe, block) - exact) / exact))
    modes = supported_modes(BEAM, SUPPORTS, 2, "vertical")
    x = np.linspace(0.0, BEAM.span, 1301)
    w1, w2 = (m.shape(x)[0] for m in modes)
    out["mode_1_symmetric"] = float(np.max(np.abs(w1 - w1[::-1])) / np.max(np.abs(w1)))
    out["mode_2_antisymmetric"] = float(np.max(np.abs(w2 + w2[::-1])) / np.max(np.abs(w2)))
    out["mode_1_peak_at"] = float(x[np.argmax(np.abs(w1))])
    return out


def figure() -> Figure:
    """Draw the first three vertical modes and the rotations of the first three coupled ones."""
    x = np.linspace(0.0, BEAM.span, 651)
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, layout="constrained")
    for mode in supported_modes(BEAM, SUPPORTS, 3, "vertical"):
        w = mode.shape(x)[0]
        top.plot(x, w / np.max(np.abs(w)), label=f"omega = {mode.omega:.3f} rad/s")
    for mode in supported_modes(BEAM, SUPPORTS, 3, "coupled"):
        theta = mode.shape(x)[2]
        bottom.plot(x, theta / np.max(np.abs(theta)), label=f"omega = {mode.omega:.3f} rad/s")
    for ax in (top, bottom):
        ax.plot([0.0, *SUPPORTS.piers, BEAM.span], [0.0] * 4, "k^", label="supports")
        ax.legend(fontsize="small")
    top.set_ylabel("w / max |w|")
    bottom.set_ylabel("theta / max |theta|")
    bottom.set_xlabel("x (m)")
    return fig


if __name__ == "__main__":
    for key, value in main().items():
        print(f"{key}: {value:.6g}")
    figure()
    plt.show()
