"""Unit tests of the ``[supports]`` table (:mod:`ftvib.input.supports`, :mod:`ftvib.model.supports`).

Coverage: every support kind at either end, the default (forks) when a key is absent,
``spans`` replacing ``[beam]``'s span with its exact total; each bad input (unknown kind, a
beam free at both ends, one span free at one end and not clamped at the other, a span of zero
or a negative one, ``spans`` and ``span`` both, not a table, not a list, a bare number) gives an
:class:`InputError` naming the field, and the CLI exits 2 with one line on stderr; the
commands that solve only the paper's single fork-supported span refuse other supports with
one line, and accept ``[supports]`` that are the paper's.
"""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

import pytest
from cli_tools import run

from ftvib.input.config import parse_config
from ftvib.model.errors import InputError
from ftvib.model.supports import FIXED, SUPPORT_KINDS, Supports

CONFIG = Path(__file__).parents[2].joinpath("ftvib", "data", "paper_bridge.toml").read_text()
NO_SPAN = "\n".join(line for line in CONFIG.splitlines() if not line.startswith("span ="))


def _config(table: str, text: str = CONFIG):
    return parse_config(f"{text}\n[supports]\n{table}\n", "test.toml")


@pytest.mark.parametrize(
    ("left", "right"), [*((k, "clamped") for k in SUPPORT_KINDS), ("fork", "fork-warping-fixed")]
)
def test_every_kind_is_read(left: str, right: str) -> None:
    supports = _config(f'left = "{left}"\nright = "{right}"').supports
    assert supports == Supports(left=left, right=right, spans=(50.0,))
    assert not supports.is_paper


def test_defaults_are_the_papers_forks() -> None:
    cfg = _config("")
    assert cfg.supports == Supports(spans=(50.0,)) and cfg.supports.is_paper
    assert parse_config(CONFIG, "test.toml").supports is None


def test_kinds_fix_a_superset_of_the_fork() -> None:
    """Clamped fixes all six end quantities; the fork's three are in every held kind."""
    assert set(FIXED["clamped"]) == {"w", "dw", "v", "dv", "theta", "dtheta"}
    for kind in ("clamped", "fork-warping-fixed"):
        assert set(FIXED["fork"]) < set(FIXED[kind])
    assert FIXED["free"] == ()


def test_spans_give_the_exact_total_span() -> None:
    cfg = _config('spans = ["20 m", "30.1 m", "0.0254 km"]', NO_SPAN)
    assert cfg.supports.spans == (20.0, 30.1, 25.4)
    assert cfg.beam.exact["span"] == Fraction("75.5")
    assert cfg.beam.span == 75.5
    assert cfg.supports.piers == pytest.approx((20.0, 50.1), rel=1e-15)
    assert cfg.supports.length == pytest.approx(75.5, rel=1e-15)


def test_overhang_with_a_free_end_is_held() -> None:
    """A free end is allowed when the other spans hold the beam (an overhang, a cantilever)."""
    assert _config('left = "free"\nspans = ["10 m", "30 m"]', NO_SPAN).supports.left == "free"
    assert _config('left = "clamped"\nright = "free"').supports.right == "free"


@pytest.mark.parametrize(
    ("table", "text", "field", "words"),
    [
        ('left = "pinned"', CONFIG, "supports.left", "unknown support 'pinned'"),
        ('right = "Clamp"', CONFIG, "supports.right", "allowed: fork, clamped"),
        ("left = 3", CONFIG, "supports.left", "must be a string"),
        ('left = "free"\nright = "free"', CONFIG, "supports.right", "free at both ends"),
        (
            'left = "free"\nright = "free"\nspans = ["1 m", "2 m"]',
            NO_SPAN,
            "supports.right",
            "free at both ends",
        ),
        ('left = "free"', CONFIG, "supports.left", "mechanism"),
        ('right = "free"\nleft = "fork-warping-fixed"', CONFIG, "supports.right", "mechanism"),
        ('spans = ["20 m", "0 m"]', NO_SPAN, "supports.spans[2]", "positive length"),
        ('spans = ["-20 m"]', NO_SPAN, "supports.spans[1]", "positive length"),
        ('spans = ["20 m", 30]', NO_SPAN, "supports.spans[2]", "bare number"),
        ('spans = ["20 s"]', NO_SPAN, "supports.spans[1]", ""),
        ("spans = []", NO_SPAN, "supports.spans", "list of lengths"),
        ('spans = "20 m"', NO_SPAN, "supports.spans", "list of lengths"),
        ('spans = ["20 m", "30 m"]', CONFIG, "beam.span", "given by [supports] spans"),
        ('lfet = "fork"', CONFIG, "supports.lfet", "did you mean 'left'"),
    ],
)
def test_bad_supports_name_the_field(table: str, text: str, field: str, words: str) -> None:
    with pytest.raises(InputError) as info:
        _config(table, text)
    assert info.value.field == field
    assert words in info.value.problem


def test_not_a_table() -> None:
    with pytest.raises(InputError) as info:
        parse_config('supports = "clamped"\n' + CONFIG, "test.toml")
    assert info.value.field == "supports"


def test_spans_limit() -> None:
    with pytest.raises(InputError) as info:
        _config("spans = [" + ", ".join(['"1 m"'] * 21) + "]", NO_SPAN)
    assert info.value.field == "supports.spans" and "at most 20" in info.value.problem


