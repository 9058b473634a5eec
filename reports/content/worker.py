"""Build some report sections in a second process (the report uses both cores).

No equation of the paper is implemented here.  The audit (Table 1 fits, claims) is the
most expensive part of the report and independent of the other sections, so
:func:`start` runs ``python -m ftvib.reports.content.worker``, which builds the named
sections exactly as the parent would.  Nothing goes through the file system: the parent
writes the request (the input file's text, its name, the section names) as one JSON line
to the worker's stdin and keeps stdin open; the worker writes the sections as JSON
(:mod:`ftvib.reports.content.store`) to its stdout.  :meth:`Worker.join` returns them, or
``None`` if the worker failed (the parent then builds them itself, so an error surfaces as
usual).

The worker dies with its parent: a thread waits for the end of stdin, which comes when the
parent closes it or dies (also by ``kill -9``), and then ends the process at once; on
Linux the kernel also sends it SIGKILL when the parent dies (``PR_SET_PDEATHSIG``).  Set
``FTVIB_REPORT_PARALLEL=off`` to build everything in one process.
"""

from __future__ import annotations

import ctypes
import json
import os
import signal
import subprocess
import sys
import threading
from pathlib import Path

import ftvib
from ftvib.input.config import Config, parse_config
from ftvib.reports.content.base import ReportData, Section
from ftvib.reports.content.sections import build_section
from ftvib.reports.content.store import section_from_json, section_to_json

#: Environment variable that turns the second process off.
PARALLEL_ENV = "FTVIB_REPORT_PARALLEL"


def parallel_enabled() -> bool:
    """Whether sections may be built in a second process."""
    return os.environ.get(PARALLEL_ENV, "").strip().lower() not in ("off", "0", "no")


class Worker:
    """A running worker process building ``names``."""

    def __init__(self, names: list[str], proc: subprocess.Popen[bytes]) -> None:
        self.names = names
        self.proc = proc

    def join(self) -> list[Section] | None:
        """Wait for the worker; its sections in order, or None if it failed."""
        assert self.proc.stdin is not None and self.proc.stdout is not None
        try:
            output = self.proc.stdout.read()
        finally:
            self.proc.stdin.close()
            self.proc.stdout.close()
            status = self.proc.wait()
        if status != 0:
            return None
        try:
            texts = json.loads(output.decode("utf-8"))
            return [section_from_json(t) for t in texts]
        except (ValueError, KeyError, TypeError):
            return None


def start(config: Config, names: list[str]) -> Worker | None:
    """Start a worker building sections ``names`` of the report of ``config``."""
    if not parallel_enabled() or not sys.executable:
        return None
    root = str(Path(ftvib.__file__).resolve().parent.parent)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([root, os.environ.get("PYTHONPATH", "")])}
    proc = subprocess.Popen(
        [sys.executable, "-m", "ftvib.reports.content.worker"],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        env=env,
    )
    assert proc.stdin is not None
    request = {"text": config.source_text, "name": config.source_name, "sections": names}
    try:
        proc.stdin.write(json.dumps(request).encode("utf-8") + b"\n")
        proc.stdin.flush()
    except OSError:  # the worker died at once; the parent builds the sections
        proc.kill()
        proc.wait()
        return None
    return Worker(names, proc)


def _die_with_parent(stdin: int) -> None:
    """End this process as soon as the parent closes ``stdin`` or dies."""
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            pass

    def watch() -> None:
        try:
            while os.read(stdin, 4096):
                pass
        finally:
            os._exit(3)

    threading.Thread(target=watch, name="parent-watch", daemon=True).start()


def main() -> int:
    """Worker entry point: the request on stdin, the sections on stdout."""
    stdin = sys.stdin.buffer
    line = stdin.readline()
    doc = json.loads(line.decode("utf-8"))
    fd = os.dup(stdin.fileno())
    sys.stdin = open(os.devnull, encoding="utf-8")  # noqa: SIM115 - nothing reads stdin
    _die_with_parent(fd)
    config = parse_config(doc["text"], doc["name"])
    data = ReportData(config)
    texts = [section_to_json(build_section(name, data)) for name in doc["sections"]]
    out = sys.stdout.buffer
    out.write(json.dumps(texts).encode("utf-8"))
    out.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
