"""Record (or check) the SHA-256 of every command's output, to show a refactoring changed nothing.

Runs each command of the README with ``--json`` (text where a command has no JSON) on the
paper's bridge and on ``examples/bridge_all_features.toml``, and writes the HTML and TeX
report for both inputs; prints one ``sha256  name`` line per output.  Both inputs have at
least the report (HTML and TeX) and the ``--json`` of ``frequencies``, ``table1``,
``response`` and ``audit`` (names ending in ``-all`` are the example's).

Usage (from the checkout, with ftvib installed)::

    python tests/behaviour/record.py > before.txt     # on the old tree
    python tests/behaviour/record.py --check before.txt  # on the new tree: exit 1 on a change

This is a regression record of the code's own outputs, not a validation: a change of an
output on purpose (a fixed bug, a new report section) changes its hash, and the record is
taken again.  SHA-256 digests inside the outputs (the derivation's cache key hashes its
source files) and names of the package's modules (a moved module is not a change of
behaviour) are masked, and so is the checkout's location (outputs name the example files).
It takes a few minutes on two cores (a cold derivation, two reports, two audits).

``--check`` exits 1 when a saved output changed or is missing; an output the saved record
does not have (a case added since) is listed as new and does not fail the check.
``docs/testing.md`` says when to take the record.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
ALL = str(ROOT / "examples" / "bridge_all_features.toml")
SECTION = str(ROOT / "examples" / "plate_girder_section.toml")

MOVING = ["--load", "1500 kp", "--eccentricity", "1 m", "--speed", "20 m/s"]
COMMANDS: dict[str, list[str]] = {
    "config-show": ["config", "--show"],
    "config-check": ["config", "--check", ALL, "--json"],
    "frequencies": ["frequencies", "--json"],
    "frequencies-all": ["frequencies", "--config", ALL, "--json"],
    "frequencies-det": ["frequencies", "--method", "determinant", "--count", "4", "--json"],
    "sweep": ["sweep", "--parameter", "Jd", "--steps", "3", "--json"],
    "response": ["response", *MOVING, "--json"],
    "response-all": ["response", "--config", ALL, *MOVING, "--json"],
    "table1": ["table1", "--json"],
    "table1-all": ["table1", "--config", ALL, "--json"],
    "speed-sweep": [
        "speed-sweep",
        *MOVING[:4],
        "--from",
        "10 m/s",
        "--to",
        "100 m/s",
        "--steps",
        "5",
        "--json",
    ],
    "convoy": ["convoy", "--config", ALL, "--json"],
    "convoy-preset": [
        "convoy",
        "--preset",
        "lm1-tandem",
        "--e",
        "1 m",
        "--speed",
        "20 m/s",
        "--damping",
        "0.02",
        "--json",
    ],
    "vehicle": ["vehicle", "--config", ALL, "--modes", "4", "--json"],
    "audit": ["audit", "--json"],
    "audit-all": ["audit", "--config", ALL, "--json"],
    "derive": ["derive", "--json"],
    "section": ["section", "--config", SECTION, "--json"],
}


#: SHA-256 digests in an output (the derivation's cache key hashes the derivation's source
#: files, so it changes with any edit of them by design): masked before hashing.
_SHA256 = re.compile(rb"\b[0-9a-f]{64}\b")
#: Names of the package's modules and files in an output (a text that points the reader to
#: the code, e.g. "as in ftvib.free.parametric"): masked, so that moving a module is not a
#: change of behaviour.
_MODULE = re.compile(rb"\bftvib(?:[./][A-Za-z_][A-Za-z0-9_]*)+(?:\.py)?")


def _digest(data: bytes) -> str:
    # The checkout's location appears in outputs that name an example input file.
    data = data.replace(str(ROOT).encode(), b"<checkout>")
    data = _MODULE.sub(b"<module>", _SHA256.sub(b"<sha256>", data))
    return hashlib.sha256(data).hexdigest()


def record() -> dict[str, str]:
    """Run every case; return ``{name: sha256}``."""
    out: dict[str, str] = {}
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, FTVIB_CACHE_DIR=str(Path(tmp) / "cache"))
        for name, argv in COMMANDS.items():
            run = subprocess.run(["ftvib", *argv], capture_output=True, env=env, cwd=tmp)
            if run.returncode != 0:
                sys.exit(f"{name}: exit {run.returncode}: {run.stderr.decode()[-300:]}")
            out[name] = _digest(run.stdout)
        for label, config in (("default", []), ("all", ["--config", ALL])):
            rep = Path(tmp) / f"report-{label}"
            argv = ["ftvib", "report", *config, "--out", str(rep), "--format", "html,tex"]
            run = subprocess.run(argv, capture_output=True, env=env, cwd=tmp)
            if run.returncode != 0:
                sys.exit(f"report {label}: exit {run.returncode}: {run.stderr.decode()[-300:]}")
            for suffix in ("html", "tex"):
                text = (rep / f"report.{suffix}").read_bytes()
                # the report names its output folder and cache: make them location-free
                text = text.replace(tmp.encode(), b"<tmp>")
                out[f"report-{label}.{suffix}"] = _digest(text)
    return out


def main() -> int:
    """Print the record, or compare it with a saved one."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", metavar="FILE", help="compare with a saved record")
    args = parser.parse_args()
    now = record()
    if not args.check:
        for name, digest in now.items():
            print(f"{digest}  {name}")
        return 0
    saved = dict(
        reversed(line.split()) for line in Path(args.check).read_text().splitlines() if line
    )
    changed = [n for n in sorted(saved) if saved[n] != now.get(n)]
    new = sorted(set(now) - set(saved))
    for name in changed:
        print(f"changed: {name}" if name in now else f"missing: {name}")
    for name in new:
        print(f"new (not in {args.check}): {name}")
    print(f"{len(saved) - len(changed)} of {len(saved)} saved outputs identical")
    return 1 if changed else 0


if __name__ == "__main__":
    raise SystemExit(main())
