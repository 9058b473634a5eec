"""Validation of the Hermite-cubic elements derived from the functional (:mod:`ftvib.derivation.elements`).

Sources
-------
* The textbook element matrices of the Euler-Bernoulli beam (Przemieniecki, *Theory of Matrix
  Structural Analysis*, McGraw-Hill, 1968, Ch. 5 Eq. 5.19 and Ch. 11 Eq. 11.30; Cook et al.,
  *Concepts and Applications of Finite Element Analysis*, 4th ed., 2002, Sec. 2.6 and
  18.4): stiffness ``(EJ/h^3) [[12, 6h, -12, 6h], ...]``, consistent mass
  ``(m h / 420) [[156, 22h, 54, -13h], ...]`` and ``int N'^T N' dx = (1/30h) [[36, 3h, -36,
  3h], ...]`` (the geometric stiffness of a beam-column, Przemieniecki Eq. 15.18), typed
  below as the reference.
* Euler's buckling load ``P = pi^2 E J / l^2`` of a pinned column (Timoshenko & Gere, *Theory
  of Elastic Stability*, 2nd ed., 1961, Sec. 2.2).
* The flexural-torsional buckling load of a monosymmetric section on forks: the smaller root
  of ``(P_z - P)(P_theta - P) - P^2 zM^2 / r0^2 = 0`` with ``P_z = pi^2 E Jz / l^2``,
  ``P_theta = (G Jd + pi^2 E CM / l^2) / r0^2``, ``r0^2 = (Jy + Jz)/A + zM^2`` (Timoshenko &
  Gere 1961, Sec. 5.3, Eq. 5.28).  Axes: ``Jz`` is the moment of the lateral deflection ``v``
  (the paper's convention, Fig. 1: ``y`` lateral, ``z`` vertical), so Timoshenko & Gere's
  ``P_y`` (buckling about the axis of symmetry) is this ``P_z``; ``zM`` lies on the axis of
  symmetry, as ``y_0`` there.
* The Rayleigh beam, rotary inertia of bending: ``omega^2 = E J k^4 / (m (1 + r^2 k^2))``
  with ``r^2 = varrho J / m`` (Rayleigh, *The Theory of Sound*, 1877, Sec. 186; Han, Benaroya
  & Wei, *J. Sound Vib.* 225 (1999) 935, Eq. 47 without shear).
* A mass centre at the shear centre M (``zG = zM``) makes the kinetic energy diagonal in the
  shear-centre deflection ``u = v + zM theta`` and ``theta`` (``T = m/2 u'^2 + (ThetaM - m
  zM^2)/2 theta'^2``, :mod:`ftvib.derivation.terms`), so lateral bending decouples from
  torsion: ``omega^2 = E Jz k^4 / m`` is a frequency of the coupled block.
* Hermite cubics converge in eigenvalues at the rate ``h^4`` (Strang & Fix, *An Analysis of
  the Finite Element Method*, 1973, Sec. 6.3: ``h^{2(k+1-m)}``, ``k = 3``, ``2m = 4``).

Coverage: the paper's element matrices symbolically equal to the textbook ones; the matrices
with every term reduce to the paper's at zero data (symbolically) and, evaluated by the
kernel, to the textbook matrices to rounding; Euler's and the flexural-torsional buckling
loads and the Rayleigh-beam frequency converge at the order ``h^4``; the mass centre at M
decouples lateral bending; tension raises, compression lowers the frequencies.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg
import sympy as sp

from ftvib import paper_beam
from ftvib.checks import fe_assembly
from ftvib.checks.fe_frequencies import fem_frequencies, supported_blocks
from ftvib.derivation import elements
from ftvib.derivation.symbols import CM, A, E, G, Jd, Jy, Jz, N, ThetaM, m, varrho, zG, zM
from ftvib.model.supports import Supports
from ftvib.model.terms import ModelTerms

MESHES = (4, 8, 16, 32)
AREA = 0.62  # m^2, the example area of the paper's bridge (polar radius about M)


def textbook(h: sp.Expr) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """Przemieniecki's 4 x 4 bending stiffness, consistent mass and slope matrices (per unit EJ, m, GJ)."""
    kb = sp.Matrix(
        [[12, 6 * h, -12, 6 * h], [6 * h, 4 * h**2, -6 * h, 2 * h**2],
         [-12, -6 * h, 12, -6 * h], [6 * h, 2 * h**2, -6 * h, 4 * h**2]]
    ) / h**3  # fmt: skip
    mm = sp.Matrix(
        [[156, 22 * h, 54, -13 * h], [22 * h, 4 * h**2, 13 * h, -3 * h**2],
         [54, 13 * h, 156, -22 * h], [-13 * h, -3 * h**2, -22 * h, 4 * h**2]]
    ) * h / 420  # fmt: skip
    kg = sp.Matrix(
        [[36, 3 * h, -36, 3 * h], [3 * h, 4 * h**2, -3 * h, -(h**2)],
         [-36, -3 * h, 36, -3 * h], [3 * h, -(h**2), -3 * h, 4 * h**2]]
    ) / (30 * h)  # fmt: skip
    return kb, mm, kg


