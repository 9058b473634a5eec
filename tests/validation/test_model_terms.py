"""Validation of the optional energy terms (``[model]``) against classical closed forms.

Sources:

* Euler's load and the linear fall of the squared frequency of a sine mode under axial
  compression, ``omega^2 = k^2 (E J k^2 - P) / m``: Timoshenko & Gere, *Theory of elastic
  stability*, 2nd ed. (1961), Sec. 2.1; Timoshenko, Young & Weaver, *Vibration problems in
  engineering*, 4th ed. (1974), Sec. 5.13 (beams under axial forces).
* The flexural-torsional buckling load of a monosymmetric section with forks: the smaller
  root of ``(P_z - P)(P_theta - P) - P^2 z_M^2 / r_0^2 = 0``, ``r_0^2 = (J_y + J_z)/A + z_M^2``,
  ``P_z = pi^2 E J_z / l^2``, ``P_theta = (G J_d + pi^2 E C_M / l^2) / r_0^2`` (Timoshenko &
  Gere 1961, Sec. 5.3, Eq. 5-26 for a section with one axis of symmetry).  Axis convention:
  ``z`` is the axis of symmetry, along which the shear centre M lies at ``z_M`` above the
  centroid S; ``v`` is the lateral deflection (perpendicular to it), bending about ``z`` with
  ``J_z``, so lateral bending couples with torsion (:mod:`ftvib.derivation.terms`); the
  vertical bending ``w`` (``J_y``) buckles alone at Euler's load.
* Rotary inertia: the Rayleigh beam, ``omega^2 = E J k^4 / (m (1 + r^2 k^2))``,
  ``r^2 = varrho J / m`` (Rayleigh, *The theory of sound* (1877), Sec. 186; Timoshenko,
  Young & Weaver 1974, Sec. 5.8).
* The mass centre at the shear centre M (``z_G = z_M``): with ``u = v + z_M theta`` the
  kinetic energy is ``m u_t^2 / 2 + (Theta_M - m z_M^2) theta_t^2 / 2`` and Vlasov's strain
  energy ``E J_z u''^2/2 + E C_M theta''^2/2 + G J_d theta'^2/2`` (Vlasov 1961, Ch. V): the
  pair decouples into lateral bending of M, ``omega^2 = E J_z k^4 / m``, and torsion about M,
  ``omega^2 = (E C_M k^4 + G J_d k^2) / (Theta_M - m z_M^2)``.

Coverage: each law above at 30 digits (mpmath kernels at 40 digits; tolerance 1e-25, the
agreement the issue asks of the determinant and closed form, far above the kernels'
rounding at 40 digits); tension raises every frequency; the mass centre at S (``z_G = 0``)
gives the paper's numbers byte for byte; the determinant and the closed form agree to 25
digits for each term alone and for all together.
"""

from __future__ import annotations

import json
from pathlib import Path

import mpmath
import pytest
from cli_tools import run

from ftvib.codegen import kernel
from ftvib.derivation.cases import model_tag
from ftvib.free.frequencies import coupled_frequencies, vertical_frequencies
from ftvib.free.model_modes import mp_model_args
from ftvib.model.beam import paper_beam
from ftvib.model.terms import ModelTerms

TOL = mpmath.mpf("1e-25")
BEAM = paper_beam()
AREA = 0.62  # m^2, the example; any positive area


def _mp(model: ModelTerms, beam=BEAM) -> tuple:
    return mp_model_args(beam, model)


def _rel(a, b):
    return abs(a - b) / abs(b)


@pytest.mark.parametrize("n", [1, 2, 3])
def test_euler_load_and_linear_fall_of_the_vertical_mode(n: int) -> None:
    """omega_kn^2 falls linearly with the compression P and is 0 at n^2 P_E."""
    k = kernel("omega_k2@axial_force", "mpmath")
    with mpmath.workdps(40):
        B = _mp(ModelTerms(axial_force=-1.0, area=AREA))
        l, E, Jy = B[0], B[1], B[3]
        P_E = mpmath.pi**2 * E * Jy * n**2 / l**2
        w2 = lambda P: k(n, (*B[:11], -P, *B[12:]))  # noqa: E731
        assert abs(w2(P_E)) < TOL * w2(0)
        assert _rel(w2(P_E / 3), w2(0) * 2 / 3) < TOL
        assert w2(-P_E) > w2(0)  # tension raises it


