"""The notebook API (``ftvib.frequencies``, ``ftvib.response``, ...) against the commands.

Coverage:

* ``to_dict()`` of every result type equals ``json.loads`` of the command's ``--json``
  (run in-process, :mod:`tests.cli_tools`): frequencies (both methods), response,
  speed-sweep, derive; exact equality, as both come from the same builder;
* ``_repr_html_()`` of every result type is one well-formed XHTML element (parsed by
  :mod:`xml.etree.ElementTree`), and text from the input (a file name with ``<``, ``&``,
  quotes) appears only escaped;
* ``plot()`` returns a matplotlib figure with one axes per response;
* the keyword beam equals the beam of an input file with the same ``[beam]`` keys, exact
  input values included, and a bad keyword raises the same ``InputError`` as the file;
* a bad option raises the ``InputError`` the command prints (``ftvib: error: <line>``);
* ``import ftvib`` loads neither numpy nor pint; a config with optional tables (here
  ``[damping]``) flows through the API unchanged.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tomllib
import warnings
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import pytest

import ftvib
from ftvib.input.config import default_config_text
from ftvib.model.errors import InputError
from tests.cli_tools import run

#: The paper's [beam] keys as written in the default input file (Sec. 3.1), read from it.
PAPER_KEYS: dict[str, str] = tomllib.loads(default_config_text())["beam"]

#: A file name a notebook user might hand over, with every character HTML must escape.
HOSTILE_NAME = "bridge <b>&\"'.toml"

MOVING = {"load": "50000 kp", "eccentricity": "2 m", "speed": "25 m/s"}


def _toml_value(value: Any) -> str:
    if isinstance(value, str):
        return json.dumps(value)  # a JSON string of these characters is a TOML basic string
    return repr(value)


def _beam_file(path: Path, keys: dict[str, Any], extra: str = "") -> Path:
    lines = ["[beam]", *(f"{k} = {_toml_value(v)}" for k, v in keys.items())]
    path.write_text("\n".join(lines) + "\n" + extra, encoding="utf-8")
    return path


def _cli_json(capsys: pytest.CaptureFixture[str], *argv: str) -> Any:
    code, out, err = run(capsys, *argv, "--json")
    assert code == 0, err
    return json.loads(out)


def _well_formed(fragment: str) -> ET.Element:
    root = ET.fromstring(fragment)  # raises on an unclosed tag or a bare & or <
    assert root.tag == "div"
    assert "<script" not in fragment.lower() and "style=" not in fragment.lower()
    return root


def test_frequencies_to_dict_is_the_command_json(capsys: pytest.CaptureFixture[str]) -> None:
    expected = _cli_json(capsys, "frequencies", "--count", "4", "--digits", "20")
    assert ftvib.frequencies(ftvib.paper_beam(), count=4, digits=20).to_dict() == expected


def test_determinant_frequencies_to_dict_is_the_command_json(
    capsys: pytest.CaptureFixture[str],
) -> None:
    argv = ("frequencies", "--method", "determinant", "--count", "2", "--digits", "15")
    expected = _cli_json(capsys, *argv)
    got = ftvib.frequencies(count=2, digits=15, method="determinant").to_dict()
    assert got == expected


def test_response_to_dict_is_the_command_json(capsys: pytest.CaptureFixture[str]) -> None:
    argv = ("--load", "50000 kp", "--eccentricity", "2 m", "--speed", "25 m/s", "--at", "20 m")
    expected = _cli_json(capsys, "response", *argv, "--modes", "6", "--damping", "0.02")
    got = ftvib.response(at="20 m", modes=6, damping=0.02, **MOVING).to_dict()
    assert got == expected


def _sweep(source: ftvib.Config | None = None, **options: Any) -> ftvib.SpeedSweepResult:
    """The API's sweep; its warnings are issued as UserWarnings, one per sentence."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = ftvib.speed_sweep(source, load="1500 kp", eccentricity="1 m", **options)
    assert [str(w.message) for w in caught] == list(result.sweep.warnings)
    assert all(w.category is UserWarning for w in caught)
    return result