def test_model_checks_its_own_fields() -> None:
    with pytest.raises(InputError, match=r"supports.spans\[1\]"):
        Supports(spans=(float("nan"),))
    with pytest.raises(InputError, match="supports.spans"):
        Supports()


def _write(tmp_path: Path, table: str, text: str = CONFIG) -> str:
    path = tmp_path / "beam.toml"
    path.write_text(f"{text}\n[supports]\n{table}\n")
    return str(path)


def test_cli_bad_input_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = _write(tmp_path, 'spans = ["20 m", "0 m"]', NO_SPAN)
    code, out, err = run(capsys, "config", "--check", path)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("ftvib: error: supports.spans[2]:")


def test_config_check_shows_the_supports(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _write(tmp_path, 'left = "clamped"\nspans = ["20 m", "30 m"]', NO_SPAN)
    code, out, _ = run(capsys, "config", "--check", path)
    assert code == 0 and "supports: clamped-fork, spans 20 + 30 m" in out


@pytest.mark.parametrize(
    "argv",
    [
        ("sweep", "--parameter", "Jz", "--steps", "2"),
        ("table1",),
        ("audit",),
        ("convoy", "--preset", "HS20"),
        ("vehicle",),
    ],
)
def test_commands_refuse_other_supports(
    argv: tuple[str, ...], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _write(tmp_path, 'left = "clamped"')
    code, out, err = run(capsys, *argv, "--config", path)
    assert code == 2, err
    assert err.count("\n") == 1
    assert err.startswith("ftvib: error: supports: `ftvib ")
    assert "cannot yet use clamped-fork, span 50 m" in err


def test_papers_supports_are_accepted(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """An explicit ``[supports]`` with forks on one span is the paper's beam: same output."""
    plain = tmp_path / "plain.toml"
    plain.write_text(CONFIG)
    code, out, _ = run(capsys, "frequencies", "--count", "3", "--config", str(plain))
    path = _write(tmp_path, 'left = "fork"\nright = "fork"')
    code2, out2, _ = run(capsys, "frequencies", "--count", "3", "--config", path)
    assert code == code2 == 0 and out2 == out


def test_frequencies_of_other_supports(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """``frequencies`` solves any supports: the same JSON shape, ``n`` null, certified ranks."""
    path = _write(tmp_path, 'left = "clamped"\nright = "free"')
    code, out, err = run(
        capsys, "frequencies", "--count", "2", "--digits", "12", "--config", path, "--json"
    )
    assert code == 0, err
    data = json.loads(out)
    assert [f["rank"] for f in data["vertical"]] == [1, 2]
    assert all(f["n"] is None for f in data["vertical"] + data["coupled"])
    assert data["supports"] == {"left": "clamped", "right": "free", "spans_m": [50.0]}
    beam = parse_config(CONFIG, "x").beam
    beta_l = 50.0 * (data["vertical"][0]["omega"] ** 2 * beam.m / (beam.E * beam.Jy)) ** 0.25
    assert beta_l == pytest.approx(1.87510407, abs=1e-8)  # Blevins 1979, Table 8-1
    assert len(data["vertical"][0]["omega_digits"]) == 13  # 12 digits and the point


def test_response_and_speed_sweep_on_other_supports(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``response`` and ``speed-sweep`` solve any supports: the same JSON keys, ``n`` null."""
    plain = tmp_path / "plain.toml"
    plain.write_text(CONFIG)
    path = _write(tmp_path, 'left = "clamped"')
    moving = ("--load", "1500 kp", "--eccentricity", "1 m", "--modes", "4", "--json")
    outputs = []
    for config in (str(plain), path):
        code, out, err = run(capsys, "response", *moving, "--speed", "20 m/s", "--config", config)
        assert code == 0, err
        outputs.append(json.loads(out))
    assert outputs[0].keys() == outputs[1].keys()
    assert outputs[1]["w"]["max"] < outputs[0]["w"]["max"]  # a clamped end is stiffer
    sweep = ("speed-sweep", *moving, "--from", "10 m/s", "--to", "30 m/s", "--steps", "3")
    code, out, err = run(capsys, *sweep, "--config", path)
    assert code == 0, err
    data = json.loads(out)
    assert all(r["n"] is None for r in data["resonant_speeds"])
    assert len(data["amplification"]["w"]) == 3


@pytest.mark.parametrize("method", ["closed-form", "determinant"])
def test_sine_methods_refuse_other_supports(
    method: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _write(tmp_path, 'spans = ["20 m", "30 m"]', NO_SPAN)
    code, out, err = run(capsys, "frequencies", "--method", method, "--config", path)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith(f"ftvib: error: --method: {method} needs sine")


def test_kinds_are_the_derivations() -> None:
    """The model's table of fixed quantities (finite-element names) renames the derivation's kinds."""
    from ftvib.derivation.boundary_terms import SUPPORT_KINDS as DERIVED

    rename = {"w": "w", "w'": "dw", "v": "v", "v'": "dv", "theta": "theta", "theta'": "dtheta"}
    assert set(DERIVED) == set(SUPPORT_KINDS)
    for kind, fixed in DERIVED.items():
        assert {rename[d] for d in fixed} == set(FIXED[kind])
