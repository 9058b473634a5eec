"""Unit tests of :mod:`ftvib.forced.series` (the modal terms of Eqs. 17-19).

Coverage: the coupled amplitudes from the kernel ``amp_coupled`` (which uses ``r``) equal the
generalized-mass form with the normalised shapes of :func:`ftvib.free.sine_modes.coupled_modes`
(``M = (l/2)(m v_part^2 + ThetaM theta_part^2)``, forcing ``e P theta_part``); the vertical
amplitude is ``2 / (m l omega)``; modes with a node at the section are dropped; for
``zM = 0`` the pure lateral modes are dropped; the analytic rates equal numerical
derivatives in both phases; input checks.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from ftvib.forced.series import Family, check_modes, check_section, family_sum, modal_series
from ftvib.free.sine_modes import coupled_modes, vertical_omegas
from ftvib.model.beam import paper_beam
from ftvib.model.errors import InputError


def test_coupled_amplitudes_match_generalized_mass_form() -> None:
    beam = paper_beam()
    N = 6
    x = 17.0
    s = modal_series(beam, N, x)
    cm = coupled_modes(beam, N)
    X = np.sin(cm.n * math.pi * x / beam.span)[:, None]
    M = beam.span / 2 * (beam.m * cm.v_part**2 + beam.ThetaM * cm.theta_part**2)
    # Phi = e P theta_part / (omega M) I; theta = theta_part X Phi, v = v_part X Phi.
    a_theta = (cm.theta_part**2 / (cm.omega * M) * X).ravel()
    a_v = (cm.v_part * cm.theta_part / (cm.omega * M) * X).ravel()
    np.testing.assert_allclose(s.a_theta, a_theta, rtol=1e-12)
    np.testing.assert_allclose(s.a_v, a_v, rtol=1e-12)


def test_vertical_amplitude() -> None:
    beam = paper_beam()
    s = modal_series(beam, 5, 10.0)
    om = vertical_omegas(beam, 5)
    expected = 2 / (beam.m * beam.span * om) * np.sin(np.arange(1, 6) * math.pi * 10.0 / beam.span)
    # n = 5 has a node at x = l/5 = 10 m and is dropped.
    np.testing.assert_allclose(s.a_w, expected[:4], rtol=1e-13)
    assert list(s.n_w) == [1, 2, 3, 4]


def test_nodes_at_midspan_dropped() -> None:
    s = modal_series(paper_beam(), 8, 25.0)
    assert list(s.n_w) == [1, 3, 5, 7]
    assert sorted(set(s.n_c.tolist())) == [1, 3, 5, 7]
    assert modal_series(paper_beam(), 8, 0.0).k_w.size == 0


def test_zm_zero_drops_pure_lateral_modes() -> None:
    beam = paper_beam().with_(zM=0.0)
    s = modal_series(beam, 4, 12.0)
    # One (torsional) coupled mode per n remains, with no lateral part.
    assert s.k_c.size == 4
    assert np.all(s.a_v == 0)
    assert np.all(np.isfinite(s.a_theta))


@pytest.mark.parametrize("fam", list(Family))
def test_rates_are_derivatives(fam: Family) -> None:
    beam = paper_beam()
    s = modal_series(beam, 6, 20.0)
    a = (s.a_w if fam is Family.VERTICAL else s.a_theta)[None]
    c = np.array([30.0])
    t_e = beam.span / c[0]
    t = np.array([[0.3 * t_e, 0.9 * t_e, 1.4 * t_e]])
    h = 1e-6
    num = (family_sum(s, fam, a, c, t + h) - family_sum(s, fam, a, c, t - h)) / (2 * h)
    ana = family_sum(s, fam, a, c, t, rate=True)
    # Central differences: error ~ h^2 f''' / 6, far below 1e-6 of the rate.
    np.testing.assert_allclose(ana, num, rtol=1e-6)


def test_input_checks() -> None:
    beam = paper_beam()
    for bad in (0, -1, 2.5, True):
        with pytest.raises(InputError):
            check_modes(bad)
    with pytest.raises(InputError):
        check_section(beam, -0.1)
    with pytest.raises(InputError):
        check_section(beam, 50.1)
    with pytest.raises(InputError):
        check_section(beam, float("nan"))
    assert check_section(beam, None) == 25.0


def test_response_at_a_support_is_zero() -> None:
    from ftvib.forced.response import moving_load_response
    from ftvib.model.beam import MovingLoad

    r = moving_load_response(paper_beam(), MovingLoad(1e4, 1.0, 20.0), x=0.0, n_times=11)
    assert np.all(r.w == 0) and np.all(r.v == 0) and np.all(r.theta == 0)
    assert r.extremes["w"].max.t == 0.0
    assert not r.truncation_estimate.warning