def _timoshenko_load(B: tuple, n: int = 1):
    l, E, G, Jy, Jz, Jd, CM, zM = B[:8]
    A = B[12]
    r02 = (Jy + Jz) / A + zM**2
    Pz = mpmath.pi**2 * E * Jz * n**2 / l**2
    Pt = (G * Jd + mpmath.pi**2 * E * CM * n**2 / l**2) / r02
    # (Pz - P)(Pt - P) - P^2 zM^2 / r02 = a P^2 - b P + c
    a, b, c = 1 - zM**2 / r02, Pz + Pt, Pz * Pt
    return (b - mpmath.sqrt(b * b - 4 * a * c)) / (2 * a)


@pytest.mark.parametrize("n", [1, 2])
def test_flexural_torsional_buckling_load(n: int) -> None:
    """The lower coupled omega^2 of mode n reaches 0 at Timoshenko & Gere's load."""
    k = kernel("omega2_coupled@axial_force", "mpmath")
    with mpmath.workdps(40):
        B = _mp(ModelTerms(axial_force=-1.0, area=AREA))
        P_cr = _timoshenko_load(B, n)
        lower = lambda P: k(n, (*B[:11], -P, *B[12:]))[0]  # noqa: E731
        free = lower(0)
        assert abs(lower(P_cr)) < TOL * free
        assert lower(P_cr * (1 - mpmath.mpf("1e-6"))) > 0 > lower(P_cr * (1 + mpmath.mpf("1e-6")))
        assert lower(-P_cr) > free  # tension raises it
        # the paper's bridge: below Euler's load for w, so the input check uses this one
        assert n > 1 or P_cr < mpmath.pi**2 * B[1] * B[3] / B[0] ** 2


def test_tension_raises_every_frequency() -> None:
    paper = coupled_frequencies(BEAM, 6)
    pulled = coupled_frequencies(BEAM, 6, model=ModelTerms(axial_force=5e7, area=AREA))
    assert all(b.omega > a.omega for a, b in zip(paper, pulled, strict=True))
    v0 = vertical_frequencies(BEAM, 6)
    v1 = vertical_frequencies(BEAM, 6, model=ModelTerms(axial_force=5e7, area=AREA))
    assert all(b.omega > a.omega for a, b in zip(v0, v1, strict=True))


@pytest.mark.parametrize("n", [1, 2, 5, 40])
def test_rotary_inertia_is_the_rayleigh_beam(n: int) -> None:
    k = kernel("omega_k2@rotary_inertia", "mpmath")
    with mpmath.workdps(40):
        B = _mp(ModelTerms(density=7850.0))
        l, E, Jy, m, rho = B[0], B[1], B[3], B[8], B[13]
        kn = n * mpmath.pi / l
        r2 = rho * Jy / m
        assert _rel(k(n, B), E * Jy * kn**4 / (m * (1 + r2 * kn**2))) < TOL


@pytest.mark.parametrize("n", [1, 3])
def test_mass_centre_at_the_shear_centre_decouples(n: int) -> None:
    beam = BEAM.with_(ThetaM=60000.0)  # ThetaM > m zM^2: the moment about M is positive
    k = kernel("omega2_coupled@mass_centre", "mpmath")
    with mpmath.workdps(40):
        # zG = zM exactly: the same decimal as the beam's zM (its double differs by 1e-16)
        zG = ModelTerms(mass_centre=BEAM.zM, exact={"mass_centre": BEAM.exact["zM"]})
        B = _mp(zG, beam)
        l, E, G, Jy, Jz, Jd, CM, zM, m, ThetaM = B[:10]
        kn = n * mpmath.pi / l
        bending = E * Jz * kn**4 / m
        torsion = (E * CM * kn**4 + G * Jd * kn**2) / (ThetaM - m * zM**2)
        got = sorted(k(n, B))
        for a, b in zip(got, sorted([bending, torsion]), strict=True):
            assert _rel(a, b) < TOL


