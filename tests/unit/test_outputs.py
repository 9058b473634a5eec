"""Outputs are written atomically and the cache survives corrupted or foreign files.

Coverage:

* :func:`ftvib.cache.atomic_write_text` / ``_bytes``: a failure in the rename,
  in the middle of writing (an unencodable character), or an interrupt (Ctrl-C) leaves the
  previous file byte for byte and no temporary file; the new file has the usual mode;
* every CLI option that writes a file (``--csv`` of ``sweep``, ``response``,
  ``speed-sweep``): an interrupted or failing run leaves the previous output intact and
  exits with one line (status 2, or 130 for Ctrl-C);
* the derivation cache: a truncated, corrupted, foreign (another version's, or not JSON),
  non-UTF-8 file, a folder in its place, or a missing ready-marker is detected, rebuilt
  and reported on stderr; the rebuilt cache is read back silently;
* the kernel cache: a corrupt kernel, a foreign module with a consistent marker, a module
  that fails to import, a folder in place of a kernel or of its marker are detected,
  regenerated and reported; foreign files elsewhere in the folder are left alone.

The derivation-cache tests replace the 20 s SymPy derivation by a stand-in (the cache logic
is what is tested) and use a private cache folder.
"""

from __future__ import annotations

import dataclasses
import hashlib
import os
import stat
from collections.abc import Callable
from pathlib import Path

import pytest
import sympy as sp
from cli_tools import run_captured

from ftvib.cache import atomic_write_bytes, atomic_write_text
from ftvib.cache import files as store
from ftvib.cache.files import digest_line
from ftvib.codegen import cache as kcache
from ftvib.codegen import kernel, kernel_path
from ftvib.derivation import results
from ftvib.free.sine_modes import beam_args
from ftvib.model.beam import paper_beam

BEAM = beam_args(paper_beam())
OLD = "previous output\n"


def leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".tmp"))


# ------------------------------------------------------------------ atomic writes


def fail_replace(exc: BaseException) -> Callable[..., None]:
    def replace(src: str, dst: str) -> None:
        raise exc

    return replace


@pytest.mark.parametrize("writer", [atomic_write_text, atomic_write_bytes])
@pytest.mark.parametrize("exc", [OSError(28, "No space left on device"), KeyboardInterrupt()])
def test_failed_rename_keeps_previous_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, writer, exc: BaseException
) -> None:
    target = tmp_path / "out.csv"
    target.write_text(OLD)
    monkeypatch.setattr(store.os, "replace", fail_replace(exc))
    data = "new" if writer is atomic_write_text else b"new"
    with pytest.raises(type(exc)):
        writer(target, data)
    assert target.read_text() == OLD
    assert leftovers(tmp_path) == []


def test_failure_in_the_middle_of_writing_keeps_previous_file(tmp_path: Path) -> None:
    target = tmp_path / "out.csv"
    target.write_text(OLD)
    # 100 kB written, then a character UTF-8 cannot encode: the write fails half-way.
    with pytest.raises(UnicodeEncodeError):
        atomic_write_text(target, "x" * 100_000 + "\ud800")
    assert target.read_text() == OLD
    assert leftovers(tmp_path) == []


def test_new_file_has_the_usual_mode(tmp_path: Path) -> None:
    mask = os.umask(0o022)
    try:
        atomic_write_text(tmp_path / "a.txt", "a")
    finally:
        os.umask(mask)
    assert stat.S_IMODE((tmp_path / "a.txt").stat().st_mode) == 0o644


def run(argv: list[str]) -> tuple[int, str, str]:
    """Exit status, stdout and stderr of ``ftvib *argv`` in this process."""
    return run_captured(argv)[:3]


def run_cold(argv: list[str]) -> tuple[int, str, str]:
    """:func:`run` with the in-memory kernel table emptied before and after (cold kernels)."""
    kernel.cache_clear()
    try:
        return run(argv)
    finally:
        kernel.cache_clear()


CSV_COMMANDS = [
    ["sweep", "--parameter", "Jd", "--steps", "3"],
    ["response", "--load", "1500 kp", "--eccentricity", "1 m", "--speed", "20 m/s", "--modes", "4"],
    [
        "speed-sweep", "--load", "1500 kp", "--eccentricity", "1 m", "--from", "10 m/s",
        "--to", "30 m/s", "--steps", "3", "--modes", "4",
    ],
]  # fmt: skip


