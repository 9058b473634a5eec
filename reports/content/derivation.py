"""Report section "Mathematical formulation": the derivation, printed from its SymPy objects.

Shows, in the paper's order, the energy functionals, Eqs. (16) and (5), the elimination (8),
the eighth-order equation (9) with (10), the characteristic polynomial (11), the boundary
conditions (12), the 8x8 system of Eq. (13) (structurally, through the four boundary
operators ``B_i``), the sine modes (7) and the coupled frequency equation, the modal
equations (18) and the Duhamel solutions (19) with the resonant limit and the stable form.
Every formula is printed from :func:`ftvib.derivation.results.load` (never retyped); each
numbered one carries the equation audit's status and note.
"""

from __future__ import annotations

import re
from typing import Any

import sympy as sp

from ftvib.derivation import symbols as dsym
from ftvib.reports.content.base import ReportData, Section, note_text
from ftvib.reports.content.mathfmt import equation_latex, paper_latex

#: The section's title.
TITLE = "Mathematical formulation"
#: Status of an equation that the paper does not print (nothing to audit).
NOT_PRINTED = "not printed"
#: Status of a printed equation that the derivation's audit does not compare.
NOT_AUDITED = "not audited"


def _audit_note(note: str) -> str:
    """Return an audit note (ASCII maths like ``z_M^2``) as report text."""
    return note_text(note)


def equation(
    sec: Section,
    data: ReportData,
    expr: Any,
    label: str | None,
    *,
    audit: str | None = None,
    status: str | None = None,
    note: str | None = None,
) -> None:
    """Append an equation block printed from ``expr``.

    ``audit`` names the derivation's audit entry whose status and note are shown (the
    entry's note first, then ``note``); without one, ``status`` and ``note`` are used.
    """
    if audit is not None:
        entry = data.audit_entry(audit)
        if entry is None:
            status = status or NOT_AUDITED
        else:
            status = entry["status"]
            text = _audit_note(entry["note"])
            note = f"{text}. {note}" if note else text
    sec.add("equation", latex=equation_latex(expr), label=label, status=status, note=note)


def _cleared(eq: sp.Equality) -> sp.Equality:
    """``lhs = 0`` with the denominator of ``lhs`` cleared (it is non-zero)."""
    num, _den = sp.fraction(sp.together(eq.lhs - eq.rhs))
    return sp.Eq(sp.expand(num), 0)


def _coefficient_names(data: ReportData) -> list[str]:
    entry = data.audit_entry("10")
    names = re.findall(r"Eq\(\\(\w+),", entry["expression"]) if entry else []
    if len(names) != 5:
        from ftvib.derivation.elimination import coefficients

        names = list(coefficients())
    return names


def _collect_modal(eq: sp.Equality, amp: Any) -> sp.Equality:
    """Eq. (18) written as ``amp'' + (stiffness) amp = load``, coefficients simplified."""
    acc = sp.Derivative(amp, (dsym.t, 2))
    lhs = sp.expand(eq.lhs)
    parts = sp.collect(lhs, [acc, amp], evaluate=False)
    if set(parts) - {acc, amp}:
        return eq
    coeff_acc = sp.simplify(parts.get(acc, 0))
    coeff = sp.factor(sp.simplify(parts.get(amp, 0) / coeff_acc))
    return sp.Eq(acc + coeff * amp, sp.simplify(eq.rhs / coeff_acc))


def _energy(sec: Section, data: ReportData) -> None:
    d = data.derived.expr
    sec.sub("Energy functionals and Hamilton's principle")
    sec.para(
        "The derivation starts from Vlasov's energies of the thin-walled beam (the paper "
        "states the resulting equations without them).  With $v$ the lateral deflection of "
        "the centroid, the shear centre moves by $v + z_M \\vartheta$; the strain energy "
        "$\\mathcal{U}$, the kinetic energy $\\mathcal{T}$ and the work $\\mathcal{W}$ of the "
        "force $P$ at $x = c t$ with eccentricity $e$ are"
    )
    for sym, name in (("U", r"\mathcal{U}"), ("T", r"\mathcal{T}"), ("W", r"\mathcal{W}")):
        expr = sp.Eq(sp.Symbol(name), sp.Integral(d[sym], (dsym.x, 0, dsym.l)))
        equation(sec, data, expr, None, status=NOT_PRINTED, note="the derivation's starting point")
    sec.para(
        "Hamilton's principle, $\\delta \\int (\\mathcal{T} - \\mathcal{U} + \\mathcal{W})\\,dt "
        "= 0$, gives the Euler-Lagrange equations below (SymPy's variational derivative)."
    )


