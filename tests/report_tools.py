"""Helpers for the report tests that run external programs (LaTeX, headless Chromium).

Importable from any test module (pytest puts ``tests/`` on ``sys.path`` for its
``conftest.py``).  :func:`build_report` builds a real report in this process (the session
fixtures of ``conftest.py`` use it).  The skip rule: outside CI a missing program skips the test; in CI (``CI``
set) it fails it, because ``.ci/run`` installs TeX and ``chromium-headless-shell``.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest
from PIL import Image


def require(what: str, *programs: str) -> list[str]:
    """Return the paths of ``programs``; skip if missing, or fail in CI."""
    paths = [shutil.which(p) for p in programs]
    missing = [p for p, path in zip(programs, paths, strict=True) if path is None]
    if missing:
        msg = f"{what} needs {', '.join(missing)}"
        if os.environ.get("CI"):
            pytest.fail(f"{msg}, which CI installs: missing in CI is an error")
        pytest.skip(msg)
    return [p for p in paths if p is not None]


CHROMIUM_FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
)


def chromium(tmp_path: Path, page: Path, *args: str) -> subprocess.CompletedProcess[str]:
    """Run headless Chromium on ``page`` with ``args`` (a fresh profile in ``tmp_path``)."""
    (browser,) = require("the browser test", "chromium-headless-shell")
    profile = tmp_path / "profile"
    profile.mkdir(exist_ok=True)
    return subprocess.run(
        [browser, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", *args, page.as_uri()],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
        stdin=subprocess.DEVNULL,
    )


def screenshot(tmp_path: Path, page: Path, name: str, size: str = "1200,1600") -> Image.Image:
    """A greyscale screenshot of ``page`` at window ``size``."""
    png = tmp_path / f"{name}.png"
    chromium(tmp_path, page, f"--screenshot={png}", f"--window-size={size}")
    return Image.open(png).convert("L")


def ink_box(img: Image.Image, threshold: int = 128) -> tuple[int, int, int, int] | None:
    """Bounding box of the dark pixels (text and lines), or None for a blank image."""
    return img.point(lambda v: 255 if v < threshold else 0).getbbox()


def dark_fraction(img: Image.Image, threshold: int = 128) -> float:
    """Fraction of pixels darker than ``threshold``."""
    hist = img.histogram()
    return sum(hist[:threshold]) / (img.width * img.height)


def equation_page(tmp_path: Path, css: str, body: str, name: str, font_px: int) -> Path:
    """Write ``tmp_path/<name>.html``: ``body`` in an equation block, styled by ``css`` on
    white at ``font_px`` pixels, for a screenshot."""
    path = tmp_path / f"{name}.html"
    path.write_text(
        "<!DOCTYPE html><html><head><meta charset='utf-8'><style>"
        + css
        + f"html, body {{ background: #fff; }}</style></head><body style='font-size:{font_px}px'>"
        + f"<div class='eq-body'>{body}</div></body></html>",
        encoding="utf-8",
    )
    return path


@dataclass(frozen=True)
class SessionReport:
    """A report built in this process by :func:`build_report`, with what it was built from.

    ``context`` and ``data`` are what :func:`ftvib.reports.content.build_context` returned
    (the rendered context and the :class:`~ftvib.reports.content.base.ReportData` whose
    memoised steps the sections computed); ``progress`` holds the command's progress lines.
    """

    out: Path
    formats: tuple[str, ...]
    failures: tuple[str, ...]
    progress: tuple[str, ...]
    context: dict[str, Any]
    data: Any


def build_report(out: Path, config: Path | None, formats: list[str]) -> SessionReport:
    """``ftvib report`` of ``config`` (None: the default input) into ``out``, in this process.

    Runs :func:`ftvib.reports.command.build_report`, the command's own function, and keeps
    the context and data its :func:`~ftvib.reports.content.build_context` call returned.
    """
    import ftvib.reports.content as content
    from ftvib.reports.command import build_report as build

    built: list[Any] = []
    original = content.build_context

    def keep(*args: Any, **kwargs: Any) -> Any:
        built.append(original(*args, **kwargs))
        return built[-1]

    failures: list[str] = []
    progress: list[str] = []
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(content, "build_context", keep)
        path = None if config is None else str(config)
        build(path, str(out), formats, progress.append, failures)
    (one,) = built
    return SessionReport(
        out, tuple(formats), tuple(failures), tuple(progress), one.context, one.data
    )
