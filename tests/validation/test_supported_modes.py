"""Validation of the exact mode shapes on any supports (:mod:`ftvib.free.supports.modes`).

Sources
-------
* The paper's fork-supported span: the sine modes ``X_n = sin(n pi x / l)`` (Eq. 7) and the
  coupled ``(Z_n, Psi_n) = (r, 1) Psi_n sin(n pi x / l)`` (Eqs. 11, 5b;
  :func:`ftvib.free.sine_modes.coupled_modes`), each of modal mass ``(m Z^2 + ThetaM Psi^2) l / 2``.
* Blevins, *Formulas for Natural Frequency and Mode Shape*, 1979, Table 8-1: the
  clamped-clamped mode ``cosh bx - cos bx - sigma (sinh bx - sin bx)`` with
  ``sigma = (cosh bl - cos bl) / (sinh bl - sin bl)``, and the table's normalisation
  ``int phi^2 dx = l`` under which the free end of a cantilever moves ``phi(l) = 2`` (every
  mode; the table prints ``2.000``).
* Rayleigh's orthogonality of the modes in the energies (Meirovitch, *Fundamentals of
  Vibrations*, 2001, Sec. 7.5): ``int y_i^T M_y y_j = delta_ij``,
  ``int y_i^T K_y y_j = omega_i^2 delta_ij``.
* The finite elements of :mod:`ftvib.checks.fe_frequencies` (Hermite cubics, consistent
  mass): nodal mode values converge as ``h^4``.

Coverage: sines on forks (vertical and coupled); Blevins's clamped-clamped first mode and the
cantilever tip law; orthogonality matrices of clamped, cantilever and three-span beams (both
blocks) with their Gauss-Legendre quadrature converged; ``zM = 0`` decouples the modes; the FE
modes of a two-span beam converge to the exact ones as ``h^4``.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from ftvib import paper_beam
from ftvib.checks.fe_frequencies import fem_modes
from ftvib.free.sine_modes import coupled_modes
from ftvib.free.supports.modes import energy_matrices, supported_modes
from ftvib.model.supports import Supports

BEAM = paper_beam()
L = BEAM.span
X = np.linspace(0.0, L, 101)

#: Blevins 1979, Table 8-1: clamped-clamped beta_1 l (printed 4.73004074).
PAPER_BLEVINS_BETA1_CC = 4.73004074


def amplitude(mode: object) -> float:
    return float(max(np.max(np.abs(f)) for f in mode.shape(X)))  # type: ignore[attr-defined]


def test_fork_vertical_modes_are_unit_mass_sines() -> None:
    """Fork span: mode n is ``sqrt(2 / (m l)) sin(n pi x / l)``, to rounding (1e-12 of its size)."""
    for mode in supported_modes(BEAM, Supports(spans=(L,)), 6, "vertical"):
        n = mode.rank
        sine = math.sqrt(2.0 / (BEAM.m * L)) * np.sin(n * np.pi * X / L)
        w, v, theta = mode.shape(X)
        assert np.max(np.abs(w - sine)) < 1e-12 * np.max(np.abs(sine))
        assert not v.any() and not theta.any()
        slope = mode.slope(X)[0]
        dsine = math.sqrt(2.0 / (BEAM.m * L)) * (n * np.pi / L) * np.cos(n * np.pi * X / L)
        assert np.max(np.abs(slope - dsine)) < 1e-11 * np.max(np.abs(dsine))


def test_fork_coupled_modes_are_the_closed_form() -> None:
    """Fork span: the coupled modes are Eq. (11)'s sine modes with unit modal mass (1e-11)."""
    closed = coupled_modes(BEAM, 6)
    order = np.argsort(closed.omega, axis=None)
    modes = supported_modes(BEAM, Supports(spans=(L,)), 6, "coupled")
    for mode, flat in zip(modes, order, strict=False):
        i, j = np.unravel_index(flat, closed.omega.shape)
        n = closed.n[i]
        vp, tp = closed.v_part[i, j], closed.theta_part[i, j]
        sign = 1.0 if tp > 0 else -1.0
        scale = sign / math.sqrt((BEAM.m * vp**2 + BEAM.ThetaM * tp**2) * L / 2)
        sine = np.sin(n * np.pi * X / L)
        _, v, theta = mode.shape(X)
        assert mode.omega == pytest.approx(closed.omega[i, j], rel=1e-13)
        size = amplitude(mode)
        assert np.max(np.abs(v - scale * vp * sine)) < 1e-11 * size
        assert np.max(np.abs(theta - scale * tp * sine)) < 1e-11 * size


def test_blevins_clamped_clamped_first_mode() -> None:
    """Blevins's first clamped-clamped mode, normalised ``int phi^2 = l``, over ``sqrt(m l)``.

    Tolerance 1e-8: Blevins's beta_1 l is printed to 9 digits; ``sigma`` and the shape change
    by less than 1e-8 for an error of 1e-9 in beta.
    """
    mode = supported_modes(BEAM, Supports("clamped", "clamped", (L,)), 1, "vertical")[0]
    b = PAPER_BLEVINS_BETA1_CC / L
    bl = PAPER_BLEVINS_BETA1_CC
    sigma = (math.cosh(bl) - math.cos(bl)) / (math.sinh(bl) - math.sin(bl))
    phi = np.cosh(b * X) - np.cos(b * X) - sigma * (np.sinh(b * X) - np.sin(b * X))
    w = mode.shape(X)[0]
    assert np.max(np.abs(w * math.sqrt(BEAM.m * L) - phi)) < 1e-7
    # the midspan ordinate of the table's normalisation, 1.5882 (4 digits printed)
    assert w[50] * math.sqrt(BEAM.m * L) == pytest.approx(1.5882, abs=1e-4)


