"""Unit tests of the ``[loads]`` table, the presets and the ``convoy`` command.

Coverage: presets parse and carry the cited numbers; a full table (preset, explicit axles,
gap, offset, scale, per-axle e, [loads.presets]) builds the expected axles; every kind of
bad input raises an InputError naming the key; the CLI's text, JSON, CSV and
``--list-presets`` outputs; bad CLI input exits 2 with one line on stderr.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
from cli_tools import run

from ftvib.input.config import default_config_text, parse_config
from ftvib.input.loads import packaged_presets
from ftvib.model.errors import InputError

KIP, FT = 4448.2216152605, 0.3048


def cfg(loads: str):
    return parse_config(default_config_text() + "\n" + loads, "test.toml")


def test_presets_have_the_cited_numbers() -> None:
    p = packaged_presets()
    assert [a.P for a in p["tandem"].axles] == [110e3, 110e3]  # AASHTO LRFD 3.6.1.2.3
    assert [a.offset for a in p["tandem"].axles] == [0.0, 1.2]
    assert [a.P for a in p["lm1-tandem"].axles] == [300e3, 300e3]  # EN 1991-2, 4.3.2 (LM1 tandem)
    assert [a.P for a in p["hl93-truck"].axles] == [35e3, 145e3, 145e3]
    assert [a.offset for a in p["hl93-truck"].axles] == pytest.approx([0.0, 4.3, 8.6])
    assert [a.P for a in p["h20"].axles] == pytest.approx([8 * KIP, 32 * KIP])
    assert [a.offset for a in p["hs20"].axles] == pytest.approx([0.0, 14 * FT, 28 * FT])
    assert [a.P for a in p["h15"].axles] == pytest.approx([6 * KIP, 24 * KIP])
    for preset in p.values():
        assert preset.source and preset.description


FULL = """
[loads]
speed = "72 km/h"

[[loads.vehicle]]
preset = "lm1-tandem"
e = "2 m"

[[loads.vehicle]]
preset = "tandem"
offset = "0.5 m"
e = "-2 m"
scale = 0.5

[[loads.vehicle]]
name = "truck"
gap = "10 m"
e = "1 m"
axles = [{P = "35 kN"}, {P = "145 kN", spacing = "4.3 m", e = "-1 m"}]

[[loads.vehicle]]
preset = "mine"
gap = "0 m"

[loads.presets.mine]
axles = [{P = "1 kN", e = "0.5 m"}]