def test_speed_sweep_to_dict_is_the_command_json(capsys: pytest.CaptureFixture[str]) -> None:
    argv = ("--load", "1500 kp", "--eccentricity", "1 m", "--from", "10 m/s", "--to", "100 m/s")
    expected = _cli_json(capsys, "speed-sweep", *argv, "--steps", "20")
    got = _sweep(from_speed="10 m/s", to_speed="100 m/s", steps=20)
    assert got.to_dict() == expected
    assert expected["warnings"]  # 20 speeds are too coarse for some peaks: the case warns


def test_equations_to_dict_is_the_command_json(capsys: pytest.CaptureFixture[str]) -> None:
    expected = _cli_json(capsys, "derive")
    eqs = ftvib.equations()
    assert eqs.to_dict() == expected
    assert eqs["11"].label == "11"
    latex = eqs._repr_latex_()
    assert latex.count("$$") == 2 * len(eqs.equations) and "\\tag{18}" in latex
    assert eqs.derived is not None  # the SymPy objects, for the notebook


def _results(source: ftvib.Config) -> dict[str, Any]:
    return {
        "frequencies": ftvib.frequencies(source, count=2, digits=12),
        "response": ftvib.response(source, modes=2, **MOVING),
        "speed_sweep": _sweep(source, from_speed="10 m/s", to_speed="60 m/s", steps=4, modes=2),
    }


def test_repr_html_of_every_result_is_well_formed_and_escaped(tmp_path: Path) -> None:
    source = ftvib.load_config(_beam_file(tmp_path / HOSTILE_NAME, PAPER_KEYS))
    results = _results(source)
    for name, result in results.items():
        page = result._repr_html_()
        root = _well_formed(page)
        assert HOSTILE_NAME in "".join(root.itertext()), name  # shown, as text
        assert "<b>" not in page and "&lt;b&gt;&amp;&quot;&#x27;" in page, name
        assert root.findall(".//table") and root.findall(".//td"), name
    page = ftvib.equations()._repr_html_()
    root = _well_formed(page)
    assert len(root.findall(".//tbody/tr")) == len(ftvib.equations().equations)
    eq = ftvib.equations()["18"]  # the audit finds the misprint of (18b)
    assert eq.status == "differs"
    one = _well_formed(eq._repr_html_())
    assert eq.latex in "".join(one.itertext())  # the LaTeX shown as text, not as markup


def test_plots_return_figures() -> None:
    from matplotlib.figure import Figure
    from matplotlib.pyplot import close

    results = _results(ftvib.load_config())
    expected_axes = {"frequencies": 1, "response": 3, "speed_sweep": 1}
    for name, result in results.items():
        fig = result.plot()
        assert isinstance(fig, Figure), name
        assert len(fig.axes) == expected_axes[name], name
        assert all(ax.lines for ax in fig.axes), name
        close(fig)


def test_keyword_beam_equals_the_config_beam(tmp_path: Path) -> None:
    from_file = ftvib.load_beam(_beam_file(tmp_path / "b.toml", PAPER_KEYS))
    from_keywords = ftvib.beam(**PAPER_KEYS)
    assert from_keywords == from_file == ftvib.load_beam() == ftvib.paper_beam()
    assert dict(from_keywords.exact) == dict(from_file.exact)  # the exact input values too
    assert from_keywords.all_exact
    other_units = {**PAPER_KEYS, "E": "2.1e6 kp/cm^2", "span": "50000 mm"}
    assert ftvib.beam(**other_units) == from_file


