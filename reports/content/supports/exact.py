r"""Report section "Exact free vibration": the dynamic stiffness, its count and the frequencies.

No equation is implemented here.  The member's state-space form is printed from the
derivation (:func:`ftvib.derivation.member.state_matrix`, rows of the fourth derivatives);
the frequencies are :func:`ftvib.free.supports.roots.certified_frequencies`, the structure of
the assembled dynamic stiffness is its mesh (:func:`ftvib.free.supports.count.make_mesh`), and
each rank's certificate is the Wittrick-Williams count ``J`` (:func:`count_below`) evaluated
again at both ends of the root's bracket.
"""

from __future__ import annotations

import math
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from ftvib.derivation import member as dmember
from ftvib.derivation.symbols import x
from ftvib.free.sine_modes import beam_args
from ftvib.free.supports.count import Mesh, count_below, make_mesh
from ftvib.free.supports.member import BLOCK_DOFS, member_model
from ftvib.free.supports.roots import SupportedFrequency, certified_frequencies
from ftvib.model.supports import Supports
from ftvib.reports.content.base import ReportData, Section, sci
from ftvib.reports.content.mathfmt import equation_latex
from ftvib.reports.content.supports.conditions import state_vector
from ftvib.reports.figcache import spec_figure
from ftvib.reports.figures import Figure

#: The section's title.
TITLE = "Exact free vibration"

#: Working significant digits of the frequencies (mpmath).
DIGITS = 20
#: Digits shown in the tables.
SHOWN_DIGITS = 15
#: Frequencies of each block in the tables.
COUNTS: dict[str, int] = {"vertical": 6, "coupled": 8}
#: Names of the blocks in the text.
BLOCK_TITLES: dict[str, str] = {
    "vertical": "vertical bending ($w$)",
    "coupled": "coupled lateral-torsional ($v$, $\\vartheta$)",
}
#: Trial frequencies of the staircase figure of J, per block.
STAIRCASE_POINTS = 400

_DOF_LATEX = {
    "w": "w",
    "dw": "w'",
    "v": "v",
    "dv": "v'",
    "theta": "\\vartheta",
    "dtheta": "\\vartheta'",
}


def supported_frequencies(data: ReportData) -> dict[str, list[SupportedFrequency]]:
    """Return the certified frequencies of both blocks (memoised in ``data``)."""
    sup = _supports(data)

    def compute() -> dict[str, list[SupportedFrequency]]:
        return {
            block: certified_frequencies(data.beam, sup, block, count, DIGITS)
            for block, count in COUNTS.items()
        }

    return data.step(  # type: ignore[no-any-return]
        f"exact frequencies on {sup.describe()} ({DIGITS} digits, certified)", compute
    )


def _supports(data: ReportData) -> Supports:
    sup = data.config.supports
    if sup is None:
        raise ValueError("the exact sections need a [supports] table")
    return sup


def digits_true(data: ReportData) -> int:
    """Significant digits of the frequencies true to the input as written."""
    exact_spans = len(_supports(data).spans) == 1  # several spans: mpmath takes their doubles
    return DIGITS if data.beam.all_exact and exact_spans else min(DIGITS, 15)


def _restrained(mesh: Mesh) -> str:
    """Return the restrained dofs of ``mesh`` as text, by position."""
    names = BLOCK_DOFS[mesh.block]
    per = len(names)
    n_nodes = len(mesh.lengths) + 1
    xs = np.concatenate([[0.0], np.cumsum(mesh.lengths)])
    free = set(mesh.free.tolist())
    by_node = []
    for node in range(n_nodes):
        fixed = [names[i] for i in range(per) if per * node + i not in free]
        if fixed:
            dofs = ", ".join(_DOF_LATEX[c] for c in fixed)
            by_node.append(f"${dofs}$ at {sci(float(xs[node]), 5)} m")
    return "; ".join(by_node) or "none"


def structure_rows(data: ReportData, freqs: dict[str, list[SupportedFrequency]]) -> list[list[Any]]:
    """One row per block: the mesh of the count up to the highest frequency listed."""
    sup = _supports(data)
    rows = []
    for block, table in freqs.items():
        mesh = make_mesh(data.beam, sup, block, table[-1].bracket[1])
        per = len(BLOCK_DOFS[block])
        n_nodes = len(mesh.lengths) + 1
        rows.append(
            [
                BLOCK_TITLES[block],
                ", ".join(str(p) for p in mesh.pieces),
                per * n_nodes,
                _restrained(mesh),
                len(mesh.free),
                mesh.omega_max,
            ]
        )
    return rows


