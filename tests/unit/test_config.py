"""Unit tests of :mod:`ftvib.input.config`: TOML input files.

Coverage: the embedded default is the paper's bridge (Sec. 3.1) exactly, bit for bit, both
directly and after ``config --show`` text is written to a file and read back;
``beam_to_toml`` round-trips any valid beam exactly; every class of bad input raises
:class:`InputError` naming the field (``config``, ``beam``, ``beam.<key>``, ``report``,
``report.title``).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ftvib.input.config import (
    DEFAULT_TITLE,
    MAX_FILE_BYTES,
    Config,
    beam_to_toml,
    default_config_text,
    load_config,
    parse_config,
)
from ftvib.model.beam import BEAM_FIELDS, Beam, paper_beam
from ftvib.model.errors import InputError

GOOD_LINES = {
    "span": '"50 m"',
    "E": '"2.1e6 kp/cm^2"',
    "G": '"8.1e9 kp/m^2"',
    "Jy": '"0.277 m^4"',
    "Jz": '"1.654 m^4"',
    "Jd": '"6e-5 m^4"',
    "CM": '"0.88 m^6"',
    "zM": '"1.376 m"',
    "m": '"2512 kp*s^2/m^2"',
    "ThetaM": '"1476.6 kp*s^2"',
}


def beam_toml(extra: str = "", **overrides: str | None) -> str:
    """A [beam] table with the paper's values; ``key=None`` drops a key."""
    lines = ["[beam]"]
    for key, value in {**GOOD_LINES, **overrides}.items():
        if value is not None:
            lines.append(f"{key} = {value}")
    return "\n".join(lines) + "\n" + extra


# ---------------------------------------------------------------- the default and round trips


def test_default_is_paper_beam_exactly() -> None:
    config = load_config(None)
    assert isinstance(config, Config)
    assert config.beam == paper_beam()
    assert config.source_text == default_config_text()
    assert len(config.sha256) == 64


def test_show_text_written_to_file_gives_same_beam(tmp_path: Path) -> None:
    path = tmp_path / "my.toml"
    path.write_text(default_config_text(), encoding="utf-8")
    config = load_config(path)
    assert config.beam == paper_beam()
    assert config.title == load_config(None).title
    assert config.sha256 == load_config(None).sha256
    assert config.source_name == str(path)


def test_default_marks_E_and_G_as_assumptions() -> None:
    lines = {ln.split("=")[0].strip(): ln for ln in default_config_text().splitlines() if "=" in ln}
    assert '"2.1e10 kp/m^2"' in lines["E"] and "ASSUMPTION" in lines["E"]
    assert '"8.1e9 kp/m^2"' in lines["G"] and "ASSUMPTION" in lines["G"]
    for key in ("span", "Jy", "Jz", "Jd", "CM", "zM", "m", "ThetaM"):
        assert "ASSUMPTION" not in lines[key]


def test_kp_per_cm2_input_equals_paper_beam() -> None:
    assert parse_config(beam_toml(), "t").beam == paper_beam()


def test_default_title_when_no_report_table() -> None:
    assert parse_config(beam_toml(), "t").title == DEFAULT_TITLE


def test_title_is_read() -> None:
    config = parse_config(beam_toml('[report]\ntitle = "My \\"bridge\\""\n'), "t")
    assert config.title == 'My "bridge"'


def test_negative_zM_is_allowed() -> None:
    assert parse_config(beam_toml(zM='"-1.376 m"'), "t").beam.zM == -1.376


def test_utf8_bom_is_accepted(tmp_path: Path) -> None:
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf" + default_config_text().encode())
    assert load_config(path).beam == paper_beam()


positive = st.floats(min_value=1e-12, max_value=1e15, allow_nan=False, allow_infinity=False)


