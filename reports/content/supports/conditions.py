"""Report section "Supports and boundary conditions": each end and pier, kinematic and natural.

No equation is implemented or retyped here.  The end displacements ``d = (w, w', v, v',
theta, theta')`` and their conjugate generalised forces ``F_d`` are the rows ``D y`` and
``F y`` of the derivation's member matrices (:func:`ftvib.derivation.member.end_matrices`,
read from the boundary terms of the energy by
:mod:`ftvib.derivation.boundary_terms`), printed over the jet ``y`` of the fields.  A support
kind (:data:`ftvib.derivation.cases.SUPPORT_KINDS`) makes each pair kinematic (``d = 0``) or
natural (``F_d = 0``); at a pier of a continuous beam ``w, v, theta`` vanish and the slopes,
the warping and their conjugate moments and bimoment are continuous.
"""

from __future__ import annotations

from typing import Any

import sympy as sp

from ftvib.derivation import member as dmember
from ftvib.derivation.boundary_terms import FORCE_NAMES
from ftvib.derivation.cases import END_DISPLACEMENTS, SUPPORT_KINDS
from ftvib.derivation.symbols import x
from ftvib.model.supports import Supports
from ftvib.reports.content import supports as plan
from ftvib.reports.content.base import ReportData, Section, note_text, sci
from ftvib.reports.content.mathfmt import paper_latex
from ftvib.reports.texttools import plain

#: The section's title.
TITLE = "Supports and boundary conditions"

#: What each kind is, in words.
KIND_WORDS: dict[str, str] = {
    "fork": "fork (the paper's support: no deflection, no rotation; bending and warping free)",
    "clamped": "clamped (deflections, slopes, rotation and warping fixed)",
    "fork-warping-fixed": "fork with warping restrained",
    "free": "free (no kinematic condition)",
}


def state_vector() -> list[sp.Expr]:
    """Return the jet ``y = (w, ..., w''', v, ..., theta''')`` over which the member matrices act."""
    return [sp.diff(f, x, j) if j else f for f in dmember.FIELDS for j in range(dmember.ORDER)]


def end_quantities(data: ReportData) -> dict[str, tuple[sp.Expr, sp.Expr]]:
    """Return ``name -> (displacement, force)`` of the six end pairs, from the derivation."""
    d = data.derived.expr
    y = sp.Matrix(state_vector())
    disp = d["member_D"] * y
    force = d["member_F"] * y
    return {
        name: (sp.expand(disp[i]), sp.collect(sp.expand(force[i]), list(y)))
        for i, name in enumerate(END_DISPLACEMENTS)
    }


def _sym(name: str) -> str:
    """Return the LaTeX of an end displacement name (``theta'`` -> ``vartheta'``)."""
    return name.replace("theta", "\\vartheta")


def _force_symbol(name: str) -> str:
    return "F_{" + _sym(name) + "}"


def supports_table(supports: Supports) -> list[list[Any]]:
    """Rows ``[support, x, kind, kinematic, natural]`` of the ends and piers."""
    rows: list[list[Any]] = []
    ends = [("left end", 0.0, supports.left)]
    ends += [(f"pier {i}", x, "pier") for i, x in enumerate(supports.piers, 1)]
    ends += [("right end", supports.length, supports.right)]
    for label, at, kind in ends:
        if kind == "pier":
            kin = "$w, v, \\vartheta$"
            nat = "continuous: $w', v', \\vartheta'$ and their moments and bimoment"
            words = "intermediate fork"
        else:
            fixed = SUPPORT_KINDS[kind]
            kin = ", ".join(f"${_sym(n)}$" for n in END_DISPLACEMENTS if n in fixed) or "none"
            nat = (
                ", ".join(f"${_force_symbol(n)}$" for n in END_DISPLACEMENTS if n not in fixed)
                or "none"
            )
            words = plain(kind)
        rows.append([label, sci(at, 6), words, kin, nat])
    return rows


