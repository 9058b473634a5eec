"""Validation of the symbolic derivation against the paper's printed equations and physics.

Source: Michaltsos, Sarantithou & Sophianopoulos, J. Sound Vib. 280 (2005) 479-494,
Eqs. (5), (7)-(12), (16), (18), (19).  Symbolic results are compared by
``simplify(a - b) == 0`` (exact: no tolerance).

Coverage (limit cases and laws):
- every audited printed equation gets the expected status; a deliberately altered
  printed equation is reported as ``differs`` (the audit can fail);
- zM -> 0 decouples torsion from lateral bending (Eqs. 5b-c);
- sin(n pi x / l) solves the eighth-order equation (9) and satisfies the boundary
  conditions (12) exactly when omega^2 is a root of the frequency quadratic;
- the stable frequency roots have the sum and product of the quadratic (Vieta) and the
  modal matrices reproduce Eq. (11) at rho = i k;
- the stable Duhamel form equals the integral and its resonant limit.
"""

from __future__ import annotations

import pytest
import sympy as sp

from ftvib.derivation import (
    boundary,
    compare_printed,
    elimination,
    forced,
    modal,
    motion,
    paper_equations,
)
from ftvib.derivation.symbols import (
    Omega,
    c,
    k,
    l,
    n,
    omega,
    rho,
    t,
    thb,
    theta,
    v,
    x,
    zM,
)

EXPECTED_STATUS = {
    "5": "identical",
    "8": "identical",
    "9": "identical",
    "10": "identical",
    "11": "identical",
    "12": "identical",
    "16": "identical",
    # Paper's (18b) prints omega_sigma_n^2 Phi(t) without the index n: a misprint.
    "18": "differs",
    "19": "identical",
}


@pytest.mark.parametrize("label", list(EXPECTED_STATUS))
def test_printed_equation_status(label: str) -> None:
    (entry,) = compare_printed.audit_equations((label,))
    assert entry.status == EXPECTED_STATUS[label], entry.note


def test_audit_detects_an_altered_coefficient(monkeypatch: pytest.MonkeyPatch) -> None:
    """A wrong gamma in the 'printed' Eq. (10) must be reported, naming the coefficient."""
    original = paper_equations.eq10

    def altered() -> dict[str, sp.Expr]:
        co = original()
        co["gamma"] = co["gamma"] * 2
        return co

    monkeypatch.setattr(paper_equations, "eq10", altered)
    (entry,) = compare_printed.audit_equations(("10",))
    assert entry.status == "differs"
    assert "gamma" in entry.note


def test_audit_detects_an_altered_equation_of_motion(monkeypatch: pytest.MonkeyPatch) -> None:
    original = paper_equations.eq5

    def altered() -> list[sp.Eq]:
        eqs = original()
        return [eqs[0], eqs[1], sp.Eq(eqs[2].lhs + theta, 0)]

    monkeypatch.setattr(paper_equations, "eq5", altered)
    (entry,) = compare_printed.audit_equations(("5",))
    assert entry.status == "differs"


def test_zM_zero_decouples_lateral_and_torsion() -> None:
    _, eq_b, eq_c = motion.equations_of_motion(loaded=False)
    assert not eq_b.lhs.subs(zM, 0).has(theta)
    assert not eq_c.lhs.subs(zM, 0).has(v)


def test_coefficients_match_the_printed_list_exactly() -> None:
    co = elimination.coefficients()
    for name, expr in paper_equations.eq10().items():
        assert sp.simplify(co[name] - expr) == 0, name


def test_sine_mode_solves_eighth_order_equation() -> None:
    """thetabar = sin(k x) reduces Eq. (9) to sin(k x) times the frequency quadratic."""
    eq9 = elimination.eighth_order_equation()
    reduced = sp.simplify(eq9.subs(thb, sp.sin(k * x)).doit() / sp.sin(k * x))
    quad = modal.frequency_quadratic().as_expr().subs(modal.W2, omega**2)
    assert sp.simplify(reduced + quad) == 0 or sp.simplify(reduced - quad) == 0


