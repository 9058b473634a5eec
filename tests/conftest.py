"""Shared test setup: a private cache directory per session and the hypothesis profiles.

``FTVIB_CACHE_DIR`` points at a session-scoped temporary folder, so tests never read or
write the user's cache (``~/.cache/ftvib``) and a run starts from a cold cache.  A
session-scoped fixture cannot use the function-scoped ``monkeypatch``, so ``os.environ`` is
set directly and restored at the end of the session.

Hypothesis runs with the profile ``ci`` unless ``HYPOTHESIS_PROFILE`` names another: a
fixed seed (``derandomize``: the same examples on every run and machine), no example
database, no deadline (the first call of a kernel may generate it), and a bounded number of
examples (tests that need fewer set their own ``max_examples``).  ``thorough`` draws 20
times as many random examples for a local bug hunt: ``HYPOTHESIS_PROFILE=thorough pytest``.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

_COMMON = {
    "database": None,
    "deadline": None,
    "print_blob": True,
    "suppress_health_check": [HealthCheck.too_slow],
}
settings.register_profile("ci", derandomize=True, max_examples=50, **_COMMON)
settings.register_profile("thorough", derandomize=False, max_examples=1000, **_COMMON)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture(scope="session", autouse=True)
def ftvib_cache_dir(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """Point ``FTVIB_CACHE_DIR`` at a fresh folder for the whole session; yield that folder."""
    path = tmp_path_factory.mktemp("ftvib-cache")
    old = os.environ.get("FTVIB_CACHE_DIR")
    os.environ["FTVIB_CACHE_DIR"] = str(path)
    try:
        yield path
    finally:
        if old is None:
            os.environ.pop("FTVIB_CACHE_DIR", None)
        else:
            os.environ["FTVIB_CACHE_DIR"] = old
