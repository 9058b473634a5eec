"""Equation audit: the paper's printed equations against the derived ones.

For each of the paper's Eqs. (5), (8), (9), (10), (11), (12), (16), (18), (19) the printed
form (:mod:`~ftvib.derivation.paper_equations`) is compared with the derived form by symbolic
identity (``simplify(a - b) == 0``).  Status:

``identical``
    the same expression, using only the paper's own definitions (``C_S = C_M + z_M^2 J_z``,
    ``k = n pi / l``, ``omega`` the frequency of the mode);
``equivalent``
    the same after a stated convention;
``differs``
    not the same; the note says what differs.  A printed typo is such a finding.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ftvib.derivation import boundary, elimination, forced, motion, paper_equations
from ftvib.derivation.span import integrate_terms
from ftvib.derivation.symbols import (
    CM,
    CS,
    E,
    Jy,
    Jz,
    Omega,
    Phi_n,
    c,
    k,
    l,
    m,
    omega,
    t,
    tau,
    vb,
    x,
    zM,
)

CS_DEF = {CS: CM + zM**2 * Jz}
CS_NOTE = "with C_S = C_M + z_M^2 J_z (the paper's definition after Eq. 8)"


@dataclass(frozen=True)
class AuditEntry:
    """One audited equation.

    Attributes
    ----------
    label : str
        The paper's equation number.
    title : str
        What the equation is.
    derived : sympy object
        The derived form (an expression, equation, tuple or matrix).
    status : str
        ``identical``, ``equivalent`` or ``differs``.
    note : str
        Conventions used, or what differs.
    """

    label: str
    title: str
    derived: object
    status: str
    note: str


def _zero(expr: sp.Expr) -> bool:
    return sp.simplify(sp.expand(expr)) == 0


def _eqs_equal(a: list[sp.Eq], b: list[sp.Eq]) -> bool:
    return all(_zero((p.lhs - p.rhs) - (q.lhs - q.rhs)) for p, q in zip(a, b, strict=True))


def _status(ok: bool, note: str, failure: str) -> tuple[str, str]:
    return ("identical", note) if ok else ("differs", failure)


def _audit_motion(label: str, loaded: bool, title: str, note: str, failure: str) -> AuditEntry:
    """Compare the derived equations of motion with the printed ones (``CS`` substituted)."""
    eom = motion.equations_of_motion(loaded=loaded)
    printed = paper_equations.eq16() if loaded else paper_equations.eq5()
    ok = _eqs_equal(eom, [sp.Eq(q.lhs.subs(CS_DEF), q.rhs) for q in printed])
    return AuditEntry(label, title, tuple(eom), *_status(ok, note, failure))


def _audit5() -> AuditEntry:
    return _audit_motion(
        "5",
        False,
        "free-vibration equations of motion",
        CS_NOTE,
        "printed (5a-c) do not follow from the energy",
    )


def _audit8() -> AuditEntry:
    v8 = elimination.v_from_theta()
    ok = _zero(v8 - paper_equations.eq8().subs(CS_DEF))
    return AuditEntry(
        "8",
        "lateral shape function from the rotation",
        sp.Eq(vb, v8),
        *_status(ok, CS_NOTE, "printed (8) differs from (5b)-(5c) eliminated"),
    )


def _audit9() -> AuditEntry:
    e9 = elimination.eighth_order_equation()
    ok = _zero(e9 - paper_equations.eq9())
    return AuditEntry(
        "9",
        "eighth-order equation in the rotation",
        sp.Eq(e9, 0),
        *_status(
            ok,
            "normalised as (5b) with (8) inserted, times m z_M omega^2",
            "printed (9) is not (5b) with (8) inserted",
        ),
    )


def _audit10() -> AuditEntry:
    co = elimination.coefficients()
    pco = paper_equations.eq10()
    bad = [name for name in co if not _zero(co[name] - pco[name])]
    return AuditEntry(
        "10",
        "coefficients of Eq. (9)",
        tuple(sp.Eq(sp.Symbol(f"\\{name}"), co[name]) for name in co),
        *_status(not bad, "all five coefficients agree", f"coefficient(s) {', '.join(bad)} differ"),
    )


def _audit11() -> AuditEntry:
    p11 = elimination.characteristic_polynomial()
    ok = _zero(p11 - paper_equations.eq11())
    return AuditEntry(
        "11",
        "characteristic polynomial",
        sp.Eq(p11, 0),
        *_status(ok, "theta-bar = exp(rho x) in Eq. (9)", "printed (11) differs"),
    )


def _audit12() -> AuditEntry:
    bcs = boundary.boundary_conditions()
    derived_set = {sp.simplify(q.lhs - q.rhs) for q in bcs}
    # v-bar enters (12) through Eq. (8): replace it, then evaluate at the ends.
    v8expr = elimination.v_from_theta()
    printed_set = set()
    for f, order, at in paper_equations.eq12_terms():
        f = v8expr if f == vb else f
        printed_set.add(sp.simplify(sp.diff(f, x, order).subs(x, at)))
    ok = derived_set == printed_set
    return AuditEntry(
        "12",
        "simply supported (fork) boundary conditions",
        tuple(bcs),
        *_status(
            ok,
            "v-bar written through Eq. (8); eight conditions on theta-bar",
            "printed (12) differs",
        ),
    )


def _audit16() -> AuditEntry:
    return _audit_motion(
        "16",
        True,
        "forced equations of motion (eccentric moving load)",
        CS_NOTE + "; the paper's load speed v is c here",
        "printed (16) does not follow from the energy",
    )


def _audit18() -> AuditEntry:
    r = forced.r
    d18a, d18b = forced.modal_equations()
    p18a, p18b = paper_equations.eq18(r)
    kl = {k: sp.Symbol("n", positive=True, integer=True) * sp.pi / l}
    # omega_kn^2 = E Jy k^4 / m (Eq. 7); omega_sigma_n^2 = K_n / M_n (Rayleigh quotient).
    a_ok = _zero(
        ((d18a.lhs - d18a.rhs).subs(E, omega**2 * m / (Jy * k**4)) - (p18a.lhs - p18a.rhs)).subs(kl)
    )
    lhs_b = d18b.lhs
    stiff = sp.simplify((lhs_b - sp.Derivative(Phi_n, (t, 2))).subs(Phi_n, 1).doit())
    b_expr = (d18b.lhs - d18b.rhs) - stiff * Phi_n + omega**2 * Phi_n
    Phi = sp.Function("Phi")(t)
    b_read = _zero((b_expr - (p18b.lhs - p18b.rhs).subs(Phi, Phi_n)).subs(kl))
    b_raw = _zero((b_expr - (p18b.lhs - p18b.rhs)).subs(kl))
    if a_ok and b_raw:
        status, note = "identical", "omega_sigma_n^2 = K_n / M_n, the Rayleigh quotient of mode n"
    elif a_ok and b_read:
        status = "differs"
        note = (
            "misprint in (18b): the stiffness term is printed omega_sigma_n^2 Phi(t) without the index n; "
            "read as Phi_n(t) it is identical to the derived equation (omega_sigma_n^2 = K_n / M_n)"
        )
    else:
        status, note = (
            "differs",
            "printed (18) does not follow from the Galerkin projection of (16)",
        )
    return AuditEntry("18", "modal equations", (d18a, d18b), status, note)


def _audit19() -> AuditEntry:
    r = forced.r
    I = forced.duhamel_integral().subs(Omega, k * c)
    T = forced.vertical_amplitude() * I
    Phi = forced.coupled_amplitude() * I
    pT, pPhi = paper_equations.eq19(r)
    n_int = sp.Symbol("n", positive=True, integer=True)
    kl = {k: n_int * sp.pi / l}
    pT_val = integrate_terms(pT.args[-1].function, tau, 0, t)
    ok_T = _zero(sp.Mul(*pT.args[:-1]) * pT_val - T)
    pPhi_int = [a for a in pPhi.args if isinstance(a, sp.Integral)][0]
    pPhi_fac = sp.Mul(*[a for a in pPhi.args if not isinstance(a, sp.Integral)])
    pPhi_val = integrate_terms(pPhi_int.function, tau, 0, t)
    ok_Phi = _zero((pPhi_fac * pPhi_val - Phi).subs(kl))
    derived = (sp.Eq(sp.Function("T_n")(t), T), sp.Eq(Phi_n, Phi))
    if ok_T and ok_Phi:
        return AuditEntry(
            "19",
            "Duhamel solutions (closed form, non-resonant)",
            derived,
            "identical",
            "closed form of the printed integrals; at resonance Omega_n = omega_n "
            "the limit (sin wt - wt cos wt)/(2w) applies",
        )
    return AuditEntry(
        "19",
        "Duhamel solutions",
        derived,
        "differs",
        f"vertical {'agrees' if ok_T else 'differs'}, coupled {'agrees' if ok_Phi else 'differs'}",
    )


#: Audited equation label -> the function that audits it.
AUDITS = {
    "5": _audit5,
    "8": _audit8,
    "9": _audit9,
    "10": _audit10,
    "11": _audit11,
    "12": _audit12,
    "16": _audit16,
    "18": _audit18,
    "19": _audit19,
}


def audit_equations(labels: tuple[str, ...] | None = None) -> list[AuditEntry]:
    """Audit the printed equations ``labels`` (default: all of :data:`AUDITS`), in order."""
    return [AUDITS[label]() for label in (labels or tuple(AUDITS))]
