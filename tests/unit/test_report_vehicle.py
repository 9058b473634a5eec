"""Unit tests of the report section ``vehicle`` (:mod:`ftvib.reports.content.vehicle`).

Coverage: the section is active only with a ``[vehicle]`` table; it builds without
failures for a small case (3 half-wave numbers), with the vehicle-data and extremes tables,
two figures, a summary line, and the damping note when ``[damping]`` is present (checked
through a stand-in :class:`ftvib.forced.damping.Damping`, since ``[damping]`` is another feature);
the section renders to HTML; with damping, the text says that the moving force compared
is the damped closed form.
"""

from __future__ import annotations

import dataclasses

from vehicle_tools import table

from ftvib.forced.damping import Damping
from ftvib.input.config import parse_config
from ftvib.reports import render_html
from ftvib.reports.content import active_sections
from ftvib.reports.content import vehicle as section
from ftvib.reports.content.base import ReportData
from ftvib.reports.sample import minimal_context


def test_active_only_with_the_table() -> None:
    with_table = parse_config(table(modes="3"), "t")
    without = dataclasses.replace(with_table, vehicle=None)
    assert "vehicle" in active_sections(with_table)
    assert "vehicle" not in active_sections(without)


def test_section_builds_and_renders() -> None:
    cfg = parse_config(table(modes="3", e='"1 m"', unsprung_mass='"1 t"'), "t")
    sec = section.build(ReportData(cfg))
    assert not sec.failures
    kinds = [b["kind"] for b in sec.blocks]
    assert kinds.count("table") == 2 and kinds.count("figure") == 2
    extremes = next(
        b for b in sec.blocks if b["kind"] == "table" and b["columns"][1] == "sprung mass"
    )
    assert len(extremes["rows"]) == 6
    assert [f.name for f in sec.figures] == ["vehicle-histories", "vehicle-contact"]
    assert len(sec.summary) == 1 and "moving force" in sec.summary[0]
    assert "undamped closed form" not in " ".join(b.get("text", "") for b in sec.blocks)
    html = render_html(minimal_context(sections=[sec.as_context()], figures=sec.figures))
    assert "sprung mass" in html


def test_damping_note() -> None:
    cfg = dataclasses.replace(parse_config(table(modes="2"), "t"), damping=Damping(ratio=0.02))
    sec = section.build(ReportData(cfg))
    text = " ".join(b.get("text", "") for b in sec.blocks)
    # The moving force it is compared with is the damped closed form with the same ratios.
    assert "damping ratio 0.02" in text and "damped closed form" in text
    assert "undamped closed form" not in text
    assert sec.figures[0].caption.endswith("beam damping ratio 0.02.")