def _end_equations(sec: Section, pairs: dict[str, tuple[sp.Expr, sp.Expr]], kind: str) -> None:
    fixed = SUPPORT_KINDS[kind]
    kinematic = [paper_latex(pairs[n][0]) for n in END_DISPLACEMENTS if n in fixed]
    if kinematic:
        sec.add(
            "equation",
            latex=" = ".join(kinematic) + " = 0",
            label=None,
            status=None,
            note="kinematic",
        )
    for name in END_DISPLACEMENTS:
        if name in fixed:
            continue
        sec.add(
            "equation",
            latex=f"{_force_symbol(name)} = {paper_latex(pairs[name][1])} = 0",
            label=None,
            status="derived",
            note=note_text(f"natural: the {FORCE_NAMES[name]} vanishes"),
        )


def build(data: ReportData) -> Section:
    """Build the support-conditions section."""
    sup = data.config.supports
    if sup is None:  # the plan builds this section only on [supports]
        raise ValueError("the supports section needs a [supports] table")
    sec = Section("supports", TITLE)
    sec.para(
        [
            "The beam is not the paper's fork-supported single span: its supports are ",
            plain(sup.describe()),
            ".  Every section below is computed for them exactly, with no sine mode.",
        ]
    )
    left_out = plan.omitted(data.config, data.requested)
    if left_out:
        sec.para(
            "Sections of the paper's report that rest on the sine modes of the "
            "fork-supported span are omitted: "
            + "; ".join(reason for _name, reason in left_out)
            + ".  In the derivation above, the energies and the equations of motion (5) hold "
            "on any supports; the boundary conditions (12), the sine modes and the modal "
            "equations (17)-(19) are those of the fork-supported span."
        )
    sec.add(
        "table",
        caption="Supports of the beam: position, kind, the end displacements fixed "
        "(kinematic conditions) and the generalised end forces that vanish (natural "
        "conditions, named below).",
        columns=["support", "$x$ (m)", "kind", "kinematic", "natural"],
        rows=supports_table(sup),
        align=["l", "r", "l", "p22", "p30"],
        size="small",
    )
    pairs = end_quantities(data)
    sec.sub("Generalised end forces from the energy")
    sec.para(
        "The first variation of Vlasov's energy leaves, at each end, the boundary term "
        "$[\\sum_d F_d\\,\\delta d]_0^{\\ell}$ over the end displacements $d = w, w', v, v', "
        "\\vartheta, \\vartheta'$.  The generalised forces $F_d$, read off those boundary terms "
        "by SymPy (never typed), are the shear forces, bending moments, the torque (Saint-Venant "
        "and warping parts) and the bimoment, the last two about the centroid $S$ because $v$ "
        "and $\\vartheta$ are measured there:"
    )
    sec.add(
        "equation",
        latex=r"\begin{aligned} "
        + r" \\ ".join(
            f"{_force_symbol(n)} &= {paper_latex(pairs[n][1])}" for n in END_DISPLACEMENTS
        )
        + r" \end{aligned}",
        label=None,
        status="derived",
        note="the boundary terms of the energy (Vlasov's sign conventions)",
    )
    for end, at, kind in (("Left", 0.0, sup.left), ("Right", sup.length, sup.right)):
        sec.sub(f"{end} end, x = {at:g} m: {kind}")
        sec.para(
            f"At $x$ = {sci(at, 6)} m the support is {KIND_WORDS[kind]}; its six conditions are"
        )
        _end_equations(sec, pairs, kind)
    if sup.piers:
        sec.sub("Intermediate supports")
        sec.para(
            "At each pier "
            + ", ".join(f"$x$ = {sci(p, 6)} m" for p in sup.piers)
            + " the beam rests on a fork: $w = v = \\vartheta = 0$, and the slopes, the "
            "warping and their conjugate forces are continuous (the jump "
            "$[\\![\\cdot]\\!]$ across the pier vanishes), while the shear forces and the "
            "torque jump by the reactions:"
        )
        sec.add(
            "equation",
            latex=r"[\![ w' ]\!] = [\![ v' ]\!] = [\![ \vartheta' ]\!] = 0, \quad "
            r"[\![ F_{w'} ]\!] = [\![ F_{v'} ]\!] = [\![ F_{\vartheta'} ]\!] = 0",
            label=None,
            status=None,
            note="continuity across a pier",
        )
    return sec
