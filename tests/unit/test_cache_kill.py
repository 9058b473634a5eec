"""Fault injection: ``ftvib derive`` killed with SIGKILL, then run to completion.

A fresh cache folder; ``ftvib derive`` is started and killed (``kill -9``, no chance to
clean up) at a few seeded random times, and a temporary file of a killed writer is
planted beside the derivation's entry; then ``ftvib derive --json`` runs to completion.
It must exit 0, print the same JSON as an uninterrupted run (the session's cache), and
leave no temporary file in the cache.  About 35 s of CPU (one cold derivation plus the
killed starts); marked ``slow``, run in CI.
"""

from __future__ import annotations

import os
import random
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from ftvib.cache import cache_folder

SEED = 20051280  # J. Sound Vib. 280 (2005)
KILLS = 3


def derive(cache: Path, *extra: str) -> subprocess.Popen:
    env = {**os.environ, "FTVIB_CACHE_DIR": str(cache)}
    return subprocess.Popen(
        [sys.executable, "-m", "ftvib", "derive", *extra],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


@pytest.mark.slow
def test_derive_survives_sigkill(
    tmp_path: Path, ftvib_cache_dir: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Killed runs leave nothing that changes the result or stays behind."""
    reference = derive(ftvib_cache_dir, "--json")
    ref_out, ref_err = reference.communicate(timeout=600)
    assert reference.returncode == 0, ref_err

    cache = tmp_path / "cache"
    rng = random.Random(SEED)
    for delay in sorted(rng.uniform(0.2, 5.0) for _ in range(KILLS)):
        proc = derive(cache)
        try:
            proc.communicate(timeout=delay)
        except subprocess.TimeoutExpired:
            proc.send_signal(signal.SIGKILL)
            proc.communicate()
        assert proc.returncode in (0, -signal.SIGKILL)

    monkeypatch.setenv("FTVIB_CACHE_DIR", str(cache))
    folder = cache_folder("derivation", create=True)
    assert folder is not None
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    litter = folder / f".0123456789abcdef.json.ftvib-{dead.pid}-0badcafe.tmp"
    litter.write_text('{"half": ')

    final = derive(cache, "--json")
    out, err = final.communicate(timeout=600)
    assert final.returncode == 0, err
    assert out == ref_out
    assert sorted(p.name for p in cache.rglob("*.tmp")) == []
