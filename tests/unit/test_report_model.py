"""Unit tests of the report's "model in force" section (:mod:`ftvib.reports.content.model`).

Coverage: the section is active only with a ``[model]`` table; it prints the paper's two
densities and each term in force as an equation (the terms marked "beyond the paper"), the
derived equations each term changes, a row per term and one for all together in the table
of effects (the mass centre leaves the vertical frequency, the axial force changes every
column), the 18 cases of Table 1; a ``[model]`` with no term in force says so; the section
survives the store's round trip.
"""

from __future__ import annotations

from pathlib import Path

import pytest

import ftvib.reports.content.model as content
from ftvib.input.config import load_config
from ftvib.reports.content import active_sections
from ftvib.reports.content.base import ReportData
from ftvib.reports.content.store import section_from_json, section_to_json

CONFIG = Path(__file__).parents[2].joinpath("ftvib", "data", "paper_bridge.toml").read_text()
MODEL = '[model]\nmass_centre = "0.287 m"\naxial_force = "-20 MN"\narea = "0.62 m^2"\n'


@pytest.fixture
def model_file(tmp_path: Path) -> Path:
    path = tmp_path / "model.toml"
    path.write_text(f"{CONFIG}\n{MODEL}")
    return path


def test_active_only_with_a_model_table(model_file: Path) -> None:
    assert "model" in active_sections(load_config(str(model_file)))
    assert "model" not in active_sections(load_config(None))


def test_section_content_and_round_trip(model_file: Path) -> None:
    sec = content.build(ReportData(load_config(str(model_file))))
    equations = [b for b in sec.blocks if b["kind"] == "equation"]
    assert len(equations) == 4  # U, T of the paper, then mass centre and axial force
    assert [b["status"] for b in equations] == [None, None, "beyond the paper", "beyond the paper"]
    assert "z_{G}" in equations[2]["latex"] and "N" in equations[3]["latex"]
    tables = [b for b in sec.blocks if b["kind"] == "table"]
    changed, effects, table1 = tables
    assert [r[0] for r in changed["rows"]] == [{"plain": "mass centre"}, {"plain": "axial force"}]
    assert "M_n" in changed["rows"][0][1]["plain"] and "7" not in changed["rows"][0][1]["plain"]
    names = [r[0] for r in effects["rows"]]
    assert names == [{"plain": "mass centre"}, {"plain": "axial force"}, {"plain": "all together"}]
    assert effects["rows"][0][1] == "+0.00\u00a0%"  # w does not see the mass centre
    assert all("+0.00" not in str(cell) for cell in effects["rows"][1][1:4])
    assert len(table1["rows"]) == 18
    back = section_from_json(section_to_json(sec))
    assert back.blocks == sec.blocks


def test_a_model_without_terms_says_so(tmp_path: Path) -> None:
    path = tmp_path / "zero.toml"
    path.write_text(f'{CONFIG}\n[model]\nmass_centre = "0 m"\n')
    sec = content.build(ReportData(load_config(str(path))))
    assert [b["kind"] for b in sec.blocks] == ["paragraph"]
    assert "no term" in sec.blocks[0]["text"]