def _motion(sec: Section, data: ReportData) -> None:
    d = data.derived.expr
    sec.sub("Equations of free vibration")
    sec.para("Without the load ($\\mathcal{W} = 0$) the Euler-Lagrange equations are")
    equation(sec, data, list(d["eom5"]), "5", audit="5")
    sec.para(
        "The vertical motion (5a) is uncoupled.  With $w = \\sin(n \\pi x/\\ell) "
        "\\cos(\\omega t)$, which satisfies the fork conditions, its frequencies are"
    )
    omega_kn = sp.Symbol("omega_kn")
    equation(
        sec,
        data,
        sp.Eq(omega_kn**2, d["omega_k2"]),
        "7",
        audit="7",
        note="Eq. (5a) with $w = \\sin(n \\pi x/\\ell) \\cos(\\omega t)$",
    )


def _elimination(sec: Section, data: ReportData) -> None:
    d = data.derived.expr
    sec.sub("Elimination and the eighth-order equation")
    sec.para(
        "For the coupled motion, with $v = \\bar{v}(x) \\sin(\\omega t)$, "
        "$\\vartheta = \\bar{\\vartheta}(x) \\sin(\\omega t)$ (Eq. 6), Eq. (5c) solved for "
        "$\\bar{v}$ gives"
    )
    equation(sec, data, sp.Eq(dsym.vb, d["v8"]), "8", audit="8")
    sec.para(
        "and Eq. (5b) with (8) inserted is an equation of eighth order in $\\bar{\\vartheta}$:"
    )
    equation(sec, data, sp.Eq(d["eq9"], 0), "9", audit="9")
    names = _coefficient_names(data)
    coeffs = [sp.Eq(sp.Symbol("\\" + nm), c) for nm, c in zip(names, d["coeffs10"], strict=True)]
    sec.para("Its coefficients:")
    equation(sec, data, coeffs, "10", audit="10")
    sec.para(
        "With $\\bar{\\vartheta} = e^{\\rho x}$ the characteristic polynomial is (the same "
        "coefficients):"
    )
    equation(sec, data, sp.Eq(d["charpoly11"], 0), "11", audit="11")


def _boundary(sec: Section, data: ReportData) -> None:
    d = data.derived.expr
    sec.sub("Boundary conditions and the 8 x 8 system")
    sec.para(
        "Fork supports: $\\vartheta = \\vartheta'' = 0$ and $v = v'' = 0$ at $x = 0$ and "
        "$x = \\ell$.  The lateral conditions are written through Eq. (8) (each multiplied by "
        "its non-zero denominator), so all eight are conditions on $\\bar{\\vartheta}$:"
    )
    equation(sec, data, [_cleared(q) for q in d["bc12"]], "12", audit="12")
    ops = list(d["bc_operators"])
    rho_sym = dsym.rho
    B = [sp.Function(f"B_{i + 1}") for i in range(4)]
    sec.para(
        "The general solution of Eq. (9) is $\\bar{\\vartheta} = \\sum_{j=1}^{8} k_j "
        "e^{\\rho_j x}$ over the eight roots $\\rho_j$ of Eq. (11) (the paper's Eq. 13 in "
        "complex form).  Applied to $e^{\\rho x}$ and divided by it, the four boundary "
        "operators of Eq. (12) are"
    )
    equation(
        sec,
        data,
        [sp.Eq(B[i](rho_sym), ops[i]) for i in range(4)],
        None,
        status="derived",
        note="rows 1-4 of the system at $x = 0$, rows 5-8 at $x = \\ell$",
    )
    matrix = d["bc_matrix"]
    _check_structure(matrix, ops)
    cols = [dsym.rhos[0], dsym.rhos[1], sp.Symbol(r"\cdots"), dsym.rhos[7]]
    rows = []
    for end in (False, True):
        for i in range(4):
            row = []
            for r in cols:
                if r == cols[2]:
                    row.append(r)
                else:
                    entry = B[i](r)
                    row.append(entry * sp.exp(r * dsym.l) if end else entry)
            rows.append(row)
    M = sp.Matrix(rows)
    k_vec = sp.Matrix([dsym.ks[0], dsym.ks[1], sp.Symbol(r"\vdots"), dsym.ks[7]])
    sec.para(
        "The eight conditions are the homogeneous system $\\mathbf{M}(\\omega)\\,\\mathbf{k} = "
        "\\mathbf{0}$ for $k_1, \\dots, k_8$, with the $8 \\times 8$ matrix (column $j$ "
        "belongs to root $\\rho_j$; the expanded matrix is not shown):"
    )
    sec.add(
        "equation",
        latex=paper_latex(M) + " " + paper_latex(k_vec) + " = \\mathbf{0}",
        label="13",
        status="derived",
        note="checked entry by entry against the derived matrix; its determinant vanishes "
        "at the coupled natural frequencies (see the free-vibration section)",
    )


