"""Shared test setup: every test session gets its own empty cache directory.

``FTVIB_CACHE_DIR`` points at a session-scoped temporary folder, so tests never read or
write the user's cache (``~/.cache/ftvib``) and a run starts from a cold cache.  A
session-scoped fixture cannot use the function-scoped ``monkeypatch``, so ``os.environ`` is
set directly and restored at the end of the session.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest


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
