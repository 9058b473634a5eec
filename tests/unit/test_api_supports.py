"""The notebook API on any end supports: ``beam``/``load_beam`` with ``supports=``, exact frequencies.

Coverage:

* ``to_dict()`` of the exact frequencies equals ``json.loads`` of ``ftvib frequencies
  --config FILE --json`` for a file with ``[supports]`` (clamped-fork; two spans), and of
  ``--method exact`` on the paper's forks; exact equality, one builder
  (:func:`ftvib.cli.frequencies.exact_json`);
* limit: on the paper's forks the exact route's frequencies are the closed form's
  (Eqs. 7 and 11 with sine modes), rank by rank, to the 12 digits both compute; law:
  restraining an end (clamped, warping fixed) raises every frequency (Rayleigh's principle:
  a constraint never lowers a natural frequency);
* the keyword beam with ``supports=`` equals the file's ``[supports]`` and ``load_beam(file,
  supports=...)``; a bad ``[supports]`` key raises the file's ``InputError``; a sine-mode
  method or a moving load on such supports raises the command's error;
* ``_repr_html_()`` is one well-formed XHTML element, the source name escaped; ``plot()``
  returns a figure with one axes.
"""

from __future__ import annotations

import json
import math
import tomllib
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
#: The same keys without ``span`` (a continuous beam takes its span from ``spans``).
NO_SPAN = {k: v for k, v in PAPER_KEYS.items() if k != "span"}

CLAMPED = {"left": "clamped"}
TWO_SPANS = {"spans": ["20 m", "30 m"]}


def _file(path: Path, keys: dict[str, str], supports: dict[str, Any] | None) -> Path:
    lines = ["[beam]", *(f"{k} = {json.dumps(v)}" for k, v in keys.items())]
    if supports is not None:
        lines.append("[supports]")
        lines += [f"{k} = {json.dumps(v)}" for k, v in supports.items()]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def _cli_json(capsys: pytest.CaptureFixture[str], *argv: str) -> Any:
    code, out, err = run(capsys, "frequencies", *argv, "--json")
    assert code == 0, err
    return json.loads(out)


@pytest.mark.parametrize(
    ("keys", "supports"), [(PAPER_KEYS, CLAMPED), (NO_SPAN, TWO_SPANS)], ids=["clamped", "spans"]
)
def test_exact_to_dict_is_the_command_json(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    keys: dict[str, str],
    supports: dict[str, Any],
) -> None:
    path = _file(tmp_path / "b.toml", keys, supports)
    expected = _cli_json(capsys, "--config", str(path), "--count", "3", "--digits", "12")
    result = ftvib.frequencies(ftvib.load_beam(path), count=3, digits=12)
    assert result.method == "exact" and result.supports is not None
    assert result.to_dict() == expected
    same = ftvib.frequencies(ftvib.beam(supports=supports, **keys), count=3, digits=12)
    assert same.to_dict() == expected and same.source == "<python>"


def test_exact_on_forks_is_the_command_json_and_the_closed_form(
    capsys: pytest.CaptureFixture[str],
) -> None:
    expected = _cli_json(capsys, "--method", "exact", "--count", "4", "--digits", "12")
    exact = ftvib.frequencies(count=4, digits=12, method="exact")
    assert exact.to_dict() == expected
    closed = ftvib.frequencies(count=4, digits=12)
    # Both are computed in mpmath from the exact input to 12 digits: the same numerals.
    for block in ("vertical", "coupled"):
        got = [f.omega for f in getattr(exact, block)]
        want = [f.omega for f in getattr(closed, block)]
        assert got == pytest.approx(want, rel=1e-11), block
    assert [f.omega_digits for f in exact.coupled] == [c.omega_digits for c in closed.coupled]