@pytest.mark.parametrize(
    "change",
    [
        {"Jz": None},  # missing key
        {"Jz": None, "CM": None},  # two missing keys
        {"jz": "1 m^4"},  # misspelt key (did you mean)
        {"Jz": 1.654},  # bare number
        {"Jz": "1.654 m"},  # wrong dimension
        {"span": "-50 m"},  # not positive
        {"zM": "nan m"},  # not finite
        {"m": ["2512 kg/m"]},  # an array
        {"E": "2.1e10 kp/m^^2"},  # bad unit syntax
    ],
)
def test_bad_keyword_raises_the_file_error(tmp_path: Path, change: dict[str, Any]) -> None:
    keys = {k: v for k, v in {**PAPER_KEYS, **change}.items() if v is not None}
    with pytest.raises(InputError) as from_file:
        ftvib.load_beam(_beam_file(tmp_path / "bad.toml", keys))
    with pytest.raises(InputError) as from_keywords:
        ftvib.beam(**keys)
    assert str(from_keywords.value) == str(from_file.value)
    assert from_keywords.value.field == from_file.value.field


@pytest.mark.parametrize(
    ("keywords", "argv"),
    [
        ({**MOVING, "speed": "-1 m/s"}, ["--speed", "-1 m/s"]),
        ({**MOVING, "load": "2 m"}, ["--load", "2 m"]),
        ({**MOVING, "at": "80 m"}, ["--at", "80 m"]),
        ({**MOVING, "modes": 0}, ["--modes", "0"]),
        ({**MOVING, "damping": -0.1}, ["--damping", "-0.1"]),
    ],
)
def test_bad_option_raises_the_command_error(
    capsys: pytest.CaptureFixture[str], keywords: dict[str, Any], argv: list[str]
) -> None:
    given = {"--load": MOVING["load"], "--eccentricity": MOVING["eccentricity"]}
    given["--speed"] = MOVING["speed"]
    given.update(dict(zip(argv[::2], argv[1::2], strict=True)))
    code, _out, err = run(capsys, "response", *(x for kv in given.items() for x in kv))
    assert code == 2
    with pytest.raises(InputError) as exc:
        ftvib.response(**keywords)
    assert err == f"ftvib: error: {exc.value}\n"


def test_bad_frequency_options_raise_the_command_error(capsys: pytest.CaptureFixture[str]) -> None:
    for kwargs, argv in [
        ({"count": 0}, ["--count", "0"]),
        ({"method": "fem"}, ["--method", "fem"]),
        ({"digits": 10**6}, ["--digits", "1000000"]),
    ]:
        code, _out, err = run(capsys, "frequencies", *argv)
        assert code == 2
        with pytest.raises(InputError) as exc:
            ftvib.frequencies(**kwargs)
        assert err == f"ftvib: error: {exc.value}\n"


def test_config_tables_flow_through(tmp_path: Path) -> None:
    """A file's optional table reaches the solver: [damping] from the file or from dicts."""
    path = tmp_path / "damped.toml"
    path.write_text(default_config_text() + "\n[damping]\nratio = 0.05\n", encoding="utf-8")
    from_file = ftvib.response(ftvib.load_config(path), modes=2, **MOVING).to_dict()
    from_dicts = ftvib.config(beam=PAPER_KEYS, damping={"ratio": 0.05})
    assert from_dicts.damping == ftvib.load_config(path).damping
    assert ftvib.response(from_dicts, modes=2, **MOVING).to_dict() == from_file
    assert from_file != ftvib.response(modes=2, **MOVING).to_dict()  # the damping acted
    with pytest.raises(InputError, match="^config: unknown table"):
        ftvib.config(beam=PAPER_KEYS, dampng={"ratio": 0.05})
    with pytest.raises(TypeError):
        ftvib.frequencies("my.toml")  # type: ignore[arg-type]


def test_import_ftvib_stays_cheap() -> None:
    code = (
        "import sys, ftvib; ftvib.InputError; "
        "print(sorted(m for m in ('numpy', 'pint', 'sympy', 'matplotlib') if m in sys.modules))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout
    assert out.strip() == "[]"
    assert set(ftvib.api.__all__) <= set(ftvib.__all__)