def certificates(
    data: ReportData, block: str, table: list[SupportedFrequency]
) -> list[tuple[int, int]]:
    """``(J(lo), J(hi))`` of each root's bracket, counted again (mesh valid up to ``hi``)."""
    sup = _supports(data)
    model = member_model(block, beam_args(data.beam))
    out = []
    for f in table:
        lo, hi = f.bracket
        mesh = make_mesh(data.beam, sup, block, hi)
        out.append((count_below(model, mesh, lo), count_below(model, mesh, hi)))
    return out


def _shown(f: SupportedFrequency) -> str:
    if f.omega_digits is None:
        return sci(f.omega, SHOWN_DIGITS)
    with mpmath.workdps(DIGITS + 5):
        return str(mpmath.nstr(mpmath.mpf(f.omega_digits), SHOWN_DIGITS, strip_zeros=False))


def frequency_rows(
    data: ReportData, block: str, table: list[SupportedFrequency]
) -> list[list[Any]]:
    """Rows ``[rank, omega, f, lo, hi, J(lo), J(hi)]`` of one block."""
    rows = []
    for f, (jlo, jhi) in zip(table, certificates(data, block, table), strict=True):
        lo, hi = f.bracket
        rows.append([f.rank, _shown(f), f.omega / (2 * math.pi), lo, hi, jlo, jhi])
    return rows


def staircase_figure(data: ReportData, freqs: dict[str, list[SupportedFrequency]]) -> Figure:
    """Return the figure of the count ``J(omega)`` of both blocks, with the certified roots."""
    sup = _supports(data)
    series: list[dict[str, Any]] = []
    for panel, (block, table) in enumerate(freqs.items()):
        top = table[-1].omega * 1.05
        mesh = make_mesh(data.beam, sup, block, top)
        model = member_model(block, beam_args(data.beam))
        grid = np.linspace(0.0, top, STAIRCASE_POINTS)
        J = [count_below(model, mesh, float(w)) for w in grid]
        series.append(
            {
                "x": grid.tolist(),
                "y": J,
                "panel": panel,
                "style": {"drawstyle": "steps-post", "linestyle": "solid"},
                "label": "$J(\\omega)$",
            }
        )
        series.append(
            {
                "x": [f.omega for f in table],
                "y": [f.rank - 0.5 for f in table],
                "panel": panel,
                "style": "points",
                "label": "certified roots",
            }
        )
    spec = {
        "series": series,
        "xlabel": "trial frequency $\\omega$ (rad/s)",
        "ylabel": "count $J$ (-)",
        "panels": 2,
        "ncols": 2,
        "panel_titles": ["vertical", "lateral-torsional"],
        "width": "full",
        "panel_height_cm": 5.0,
        "legend": "inside",
    }
    return spec_figure(
        "supports-count",
        "The Wittrick-Williams count $J(\\omega) = J_0 + s\\{K(\\omega)\\}$, the number of "
        f"natural frequencies below $\\omega$, on {STAIRCASE_POINTS} trial frequencies "
        "(steps), and the certified roots (circles, at half-integer height): each root is "
        "where $J$ steps up by one.",
        spec,
    )


def _state_equations(data: ReportData) -> str:
    """Return the rows of the fourth derivatives of ``y' = A y``, printed from ``member_A``."""
    A = data.derived.expr["member_A"]
    y = sp.Matrix(state_vector())
    rows = []
    for i in range(len(dmember.FIELDS)):
        k = dmember.ORDER * (i + 1) - 1
        lhs = sp.diff(y[k], x)
        rows.append(sp.Eq(lhs, sp.collect(sp.expand((A[k, :] * y)[0]), list(y))))
    return equation_latex(rows)


