"""Unit tests of the ``response``, ``table1`` and ``speed-sweep`` commands.

Coverage: the documented JSON shapes (exact keys); the CSV history is written and
reads back; text output runs; bad input (bare number, wrong unit, speed <= 0, ``--at``
outside the span, ``--modes 0``, negative ``--after-exit``, ``--to <= --from``, a missing
``--config`` file) exits with status 2 and exactly one line on stderr, nothing on stdout.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
from cli_tools import run

BASE = ["response", "--load", "1500 kp", "--eccentricity", "1 m", "--speed", "20 m/s"]
SWEEP = ["speed-sweep", "--load", "1500 kp", "--eccentricity", "1 m"]
EXTREME_KEYS = [
    "max",
    "min",
    "t_at_max",
    "x_load_at_max",
    "phase_at_max",
    "t_at_min",
    "x_load_at_min",
    "phase_at_min",
]


def test_response_json_shape(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(
        capsys, *BASE, "--at", "25 m", "--after-exit", "1 s", "--modes", "8", "--json"
    )
    assert (code, err) == (0, "")
    data = json.loads(out)
    assert list(data) == ["w", "v", "theta", "modes", "truncation_estimate", "damping"]
    assert data["damping"] == {"model": "undamped"}
    for q in ("w", "v", "theta"):
        assert list(data[q]) == EXTREME_KEYS
        assert data[q]["phase_at_max"] in ("passage", "free")
    assert data["modes"] == 8
    assert data["truncation_estimate"]["compared_modes"] == [4, 8]
    assert data["w"]["max"] == pytest.approx(7.4096e-4, rel=1e-3)  # regression (this code)


def test_response_csv(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "sub" / "history.csv"
    code, out, err = run(capsys, *BASE, "--after-exit", "0.5 s", "--csv", str(path))
    assert (code, err) == (0, "")
    assert "max w" in out
    rows = list(csv.DictReader(path.open()))
    assert list(rows[0]) == ["t_s", "x_load_m", "phase", "w_m", "v_m", "theta_rad"]
    assert rows[0]["phase"] == "passage" and rows[-1]["phase"] == "free"
    assert float(rows[-1]["t_s"]) == pytest.approx(3.0)


def test_table1_json_shape(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "table1", "--json")
    assert (code, err) == (0, "")
    rows = json.loads(out)["rows"]
    assert len(rows) == 18
    assert list(rows[0]) == ["P", "e", "speed", "computed", "paper", "deviation"]
    assert rows[0]["P"] == 1500 and rows[0]["speed"] == 20
    for r in rows:
        for part in ("computed", "paper", "deviation"):
            assert list(r[part]) == ["w", "v", "theta"]
    assert sum(r["paper"]["theta"] is None for r in rows) == 1
    code, out, err = run(capsys, "table1")
    assert code == 0 and "max w" in out


def test_speed_sweep_json(capsys: pytest.CaptureFixture[str]) -> None:
    argv = [*SWEEP, "--from", "5 m/s", "--to", "100 m/s", "--steps", "20"]
    code, out, err = run(capsys, *argv, "--json")
    assert code == 0
    data = json.loads(out)
    # stderr holds only the coarse-grid warnings, which the JSON lists too
    assert err.splitlines() == [f"ftvib: warning: {w}" for w in data["warnings"]]
    assert len(data["speeds"]) == 20
    assert set(data["amplification"]) == {"w", "v", "theta"}
    assert len(data["w"]["max"]) == 20
    assert data["resonant_speeds"][0]["mode"] == "vertical"
    code, out, err = run(capsys, *argv)
    assert code == 0 and "Resonant speeds" in out


@pytest.mark.parametrize(
    "argv, field",
    [
        (["--speed", "20"], "--speed"),
        (["--speed", "20 m"], "--speed"),
        (["--speed", "0 m/s"], "--speed"),
        (["--speed", "-5 m/s"], "--speed"),
        (["--load", "1500"], "--load"),
        (["--eccentricity", "1 s"], "--eccentricity"),
        (["--at", "51 m"], "--at"),
        (["--at", "-1 m"], "--at"),
        (["--modes", "0"], "--modes"),
        (["--modes", "many"], "--modes"),
        (["--modes", "1001"], "--modes"),
        (["--after-exit", "-1 s"], "--after-exit"),
        (["--config", "/nonexistent/beam.toml"], None),
    ],
)
def test_response_bad_input(
    capsys: pytest.CaptureFixture[str], argv: list[str], field: str | None
) -> None:
    code, out, err = run(capsys, *BASE, *argv)
    assert code == 2
    assert out == ""
    assert err.count("\n") == 1 and err.startswith("ftvib: error: ")
    if field:
        assert err.startswith(f"ftvib: error: {field}: ")


def test_bare_number_names_the_unit(capsys: pytest.CaptureFixture[str]) -> None:
    _, _, err = run(capsys, *BASE, "--speed", "20")
    assert "m/s" in err


def test_speed_sweep_bad_range(capsys: pytest.CaptureFixture[str]) -> None:
    argv = [*SWEEP, "--from", "50 m/s", "--to", "10 m/s"]
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == "" and err.startswith("ftvib: error: --to: ")
    code, out, err = run(capsys, *argv[:-4], "--from", "5 m/s", "--to", "10 m/s", "--steps", "1")
    assert code == 2 and err.startswith("ftvib: error: --steps: ")