def paper_element(h: sp.Expr) -> tuple[sp.Matrix, sp.Matrix]:
    """The paper's element (12 dofs, order w, w', v, v', theta, theta' per node) from the textbook blocks."""
    kb, mm, kg = textbook(h)
    loc = {f: [c, c + 1, c + 6, c + 7] for f, c in (("w", 0), ("v", 2), ("theta", 4))}
    K, M = sp.zeros(12, 12), sp.zeros(12, 12)

    def add(target: sp.Matrix, a: str, b: str, block: sp.Matrix) -> None:
        for i, r in enumerate(loc[a]):
            for j, c in enumerate(loc[b]):
                target[r, c] += block[i, j]

    add(K, "w", "w", E * Jy * kb)
    add(K, "v", "v", E * Jz * kb)
    add(K, "v", "theta", E * Jz * zM * kb)
    add(K, "theta", "v", E * Jz * zM * kb)
    add(K, "theta", "theta", (E * CM + E * Jz * zM**2) * kb + G * Jd * kg)
    add(M, "w", "w", m * mm)
    add(M, "v", "v", m * mm)
    add(M, "theta", "theta", ThetaM * mm)
    return K, M


def test_paper_element_is_the_textbook_element() -> None:
    """The derived matrices of the paper's functional are Przemieniecki's, symbolically."""
    K, Kg, M = elements.element_matrices(())
    K_ref, M_ref = paper_element(elements.h)
    assert sp.simplify(K - K_ref) == sp.zeros(12, 12)
    assert sp.simplify(M - M_ref) == sp.zeros(12, 12)
    assert Kg == sp.zeros(12, 12)


def test_every_term_at_zero_data_is_the_paper_element() -> None:
    """With ``zG = varrho = N = 0`` the matrices with every term are the paper's, symbolically."""
    K0, _, M0 = elements.element_matrices(())
    K, Kg, M = elements.element_matrices(elements.EVERY_TERM)
    assert sp.simplify(K - K0) == sp.zeros(12, 12)
    assert sp.simplify(M.subs({zG: 0, varrho: 0}) - M0) == sp.zeros(12, 12)
    # the geometric stiffness: int N'^T N' dx on w and v, Wagner's (Jy + Jz)/A on theta
    _, _, kg = textbook(elements.h)
    assert sp.simplify(Kg[0:2, 0:2] - kg[0:2, 0:2]) == sp.zeros(2, 2)
    assert sp.simplify(Kg[4, 4] - (Jy + Jz) / A * kg[0, 0]) == 0
    assert not any(e.has(N) for e in (*K, *Kg, *M))


def test_kernel_reproduces_the_textbook_matrices_numerically() -> None:
    """The kernel ``fe_element`` at the paper's beam: the textbook numbers to rounding (1e-14)."""
    beam = paper_beam()
    h = 1.7
    Ke, Kge, Me = fe_assembly.element_matrices(h, beam)
    K_ref, M_ref = paper_element(sp.Float(h, 30))
    values = {E: beam.E, G: beam.G, Jy: beam.Jy, Jz: beam.Jz, Jd: beam.Jd, CM: beam.CM}
    values.update({zM: beam.zM, m: beam.m, ThetaM: beam.ThetaM})
    K_num = np.array(K_ref.subs(values).evalf(20), dtype=float)
    M_num = np.array(M_ref.subs(values).evalf(20), dtype=float)
    # a few roundings of each entry: 1e-14 of the largest entry of its row
    np.testing.assert_allclose(Ke, K_num, rtol=0, atol=1e-14 * np.abs(K_num).max())
    np.testing.assert_allclose(Me, M_num, rtol=0, atol=1e-14 * np.abs(M_num).max())
    np.testing.assert_array_equal(Ke, Ke.T)
    np.testing.assert_array_equal(Me, Me.T)
    assert np.all(Kge[:, [2, 3, 8, 9]][[0, 1, 6, 7]] == 0.0)  # no w-v coupling


def fitted_order(errors: list[float]) -> float:
    """Slope of ``log(error)`` against ``log(h)`` over :data:`MESHES`."""
    h = 1.0 / np.array(MESHES, dtype=float)
    return float(np.polyfit(np.log(h), np.log(np.abs(errors)), 1)[0])


