"""Report section "Conclusions": the paper's conclusions with verdicts (placeholder)."""

from __future__ import annotations

from ftvib.reports.content.base import ReportData, Section, optional_module, unavailable


def build(data: ReportData) -> Section:
    """The conclusions section."""
    sec = Section("conclusions", "The paper's conclusions")
    if optional_module("ftvib.audit") is None:
        unavailable(sec, "The verdicts on the paper's conclusions", "ftvib.audit")
    return sec
