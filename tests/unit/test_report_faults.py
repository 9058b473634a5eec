"""``ftvib report`` killed with SIGKILL leaves nothing behind, and the next run is exact.

Coverage (fault injection, subprocesses with a private ``FTVIB_CACHE_DIR`` seeded with the
session's derivation and kernels, ``--format html,tex``, the second process on): the run is
killed once while its worker process is running, at two seeded random times, and once while
its temporary report directory exists; after each kill the worker ends with its parent.
Then a run to completion: no ``.out.tmp-*``, ``.out.old-*``, worker folder or other file in
the runs' ``TMPDIR`` is left, no worker process is running, and the HTML and LaTeX are
byte-identical to an uninterrupted run in a cache of its own: the session's report of the
same input (``paper_report`` of ``conftest.py``, built in the session's cache, which the
killed runs never touch; that it does not depend on the process or the formats is
``test_rebuild_is_byte_identical`` of ``tests/validation/test_report_paper.py``).  The unit tests of the pieces (stale siblings, a read-only
report directory, progress lines) are in ``test_report_render.py``.
"""

from __future__ import annotations

import os
import random
import shutil
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import pytest
from report_tools import SessionReport

#: Seed of the random kill times.
SEED = 20050479
#: Seconds to wait for a condition (a worker, a temporary folder, a process to end).
WAIT_S = 120.0


def _seed_cache(session_cache: Path, cache: Path) -> None:
    """A cache holding the session's derivation and kernels (no report sections)."""
    from ftvib.derivation.results import load

    load().complete()  # derive every step into the session cache if no test did so yet
    cache.mkdir()
    for sub in ("derivation", "kernels"):
        if (session_cache / sub).is_dir():
            shutil.copytree(session_cache / sub, cache / sub)


def _env(cache: Path) -> dict[str, str]:
    """The environment of a run: its cache, the second process on, a temp folder of its own."""
    tmp = cache.parent / "tmp"
    tmp.mkdir(exist_ok=True)
    return {
        **os.environ,
        "FTVIB_CACHE_DIR": str(cache),
        "FTVIB_REPORT_PARALLEL": "on",
        "TMPDIR": str(tmp),
    }


def _report(out: Path, cache: Path) -> subprocess.Popen[bytes]:
    cmd = [sys.executable, "-m", "ftvib", "report", "--quiet", "--out", str(out)]
    return subprocess.Popen(
        [*cmd, "--format", "html,tex"],
        env=_env(cache),
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )


def _workers(cache: Path) -> list[int]:
    """Pids of this user's report workers using ``cache``."""
    pids = []
    marker = f"FTVIB_CACHE_DIR={cache}".encode()
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            cmdline = (entry / "cmdline").read_bytes()
            environ = (entry / "environ").read_bytes()
        except OSError:
            continue
        if b"ftvib.reports.content.worker" in cmdline and marker in environ.split(b"\0"):
            pids.append(int(entry.name))
    return pids


def _wait(condition: Callable[[], bool], proc: subprocess.Popen[bytes] | None = None) -> bool:
    """Poll ``condition`` until it holds (True), or ``proc`` ends or time runs out (False)."""
    end = time.monotonic() + WAIT_S
    while time.monotonic() < end:
        if condition():
            return True
        if proc is not None and proc.poll() is not None:
            return False
        time.sleep(0.02)
    return False


def _kill(proc: subprocess.Popen[bytes], cache: Path) -> None:
    proc.kill()
    proc.wait()
    assert proc.stderr is not None
    proc.stderr.close()
    assert _wait(lambda: not _workers(cache)), "the worker outlived its killed parent"


def _litter(out: Path) -> list[str]:
    return sorted(p.name for p in out.parent.iterdir() if p.name != out.name)


def _temp_files(cache: Path) -> list[str]:
    """What the runs left in their temp folder (``TMPDIR``): worker folders, anything."""
    return sorted(p.name for p in (cache.parent / "tmp").iterdir())


@pytest.mark.slow
@pytest.mark.xdist_group("paper_report")  # one worker builds the session's report
@pytest.mark.skipif(not Path("/proc/self/environ").exists(), reason="needs Linux /proc")
def test_killed_runs_leave_nothing_and_the_last_run_is_exact(
    tmp_path: Path, ftvib_cache_dir: Path, paper_report: SessionReport
) -> None:
    """Kill -9 at a worker, two random times and a temporary folder; then run to the end."""
    cache = tmp_path / "cache"
    _seed_cache(ftvib_cache_dir, cache)
    out = tmp_path / "work" / "out"
    out.parent.mkdir()
    rng = random.Random(SEED)

    proc = _report(out, cache)  # killed while its worker runs
    assert _wait(lambda: bool(_workers(cache)), proc), "no worker started"
    time.sleep(rng.uniform(0.0, 0.5))
    _kill(proc, cache)
    for delay in sorted(rng.uniform(0.5, 3.0) for _ in range(2)):
        proc = _report(out, cache)
        time.sleep(delay)
        _kill(proc, cache)
    proc = _report(out, cache)  # killed while it writes its temporary report folder
    assert _wait(lambda: any(".tmp-" in n for n in _litter(out)), proc), "no temporary folder"
    _kill(proc, cache)
    assert _litter(out), "the kill left nothing to clean up (the test would prove nothing)"

    last = _report(out, cache)
    _, err = last.communicate(timeout=600)
    assert last.returncode == 0, err.decode()
    assert _litter(out) == []
    assert not _workers(cache)
    assert _temp_files(cache) == []

    for name in ("report.html", "report.tex"):
        assert (out / name).read_bytes() == (paper_report.out / name).read_bytes(), name
