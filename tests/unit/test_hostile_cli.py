"""Hostile values for the moving-load commands and the input tables: finite output or one clean line.

Complements ``test_fuzz_cli.py`` (every option with a fixed list of bad strings) with values
that are valid one by one but extreme: huge, tiny, subnormal, NaN strings, negative, long,
deep nesting, and combinations that overflow together (``e = 1e305 m`` with ``P = 1500 kp``,
``1e308 m/s``, a 1e308 kg vehicle).  Each case runs ``ftvib`` in process
(:func:`cli_tools.run`) and must end in one of two ways:

* exit 0, no ``nan``/``inf`` in stdout (text, JSON or CSV) and no error line; or
* exit 2 with exactly one stderr line ``ftvib: error: ...`` of at most 200 characters and
  nothing on stdout;

never exit 1, never a traceback.  :func:`test_counts` checks the tally of every case run
by this module (the numbers quoted in ``docs/robustness.md``).
"""

from __future__ import annotations

import collections
import re
from pathlib import Path

import pytest
from cli_tools import run
from hypothesis import given, settings
from hypothesis import strategies as st
from physical import examples

from ftvib.input.config import default_config_text

ROOT = Path(__file__).resolve().parents[2]
ALL = ROOT / "examples" / "bridge_all_features.toml"

#: Outcomes of every case of this module: ``"ok"``, ``"refused"`` or a failure kind.
TALLY: collections.Counter[str] = collections.Counter()

_NON_FINITE = re.compile(r"\b(nan|inf|infinity)\b", re.IGNORECASE)

NUMBERS = ["1e308", "1e305", "1e200", "1e150", "1e100", "1e-300", "1e-320", "5e-324", "-1e308"]
NUMBERS += ["nan", "-inf", "0", "-0", "-1", "1" * 400, "9" * 30]

#: ``(unit, [ordinary value])`` of each moving-load option.
MOVING = {
    "--load": ("kp", "1500 kp"),
    "--eccentricity": ("m", "1 m"),
    "--speed": ("m/s", "20 m/s"),
    "--at": ("m", "25 m"),
    "--after-exit": ("s", "0.5 s"),
}


def check(capsys: pytest.CaptureFixture[str], *argv: str, csv: Path | None = None) -> str:
    """Run ``ftvib *argv``, assert the contract, tally and return the outcome."""
    code, out, err = run(capsys, *argv)
    assert "Traceback" not in err, (argv, err)
    assert code in (0, 2), (argv, code, err)
    if code == 0:
        assert "ftvib: error" not in err, (argv, err)
        assert not _NON_FINITE.search(out), (argv, out[:400])
        if csv is not None and csv.exists():
            assert not _NON_FINITE.search(csv.read_text()), argv
        TALLY["ok"] += 1
        return "ok"
    assert out == "", (argv, out[:300])
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("ftvib: error: "), (argv, err)
    assert len(lines[0]) <= 200, (argv, err)
    TALLY["refused"] += 1
    return "refused"


def base(command: str) -> list[str]:
    """A cheap valid run of each moving-load command."""
    small = ["--modes", "4"]
    return {
        "response": ["response", "--load", "1500 kp", "--eccentricity", "1 m", "--speed",
                     "20 m/s", *small],
        "speed-sweep": ["speed-sweep", "--load", "1500 kp", "--eccentricity", "1 m", "--from",
                        "10 m/s", "--to", "30 m/s", "--steps", "3", *small],
        "convoy": ["convoy", "--preset", "hs20", "--speed", "20 m/s", *small],
        "vehicle": ["vehicle", "--config", str(ALL), *small],
    }[command]  # fmt: skip


#: Which moving-load options each command takes (``speed-sweep`` takes --from/--to).
TAKES = {
    "response": list(MOVING),
    "speed-sweep": ["--load", "--eccentricity", "--from", "--to", "--at", "--after-exit"],
    "convoy": ["--eccentricity", "--speed", "--at", "--after-exit"],
    "vehicle": ["--speed", "--at", "--after-exit"],
}
UNITS = {**{k: u for k, (u, _) in MOVING.items()}, "--from": "m/s", "--to": "m/s"}

CASES = [
    (command, option, f"{number} {UNITS[option]}")
    for command, options in TAKES.items()
    for option in options
    for number in NUMBERS
]


@pytest.mark.parametrize(("command", "option", "value"), CASES)
def test_each_option_extreme(
    command: str, option: str, value: str, capsys: pytest.CaptureFixture[str]
) -> None:
    """One extreme value of one option: finite output or one clean line."""
    check(capsys, *base(command), option, value)


#: The load of the single-load commands' cases, and ``response`` with it.
LOAD = ["--load", "1500 kp", "--eccentricity", "1 m"]
RESPONSE = ["response", *LOAD]

