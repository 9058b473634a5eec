"""The built documentation site that the docs tests read (``.ci/run`` builds it first)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest


def built_site() -> Path:
    """Return the folder of the built site (``FTVIB_DOCS_HTML``).

    Skips the test when there is none; in CI (``CI`` set) fails it instead, because
    ``.ci/run`` builds the site before the tests.
    """
    folder = os.environ.get("FTVIB_DOCS_HTML")
    if folder and (Path(folder) / "index.html").is_file():
        return Path(folder)
    msg = "no built documentation site (FTVIB_DOCS_HTML)"
    if os.environ.get("CI"):
        pytest.fail(f"{msg}: .ci/run builds it before the tests")
    pytest.skip(msg)
