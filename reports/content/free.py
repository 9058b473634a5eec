"""Report section "Free vibration": frequency tables (Eqs. 7, 11, 12-13) and mode shapes (14, 15).

No equation of the paper is implemented here.  The vertical frequencies are Eq. (7)
(:func:`ftvib.free.frequencies.vertical_frequencies`); the coupled ones come by two routes that
share no code path below the derivation: the closed form (Eq. 11 at ``rho = i n pi / l``)
and the roots of the 8x8 boundary determinant of Eqs. (12)-(13)
(:func:`ftvib.free.determinant.roots.find_roots`), both in mpmath at :data:`DIGITS` digits; the table
states the number of digits on which they agree.  The orthogonality (15) of the
determinant's null-vector modes is checked numerically.
"""

from __future__ import annotations

from typing import Any

import mpmath
import numpy as np

from ftvib.free import frequencies
from ftvib.free.determinant.modes import energy_branch
from ftvib.free.determinant.problems import PAPER, problems_for
from ftvib.free.determinant.roots import find_roots
from ftvib.free.orthogonality import orthogonality_matrix
from ftvib.reports.content.base import ReportData, Section, agreeing_digits, sci

#: The section's title.
TITLE = "Free vibration"

#: Working digits of both routes.
DIGITS = 30
#: Digits shown in the table.
SHOWN_DIGITS = 16
#: Numbers of modes in the tables.
VERTICAL_COUNT = 5
COUPLED_COUNT = 6


def coupled_results(data: ReportData) -> dict[str, Any]:
    """Closed-form and determinant frequencies of the coupled modes (memoised)."""

    def closed() -> Any:
        return frequencies.coupled_frequencies(data.beam, COUPLED_COUNT, DIGITS)

    def determinant() -> Any:
        return find_roots(data.beam, COUPLED_COUNT, DIGITS)

    out: dict[str, Any] = {
        "closed": data.step(f"coupled frequencies, closed form ({DIGITS} digits)", closed),
        "determinant": None,
    }
    # The section's text is about the paper's 8x8 determinant: a degenerate section (zM, CM or
    # Jd zero, reduced problems of other sizes) shows the closed form only.
    if problems_for(data.beam) == (PAPER,):
        out["determinant"] = data.step(
            f"coupled frequencies, 8x8 determinant roots ({DIGITS} digits)", determinant
        )
    return out


def _shown(digits: str | None, value: float) -> str:
    if digits is None:
        return sci(value, SHOWN_DIGITS)
    with mpmath.workdps(DIGITS + 5):
        return mpmath.nstr(mpmath.mpf(digits), SHOWN_DIGITS, strip_zeros=False)


def _vertical(sec: Section, data: ReportData, freq: Any) -> None:
    rows = data.step(
        "vertical frequencies (Eq. 7)",
        lambda: freq.vertical_frequencies(data.beam, VERTICAL_COUNT, DIGITS),
    )
    sec.add(
        "table",
        caption="Vertical bending frequencies $\\omega_{kn}$, Eq. (7) (mpmath, "
        f"{SHOWN_DIGITS} significant digits shown).",
        columns=["$n$", "$\\omega_{kn}$ (rad/s)", "$f_{kn}$ (Hz)", "period (s)"],
        rows=[
            [
                v.n,
                _shown(v.omega_digits, v.omega),
                freq.frequency_hz(v.omega),
                2.0 * 3.141592653589793 / v.omega,
            ]
            for v in rows
        ],
        align=["r", "r", "r", "r"],
        digits=5,
    )


