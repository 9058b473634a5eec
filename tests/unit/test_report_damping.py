"""The report's damping section (:mod:`ftvib.reports.content.damping`).

Coverage: the section builds from a config with a [damping] table (ratios table, figure,
Table 1 cases, a summary line) applies Rayleigh damping that overdamps the upper modes, and reports a damping it cannot
apply (a ratio above the cap) instead of failing.
"""

from __future__ import annotations

from pathlib import Path

from ftvib.input.config import parse_config
from ftvib.reports.content import damping
from ftvib.reports.content.base import ReportData
from ftvib.reports.texttools import plain_text

PAPER = Path(__file__).parents[2].joinpath("ftvib", "data", "paper_bridge.toml").read_text()


def test_section_builds_with_ratios_figure_and_cases() -> None:
    cfg = parse_config(PAPER + '\n[damping]\nratio = "2 %"\n', "d.toml")
    sec = damping.build(ReportData(cfg))
    kinds = [b["kind"] for b in sec.blocks]
    assert kinds.count("table") == 2 and "figure" in kinds
    ratios = next(b for b in sec.blocks if b["kind"] == "table")
    assert all(row[-1] == 0.02 for row in ratios["rows"])
    assert sec.figures[0].name == "damping-amplification"
    assert sec.summary and "0.02" in sec.summary[0]


def test_rayleigh_that_overdamps_upper_modes_is_applied() -> None:
    table = (
        '\n[damping]\nrayleigh = [{frequency = "0.9 Hz", ratio = 0.05}, '
        '{frequency = "2 Hz", ratio = 0.05}]\n'
    )
    sec = damping.build(ReportData(parse_config(PAPER + table, "d.toml")))
    assert not any("cannot be applied" in b.get("text", "") for b in sec.blocks)
    assert "figure" in [b["kind"] for b in sec.blocks]


def test_rayleigh_beyond_the_ratio_cap_is_reported() -> None:
    # b = 2e3 / (w1 + w2) s: a ratio above 1e6 from about 5 Hz on.
    table = (
        '\n[damping]\nrayleigh = [{frequency = "0.001 Hz", ratio = 1000}, '
        '{frequency = "0.002 Hz", ratio = 1000}]\n'
    )
    sec = damping.build(ReportData(parse_config(PAPER + table, "d.toml")))
    assert "cannot be applied" in plain_text(sec.blocks[-1]["text"])
