"""The report's Table 1 shows every printed value with exactly the digits the paper prints.

Coverage: every "paper" cell of the report's Table 1 (:func:`ftvib.reports.content.forced.
table1_cells`) against the package's one copy of the printed table
(:func:`ftvib.paper.printed_table1.load_table1`): the same decimal number in mm or mrad,
with the same significant digits (trailing zeros included), so that the printed 0.01559 and
0.01560 rad of the audit's finding are told apart; conversions only move the decimal point.
"""

from __future__ import annotations

from decimal import Decimal

import pytest

from ftvib.paper.printed_table1 import load_table1
from ftvib.paper.table1 import compute_table1
from ftvib.reports.content.forced import printed_in, table1_cells


def _significant(text: str) -> str:
    return text.replace("-", "").replace(".", "").lstrip("0")


def test_every_printed_cell_is_shown_verbatim() -> None:
    table = load_table1()
    cells = table1_cells(compute_table1())
    shown = 0
    for i, row in enumerate(cells):
        for k, q in enumerate(("w", "v", "theta")):
            cell = row[3 + 3 * k + 1]
            text = table.texts[q][i]
            if not text:
                assert cell is None
                continue
            assert Decimal(cell) == Decimal(text).scaleb(3), (q, i, cell, text)
            assert _significant(cell) == _significant(text), (q, i, cell, text)
            shown += 1
    assert shown == 18 * 3 - 1  # one theta is illegible in the source
    theta = [row[10] for row in cells]
    assert "15.59" in theta and "15.60" in theta  # the transposed entry stays visible


def test_printed_in_keeps_every_digit() -> None:
    assert printed_in("0.01560", 1e3) == "15.60"
    assert printed_in("0.03765", 1e3) == "37.65"
    assert printed_in("-0.00031", 1e3) == "-0.31"
    assert printed_in(None, 1e3) is None
    with pytest.raises(ValueError):
        printed_in("1", 2.5)
