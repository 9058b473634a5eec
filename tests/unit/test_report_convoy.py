"""Report section "a convoy of axles": appears only with a [loads] table; its blocks and
figures are built (regression of the section's structure, numbers checked elsewhere)."""

from __future__ import annotations

from ftvib.input.config import default_config_text, parse_config
from ftvib.reports.content import active_sections
from ftvib.reports.content import convoy as section
from ftvib.reports.content.base import ReportData

LOADS = """
[loads]
[[loads.vehicle]]
preset = "lm1-tandem"
e = "2 m"
[[loads.vehicle]]
preset = "h20"
gap = "8 m"
e = "-1 m"
"""


def test_section_only_with_loads() -> None:
    assert "convoy" not in active_sections(parse_config(default_config_text(), "x"))
    assert "convoy" in active_sections(parse_config(default_config_text() + LOADS, "x"))


def test_section_blocks_and_figures() -> None:
    cfg = parse_config(default_config_text() + LOADS, "x")
    sec = section.build(ReportData(cfg))
    assert not sec.failures
    kinds = [b["kind"] for b in sec.blocks]
    assert kinds.count("figure") == 3 and "table" in kinds
    assert [f.name for f in sec.figures] == [
        "convoy-axles",
        "convoy-histories",
        "convoy-amplification",
    ]
    assert "20 m/s" in sec.blocks[0]["text"]  # no loads.speed: the paper's 20 m/s, stated
    table = next(b for b in sec.blocks if b["kind"] == "table")
    assert len(table["rows"]) == 6
    for fig in sec.figures:
        fig.build()


def test_section_uses_the_config_damping() -> None:
    """With [damping] every computation is damped and the text says so; Rayleigh damping
    that would overdamp the higher modes makes the section use fewer half-wave numbers."""
    text = default_config_text() + LOADS
    undamped = section.build(ReportData(parse_config(text, "x")))
    assert "undamped, as in the paper" in undamped.blocks[0]["text"]
    data = ReportData(parse_config(text + '\n[damping]\nratio = "2 %"\n', "x"))
    sec = section.build(data)
    assert not sec.failures
    assert "[damping] table (damping ratio 0.02" in sec.blocks[0]["text"]
    assert data.step("convoy response", lambda: None).damping == data.config.damping
    assert data.step("convoy speed sweep", lambda: None).damping == data.config.damping
    # 2 % at 0.9 Hz and 3 % at 5 Hz: b = 1.7e-3 s, so the ratio exceeds 1 above 1.2e3 rad/s,
    # below the highest modes of 32 half-wave numbers: those modes are overdamped, which the
    # closed form handles (derivation/overdamped.py), so all 32 are used.
    rayleigh = '\n[damping]\nrayleigh = [{frequency = "0.9 Hz", ratio = 0.02}, '
    rayleigh += '{frequency = "5 Hz", ratio = 0.03}]\n'
    data = ReportData(parse_config(text + rayleigh, "x"))
    sec = section.build(data)
    assert not sec.failures
    modes = data.step("convoy response", lambda: None).modes
    assert modes == 32 and data.step("convoy response", lambda: None).damping.rayleigh
