"""The cache protocol, the checks of the cache folder, and the derivation's stored format.

Coverage:

* :func:`ftvib.cache.write_entry` / :func:`~ftvib.cache.read_entry`: an entry reads back;
  a missing one is None without a word; a truncated, corrupt, foreign or half-written one
  gives one ``regenerating it`` line and None; a path outside the cache is a bug;
* the cache folder: the root and sub-folders ftvib makes are mode 0700 and the root gets
  its marker; a root or sub-folder writable by group or others, owned by another user, or
  not a folder is refused (``CacheError``; on the command line exit 2 and one line naming
  ``FTVIB_CACHE_DIR`` or the default location) and nothing in it is read or executed;
* kernels: a planted kernel with a recomputed digest in a folder others can write does not
  run; a kernel file not made by ftvib (digest mismatch, or not naming its cache key) is
  regenerated without being executed;
* the derivation's JSON trees (:mod:`ftvib.derivation.exprjson`): every cached result
  round-trips exactly (``==`` and ``srepr``); a payload of Python text or an unknown class
  is rejected, never run, and the entry rebuilt;
* litter: temporaries of killed writers are removed by the next write into their folder,
  those of live writers kept (a real run after kill -9: ``test_cache_kill.py``).

Executed code is detected by a sentinel file the planted code would create.
"""

from __future__ import annotations

import dataclasses
import json
import os
import stat
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
import sympy as sp

from ftvib.cache import (
    MARKER_NAME,
    CacheError,
    cache_folder,
    entry_path,
    read_entry,
    remove_stale_temporaries,
    write_entry,
)
from ftvib.cache import root as cache_root_module
from ftvib.cli.main import error_line, main
from ftvib.codegen import kernel, kernel_path
from ftvib.derivation import exprjson, results
from ftvib.free.sine_modes import beam_args
from ftvib.model.beam import paper_beam

BEAM = beam_args(paper_beam())

PLANTED = """\"\"\"Planted. Cache key: {stem}\"\"\"
import pathlib
pathlib.Path({sentinel!r}).write_text("ran")


def kernel(*args):
    return 0.0
"""


@pytest.fixture
def private_cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    """``FTVIB_CACHE_DIR`` at a folder that does not exist yet; the kernel memo is reset."""
    root = tmp_path / "cache"
    monkeypatch.setenv("FTVIB_CACHE_DIR", str(root))
    kernel.cache_clear()
    yield root
    kernel.cache_clear()


