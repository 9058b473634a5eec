"""Validation of the static reference (:mod:`ftvib.forced.static`) against closed-form statics.

Sources
-------
* Simply supported beam under a point load ``P`` at ``a`` (``b = l - a``), the textbook
  deflection formula (e.g. Timoshenko & Gere, *Mechanics of Materials*, table of beam
  deflections):
  ``w(x) = P b x (l^2 - b^2 - x^2) / (6 E J l)`` for ``x <= a``; ``P l^3 / (48 E J)`` at
  midspan for a midspan load.
* Non-uniform torsion of a fork-supported beam (Vlasov's equation
  ``E CM theta'''' - G Jd theta'' = m_x``, the paper's Eq. 1c and Ref. [30]; also
  Kollbrunner & Basler, *Torsion in Structures*, 1969) under a midspan torque ``T``, derived
  here: on ``0 < x < l/2`` the internal
  torque is ``T/2``, ``G Jd theta' - E CM theta''' = T/2``.  With ``kappa^2 = G Jd / (E CM)``,
  ``theta = B x + C sinh(kappa x)`` meets ``theta(0) = theta''(0) = 0``; the torque
  equation gives ``B = T / (2 G Jd)`` (the sinh terms cancel since ``E CM kappa^2 = G Jd``) and
  symmetry ``theta'(l/2) = 0`` gives ``C = -B / (kappa cosh(kappa l/2))``, so
  ``theta(l/2) = T / (2 G Jd kappa) (kappa l/2 - tanh(kappa l/2))``.
* Lateral coupling: with no lateral load, Eq. (16b) in statics is
  ``E Jz (v + zM theta)'''' = 0`` with ``v + zM theta`` and its second derivative zero at the
  ends, so ``v = -zM theta`` everywhere.

Coverage: vertical statics at and off midspan, torsion in the warping-dominated (the paper's
beam, ``kappa l / 2 = 0.13``) and Saint-Venant-dominated (``kappa l / 2 = 13``) regimes,
``v = -zM theta``, and the static extremes over load positions.
"""

from __future__ import annotations

import math

import pytest

from ftvib.forced.static import static_extremes, static_response
from ftvib.model.beam import paper_beam

P = 1.0e5  # N
E_ECC = 1.5  # m


def theta_midspan_torque(beam, T: float) -> float:
    """Closed form derived in the module docstring."""
    kappa = math.sqrt(beam.G * beam.Jd / (beam.E * beam.CM))
    u = kappa * beam.span / 2
    return T / (2 * beam.G * beam.Jd * kappa) * (u - math.tanh(u))


# The sine series' terms fall like n^-4: with 2000 terms the truncation is ~1e-10 relative;
# 1e-8 leaves room for the cancellation in u - tanh(u) (u = 0.13 loses ~2.5 digits).
RTOL = 1e-8


def test_midspan_deflection_is_pl3_over_48ej() -> None:
    beam = paper_beam()
    got = static_response(beam, P, 0.0, beam.span / 2)["w"]
    assert got == pytest.approx(P * beam.span**3 / (48 * beam.E * beam.Jy), rel=RTOL)


@pytest.mark.parametrize("a, x", [(10.0, 5.0), (30.0, 12.5), (45.0, 40.0)])
def test_off_centre_deflection(a: float, x: float) -> None:
    beam = paper_beam()
    ll = beam.span
    # Use Maxwell reciprocity so the closed form's x <= a branch applies.
    lo, hi = min(a, x), max(a, x)
    b = ll - hi
    expected = P * b * lo * (ll**2 - b**2 - lo**2) / (6 * beam.E * beam.Jy * ll)
    got = static_response(beam, P, 0.0, a, x=x)["w"]
    assert got == pytest.approx(expected, rel=RTOL)


@pytest.mark.parametrize("CM", [0.88, 1e-4], ids=["warping-dominated", "saint-venant-dominated"])
def test_midspan_torsion_closed_form(CM: float) -> None:
    beam = paper_beam().with_(CM=CM)
    got = static_response(beam, P, E_ECC, beam.span / 2)
    th = theta_midspan_torque(beam, E_ECC * P)
    assert got["theta"] == pytest.approx(th, rel=RTOL)
    assert got["v"] == pytest.approx(-beam.zM * th, rel=RTOL)


def test_v_is_minus_zm_theta_at_any_section() -> None:
    beam = paper_beam()
    for a, x in [(7.0, 33.0), (41.0, 20.0)]:
        got = static_response(beam, P, E_ECC, a, x=x)
        assert got["v"] == pytest.approx(-beam.zM * got["theta"], rel=RTOL)


def test_static_extremes_at_midspan_load() -> None:
    beam = paper_beam()
    ext = static_extremes(beam, P, E_ECC)
    # Golden-section refinement: the location is good to ~1e-6 m, the value (a smooth
    # maximum) to far better than RTOL.
    for q in ("w", "v", "theta"):
        assert ext[q]["x_load"] == pytest.approx(beam.span / 2, abs=1e-5)
    assert ext["w"]["value"] == pytest.approx(P * beam.span**3 / (48 * beam.E * beam.Jy), rel=RTOL)
    assert ext["theta"]["value"] == pytest.approx(theta_midspan_torque(beam, E_ECC * P), rel=RTOL)
    assert ext["v"]["value"] < 0
