"""Unit tests of the basic CLI commands: ``config`` and ``cache``.

Coverage: ``config --show`` prints TOML that reads back as the paper's bridge; ``config
--check`` prints the beam in SI and technical units (text and JSON); ``cache path`` and
``cache clear`` act on ``FTVIB_CACHE_DIR``, delete only a folder with ftvib's marker and
refuse ``/``, the home folder and any folder without the marker (a git repository); bad input
files give exit status 2, exactly one line on stderr, no traceback and nothing on stdout,
both in-process (``ftvib.cli.main.main``) and as a subprocess (``python -m ftvib``).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from cli_tools import run

import ftvib.cli.cache as cache_command
from ftvib.cache import MARKER_NAME, entry_path, write_entry
from ftvib.input.config import default_config_text, load_config
from ftvib.model.beam import paper_beam


def run_subprocess(
    *argv: str, cwd: Path, env: dict[str, str] | None = None
) -> tuple[int, str, str]:
    proc = subprocess.run(
        [sys.executable, "-m", "ftvib", *argv],
        cwd=cwd,
        env={**os.environ, **(env or {})},
        capture_output=True,
        text=True,
        timeout=120,
    )
    return proc.returncode, proc.stdout, proc.stderr


# ---------------------------------------------------------------- config


def test_config_show_prints_default(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "config", "--show")
    assert (code, err) == (0, "")
    assert out == default_config_text()


def test_config_show_to_file_reproduces_beam(tmp_path: Path) -> None:
    code, out, err = run_subprocess("config", "--show", cwd=tmp_path)
    assert (code, err) == (0, "")
    path = tmp_path / "my.toml"
    path.write_text(out, encoding="utf-8")
    assert load_config(path).beam == paper_beam()
    code, out, err = run_subprocess("config", "--check", str(path), cwd=tmp_path)
    assert (code, err) == (0, "")
    assert "ok: " in out


def test_config_check_text(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    path = tmp_path / "b.toml"
    path.write_text(default_config_text(), encoding="utf-8")
    code, out, err = run(capsys, "config", "--check", str(path))
    assert (code, err) == (0, "")
    rows = {line.split()[0]: line for line in out.splitlines() if line.strip()}
    assert "2.1e+10 kp/m^2" in rows["E"] and "Pa" in rows["E"]
    assert "2512 kp*s^2/m^2" in rows["m"] and "24634.3048 kg/m" in rows["m"]
    assert "1476.6 kp*s^2" in rows["ThetaM"]


def test_config_check_json(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    path = tmp_path / "b.toml"
    path.write_text(default_config_text(), encoding="utf-8")
    code, out, err = run(capsys, "config", "--check", str(path), "--json")
    assert (code, err) == (0, "")
    data = json.loads(out)
    assert data["beam_si"] == paper_beam().as_dict()
    assert list(data["beam_si"]) == list(paper_beam().as_dict())  # insertion order kept
    assert data["beam_technical"]["E"] == {"value": 2.1e10, "unit": "kp/m^2"}


def test_config_needs_an_action(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "config")
    assert code == 2 and out == "" and len(err.splitlines()) == 1


# ---------------------------------------------------------------- cache


def test_cache_path(capsys: pytest.CaptureFixture[str], ftvib_cache_dir: Path) -> None:
    code, out, err = run(capsys, "cache", "path")
    assert (code, out, err) == (0, f"{ftvib_cache_dir}\n", "")


def make_cache(root: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Point ``FTVIB_CACHE_DIR`` at ``root`` and let ftvib make a cache there: its marker
    and one entry (a file and its digest)."""
    monkeypatch.setenv("FTVIB_CACHE_DIR", str(root))
    write_entry(entry_path("kernels", "a.py"), b"x = 1\n")
    assert (root / MARKER_NAME).is_file()


