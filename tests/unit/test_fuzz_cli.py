"""Hostile input to every CLI command and option: a valid result or one clean error line.

The contract (:mod:`ftvib.cli.main`): exit status 0 with a result, or exit status 2 with exactly
one line on stderr, ``ftvib: error: <field>: <problem>``, nothing on stdout and no
traceback; never a warning, never a traceback, never another status.

* :func:`test_every_option_with_hostile_values` (deterministic): every option of every
  registered command, read from the parser itself (so new commands and options are covered
  without editing this file), with each of a fixed list of hostile values: non-finite and
  absurd numbers, zero and negative sizes, wrong dimensions, unknown units and names,
  empty and very long strings, control characters, missing, binary, empty, foreign and
  non-UTF-8 files, directories, a NUL character.
* :func:`test_fuzz_command_lines` (hypothesis, fixed seed, bounded): random combinations
  of options and values per command, plus stray tokens.
* a few subprocess runs of ``python -m ftvib`` (the real entry point, real argv bytes).

Everything runs in-process through :func:`ftvib.cli.main.main` in a scratch folder, with the
session-wide kernel cache (``cache clear`` gets a private cache).  Runtime is bounded: the
valid values are small (a few modes, counts and steps); the 8x8 determinant gets a small
``--count``/``--digits``; ``report`` is fuzzed through its argument errors only (a valid
run builds the whole report).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
from cli_tools import run_captured
from hypothesis import given, settings
from hypothesis import strategies as st
from physical import examples

from ftvib.cli.main import build_parser
from ftvib.input.config import default_config_text

#: A cheap valid invocation of each command (fuzzed options are appended: the last wins).
BASE: dict[str, list[str]] = {
    "derive": [],
    "config": ["--show"],
    "cache": ["path"],
    "frequencies": ["--count", "2", "--digits", "12"],
    "sweep": ["--parameter", "Jd", "--steps", "3"],
    "response": ["--load", "1500 kp", "--eccentricity", "1 m", "--speed", "20 m/s", "--modes", "4"],
    "speed-sweep": [
        "--load", "1500 kp", "--eccentricity", "1 m", "--from", "10 m/s", "--to", "30 m/s",
        "--steps", "3", "--modes", "4",
    ],
    "table1": ["--modes", "2"],
    "audit": [],
    "report": [],
}  # fmt: skip

#: Commands whose valid runs are too slow to repeat (only argument errors are fuzzed).
ARGUMENT_ERRORS_ONLY = {"report", "audit"}

NUMBERS = [
    "0", "-0", "1", "2", "3", "-1", "2.5", "1e3", "1e308", "-1e-300", "nan", "inf", "-inf",
    "1e999", "0x10", "1_0", " 2 ", "", "99999999999999999999999", "\u0663", "\uff13",
]  # fmt: skip
QUANTITIES = [
    "20 m/s", "1500 kp", "1 m", "25 m", "2 s", "0.5 m^4", "2000 kp*s^2/m^2", "1e308 m",
    "1e-300 m", "1e-320 m", "-5 m/s", "0 m/s", "1e-3 m/s", "1e11 m/s", "1e9 s", "nan m",
    "inf kp", "-inf m", "5", "5 furlong", "5 m m", "20 \u00b5m", "1 kg*m", "(1 m)",
    "1 m/s**2", "3 m^-4", "1 m**(10**10**10)", "1 pi*m", "1 m%", "1e400 m", "2*3 m",
    "50 m / 2", "1 m\n/s", "\u221e m", "1,5 m",
]  # fmt: skip
NAMES = [
    "span", "E", "G", "Jy", "Jz", "Jd", "CM", "zM", "m", "ThetaM", "jz", "nope", "", "CS",
    "CM ", "closed-form", "determinant", "path", "clear", "lateral",
]  # fmt: skip
STRINGS = ["x" * 5000, "1" * 300 + " m", "\t", "\x1b[31mred", "a\nb", "\u2028", "\ud800", "--"]


@pytest.fixture(scope="module")
def scratch(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """A scratch working folder holding hostile input files; the cwd during the module."""
    root = tmp_path_factory.mktemp("fuzz-cli")
    text = default_config_text()
    files = {
        "valid.toml": text.encode(),
        "empty.toml": b"",
        "binary.toml": bytes(range(256)),
        "latin1.toml": text.replace("50 m", "50 \u00e9").encode("latin-1"),
        "bom.toml": b"\xef\xbb\xbf" + text.encode(),
        "huge-span.toml": text.replace('"50 m"', '"1e300 m"').encode(),
        "tiny-span.toml": text.replace('"50 m"', '"1e-300 m"').encode(),
        "zero-cm.toml": text.replace('"0.88 m^6"', '"0 m^6"').encode(),
        "zero-zm.toml": text.replace('"1.376 m"', '"0 m"').encode(),
        "nan.toml": text.replace('"0.277 m^4"', '"nan m^4"').encode(),
        "bare.toml": text.replace('"50 m"', "50").encode(),
        "dimension.toml": text.replace('"50 m"', '"50 s"').encode(),
        "unknown-key.toml": (text + "\n[beam2]\nx = 1\n").encode(),
        "foreign.toml": b'[tool.poetry]\nname = "x"\n',
        "json.toml": b'{"beam": {"span": "50 m"}}',
        "long-title.toml": text.replace("title = ", 'title = "' + "t" * 500 + '"\n#').encode(),
        "control-title.toml": text.replace("title = ", 'title = "a\\u0007b"\n#').encode(),
    }
    for name, data in files.items():
        (root / name).write_bytes(data)
    (root / "folder").mkdir()
    (root / "big.toml").write_bytes(b"#" * 1_100_000)
    old = Path.cwd()
    os.chdir(root)
    try:
        yield root
    finally:
        os.chdir(old)


PATHS = [
    "valid.toml", "empty.toml", "binary.toml", "latin1.toml", "bom.toml", "huge-span.toml",
    "tiny-span.toml", "zero-cm.toml", "zero-zm.toml", "nan.toml", "bare.toml",
    "dimension.toml", "unknown-key.toml", "foreign.toml", "json.toml", "long-title.toml",
    "folder", "big.toml", "missing.toml", "/dev/null", "a\nb.toml", "a\x00b", "/" + "d" * 300,
    "out/new.csv", "folder/out.csv", "valid.toml/x.csv", "/proc/nope/x.csv",
]  # fmt: skip

HOSTILE = NUMBERS + QUANTITIES + NAMES + STRINGS + PATHS

#: Values that are often valid, so that random combinations also reach the computations.
PLAUSIBLE = [
    "1", "2", "3", "20 m/s", "1500 kp", "1 m", "-0.5 m", "25 m", "2 s", "0.5 m^4",
    "1.2 m^6", "3000 kp*s^2/m^2", "Jz", "CM", "m", "zM", "CS", "closed-form", "valid.toml",
    "zero-zm.toml", "bom.toml", "out.csv", "path",
]  # fmt: skip

#: One value of each class, for the exhaustive per-option test.
SAMPLE = [
    "nan", "-inf", "-1", "0", "1e308", "99999999999999999999999", "\u0663", "", "x" * 5000,
    "a\nb", "\ud800", "\x1b[31mred", "1e-320 m", "1 m**(10**10**10)", "5 furlong", "5 s",
    "20 m/s", "nope", "binary.toml", "latin1.toml", "huge-span.toml", "folder", "a\x00b",
    "missing.toml", "/proc/nope/x.csv", "--",
]  # fmt: skip


def options() -> dict[str, list[argparse.Action]]:
    """Every command's actions (without help), from the real parser."""
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return {
        name: [a for a in p._actions if not isinstance(a, argparse._HelpAction)]
        for name, p in sub.choices.items()
    }