@settings(derandomize=True, max_examples=60, deadline=None)
@given(
    values=st.fixed_dictionaries({k: positive for k in BEAM_FIELDS if k != "zM"}),
    zM=st.floats(min_value=-1e3, max_value=1e3, allow_nan=False),
    title=st.text(
        alphabet=st.characters(blacklist_categories=("Cc", "Cs")), min_size=1, max_size=200
    ).filter(str.strip),
)
def test_beam_to_toml_round_trips_exactly(values: dict[str, float], zM: float, title: str) -> None:
    beam = Beam(**values, zM=zM)
    config = parse_config(beam_to_toml(beam, title), "roundtrip")
    assert config.beam == beam
    assert config.title == title


def test_beam_to_toml_of_paper_beam() -> None:
    text = beam_to_toml(paper_beam(), "t")
    assert parse_config(text, "t").beam == paper_beam()
    assert "2.1e+10 kp/m^2" in text and "not printed by the paper" in text


# ---------------------------------------------------------------- bad documents


BAD_DOCUMENTS = [
    # (id, text, field, words that must appear in the problem)
    ("empty", "", "config", ["empty"]),
    ("blank", "  \n# only a comment\n", "config", ["empty"]),
    ("malformed", '[beam]\nspan = "50 m\nE = 1\n', "config", ["TOML", "line 2"]),
    ("duplicate-key", beam_toml() + 'span = "2 m"\n', "config", ["TOML", "line"]),
    ("unknown-table", beam_toml("[load]\nP = 1\n"), "config", ["'load'", "beam, report"]),
    ("no-beam", '[report]\ntitle = "x"\n', "beam", ["[beam]"]),
    ("beam-not-table", "beam = 5\n", "beam", ["table"]),
    ("missing-one", beam_toml(Jz=None), "beam.Jz", ["missing", "m^4"]),
    ("missing-two", beam_toml(Jz=None, CM=None), "beam", ["'Jz'", "'CM'"]),
    ("unknown-key", beam_toml(nu='"0.3 m"'), "beam.nu", ["unknown key", "span"]),
    ("unknown-keys", beam_toml(a='"1 m"', b='"1 m"'), "beam", ["'a'", "'b'"]),
    ("wrong-case", beam_toml(Jz=None, jz='"1.654 m^4"'), "beam.jz", ["did you mean 'Jz'"]),
    ("subtable", beam_toml("[beam.extra]\nx = 1\n"), "beam.extra", ["unknown key"]),
    ("bare-int", beam_toml(span="50"), "beam.span", ["no unit", "50 m"]),
    ("bare-float", beam_toml(E="2.1e10"), "beam.E", ["no unit", "kp/m^2", "Pa"]),
    ("bare-in-string", beam_toml(Jz='"1.654"'), "beam.Jz", ["no unit", "m**4"]),
    ("boolean", beam_toml(Jd="true"), "beam.Jd", ["boolean"]),
    ("array", beam_toml(CM='["0.88 m^6"]'), "beam.CM", ["array"]),
    ("table-value", beam_toml(CM='{v = "0.88 m^6"}'), "beam.CM", ["table"]),
    ("date", beam_toml(CM="2005-01-01"), "beam.CM", ["string"]),
    ("wrong-dimension", beam_toml(E='"2.1e10 kp/m"'), "beam.E", ["stress"]),
    ("mass-not-force", beam_toml(m='"2512 kp"'), "beam.m", ["line_mass"]),
    ("nan", beam_toml(G='"nan kp/m^2"'), "beam.G", ["finite"]),
    ("inf", beam_toml(G='"inf kp/m^2"'), "beam.G", ["finite"]),
    ("overflow", beam_toml(G='"1e308 kp/m^2"'), "beam.G", ["finite"]),
    ("zero-span", beam_toml(span='"0 m"'), "beam.span", ["positive"]),
    ("negative-span", beam_toml(span='"-50 m"'), "beam.span", ["positive"]),
    ("negative-E", beam_toml(E='"-2.1e10 kp/m^2"'), "beam.E", ["positive"]),
    ("negative-Jd", beam_toml(Jd='"-6e-5 m^4"'), "beam.Jd", ["not be negative"]),
    # Jd = 0 alone is a degenerate section (tests/validation/test_degenerate_sections.py)
    ("torsionless", beam_toml(Jd='"0 m^4"', CM='"0 m^6"'), "beam.Jd", ["torsional stiffness"]),
    ("zero-mass", beam_toml(m='"0 kg/m"'), "beam.m", ["positive"]),
    ("negative-ThetaM", beam_toml(ThetaM='"-1 kp*s^2"'), "beam.ThetaM", ["positive"]),
    ("long-value", beam_toml(Jy='"' + "1" * 5000 + ' m^4"'), "beam.Jy", ["too long"]),
    ("arithmetic", beam_toml(span='"2*25 m"'), "beam.span", ["number followed by a unit"]),
    ("report-not-table", "report = 3\n" + beam_toml(), "report", ["table"]),
    ("report-unknown", beam_toml("[report]\nauthor = 'x'\n"), "report.author", ["unknown"]),
    ("title-number", beam_toml("[report]\ntitle = 3\n"), "report.title", ["string"]),
    ("title-empty", beam_toml("[report]\ntitle = ' '\n"), "report.title", ["empty"]),
    ("title-long", beam_toml(f"[report]\ntitle = '{'x' * 201}'\n"), "report.title", ["200"]),
    ("title-newline", beam_toml('[report]\ntitle = "a\\nb"\n'), "report.title", ["control"]),
]