def _check_structure(matrix: Any, ops: list[Any]) -> None:
    """Fail loudly if the derived 8x8 matrix is not ``B_i(rho_j) [e^{rho_j l}]``."""
    for j, r in enumerate(dsym.rhos):
        for i, op in enumerate(ops):
            top = op.subs(dsym.rho, r)
            bottom = top * sp.exp(r * dsym.l)
            if sp.simplify(matrix[i, j] - top) != 0 or sp.simplify(matrix[i + 4, j] - bottom) != 0:
                raise AssertionError(f"bc_matrix[{i}, {j}] does not have the B_i structure")


def _modes(sec: Section, data: ReportData) -> None:
    d = data.derived.expr
    sec.sub("Natural modes of the simply supported beam")
    sec.para(
        "Every even derivative of $\\sin(n \\pi x / \\ell)$ vanishes at both ends, so "
        "$\\Psi_n = \\sin(k x)$, $k = n\\pi/\\ell$, satisfies Eq. (12) for every $n$ and "
        "$\\det \\mathbf{M}(\\omega) = 0$ reduces to a problem in $n$ alone."
    )
    sec.para(
        "With $v = a \\sin(k x)$ and $\\vartheta = b \\sin(k x)$ in the "
        "energies give the stiffness and mass matrices of mode $n$ in $(a, b)$:"
    )
    Kn, Mn = sp.Symbol(r"\mathbf{K}_n"), sp.Symbol(r"\mathbf{M}_n")
    sec.add(
        "equation",
        latex=f"{paper_latex(Kn)} = {paper_latex(d['K_n'])}, \\quad "
        f"{paper_latex(Mn)} = {paper_latex(d['M_n'])}",
        label=None,
        status=NOT_PRINTED,
        note="Galerkin/Rayleigh-Ritz form of Eq. (11) at $\\rho = i k$",
    )
    W = sp.Symbol("omega_sigma") ** 2
    a2, a1, a0 = d["freq_quadratic"]
    quad = sp.Add(a2 * W**2, a1 * W, a0, evaluate=False)
    sec.para(
        "$\\det(\\mathbf{K}_n - \\omega^2 \\mathbf{M}_n) = 0$, i.e. Eq. (11) at "
        "$\\rho = i k$, is a quadratic in $\\omega_\\sigma^2$ with two roots per $n$, a "
        "lateral-dominant and a torsion-dominant mode:"
    )
    equation(sec, data, sp.Eq(quad, 0), None, status="derived", note="Eq. (11) at $\\rho = i k$")
    sec.para(
        "Each coupled mode has $Z_n = r_n \\Psi_n$ (Eq. 14), the lateral deflection per unit "
        "rotation following from Eq. (5b):"
    )
    equation(
        sec,
        data,
        sp.Eq(sp.Symbol("r"), d["ratio_r"]),
        "14",
        status="derived",
        note="$r = Z_n / \\Psi_n$ in m/rad, from Eq. (5b)",
    )


