"""A monosymmetric plate girder from its plates: section properties and first frequencies
======================================================================================

A steel plate girder of 30 m span, overall depth 1860 mm, top flange 400 x 25 mm, bottom
flange 700 x 35 mm, web 14 mm (E = 210 GPa, G = 81 GPa, steel 7850 kg/m^3), is given by
its plates only.  Vlasov's thin-walled theory (:mod:`ftvib.crosssection`) gives:

* the shear centre lies **below** the centroid, ``zM = -0.4791 m`` (nearer the bigger
  bottom flange), and ``CM = 3.944e-4 m^6``, which is the textbook
  ``h^2 I1 I2 / (I1 + I2)`` (Trahair 1993) plus 0.1 % of secondary warping;
* ``m = 471.9 kg/m`` and ``ThetaM = 268.8 kg m`` (about S);
* the first vertical frequency (Eq. 7) is 42.09 rad/s, and the first two coupled
  lateral-torsional ones (Eq. 11) are 6.236 rad/s (lateral, n = 1) and 11.35 rad/s
  (torsional, n = 1).

A finite-element analysis of the true solid section (``pip install ftvib[sections]``, the
mesh refined to convergence) agrees with the thin-walled values to within 2.5 %: the
largest difference is that of ``Jd`` (2.4 %, about 0.4 t/b with t/b = 1/16 for the
flanges), the order thin-walled theory neglects.
"""

from __future__ import annotations

from typing import Any

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

import ftvib
from ftvib.checks.section_fe import available, compare
from ftvib.crosssection import i_girder, section_input
from ftvib.crosssection.closed_form import monosymmetric_i
from ftvib.free.sine_modes import ranked_coupled, vertical_omegas
from ftvib.model.beam import Beam

#: Plates in m: overall depth, top flange width and thickness, bottom flange, web thickness.
DEPTH, B1, T1, B2, T2, TW = 1.860, 0.400, 0.025, 0.700, 0.035, 0.014


def main() -> dict[str, Any]:
    """Compute the section, the beam and its first frequencies; return the numbers (SI)."""
    section = section_input("I", i_girder(DEPTH, B1, T1, B2, T2, TW))
    beam = Beam(span=30.0, E=210e9, G=81e9, **section.fields())
    textbook = monosymmetric_i(B1, T1, B2, T2, DEPTH - (T1 + T2) / 2, TW)
    coupled = ranked_coupled(beam, 2)
    out: dict[str, Any] = {
        **section.fields(),
        "CM_textbook": textbook["CM"],
        "omega_vertical_1": float(vertical_omegas(beam, 1)[0]),
        "omega_coupled": [(n, branch, float(omega)) for n, branch, omega, _ in coupled],
    }
    if available():  # sectionproperties is optional
        out["fe_largest_difference"] = max(abs(c.rel) for c in compare(section.props))
    return out


def figure() -> Figure:
    """Draw the first frequencies of the girder (the notebook API, :mod:`ftvib.api`)."""
    section = section_input("I", i_girder(DEPTH, B1, T1, B2, T2, TW))
    beam = Beam(span=30.0, E=210e9, G=81e9, **section.fields())
    return ftvib.frequencies(beam, count=4, digits=15).plot()


if __name__ == "__main__":
    for key, value in main().items():
        print(f"{key}: {value}")
    figure()
    plt.show()
