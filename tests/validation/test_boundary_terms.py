"""Validation of the boundary terms of the energy and of the support kinds built on them.

Sources: V.Z. Vlasov, Thin-walled elastic beams, 2nd ed. (Israel Program for Scientific
Translations, 1961) for the stress resultants and their signs (M = -E J w'', Q = M',
B = -E C_M theta'', M_x = G J_d theta' + B'); S.P. Timoshenko & J.M. Gere, Theory of elastic
stability, 2nd ed. (McGraw-Hill, 1961), Ch. 5, and W.D. Pilkey, Analysis and design of
elastic beams (Wiley, 2002), Ch. 1, for the end conditions of forks, clamps and free ends;
Michaltsos, Sarantithou & Sophianopoulos, J. Sound Vib. 280 (2005), Eq. (12) for the fork.
All comparisons are exact (SymPy ``expand(a - b) == 0`` or exact ranks): no tolerance.

Coverage (laws and limits):
- the integration by parts is an identity for any density of order 2 (the end terms'
  derivative is the variation minus the Euler-Lagrange term);
- the kinetic energy and the load have no end terms;
- the generalised forces are Vlasov's resultants (torque and bimoment referred to S);
- each support kind takes the kinematic member of its pairs and the force of the others,
  six independent conditions per end for a full section;
- the fork gives exactly the span of the paper's Eq. (12) for C_M != 0, and not for C_M = 0
  (the check can fail); with C_M = 0 the bimoment repeats the lateral moment and with
  z_M = C_M = 0 it vanishes: one condition fewer.
"""

from __future__ import annotations

import pytest
import sympy as sp
from sympy.calculus.euler import euler_equations

from ftvib.derivation import boundary_terms, energy, paper_equations
from ftvib.derivation.symbols import CM, E, G, Jd, Jy, Jz, thb, theta, v, vb, w, x, zM

D = sp.Derivative


def _d(f: sp.Expr, j: int) -> sp.Expr:
    return sp.diff(f, x, j) if j else f


def test_integration_by_parts_is_an_identity() -> None:
    """d/dx [F0 dq + F1 dq'] = dL/dq dq + dL/dq' dq' + dL/dq'' dq'' - EL(L) dq, any dq."""
    q = sp.Function("q")(x)
    eta = sp.Function("eta")(x)  # the variation delta q
    a, b, cc = sp.symbols("a b c")
    L = a * D(q, (x, 2)) ** 2 / 2 + b * D(q, x) ** 2 / 2 + cc * q * D(q, x) * D(q, (x, 2))
    F0, F1 = boundary_terms.end_terms(L, q)
    variation = sum((sp.diff(L, _d(q, j)) * _d(eta, j) for j in (0, 1, 2)), sp.Integer(0))
    (el,) = euler_equations(L, [q], [x])
    lhs = sp.diff(F0 * eta + F1 * D(eta, x), x)
    assert sp.expand(lhs - variation + el.lhs * eta) == 0


def test_end_terms_refuse_third_order() -> None:
    with pytest.raises(ValueError, match="order <= 2"):
        boundary_terms.end_terms(D(w, (x, 3)) ** 2, w)


def test_kinetic_energy_and_load_have_no_end_terms() -> None:
    for density in (energy.kinetic_energy_density(), energy.load_work_density()):
        for field in (w, v, theta):
            assert boundary_terms.end_terms(density, field) == (0, 0)


def test_forces_are_vlasov_resultants() -> None:
    """F_d from the energy against Vlasov's resultants (typed here as the reference)."""
    u = v + zM * theta  # lateral deflection of the shear centre M
    My = -E * Jy * D(w, (x, 2))
    Mz = -E * Jz * sp.diff(u, x, 2)
    Qz, Qy = sp.diff(My, x), sp.diff(Mz, x)
    B = -E * CM * D(theta, (x, 2))
    Mx = G * Jd * D(theta, x) + sp.diff(B, x)  # Saint-Venant plus warping torque about M
    expected = {
        "w": Qz,
        "w'": -My,
        "v": Qy,
        "v'": -Mz,
        "theta": Mx + zM * Qy,
        "theta'": -(B + zM * Mz),
    }
    forces = boundary_terms.generalised_forces()
    assert tuple(forces) == boundary_terms.END_DISPLACEMENTS
    for name, ref in expected.items():
        assert sp.expand(forces[name] - ref) == 0, name


