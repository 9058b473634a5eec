"""Unit tests of cross-sections from geometry: plate checks, the [section] table, the CLI.

Coverage: a T-junction given on the inside of a plate equals the pre-split plates; a flange
split in unequal pieces is still symmetric; unsymmetric, closed, disconnected, crossing,
overlapping and degenerate plates are refused with the field named; every kind of bad
``[section]`` key gives an InputError naming it (and exit 2 with one line from the CLI);
``ftvib section`` prints text and JSON, refuses a file without ``[section]`` and says how
to install sectionproperties when ``--check`` cannot run; the mass formulas and the
neglected-coupling estimate (which at ``d = 0`` gives the frequencies of
:func:`ftvib.free.sine_modes.coupled_modes`).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from cli_tools import run
from sections import BEAM_TOML, GIRDER_TOML

import ftvib.checks.section_fe as fe_check
from ftvib.crosssection import ExtraMass, Plate, shapes, thin_walled_properties
from ftvib.crosssection.mass import mass_properties
from ftvib.free.mass_centre import mass_centre_shift
from ftvib.free.sine_modes import coupled_modes
from ftvib.input.config import parse_config
from ftvib.model.beam import paper_beam
from ftvib.model.errors import InputError

BEAM, GIRDER = BEAM_TOML, GIRDER_TOML


def tee_plates(split: bool) -> list[Plate]:
    if split:
        flange = [Plate((-0.15, 0.5), (0.0, 0.5), 0.02), Plate((0.0, 0.5), (0.15, 0.5), 0.02)]
    else:
        flange = [Plate((-0.15, 0.5), (0.15, 0.5), 0.02)]
    return [*flange, Plate((0.0, 0.5), (0.0, 0.0), 0.012)]


def test_t_junction_on_the_inside_of_a_plate_is_split() -> None:
    a, b = thin_walled_properties(tee_plates(False)), thin_walled_properties(tee_plates(True))
    for key in ("A", "Jy", "Jz", "Jd", "CM", "zM"):
        assert getattr(a, key) == pytest.approx(getattr(b, key), rel=1e-13), key


def test_flange_in_unequal_pieces_is_symmetric() -> None:
    plates = [
        Plate((-0.2, 1.0), (0.0, 1.0), 0.02),
        Plate((0.0, 1.0), (0.08, 1.0), 0.02),
        Plate((0.08, 1.0), (0.2, 1.0), 0.02),
        Plate((0.0, 1.0), (0.0, 0.0), 0.01),
        Plate((-0.1, 0.0), (0.1, 0.0), 0.02),
    ]
    ref = thin_walled_properties(shapes.i_girder(1.02, 0.4, 0.02, 0.2, 0.02, 0.01))
    got = thin_walled_properties(plates)
    assert got.CM == pytest.approx(ref.CM, rel=1e-12)
    assert got.zM == pytest.approx(ref.zM, rel=1e-12)


@pytest.mark.parametrize(
    ("plates", "words"),
    [
        ([Plate((0, 0), (1, 0), 0.01), Plate((0, 0), (0, 1), 0.01)], "not symmetric"),
        (
            [
                Plate((-1, 0), (1, 0), 0.01),
                Plate((1, 0), (1, 1), 0.01),
                Plate((1, 1), (-1, 1), 0.01),
                Plate((-1, 1), (-1, 0), 0.01),
            ],
            "closed cell",
        ),
        ([Plate((-1, 0), (1, 0), 0.01), Plate((-1, 1), (1, 1), 0.01)], "not all connected"),
        ([Plate((-1, 0), (1, 0), 0.01), Plate((0, -1), (0, 1), 0.01)], "cross"),
        ([Plate((-1, 0), (1, 0), 0.01), Plate((1, 0), (-1, 0), 0.01)], "overlap"),
        ([Plate((0, 0), (0, 0), 0.01)], "zero length"),
        ([Plate((-1, 0), (1, 0), 0.0)], "positive"),
        ([Plate((-1, 0), (1, 0), math.nan)], "finite"),
        ([], "at least one"),
    ],
    ids=[
        "unsymmetric",
        "closed",
        "disconnected",
        "crossing",
        "overlap",
        "zero",
        "t0",
        "nan",
        "empty",
    ],
)
def test_bad_plates_are_refused(plates: list[Plate], words: str) -> None:
    with pytest.raises(InputError, match=words) as info:
        thin_walled_properties(plates)
    assert info.value.field.startswith("section.plate")


def test_a_flat_plate_has_only_secondary_warping() -> None:
    """A flat plate b x t: CM = b^3 t^3 / 144 (its through-thickness warping), M at its middle."""
    props = thin_walled_properties([Plate((-1.0, 0.0), (1.0, 0.0), 0.01)])
    assert props.CM == props.CM_secondary == pytest.approx(2.0**3 * 0.01**3 / 144, rel=1e-14)
    assert props.zM == 0.0
    assert props.Jy == pytest.approx(2.0 * 0.01**3 / 12, rel=1e-14)


@pytest.mark.parametrize(
    ("table", "field", "words"),
    [
        (
            GIRDER.replace('top_thickness = "25 mm"', 'top_thickness = "-25 mm"'),
            "section.top_thickness",
            "must be positive",
        ),
        (
            GIRDER.replace('top_thickness = "25 mm"', "top_thickness = 25"),
            "section.top_thickness",
            "no unit",
        ),
        (
            GIRDER.replace('top_thickness = "25 mm"', 'top_thickness = "25 kg"'),
            "section.top_thickness",
            "does not fit",
        ),
        (GIRDER.replace('top_thickness = "25 mm"\n', ""), "section.top_thickness", "missing"),
        (GIRDER.replace("top_width", "top_widht"), "section.top_widht", "did you mean 'top_width'"),
        (GIRDER.replace('shape = "I"', 'shape = "H"'), "section.shape", "one of"),
        (
            GIRDER.replace('web_thickness = "14 mm"', 'web_thickness = "500 mm"'),
            "section.web_thickness",
            "wider than the web",
        ),
        (
            GIRDER.replace('depth = "1860 mm"', 'depth = "50 mm"'),
            "section.top_thickness",
            "smaller than",
        ),
        (GIRDER + 'density = "-1 kg/m^3"\n', "section.density", "positive"),
        (GIRDER + 'density = "7850 kg/m^2"\n', "section.density", "does not fit"),
        (GIRDER + '[[section.mass]]\nmass = "1 kg/m"\n', "section.mass[1].z", "missing"),
        (
            GIRDER + '[[section.mass]]\nmass = "-1 kg/m"\nz = "1 m"\n',
            "section.mass[1].mass",
            "positive",
        ),
        (
            GIRDER + '[[section.mass]]\nmass = "1 kg/m"\nz = "1 m"\ny = ["-1 m", "2 m"]\n',
            "section.mass[1].y",
            "symmetric",
        ),
        (
            GIRDER + '[[section.mass]]\nmass = "1 kg/m"\nz = "1 m"\nwidth = "1 m"\n'
            'polar = "1 kg*m"\n',
            "section.mass[1].polar",
            "not both",
        ),
        (
            GIRDER + '[[section.mass]]\nmass = "1 kg/m"\nz = "1 m"\nheight = "1 m"\n',
            "section.mass[1].height",
            "unknown key",
        ),
        (GIRDER + "mass = 3\n", "section.mass", "array of tables"),
        ('[section]\nshape = "plates"\n', "section.plate", "missing"),
        (
            '[section]\nshape = "plates"\n[[section.plate]]\nfrom = ["0 m"]\nto = ["1 m", "0 m"]\n'
            't = "1 cm"\n',
            "section.plate[1].from",
            "pair",
        ),
        (
            '[section]\nshape = "T"\ndepth = "1 m"\nwidth = "1 m"\nflange_thickness = "1 cm"\n'
            'web_thickness = "1 cm"\nflange = "left"\n',
            "section.flange",
            "one of",
        ),
        ("section = 3\n", "section", "must be a table"),
    ],
)
def test_bad_section_table_names_the_key(table: str, field: str, words: str) -> None:
    text = BEAM + table if not table.startswith("section =") else table + BEAM
    with pytest.raises(InputError, match=words) as info:
        parse_config(text, "bad.toml")
    assert info.value.field == field


def test_repeating_a_computed_key_in_beam_is_refused() -> None:
    with pytest.raises(InputError) as info:
        parse_config(BEAM + 'Jz = "1 m^4"\n' + GIRDER, "x")
    assert info.value.field == "beam.Jz"


def test_extra_masses_enter_m_and_thetam_about_s() -> None:
    props = thin_walled_properties(shapes.i_girder(1.0, 0.3, 0.02, 0.5, 0.03, 0.01))
    deck = ExtraMass("deck", 1000.0, z=1.2, y=0.0, polar=50.0)
    rails = ExtraMass("rails", 200.0, z=1.5, y=0.8)
    mass = mass_properties(props, 7850.0, (deck, rails))
    steel = 7850.0 * props.A
    assert mass.m == pytest.approx(steel + 1200.0, rel=1e-14)
    expected = (
        7850.0 * props.Ip
        + 50.0
        + 1000.0 * (1.2 - props.zS) ** 2
        + 200.0 * (0.8**2 + (1.5 - props.zS) ** 2)
    )
    assert mass.ThetaM == pytest.approx(expected, rel=1e-14)
    zG = (steel * props.zS + 1000.0 * 1.2 + 200.0 * 1.5) / mass.m
    assert mass.offset == pytest.approx(zG - props.zS, rel=1e-13)


def test_frequency_shift_without_offset_is_the_model() -> None:
    beam = paper_beam()
    rows = mass_centre_shift(beam, 0.0, 4)
    ref = coupled_modes(beam, 4).omega
    got = np.array([[lo, hi] for _, lo, hi, _, _ in rows])
    assert np.allclose(got, ref, rtol=1e-12)
    assert all(r[1] == r[3] and r[2] == r[4] for r in rows)


# ------------------------------------------------------------------ CLI


@pytest.fixture
def girder_file(tmp_path: Path) -> Path:
    path = tmp_path / "girder.toml"
    path.write_text(
        BEAM + GIRDER + '[[section.mass]]\nname = "deck"\nmass = "500 kg/m"\nz = "1.9 m"\n',
        encoding="utf-8",
    )
    return path


def test_cli_section_text_and_json(capsys: pytest.CaptureFixture[str], girder_file: Path) -> None:
    code, out, err = run(capsys, "section", "--config", str(girder_file))
    assert (code, err) == (0, "")
    assert "zM" in out and "above S" in out and "warning: the mass centre" in out
    code, out, err = run(capsys, "section", "--config", str(girder_file), "--json")
    assert (code, err) == (0, "")
    doc = json.loads(out)
    assert doc["shape"] == "I" and doc["check"] is None
    assert doc["beam"]["m"] == pytest.approx(doc["mass"]["steel_m"] + 500.0)
    assert doc["mass"]["offset"] > 0 and doc["warnings"]


def test_cli_section_with_the_model_prints_its_frequencies(
    capsys: pytest.CaptureFixture[str], girder_file: Path
) -> None:
    """With ``[model] mass_centre = "section"`` the numbers are the model's own frequencies."""
    plain = run(capsys, "section", "--config", str(girder_file))[1]
    assert "with the neglected coupling m d" in plain
    girder_file.write_text(girder_file.read_text() + '\n[model]\nmass_centre = "section"\n')
    code, out, err = run(capsys, "section", "--config", str(girder_file))
    assert (code, err) == (0, "")
    assert "of the model in force ([model] mass_centre" in out and "the section's" in out
    assert "neglected coupling" not in out.split("warning:")[0]
    config = parse_config(girder_file.read_text(), "girder.toml")
    from ftvib.free.frequencies import coupled_frequencies

    ranked = coupled_frequencies(config.beam, 1, model=config.model)
    assert f"/ {ranked[0].omega:.5g} (" in out  # the model's lowest coupled frequency, n = 1


