"""The paper's bridge: its first coupled frequencies and the Table 1 findings
==========================================================================

Michaltsos, Sarantithou & Sophianopoulos, J. Sound Vib. 280 (2005), Sec. 3: a 50 m simply
supported steel bridge with a monosymmetric open section (the inputs printed in Sec. 3.1,
E and G assumed as usual steel values).  This example shows

* the three lowest coupled lateral-torsional frequencies, from the closed form of Eq. (11)
  with sine modes: 6.2995 (n = 1, lateral), 25.145 (n = 2, lateral) and 32.655 (n = 1,
  torsional) rad/s, the same to 30 digits from the roots of the 8x8 boundary-condition
  determinant of Eqs. (12)-(13);
* that the computed midspan deflection w of Table 1 is about 20 % below the printed one for
  every load case, while v and theta agree to a few per cent (the audit traces w to a
  likely misprint Jy = 0.277 for 0.227 m^4: ``ftvib audit``).

Run ``python examples/paper_bridge.py``.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

import ftvib
from ftvib import paper_beam
from ftvib.free.frequencies import coupled_frequencies
from ftvib.paper.table1 import compute_table1


def main() -> dict[str, object]:
    """Frequencies (closed form and determinant) and the Table 1 deviations of w, v, theta.

    Returns
    -------
    dict
        ``omega`` (first three closed-form omega_sigma, rad/s), ``branches``, ``n``,
        ``determinant_digits`` (the determinant roots as 30-digit strings), and
        ``w_deviation``, ``v_deviation``, ``theta_deviation`` (lists of relative
        deviations computed vs printed over the 18 load cases, ``None`` where the print is
        illegible).
    """
    beam = paper_beam()
    closed = coupled_frequencies(beam, 3, digits=30)
    det = coupled_frequencies(beam, 3, digits=30, method="determinant")
    rows = compute_table1(beam)
    return {
        "omega": [f.omega for f in closed],
        "branches": [f.branch for f in closed],
        "n": [f.n for f in closed],
        "closed_form_digits": [f.omega_digits for f in closed],
        "determinant_digits": [f.omega_digits for f in det],
        "w_deviation": [r.deviation["w"] for r in rows],
        "v_deviation": [r.deviation["v"] for r in rows],
        "theta_deviation": [r.deviation["theta"] for r in rows],
    }


def figure() -> Figure:
    """Draw the first coupled frequencies and the response to Table 1's worst case.

    The worst case: P = 50 000 kp, e = 2 m, 25 m/s (the notebook API, :mod:`ftvib.api`).
    """
    ftvib.frequencies(count=6).plot()
    return ftvib.response(load="50000 kp", eccentricity="2 m", speed="25 m/s").plot()


if __name__ == "__main__":
    result = main()
    for n, branch, omega, digits in zip(
        result["n"],
        result["branches"],
        result["omega"],
        result["determinant_digits"],
        strict=True,
    ):
        print(f"n = {n} {branch:9s}  omega_sigma = {omega:.5g} rad/s  (determinant: {digits})")
    w = [d for d in result["w_deviation"] if d is not None]
    print(f"Table 1, w: computed/printed - 1 from {min(w):+.1%} to {max(w):+.1%}")
    figure()
    plt.show()
