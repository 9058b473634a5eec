"""Unit tests of the energy operators over the member's state (:mod:`ftvib.derivation.member_energy`).

Coverage: the Hessians give back the densities of :mod:`ftvib.derivation.energy` exactly
(SymPy); the generated kernel ``member_energy`` agrees between numpy and mpmath; and the
energy identity of a member in harmonic vibration (Green's formula of the variation, the
boundary terms of :mod:`ftvib.derivation.boundary_terms`):
``int y^T K_y y dx - omega^2 int y^T M_y y dx = [(F y) . (D y)]_0^h`` for every solution
``y' = A(omega) y``, which ties the operators to ``A``, ``D`` and ``F``.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg
import sympy as sp

from ftvib import paper_beam
from ftvib.codegen import kernel
from ftvib.derivation.energy import kinetic_energy_density, strain_energy_density
from ftvib.derivation.member import FIELDS, ORDER
from ftvib.derivation.member_energy import mass_operator, stiffness_operator
from ftvib.derivation.symbols import t, x
from ftvib.free.sine_modes import beam_args, mp_beam
from ftvib.free.supports.member import member_model
from ftvib.free.supports.modes import energy_operators


def test_hessians_give_back_the_densities() -> None:
    jet = [sp.diff(f, x, j) if j else f for f in FIELDS for j in range(ORDER)]
    y = sp.Matrix(jet)
    assert sp.expand((y.T * stiffness_operator() * y)[0] / 2 - strain_energy_density().doit()) == 0
    rates = sp.Matrix([sp.diff(q, t) if j == 0 else 0 for q in jet[::ORDER] for j in range(ORDER)])
    assert (
        sp.expand((rates.T * mass_operator() * rates)[0] / 2 - kinetic_energy_density().doit()) == 0
    )


def test_kernel_numpy_equals_mpmath() -> None:
    beam = paper_beam()
    a = np.asarray(kernel("member_energy", "numpy")(beam_args(beam)), dtype=float)
    b = np.array([float(v) for v in kernel("member_energy", "mpmath")(mp_beam(beam))])
    np.testing.assert_allclose(a, b, rtol=1e-14)


@pytest.mark.parametrize("block", ["vertical", "coupled"])
@pytest.mark.parametrize("omega", [0.0, 7.0, 60.0])
def test_energy_identity_of_a_member(block: str, omega: float) -> None:
    """Green's formula to 1e-10 of the energies (adaptive quadrature, rtol 1e-12)."""
    beam = paper_beam()
    model = member_model(block, beam_args(beam))
    A = model.state_matrix(omega)
    M, K = energy_operators(beam_args(beam), block)
    h = 6.0
    rng = np.random.default_rng(7)
    y0 = rng.standard_normal(A.shape[0]) * 0.3 ** np.arange(A.shape[0])

    def y(s: float) -> np.ndarray:
        return scipy.linalg.expm(A * s) @ y0

    strain = scipy.integrate.quad(lambda s: y(s) @ K @ y(s), 0.0, h, epsrel=1e-12)[0]
    kinetic = scipy.integrate.quad(lambda s: y(s) @ M @ y(s), 0.0, h, epsrel=1e-12)[0]
    yh = y(h)
    boundary = (model.F @ yh) @ (model.D @ yh) - (model.F @ y0) @ (model.D @ y0)
    assert strain - omega**2 * kinetic == pytest.approx(boundary, abs=1e-10 * strain)