@pytest.mark.parametrize(
    ("text", "field", "words"),
    [pytest.param(text, field, words, id=name) for name, text, field, words in BAD_DOCUMENTS],
)
def test_bad_document_names_field(text: str, field: str, words: list[str]) -> None:
    with pytest.raises(InputError) as info:
        parse_config(text, "bad.toml")
    assert info.value.field == field, info.value
    for word in words:
        assert word in info.value.problem, info.value


def test_too_large_text_rejected() -> None:
    text = beam_toml("#" + "x" * MAX_FILE_BYTES + "\n")
    with pytest.raises(InputError) as info:
        parse_config(text, "big.toml")
    assert info.value.field == "config" and "larger" in info.value.problem


def test_beam_to_toml_rejects_bad_title() -> None:
    with pytest.raises(InputError) as info:
        beam_to_toml(paper_beam(), "x" * 201)
    assert info.value.field == "report.title"


# ---------------------------------------------------------------- bad files


def write(tmp_path: Path, data: bytes, name: str = "in.toml") -> Path:
    path = tmp_path / name
    path.write_bytes(data)
    return path


@pytest.mark.parametrize(
    ("data", "words"),
    [
        pytest.param(b"", ["empty"], id="empty"),
        pytest.param(b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", ["binary"], id="binary"),
        pytest.param(b'[beam]\nspan = "50 \xe9 m"\n', ["UTF-8", "0xe9", "line 2"], id="latin1"),
        pytest.param(b"#" * (MAX_FILE_BYTES + 1), ["larger"], id="too-large"),
        pytest.param(b"[beam\n", ["TOML", "line 1"], id="malformed"),
    ],
)
def test_bad_file(tmp_path: Path, data: bytes, words: list[str]) -> None:
    path = write(tmp_path, data)
    with pytest.raises(InputError) as info:
        load_config(path)
    assert info.value.field == "config"
    assert str(path) in info.value.problem
    for word in words:
        assert word in info.value.problem, info.value


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(InputError) as info:
        load_config(tmp_path / "nope.toml")
    assert info.value.field == "config" and "not found" in info.value.problem


def test_directory(tmp_path: Path) -> None:
    with pytest.raises(InputError) as info:
        load_config(tmp_path)
    assert info.value.field == "config" and "directory" in info.value.problem


@pytest.mark.skipif(
    not hasattr(os, "geteuid") or os.geteuid() == 0, reason="root can read any file"
)
def test_unreadable_file(tmp_path: Path) -> None:
    path = write(tmp_path, default_config_text().encode())
    path.chmod(0)
    try:
        with pytest.raises(InputError) as info:
            load_config(path)
    finally:
        path.chmod(0o600)
    assert info.value.field == "config" and "cannot read" in info.value.problem