def test_cli_section_without_table(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "section")
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and "no [section] table" in err


def test_cli_section_bad_table(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(BEAM + GIRDER.replace('"14 mm"', '"0 mm"'), encoding="utf-8")
    code, out, err = run(capsys, "section", "--config", str(path))
    assert code == 2 and out == ""
    assert err == "ftvib: error: section.web_thickness: must be positive\n"


def test_cli_check_without_sectionproperties(
    capsys: pytest.CaptureFixture[str], girder_file: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(fe_check, "available", lambda: False)
    code, out, err = run(capsys, "section", "--config", str(girder_file), "--check")
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and "pip install ftvib[sections]" in err


def test_cli_check(capsys: pytest.CaptureFixture[str], girder_file: Path) -> None:
    pytest.importorskip("sectionproperties")
    code, out, err = run(capsys, "section", "--config", str(girder_file), "--check", "--json")
    assert (code, err) == (0, "")
    check = json.loads(out)["check"]
    assert [c["name"] for c in check["quantities"]] == list(fe_check.QUANTITIES)
    assert check["converged"] and check["refinements"] >= 1
    # of order t/b (see tests/validation/test_crosssection.py)
    assert all(abs(c["rel"]) < check["t_over_b"] for c in check["quantities"])
    code, out, err = run(capsys, "section", "--config", str(girder_file), "--check")
    assert "true solid" in out and "order t/b" in out and "refinements" in out
