"""The example ``section_from_geometry``: the numbers its docstring states."""

from __future__ import annotations

import pytest
from example_tools import load_example


def test_section_from_geometry() -> None:
    out = load_example("section_from_geometry").main()
    # The docstring's numbers, rounded to the digits it prints.
    assert out["zM"] == pytest.approx(-0.4791, abs=5e-5)
    assert out["CM"] == pytest.approx(3.944e-4, abs=5e-8)
    assert 0 < out["CM"] / out["CM_textbook"] - 1 < 0.0015  # secondary warping: 0.1 %
    assert out["m"] == pytest.approx(471.9, abs=0.05)
    assert out["ThetaM"] == pytest.approx(268.8, abs=0.05)
    assert out["omega_vertical_1"] == pytest.approx(42.09, abs=0.005)
    (n1, b1, w1), (n2, b2, w2) = out["omega_coupled"]
    assert (n1, b1, n2, b2) == (1, "lateral", 1, "torsional")
    assert w1 == pytest.approx(6.236, abs=5e-4) and w2 == pytest.approx(11.35, abs=5e-3)


def test_section_from_geometry_fe_claim() -> None:
    """The docstring's "agrees with the FE to within 2.5 %" (needs sectionproperties)."""
    pytest.importorskip("sectionproperties")
    out = load_example("section_from_geometry").main()
    assert out["fe_largest_difference"] < 0.025
