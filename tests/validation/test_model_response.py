"""Validation of the moving-load response with the optional energy terms of ``[model]``.

Sources
-------
* The finite-element/Newmark check (:mod:`ftvib.checks.beam_fe`), an independent
  discretisation of the same extended functional (element matrices derived from its
  densities, :mod:`ftvib.derivation.elements`; no sine mode): the modal solution with the
  exact generalised eigenpairs of ``K_n, M_n`` per ``n`` must agree with it.  At 40 elements
  and 2000 steps a pass the two agree on the paper's model to 1.2e-4 of the peak (the FE's
  ``h^4`` and Newmark's ``dt^2`` errors); the tolerance is 1e-3 of the peak, as asked.
* Linearity of the response in ``P`` and, for ``v`` and ``theta``, in ``e P`` (Eq. 16 is
  linear; no term of ``[model]`` depends on the load).
* The static limit: as ``c -> 0`` the response is the static deflection under the load
  (Fryba 1972, Sec. 1.3), with an axial force the second-order static deflection (the FE
  static solution of ``(K + N Kg) u = f``); for a sine load the first mode's deflection is
  amplified by ``1 / (1 - P/P_E)`` under a compression ``P`` with Euler's load ``P_E =
  pi^2 E Jy / l^2`` (Timoshenko & Gere, *Theory of Elastic Stability*, 1961, Sec. 1.11).

Coverage: a mass centre at S (``mass_centre = 0``) is the paper's model bit for bit; each
term alone and all together agree with the FE Newmark response within 0.1 % of the peak;
linearity in ``P`` and ``e``; the quasi-static passage gives the second-order static
deflection; the sine-load amplification law; ``ftvib response`` with ``[model]``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from cli_tools import run

from ftvib import MovingLoad, paper_beam
from ftvib.checks.beam_fe import fem_response, fem_static
from ftvib.forced.response import moving_load_response
from ftvib.forced.series import modal_series
from ftvib.model.terms import ModelTerms
from ftvib.model.units import KP

#: The issue's example data of the paper's bridge with a deck (mass centre 0.287 m above S,
#: a compression of 20 MN, the area 0.62 m^2, steel).
CASES = {
    "mass_centre": ModelTerms(mass_centre=0.287),
    "axial_force": ModelTerms(axial_force=-2.0e7, area=0.62),
    "rotary_inertia": ModelTerms(density=7850.0),
    "all": ModelTerms(mass_centre=0.287, axial_force=-2.0e7, area=0.62, density=7850.0),
}
LOAD = MovingLoad(50000.0 * KP, 2.0, 25.0)  # Table 1's heavy load at 25 m/s
CONFIG = Path(__file__).parents[2].joinpath("ftvib", "data", "paper_bridge.toml").read_text()


def test_mass_centre_at_S_is_the_paper_model_bit_for_bit() -> None:
    beam = paper_beam()
    paper = moving_load_response(beam, LOAD, n_times=400)
    at_S = moving_load_response(beam, LOAD, n_times=400, model=ModelTerms(mass_centre=0.0))
    for q in ("w", "v", "theta"):
        assert np.array_equal(getattr(paper, q), getattr(at_S, q))
    assert paper.extremes == at_S.extremes


@pytest.mark.parametrize("name", list(CASES))
def test_response_agrees_with_the_finite_elements(name: str) -> None:
    beam, model = paper_beam(), CASES[name]
    modal = moving_load_response(beam, LOAD, n_times=2001, model=model)
    fe = fem_response(beam, LOAD, n_elements=40, steps_per_pass=2000, model=model)
    np.testing.assert_allclose(fe.t, modal.t, rtol=1e-12)
    for q in ("w", "v", "theta"):
        a, b = getattr(modal, q), getattr(fe, q)
        assert np.max(np.abs(a - b)) < 1e-3 * np.max(np.abs(b)), q


def test_the_mass_centre_changes_the_response() -> None:
    """The cross term is not negligible for a decked girder (so the FE test above can fail)."""
    beam = paper_beam()
    paper = moving_load_response(beam, LOAD, n_times=400)
    decked = moving_load_response(beam, LOAD, n_times=400, model=CASES["mass_centre"])
    assert np.max(np.abs(decked.theta - paper.theta)) > 0.05 * np.max(np.abs(paper.theta))
    # w does not see the mass centre (its kernels are the model's: equal to rounding)
    np.testing.assert_allclose(decked.w, paper.w, rtol=1e-12, atol=1e-15)


def test_response_is_linear_in_P_and_e() -> None:
    beam, model = paper_beam(), CASES["all"]
    one = moving_load_response(beam, LOAD, n_times=300, model=model)
    load2 = MovingLoad(2.0 * LOAD.P, 3.0 * LOAD.e, LOAD.speed)
    two = moving_load_response(beam, load2, n_times=300, model=model)
    np.testing.assert_allclose(two.w, 2.0 * one.w, rtol=1e-12, atol=1e-15)
    for q in ("v", "theta"):
        np.testing.assert_allclose(getattr(two, q), 6.0 * getattr(one, q), rtol=1e-12, atol=1e-15)


def test_slow_passage_is_the_second_order_static_deflection() -> None:
    """At 2 mm/s the dynamic part is ~2e-5 of the static one (``Omega_1 / omega_1``)."""
    beam, model = paper_beam(), CASES["all"]
    slow = MovingLoad(LOAD.P, LOAD.e, 0.002)
    res = moving_load_response(beam, slow, model=model)
    mid = 0.5 * beam.span
    static = fem_static(beam, LOAD.P, LOAD.e, mid, mid, n_elements=40, model=model)
    first_order = fem_static(beam, LOAD.P, LOAD.e, mid, mid, n_elements=40)
    assert static["w"] > 1.05 * first_order["w"]  # the compression amplifies
    # the series' truncation (32 half-waves: ~5e-6 for w) and the FE's h^4 error: 1e-4
    assert res.extremes["w"].max.value == pytest.approx(static["w"], rel=1e-4)
    assert res.extremes["theta"].max.value == pytest.approx(static["theta"], rel=1e-4)


@pytest.mark.parametrize("fraction", [0.1, 0.3, 0.6])  # below the coupled buckling, 0.61 P_E
def test_sine_load_amplification_under_compression(fraction: float) -> None:
    """Mode 1's static deflection ``a_w / omega_w`` is amplified by ``1 / (1 - P / P_E)``."""
    beam = paper_beam()
    euler = math.pi**2 * beam.E * beam.Jy / beam.span**2
    model = ModelTerms(axial_force=-fraction * euler, area=0.62)
    plain = modal_series(beam, 1, 0.5 * beam.span)
    loaded = modal_series(beam, 1, 0.5 * beam.span, model=model)
    ratio = (loaded.a_w[0] / loaded.omega_w[0]) / (plain.a_w[0] / plain.omega_w[0])
    assert ratio == pytest.approx(1.0 / (1.0 - fraction), rel=1e-12)


