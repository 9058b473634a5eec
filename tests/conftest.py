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

The two real reports are built once per session, in this process and the session's cache,
and shared by every test that inspects them: :func:`paper_report` (``ftvib report`` on the
default input, the paper's bridge) and :func:`all_features_report` (on
``examples/bridge_all_features.toml``).  A test that needs a report built another way (in
another process, killed, with other options) builds its own.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings
from report_tools import SessionReport, build_report

_COMMON = {
    "database": None,
    "deadline": None,
    "print_blob": True,
    "suppress_health_check": [HealthCheck.too_slow],
}
settings.register_profile("ci", derandomize=True, max_examples=50, **_COMMON)
settings.register_profile("thorough", derandomize=False, max_examples=1000, **_COMMON)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


def _session_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A fresh cache folder for the run; one shared by the workers under pytest-xdist.

    The workers of one ``pytest -n N`` run share the folder beside their own temporary
    folders (the cache protocol writes atomically, so concurrent writers of one entry are
    safe), so the derivation and the kernels are made once per run rather than once per
    worker.
    """
    if os.environ.get("PYTEST_XDIST_WORKER") is None:
        return tmp_path_factory.mktemp("ftvib-cache")
    path = tmp_path_factory.getbasetemp().parent / "ftvib-cache"
    path.mkdir(mode=0o700, exist_ok=True)
    return path


@pytest.fixture(scope="session", autouse=True)
def ftvib_cache_dir(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """Point ``FTVIB_CACHE_DIR`` at a fresh folder for the whole session; yield that folder."""
    path = _session_cache(tmp_path_factory)
    old = os.environ.get("FTVIB_CACHE_DIR")
    os.environ["FTVIB_CACHE_DIR"] = str(path)
    try:
        yield path
    finally:
        if old is None:
            os.environ.pop("FTVIB_CACHE_DIR", None)
        else:
            os.environ["FTVIB_CACHE_DIR"] = old


#: The input file with all four optional tables.
ALL_FEATURES = Path(__file__).resolve().parents[1] / "examples" / "bridge_all_features.toml"


@pytest.fixture(scope="session")
def paper_report(tmp_path_factory: pytest.TempPathFactory, ftvib_cache_dir: Path) -> SessionReport:
    """``ftvib report`` of the paper's bridge: HTML, TeX and (with TeX installed) the PDF."""
    from ftvib.reports import latex_available

    out = tmp_path_factory.mktemp("paper-report") / "report"
    return build_report(out, None, ["html", "tex"] + (["pdf"] if latex_available() else []))


@pytest.fixture(scope="session")
def all_features_report(
    tmp_path_factory: pytest.TempPathFactory, ftvib_cache_dir: Path
) -> SessionReport:
    """``ftvib report --config examples/bridge_all_features.toml --format html``."""
    out = tmp_path_factory.mktemp("all-features-report") / "report"
    return build_report(out, ALL_FEATURES, ["html"])
