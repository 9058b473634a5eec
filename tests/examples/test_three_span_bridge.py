"""``examples/three_span_bridge.py``: the result stated in its docstring.

Sources: Wittrick & Williams, *Q. J. Mech. Appl. Math.* 24 (1971) 263-284 (the count);
Rayleigh's theorem of constraints (Courant & Hilbert, *Methods of Mathematical Physics* I,
1953, Ch. VI, Sec. 1.4: adding a constraint raises no frequency, removing one lowers none)
for the bounds by the spans hinged and clamped at the piers; the symmetry of the spans
40-50-40 for the modes.  The first frequency and its bounds are regression values.
"""

from __future__ import annotations

import pytest
from example_tools import load_example


def test_three_span_bridge_example() -> None:
    out = load_example("three_span_bridge").main()
    for block in ("vertical", "coupled"):
        assert out[f"{block}_certified"] == 1.0  # J steps from k-1 to k in every bracket
        assert out[f"{block}_bounded"] == 1.0  # all 20, hinged <= continuous <= clamped
        # Hermite cubics from above; 1e-5 on 32 elements a span (the 8th mode: 1.2e-5 h^4
        # scaled, measured 7e-6)
        assert 0.0 < out[f"{block}_fe_smallest"] <= out[f"{block}_fe_largest"] < 1e-5
    # Regression (docstring values)
    assert out["vertical_omega_1"] == pytest.approx(7.603, abs=1e-3)
    assert out["vertical_lower_1"] == pytest.approx(6.008, abs=1e-3)
    assert out["vertical_upper_1"] == pytest.approx(13.62, abs=1e-2)
    # symmetric spans: the modes are symmetric or antisymmetric to rounding
    assert out["mode_1_symmetric"] < 1e-9 and out["mode_2_antisymmetric"] < 1e-9
    assert out["mode_1_peak_at"] == pytest.approx(65.0, abs=0.2)
