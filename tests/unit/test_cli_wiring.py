"""Unit tests of the features working together on the command line.

Coverage: ``ftvib convoy`` honours the config's ``[damping]`` and ``--damping`` (which
overrides it, ``0`` forcing the undamped model), records the damping in its JSON like
``ftvib response``; ``ftvib convoy --sweep`` (JSON shape, CSV, text); ``ftvib vehicle
--damping``; every new command's text and JSON name where each input came from (option,
config, default); bad values of the new options exit 2 with one line on stderr.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
from cli_tools import run

from ftvib.input.config import default_config_text

LOADS = """
[loads]
speed = "20 m/s"
[[loads.vehicle]]
preset = "tandem"
e = "1 m"
"""
DAMPING = '\n[damping]\nratio = "2 %"\n'
VEHICLE = """
[vehicle]
mass = "20 t"
stiffness = "2000 kN/m"
speed = "20 m/s"
e = "1 m"
modes = 2
"""


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, str]:
    root = tmp_path_factory.mktemp("wiring")
    out = {}
    for name, extra in (("plain", LOADS + VEHICLE), ("damped", LOADS + VEHICLE + DAMPING)):
        path = root / f"{name}.toml"
        path.write_text(default_config_text() + extra, encoding="utf-8")
        out[name] = str(path)
    return out


def test_convoy_uses_the_config_damping_and_the_option(
    files: dict[str, str], capsys: pytest.CaptureFixture[str]
) -> None:
    base = ["convoy", "--modes", "4", "--json"]
    code, out, err = run(capsys, *base, "--config", files["damped"])
    assert (code, err) == (0, "")
    damped = json.loads(out)
    assert damped["damping"] == {"model": "modal", "ratio": 0.02}
    assert damped["inputs"]["damping"] == "config [damping]"
    assert damped["inputs"]["axles"] == "config [loads]"
    assert damped["inputs"]["speed"] == "config loads.speed"
    assert damped["inputs"]["beam"] == "config [beam]"
    assert damped["inputs"]["config"] == files["damped"]
    code, out, _ = run(capsys, *base, "--config", files["damped"], "--damping", "0")
    forced = json.loads(out)
    assert forced["damping"] == {"model": "undamped"}
    assert forced["inputs"]["damping"] == "option --damping"
    code, out, _ = run(capsys, *base, "--config", files["plain"])
    plain = json.loads(out)
    assert plain["damping"] == {"model": "undamped"}
    assert plain["inputs"]["damping"].startswith("default")
    assert forced["w"] == plain["w"]  # --damping 0 is the undamped model exactly
    assert damped["w"]["max"] < plain["w"]["max"]  # 2 % lowers the peak (slightly)
    code, out, _ = run(capsys, *base, "--config", files["plain"], "--damping", "2 %")
    assert json.loads(out)["w"] == damped["w"]
    code, out, err = run(capsys, "convoy", "--modes", "4", "--config", files["damped"])
    assert (code, err) == (0, "")
    assert "damping ratio 0.02" in out and "damping from config [damping]" in out


def test_convoy_preset_origins(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(
        capsys, "convoy", "--preset", "tandem", "--speed", "20 m/s", "--x", "10 m",
        "--modes", "4", "--json",
    )  # fmt: skip
    assert (code, err) == (0, "")
    inputs = json.loads(out)["inputs"]
    assert inputs["beam"] == "default (the paper's bridge)"
    assert inputs["axles"] == "option --preset"
    assert (inputs["speed"], inputs["section"], inputs["modes"]) == (
        "option --speed", "option --x", "option --modes",
    )  # fmt: skip


def test_convoy_sweep_json_csv_text(
    files: dict[str, str], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "sweep.csv"
    argv = ["convoy", "--sweep", "--from", "10 m/s", "--to", "30 m/s", "--steps", "3"]
    argv += ["--modes", "4", "--config", files["damped"]]
    code, out, err = run(capsys, *argv, "--json", "--csv", str(path))
    assert (code, err) == (0, "")
    data = json.loads(out)
    assert list(data) == [
        "axles", "length", "section", "modes", "t_after_exit", "speeds", "w", "v", "theta",
        "static", "amplification", "resonant_speeds", "peaks", "damping", "inputs",
    ]  # fmt: skip
    assert data["speeds"] == [10.0, 20.0, 30.0] and len(data["w"]["max"]) == 3
    assert data["damping"] == {"model": "modal", "ratio": 0.02}
    assert data["inputs"]["speeds"] == "options --from, --to, --steps"
    assert data["inputs"]["damping"] == "config [damping]"
    # The sweep's extreme at 20 m/s is the single response's (same refinement).
    code, out, _ = run(capsys, "convoy", "--modes", "4", "--config", files["damped"], "--json")
    single = json.loads(out)
    assert data["w"]["max"][1] == pytest.approx(single["w"]["max"], rel=1e-9)
    rows = list(csv.DictReader(path.open()))
    assert len(rows) == 3 and float(rows[2]["speed_m_s"]) == 30.0
    assert set(rows[0]) >= {"max_w_m", "min_theta_rad", "amplification_v"}
    code, out, err = run(capsys, *argv)
    assert (code, err) == (0, "")
    assert "Convoy speed sweep: 2 axles" in out and "damping ratio 0.02" in out
    assert "largest amplification" in out and "Inputs (" in out


def test_vehicle_damping_option(files: dict[str, str], capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "vehicle", "--config", files["plain"], "--json")
    assert (code, err) == (0, "")
    plain = json.loads(out)
    assert plain["damping"] == {"model": "undamped"} and not plain["bridge_damped"]
    code, out, err = run(
        capsys, "vehicle", "--config", files["plain"], "--json", "--damping", "2 %"
    )
    assert (code, err) == (0, "")
    opt = json.loads(out)
    assert opt["damping"] == {"model": "modal", "ratio": 0.02} and opt["bridge_damped"]
    assert opt["inputs"]["damping"] == "option --damping"
    assert opt["inputs"]["modes"] == "config vehicle.modes"
    code, out, _ = run(capsys, "vehicle", "--config", files["damped"], "--json")
    cfg = json.loads(out)
    assert cfg["inputs"]["damping"] == "config [damping]"
    assert cfg["bridge"] == opt["bridge"]
    # The moving force compared is damped too: it differs from the undamped one.
    assert cfg["bridge"]["w"]["max"]["moving_force"] != plain["bridge"]["w"]["max"]["moving_force"]
    code, out, _ = run(capsys, "vehicle", "--config", files["damped"])
    assert "beam: damping ratio 0.02 (the moving force with the same damping)" in out
    assert "damping from config [damping]" in out


@pytest.mark.parametrize(
    "argv",
    [
        ["convoy", "--damping", "2e6"],  # above the cap 1e6 (ratios >= 1 are valid)
        ["convoy", "--damping", "two"],
        ["convoy", "--sweep"],  # no --from
        ["convoy", "--sweep", "--from", "5 m/s"],  # no --to
        ["convoy", "--sweep", "--from", "5", "--to", "50 m/s"],
        ["convoy", "--sweep", "--from", "50 m/s", "--to", "5 m/s"],
        ["convoy", "--sweep", "--from", "-5 m/s", "--to", "5 m/s"],
        ["convoy", "--sweep", "--from", "5 m/s", "--to", "50 m/s", "--steps", "1"],
        ["convoy", "--sweep", "--from", "5 m/s", "--to", "50 m/s", "--steps", "100000"],
        ["convoy", "--sweep", "--from", "5 m/s", "--to", "50 m/s", "--steps", "ten"],
        ["convoy", "--sweep", "--from", "5 m/s", "--to", "50 m/s", "--speed", "20 m/s"],
        ["convoy", "--steps", "10"],  # only with --sweep
        ["convoy", "--from", "5 m/s"],
        ["vehicle", "--damping", "-0.1"],
        ["vehicle", "--damping", "2 kg"],
    ],
)
def test_bad_options(
    argv: list[str], files: dict[str, str], capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = run(capsys, *argv, "--config", files["plain"])
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("ftvib: error: ") and "Traceback" not in err
