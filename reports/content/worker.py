"""Build some report sections in a second process (the report uses both cores).

No equation of the paper is implemented here.  The audit (Table 1 fits, claims) is the
most expensive part of the report and independent of the other sections, so
:func:`start` runs ``python -m ftvib.reports.content.worker IN OUT`` with the input file's
text in ``IN``; the worker builds the named sections exactly as the parent would and
writes them as JSON (:mod:`ftvib.reports.content.store`) to ``OUT``.  :meth:`Worker.join`
returns them, or ``None`` if the worker failed (the parent then builds them itself, so an
error surfaces as usual).  Set ``FTVIB_REPORT_PARALLEL=off`` to build everything in one
process.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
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

    def __init__(self, names: list[str], proc: subprocess.Popen[bytes], folder: Path) -> None:
        self.names = names
        self.proc = proc
        self.folder = folder

    def join(self) -> list[Section] | None:
        """Wait for the worker; its sections in order, or None if it failed."""
        try:
            status = self.proc.wait()
            out = self.folder / "out.json"
            if status != 0 or not out.is_file():
                return None
            texts = json.loads(out.read_text(encoding="utf-8"))
            return [section_from_json(t) for t in texts]
        finally:
            for p in self.folder.iterdir():
                p.unlink()
            self.folder.rmdir()


def start(config: Config, names: list[str]) -> Worker | None:
    """Start a worker building sections ``names`` of the report of ``config``."""
    if not parallel_enabled() or not sys.executable:
        return None
    folder = Path(tempfile.mkdtemp(prefix="ftvib-report-worker-"))
    src = folder / "in.json"
    src.write_text(
        json.dumps({"text": config.source_text, "name": config.source_name, "sections": names}),
        encoding="utf-8",
    )
    root = str(Path(ftvib.__file__).resolve().parent.parent)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([root, os.environ.get("PYTHONPATH", "")])}
    with open(folder / "stderr.txt", "wb") as err:
        proc = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "ftvib.reports.content.worker",
                str(src),
                str(folder / "out.json"),
            ],
            stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL,
            stderr=err,
            env=env,
        )
    return Worker(names, proc, folder)


def main(argv: list[str]) -> int:
    """Worker entry point: ``IN OUT``."""
    src, out = Path(argv[0]), Path(argv[1])
    doc = json.loads(src.read_text(encoding="utf-8"))
    config = parse_config(doc["text"], doc["name"])
    data = ReportData(config)
    texts = [section_to_json(build_section(name, data)) for name in doc["sections"]]
    tmp = out.with_suffix(".tmp")
    tmp.write_text(json.dumps(texts), encoding="utf-8")
    os.replace(tmp, out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
