"""Unit tests of the ``[model]`` table (:mod:`ftvib.input.model`, :mod:`ftvib.model.terms`).

Coverage: each key read in SI and switching on its term (``mass_centre`` may be negative,
``density`` switches on ``rotary_inertia``), a zero mass centre or axial force switching on
nothing (the paper's model), ``"section"`` for ``mass_centre`` and ``area`` taking the
section's values (and refused without ``[section]``); each bad input (unknown key, negative
or zero area, non-positive density, axial force without area, a bare number, a wrong unit,
not a table) gives an :class:`InputError` naming the key, and the CLI exits 2 with one line
on stderr; a command that does not use the model refuses terms in force with one line.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from cli_tools import run
from sections import BEAM_TOML, GIRDER_TOML

from ftvib.derivation.cases import TERM_NAMES
from ftvib.input.config import parse_config
from ftvib.model.errors import InputError
from ftvib.model.terms import ModelTerms

CONFIG = Path(__file__).parents[2].joinpath("ftvib", "data", "paper_bridge.toml").read_text()


def _model(table: str, text: str = CONFIG) -> ModelTerms:
    model = parse_config(f"{text}\n[model]\n{table}\n", "test.toml").model
    assert model is not None
    return model


def test_without_model_the_config_has_none() -> None:
    assert parse_config(CONFIG, "test.toml").model is None


def test_each_key_in_si_and_its_term() -> None:
    model = _model(
        'mass_centre = "-28.7 cm"\naxial_force = "-20 MN"\narea = "0.62 m^2"\n'
        'density = "7.85 t/m^3"'
    )
    assert model.mass_centre == pytest.approx(-0.287, rel=1e-15)
    assert model.axial_force == pytest.approx(-20e6, rel=1e-15)
    assert model.area == pytest.approx(0.62, rel=1e-15)
    assert model.density == pytest.approx(7850.0, rel=1e-15)
    assert model.names == frozenset(TERM_NAMES)
    assert model.args() == (model.mass_centre, model.axial_force, model.area, model.density)


@pytest.mark.parametrize(
    ("table", "names"),
    [
        ('mass_centre = "0.3 m"', {"mass_centre"}),
        ('axial_force = "1 MN"\narea = "0.5 m^2"', {"axial_force"}),
        ('density = "7850 kg/m^3"', {"rotary_inertia"}),
        ('mass_centre = "0 m"', set()),
        ('axial_force = "0 N"\narea = "0.5 m^2"', set()),
        ('area = "0.5 m^2"', set()),
    ],
)
def test_terms_in_force(table: str, names: set[str]) -> None:
    assert _model(table).names == frozenset(names)


def test_values_from_the_section() -> None:
    text = BEAM_TOML + GIRDER_TOML
    config = parse_config(
        f'{text}\n[model]\nmass_centre = "section"\narea = "section"\naxial_force = "1 MN"\n',
        "test.toml",
    )
    model = config.model
    assert model is not None and config.section is not None
    assert model.mass_centre == config.section.mass.offset
    assert model.area == config.section.props.A
    assert model.from_section == ("mass_centre", "area")


@pytest.mark.parametrize(
    ("table", "field"),
    [
        ('masscentre = "1 m"', "model.masscentre"),
        ('area = "-1 m^2"\naxial_force = "1 N"', "model.area"),
        ('area = "0 m^2"', "model.area"),
        ('density = "0 kg/m^3"', "model.density"),
        ('axial_force = "-1 MN"', "model.axial_force"),
        ("mass_centre = 0.3", "model.mass_centre"),
        ('mass_centre = "0.3 kg"', "model.mass_centre"),
        ('mass_centre = "section"', "model.mass_centre"),
        ('area = "section"', "model.area"),
    ],
)
def test_bad_input_names_the_key(table: str, field: str) -> None:
    with pytest.raises(InputError) as info:
        _model(table)
    assert info.value.field == field


def test_not_a_table() -> None:
    with pytest.raises(InputError) as info:
        parse_config(f"model = 3\n{CONFIG}", "test.toml")
    assert info.value.field == "model"


def test_cli_exits_2_with_one_line(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(f'{CONFIG}\n[model]\naxial_force = "-1 MN"\n')
    code, _, err = run(capsys, "frequencies", "--config", str(path))
    assert code == 2
    assert err.count("\n") == 1 and "model.axial_force" in err and "Traceback" not in err


def test_a_command_without_the_model_refuses_its_terms(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    path = tmp_path / "model.toml"
    path.write_text(f'{CONFIG}\n[model]\nmass_centre = "0.3 m"\n')
    code, _, err = run(capsys, "table1", "--config", str(path))
    assert code == 2
    assert err.count("\n") == 1 and "model:" in err
    zero = tmp_path / "zero.toml"
    zero.write_text(f'{CONFIG}\n[model]\nmass_centre = "0 m"\n')
    assert run(capsys, "config", "--check", str(zero))[0] == 0


def test_term_names_are_the_derivation_terms() -> None:
    from ftvib.derivation.terms import TERMS

    assert set(TERM_NAMES) == set(TERMS)


def test_a_compression_at_or_above_buckling_is_refused() -> None:
    """The paper's bridge buckles flexural-torsionally near 1.379e8 N (regression value of
    ``check_buckling``; the validation of the load is ``tests/validation/test_model_terms.py``)."""
    area = 'area = "0.62 m^2"'
    assert _model(f'axial_force = "-1.37e8 N"\n{area}').axial_force == -1.37e8
    assert _model(f'axial_force = "5e9 N"\n{area}').axial_force == 5e9  # tension: never
    for force in ("-1.38e8 N", "-1e12 N"):
        with pytest.raises(InputError) as info:
            _model(f'axial_force = "{force}"\n{area}')
        assert info.value.field == "model.axial_force"
        assert "1.3786" in str(info.value)


def test_a_mass_centre_beyond_the_polar_radius_is_refused() -> None:
    """ThetaM (about S) of the paper's bridge is 14480.5 kg m and m = 24634.3 kg/m: the polar
    moment about G, ThetaM - m zG^2, vanishes at |zG| = 0.7667 m."""
    assert _model('mass_centre = "-0.76 m"').mass_centre == -0.76
    with pytest.raises(InputError) as info:
        _model('mass_centre = "0.77 m"')
    assert info.value.field == "model.mass_centre"


def test_frequencies_json_names_the_terms_and_exact_is_refused(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    path = tmp_path / "model.toml"
    path.write_text(f'{CONFIG}\n[model]\ndensity = "7850 kg/m^3"\nmass_centre = "0.2 m"\n')
    code, out, _ = run(capsys, "frequencies", "--config", str(path), "--json", "--count", "2")
    assert code == 0
    data = json.loads(out)
    assert data["model"]["terms"] == ["mass_centre", "rotary_inertia"]
    assert set(data) == {"vertical", "coupled", "digits_true", "model"}
    code, out, _ = run(capsys, "frequencies", "--config", str(path), "--count", "2")
    assert out.startswith("Energy terms beyond the paper's model: mass_centre, rotary_inertia\n")
    code, _, err = run(capsys, "frequencies", "--config", str(path), "--method", "exact")
    assert code == 2 and err.count("\n") == 1 and "model:" in err