def test_sine_mode_satisfies_boundary_conditions() -> None:
    """Every operator of Eq. (12) applied to sin(n pi x / l) vanishes at x = 0 and x = l."""
    mode = sp.sin(n * sp.pi * x / l)
    for op in boundary.boundary_operators():
        applied = op.subs(thb, mode).doit()
        for at in (0, l):
            assert sp.simplify(applied.subs(x, at)) == 0


def test_stable_roots_satisfy_vieta() -> None:
    lower, upper = modal.coupled_frequencies_squared()
    a, b, cc = modal.frequency_quadratic().all_coeffs()
    assert sp.simplify(lower + upper + b / a) == 0
    assert sp.simplify(lower * upper - cc / a) == 0


def test_modal_matrices_reproduce_characteristic_polynomial() -> None:
    K, M = modal.modal_matrices()
    det = sp.expand((K - omega**2 * M).det())
    p11 = elimination.characteristic_polynomial().subs(rho, sp.I * k)
    ratio = sp.simplify(det / p11)
    assert ratio.free_symbols <= {l, zM} and not ratio.has(omega)


def test_uncoupled_limit_frequencies() -> None:
    """zM = 0: lateral E Jz k^4 / m and torsional (E CM k^4 + G Jd k^2)/ThetaM (Vlasov)."""
    from ftvib.derivation.symbols import CM, E, G, Jd, Jz, ThetaM, m

    lat = E * Jz * k**4 / m
    tor = (E * CM * k**4 + G * Jd * k**2) / ThetaM
    lower, upper = modal.coupled_frequencies_squared()
    roots = {sp.simplify(lower.subs(zM, 0)), sp.simplify(upper.subs(zM, 0))}
    # Which root is which depends on the parameters; as a set they are the two.
    prod = sp.simplify((lower * upper).subs(zM, 0) - lat * tor)
    total = sp.simplify((lower + upper).subs(zM, 0) - lat - tor)
    assert prod == 0 and total == 0 and len(roots) == 2


def test_duhamel_stable_form_equals_integral_and_limit() -> None:
    I = forced.duhamel_integral()
    stable = forced.duhamel_stable()
    # Equal as functions: write sinc(z) = sin(z)/z, expand the half-angle products, exactly.
    unsinc = stable.replace(sp.sinc, lambda z: sp.sin(z) / z)
    assert sp.simplify(sp.expand_trig(sp.together(unsinc - I))) == 0
    # At Omega = omega, sinc(0) = 1 gives the resonant limit of the integral.
    res = forced.duhamel_resonant()
    assert sp.simplify(stable.subs(Omega, omega) - res) == 0


def test_duhamel_solves_modal_equation() -> None:
    """I'' + omega^2 I = omega sin(Omega t), I(0) = I'(0) = 0 (Eq. 19 solves Eq. 18)."""
    I = forced.duhamel_integral()
    assert sp.simplify(sp.diff(I, t, 2) + omega**2 * I - omega * sp.sin(Omega * t)) == 0
    assert sp.simplify(I.subs(t, 0)) == 0
    assert sp.simplify(sp.diff(I, t).subs(t, 0)) == 0


def test_free_phase_is_continuous_at_exit() -> None:
    free = forced.duhamel_free()
    stable = forced.duhamel_stable()
    at_exit = free.subs(t, forced.t_e) - stable.subs(t, forced.t_e)
    assert sp.simplify(at_exit) == 0
    rate = sp.diff(free, t).subs(t, forced.t_e) - forced.duhamel_rate_stable().subs(t, forced.t_e)
    assert sp.simplify(rate) == 0
    # Homogeneous after exit.
    assert sp.simplify(sp.diff(free, t, 2) + omega**2 * free) == 0


def test_modal_load_is_the_sifted_dirac() -> None:
    """Eq. (18a) right side 2P/(m l) sin(n pi c t / l) (sifting property of delta)."""
    from ftvib.derivation.symbols import P, m

    eq_a, _ = forced.modal_equations()
    assert sp.simplify(eq_a.rhs - 2 * P / (m * l) * sp.sin(k * c * t)) == 0