def test_cli_response_uses_the_model(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    """``ftvib response`` with ``[model]``: the model's numbers, and it says which terms."""
    path = tmp_path / "model.toml"
    path.write_text(f'{CONFIG}\n[model]\nmass_centre = "0.287 m"\n')
    argv = ["response", "--config", str(path), "--load", "50000 kp", "--eccentricity", "2 m"]
    code, out, _ = run(capsys, *argv, "--speed", "25 m/s", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["model"]["terms"] == ["mass_centre"]
    direct = moving_load_response(paper_beam(), LOAD, model=CASES["mass_centre"])
    assert data["theta"]["max"] == direct.extremes["theta"].max.value
    code, text, _ = run(capsys, *argv, "--speed", "25 m/s")
    assert code == 0 and "Model: the paper's functional with mass_centre" in text
    plain = run(capsys, *argv[:1], *argv[3:], "--speed", "25 m/s", "--json")[1]
    assert "model" not in json.loads(plain)  # without [model] the output is today's


def test_model_amplitudes_without_terms_are_eqs_19ab() -> None:
    """The generalised-mass amplitudes reduce to the paper's Eqs. (19a-b), symbolically."""
    import sympy as sp

    from ftvib.derivation import amplitudes, forced

    vertical, coupled = amplitudes.model_amplitudes(frozenset())
    assert sp.simplify(vertical - forced.vertical_amplitude()) == 0
    assert sp.simplify(coupled - forced.coupled_amplitude()) == 0
