"""Degenerate sections (zM, CM or Jd zero): the reduced problems, both routes, the limits.

Sources: V.Z. Vlasov, Thin-walled elastic beams, 2nd ed. (1961), and S.P. Timoshenko &
J.M. Gere, Theory of elastic stability, 2nd ed. (1961), Ch. 5, for the decoupled problems
of ``zM = 0`` (lateral bending ``omega^2 = E Jz k^4 / m``; torsion ``omega^2 = (E CM k^4 +
G Jd k^2) / ThetaM``, Saint-Venant torsion ``omega^2 = G Jd k^2 / ThetaM`` without
warping); the paper (Michaltsos et al., J. Sound Vib. 280, 2005), Eqs. (5b)-(5c) with sine
modes, for the coupled ones; W.D. Pilkey, Analysis and design of elastic beams (2002), for
the end conditions.  The reference frequencies are typed here from those sources in mpmath
from the decimal strings of the input (1 kp = 9.80665 N exactly), not taken from the
package.

Coverage:
- the derived order of each reduced equation (8; 6 for CM = 0; 4 + 4 for zM = 0; 4 + 2 for
  zM = CM = 0; Jd = 0 lowers nothing) and of the whole lateral-torsional system, with as
  many independent end conditions as half the order, for every support kind that the
  reduced energy can carry (a warping restraint needs warping stiffness);
- CM = Jd = 0 is a mechanism (no strain energy for a rotation about M) and is refused,
  by the derivation, the Beam and the CLI (exit 2, one line naming the field);
- each degenerate section: the determinant route (exact input, 30 digits) agrees with the
  closed form and with the typed reference to 25 digits;
- each limit approached continuously, at the order derived for fork supports (the sine
  modes are exact for every value, the frequencies analytic in CM, Jd and zM^2): CM and Jd
  O(value) with the first-order (Rayleigh) coefficient, zM O(zM^2);
- the solver's table of problems is the derivation's.
"""

from __future__ import annotations

from pathlib import Path

import mpmath
import pytest
import sympy as sp
from cli_tools import run
from paper_input import PAPER_STRINGS

from ftvib.derivation import boundary_terms, degenerate, energy
from ftvib.derivation.symbols import CM, Jd, theta, v, w, x, zM
from ftvib.free.determinant import problems
from ftvib.free.determinant.roots import find_roots
from ftvib.free.frequencies import coupled_frequencies
from ftvib.input.config import default_config_text, load_config
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError

UNITS = {"Jd": "m^4", "CM": "m^6", "zM": "m"}
SECTIONS = {
    "zM=0": {"zM": "0"},
    "CM=0": {"CM": "0"},
    "Jd=0": {"Jd": "0"},
    "zM=CM=0": {"zM": "0", "CM": "0"},
    "zM=Jd=0": {"zM": "0", "Jd": "0"},
}
COUNT = 6
DIGITS = 30


def reference(zero: dict[str, str], count: int, dps: int = 60) -> list[mpmath.mpf]:
    """The ``count`` lowest coupled frequencies from Eqs. (5b)-(5c) with sine modes.

    ``| E Jz k^4 - m w^2, E Jz zM k^4 ; E Jz zM k^4, E (CM + zM^2 Jz) k^4 + G Jd k^2 -
    ThetaM w^2 | = 0`` per ``n``; for ``zM = 0`` its two roots are the lateral and the
    torsional frequency of Vlasov's decoupled problems.
    """
    with mpmath.workdps(dps):
        b = {
            k: mpmath.mpf(zero.get(k, val)) * mpmath.mpf(f) for k, (val, f) in PAPER_STRINGS.items()
        }
        out = []
        for n in range(1, count + 1):
            k = n * mpmath.pi / b["span"]
            a11 = b["E"] * b["Jz"] * k**4
            a12 = b["E"] * b["Jz"] * b["zM"] * k**4
            a22 = b["E"] * (b["CM"] + b["zM"] ** 2 * b["Jz"]) * k**4 + b["G"] * b["Jd"] * k**2
            A = b["m"] * b["ThetaM"]
            B = -(b["m"] * a22 + b["ThetaM"] * a11)
            C = a11 * a22 - a12**2
            disc = mpmath.sqrt(B**2 - 4 * A * C)
            out += [mpmath.sqrt((-B - disc) / (2 * A)), mpmath.sqrt((-B + disc) / (2 * A))]
        return sorted(out)[:count]