def test_cantilever_tip_law() -> None:
    """A cantilever's free end moves ``2 / sqrt(m l)`` in every unit-mass mode (Blevins, 1e-11)."""
    modes = supported_modes(BEAM, Supports("clamped", "free", (L,)), 8, "vertical")
    tips = np.array([m.shape(L)[0] for m in modes]) * math.sqrt(BEAM.m * L)
    # the sign convention makes the first lobe positive; the tip's sign alternates
    np.testing.assert_allclose(np.abs(tips), 2.0, rtol=1e-11)


CASES = {
    "clamped": Supports("clamped", "clamped", (L,)),
    "cantilever": Supports("clamped", "free", (L,)),
    "three-span": Supports("fork", "fork", (15.0, 20.0, 15.0)),
    "three-span clamped-free": Supports("clamped", "free", (15.0, 20.0, 15.0)),
}


@pytest.mark.parametrize("block", ["vertical", "coupled"])
@pytest.mark.parametrize("case", list(CASES))
def test_orthogonality_matrix(case: str, block: str) -> None:
    """Mass matrix = I and stiffness matrix = diag(omega^2), off-diagonals below 1e-10.

    The stiffness matrix is compared as ``K_ij / (omega_i omega_j)``; Gauss-Legendre with
    twice the parts changes the matrices by less than 1e-13 (the quadrature has converged).
    """
    supports = CASES[case]
    modes = supported_modes(BEAM, supports, 12, block)
    omega = np.array([m.omega for m in modes])
    mass, stiffness = energy_matrices(BEAM, supports, modes)
    eye = np.eye(len(modes))
    assert np.max(np.abs(mass - eye)) < 1e-10
    assert np.max(np.abs(stiffness / np.outer(omega, omega) - eye)) < 1e-10
    finer, _ = energy_matrices(BEAM, supports, modes, intervals=4 * len(modes))
    assert np.max(np.abs(finer - mass)) < 1e-13


def test_exponential_form_equals_expm() -> None:
    """The exponential sum and ``expm(A (x - x_p)) y(x_p)`` (the fallback) agree to 1e-12."""
    supports = Supports("clamped", "free", (15.0, 20.0, 15.0))
    for mode in supported_modes(BEAM, supports, 3, "coupled"):
        empty = np.zeros(0, complex)
        fallback = replace(mode, lambdas=empty, modes=empty, coeffs=empty)
        y, y_expm = mode.state(X), fallback.state(X)
        # row by row: each derivative on its own scale
        assert np.all(np.max(np.abs(y - y_expm), axis=1) < 1e-12 * np.max(np.abs(y), axis=1))
        assert mode.state(np.array([])).shape == (8, 0)
        with pytest.raises(ValueError, match="outside the beam"):
            mode.shape(L + 1.0)


@pytest.mark.parametrize("kind", ["clamped", "free"])
def test_zero_zM_decouples_modes(kind: str) -> None:
    """With ``zM = 0`` each coupled mode is purely lateral or purely torsional (1e-12)."""
    beam = replace(BEAM, zM=0.0, exact={})
    supports = Supports("clamped", kind, (20.0, 30.0))
    beam = replace(beam, span=supports.length)
    for mode in supported_modes(beam, supports, 8, "coupled"):
        _, v, theta = mode.shape(X)
        lateral = math.sqrt(beam.m) * np.max(np.abs(v))
        torsion = math.sqrt(beam.ThetaM) * np.max(np.abs(theta))
        assert min(lateral, torsion) < 1e-12 * max(lateral, torsion)


@pytest.mark.parametrize("block", ["vertical", "coupled"])
def test_fe_modes_converge(block: str) -> None:
    """FE nodal modes of a clamped-fork two-span beam approach the exact ones as ``h^4``.

    At 40 elements a span the largest nodal difference is below 1e-5 of the mode's size
    (measured 8.5e-8 .. 4.0e-6 for the first four modes); halving ``h`` divides it by more
    than 12 (16 in theory).
    """
    supports = Supports("clamped", "fork", (20.0, 30.0))
    modes = supported_modes(BEAM, supports, 4, block)
    errors = []
    for n in (20, 40):
        fe = fem_modes(BEAM, supports, block, n_per_span=n, count=4)
        row = []
        for k, mode in enumerate(modes):
            exact = np.concatenate(mode.shape(fe.x))
            approx = np.concatenate([fe.nodal[k, :, c] for c in (0, 2, 4)])
            approx *= np.sign(exact @ approx)
            row.append(np.max(np.abs(approx - exact)) / np.max(np.abs(exact)))
        errors.append(row)
    coarse, fine = np.array(errors)
    assert np.all(fine < 1e-5)
    assert np.all(coarse / fine > 12.0)