@pytest.mark.parametrize("end", ["clamped", "fork-warping-fixed"])
def test_a_restrained_end_raises_every_frequency(end: str) -> None:
    forks = ftvib.frequencies(count=3, digits=8, method="exact")
    held = ftvib.frequencies(ftvib.beam(supports={"left": end}, **PAPER_KEYS), count=3, digits=8)
    blocks = ("coupled",) if end == "fork-warping-fixed" else ("vertical", "coupled")
    for block in blocks:
        for a, b in zip(getattr(forks, block), getattr(held, block), strict=True):
            assert b.omega > a.omega, (block, a.rank)
    if end == "fork-warping-fixed":  # warping is a torsional quantity: w is untouched
        for a, b in zip(forks.vertical, held.vertical, strict=True):
            assert math.isclose(a.omega, b.omega, rel_tol=1e-9)


def test_keyword_supports_equal_the_file(tmp_path: Path) -> None:
    from_keywords = ftvib.beam(supports=TWO_SPANS, **NO_SPAN)
    from_file = ftvib.load_beam(_file(tmp_path / "two.toml", NO_SPAN, TWO_SPANS))
    plain = _file(tmp_path / "plain.toml", NO_SPAN | {"span": "50 m"}, None)
    assert isinstance(from_keywords, ftvib.Config) and isinstance(from_file, ftvib.Config)
    assert from_keywords.beam == from_file.beam
    assert from_keywords.supports == from_file.supports
    assert from_file.supports is not None and from_file.supports.spans == (20.0, 30.0)
    replaced = ftvib.load_beam(plain, supports=CLAMPED)
    assert isinstance(replaced, ftvib.Config) and replaced.supports is not None
    assert replaced.supports.left == "clamped" and replaced.beam == ftvib.paper_beam()
    assert ftvib.load_beam(plain) == ftvib.paper_beam()  # no supports: a Beam, as before


@pytest.mark.parametrize(
    ("keys", "supports"),
    [
        (PAPER_KEYS, {"left": "hinge"}),  # unknown kind
        (PAPER_KEYS, {"lft": "clamped"}),  # misspelt key
        (PAPER_KEYS, {"left": "free", "right": "free"}),  # not held
        (PAPER_KEYS, TWO_SPANS),  # span given twice
        (NO_SPAN, {"spans": ["20 m", "-30 m"]}),  # not a positive length
    ],
)
def test_bad_supports_raise_the_file_error(
    tmp_path: Path, keys: dict[str, str], supports: dict[str, Any]
) -> None:
    with pytest.raises(InputError) as from_file:
        ftvib.load_config(_file(tmp_path / "bad.toml", keys, supports))
    with pytest.raises(InputError) as from_keywords:
        ftvib.beam(supports=supports, **keys)
    assert str(from_keywords.value) == str(from_file.value)
    assert from_keywords.value.field == from_file.value.field
    assert from_file.value.field.startswith(("supports", "beam.span"))


def test_sine_mode_methods_and_moving_loads_are_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _file(tmp_path / "c.toml", PAPER_KEYS, CLAMPED)
    code, _out, err = run(capsys, "frequencies", "--config", str(path), "--method", "determinant")
    assert code == 2
    with pytest.raises(InputError) as exc:
        ftvib.frequencies(ftvib.load_beam(path), method="determinant")
    assert err == f"ftvib: error: {exc.value}\n" and exc.value.field == "--method"
    with pytest.raises(InputError) as moving:
        ftvib.response(ftvib.load_beam(path), load="1 kp", eccentricity="1 m", speed="1 m/s")
    assert moving.value.field == "supports"


def test_exact_repr_html_and_plot(tmp_path: Path) -> None:
    from matplotlib.figure import Figure
    from matplotlib.pyplot import close

    name = "bridge <b>&\"'.toml"
    result = ftvib.frequencies(
        ftvib.load_beam(_file(tmp_path / name, PAPER_KEYS, CLAMPED)), count=2, digits=8
    )
    page = result._repr_html_()
    root = ET.fromstring(page)  # well-formed: raises on an unclosed tag or a bare & or <
    assert root.tag == "div" and len(root.findall(".//table")) == 2
    assert name in "".join(root.itertext()) and "<b>" not in page
    assert len(root.findall(".//tbody/tr")) == 4
    fig = result.plot()
    assert isinstance(fig, Figure) and len(fig.axes) == 1 and len(fig.axes[0].lines) == 2
    close(fig)
