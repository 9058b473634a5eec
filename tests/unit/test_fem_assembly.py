"""Unit tests of the Hermite elements and the FE driver's bookkeeping (:mod:`ftvib.checks.beam_fe`).

Coverage: shape functions (interpolation of cubics, nodal values), element matrices
(symmetry, definiteness, rigid-body null space, exact integrals of polynomials), dof ordering
and constraints, output interpolation, input validation and result shapes.  The element
matrices are the derived kernel ``fe_element``; their blocks are read from the paper's element
(the textbook comparison is ``tests/validation/test_fe_elements.py``).
"""

from __future__ import annotations

import numpy as np
import pytest

from ftvib import MovingLoad, paper_beam
from ftvib.checks import fe_assembly
from ftvib.checks.beam_fe import FemResult, fem_extremes, fem_matrices, fem_response, fem_static
from ftvib.checks.fe_assembly import (
    constrained_dofs,
    element_matrices,
    hermite_shape,
    interpolation_rows,
)
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.model.terms import ModelTerms

H = 1.7  # an element length that is not 1, so that h-scaling errors show
#: A beam with unit rigidities and inertias and no shear centre offset: the element's
#: blocks are then the unit matrices ``int N^T N``, ``int N'^T N'``, ``int N''^T N''``.
UNIT = Beam(span=10.0, E=1.0, G=1.0, Jy=1.0, Jz=1.0, Jd=1.0, CM=1.0, zM=0.0, m=1.0, ThetaM=1.0)


def consistent_mass(h: float) -> np.ndarray:
    """``int_0^h N^T N dx``: the w block of the mass of :data:`UNIT`."""
    return element_matrices(h, UNIT)[2][np.ix_([0, 1, 6, 7], [0, 1, 6, 7])]


def bending_stiffness(h: float) -> np.ndarray:
    """``int_0^h N''^T N'' dx``: the w block of the stiffness of :data:`UNIT`."""
    return element_matrices(h, UNIT)[0][np.ix_([0, 1, 6, 7], [0, 1, 6, 7])]


def slope_matrix(h: float) -> np.ndarray:
    """``int_0^h N'^T N' dx``: the w block of the geometric stiffness of :data:`UNIT`."""
    return element_matrices(h, UNIT)[1][np.ix_([0, 1, 6, 7], [0, 1, 6, 7])]


def test_shape_functions_interpolate_cubics_exactly() -> None:
    rng = np.random.default_rng(1)
    c = rng.normal(size=4)
    f = np.polynomial.Polynomial(c)
    df = f.deriv()
    xi = np.linspace(0.0, 1.0, 11)
    nodal = np.array([f(0.0), df(0.0), f(H), df(H)])
    np.testing.assert_allclose(hermite_shape(xi, H) @ nodal, f(xi * H), rtol=1e-12, atol=1e-12)


