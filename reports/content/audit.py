"""Report section "Audit": the paper's printed equations, Table 1 and claims (placeholder)."""

from __future__ import annotations

from ftvib.reports.content.base import ReportData, Section, optional_module, unavailable


def build(data: ReportData) -> Section:
    """The audit section."""
    sec = Section("audit", "Audit of the paper")
    if optional_module("ftvib.audit") is None:
        unavailable(sec, "The audit of Table 1 and of the paper's claims", "ftvib.audit")
    return sec
