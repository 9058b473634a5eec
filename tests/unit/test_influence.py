"""Unit tests of :mod:`ftvib.forced.influence` (data for the paper's Figs. 4-12).

Coverage: the figure cases transcribe the captions (loads, eccentricities, speeds, plotted
responses, line styles); the ``own`` abscissa runs each load over the span; the ``slowest``
abscissa (the paper's Sec. 3.2) is ``c_min t`` and faster loads continue in free
vibration; the values agree with :func:`moving_load_response` at the same times.
"""

from __future__ import annotations

import numpy as np
import pytest

from ftvib.forced.influence import LINESTYLES, influence_lines, paper_figure_cases
from ftvib.forced.response import moving_load_response
from ftvib.model.beam import MovingLoad, paper_beam
from ftvib.model.errors import InputError
from ftvib.model.units import KP


def test_figure_cases_from_captions() -> None:
    figs = paper_figure_cases()
    assert sorted(figs) == list(range(4, 13))
    assert [c.speed for c in figs[4].curves] == [20, 25, 30, 35, 40]
    assert figs[4].responses == ("w", "v", "theta")
    assert {c.e for c in figs[5].curves} == {2.0}
    assert [(c.e, c.style) for c in figs[6].curves] == [(1.0, "solid"), (2.0, "dashes")]
    assert {c.speed for c in figs[7].curves} == {40.0}
    assert [c.speed for c in figs[8].curves] == [10, 15, 20, 25]
    assert figs[8].curves[3].style == "dots"
    assert {(c.P_kp, c.speed) for c in figs[10].curves} == {(50000.0, 10.0)}
    assert {c.speed for c in figs[11].curves} == {25.0}
    assert [c.P_kp for c in figs[12].curves] == [1500.0, 50000.0]
    for f in figs.values():
        assert all(c.style in LINESTYLES for c in f.curves)
        if f.number >= 6:
            assert f.responses == ("v", "theta")
    assert figs[12].loads()[1].P == pytest.approx(50000 * KP)


def test_own_and_slowest_abscissa() -> None:
    beam = paper_beam()
    loads = paper_figure_cases()[4].loads()
    own = influence_lines(beam, loads, abscissa="own", n_points=101)
    assert np.all(own["cases"][2]["phase"] == "passage")
    assert own["cases"][4]["x_load"][-1] == pytest.approx(beam.span)
    slow = influence_lines(beam, loads, n_points=101)
    assert slow["abscissa"] == "slowest"
    np.testing.assert_allclose(slow["cases"][0]["x_load"], slow["x"])
    fast = slow["cases"][4]  # 40 m/s against the 20 m/s abscissa: leaves at x = 25 m
    assert fast["phase"][slow["x"] > 25.0 + 1e-9].tolist() == ["free"] * 50
    assert fast["phase"][50] == "passage"


def test_values_match_response() -> None:
    beam = paper_beam()
    load = MovingLoad(1500 * KP, 1.0, 30.0)
    il = influence_lines(beam, [load], abscissa="own", n_points=11)["cases"][0]
    r = moving_load_response(beam, load, n_times=11)
    for q in ("w", "v", "theta"):
        np.testing.assert_allclose(il[q], getattr(r, q), rtol=1e-12, atol=1e-20)


def test_bad_input() -> None:
    with pytest.raises(InputError):
        influence_lines(paper_beam(), [])
    with pytest.raises(InputError):
        influence_lines(paper_beam(), [(1.0, 2.0)])
    with pytest.raises(InputError):
        influence_lines(paper_beam(), [(1.0, 2.0, 3.0)], abscissa="time")