OPTIONS = options()


def run(argv: list[str], cache: Path | None = None) -> tuple[int, str, str, list]:
    """``main(argv)`` in-process: exit status, stdout, stderr, warnings raised."""
    code, out, err, caught = run_captured(argv, cache)
    ours = [w for w in caught if issubclass(w.category, (RuntimeWarning, UserWarning))]
    return code, out, err, ours


def check(argv: list[str], tmp_cache: Path) -> int:
    """Run ``argv`` and assert the two allowed outcomes; return the exit status."""
    cache = tmp_cache if argv[:1] == ["cache"] else None
    code, out, err, caught = run(argv, cache)
    assert "Traceback" not in err, (argv, err)
    assert not caught, (argv, [str(w.message) for w in caught])
    if code == 0:
        assert "ftvib: error" not in err, (argv, err)
        return code
    assert code == 2, (argv, code, err)
    assert out == "", (argv, out[:300])
    assert err.endswith("\n") and len(err.splitlines()) == 1, (argv, err)
    assert err.startswith("ftvib: error: "), (argv, err)
    return code


def cheap(command: str, argv: list[str]) -> list[str]:
    """Keep a valid run cheap: a small determinant, no full report."""
    if command == "frequencies" and "determinant" in argv:
        argv = argv + ["--count", "2", "--digits", "12"]
    if command in ARGUMENT_ERRORS_ONLY:
        argv = argv + ["--no-such-option"]
    return argv


CASES = [
    (command, action.option_strings[0] if action.option_strings else None, value)
    for command, actions in OPTIONS.items()
    for action in actions
    if action.nargs != 0
    for value in SAMPLE
]


@pytest.mark.parametrize(("command", "option", "value"), CASES)
def test_every_option_with_hostile_values(
    command: str, option: str | None, value: str, scratch: Path, tmp_path: Path
) -> None:
    argv = [command, *BASE.get(command, [])]
    argv += [option, value] if option else [value]
    check(cheap(command, argv), tmp_path / "cache")


