"""The report section of a cross-section from geometry (``[section]``).

Coverage: the section is active only with a ``[section]`` table; it has the geometry,
properties (with the FE columns when sectionproperties is installed, a sentence saying how
to install it otherwise) and mass tables, the mass-centre sentence and the outline figure;
it survives the section cache's JSON round trip, and the figure renders.
"""

from __future__ import annotations

from pathlib import Path

import pytest

import ftvib.reports.content.crosssection as content
from ftvib.input.config import load_config
from ftvib.reports.content import active_sections
from ftvib.reports.content.base import ReportData
from ftvib.reports.content.store import section_from_json, section_to_json
from ftvib.reports.figures import figure_svg

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "plate_girder_section.toml"


def test_active_only_with_a_section_table() -> None:
    assert "crosssection" in active_sections(load_config(EXAMPLE))
    assert "crosssection" not in active_sections(load_config(None))


def test_section_content_and_round_trip(monkeypatch: pytest.MonkeyPatch) -> None:
    config = load_config(EXAMPLE)
    monkeypatch.setattr(content, "available", lambda: False)
    sec = content.build(ReportData(config))
    kinds = [b["kind"] for b in sec.blocks]
    assert kinds.count("table") == 3 and kinds[-1] == "figure"
    text = " ".join(b.get("text", "") for b in sec.blocks)
    assert "pip install ftvib[sections]" in text
    assert "above the centroid $S$" in text and "neglects" in text
    props = next(b for b in sec.blocks if b["kind"] == "table" and "properties" in b["caption"])
    assert len(props["columns"]) == 3
    back = section_from_json(section_to_json(sec))
    assert back.blocks == sec.blocks
    assert figure_svg(back.figures[0].build()).startswith(b"<?xml")


def test_section_with_finite_elements() -> None:
    pytest.importorskip("sectionproperties")
    sec = content.build(ReportData(load_config(EXAMPLE)))
    props = next(b for b in sec.blocks if b["kind"] == "table" and "properties" in b["caption"])
    assert props["columns"][3:] == ["FE", "difference"]
    assert any("agree to" in b.get("text", "") for b in sec.blocks)


def test_section_with_the_model_says_its_frequencies_are_the_models(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    """With ``[model] mass_centre = "section"`` the paragraph gives the model's own numbers."""
    path = tmp_path / "model.toml"
    path.write_text(EXAMPLE.read_text() + '\n[model]\nmass_centre = "section"\n')
    monkeypatch.setattr(content, "available", lambda: False)
    text = " ".join(b.get("text", "") for b in content.build(ReportData(load_config(path))).blocks)
    assert "[model] table includes it" in text and "from this section" in text
    assert "would be" not in text and "follow the paper's model" not in text
    plain = content.build(ReportData(load_config(EXAMPLE))).blocks
    assert "would be" in " ".join(b.get("text", "") for b in plain)
