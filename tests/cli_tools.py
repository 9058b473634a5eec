"""Run the ``ftvib`` command line in-process in tests: the one runner every CLI test uses."""

from __future__ import annotations

import contextlib
import io
import os
import warnings
from collections.abc import Iterator
from pathlib import Path

import pytest

from ftvib.cli.main import main


def exit_status(exc: SystemExit) -> int:
    """The status a shell would see for ``exc`` (argparse and ``--help`` exit this way)."""
    if isinstance(exc.code, int):
        return exc.code
    return 0 if exc.code is None else 2


def _main(argv: list[str]) -> int:
    try:
        return main(argv)
    except SystemExit as exc:
        return exit_status(exc)


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    """``(exit status, stdout, stderr)`` of ``ftvib *argv`` run in this process."""
    code = _main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@contextlib.contextmanager
def _cache_dir(cache: Path | None) -> Iterator[None]:
    old = os.environ.get("FTVIB_CACHE_DIR")
    if cache is not None:
        os.environ["FTVIB_CACHE_DIR"] = str(cache)
    try:
        yield
    finally:
        if cache is not None:
            if old is None:
                os.environ.pop("FTVIB_CACHE_DIR", None)
            else:
                os.environ["FTVIB_CACHE_DIR"] = old


def run_captured(
    argv: list[str], cache: Path | None = None
) -> tuple[int, str, str, list[warnings.WarningMessage]]:
    """``(exit status, stdout, stderr, warnings)`` of ``ftvib *argv``, without ``capsys``.

    For tests that run many commands in one test (hypothesis): the streams are redirected
    to buffers, every warning is recorded, and ``cache`` (if given) is the cache folder
    for this run only.
    """
    out, err = io.StringIO(), io.StringIO()
    with (
        _cache_dir(cache),
        contextlib.redirect_stdout(out),
        contextlib.redirect_stderr(err),
        warnings.catch_warnings(record=True) as caught,
    ):
        warnings.simplefilter("always")
        code = _main(argv)
    return code, out.getvalue(), err.getvalue(), caught
