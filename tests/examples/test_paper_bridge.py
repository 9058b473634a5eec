"""examples/paper_bridge.py shows what its docstring says.

Validation against the paper (Michaltsos et al. 2005, Sec. 3.1 inputs, Table 1) and the
project's own findings (determinant = closed form; the audit: w about 20 % low).
"""

from __future__ import annotations

import mpmath
import pytest
from example_tools import load_example


@pytest.fixture(scope="module")
def result() -> dict:
    return load_example("paper_bridge").main()


def test_first_three_coupled_frequencies(result: dict) -> None:
    # The docstring's values are rounded to 5 significant digits: 5e-5 relative covers it.
    assert result["omega"] == pytest.approx([6.2995, 25.145, 32.655], rel=5e-5)
    assert result["n"] == [1, 2, 1]
    assert result["branches"] == ["lateral", "lateral", "torsional"]


def test_determinant_agrees_with_closed_form_to_30_digits(result: dict) -> None:
    # Both are computed with 30 significant digits (+10 guard digits); the determinant
    # roots agree with the closed form to ~46 digits (tests/validation/test_determinant.py),
    # so the 30-digit strings may differ by at most one unit in the last place.
    for a, b in zip(result["closed_form_digits"], result["determinant_digits"], strict=True):
        assert abs(mpmath.mpf(a) - mpmath.mpf(b)) <= mpmath.mpf(10) ** -28 * mpmath.mpf(a)


def test_table1_w_low_v_theta_close(result: dict) -> None:
    # The audit's findings with the default inputs: w is 17-24 % below print, v within 3 %,
    # theta within 4 % except the misprinted entry (0.01560 for 0.01650, +7.9 %).
    w = result["w_deviation"]
    assert all(-0.25 < d < -0.15 for d in w)
    assert max(abs(d) for d in result["v_deviation"]) < 0.03
    theta = sorted(abs(d) for d in result["theta_deviation"] if d is not None)
    assert theta[-2] < 0.04 and 0.07 < theta[-1] < 0.09
