"""Unit tests of :mod:`ftvib.vehicle` and ``ftvib vehicle``.

Coverage: the ``[vehicle]`` table (units, defaults, every class of bad input naming its key,
did-you-mean for unknown keys); :class:`SprungVehicle` validation; the first-order system
(``rhs`` equals the vectorised ``terms``; the analytic Jacobian equals finite differences,
with and without an unsprung mass, on and off the span); bridge modes for ``e = 0``; the
command's text, JSON and CSV output and its bad input (exit 2, one line on stderr).
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest
from cli_tools import run
from vehicle_tools import table

from ftvib.forced.damping import Damping
from ftvib.input.config import parse_config
from ftvib.input.vehicle import parse_vehicle
from ftvib.model.beam import paper_beam
from ftvib.model.errors import InputError
from ftvib.vehicle import SprungVehicle, VehicleInput
from ftvib.vehicle.equations import CoupledSystem, bridge_modes
from ftvib.vehicle.integrate import ContactLossWarning, OutsideModelWarning, vehicle_response


def test_table_units_and_defaults() -> None:
    cfg = parse_config(table(damping='"10 kN*s/m"', e='"-1.5 m"', x='"10 m"', modes="4"), "t")
    vin = cfg.vehicle
    assert isinstance(vin, VehicleInput)
    v = vin.vehicle
    assert (v.Mv, v.kv, v.cv, v.mw, v.e) == (20000.0, 2e6, 1e4, 0.0, -1.5)
    assert v.speed == pytest.approx(20.0)
    assert (vin.x, vin.modes) == (10.0, 4)
    assert parse_config(table(), "t").vehicle.x is None


@pytest.mark.parametrize(
    ("lines", "field", "words"),
    [
        ({"stiffness": '"0 N/m"'}, "vehicle.stiffness", "must be positive"),
        ({"mass": '"-1 kg"'}, "vehicle.mass", "must be positive"),
        ({"speed": '"0 m/s"'}, "vehicle.speed", "must be positive"),
        ({"damping": '"-1 N*s/m"'}, "vehicle.damping", ">= 0"),
        ({"unsprung_mass": '"-1 kg"'}, "vehicle.unsprung_mass", ">= 0"),
        ({"stiffness": "1000"}, "vehicle.stiffness", "no unit"),
        ({"stiffness": '"1000 kg"'}, "vehicle.stiffness", "does not fit"),
        ({"damping": '"1 N/m"'}, "vehicle.damping", "does not fit"),
        ({"stiffnes": '"1 N/m"'}, "vehicle.stiffnes", "did you mean 'stiffness'"),
        ({"stiffness": None}, "vehicle.stiffness", "missing"),
        ({"modes": "0"}, "vehicle.modes", "integer from 1"),
        ({"modes": '"4"'}, "vehicle.modes", "integer from 1"),
        ({"x": '"-1 m"'}, "vehicle.x", "[0, span]"),
        ({"e": '"inf m"'}, "vehicle.e", "finite"),
    ],
)
def test_bad_table(lines: dict[str, str | None], field: str, words: str) -> None:
    with pytest.raises(InputError) as info:
        parse_config(table(**lines), "t")
    assert info.value.field == field
    assert words in info.value.problem


def test_table_must_be_a_table() -> None:
    with pytest.raises(InputError, match="must be a table"):
        parse_vehicle(["mass"])


def test_vehicle_validation_and_properties() -> None:
    v = SprungVehicle(Mv=4.0, kv=16.0, cv=2.0, speed=1.0)
    assert v.omega_v == 2.0 and v.zeta_v == pytest.approx(0.125)
    assert v.with_(mw=1.0).weight == pytest.approx(5 * 9.80665)
    with pytest.raises(InputError, match="vehicle.mass"):
        SprungVehicle(Mv=0.0, kv=1.0, speed=1.0)
    with pytest.raises(InputError, match="must be a number"):
        SprungVehicle(Mv=True, kv=1.0, speed=1.0)


@pytest.mark.parametrize("mw", [0.0, 800.0])
@pytest.mark.parametrize("t", [0.3, 1.7, 3.0])
def test_rhs_terms_and_jacobian(mw: float, t: float) -> None:
    beam = paper_beam()
    md = bridge_modes(beam, 3, 1.0)
    veh = SprungVehicle(Mv=5000.0, kv=5000.0 * 24**2, cv=3e4, mw=mw, e=1.0, speed=20.0)
    system = CoupledSystem(md, veh, beam.span)
    z = np.random.default_rng(8).normal(size=2 * md.size + 2)
    f = system.rhs(t, z)
    terms = system.terms(np.array([t]), z[:, None])
    M = md.size
    ref = np.concatenate([z[M : 2 * M], terms["qdd"][:, 0], [z[2 * M + 1], terms["ydd"][0]]])
    # The two implementations differ only in rounding (terms of size 1e8 cancel).
    np.testing.assert_allclose(f, ref, rtol=1e-12, atol=1e-12 * np.max(np.abs(ref)))
    h = 1e-6
    fd = np.array(
        [(system.rhs(t, z + h * u) - system.rhs(t, z - h * u)) / (2 * h) for u in np.eye(z.size)]
    )
    J = system.jac(t, z)
    # f is linear in z: central differences are exact but for rounding (~1e-16 |f| / h).
    np.testing.assert_allclose(J, fd.T, atol=1e-8 * np.max(np.abs(J)))


def test_no_eccentricity_drops_the_coupled_modes() -> None:
    md = bridge_modes(paper_beam(), 5, 0.0)
    assert md.size == 5 and np.all(md.vertical)
    assert bridge_modes(paper_beam(), 5, 1.0).size == 15


def test_contact_loss_warns() -> None:
    # A vehicle as heavy as a beam ten times softer than the paper's, body frequency 20 rad/s
    # near the beam's (1.9 rad/s x n^2): the undamped body bounces (F_min = -3.3 W).
    base = paper_beam()
    beam = base.with_(E=base.E / 10)
    Mv = beam.m * beam.span
    veh = SprungVehicle(Mv=Mv, kv=Mv * 20.0**2, speed=20.0)
    # The bouncing also deflects the soft beam by 14 m > l / 100: an OutsideModelWarning too.
    with pytest.warns(OutsideModelWarning, match=r"\|w\| reaches"):
        with pytest.warns(ContactLossWarning, match="negative"):
            resp = vehicle_response(beam, veh, modes=2, rtol=1e-6, atol=1e-6)
    assert resp.contact_loss and resp.extremes["F"].min.value < 0


def test_bad_solver_arguments() -> None:
    veh = SprungVehicle(Mv=1.0, kv=1.0, speed=1.0)
    with pytest.raises(InputError, match="method"):
        vehicle_response(paper_beam(), veh, method="RK23")
    with pytest.raises(InputError, match="rtol"):
        vehicle_response(paper_beam(), veh, rtol=0.0)


# -- the command ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def config_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("vehicle") / "v.toml"
    path.write_text(table(e='"2 m"', modes="3"))
    return path


def test_command_text_json_csv(
    config_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = run(capsys, "vehicle", "--config", str(config_file))
    assert (code, err) == (0, "")
    assert "max w [m]" in out and "Contact force" in out and "modes n = 1..3" in out
    path = tmp_path / "h.csv"
    code, out, err = run(
        capsys, "vehicle", "--config", str(config_file), "--json", "--speed", "15 m/s",
        "--x", "20 m", "--modes", "2", "--after-exit", "0.5 s", "--csv", str(path),
    )  # fmt: skip
    assert (code, err) == (0, "")
    data = json.loads(out)
    assert list(data) == [
        "vehicle", "x", "modes", "bridge_damped", "bridge", "body", "contact_force",
        "contact_loss", "solver", "damping", "inputs",
    ]  # fmt: skip
    assert data["damping"] == {"model": "undamped"} and data["bridge_damped"] is False
    assert data["inputs"]["speed"] == "option --speed" and data["inputs"]["section"] == "option --x"
    assert data["vehicle"]["speed"] == 15.0 and data["x"] == 20.0 and data["modes"] == 2
    assert set(data["bridge"]["w"]["max"]) == {"vehicle", "moving_force", "ratio"}
    # A 20 t vehicle on the 1.2e6 kg bridge deflects it within a few % of the moving force.
    assert data["bridge"]["w"]["max"]["ratio"] == pytest.approx(1.0, abs=0.05)
    rows = list(csv.DictReader(path.open()))
    assert rows[-1]["phase"] == "free" and float(rows[-1]["t_s"]) == pytest.approx(50 / 15 + 0.5)
    assert float(rows[0]["F_N"]) == pytest.approx(20000 * 9.80665)


@pytest.mark.parametrize(
    ("extra", "field"),
    [
        (["--speed", "0 m/s"], "--speed"),
        (["--speed", "20"], "--speed"),
        (["--x", "60 m"], "--x"),
        (["--modes", "0"], "--modes"),
        (["--after-exit", "-1 s"], "--after-exit"),
    ],
)
def test_command_bad_options(
    config_file: Path, extra: list[str], field: str, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = run(capsys, "vehicle", "--config", str(config_file), *extra)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith(f"ftvib: error: {field}")


def test_command_without_vehicle_table(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "vehicle")
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and "has no [vehicle] table" in err


def test_command_bad_table(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(table(stiffness='"0 N/m"'))
    code, out, err = run(capsys, "vehicle", "--config", str(path))
    assert code == 2 and out == ""
    assert err == "ftvib: error: vehicle.stiffness: must be positive\n"


def test_docs_example_table_parses() -> None:
    """The [vehicle] example of docs/vehicle.md is valid input (regression of the docs)."""
    text = (Path(__file__).resolve().parents[2] / "docs" / "vehicle.md").read_text()
    block = text.split("```toml\n", 1)[1].split("```", 1)[0]
    vin = parse_config(table().split("[vehicle]")[0] + block, "docs").vehicle
    assert vin.vehicle.Mv == 45000.0 and vin.modes == 16 and vin.x == 25.0


class PerMode(Damping):
    """Per-mode ratios through the fixed interface: 0.01 n (vertical), 0.001 (10 n + column)."""

    def vertical_ratios(self, omega_w: np.ndarray) -> np.ndarray:
        return 0.01 * np.arange(1, len(omega_w) + 1)

    def coupled_ratios(self, omega_c: np.ndarray) -> np.ndarray:
        n = np.arange(1, omega_c.shape[0] + 1)[:, None]
        return 0.001 * (10 * n + np.arange(2)[None, :])


def test_per_mode_damping_reaches_each_mode() -> None:
    md = bridge_modes(paper_beam(), 3, 1.0, PerMode())
    np.testing.assert_allclose(md.zeta[md.vertical], [0.01, 0.02, 0.03])
    coupled = ~md.vertical
    np.testing.assert_allclose(md.zeta[coupled], 0.001 * (10 * md.n[coupled] + [0, 1] * 3))
    # The ratios damp the free vibration after the exit.
    veh = SprungVehicle(Mv=2e4, kv=2e6, e=1.0, speed=20.0)
    free = [
        vehicle_response(paper_beam(), veh, modes=2, damping=d, t_after_exit=3.0)
        for d in (None, Damping(ratio=0.05))
    ]
    late = [np.max(np.abs(r.w[r.t > r.t[-1] - 1.0])) for r in free]
    assert late[1] < 0.7 * late[0]
