"""Unit tests of ``ftvib frequencies`` and ``ftvib sweep``.

Coverage: the documented ``--json`` shape of ``frequencies`` exactly
(keys, order, ``count`` entries, ranks, digit strings), the readable tables with units, the
determinant method agreeing with the closed form, ``--config`` with ``zM = 0``
(``lateral_per_rotation`` null; the determinant by the decoupled problems), ``sweep`` JSON and CSV, and every
bad input giving exit status 2, one line ``ftvib: error: <field>: <problem>`` on stderr
and nothing on stdout.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import mpmath
import pytest
from cli_tools import run

from ftvib.input.config import beam_to_toml
from ftvib.model.beam import paper_beam
from ftvib.model.units import KP


def test_frequencies_json_shape(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "frequencies", "--count", "7", "--digits", "25", "--json")
    assert (code, err) == (0, "")
    data = json.loads(out)
    assert list(data) == ["vertical", "coupled", "digits_true"]
    assert data["digits_true"] == 25  # the default input is exact decimal
    assert [list(v) for v in data["vertical"]] == [["n", "omega"]] * 7
    assert [v["n"] for v in data["vertical"]] == list(range(1, 8))
    keys = ["rank", "n", "branch", "omega", "omega_digits", "lateral_per_rotation"]
    assert [list(c) for c in data["coupled"]] == [keys] * 7
    assert [c["rank"] for c in data["coupled"]] == list(range(1, 8))
    omegas = [c["omega"] for c in data["coupled"]]
    assert omegas == sorted(omegas)
    for c in data["coupled"]:
        assert c["branch"] in ("lateral", "torsional")
        assert isinstance(c["omega"], float) and isinstance(c["lateral_per_rotation"], float)
        digits = c["omega_digits"].replace(".", "").lstrip("0")
        assert len(digits) == 25 and digits.isdigit()
        assert float(c["omega_digits"]) == pytest.approx(c["omega"], rel=1e-15)
    first = data["coupled"][0]
    assert (first["n"], first["branch"]) == (1, "lateral")


def test_frequencies_text_has_units(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "frequencies", "--count", "3")
    assert (code, err) == (0, "")
    assert "omega [rad/s]" in out and "f [Hz]" in out and "Z/Psi [m/rad]" in out
    # 30 digits by default, true to the input as written: the independent exact-input
    # closed form of tests/validation/test_exact_input.py gives 6.2994866618697257103307909399829...
    assert "6.29948666186972571033079093998" in out


def test_determinant_method_matches_closed_form(capsys: pytest.CaptureFixture[str]) -> None:
    args = ("frequencies", "--count", "4", "--digits", "20", "--json")
    _, out_cf, _ = run(capsys, *args)
    code, out_det, err = run(capsys, *args, "--method", "determinant")
    assert (code, err) == (0, "")
    cf, det = json.loads(out_cf), json.loads(out_det)
    assert det["vertical"] == cf["vertical"]
    for a, b in zip(cf["coupled"], det["coupled"], strict=True):
        assert (a["rank"], a["n"], a["branch"]) == (b["rank"], b["n"], b["branch"])
        with mpmath.workdps(30):
            # 20-digit strings of two routes agreeing to > 25 digits: equal but for a
            # rounding tie in the last digit.
            rel = abs(mpmath.mpf(a["omega_digits"]) / mpmath.mpf(b["omega_digits"]) - 1)
        assert rel <= mpmath.mpf("1e-19")


def _zero_zM_config(tmp_path: Path) -> Path:
    path = tmp_path / "sym.toml"
    path.write_text(beam_to_toml(paper_beam().with_(zM=0.0), "doubly symmetric"), encoding="utf-8")
    return path


def test_zero_zM_closed_form_json_has_null_ratio(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    path = _zero_zM_config(tmp_path)
    code, out, err = run(capsys, "frequencies", "--config", str(path), "--json", "--count", "4")
    assert (code, err) == (0, "")
    coupled = json.loads(out)["coupled"]
    for c in coupled:
        if c["branch"] == "lateral":
            assert c["lateral_per_rotation"] is None  # no rotation: Z/Psi infinite
        else:
            assert c["lateral_per_rotation"] == 0.0


def test_zero_zM_determinant_decouples(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    path = _zero_zM_config(tmp_path)
    args = ("frequencies", "--config", str(path), "--json", "--count", "4", "--digits", "20")
    _, out_cf, _ = run(capsys, *args)
    code, out_det, err = run(capsys, *args, "--method", "determinant")
    assert (code, err) == (0, "")
    for a, b in zip(json.loads(out_cf)["coupled"], json.loads(out_det)["coupled"], strict=True):
        assert (a["rank"], a["n"], a["branch"]) == (b["rank"], b["n"], b["branch"])
        assert a["omega_digits"] == b["omega_digits"]


@pytest.mark.parametrize(
    ("argv", "field"),
    [
        (["frequencies", "--count", "0"], "--count"),
        (["frequencies", "--count", "-3"], "--count"),
        (["frequencies", "--count", "1001"], "--count"),
        (["frequencies", "--count", "ten"], "--count"),
        (["frequencies", "--digits", "0"], "--digits"),
        (["frequencies", "--digits", "1001"], "--digits"),
        (["frequencies", "--digits", "2.5"], "--digits"),
        (["frequencies", "--method", "determinant", "--digits", "201"], "--digits"),
        (["frequencies", "--method", "determinant", "--count", "201"], "--count"),
        (["frequencies", "--method", "fem"], "--method"),
        (["frequencies", "--config", "/nonexistent/x.toml"], "config"),
        (["sweep", "--parameter", "Jw"], "--parameter"),
        (["sweep", "--parameter", "Jz", "--from", "1", "--to", "2 m^4"], "--from"),
        (["sweep", "--parameter", "Jz", "--from", "1 m^4", "--to", "2 kg"], "--to"),
        (["sweep", "--parameter", "Jz", "--from", "2 m^4", "--to", "1 m^4"], "--to"),
        (["sweep", "--parameter", "Jz", "--from", "1 m^4", "--to", "1 m^4"], "--to"),
        (["sweep", "--parameter", "Jz", "--from", "-1 m^4", "--to", "1 m^4"], "--from/--to"),
        (["sweep", "--parameter", "Jz", "--steps", "1"], "--steps"),
        (["sweep", "--parameter", "Jz", "--steps", "many"], "--steps"),
        (["sweep", "--parameter", "Jz", "--count", "0"], "--count"),
        (["sweep", "--parameter", "Jz", "--hold", "CW"], "--hold"),
        (["sweep", "--parameter", "Jz", "--hold", "CS"], "--from/--to"),
        (["sweep", "--parameter", "m", "--hold", "CS"], "hold"),
    ],
)
def test_bad_input_exits_2_with_one_line(
    capsys: pytest.CaptureFixture[str], argv: list[str], field: str
) -> None:
    code, out, err = run(capsys, *argv)
    assert (code, out) == (2, "")
    assert err.startswith(f"ftvib: error: {field}: "), err
    assert err.count("\n") == 1 and "Traceback" not in err


def test_sweep_json_and_csv(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    path = tmp_path / "m.csv"
    code, out, err = run(
        capsys, "sweep", "--parameter", "m", "--from", "2000 kp*s^2/m^2",
        "--to", "2740 kp*s^2/m^2", "--steps", "5", "--json", "--csv", str(path),
    )  # fmt: skip
    assert (code, err) == (0, "")
    data = json.loads(out)
    assert (data["parameter"], data["unit"], data["hold"], data["count"]) == (
        "m", "kp*s^2/m^2", "CM", 3,
    )  # fmt: skip
    assert [r["value"] for r in data["rows"]] == pytest.approx([2000, 2185, 2370, 2555, 2740])
    assert data["rows"][0]["value_si"] == pytest.approx(2000 * KP)
    assert all(len(r["omega"]) == 3 for r in data["rows"])
    rows = list(csv.reader(path.read_text(encoding="utf-8").splitlines()))
    assert rows[0][:3] == ["m [kp*s^2/m^2]", "m_si", "omega_sigma_1 [rad/s]"]
    assert len(rows) == 6
    assert float(rows[1][2]) == data["rows"][0]["omega"][0]


def test_sweep_default_range_text(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "sweep", "--parameter", "Jz", "--steps", "3")
    assert (code, err) == (0, "")
    assert "Jz [m^4]" in out and "omega_sigma_1 [rad/s]" in out
    assert "0.827" in out and "3.308" in out  # 0.5x and 2x the basic 1.654 m^4
