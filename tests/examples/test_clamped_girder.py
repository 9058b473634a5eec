"""``examples/clamped_girder.py``: the result stated in its docstring.

Sources: Blevins, *Formulas for Natural Frequency and Mode Shape* (1979), Table 8-1 (first
``beta l``: clamped-pinned 3.92660231, clamped-clamped 4.73004074, to the 8 digits printed);
the fork span's ``beta l = pi`` is the paper's Eq. (7).  The coupled ratios are regression
values of this code.
"""

from __future__ import annotations

import math

import pytest
from example_tools import load_example


def test_clamped_girder_example() -> None:
    out = load_example("clamped_girder").main()
    # certified roots in double precision (rtol 4 eps): Blevins' 8 printed digits
    assert out["beta_l_fork-fork"] == pytest.approx(math.pi, rel=1e-12)
    assert out["beta_l_clamped-fork"] == pytest.approx(3.92660231, abs=1e-8)
    assert out["beta_l_clamped-clamped"] == pytest.approx(4.73004074, abs=1e-8)
    assert out["ratio_vertical_clamped-fork"] == pytest.approx(
        (3.92660231 / math.pi) ** 2, rel=1e-8
    )
    assert out["ratio_vertical_clamped-clamped"] == pytest.approx(
        (4.73004074 / math.pi) ** 2, rel=1e-8
    )
    # Regression (docstring values, 3 decimals)
    assert out["ratio_coupled_clamped-fork"] == pytest.approx(1.560, abs=1e-3)
    assert out["ratio_coupled_clamped-clamped"] == pytest.approx(2.262, abs=1e-3)
    # Kinematic and natural end conditions of the exact mode, to rounding
    assert out["clamp_slope"] < 1e-9 and out["fork_curvature"] < 1e-9
    assert out["fork_slope"] > 1.0