@pytest.mark.parametrize("argv", CSV_COMMANDS, ids=lambda a: a[0])
def test_csv_output_is_replaced_only_when_complete(
    argv: list[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    target = tmp_path / "out.csv"
    assert run(argv)[0] == 0  # warm the kernel cache (its files are written atomically too)
    target.write_text(OLD)
    real_replace = os.replace
    monkeypatch.setattr(store.os, "replace", fail_replace(OSError(28, "No space left on device")))
    code, out, err = run([*argv, "--csv", str(target)])
    assert code == 2 and out == "" and len(err.splitlines()) == 1
    assert err.startswith("ftvib: error: --csv: ") and "No space left" in err
    assert target.read_text() == OLD and leftovers(tmp_path) == []

    monkeypatch.setattr(store.os, "replace", fail_replace(KeyboardInterrupt()))
    code, out, err = run([*argv, "--csv", str(target)])
    assert code == 130 and err == "ftvib: interrupted\n"
    assert target.read_text() == OLD and leftovers(tmp_path) == []

    monkeypatch.setattr(store.os, "replace", real_replace)
    code, out, err = run([*argv, "--csv", str(target)])
    assert code == 0 and target.read_text() != OLD and leftovers(tmp_path) == []


# ------------------------------------------------------------------ derivation cache


@pytest.fixture
def private_derivation(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> list[int]:
    """A private cache folder and a stand-in for the ``energy`` step; returns a call counter."""
    monkeypatch.setenv("FTVIB_CACHE_DIR", str(tmp_path))
    calls: list[int] = []
    real = results.BY_NAME["energy"]

    def build() -> dict[str, object]:
        calls.append(1)
        return {name: sp.Symbol(f"s_{i}") for i, name in enumerate(real.outputs)}

    monkeypatch.setitem(results.BY_NAME, "energy", dataclasses.replace(real, build=build))
    return calls


def seal(path: Path, text: str) -> None:
    """Write ``text`` to the cache entry ``path`` with a matching digest sidecar."""
    path.write_text(text)
    path.with_name(path.name + ".sha256").write_text(digest_line(text.encode(), path.name))


def corrupt(kind: str, data: Path, ready: Path) -> None:
    if kind == "truncated":
        data.write_text(data.read_text()[:100])
    elif kind == "bit-flip":
        text = data.read_text()
        data.write_text(text[:50] + ("0" if text[50] != "0" else "1") + text[51:])
    elif kind == "no-marker":
        ready.unlink()
    elif kind == "not-json":
        seal(data, "definitely { not json")
    elif kind == "other-version":
        seal(data, '{"expr": {"U": "Symbol(\'x\')"}, "audit": [], "latex": {}}')  # results-1
    elif kind == "unknown-class":
        seal(data, data.read_text().replace('["Symbol","s_0",{}]', '["Symbol.mro",[]]'))
    elif kind == "old-digest-format":  # the bare hex digest of the earlier layout
        ready.write_text(hashlib.sha256(data.read_bytes()).hexdigest())
    elif kind == "binary":
        data.write_bytes(bytes(range(256)) * 4)
    elif kind == "folder":
        data.unlink()
        data.mkdir()
        (data / "inside").write_text("x")
    elif kind == "marker-folder":
        ready.unlink()
        ready.mkdir()


KINDS = [
    "truncated", "bit-flip", "no-marker", "not-json", "other-version", "unknown-class",
    "old-digest-format", "binary", "folder", "marker-folder",
]  # fmt: skip


@pytest.mark.parametrize("kind", KINDS)
def test_derivation_cache_survives_corruption(
    kind: str, private_derivation: list[int], capfd: pytest.CaptureFixture[str]
) -> None:
    """Regression (folder, marker-folder): a folder in place of the cached JSON or its
    digest raised IsADirectoryError with a traceback; now every kind of damage, and a tree
    naming a class outside the whitelist, is reported once and rebuilt."""
    data = results.step_path("energy")
    ready = data.with_name(data.name + ".sha256")
    results._read_or_derive("energy", None)  # write a valid cache
    assert data.is_file() and ready.is_file() and private_derivation == [1]
    capfd.readouterr()
    corrupt(kind, data, ready)
    results._read_or_derive("energy", None)
    err = capfd.readouterr().err
    assert "cached derivation" in err and "regenerating it" in err and len(err.splitlines()) == 1
    assert private_derivation == [1, 1]  # rebuilt once
    assert data.is_file() and ready.is_file()
    results._read_or_derive("energy", None)  # the rebuilt cache is read back, silently
    assert private_derivation == [1, 1] and capfd.readouterr().err == ""


def test_full_disk_while_caching_names_the_file(
    private_derivation: list[int], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A cache that cannot be written is an environment error: one line naming the file
    (the first write of a cold cache is the marker of the cache folder)."""
    monkeypatch.setattr(store.os, "replace", fail_replace(OSError(28, "No space left on device")))
    code, out, err = run_cold(["frequencies", "--count", "1"])
    assert code == 2 and out == "" and len(err.splitlines()) == 1
    assert err.startswith(f"ftvib: error: FTVIB_CACHE_DIR: {tmp_path}") and "No space left" in err


def test_foreign_files_in_the_derivation_folder_are_ignored(
    private_derivation: list[int], capfd: pytest.CaptureFixture[str]
) -> None:
    data = results.step_path("energy")
    results._read_or_derive("energy", None)
    (data.parent / "notes.txt").write_text("mine")
    (data.parent / ".stale.json.123.tmp").write_text("half")
    capfd.readouterr()
    results._read_or_derive("energy", None)
    assert private_derivation == [1] and capfd.readouterr().err == ""
    assert (data.parent / "notes.txt").read_text() == "mine"


# ------------------------------------------------------------------ kernel cache


def fresh_kernel(name: str) -> Callable:
    kernel.cache_clear()
    return kernel(name)


def check_amp_vertical(f: Callable) -> None:
    assert f(2.0, 3.0, BEAM) == pytest.approx(2 * 3.0 / (BEAM[8] * BEAM[0] * 2.0))


@pytest.mark.parametrize(
    "kind", ["foreign-consistent", "import-error", "system-exit", "folder", "marker-folder"]
)
def test_kernel_cache_survives_foreign_files(kind: str, capfd: pytest.CaptureFixture[str]) -> None:
    """Regression: a foreign module with a consistent ready-marker (no ``kernel`` in it)
    raised AttributeError, a folder in place of a kernel IsADirectoryError."""
    path = kernel_path("amp_vertical")
    kernel("amp_vertical")
    marker = path.with_name(path.name + ".sha256")
    if kind in ("foreign-consistent", "import-error", "system-exit"):
        text = {
            "foreign-consistent": '"""Some other module."""\nx = 1\n',
            "import-error": "import no_such_module_anywhere\n",
            "system-exit": "raise SystemExit(3)\n",
        }[kind]
        seal(path, text)
    elif kind == "folder":
        path.unlink()
        path.mkdir()
    else:
        marker.unlink()
        marker.mkdir()
    capfd.readouterr()
    check_amp_vertical(fresh_kernel("amp_vertical"))
    err = capfd.readouterr().err
    assert "amp_vertical" in err and "regenerating" in err
    assert path.is_file() and marker.is_file()
    check_amp_vertical(fresh_kernel("amp_vertical"))
    assert capfd.readouterr().err == ""  # regenerated once, then read back silently


def test_foreign_files_in_the_kernel_folder_are_left_alone(
    capfd: pytest.CaptureFixture[str],
) -> None:
    path = kernel_path("amp_vertical")
    kernel("amp_vertical")
    folder = path.parent
    foreign = {
        "README.txt": "not a kernel",
        "omega_k2_numpy_0123456789abcdef01234567.py": "raise SystemExit(1)\n",
        ".amp_vertical.py.42.tmp": "half a file",
    }
    for name, text in foreign.items():
        (folder / name).write_text(text)
    (folder / "subfolder").mkdir(exist_ok=True)
    capfd.readouterr()
    check_amp_vertical(fresh_kernel("amp_vertical"))
    fresh_kernel("omega_k2")
    assert capfd.readouterr().err == ""
    for name, text in foreign.items():
        assert (folder / name).read_text() == text
    assert kcache.kernel_path("omega_k2").name not in foreign


def test_speed_sweep_csv_has_no_nan(tmp_path: Path) -> None:
    """Regression: with e = 0 the amplification of v and theta (static value 0) was written
    as "nan" into the CSV; it is an empty cell."""
    target = tmp_path / "sweep.csv"
    argv = [
        "speed-sweep", "--load", "1500 kp", "--eccentricity", "0 m", "--from", "10 m/s",
        "--to", "30 m/s", "--steps", "3", "--modes", "4", "--csv", str(target),
    ]  # fmt: skip
    assert run(argv)[0] == 0
    text = target.read_text()
    assert "nan" not in text.lower()
    header, *rows = text.splitlines()
    column = header.split(",").index("amplification_v")
    assert all(row.split(",")[column] == "" for row in rows)


def test_cache_folder_that_is_a_file(
    private_derivation: list[int], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """FTVIB_CACHE_DIR naming a file: one line naming the variable and the path, exit
    status 2."""
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("FTVIB_CACHE_DIR", str(blocker))
    code, out, err = run_cold(["frequencies", "--count", "1"])
    assert code == 2 and out == "" and len(err.splitlines()) == 1
    assert err == f"ftvib: error: FTVIB_CACHE_DIR: {blocker} is not a folder\n"
    assert blocker.read_text() == "not a folder"