def config_file(tmp_path: Path, zero: dict[str, str]) -> Path:
    lines = []
    for line in default_config_text().splitlines():
        key = line.split("=")[0].strip()
        if key in zero:
            line = f'{key} = "{zero[key]} {UNITS[key]}"'
        lines.append(line)
    path = tmp_path / "degenerate.toml"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def exact_beam(tmp_path: Path, zero: dict[str, str]) -> Beam:
    beam = load_config(config_file(tmp_path, zero)).beam
    assert beam.all_exact
    return beam


# ------------------------------------------------------------------ derivation


@pytest.mark.parametrize(
    ("name", "order", "conditions"),
    [("paper", 8, 4), ("CM0", 6, 3), ("zM0_lateral", 4, 2), ("zM0_torsion", 4, 2)]
    + [("zM0_CM0_torsion", 2, 1)],
)
def test_reduced_order_and_condition_count(name: str, order: int, conditions: int) -> None:
    problem = degenerate.reduced_problem(name)
    assert problem.order == order
    assert len(problem.charpoly) == order // 2 + 1
    assert len(problem.conditions) == len(problem.operators) == conditions == order // 2


@pytest.mark.parametrize(
    ("zero", "order"),
    [((), 8), (("CM",), 6), (("Jd",), 8), (("zM",), 8), (("zM", "CM"), 6), (("zM", "Jd"), 8)],
)
def test_system_order_is_the_sum_of_the_problems(zero: tuple[str, ...], order: int) -> None:
    """The determinant of the operator matrix of (5b)-(5c) has the order of its problems."""
    names = degenerate.CASES[frozenset(zero)]
    assert degenerate.system_order(frozenset(zero)) == order
    assert sum(degenerate.reduced_problem(n).order for n in names) == order


def test_paper_problem_is_eq9_with_eq12() -> None:
    """No zero: Eq. (10)'s coefficients, and fork conditions spanning Eq. (12) modulo Eq. (11)."""
    from ftvib.derivation import boundary, elimination
    from ftvib.derivation.symbols import rho

    problem = degenerate.reduced_problem("paper")
    eq10 = elimination.coefficients().values()
    assert all(sp.simplify(a - b) == 0 for a, b in zip(problem.charpoly, eq10, strict=True))
    poly = sp.Poly(elimination.characteristic_polynomial(), rho)

    def rows(ops: list[sp.Expr]) -> sp.Matrix:
        rems = [sp.Poly(o, rho).rem(poly) for o in ops]
        return sp.Matrix([[r.coeff_monomial(rho**j) for j in range(8)] for r in rems])

    ours, paper = rows(list(problem.operators)), rows(boundary.operator_symbols())
    assert ours.rank(simplify=True) == paper.rank(simplify=True) == 4
    assert ours.col_join(paper).rank(simplify=True) == 4


def test_cm0_drops_the_eighth_derivative() -> None:
    """CM = 0: Eq. (9) is of order six and its coefficients are Eq. (10)'s at CM = 0."""
    paper = degenerate.reduced_problem("paper").charpoly
    cm0 = degenerate.reduced_problem("CM0").charpoly
    assert sp.simplify(paper[0].subs(CM, 0)) == 0
    assert all(sp.simplify(a - b.subs(CM, 0)) == 0 for a, b in zip(cm0, paper[1:], strict=True))


def test_zM0_decouples_into_vlasov_problems() -> None:
    from ftvib.derivation.symbols import E, G, Jz, ThetaM, m, omega

    s = sp.Symbol("s")

    def poly(name: str) -> sp.Expr:
        coeffs = degenerate.reduced_problem(name).charpoly
        return sum(c * s ** (len(coeffs) - 1 - i) for i, c in enumerate(coeffs))

    assert sp.expand(poly("zM0_lateral") - (E * Jz * s**2 - m * omega**2)) == 0
    torsion = poly("zM0_torsion")
    assert sp.expand(torsion - (E * CM * s**2 - G * Jd * s - ThetaM * omega**2)) == 0
    assert sp.expand(poly("zM0_CM0_torsion") - (-G * Jd * s - ThetaM * omega**2)) == 0


@pytest.mark.parametrize(("problem", "extra"), [("paper", "Jd"), ("zM0_torsion", "Jd")])
def test_zero_Jd_lowers_nothing(problem: str, extra: str) -> None:
    assert degenerate.same_problem(problem, extra)