def test_mass_centre_at_s_gives_the_papers_numbers(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    base = run(capsys, "config", "--show")[1]
    path = tmp_path / "zG0.toml"
    path.write_text(base + '\n[model]\nmass_centre = "0 m"\n')
    for method in ("closed-form", "determinant"):
        plain = json.loads(run(capsys, "frequencies", "--json", "--method", method)[1])
        model = json.loads(
            run(capsys, "frequencies", "--json", "--method", method, "--config", str(path))[1]
        )
        assert model.pop("model") == {"terms": [], "mass_centre": 0.0, "from_section": []}
        assert model == plain


MODELS = {
    "mass_centre": ModelTerms(mass_centre=0.4),
    "axial_force": ModelTerms(axial_force=-6e7, area=AREA),
    "rotary_inertia": ModelTerms(density=7850.0),
    "all": ModelTerms(mass_centre=-0.3, axial_force=-6e7, area=AREA, density=7850.0),
}


@pytest.mark.parametrize("name", list(MODELS))
def test_determinant_and_closed_form_agree_to_25_digits(name: str) -> None:
    model = MODELS[name]
    closed = coupled_frequencies(BEAM, 5, 30, "closed-form", model)
    det = coupled_frequencies(BEAM, 5, 30, "determinant", model)
    paper = coupled_frequencies(BEAM, 5, 30, "closed-form")
    for a, b, c in zip(closed, det, paper, strict=True):
        assert (a.n, a.branch) == (b.n, b.branch)
        with mpmath.workdps(40):
            assert _rel(mpmath.mpf(a.omega_digits), mpmath.mpf(b.omega_digits)) < TOL
        assert a.omega_digits != c.omega_digits  # the term changes the frequency


def _fork_determinant(model: ModelTerms, omega):
    """det of the fork conditions at both ends of one member (kernels ``member_*@<tag>``):
    ``w = v = theta = 0`` (rows of D) and the forces conjugate to ``w', v', theta'`` zero
    (rows of F), on ``y(0)`` and on ``y(l) = expm(A l) y(0)``."""
    tag = model_tag(model.names)
    B = _mp(model)
    A = mpmath.matrix(12, 12)
    for i, a in enumerate(kernel(f"member_state@{tag}", "mpmath")(omega, B)):
        A[i // 12, i % 12] = a
    ends = kernel(f"member_ends@{tag}", "mpmath")(omega, B)
    rows = [
        ends[12 * r : 12 * r + 12] if r % 2 == 0 else ends[72 + 12 * r : 84 + 12 * r]
        for r in range(6)
    ]
    C = mpmath.matrix(rows)
    T = mpmath.expm(A * B[0])
    CT = C * T
    M = mpmath.matrix(12, 12)
    for i in range(6):
        for j in range(12):
            M[i, j], M[6 + i, j] = C[i, j], CT[i, j]
    return mpmath.det(M)


@pytest.mark.parametrize("name", list(MODELS))
def test_member_matrices_on_forks_give_the_closed_form(name: str) -> None:
    """The member's derived state matrix and end relations (with the kinetic parts of the
    end forces) vanish the fork determinant at the closed-form frequencies: the exact route's
    derivation agrees with the sine modes."""
    model = MODELS[name]
    digits = [
        vertical_frequencies(BEAM, 1, 30, model=model)[0].omega_digits,
        coupled_frequencies(BEAM, 1, 30, model=model)[0].omega_digits,
    ]
    with mpmath.workdps(40):
        for omega in map(mpmath.mpf, digits):
            near = abs(_fork_determinant(model, omega * (1 + mpmath.mpf("1e-3"))))
            assert abs(_fork_determinant(model, omega)) < mpmath.mpf("1e-20") * near


def test_mass_centre_from_the_section_is_the_sections_estimate() -> None:
    """``mass_centre = "section"``: the model's coupled frequencies equal the two-by-two
    pencil with the cross term solved here (the paper's stiffness kernel ``modal_KM`` and the
    mass matrix ``(l/2) [[m, m d], [m d, ThetaM]]`` typed as the reference), an independent
    route; double precision (rel. 1e-12)."""
    import numpy as np
    import scipy.linalg

    from ftvib.codegen import kernel
    from ftvib.free.sine_modes import beam_args
    from ftvib.input.config import parse_config

    path = Path(__file__).parents[2] / "examples" / "plate_girder_section.toml"
    text = path.read_text() + '\n[model]\nmass_centre = "section"\n'
    config = parse_config(text, "section.toml")
    assert config.model is not None and config.section is not None
    modes = coupled_frequencies(config.beam, 12, model=config.model)
    beam, d = config.beam, config.section.mass.offset
    expected = []
    for n in (1, 2, 3):
        K11, K12, K22, _, _ = (float(q) for q in kernel("modal_KM")(n, beam_args(beam)))
        M = beam.span / 2 * np.array([[beam.m, beam.m * d], [beam.m * d, beam.ThetaM]])
        lam = scipy.linalg.eigh(np.array([[K11, K12], [K12, K22]]), M, eigvals_only=True)
        expected += list(np.sqrt(lam))
    expected.sort()
    got = sorted(m.omega for m in modes if m.n <= 3)
    assert got == pytest.approx(expected, rel=1e-12)