def test_cache_clear(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A cache ftvib made (with its marker) is deleted whole; a second clear finds nothing."""
    root = tmp_path / "cache"
    make_cache(root, monkeypatch)
    code, out, err = run(capsys, "cache", "clear")
    assert (code, err) == (0, "")
    assert out == f"removed 3 files from {root}\n"  # the entry, its digest, the marker
    assert not root.exists()
    code, out, err = run(capsys, "cache", "clear")
    assert code == 0 and out.startswith("removed 0 files") and "did not exist" in out


def test_cache_clear_subprocess(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The same as a real command line."""
    root = tmp_path / "cache"
    make_cache(root, monkeypatch)
    code, out, err = run_subprocess(
        "cache", "clear", cwd=tmp_path, env={"FTVIB_CACHE_DIR": str(root)}
    )
    assert (code, err) == (0, "")
    assert "removed 3 files from" in out and not root.exists()


@pytest.mark.parametrize("kind", ["git-repository", "old-cache-layout", "bad-marker"])
def test_cache_clear_refuses_a_folder_without_the_marker(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch, kind: str
) -> None:
    """Regression: ``FTVIB_CACHE_DIR=<a git repository> ftvib cache clear`` deleted the
    repository.  A folder without ftvib's marker -- any folder, a cache of an older ftvib
    (the same layout, no marker), or a marker of another format -- is refused, untouched."""
    root = tmp_path / "folder"
    root.mkdir(mode=0o700)
    if kind == "git-repository":
        if shutil.which("git"):
            subprocess.run(["git", "-C", str(root), "init", "-q"], check=True)
        else:  # the same tree git would make
            (root / ".git" / "objects").mkdir(parents=True)
            (root / ".git" / "HEAD").write_text("ref: refs/heads/main\n")
    elif kind == "old-cache-layout":
        (root / "kernels").mkdir()
        (root / "kernels" / "a.py").write_text("x = 1\n")
    else:
        (root / MARKER_NAME).write_text("Signature: 8a477f597d28d172789f06886806bc55\n")
    before = sorted(str(p) for p in root.rglob("*"))
    monkeypatch.setenv("FTVIB_CACHE_DIR", str(root))
    code, out, err = run(capsys, "cache", "clear")
    assert code == 2 and out == ""
    assert err == (
        f"ftvib: error: FTVIB_CACHE_DIR: {root} is not an ftvib cache "
        f"(no marker {MARKER_NAME} with a known format); not deleted\n"
    )
    assert sorted(str(p) for p in root.rglob("*")) == before


@pytest.mark.parametrize("where", ["/", "home"])
def test_cache_clear_refuses_root_and_home(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch, where: str
) -> None:
    def must_not_delete() -> int:
        raise AssertionError("clear_cache called on a dangerous folder")

    # Never let a regression of the guard delete / or the home folder for real.
    monkeypatch.setattr(cache_command, "clear_cache", must_not_delete)
    target = "/" if where == "/" else str(Path.home())
    monkeypatch.setenv("FTVIB_CACHE_DIR", target)
    code, out, err = run(capsys, "cache", "clear")
    assert code == 2 and out == ""
    assert err.startswith("ftvib: error: FTVIB_CACHE_DIR: refusing")
    assert Path(target).exists()


# ---------------------------------------------------------------- bad input files

BAD_FILES: dict[str, bytes] = {
    "malformed": b"[beam\nspan = 1\n",
    "empty": b"",
    "binary": b"\x00\x01\x02\x03",
    "latin1": b'[beam]\nspan = "50 \xe9"\n',
    "bare-number": default_config_text().replace('"50 m"', "50").encode(),
    "wrong-dimension": default_config_text().replace('"50 m"', '"50 s"').encode(),
    "unknown-key": default_config_text().replace("[report]", "[report]\nauthor = 'x'").encode(),
    "negative": default_config_text().replace('"0.88 m^6"', '"-0.88 m^6"').encode(),
}
EXPECTED_FIELD = {
    "malformed": "config",
    "empty": "config",
    "binary": "config",
    "latin1": "config",
    "bare-number": "beam.span",
    "wrong-dimension": "beam.span",
    "unknown-key": "report.author",
    "negative": "beam.CM",
}


def check_one_line_error(code: int, out: str, err: str, field: str) -> None:
    assert code == 2
    assert out == ""
    assert len(err.splitlines()) == 1, err
    assert err.endswith("\n")
    assert "Traceback" not in err
    assert err.startswith(f"ftvib: error: {field}: "), err


@pytest.mark.parametrize("kind", sorted(BAD_FILES))
def test_bad_file_in_process(capsys: pytest.CaptureFixture[str], tmp_path: Path, kind: str) -> None:
    path = tmp_path / f"{kind}.toml"
    path.write_bytes(BAD_FILES[kind])
    check_one_line_error(*run(capsys, "config", "--check", str(path)), EXPECTED_FIELD[kind])


@pytest.mark.parametrize("kind", ["malformed", "binary", "bare-number", "negative"])
def test_bad_file_subprocess(tmp_path: Path, kind: str) -> None:
    path = tmp_path / f"{kind}.toml"
    path.write_bytes(BAD_FILES[kind])
    result = run_subprocess("config", "--check", str(path), cwd=tmp_path)
    check_one_line_error(*result, EXPECTED_FIELD[kind])


def test_missing_file_subprocess(tmp_path: Path) -> None:
    result = run_subprocess("config", "--check", str(tmp_path / "nope.toml"), cwd=tmp_path)
    check_one_line_error(*result, "config")


def test_unknown_option_subprocess(tmp_path: Path) -> None:
    code, out, err = run_subprocess("config", "--frobnicate", cwd=tmp_path)
    assert code == 2 and out == "" and len(err.splitlines()) == 1 and "Traceback" not in err