def run(argv: list[str], capfd: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    capfd.readouterr()
    code = main(argv)
    out, err = capfd.readouterr()
    return code, out, err


def temporaries(root: Path) -> list[str]:
    return sorted(p.name for p in root.rglob("*.tmp"))


# ------------------------------------------------------------------ the protocol


def test_entry_round_trip_and_damage(
    private_cache: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    """An entry reads back as written; a missing one is None silently; a damaged one is
    reported once (``regenerating it``) and None, so the caller rebuilds it."""
    path = entry_path("things", "a.bin")
    assert read_entry(path, "thing", bytes) is None
    assert capfd.readouterr().err == ""
    assert write_entry(path, b"payload")
    assert read_entry(path, "thing", bytes) == b"payload"
    assert capfd.readouterr().err == ""
    side = path.with_name("a.bin.sha256")
    assert side.read_text().split() == [
        "239f59ed55e737c77147cf55ad0c1b030b6d7ee748a7426952f9b852d5a935e5",
        "a.bin",
    ]  # sha256sum's format (SHA-256 of b"payload")
    for damage in (b"payloaX", b"pay", b""):
        path.write_bytes(damage)
        assert read_entry(path, "thing", bytes) is None
        err = capfd.readouterr().err
        assert (
            err
            == "ftvib: cached thing a.bin was corrupt (its SHA-256 does not match); regenerating it\n"
        )
    side.unlink()
    assert read_entry(path, "thing", bytes) is None
    assert "incomplete or unreadable; regenerating it" in capfd.readouterr().err
    write_entry(path, b"payload")
    assert read_entry(path, "thing", lambda data: None) is None  # the caller rejects it
    assert "was foreign or failed to load; regenerating it" in capfd.readouterr().err


def test_entry_outside_the_cache_is_a_bug(private_cache: Path, tmp_path: Path) -> None:
    """Only paths inside the cache folder go through the protocol."""
    with pytest.raises(ValueError, match="not in the cache folder"):
        write_entry(tmp_path / "elsewhere" / "a.bin", b"x")


# ------------------------------------------------------------------ the cache folder


def test_new_folders_are_private_and_marked(private_cache: Path) -> None:
    """The root and each sub-folder ftvib makes are mode 0700, whatever the umask; the
    root gets the marker with the format version."""
    mask = os.umask(0o000)
    try:
        write_entry(entry_path("figures", "ab", "x.svg"), b"<svg/>")
    finally:
        os.umask(mask)
    for folder in (private_cache, private_cache / "figures", private_cache / "figures" / "ab"):
        assert stat.S_IMODE(folder.stat().st_mode) == 0o700, folder
    marker = (private_cache / MARKER_NAME).read_text()
    assert marker.startswith("Signature: 8a477f597d28d172789f06886806bc55\n")
    assert "# ftvib-cache-format: 1\n" in marker


def test_an_existing_folder_with_content_is_not_marked(private_cache: Path) -> None:
    """A non-empty folder ftvib did not make is used but not marked (so never cleared)."""
    private_cache.mkdir(mode=0o700)
    (private_cache / "notes.txt").write_text("mine")
    write_entry(entry_path("kernels", "a.py"), b"x = 1\n")
    assert not (private_cache / MARKER_NAME).exists()


@pytest.mark.parametrize("level", ["root", "sub-folder"])
@pytest.mark.parametrize("mode", [0o777, 0o770, 0o702])
def test_folder_writable_by_others_is_refused(
    private_cache: Path, capfd: pytest.CaptureFixture[str], level: str, mode: int
) -> None:
    """A cache folder group or others can write: exit 2, one line naming FTVIB_CACHE_DIR,
    the folder and its mode; the planted kernel in it (digest recomputed, so it would pass
    every other check) does not run."""
    sentinel = private_cache.parent / "sentinel"
    path = kernel_path("omega_k2")
    write_entry(path, PLANTED.format(stem=path.stem, sentinel=str(sentinel)).encode())
    folder = private_cache if level == "root" else path.parent
    folder.chmod(mode)
    code, out, err = run(["frequencies", "--count", "1"], capfd)
    assert code == 2 and out == ""
    assert err == error_line(  # the line is cut at 200 characters for a long path
        f"FTVIB_CACHE_DIR: {folder} is writable by group or others "
        f"(mode {mode:04o}); refusing to use it (chmod go-w {folder})"
    )
    assert not sentinel.exists()
    with pytest.raises(CacheError):
        kernel("omega_k2")
    assert not sentinel.exists()


def test_folder_of_another_user_is_refused(
    private_cache: Path, capfd: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """A cache sub-folder owned by another user is refused, even with mode 0700.  As root
    (CI) the folder is really given to another uid; otherwise ftvib is made to believe it
    runs as another user."""
    sentinel = private_cache.parent / "sentinel"
    path = kernel_path("omega_k2")
    write_entry(path, PLANTED.format(stem=path.stem, sentinel=str(sentinel)).encode())
    if os.geteuid() == 0:
        os.chown(path.parent, 54321, -1)
        owner = 54321
    else:
        owner = os.geteuid()
        monkeypatch.setattr(cache_root_module.os, "geteuid", lambda: owner + 1)
    code, out, err = run(["frequencies", "--count", "1"], capfd)
    assert code == 2 and out == "" and len(err.splitlines()) == 1
    assert err.startswith(f"ftvib: error: FTVIB_CACHE_DIR: {path.parent} is owned by another")
    assert f"uid {owner}" in err and not sentinel.exists()


def test_default_location_is_named_when_unset(
    tmp_path: Path, capfd: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """Without FTVIB_CACHE_DIR the message names the resolved default folder."""
    monkeypatch.delenv("FTVIB_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    root = tmp_path / "xdg" / "ftvib"
    root.mkdir(parents=True)
    root.chmod(0o777)
    kernel.cache_clear()
    try:
        code, out, err = run(["frequencies", "--count", "1"], capfd)
    finally:
        kernel.cache_clear()
    assert code == 2 and out == ""
    assert err == error_line(  # the line is cut at 200 characters for a long path
        f"{root}: {root} is writable by group or others "
        f"(mode 0777); refusing to use it (chmod go-w {root})"
    )


def test_cache_folder_checks_each_level(private_cache: Path) -> None:
    """Reading never creates folders; a file in place of a sub-folder is refused."""
    assert cache_folder("kernels", create=False) is None and not private_cache.exists()
    cache_folder(create=True)
    (private_cache / "kernels").write_text("not a folder")
    with pytest.raises(CacheError, match="is not a folder"):
        cache_folder("kernels", create=False)


# ------------------------------------------------------------------ kernels


@pytest.mark.parametrize("kind", ["digest-mismatch", "no-digest", "not-naming-its-key"])
def test_kernel_not_made_by_ftvib_is_regenerated_not_run(
    kind: str, capfd: pytest.CaptureFixture[str], tmp_path: Path, private_cache: Path
) -> None:
    """A kernel file whose digest does not match (or is missing), or that does not name
    its own cache key although its digest matches, is regenerated without being executed.

    In a private cache: the session cache is shared by the xdist workers, and another
    worker may read or replace the planted file meanwhile."""
    path = kernel_path("amp_vertical")
    kernel("amp_vertical")  # a valid cached kernel, made here
    sentinel = tmp_path / "sentinel"
    stem = path.stem if kind != "not-naming-its-key" else "something_else"
    text = PLANTED.format(stem=stem, sentinel=str(sentinel))
    if kind == "not-naming-its-key":
        write_entry(path, text.encode())
    else:
        path.write_text(text)
        if kind == "no-digest":
            path.with_name(path.name + ".sha256").unlink()
    capfd.readouterr()
    kernel.cache_clear()
    f = kernel("amp_vertical")
    err = capfd.readouterr().err
    assert f"ftvib: cached kernel {path.name} was" in err and "regenerating it" in err
    assert not sentinel.exists()
    assert f(2.0, 3.0, BEAM) == pytest.approx(2 * 3.0 / (BEAM[8] * BEAM[0] * 2.0))  # the real one
    assert "Generated by ftvib.codegen" in path.read_text()


# ------------------------------------------------------------------ derivation format


def test_every_cached_result_round_trips_exactly() -> None:
    """Each derived object comes back from its JSON tree with the same structure, and each
    step's entry (objects and the equation audit) from its text."""
    derived = results.load()
    for name, obj in derived.expr.items():
        text = json.dumps(exprjson.encode(obj))
        back = exprjson.decode(json.loads(text))
        assert back == obj, name
        assert sp.srepr(back) == sp.srepr(obj), name
    for step in results.STEPS:
        values = results.load_step(step.name)
        whole = results.step_from_json(step.name, results.step_to_json(step.name, values).encode())
        assert whole is not None and set(whole) == set(step.outputs), step.name
        for out, obj in values.items():
            same = (
                whole[out] == obj if out in results.PLAIN else sp.srepr(whole[out]) == sp.srepr(obj)
            )
            assert same, out


@pytest.mark.parametrize(
    "obj",
    [
        sp.Float("0.1", 30),
        sp.Float(1e-300),
        sp.Float(-2.5),
        sp.Rational(-7, 3),
        sp.Integer(2) ** 200,
        sp.Symbol("k", integer=True, positive=True),
        sp.Function("f", real=True)(sp.Symbol("x")),
        sp.Eq(sp.sin(sp.pi * sp.Symbol("x")), sp.S.Half),
        (sp.ImmutableMatrix([[1, sp.I], [sp.oo, sp.E]]), sp.true),
    ],
    ids=repr,
)
def test_objects_beyond_the_derivation_round_trip(obj: object) -> None:
    """Floats keep their exact binary value and precision; assumptions, singletons,
    matrices and tuples come back as they were."""
    back = exprjson.decode(json.loads(json.dumps(exprjson.encode(obj))))
    assert sp.srepr(back) == sp.srepr(obj)


@pytest.mark.parametrize(
    "tree",
    [
        ["__import__('os').system('touch /tmp/ftvib-pwned')", []],
        ["eval", [["Integer", 1]]],
        ["Symbol", "x", {"__class__": True}],
        ["Symbol", "x", {"positive": 1}],
        ["Integer", True],
        ["Integer", "1"],
        ["Rational", 1, 0],
        ["Float", 0, "zz", 0, 1, 53],
        ["Matrix", 2, 2, [["Integer", 1]]],
        ["S", "__class__"],
        ["Add"],
        "Symbol('x')",
        [],
    ],
    ids=repr,
)
def test_trees_outside_the_format_are_rejected(tree: object) -> None:
    """Text, unknown classes and malformed fields are refused with ValueError."""
    with pytest.raises(ValueError):
        exprjson.decode(tree)


def test_python_payload_in_the_derivation_cache_is_not_run(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capfd: pytest.CaptureFixture[str]
) -> None:
    """A derivation entry holding Python text (digest recomputed) is rejected and rebuilt;
    the text is never evaluated (the earlier srepr/sympify format ran it)."""
    monkeypatch.setenv("FTVIB_CACHE_DIR", str(tmp_path / "cache"))
    sentinel = tmp_path / "sentinel"
    calls: list[int] = []
    real = results.BY_NAME["energy"]

    def build() -> dict[str, object]:
        calls.append(1)
        return {name: sp.Symbol(f"s_{i}") for i, name in enumerate(real.outputs)}

    monkeypatch.setitem(results.BY_NAME, "energy", dataclasses.replace(real, build=build))
    path = results.step_path("energy")
    results._read_or_derive("energy", None)
    payload = json.loads(path.read_text())
    code = f"__import__('pathlib').Path({str(sentinel)!r}).write_text('ran')"
    payload["values"]["U"] = [code, []]
    payload["values"]["T"] = code
    write_entry(path, json.dumps(payload).encode())
    capfd.readouterr()
    values = results._read_or_derive("energy", None)
    assert "cached derivation" in capfd.readouterr().err and calls == [1, 1]
    assert not sentinel.exists() and values["U"] == sp.Symbol("s_0")


def test_format_version_is_in_the_key(monkeypatch: pytest.MonkeyPatch) -> None:
    """A new tree format gives new derivation cache keys (old caches are rebuilt)."""
    key, steps = results.cache_key(), results.step_keys()
    monkeypatch.setattr(results, "FORMAT", results.FORMAT + "-next")
    assert results.cache_key() != key
    assert all(results.step_keys()[n] != steps[n] for n in steps)


# ------------------------------------------------------------------ litter


def dead_pid() -> int:
    proc = subprocess.Popen([sys.executable, "-c", "pass"])
    proc.wait()
    return proc.pid


def test_litter_of_killed_writers_is_removed(private_cache: Path) -> None:
    """Temporaries whose writer is gone, or that are an hour old, are removed by the next
    write into their folder; a live writer's fresh temporary and other files stay."""
    write_entry(entry_path("kernels", "a.py"), b"x = 1\n")
    folder = private_cache / "kernels"
    dead, alive = dead_pid(), os.getppid()
    litter = {
        f".b.py.ftvib-{dead}-0123abcd.tmp": True,  # writer killed
        f".b.py.sha256.ftvib-{dead}-89abcdef.tmp": True,
        f".c.py.ftvib-{alive}-00000000.tmp": False,  # a live writer, just now
        f".d.py.ftvib-{alive}-11111111.tmp": True,  # a live pid, but an hour old: reused
        ".e.py.42.tmp": False,  # not ftvib's pattern
    }
    for name in litter:
        (folder / name).write_text("half")
    old = time.time() - 3700
    os.utime(folder / f".d.py.ftvib-{alive}-11111111.tmp", (old, old))
    write_entry(entry_path("kernels", "z.py"), b"z = 1\n")
    for name, removed in litter.items():
        assert (folder / name).exists() != removed, name
    assert remove_stale_temporaries(folder) == 0


@pytest.mark.parametrize("report_cache", ["on", "off"])
def test_report_refuses_an_unsafe_kernel_folder(
    private_cache: Path,
    tmp_path: Path,
    capfd: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
    report_cache: str,
) -> None:
    """``ftvib report`` with a kernel folder others can write: exit 2 and one line before
    any section is built (not a report of failed sections), also with the report cache
    off; no report is written and the planted kernel does not run."""
    monkeypatch.setenv("FTVIB_REPORT_CACHE", report_cache)
    sentinel = tmp_path / "sentinel"
    path = kernel_path("omega_k2")
    write_entry(path, PLANTED.format(stem=path.stem, sentinel=str(sentinel)).encode())
    path.parent.chmod(0o777)
    out_dir = tmp_path / "report"
    code, out, err = run(["report", "--out", str(out_dir), "--format", "html"], capfd)
    assert code == 2 and out == ""
    assert err == error_line(  # the line is cut at 200 characters for a long path
        f"FTVIB_CACHE_DIR: {path.parent} is writable by group or others "
        f"(mode 0777); refusing to use it (chmod go-w {path.parent})"
    )
    assert not sentinel.exists() and not out_dir.exists()