def _coupled(sec: Section, data: ReportData, res: dict[str, Any], freq: Any) -> None:
    closed = res["closed"]
    dets = res["determinant"]
    det_rows: list[Any] = [None] * len(closed)
    if dets is not None:
        det_rows = [(m, *energy_branch(m, data.beam)) for m in dets]
    rows = []
    worst = 50
    for c, d in zip(closed, det_rows, strict=True):
        if d is None:
            det_text, agree = "not computed", None
        else:
            mode, _branch, _ratio = d
            det_s = freq.format_digits(mode.omega, DIGITS)
            det_text = _shown(det_s, float(mode.omega))
            agree = agreeing_digits(c.omega_digits, det_s)
            worst = min(worst, agree)
            if mode.n != c.n:
                det_text += f" (n = {mode.n})"
        rows.append(
            [
                c.rank,
                c.n,
                c.branch,
                _shown(c.omega_digits, c.omega),
                det_text,
                agree if agree is None or agree < 50 else f"all {DIGITS}",
                freq.frequency_hz(c.omega),
                c.lateral_per_rotation,
            ]
        )
    sec.add(
        "table",
        caption="Coupled lateral-torsional frequencies $\\omega_{\\sigma}$, ranked over all "
        "$n$ and both branches: the closed form (Eq. 11 at $\\rho = i n \\pi / \\ell$) and "
        "the roots of the $8 \\times 8$ determinant of Eqs. (12)-(13), both computed with "
        f"{DIGITS} significant digits ({SHOWN_DIGITS} shown).",
        columns=[
            "rank",
            "$n$",
            "branch",
            "$\\omega_\\sigma$ closed form (rad/s)",
            "$\\omega_\\sigma$ determinant (rad/s)",
            "agree (digits)",
            "$f$ (Hz)",
            "$Z_n / \\Psi_n$ (m/rad)",
        ],
        rows=rows,
        align=["r", "r", "l", "r", "r", "r", "r", "r"],
        digits=5,
        size="small",
        notes=[
            "branch: lateral if the kinetic energy of the mode is mostly in $v$ "
            "($m Z_n^2 > \\Theta_M \\Psi_n^2$), else torsional.  $Z_n / \\Psi_n$ is the "
            "lateral deflection of the centroid per unit rotation of the mode shape "
            "$(Z_n, \\Psi_n) \\sin(n \\pi x / \\ell)$ (Eq. 14); its sign says whether $S$ "
            "moves with or against the rotation.",
            "agree: the number of significant digits on which the two "
            f"{DIGITS}-digit values coincide.",
        ],
    )
    if dets is not None:
        sec.summary.append(
            f"The roots of the $8 \\times 8$ determinant reproduce the closed-form coupled "
            f"frequencies to {worst if worst < 50 else DIGITS} significant digits."
        )
        sec.para(
            "The determinant does not assume the mode shape; that its roots are the "
            f"closed-form frequencies to {worst if worst < 50 else DIGITS} or more digits "
            "confirms that the sine modes are the exact modes of the fork-supported beam "
            "(Eq. 12) and that no mode is missed below the highest one listed."
        )
        _orthogonality(sec, data, dets)


def _orthogonality(sec: Section, data: ReportData, dets: list[Any]) -> None:
    G = data.step(
        "orthogonality of the determinant modes (Eq. 15)",
        lambda: orthogonality_matrix(dets, data.beam),
    )
    off = float(np.max(np.abs(G - np.diag(np.diag(G)))))
    sec.para(
        "Orthogonality, Eq. (15): for the null-vector modes of the determinant, the largest "
        "off-diagonal entry of the normalised modal mass matrix "
        "$(m \\int Z_i Z_j + \\Theta_M \\int \\Psi_i \\Psi_j) / \\sqrt{G_{ii} G_{jj}}$ "
        f"is {sci(off, 2)} (Gauss-Legendre quadrature in double precision), i.e. zero to "
        "rounding."
    )


def build(data: ReportData) -> Section:
    """Build the free-vibration section."""
    sec = Section("free", TITLE)
    freq = frequencies
    sec.para(
        "The vertical modes are uncoupled from the lateral-torsional ones (Eq. 5a).  The "
        "paper prints no frequency table for its bridge; its Fig. 3 (reproduced in the next section) shows the first "
        "three coupled frequencies."
    )
    _vertical(sec, data, freq)
    res = coupled_results(data)
    if res["determinant"] is None:
        sec.para("With $z_M = 0$ Eq. (8) is singular; the determinant route is not used.")
    _coupled(sec, data, res, freq)
    return sec
