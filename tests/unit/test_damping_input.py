"""Unit tests of :mod:`ftvib.forced.damping`: the ``[damping]`` table, the ratios per mode, the CLI.

Coverage: every form of the table (ratio as number or percentage, Rayleigh pairs in Hz and
rad/s, per-mode lists over a common ratio or over Rayleigh); coupled modes ranked by
ascending frequency; bad input of each key gives an :class:`InputError` naming it, and the
CLI exits 2 with one line; ``--damping`` overrides the config and the JSON records it.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from cli_tools import run

from ftvib.forced.damping import Damping
from ftvib.input.config import parse_config
from ftvib.input.damping import damping_option, parse_damping
from ftvib.model.errors import InputError

CONFIG_HEAD = Path(__file__).parents[2].joinpath("ftvib", "data", "paper_bridge.toml").read_text()


def test_ratio_forms() -> None:
    assert parse_damping({"ratio": 0.02}) == Damping(ratio=0.02)
    assert parse_damping({"ratio": "2 %"}).ratio == pytest.approx(0.02, rel=1e-15)
    assert parse_damping({"ratio": "0.5%"}).ratio == pytest.approx(0.005, rel=1e-15)
    assert parse_damping({}).undamped
    assert damping_option("3 %").ratio == pytest.approx(0.03)
    assert damping_option("0.03") == Damping(ratio=0.03)


def test_rayleigh_units_and_per_mode_precedence() -> None:
    d = parse_damping(
        {
            "rayleigh": [
                {"frequency": "1 Hz", "ratio": 0.02},
                {"frequency": "31.4 rad/s", "ratio": "3 %"},
            ],
            "vertical": [0.1],
        }
    )
    assert d.rayleigh[0][0] == pytest.approx(2 * math.pi)
    omega = np.array([2 * math.pi, 31.4, 20.0])
    z = d.vertical_ratios(omega)
    assert z[0] == 0.1  # the per-mode entry wins over Rayleigh
    assert z[1] == pytest.approx(0.03, rel=1e-12)
    a, b = d.coefficients
    assert z[2] == pytest.approx(a / 40 + b * 10, rel=1e-14)


def test_coupled_ratios_by_ascending_frequency() -> None:
    d = Damping(ratio=0.01, coupled=(0.05, 0.06, 0.07))
    omega_c = np.array([[1.0, 5.0], [2.0, 30.0], [4.0, 60.0]])
    z = d.coupled_ratios(omega_c)
    # Ascending: 1 (n=1 lower), 2 (n=2 lower), 4 (n=3 lower), then 5, 30, 60 keep 0.01.
    np.testing.assert_array_equal(z, [[0.05, 0.01], [0.06, 0.01], [0.07, 0.01]])
    zw = Damping(ratio=0.01, vertical=(0.2, 0.3)).vertical_ratios(np.array([1.0, 4.0, 9.0]))
    np.testing.assert_array_equal(zw, [0.2, 0.3, 0.01])


@pytest.mark.parametrize(
    ("table", "field"),
    [
        ({"ratio": 2e6}, "damping.ratio"),
        ({"ratio": float("inf")}, "damping.ratio"),
        ({"ratio": -0.01}, "damping.ratio"),
        ({"ratio": "2"}, "damping.ratio"),
        ({"ratio": True}, "damping.ratio"),
        ({"ratio": float("nan")}, "damping.ratio"),
        ({"ratio": 1e-20}, "damping.ratio"),
        ({"ratio": 0.02, "rayleigh": []}, "damping"),
        ({"zeta": 0.02}, "damping.zeta"),
        ({"rayleigh": [{"frequency": "1 Hz", "ratio": 0.02}]}, "damping.rayleigh"),
        (
            {
                "rayleigh": [
                    {"frequency": "1 s", "ratio": 0.02},
                    {"frequency": "2 Hz", "ratio": 0.02},
                ]
            },
            "damping.rayleigh[1].frequency",
        ),
        (
            {"rayleigh": [{"frequency": "1 Hz"}, {"frequency": "2 Hz", "ratio": 0.02}]},
            "damping.rayleigh[1].ratio",
        ),
        (
            {
                "rayleigh": [
                    {"frequency": "1 Hz", "ratio": 0.02},
                    {"frequency": "1 Hz", "ratio": 0.03},
                ]
            },
            "damping.rayleigh",
        ),
        (  # a negative stiffness coefficient: the ratio falls with frequency too fast
            {
                "rayleigh": [
                    {"frequency": "1 Hz", "ratio": 0.2},
                    {"frequency": "10 Hz", "ratio": 0.01},
                ]
            },
            "damping.rayleigh",
        ),
        ({"vertical": 0.02}, "damping.vertical"),
        ({"vertical": [0.02, -1.2]}, "damping.vertical[2]"),
        ({"coupled": ["5"]}, "damping.coupled[1]"),
    ],
)
def test_bad_tables_name_the_key(table: dict, field: str) -> None:
    with pytest.raises(InputError) as err:
        parse_damping(table)
    assert err.value.field == field


def test_rayleigh_overdamped_high_modes_are_accepted() -> None:
    d = Damping(rayleigh=((6.0, 0.05), (24.0, 0.05)))
    z = d.vertical_ratios(np.array([6.0, 1e4]))
    assert z[0] == pytest.approx(0.05) and z[1] > 1  # b omega / 2 grows past critical
    assert Damping(ratio=1.0).vertical_ratios(np.array([3.0]))[0] == 1.0  # critical
    assert Damping(ratio=1e6).ratio == 1e6


def test_rayleigh_beyond_the_cap_is_refused() -> None:
    d = Damping(rayleigh=((6.0, 0.05), (24.0, 0.05)))
    with pytest.raises(InputError, match="damping.rayleigh.*outside"):
        d.vertical_ratios(np.array([6.0, 1e9]))  # zeta about 2e6


def test_config_table_reaches_the_config() -> None:
    cfg = parse_config(CONFIG_HEAD + '\n[damping]\nratio = "2 %"\n', "x.toml")
    assert cfg.damping == Damping(ratio=0.02)
    with pytest.raises(InputError) as err:
        parse_config(CONFIG_HEAD + "\n[damping]\nratio = 2e7\n", "x.toml")
    assert err.value.field == "damping.ratio"


BASE = ["response", "--load", "1500 kp", "--eccentricity", "1 m", "--speed", "20 m/s"]
SWEEP = ["speed-sweep", "--load", "1500 kp", "--eccentricity", "1 m", "--from", "10 m/s"]


def test_cli_damping_from_config_and_override(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    cfg = tmp_path / "damped.toml"
    cfg.write_text(CONFIG_HEAD + "\n[damping]\nratio = 0.05\n")
    code, out, err = run(capsys, *BASE, "--modes", "8", "--config", str(cfg), "--json")
    assert (code, err) == (0, "")
    from_config = json.loads(out)
    assert from_config["damping"] == {"model": "modal", "ratio": 0.05}
    code, out, _ = run(capsys, *BASE, "--modes", "8", "--config", str(cfg), "--damping", "0")
    assert code == 0 and "undamped" in out
    code, out, _ = run(capsys, *BASE, "--modes", "8", "--json")
    undamped = json.loads(out)
    assert undamped["damping"] == {"model": "undamped"}
    assert from_config["w"]["max"] < undamped["w"]["max"]
    code, out, err = run(
        capsys,
        *SWEEP,
        "--to",
        "40 m/s",
        "--steps",
        "5",
        "--modes",
        "4",
        "--damping",
        "2 %",
        "--json",
    )
    assert (code, err) == (0, "")
    assert json.loads(out)["damping"]["ratio"] == pytest.approx(0.02)


@pytest.mark.parametrize("value", ["2e6", "-0.1", "abc", "1e9 %", "nan"])
def test_cli_bad_damping_exits_2_with_one_line(
    capsys: pytest.CaptureFixture[str], value: str
) -> None:
    for argv in (BASE, [*SWEEP, "--to", "40 m/s"]):
        code, out, err = run(capsys, *argv, "--damping", value)
        assert code == 2 and out == ""
        assert err.count("\n") == 1 and err.startswith("ftvib: error: --damping:"), err


def test_cli_bad_config_table_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cfg = tmp_path / "bad.toml"
    cfg.write_text(CONFIG_HEAD + '\n[damping]\nrayleigh = "0.02"\n')
    code, out, err = run(capsys, *BASE, "--config", str(cfg))
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("ftvib: error: damping.rayleigh:"), err
