"""Unit tests of the vehicle's cost guard and model-range warnings.

Coverage: :func:`ftvib.vehicle.cost.choose_method` on every branch of its rule (explicit,
automatic switch to BDF for a stiff suspension, refusals naming ``vehicle.stiffness``,
``vehicle.speed`` and ``t_after_exit``) and the sample bound; ``ftvib vehicle`` on the
reviewer's inputs (``stiffness = "1e15 N/m"`` runs with BDF; ``speed = "0.01 m/s"`` and
``--after-exit "1000 s"`` exit 2 with one line, before any integration); the
:class:`OutsideModelWarning` for a vehicle heavier than the span and beyond
small-displacement theory, in the API and as one ``warning:`` line of the CLI.
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import pytest
from cli_tools import run
from vehicle_tools import table

from ftvib.model.beam import paper_beam
from ftvib.model.errors import InputError
from ftvib.vehicle import SprungVehicle
from ftvib.vehicle.cost import MAX_SAMPLES, WORK_BUDGET, check_samples, choose_method
from ftvib.vehicle.integrate import OutsideModelWarning, VehicleWarning, vehicle_response

# The paper's bridge with N = 4 and e != 0: the highest kept mode is 522 rad/s; 2.5 s passage.
OMEGA_B, T_E = 522.0, 2.5


@pytest.mark.parametrize(
    ("method", "omega_v", "t_after", "expected"),
    [
        ("auto", 20.0, 0.0, "DOP853"),  # ordinary suspension: explicit
        ("auto", 2e4, 0.0, "DOP853"),  # stiff but affordable explicitly (5e4 rad)
        ("auto", 2.2e5, 0.0, "BDF"),  # 5.5e5 rad explicit: stiff -> implicit (1.3e4 rad)
        ("Radau", 2.2e5, 0.0, "Radau"),
        ("BDF", 20.0, 0.0, "BDF"),
    ],
)
def test_choose_method(method: str, omega_v: float, t_after: float, expected: str) -> None:
    assert choose_method(method, OMEGA_B, omega_v, T_E, t_after, 4) == expected


@pytest.mark.parametrize(
    ("method", "omega_v", "t_e", "t_after", "field", "words"),
    [
        # Explicit requested on a stiff suspension: the stiffness is responsible.
        ("DOP853", 2.2e5, T_E, 0.0, "vehicle.stiffness", "method='auto'"),
        # omega_v 5 times omega_b (not stiff enough for BDF) yet 2.6e5 rad explicitly.
        ("auto", 5 * OMEGA_B, 100.0, 0.0, "vehicle.stiffness", "times the beam's highest"),
        # A crawling vehicle: the passage itself is too long.
        ("auto", 20.0, 5000.0, 0.0, "vehicle.speed", "raise the speed"),
        ("auto", 2.2e5, 5000.0, 0.0, "vehicle.speed", "implicit"),
        # The passage is affordable, the free vibration after it is not.
        ("auto", 20.0, T_E, 1000.0, "t_after_exit", "--after-exit"),
    ],
)
def test_choose_method_refuses(
    method: str, omega_v: float, t_e: float, t_after: float, field: str, words: str
) -> None:
    with pytest.raises(InputError) as info:
        choose_method(method, OMEGA_B, omega_v, t_e, t_after, 4)
    assert info.value.field == field and words in info.value.problem
    assert f"{WORK_BUDGET:.3g} rad" in info.value.problem


def test_sample_bound() -> None:
    check_samples(MAX_SAMPLES)
    with pytest.raises(InputError, match="samples"):
        check_samples(MAX_SAMPLES + 1)


def test_api_refuses_before_integrating() -> None:
    veh = SprungVehicle(Mv=2e4, kv=2e6, speed=0.01, e=1.0)
    with pytest.raises(InputError) as info:
        vehicle_response(paper_beam(), veh, modes=16)
    assert info.value.field == "vehicle.speed"


# -- the command ---------------------------------------------------------------------------


def run_vehicle(capsys: pytest.CaptureFixture[str], path: Path, *argv: str) -> tuple[int, str, str]:
    """``ftvib vehicle --config path *argv`` in this process."""
    return run(capsys, "vehicle", "--config", str(path), *argv)


def write(tmp_path: Path, **lines: str) -> Path:
    path = tmp_path / "v.toml"
    path.write_text(table(**lines))
    return path


def test_command_stiff_suspension_runs_implicitly(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # 20 t on 1e15 N/m: omega_v = 2.2e5 rad/s, 5.6e5 rad explicitly; BDF instead.
    path = write(tmp_path, stiffness='"1e15 N/m"', e='"1 m"')
    code, out, err = run_vehicle(capsys, path, "--modes", "4", "--json")
    assert (code, err) == (0, "")
    data = json.loads(out)
    assert data["solver"]["method"] == "BDF"
    # A rigidly suspended 20 t vehicle on the 1.2e6 kg bridge: close to the moving force.
    assert data["bridge"]["w"]["max"]["ratio"] == pytest.approx(1.0, abs=0.05)


@pytest.mark.parametrize(
    ("lines", "argv", "field"),
    [
        ({"speed": '"0.01 m/s"'}, [], "vehicle.speed"),
        ({}, ["--speed", "0.01 m/s"], "--speed"),  # named as the option that set it
        ({}, ["--after-exit", "1000 s"], "--after-exit"),
    ],
)
def test_command_refuses_expensive_runs(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    lines: dict[str, str],
    argv: list[str],
    field: str,
) -> None:
    code, out, err = run_vehicle(capsys, write(tmp_path, **lines), *argv)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith(f"ftvib: error: {field}: ")
    assert "budget" in err


# -- outside the model ---------------------------------------------------------------------


def test_heavy_vehicle_warns() -> None:
    """5e9 kg on the 1.2e6 kg span: heavier than the span, theta of hundreds of rad."""
    veh = SprungVehicle(Mv=5e9, kv=5e9 * 20.0**2, speed=20.0, e=1.0)
    with pytest.warns(VehicleWarning) as record:  # also a ContactLossWarning
        resp = vehicle_response(paper_beam(), veh, modes=1, rtol=1e-6, atol=1e-6)
    messages = [str(w.message) for w in record if issubclass(w.category, OutsideModelWarning)]
    assert len(messages) == 1
    assert "heavier than the span" in messages[0] and "|theta| reaches" in messages[0]
    assert abs(resp.extremes["theta"].max.value) > 0.1


def test_large_deflection_alone_warns() -> None:
    """A vehicle lighter than the span on a beam 1000 times softer: |w| > l / 100 only."""
    base = paper_beam()
    beam = base.with_(E=base.E / 1000)
    veh = SprungVehicle(Mv=2e4, kv=2e4 * 3.0**2, speed=20.0)
    with pytest.warns(OutsideModelWarning, match=r"\|w\| reaches") as record:
        vehicle_response(beam, veh, modes=1, rtol=1e-6, atol=1e-6)
    assert not any("heavier" in str(w.message) for w in record)


def test_ordinary_vehicle_does_not_warn() -> None:
    veh = SprungVehicle(Mv=2e4, kv=2e6, speed=20.0, e=1.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error", VehicleWarning)
        vehicle_response(paper_beam(), veh, modes=1, rtol=1e-6, atol=1e-6)


def test_command_warns_in_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write(tmp_path, mass='"5e9 kg"', stiffness='"2e12 N/m"', e='"1 m"')
    code, out, err = run_vehicle(capsys, path, "--modes", "1")
    assert code == 0 and "max w" in out
    # Every stderr line is a warning; the model-range one is a single line (this absurd
    # vehicle also bounces off the deck, which is a second, separate warning line).
    lines = err.splitlines()
    assert all(line.startswith("ftvib: warning: ") for line in lines)
    outside = [line for line in lines if "not physical" in line]
    assert len(outside) == 1 and outside[0].startswith("ftvib: warning: the vehicle (")
    assert "heavier than the span" in outside[0] and "|theta| reaches" in outside[0]