def build(data: ReportData) -> Section:
    """Build the exact free-vibration section."""
    sup = _supports(data)
    sec = Section("exact", TITLE)
    sec.sub("Exact dynamic stiffness")
    sec.para(
        "In harmonic free vibration, $w, v, \\vartheta \\propto \\cos \\omega t$, the "
        "equations of motion (5a-c) are ordinary differential equations with constant "
        "coefficients.  With the state $y = (w, w', w'', w''', v, \\dots, \\vartheta''')$ they "
        "are $y' = A(\\omega)\\,y$, whose rows for the fourth derivatives, derived by SymPy, are"
    )
    sec.add("equation", latex=_state_equations(data), label=None, status="derived", note=None)
    sec.para(
        "Over a member of length $h$, $y(h) = e^{A h} y(0)$ holds for every pattern of roots "
        "of the characteristic polynomial (real or complex pairs, a zero root) at once.  With "
        "the end displacements $D y$ and the end forces $F y$ of the previous section, the "
        "member's exact dynamic stiffness is (Wittrick and Williams 1971)"
    )
    sec.add(
        "equation",
        latex=r"K_e(\omega) = \begin{pmatrix} -F \\ F\,e^{A h} \end{pmatrix} "
        r"\begin{pmatrix} D \\ D\,e^{A h} \end{pmatrix}^{-1}",
        label=None,
        status=None,
        note="the matrices of the derivation; $e^{Ah}$ by scipy or mpmath",
    )
    sec.para(
        "The vertical block $(w, w')$ and the lateral-torsional block $(v, v', \\vartheta, "
        "\\vartheta')$ are uncoupled.  Each span is cut into equal members, assembled with the "
        "end and pier restraints removed.  The number of natural frequencies below a trial "
        "frequency $\\omega$ is counted exactly:"
    )
    sec.add(
        "equation",
        latex=r"J(\omega) = J_0(\omega) + s\{K(\omega)\}",
        label=None,
        status=None,
        note="Wittrick and Williams (1971): $s\\{K\\}$ the negative eigenvalues of the "
        "assembled $K$ (Sylvester's inertia of its $L D L^T$ factors), $J_0$ the members' "
        "clamped-clamped frequencies below $\\omega$; the members are short enough that "
        "$J_0 = 0$ up to the highest frequency listed",
    )
    freqs = supported_frequencies(data)
    sec.add(
        "table",
        caption="Structure of the assembled dynamic stiffness $K(\\omega)$ of the count, for "
        "trial frequencies up to the highest root listed: equal members per span, degrees "
        "of freedom before and after the restraints, and the frequency up to which the "
        "members keep $J_0 = 0$.",
        columns=[
            "block",
            "members per span",
            "DOFs",
            "restrained",
            "size of $K$",
            "$J_0 = 0$ up to (rad/s)",
        ],
        rows=structure_rows(data, freqs),
        align=["p16", "c", "r", "p34", "r", "r"],
        size="small",
        digits=4,
    )
    true = digits_true(data)
    for block, table in freqs.items():
        sec.add(
            "table",
            caption=f"Natural frequencies, {BLOCK_TITLES[block]}: the roots of "
            f"$\\det K(\\omega)$ to {DIGITS} significant digits ({SHOWN_DIGITS} shown), each in "
            "the bracket $(\\omega_{lo}, \\omega_{hi}]$ where the count steps from "
            "$J(\\omega_{lo}) = k - 1$ to $J(\\omega_{hi}) = k$.",
            columns=[
                "rank $k$",
                "$\\omega_k$ (rad/s)",
                "$f_k$ (Hz)",
                "$\\omega_{lo}$",
                "$\\omega_{hi}$",
                "$J(\\omega_{lo})$",
                "$J(\\omega_{hi})$",
            ],
            rows=frequency_rows(data, block, table),
            align=["r"] * 7,
            digits=6,
            size="small",
            notes=[
                f"{true} of the digits are true to the input as written"
                + ("" if true == DIGITS else " (double-precision input values or spans)")
                + ".  $J$ is counted again at both ends of each bracket for this table."
            ],
        )
    sec.figure(staircase_figure(data, freqs))
    first = {b: t[0].omega for b, t in freqs.items()}
    sec.summary.append(
        f"On {sup.describe()} the lowest vertical frequency is {sci(first['vertical'], 6)} rad/s "
        f"and the lowest lateral-torsional one {sci(first['coupled'], 6)} rad/s, every rank "
        "certified by the Wittrick-Williams count."
    )
    return sec