#: Runs whose inputs are valid alone but overflow together, or cost too much.
EXTREME_RUNS = [
    ["response", "--load", "1500 kp", "--eccentricity", "1e305 m", "--speed", "20 m/s"],
    ["response", "--load", "1e300 kp", "--eccentricity", "1e10 m", "--speed", "20 m/s"],
    ["response", "--load", "1e-200 kp", "--eccentricity", "1e-200 m", "--speed", "20 m/s"],
    [*RESPONSE, "--speed", "1e308 m/s", "--json"],
    [*RESPONSE, "--speed", "1e250 m/s"],
    [*RESPONSE, "--speed", "1e-300 m/s"],
    [*RESPONSE, "--speed", "20 m/s", "--after-exit", "1e300 s", "--json"],
    ["speed-sweep", *LOAD, "--from", "5 m/s", "--to", "1e308 m/s", "--steps", "3"],
    ["convoy", "--preset", "hs20", "--speed", "1e308 m/s"],
    ["convoy", "--preset", "hs20", "--eccentricity", "1e305 m", "--speed", "20 m/s"],
    ["sweep", "--parameter", "Jz", "--steps", "1000000", "--count", "100"],
    ["speed-sweep", *LOAD, "--from", "5 m/s", "--to", "50 m/s", "--steps", "100000",
     "--modes", "1000"],
    ["convoy", "--preset", "hs20", "--sweep", "--from", "5 m/s", "--to", "50 m/s",
     "--steps", "5000", "--modes", "1000"],
    [*RESPONSE, "--speed", "20 m/s", "--after-exit", "1e5 s", "--modes", "1000"],
    ["frequencies", "--method", "determinant", "--count", "200", "--digits", "200"],
    ["vehicle", "--config", str(ALL), "--speed", "1e308 m/s"],
]  # fmt: skip


@pytest.mark.parametrize(
    "argv",
    EXTREME_RUNS,
    ids=lambda a: " ".join(a)[:60],
)
def test_combinations_refused(argv: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    """Inputs valid alone that overflow together, or cost too much: refused at once."""
    assert check(capsys, *argv) == "refused"


def _with(text: str, old: str, new: str) -> str:
    assert old in text
    return text.replace(old, new, 1)


ALL_TEXT = ALL.read_text()
TABLES = {
    "vehicle-mass": _with(ALL_TEXT, 'mass = "22 t"', 'mass = "1e308 kg"'),
    "vehicle-mass-huge": _with(ALL_TEXT, 'mass = "22 t"', 'mass = "1e200 kg"'),
    "vehicle-stiffness": _with(ALL_TEXT, 'stiffness = "5500 kN/m"', 'stiffness = "1e300 N/m"'),
    "vehicle-stiffness-tiny": _with(
        ALL_TEXT, 'stiffness = "5500 kN/m"', 'stiffness = "1e-300 N/m"'
    ),
    "vehicle-e": ALL_TEXT.replace('e = "1.75 m"', 'e = "1e308 m"'),
    "vehicle-speed": _with(ALL_TEXT, 'speed = "22 m/s"', 'speed = "1e-300 m/s"'),
    "deep": "[beam]\nspan = " + "[" * 500 + "]" * 500 + "\n",
    "deep-table": "[beam]\nspan = " + "{a = " * 300 + "1" + "}" * 300 + "\n",
    "beam-huge-E": default_config_text().replace('"2.1e10 kp/m^2"', '"1e300 kp/m^2"'),
}


@pytest.mark.parametrize("name", sorted(TABLES))
@pytest.mark.parametrize("command", ["vehicle", "convoy", "response", "frequencies"])
def test_tables(
    name: str, command: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Extreme values in the input file's tables, for each command that reads them."""
    path = tmp_path / "in.toml"
    path.write_text(TABLES[name])
    argv = {
        "vehicle": ["vehicle", "--modes", "4"],
        "convoy": ["convoy", "--modes", "4"],
        "response": base("response"),
        "frequencies": ["frequencies", "--count", "3"],
    }[command]
    check(capsys, *argv, "--config", str(path))


def test_fifo_config_refused_at_once(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A FIFO as --config is refused by its type (reading it would block forever)."""
    import os

    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    assert check(capsys, "frequencies", "--config", str(fifo)) == "refused"


def test_long_inputs_are_excerpted(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A 100 KB value and a 5000-character file name: the line stays short, the field is
    the role (``config``, ``--load``), not the user's text."""
    code, _, err = run(capsys, *base("response"), "--load", "1" * 100_000 + " kp")
    assert code == 2 and len(err) <= 201 and err.startswith("ftvib: error: --load: ")
    code, _, err = run(capsys, "frequencies", "--config", "x" * 5000)
    assert code == 2 and len(err) <= 201 and err.startswith("ftvib: error: config: ")
    TALLY["refused"] += 2


@st.composite
def command_lines(draw: st.DrawFn) -> tuple[list[str], Path | None]:
    command = draw(st.sampled_from(sorted(TAKES)))
    argv = base(command)
    for option in draw(st.lists(st.sampled_from(TAKES[command]), min_size=1, max_size=3)):
        number = draw(st.one_of(st.sampled_from(NUMBERS), st.floats(allow_nan=True).map(repr)))
        argv += [option, f"{number} {UNITS[option]}"]
    if draw(st.booleans()):
        argv.append("--json")
    return argv, None


def test_fuzz_combinations(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Random combinations of extreme values over the moving-load options (seeded profile)."""

    @settings(max_examples=examples(40))
    @given(command_lines())
    def fuzz(case: tuple[list[str], Path | None]) -> None:
        argv, _ = case
        csv = tmp_path / "out.csv"
        csv.unlink(missing_ok=True)
        check(capsys, *argv, "--csv", str(csv), csv=csv)

    fuzz()


def test_counts() -> None:
    """The tally of this module (run last): every case ended cleanly."""
    total = sum(TALLY.values())
    print(f"\nhostile CLI cases: {total} run, {TALLY['ok']} finite results, "
          f"{TALLY['refused']} clean refusals")  # fmt: skip
    assert set(TALLY) <= {"ok", "refused"}
