"""Unit tests of the member's dynamic stiffness and the count (:mod:`ftvib.free.supports`).

Coverage: at ``omega = 0`` the exact dynamic stiffness of a member is the static stiffness,
which for bending is the Hermite beam element's (Przemieniecki 1968, Ch. 5; cubic shape
functions are the exact static solution) and for the lateral-torsional block is symmetric;
``K`` is symmetric at any frequency; the numpy and mpmath kernels agree; the clamped-clamped
bound keeps ``J0 = 0`` (each piece's first clamped-clamped frequency above the mesh limit).
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
import scipy.linalg

from ftvib import paper_beam
from ftvib.checks.fe_assembly import element_matrices
from ftvib.free.sine_modes import beam_args, mp_beam
from ftvib.free.supports.count import clamped_lower_bound, make_mesh
from ftvib.free.supports.member import member_model
from ftvib.model.supports import Supports


def test_static_bending_stiffness_is_the_hermite_element() -> None:
    beam = paper_beam()
    K = member_model("vertical", beam_args(beam)).stiffness(0.0, 3.0)
    w = np.ix_([0, 1, 6, 7], [0, 1, 6, 7])  # the w block of the Hermite element
    np.testing.assert_allclose(K, element_matrices(3.0, beam)[0][w], rtol=1e-12)


@pytest.mark.parametrize("omega", [0.0, 3.0, 40.0])
def test_coupled_stiffness_is_symmetric_and_matches_mpmath(omega: float) -> None:
    beam = paper_beam()
    model = member_model("coupled", beam_args(beam))
    A = model.state_matrix(omega)
    raw = np.linalg.solve(
        np.vstack([model.D, model.D @ _expm(A * 5.0)]).T,
        np.vstack([-model.F, model.F @ _expm(A * 5.0)]).T,
    ).T
    assert np.max(np.abs(raw - raw.T)) <= 1e-9 * np.max(np.abs(raw))
    with mpmath.workdps(30):
        mp = member_model("coupled", mp_beam(beam), "mpmath").stiffness(
            mpmath.mpf(omega), mpmath.mpf(5)
        )
        ref = np.array(mp.tolist(), dtype=float)
    np.testing.assert_allclose(
        model.stiffness(omega, 5.0), ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max()
    )


def _expm(M: np.ndarray) -> np.ndarray:
    return scipy.linalg.expm(M)


def test_pieces_stay_below_their_clamped_frequency() -> None:
    beam = paper_beam()
    supports = Supports("clamped", "free", spans=(20.0, 30.0))
    for block in ("vertical", "coupled"):
        for omega_max in (1.0, 50.0, 2000.0):
            mesh = make_mesh(beam, supports, block, omega_max)
            h = max(mesh.lengths)
            assert clamped_lower_bound(beam, block, h) > omega_max
    # the bending bound is the clamped-clamped frequency with beta l = 4.73 < 4.730040745
    exact = (4.730040745 / 10.0) ** 2 * math.sqrt(beam.E * beam.Jy / beam.m)
    assert clamped_lower_bound(beam, "vertical", 10.0) < exact