[loads.presets.tandem]
description = "overridden"
axles = [{P = "100 kN"}, {P = "100 kN", spacing = "1 m"}]
"""


def test_full_table() -> None:
    cv = cfg(FULL).loads
    assert cv.speed == pytest.approx(20.0)
    got = [(a.P, a.e, a.offset) for a in cv.axles]
    expect = [
        (300e3, 2.0, 0.0),
        (300e3, 2.0, 1.2),
        (50e3, -2.0, 0.5),  # the overridden preset, scaled
        (50e3, -2.0, 1.5),
        (35e3, 1.0, 11.5),  # gap from the last axle of the vehicle ahead (at 1.5 m)
        (145e3, -1.0, 15.8),
        (1e3, 0.5, 15.8),
    ]
    # Values parsed from unit strings and summed offsets: equal to rounding (1e-12).
    assert len(got) == len(expect)
    for g, x in zip(got, expect, strict=True):
        assert g == pytest.approx(x, rel=1e-12, abs=1e-12)
    assert [v.name for v in cv.vehicles] == ["lm1-tandem", "tandem", "truck", "mine"]
    assert cv.presets["tandem"].description == "overridden"


@pytest.mark.parametrize(
    ("loads", "field", "words"),
    [
        ('[[loads.vehicle]]\npreset = "tandm"', "loads.vehicle[1].preset", "did you mean 'tandem'"),
        ('[loads]\nsped = "1 m/s"\n[[loads.vehicle]]\npreset = "tandem"', "loads.sped", "speed"),
        (
            '[loads]\nspeed = "-1 m/s"\n[[loads.vehicle]]\npreset = "tandem"',
            "loads.speed",
            "positive",
        ),
        ('[loads]\nspeed = 20\n[[loads.vehicle]]\npreset = "tandem"', "loads.speed", "no unit"),
        ('[loads]\nspeed = "20 m"\n[[loads.vehicle]]\npreset = "tandem"', "loads.speed", ""),
        ("[loads]", "loads.vehicle", "missing"),
        ("[loads]\nvehicle = 3", "loads.vehicle", "array"),
        ("[[loads.vehicle]]\nname = 'x'", "loads.vehicle[1]", "exactly one"),
        ('[[loads.vehicle]]\npreset = "tandem"\naxles = []', "loads.vehicle[1]", "exactly one"),
        ('[[loads.vehicle]]\npreset = "tandem"\ngap = "1 m"', "loads.vehicle[1].gap", "first"),
        (
            '[[loads.vehicle]]\npreset = "tandem"\n[[loads.vehicle]]\npreset = "tandem"',
            "loads.vehicle[2].gap",
            "missing",
        ),
        (
            '[[loads.vehicle]]\npreset = "h20"\n[[loads.vehicle]]\npreset = "h20"\ngap = "-1 m"',
            "loads.vehicle[2].gap",
            ">= 0",
        ),
        (
            '[[loads.vehicle]]\npreset = "h20"\n[[loads.vehicle]]\npreset = "h20"\n'
            'gap = "1 m"\noffset = "1 m"',
            "loads.vehicle[2]",
            "not both",
        ),
        ('[[loads.vehicle]]\npreset = "h20"\nscale = 0', "loads.vehicle[1].scale", "> 0"),
        ('[[loads.vehicle]]\npreset = "h20"\nlane = 1', "loads.vehicle[1].lane", "unknown key"),
        ("[[loads.vehicle]]\naxles = []", "loads.vehicle[1].axles", "non-empty"),
        (
            "[[loads.vehicle]]\naxles = [{spacing = '1 m'}]",
            "loads.vehicle[1].axles[1].P",
            "missing",
        ),
        ("[[loads.vehicle]]\naxles = [{P = '-1 kN'}]", "loads.vehicle[1].axles[1].P", "positive"),
        (
            "[[loads.vehicle]]\naxles = [{P = '1 kN', w = 2}]",
            "loads.vehicle[1].axles[1].w",
            "unknown",
        ),
        (
            "[[loads.vehicle]]\naxles = [{P = '1 kN'}, {P = '1 kN'}]",
            "loads.vehicle[1].axles[2].spacing",
            "missing",
        ),
        (
            "[[loads.vehicle]]\naxles = [{P = '1 kN', spacing = '2 m'}]",
            "loads.vehicle[1].axles[1].spacing",
            "front axle",
        ),
        ("[[loads.vehicle]]\naxles = [3]", "loads.vehicle[1].axles[1]", "table"),
        ("[[loads.vehicle]]\naxles = [{P = '1 kN', e = '1 s'}]", "loads.vehicle[1].axles[1].e", ""),
        (
            '[[loads.vehicle]]\npreset = "x"\n[loads.presets.x]\ndescription = "d"',
            "loads.presets.x.axles",
            "missing",
        ),
        (
            '[[loads.vehicle]]\npreset = "x"\n[loads.presets.x]\nsorce = "d"\naxles = []',
            "loads.presets.x.sorce",
            "source",
        ),
    ],
)
def test_bad_loads_table(loads: str, field: str, words: str) -> None:
    with pytest.raises(InputError) as info:
        cfg(loads)
    assert info.value.field == field
    assert words in info.value.problem


def _file(tmp_path: Path, loads: str) -> str:
    path = tmp_path / "in.toml"
    path.write_text(default_config_text() + "\n" + loads, encoding="utf-8")
    return str(path)


def test_cli_preset_json_and_csv(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out_csv = tmp_path / "h.csv"
    code, out, err = run(
        capsys, "convoy", "--preset", "tandem", "--e", "1 m", "--speed", "20 m/s",
        "--modes", "8", "--after-exit", "0.5 s", "--csv", str(out_csv), "--json",
    )  # fmt: skip
    assert (code, err) == (0, "")
    data = json.loads(out)
    assert list(data)[:5] == ["speed", "x", "length", "t_exit", "axles"]
    assert [a["P"] for a in data["axles"]] == [110e3, 110e3]
    for q in ("w", "v", "theta"):
        assert set(data[q]) >= {"max", "min", "t_at_max", "x_front_at_max", "phase_at_min"}
    rows = list(csv.reader(out_csv.open()))
    assert rows[0] == ["t_s", "x_front_m", "phase", "w_m", "v_m", "theta_rad"]
    assert rows[-1][2] == "free"


def test_cli_config_text(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = _file(tmp_path, FULL)
    code, out, err = run(capsys, "convoy", "--config", path, "--x", "20 m", "--modes", "8")
    assert (code, err) == (0, "")
    assert "truck" in out and "max w" in out and "x = 20 m" in out


def test_cli_list_presets(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "convoy", "--list-presets")
    assert code == 0 and "lm1-tandem" in out and "EN 1991-2" in out
    code, out, err = run(
        capsys, "convoy", "--list-presets", "--json", "--config", _file(tmp_path, FULL)
    )
    assert code == 0 and json.loads(out)["mine"]["axles"][0]["P"] == 1e3


@pytest.mark.parametrize(
    "argv",
    [
        ["convoy"],  # no loads anywhere
        ["convoy", "--preset", "tandm", "--speed", "1 m/s"],
        ["convoy", "--preset", "tandem"],  # no speed
        ["convoy", "--preset", "tandem", "--speed", "0 m/s"],
        ["convoy", "--preset", "tandem", "--speed", "20"],
        ["convoy", "--preset", "tandem", "--speed", "20 m/s", "--e", "1 kg"],
        ["convoy", "--preset", "tandem", "--speed", "20 m/s", "--x", "60 m"],
        ["convoy", "--preset", "tandem", "--speed", "20 m/s", "--modes", "0"],
        ["convoy", "--preset", "tandem", "--speed", "20 m/s", "--after-exit", "-1 s"],
        ["convoy", "--speed", "20 m/s", "--e", "1 m", "--config", "CONFIG"],
        ["convoy", "--config", "BAD"],
    ],
)
def test_cli_bad_input(argv: list[str], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    good = _file(tmp_path, FULL)
    bad = tmp_path / "bad.toml"
    bad.write_text(
        default_config_text() + '\n[[loads.vehicle]]\npreset = "tandm"\n', encoding="utf-8"
    )
    argv = [good if a == "CONFIG" else str(bad) if a == "BAD" else a for a in argv]
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("ftvib: error: ") and "Traceback" not in err


def test_too_long_convoy_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A passage that would need more than MAX_CONVOY_TIMES samples: exit 2, one line."""
    loads = '[loads]\nspeed = "20 m/s"\n[[loads.vehicle]]\npreset = "tandem"\n'
    loads += '[[loads.vehicle]]\npreset = "tandem"\ngap = "1e6 m"\n'
    code, out, err = run(capsys, "convoy", "--config", _file(tmp_path, loads))
    assert code == 2 and out == "" and err.count("\n") == 1
    assert err.startswith("ftvib: error: loads: a convoy 1e+06") and "split it" in err