@pytest.mark.parametrize("command", sorted(OPTIONS))
def test_help_and_flags(command: str, scratch: Path, tmp_path: Path) -> None:
    assert check([command, "--help"], tmp_path) == 0
    flags = [a.option_strings[0] for a in OPTIONS[command] if a.nargs == 0]
    for flag in flags:
        check(cheap(command, [command, *BASE.get(command, []), flag]), tmp_path / "cache")


@st.composite
def command_lines(draw: st.DrawFn, command: str) -> list[str]:
    argv = [command, *BASE.get(command, [])]
    actions = OPTIONS[command]
    for action in draw(st.lists(st.sampled_from(actions), max_size=4)) if actions else []:
        if action.nargs == 0:
            argv.append(action.option_strings[0])
            continue
        value = draw(
            st.one_of(st.sampled_from(PLAUSIBLE), st.sampled_from(HOSTILE), st.text(max_size=30))
        )
        argv += [action.option_strings[0], value] if action.option_strings else [value]
    if draw(st.integers(0, 4)) == 0:  # now and then a stray token
        argv.insert(draw(st.integers(1, len(argv))), draw(st.text(max_size=12)))
    return cheap(command, argv)


@pytest.mark.parametrize("command", sorted(OPTIONS))
def test_fuzz_command_lines(command: str, scratch: Path, tmp_path_factory) -> None:  # noqa: ANN001
    cache = tmp_path_factory.mktemp("fuzz-cache")

    @settings(max_examples=examples(30))
    @given(command_lines(command))
    def fuzz(argv: list[str]) -> None:
        check(argv, cache)

    fuzz()


def test_fuzz_top_level(scratch: Path, tmp_path: Path) -> None:
    @settings(max_examples=examples(40))
    @given(st.lists(st.one_of(st.sampled_from(HOSTILE + sorted(OPTIONS)), st.text()), max_size=4))
    def fuzz(argv: list[str]) -> None:
        if argv and argv[0] in ("report", "audit"):
            argv = argv + ["--no-such-option"]
        if argv and argv[0] == "frequencies":
            argv = argv + ["--count", "2"]
        check(argv, tmp_path)

    fuzz()


# ------------------------------------------------------------------ the real entry point


def subprocess_run(args: list[str | bytes], cwd: Path) -> tuple[int, str, str]:
    result = subprocess.run(
        [sys.executable, "-m", "ftvib", *args], capture_output=True, cwd=cwd, env=os.environ
    )
    return result.returncode, result.stdout.decode(), result.stderr.decode(errors="replace")


@pytest.mark.parametrize(
    "args",
    [
        ["frequencies", "--config", "huge-span.toml"],
        ["response", "--load", "1500 kp", "--eccentricity", "1 m", "--speed", "nan m/s"],
        ["sweep", "--parameter", "a\nb"],
        ["config", "--check", b"\xff\xfe.toml"],
        ["frequencies", "--count", "\u0663", "--config", "binary.toml"],
    ],
    ids=["huge-span", "nan-speed", "newline", "undecodable-argv", "binary-file"],
)
def test_subprocess_errors_are_one_line(args: list, scratch: Path) -> None:
    code, out, err = subprocess_run(args, scratch)
    assert code == 2 and out == "", err
    assert (
        len(err.splitlines()) == 1 and err.startswith("ftvib: error: ") and "Traceback" not in err
    )


def test_subprocess_valid_run(scratch: Path) -> None:
    code, out, err = subprocess_run(["frequencies", "--count", "2", "--json"], scratch)
    assert code == 0 and out.startswith("{") and "Traceback" not in err


EARLY_BAD_FILES = [
    "empty.toml", "binary.toml", "latin1.toml", "bare.toml", "dimension.toml", "nan.toml",
    "zero-cm.toml", "unknown-key.toml", "foreign.toml", "json.toml", "long-title.toml",
    "control-title.toml", "folder", "big.toml", "missing.toml", "/dev/null",
]  # fmt: skip


@pytest.mark.parametrize("command", sorted(ARGUMENT_ERRORS_ONLY & set(OPTIONS)))
@pytest.mark.parametrize("path", EARLY_BAD_FILES)
def test_slow_commands_refuse_bad_files_before_computing(
    command: str, path: str, scratch: Path, tmp_path: Path
) -> None:
    """``report`` and ``audit`` read and check the input first: a bad file costs nothing."""
    assert check([command, "--config", path], tmp_path) == 2


@pytest.mark.parametrize("formats", ["docx", "html,odt", ",", "PDF;rm"])
def test_report_refuses_bad_formats_before_computing(
    formats: str, scratch: Path, tmp_path: Path
) -> None:
    if "report" not in OPTIONS:
        pytest.skip("no report command registered")
    assert check(["report", "--format", formats], tmp_path) == 2