def test_zero_CM_lowers_the_paper_problem() -> None:
    assert not degenerate.same_problem("paper", "CM")


#: Support kind -> whether each reduced problem can carry it (its independent conditions
#: are half its order): a warping restraint theta' = 0 needs warping stiffness.
CARRIES = {
    "fork": {"paper": True, "CM0": True, "zM0_lateral": True, "zM0_torsion": True}
    | {"zM0_CM0_torsion": True},
    "free": {"paper": True, "CM0": True, "zM0_lateral": True, "zM0_torsion": True}
    | {"zM0_CM0_torsion": True},
    "clamped": {"paper": True, "CM0": False, "zM0_lateral": True, "zM0_torsion": True}
    | {"zM0_CM0_torsion": False},
    "fork-warping-fixed": {"paper": True, "CM0": False, "zM0_lateral": True}
    | {"zM0_torsion": True, "zM0_CM0_torsion": False},
}


@pytest.mark.parametrize("kind", sorted(boundary_terms.SUPPORT_KINDS))
def test_boundary_terms_of_each_support_kind(kind: str) -> None:
    for name, carried in CARRIES[kind].items():
        if carried:
            problem = degenerate.reduced_problem(name, kind)
            assert 2 * len(problem.conditions) == problem.order, (kind, name)
        else:
            with pytest.raises(ValueError, match="independent conditions"):
                degenerate.reduced_problem(name, kind)


def test_cm0_fork_conditions_are_v_moment_theta() -> None:
    """CM = 0 fork: v = 0, M_z = 0, theta = 0; the bimoment about S repeats z_M M_z."""
    forces = boundary_terms.generalised_forces(zero=[CM])
    assert sp.expand(forces["theta'"] - zM * forces["v'"]) == 0
    problem = degenerate.reduced_problem("CM0")
    assert len(problem.conditions) == 3
    assert problem.conditions[2] == problem.unknown  # theta = 0


def test_no_torsional_stiffness_is_a_mechanism() -> None:
    """CM = Jd = 0: U vanishes for v = -zM theta, every theta(x): not admissible."""
    U = energy.strain_energy_density().subs({CM: 0, Jd: 0}).subs(w, 0)
    f = sp.Function("f")(x)
    U = U.subs({v: -zM * f, theta: f}).doit()
    assert sp.simplify(U) == 0
    assert not degenerate.admissible(frozenset({"CM", "Jd"}))
    assert all(degenerate.admissible(z) for z in degenerate.CASES)


def test_solver_problems_are_the_derivations() -> None:
    for names in degenerate.CASES.values():
        for name in names:
            assert 2 * problems.problem(name).size == degenerate.reduced_problem(name).order


# ------------------------------------------------------------------ both routes, 25 digits


@pytest.mark.parametrize("section", sorted(SECTIONS))
def test_both_routes_agree_to_25_digits(section: str, tmp_path: Path) -> None:
    """Determinant (reduced problems) = closed form = typed reference, exact input."""
    zero = SECTIONS[section]
    beam = exact_beam(tmp_path, zero)
    det = coupled_frequencies(beam, COUNT, DIGITS, "determinant")
    closed = coupled_frequencies(beam, COUNT, DIGITS, "closed-form")
    ref = reference(zero, COUNT)
    with mpmath.workdps(60):
        for d, c, r in zip(det, closed, ref, strict=True):
            assert (d.n, d.branch) == (c.n, c.branch)
            # each string has 30 significant digits from 40-digit arithmetic: 25 is safe
            assert abs(mpmath.mpf(d.omega_digits) / r - 1) < mpmath.mpf("1e-25"), section
            assert abs(mpmath.mpf(c.omega_digits) / r - 1) < mpmath.mpf("1e-25"), section