def _forced(sec: Section, data: ReportData) -> None:
    d = data.derived.expr
    sec.sub("Forced vibration: modal equations and Duhamel's integral")
    sec.para(
        "Under the eccentric moving load (the paper's speed $v$ is written $c$ here, $v$ "
        "being the lateral deflection) the equations of motion are"
    )
    equation(sec, data, list(d["eom16"]), "16", audit="16")
    sec.para(
        "With the expansion (17), $w = \\sum X_n T_n$, $\\vartheta = \\sum \\Psi_n \\Phi_n$, "
        "$v = \\sum Z_n \\Phi_n$, the Galerkin projection of Eq. (16) on mode $n$ gives "
        "(while the load is on the span, $0 \\le c t \\le \\ell$):"
    )
    e18a, e18b = d["modal18"]
    equation(sec, data, [e18a, _collect_modal(e18b, dsym.Phi_n)], "18", audit="18")
    Om_n, om = sp.Symbol("Omega_n"), dsym.omega
    I_fun = sp.Function("I")
    sec.para(
        "With $\\Omega_n = k c = n \\pi c / \\ell$, Duhamel's integral "
        "$I(\\Omega, \\omega, t) = \\int_0^t \\sin(\\Omega \\tau) \\sin(\\omega (t - \\tau)) "
        "\\, d\\tau$ solves both, $T_n$ with $\\omega = \\omega_{kn}$ and $\\Phi_n$ with "
        "$\\omega = \\omega_{\\sigma n}$:"
    )
    equation(
        sec,
        data,
        [
            sp.Eq(dsym.T_n, d["amp_vertical"] * I_fun(Om_n, om, dsym.t)),
            sp.Eq(dsym.Phi_n, d["amp_coupled"] * I_fun(Om_n, om, dsym.t)),
            sp.Eq(I_fun(dsym.Omega, om, dsym.t), d["duhamel"]),
        ],
        "19",
        audit="19",
    )
    sec.para("At resonance, $\\Omega = \\omega$, the limit of $I$ is finite:")
    equation(
        sec,
        data,
        sp.Eq(I_fun(om, om, dsym.t), d["duhamel_resonant"]),
        None,
        status="derived",
        note="SymPy's limit of Eq. (19) as $\\Omega \\to \\omega$",
    )
    sec.para(
        "The numerical kernels use the same function without the removable singularity "
        "(exact for every $\\Omega$, equal to the limit at resonance):"
    )
    equation(
        sec,
        data,
        sp.Eq(I_fun(dsym.Omega, om, dsym.t), d["duhamel_stable"]),
        None,
        status="derived",
        note="$\\mathrm{sinc}\\,u = \\sin u / u$; identical to Eq. (19) for $\\Omega \\ne \\omega$",
    )
    sec.para(
        "After the load has left the span at $t_e = \\ell / c$, each mode vibrates freely "
        "from its state at $t_e$:"
    )
    equation(
        sec,
        data,
        sp.Eq(I_fun(dsym.Omega, om, dsym.t), d["duhamel_free"]),
        None,
        status="derived",
        note="$t > t_e$",
    )


def build(data: ReportData) -> Section:
    """Build the derivation section."""
    sec = Section("derivation", TITLE)
    sec.para(
        "All equations in this section are printed from the SymPy objects of the "
        "derivation (ftvib.derivation), not typed.  The badge under a numbered equation is "
        "the equation audit's verdict on the paper's printed form: IDENTICAL (the same "
        "expression, with the paper's own definitions), EQUIVALENT (the same after a stated "
        "convention) or DIFFERS (the note says what differs).  Unnumbered equations are "
        "steps the paper does not print."
    )
    _energy(sec, data)
    _motion(sec, data)
    _elimination(sec, data)
    _boundary(sec, data)
    _modes(sec, data)
    _forced(sec, data)
    return sec
