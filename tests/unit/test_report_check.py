"""The report's independent check: its verdict when the FE differs by more than expected.

Regression of the section's logic (no published value): the finite elements are replaced by
closed form x (1 + delta), and the refined FE run by a chosen difference, so the verdict
("converge" or "FAILS") is decided by the section's rule alone.
"""

from __future__ import annotations

import pytest

from ftvib.input.config import load_config
from ftvib.reports.content import check
from ftvib.reports.content.base import ReportData


def _paragraphs(monkeypatch: pytest.MonkeyPatch, delta: float, refined: float) -> str:
    def fake_fe(data: ReportData, rows: list) -> list[dict[str, float]]:
        return [{q: r.computed[q] * (1.0 + delta) for q in ("w", "v", "theta")} for r in rows]

    monkeypatch.setattr(check, "_fe_extremes", fake_fe)
    monkeypatch.setattr(check, "_refined_difference", lambda data, row: refined)
    monkeypatch.setattr(check, "_history_figure", lambda data: None)
    sec = check.build(ReportData(load_config(None), lambda _m: None))
    return " ".join(b["text"] for b in sec.blocks if b["kind"] == "paragraph")


def test_agreement_within_the_criterion_confirms(monkeypatch: pytest.MonkeyPatch) -> None:
    text = _paragraphs(monkeypatch, 0.5 * check.AGREEMENT, refined=1.0)
    assert "confirmed independently" in text and "FAILS" not in text


def test_converging_fe_is_its_discretisation_error(monkeypatch: pytest.MonkeyPatch) -> None:
    delta = 2 * check.AGREEMENT
    text = _paragraphs(monkeypatch, delta, refined=0.5 * delta)
    assert "converge to the closed form" in text and "FAILS" not in text


def test_non_converging_fe_fails_the_check(monkeypatch: pytest.MonkeyPatch) -> None:
    delta = 2 * check.AGREEMENT
    text = _paragraphs(monkeypatch, delta, refined=0.9 * delta)
    assert "FAILS" in text