@pytest.mark.parametrize("kind", sorted(boundary_terms.SUPPORT_KINDS))
def test_support_kind_chooses_one_member_of_each_pair(kind: str) -> None:
    conds = boundary_terms.end_conditions(kind)
    kinematic = boundary_terms.SUPPORT_KINDS[kind]
    pairs = boundary_terms.conjugate_pairs()
    assert len(conds) == len(pairs) == 6
    for cond, pair in zip(conds, pairs, strict=True):
        expected = pair.kinematic if pair.displacement in kinematic else pair.force
        assert sp.expand(cond - expected) == 0
    # a full section: six independent conditions per end, for every kind
    assert boundary_terms.jet_matrix(conds).rank() == 6
    assert len(boundary_terms.independent_end_conditions(kind)) == 6


def test_support_kinds_as_documented() -> None:
    kinds = boundary_terms.SUPPORT_KINDS
    assert kinds["clamped"] == set(boundary_terms.END_DISPLACEMENTS)
    assert kinds["free"] == set()
    assert kinds["fork"] == {"w", "v", "theta"}
    assert kinds["fork-warping-fixed"] == kinds["fork"] | {"theta'"}


def _eq12_rows() -> sp.Matrix:
    """The paper's Eq. (12) at one end (theta, theta'', v, v''), on the fields of the energy."""
    fields = {thb: theta, vb: v}
    terms = {(fields[f], order) for f, order, _ in paper_equations.eq12_terms()}
    return boundary_terms.jet_matrix([_d(f, order) for f, order in sorted(terms, key=str)])


def _lateral_torsional(conds: tuple[sp.Expr, ...]) -> sp.Matrix:
    return boundary_terms.jet_matrix(conds[2:])  # the pairs of v and theta


def test_fork_is_the_papers_eq12() -> None:
    """Fork (w = v = theta = 0, natural moments and bimoment) spans the same rows as Eq. (12)."""
    ours = _lateral_torsional(boundary_terms.end_conditions("fork"))
    paper = _eq12_rows()
    assert ours.rank() == paper.rank() == 4
    assert ours.col_join(paper).rank() == 4
    # and the vertical pair: w = 0, w'' = 0
    wrows = boundary_terms.jet_matrix(boundary_terms.end_conditions("fork")[:2])
    assert wrows.col_join(boundary_terms.jet_matrix([w, D(w, (x, 2))])).rank() == 2


def test_fork_without_warping_stiffness_is_not_eq12() -> None:
    """C_M = 0: the bimoment about S is z_M times the lateral moment, three conditions remain."""
    conds = boundary_terms.end_conditions("fork", zero=[CM])
    forces = boundary_terms.generalised_forces(zero=[CM])
    assert sp.expand(forces["theta'"] - zM * forces["v'"]) == 0
    assert _lateral_torsional(conds).rank() == 3
    assert _lateral_torsional(conds).col_join(_eq12_rows()).rank() == 4
    assert len(boundary_terms.independent_end_conditions("fork", zero=[CM])) == 5


def test_no_warping_no_offset_drops_the_bimoment() -> None:
    """z_M = C_M = 0: the bimoment vanishes identically; torsion keeps theta = 0 alone."""
    forces = boundary_terms.generalised_forces(zero=[zM, CM])
    assert forces["theta'"] == 0
    assert sp.expand(forces["theta"] - G * Jd * D(theta, x)) == 0
    kept = boundary_terms.independent_end_conditions("fork", zero=[zM, CM])
    assert kept == (w, E * Jy * D(w, (x, 2)), v, E * Jz * D(v, (x, 2)), theta)
