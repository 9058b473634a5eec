"""Table 1 of the paper (Michaltsos, Sarantithou & Sophianopoulos 2005, Sec. 3.2) recomputed.

Source: Table 1 as printed (``ftvib/data/table1.csv``, copied from the paper's text; one
``theta`` is illegible).  The computed values are not expected to equal the printed ones
(the paper does not print E and G, and its numerics are unknown); explaining the deviations
is the audit's job.  What is checked here: the printed data are read completely; the rows
are computed at midspan in the printed order; the printed structure of the table holds for
the computed one (the ``w`` column does not depend on ``e``; ``v`` and ``theta`` double with
``e``; all columns scale with ``P``); deviations are ``(computed - paper) / |paper|``; and a
regression of the computed numbers with the paper's beam (labelled regression: its source is
this code, cross-checked by the FE model in ``test_fem_vs_closed_form.py``).
"""

from __future__ import annotations

import pytest

from ftvib.forced.response import moving_load_response
from ftvib.model.beam import MovingLoad, paper_beam
from ftvib.model.units import KP
from ftvib.paper.table1 import compute_table1, printed_table1


def test_printed_table_is_complete() -> None:
    table = printed_table1()
    assert len(table) == 18
    assert int((~table.present("theta")).sum()) == 1
    assert set(zip(table.P_kp.tolist(), table.e.tolist(), strict=True)) == {
        (1500.0, 1.0),
        (1500.0, 2.0),
        (50000.0, 1.0),
        (50000.0, 2.0),
    }
    assert all(table.values["v"] < 0) and all(table.values["w"] > 0)


def test_rows_match_single_responses() -> None:
    rows = compute_table1()
    beam = paper_beam()
    for r in rows[::5]:
        resp = moving_load_response(beam, MovingLoad(r.P_kp * KP, r.e, r.speed))
        # Same closed form, different time grids: the refined extremes agree to ~1e-6 of the
        # range (ripples of high modes, see test_response.py).
        assert r.computed["w"] == pytest.approx(resp.extremes["w"].max.value, rel=1e-6)
        assert r.computed["v"] == pytest.approx(resp.extremes["v"].min.value, rel=1e-6)
        assert r.computed["theta"] == pytest.approx(resp.extremes["theta"].max.value, rel=1e-6)


def test_structure_of_the_table() -> None:
    rows = {(r.P_kp, r.e, r.speed): r for r in compute_table1()}
    for (P, e, c), r in rows.items():
        if e == 2.0:
            one = rows[(P, 1.0, c)]
            # Linearity in e (Eq. 19b) and independence of w from e (Eq. 19a): exact.
            assert r.computed["w"] == pytest.approx(one.computed["w"], rel=1e-12)
            assert r.computed["v"] == pytest.approx(2 * one.computed["v"], rel=1e-12)
            assert r.computed["theta"] == pytest.approx(2 * one.computed["theta"], rel=1e-12)
    for c in (20.0, 25.0):  # speeds with both loads
        light, heavy = rows[(1500.0, 1.0, c)], rows[(50000.0, 1.0, c)]
        for q in ("w", "v", "theta"):
            assert heavy.computed[q] == pytest.approx(50000 / 1500 * light.computed[q], rel=1e-12)


def test_deviation_definition() -> None:
    for r in compute_table1():
        for q in ("w", "v", "theta"):
            p = r.paper[q]
            if p is None:
                assert r.deviation[q] is None
            else:
                assert r.deviation[q] == pytest.approx((r.computed[q] - p) / abs(p), rel=1e-12)


# Regression (this code, paper_beam(), 32 modes), not a published value.
REGRESSION = {
    (1500.0, 1.0, 20.0): (7.409567e-04, -3.104227e-04, 2.182814e-04),
    (1500.0, 2.0, 40.0): (1.099393e-03, -9.438413e-04, 6.408076e-04),
    (50000.0, 1.0, 10.0): (2.431573e-02, -1.061038e-02, 7.560589e-03),
    (50000.0, 2.0, 25.0): (2.901693e-02, -2.444261e-02, 1.682834e-02),
}


def test_regression_values() -> None:
    rows = {(r.P_kp, r.e, r.speed): r for r in compute_table1()}
    for key, (w, v, th) in REGRESSION.items():
        r = rows[key]
        # Seven printed digits.
        assert r.computed["w"] == pytest.approx(w, rel=2e-6)
        assert r.computed["v"] == pytest.approx(v, rel=2e-6)
        assert r.computed["theta"] == pytest.approx(th, rel=2e-6)


def test_modes_argument() -> None:
    one = compute_table1(modes=1)
    assert all(r.modes == 1 for r in one)
    full = compute_table1()
    # One half-wave underestimates w at midspan (96/pi^4 of the static value).
    assert all(a.computed["w"] < b.computed["w"] for a, b in zip(one, full, strict=True))