def lowest_buckling(block: str, n_per_span: int, model: ModelTerms) -> float:
    """Lowest compressive ``P = -N`` with ``K + N Kg`` singular on the paper's span."""
    beam = paper_beam()
    blocks = supported_blocks(beam, Supports(spans=(beam.span,)), n_per_span, model, geometric=True)
    K, Kg = blocks[block]
    lam = scipy.linalg.eigh(Kg, K, eigvals_only=True)  # Kg phi = (1/P) K phi
    return float(1.0 / lam.max())


def test_euler_buckling_load_converges_at_order_four() -> None:
    beam = paper_beam()
    euler = math.pi**2 * beam.E * beam.Jy / beam.span**2
    errors = [lowest_buckling("vertical", n, ModelTerms(area=AREA)) / euler - 1.0 for n in MESHES]
    assert all(e > 0 for e in errors)  # from above, as a Rayleigh-Ritz method
    assert abs(errors[-1]) < (1.0 / MESHES[-1]) ** 4  # the h^4 error, constant below 1
    assert fitted_order(errors) == pytest.approx(4.0, abs=0.2)


def test_flexural_torsional_buckling_load_converges_at_order_four() -> None:
    beam = paper_beam()
    r02 = (beam.Jy + beam.Jz) / AREA + beam.zM**2
    Pz = math.pi**2 * beam.E * beam.Jz / beam.span**2
    Pt = (beam.G * beam.Jd + math.pi**2 * beam.E * beam.CM / beam.span**2) / r02
    # (Pz - P)(Pt - P) - P^2 zM^2 / r0^2 = a P^2 + b P + c, smaller root, stably
    a, b, c = 1.0 - beam.zM**2 / r02, -(Pz + Pt), Pz * Pt
    classical = 2.0 * c / (-b + math.sqrt(b * b - 4.0 * a * c))
    errors = [
        lowest_buckling("coupled", n, ModelTerms(area=AREA)) / classical - 1.0 for n in MESHES
    ]
    assert all(e > 0 for e in errors)
    assert abs(errors[-1]) < (1.0 / MESHES[-1]) ** 4
    assert fitted_order(errors) == pytest.approx(4.0, abs=0.3)


def test_rayleigh_beam_frequency_converges_at_order_four() -> None:
    beam = paper_beam()
    density = 7850.0
    k = math.pi / beam.span
    r2 = density * beam.Jy / beam.m
    exact = math.sqrt(beam.E * beam.Jy * k**4 / (beam.m * (1.0 + r2 * k**2)))
    plain = math.sqrt(beam.E * beam.Jy * k**4 / beam.m)
    errors = []
    for n in MESHES:
        omega = fem_frequencies(beam, n_per_span=n, count=1, model=ModelTerms(density=density))
        errors.append(float(omega.vertical[0]) / exact - 1.0)
    assert exact < plain  # rotary inertia lowers the frequency
    assert abs(errors[-1]) < (1.0 / MESHES[-1]) ** 4
    assert fitted_order(errors) == pytest.approx(4.0, abs=0.2)


def test_mass_centre_at_the_shear_centre_decouples_lateral_bending() -> None:
    # ThetaM about S is at least m zG^2 (parallel axes); the paper's 1476.6 kp s^2 is below
    # m zM^2, so the mass centre could not sit at M: the polar moment is raised to 2 m zM^2.
    paper = paper_beam()
    beam = paper.with_(ThetaM=2.0 * paper.m * paper.zM**2)
    lateral = [
        (j * math.pi / beam.span) ** 2 * math.sqrt(beam.E * beam.Jz / beam.m) for j in (1, 2)
    ]
    got = fem_frequencies(
        beam, n_per_span=32, count=6, model=ModelTerms(mass_centre=beam.zM)
    ).coupled
    for j, omega in enumerate(lateral, start=1):
        # the FE error of mode j: order (h k)^4, below (j / 32)^4 at 32 elements
        assert np.min(np.abs(got / omega - 1.0)) < (j / 32) ** 4
    at_S = fem_frequencies(beam, n_per_span=32, count=6).coupled
    assert np.min(np.abs(at_S / lateral[0] - 1.0)) > 1e-2  # coupled in the paper's model


@pytest.mark.parametrize("axial", [-2.0e7, 2.0e7])
def test_compression_lowers_tension_raises_every_frequency(axial: float) -> None:
    beam = paper_beam()
    model = ModelTerms(axial_force=axial, area=AREA)
    paper = fem_frequencies(beam, n_per_span=8, count=4)
    loaded = fem_frequencies(beam, n_per_span=8, count=4, model=model)
    for name in ("vertical", "coupled"):
        ratio = getattr(loaded, name) / getattr(paper, name)
        assert np.all(ratio < 1.0) if axial < 0 else np.all(ratio > 1.0)
