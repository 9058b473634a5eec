"""Unit tests of the Table 1 consistency check (:mod:`ftvib.audit.consistency`).

Coverage: a table that obeys the laws exactly (after rounding to the printed digits) has no
violation; one transposed entry in a group of four is blamed, with the true value implied;
a disagreement in a group of two is undecidable and lists both entries; a missing entry
takes part in no relation and gets the value the laws imply; half-units follow the printed digits.
"""

from __future__ import annotations

import numpy as np
import pytest

from ftvib.audit.consistency import check_consistency, load_scale
from ftvib.paper.printed_table1 import COLUMNS, PrintedTable, _half_unit, load_table1, parse_table


def lawful_table() -> PrintedTable:
    """The paper's load cases with entries that obey the laws exactly, rounded like Table 1.

    u(c) per column is an arbitrary smooth function of the speed (a regression-free
    synthetic table: only the laws matter here).
    """
    t = load_table1()
    u = {"w": 6.5e-7 * (1 + 0.01 * t.speed), "v": -2.0e-7 * (1 + 0.012 * t.speed)}
    u["theta"] = 1.4e-7 * (1 + 0.011 * t.speed)
    for col in COLUMNS:
        exact = load_scale(t, col) * u[col]
        step = 2.0 * t.half_units[col]
        t = t.with_values(col, np.round(exact / step) * step)
    return t


def test_half_unit_follows_printed_digits() -> None:
    assert _half_unit("0.00031") == pytest.approx(5e-6)
    assert _half_unit("-0.01040") == pytest.approx(5e-6)
    assert _half_unit("12") == pytest.approx(0.5)
    assert _half_unit("1.5e-3") == pytest.approx(5e-5)


def test_lawful_table_has_no_violation() -> None:
    result = check_consistency(lawful_table())
    assert result.relations and result.n_failed == 0
    assert result.violations == []


def test_transposed_entry_is_blamed_with_true_value() -> None:
    t = lawful_table()
    # Row 16 (P=50000, e=2, v=20) is in a group of four (speed 20 m/s is in both loads).
    i = 16
    true = t.values["v"][i]
    text = f"{abs(true):.5f}"
    digits = list(text)
    # swap the last two differing digits (a transposition)
    k = max(j for j in range(len(digits) - 1) if digits[j] != digits[j + 1] and digits[j] != ".")
    digits[k], digits[k + 1] = digits[k + 1], digits[k]
    wrong = -float("".join(digits))
    bad = t.with_values("v", np.where(np.arange(len(t)) == i, wrong, t.values["v"]))
    result = check_consistency(bad)
    assert [(v.row, v.column, v.decided) for v in result.violations] == [(i, "v", True)]
    v = result.violations[0]
    assert v.implied_range[0] <= true <= v.implied_range[1]
    assert "transposed" in v.note


def test_pair_disagreement_is_undecidable() -> None:
    t = lawful_table()
    # Speed 30 m/s only has P=1500 with e=1 and e=2: a group of two.
    i = 2
    bad = t.with_values(
        "theta", np.where(np.arange(len(t)) == i, 2 * t.values["theta"], t.values["theta"])
    )
    result = check_consistency(bad)
    rows = sorted(v.row for v in result.violations)
    assert rows == [2, 7]
    assert not any(v.decided for v in result.violations)
    assert all("undecidable" in v.note for v in result.violations)


def test_missing_entry_is_skipped() -> None:
    text = (
        "P_kp,e_m,speed_m_s,w_m,v_m,theta_rad\n"
        "1500,1,20,0.00098,-0.00031,0.00021\n"
        "1500,2,20,0.00098,-0.00062,\n"
    )
    t = parse_table(text)
    assert np.isnan(t.values["theta"][1]) and np.isnan(t.half_units["theta"][1])
    result = check_consistency(t)
    assert {r.column for r in result.relations} == {"w", "v"}
    assert result.violations == []
    # ... but the laws imply it: theta(e=2) = 2 theta(e=1) = 0.00042 +- 1e-5.
    (missing,) = result.missing
    assert (missing.row, missing.column) == (1, "theta")
    assert missing.implied == pytest.approx(0.00042)
    assert missing.implied_range == pytest.approx((0.00041, 0.00043))