def test_cli_determinant_for_a_degenerate_section(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    path = config_file(tmp_path, {"zM": "0", "CM": "0"})
    code, out, err = run(capsys, "frequencies", "--config", str(path), "--method", "determinant")
    assert (code, err) == (0, "")
    assert "4x4 and 2x2 determinants of the reduced problems for CM = 0, zM = 0" in out


def test_cli_refuses_no_torsional_stiffness(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    path = config_file(tmp_path, {"CM": "0", "Jd": "0"})
    for method in ("closed-form", "determinant"):
        code, out, err = run(capsys, "frequencies", "--config", str(path), "--method", method)
        assert (code, out) == (2, "")
        assert err.startswith("ftvib: error: beam.Jd: ") and err.count("\n") == 1


def test_beam_refuses_negative_and_torsionless() -> None:
    beam = load_config(None).beam
    for changes, field in (({"CM": -1.0}, "beam.CM"), ({"CM": 0.0, "Jd": 0.0}, "beam.Jd")):
        with pytest.raises(InputError) as info:
            beam.with_(**changes)
        assert info.value.field == field


# ------------------------------------------------------------------ limits


def _rel(a: object, b: object) -> mpmath.mpf:
    return abs(mpmath.mpf(a) / mpmath.mpf(b) - 1)


@pytest.mark.parametrize(("field", "small"), [("CM", 1e-8), ("Jd", 1e-10)])
def test_limit_is_first_order_with_rayleigh_coefficient(field: str, small: float) -> None:
    """CM -> 0, Jd -> 0 with fork supports: omega is analytic (the sine modes stay exact).

    First order (Rayleigh): d(omega^2) / d(CM) = E k^4 Psi^2 / (m Z^2 + ThetaM Psi^2),
    d(omega^2) / d(Jd) = G k^2 Psi^2 / (...), with the mode (Z, Psi) of the reduced
    problem; the relative difference is O(value), twice as large for twice the value.
    """
    base = load_config(None).beam
    zero = find_roots(base.with_(**{field: 0.0}), 3, 25)
    near = find_roots(base.with_(**{field: small}), 3, 25)
    twice = find_roots(base.with_(**{field: 2 * small}), 3, 25)
    closed = coupled_frequencies(base.with_(**{field: 0.0}), 3)
    with mpmath.workdps(30):
        for z, a, b, c in zip(zero, near, twice, closed, strict=True):
            assert z.n == a.n == b.n == c.n
            k = c.n * mpmath.pi / base.span
            r = c.lateral_per_rotation  # Z / Psi of the reduced problem's mode
            stiff = base.E * k**4 if field == "CM" else base.G * k**2
            slope = stiff / (base.m * r**2 + base.ThetaM) / (2 * z.omega**2)  # d ln omega
            d1, d2 = _rel(a.omega, z.omega), _rel(b.omega, z.omega)
            # second-order terms are d1 times smaller: 1e-4 covers d1 < 1e-5 with margin
            assert abs(d1 / (slope * small) - 1) < 1e-4, (field, c.n)
            assert abs(d2 / d1 - 2) < 1e-4  # O(value), not O(sqrt(value))


def test_zM_limit_is_second_order() -> None:
    """zM -> 0: omega depends on zM^2 (a mirrored section has the same frequencies)."""
    base = load_config(None).beam
    zero = find_roots(base.with_(zM=0.0), 4, 25)
    near = find_roots(base.with_(zM=1e-4), 4, 25)
    twice = find_roots(base.with_(zM=2e-4), 4, 25)
    mirror = find_roots(base.with_(zM=-1e-4), 4, 25)
    with mpmath.workdps(30):
        for z, a, b, m in zip(zero, near, twice, mirror, strict=True):
            d1, d2 = _rel(a.omega, z.omega), _rel(b.omega, z.omega)
            assert 0 < d1 < 1e-6
            assert abs(d2 / d1 - 4) < 1e-3  # O(zM^2): the fourth-order term is d1 smaller
            assert _rel(m.omega, a.omega) < mpmath.mpf("1e-24")


@pytest.mark.parametrize("section", ["CM=0", "Jd=0", "zM=CM=0"])
def test_finite_elements_agree(section: str) -> None:
    """The independent Hermite-element check (energies only, no Eq. 8) on the same sections."""
    import numpy as np
    import scipy.linalg

    from ftvib.checks.beam_fe import fem_matrices

    changes = {name: 0.0 for name in SECTIONS[section]}
    beam = load_config(None).beam.with_(**changes)
    K, M, _, _ = fem_matrices(beam, 40)
    fe = np.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True))
    exact = sorted(
        [c.omega for c in coupled_frequencies(beam, 4)]
        + [float(np.sqrt(beam.E * beam.Jy / beam.m) * (n * np.pi / beam.span) ** 2) for n in (1, 2)]
    )
    # Hermite cubics, 40 elements: the discretisation error of these low modes is below 1e-6
    # (measured); 1e-5 leaves a margin and still fails for a missing or shifted mode.
    np.testing.assert_allclose(np.sort(fe)[: len(exact)][:4], exact[:4], rtol=1e-5)