def test_shape_functions_nodal_values() -> None:
    np.testing.assert_allclose(hermite_shape(0.0, H), [1.0, 0.0, 0.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(hermite_shape(1.0, H), [0.0, 0.0, 1.0, 0.0], atol=1e-15)


def _energy(matrix: np.ndarray, f: np.polynomial.Polynomial) -> float:
    df = f.deriv()
    u = np.array([f(0.0), df(0.0), f(H), df(H)])
    return float(u @ matrix @ u)


@pytest.mark.parametrize(
    ("builder", "order"),
    [(consistent_mass, 0), (slope_matrix, 1), (bending_stiffness, 2)],
)
def test_element_matrices_integrate_cubics_exactly(builder, order: int) -> None:
    """``u^T A u = int_0^h (f^(order))^2 dx`` for any cubic ``f`` (exact quadrature)."""
    rng = np.random.default_rng(2)
    f = np.polynomial.Polynomial(rng.normal(size=4))
    g = f.deriv(order) if order else f
    exact = float((g * g).integ()(H) - (g * g).integ()(0.0))
    assert _energy(builder(H), f) == pytest.approx(exact, rel=1e-12)


def test_bending_null_space_is_rigid_motion() -> None:
    kb = bending_stiffness(H)
    for u in ([1.0, 0.0, 1.0, 0.0], [0.0, 1.0, H, 1.0]):  # translation, rotation
        np.testing.assert_allclose(kb @ np.array(u), 0.0, atol=1e-12)
    assert np.linalg.matrix_rank(kb) == 2


def test_element_matrices_symmetric_and_semidefinite() -> None:
    beam = paper_beam()
    Ke, _, Me = element_matrices(H, beam)
    np.testing.assert_array_equal(Ke, Ke.T)
    np.testing.assert_array_equal(Me, Me.T)
    assert np.all(np.linalg.eigvalsh(Me) > 0)
    assert np.min(np.linalg.eigvalsh(Ke)) > -1e-9 * np.max(np.abs(Ke))
    # total mass of a unit translation of w: m h
    u = np.zeros(12)
    u[[0, 6]] = 1.0
    assert u @ Me @ u == pytest.approx(beam.m * H, rel=1e-12)


def test_matrices_dof_index_and_constraints() -> None:
    n = 5
    K, M, free, dof_index = fem_matrices(paper_beam(), n)
    assert K.shape == M.shape == (6 * n, 6 * n)
    assert free.size == 6 * n and np.all(np.diff(free) > 0)
    np.testing.assert_array_equal(constrained_dofs(n), [0, 2, 4, 30, 32, 34])
    assert dof_index.shape == (n + 1, 6)
    assert np.all(dof_index[[0, n]][:, [0, 2, 4]] == -1)
    assert np.all(dof_index[[0, n]][:, [1, 3, 5]] >= 0)
    # dof_index and free_dofs agree
    for node in range(n + 1):
        for c in range(6):
            row = dof_index[node, c]
            if row >= 0:
                assert free[row] == 6 * node + c
    np.testing.assert_allclose(K, K.T, rtol=0, atol=1e-6 * np.abs(K).max())
    assert np.all(np.linalg.eigvalsh(K) > 0)  # supports remove the rigid motions


def test_interpolation_rows_at_node_pick_the_value_dof() -> None:
    R = interpolation_rows(10.0, 4, np.array([0.0, 5.0, 10.0]), "theta")
    np.testing.assert_allclose(R[0], np.eye(30)[4], atol=1e-15)
    np.testing.assert_allclose(R[1], np.eye(30)[6 * 2 + 4], atol=1e-15)
    np.testing.assert_allclose(R[2], np.eye(30)[6 * 4 + 4], atol=1e-15)


def test_response_shapes_and_options() -> None:
    beam = paper_beam()
    load = MovingLoad(1.0e4, 1.0, 25.0)
    res = fem_response(beam, load, x_out=[12.5, 25.0, 40.0], n_elements=4, steps_per_pass=50)
    assert isinstance(res, FemResult)
    assert res.t.shape == (51,) and res.w.shape == res.v.shape == res.theta.shape == (51, 3)
    assert res.dt == pytest.approx(2.0 / 50)
    np.testing.assert_allclose(res.x_load, 25.0 * res.t)
    assert (res.n_elements, res.steps_per_pass, res.t_after_exit) == (4, 50, 0.0)
    mid = fem_response(beam, load, n_elements=4, steps_per_pass=50)
    assert mid.x_out == 25.0 and mid.w.shape == (51,)
    np.testing.assert_allclose(mid.w, res.w[:, 1], rtol=1e-13, atol=0.0)
    assert mid.w[0] == 0.0  # starts from rest


def test_extremes_keys_and_signs() -> None:
    ex = fem_extremes(paper_beam(), MovingLoad(1.0e4, 1.0, 20.0), 4, 100)
    assert set(ex) == {"max_w", "min_v", "max_theta"}
    assert ex["max_w"] > 0 and ex["min_v"] < 0 and ex["max_theta"] > 0  # e zM > 0


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"n_elements": 1}, "n_elements"),
        ({"n_elements": 4.0}, "n_elements"),
        ({"steps_per_pass": 0}, "steps_per_pass"),
        ({"t_after_exit": -1.0}, "t_after_exit"),
        ({"x_out": 60.0}, "x_out"),
        ({"x_out": [[1.0]]}, "x_out"),
    ],
)
def test_bad_options_raise_input_error(kwargs: dict, field: str) -> None:
    with pytest.raises(InputError) as info:
        fem_response(paper_beam(), MovingLoad(1.0, 0.0, 10.0), **kwargs)
    assert info.value.field == field


def test_static_rejects_positions_outside_span() -> None:
    with pytest.raises(InputError) as info:
        fem_static(paper_beam(), 1.0, 0.0, -1.0, 25.0)
    assert info.value.field == "x_load"


def test_uniform_mesh_of_lengths_is_the_uniform_assembly() -> None:
    """:func:`assemble` is :func:`assemble_elements` with equal lengths, bit for bit."""
    beam = Beam(span=7.0, E=2.0, G=1.0, Jy=1.0, Jz=1.5, Jd=0.7, CM=2.5, zM=0.3, m=11.0, ThetaM=13.0)
    model = ModelTerms(mass_centre=0.2, axial_force=-0.5, area=0.9, density=0.4)
    K, M = fe_assembly.assemble(7.0, 5, beam, model)
    K2, M2 = fe_assembly.assemble_elements((7.0 / 5,) * 5, beam, model)
    assert np.array_equal(K, K2) and np.array_equal(M, M2)


def test_support_dofs_of_each_kind() -> None:
    """Fork: w, v, theta; clamped: all six; a pier: the three values, slopes kept free."""
    fork, clamped = ("w", "v", "theta"), fe_assembly.COMPONENTS
    assert list(fe_assembly.support_dofs(3, fork, fork)) == list(fe_assembly.constrained_dofs(2))
    assert list(fe_assembly.support_dofs(3, clamped, ())) == [0, 1, 2, 3, 4, 5]
    assert list(fe_assembly.support_dofs(4, (), ("dtheta",), piers=(1,))) == [6, 8, 10, 23]
