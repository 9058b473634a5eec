"""Unit tests of the range-free check of quoted percentages (ftvib.audit.quoted).

Coverage: the factor found reproduces the target change exactly; a quoted pattern built
from the computation at a known factor is recognised, and the factor recovered; a pattern
the equations cannot give is rejected; a target out of reach gives no factor.
"""

from __future__ import annotations

import pytest

from ftvib.audit.claims import _range_free
from ftvib.audit.context import ClaimContext
from ftvib.audit.freqstudy import FrequencyStudy
from ftvib.audit.quoted import changes_at, match_first
from ftvib.model.beam import paper_beam
from ftvib.paper.printed_table1 import load_table1

BEAM = paper_beam()


def _ctx() -> ClaimContext:
    return ClaimContext(BEAM, FrequencyStudy(BEAM), load_table1())


def test_factor_reproduces_target() -> None:
    found = match_first(BEAM, "CM", 0, 0.06)
    assert found.factor is not None
    # Bisection to 60 halvings of ln f: the change matches far below the quoted digits.
    assert abs(found.changes[0]) == pytest.approx(0.06, rel=1e-9)


def test_known_pattern_recovers_its_factor() -> None:
    """Quotes made from the computation at f = 1.3 must be reproduced, at f = 1.3."""
    c = changes_at(BEAM, "ThetaM", 1.3)
    quotes = tuple(abs(float(x)) for x in c)
    ok, text = _range_free(_ctx(), "ThetaM", quotes)  # type: ignore[arg-type]
    assert ok, text
    first = max(range(3), key=lambda i: quotes[i])
    assert match_first(BEAM, "ThetaM", first, quotes[first]).factor == pytest.approx(1.3, rel=1e-9)


def test_impossible_pattern_is_rejected() -> None:
    """ThetaM cannot move omega_sigma_1 by 20 % while moving omega_sigma_3 by only 1 %."""
    ok, _ = _range_free(_ctx(), "ThetaM", (0.20, 0.20, 0.01))
    assert not ok


def test_unreachable_target_gives_no_factor() -> None:
    """Jd hardly matters (Sec. 3.1): no 10x increase changes omega_sigma_1 by 50 %."""
    assert match_first(BEAM, "Jd", 0, 0.5).factor is None


def test_cs_reading_with_zero_zM() -> None:
    """Regression: hold="CS" with zM = 0 divided by zM^2 (ZeroDivisionError in the report).

    With zM = 0, CS = CM and the CS-held reading is the CM-held one.
    """
    beam = BEAM.with_(zM=0.0)
    assert match_first(beam, "Jz", 0, 0.01, "CS") == match_first(beam, "Jz", 0, 0.01, "CM")
