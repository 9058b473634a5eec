"""Start-up: whole-process cost of light warm commands beside the imports they cannot avoid.

Timed, each as a fresh process (warm cache: the kernels and the quantity memo of
:mod:`ftvib.model.unit_memo` are written by one untimed run first):

* ``ftvib --help``, ``ftvib frequencies`` and
  ``ftvib response --load "1500 kp" --eccentricity "1 m" --speed "20 m/s"``;
* the baselines in the same run: ``python -c "import numpy, mpmath"`` (what the kernels and
  the guarded closed form need: the floor of a light command) and
  ``python -c "import numpy, pint"`` (the floor if pint had to be imported).

The untimed first run of each command may write Python's bytecode cache (``__pycache__``),
as ``pip install`` does for an installed package, even where ``PYTHONDONTWRITEBYTECODE`` is
set (it is in the development sessions, which would otherwise compile every ftvib module
from source in every timed run, about 0.05 s that no installed copy pays); the result
records whether ftvib's bytecode was cached.

CPU time is user + sys of the child (:func:`resource.getrusage` of the children, before and
after each run), wall time by :func:`time.perf_counter`; medians of :data:`REPEAT` runs.
Writes ``benchmarks/results/startup.json``.  Run with ``python benchmarks/bench_startup.py``.
"""

from __future__ import annotations

import importlib.util
import os
import resource
import statistics
import subprocess
import sys
import time
from typing import Any

from _results import row, show, write_result

#: Runs per command.
REPEAT = 10

MOVING = ["--load", "1500 kp", "--eccentricity", "1 m", "--speed", "20 m/s"]
FTVIB = [sys.executable, "-m", "ftvib"]

COMMANDS: dict[str, list[str]] = {
    "ftvib --help": [*FTVIB, "--help"],
    "ftvib frequencies": [*FTVIB, "frequencies"],
    "ftvib response": [*FTVIB, "response", *MOVING],
    "baseline: import numpy, mpmath": [sys.executable, "-c", "import numpy, mpmath"],
    "baseline: import numpy, pint": [sys.executable, "-c", "import numpy, pint"],
}

TIMING = (
    "each a fresh process: CPU = user + sys of the child (resource.getrusage(RUSAGE_CHILDREN) "
    "before and after), wall = time.perf_counter; medians of the repeats after one untimed run "
    "that may write the bytecode cache (PYTHONDONTWRITEBYTECODE unset for it)"
)


def bytecode_cached() -> bool:
    """Whether the ftvib modules a command imports first have cached bytecode."""
    import ftvib.cli.main

    source = ftvib.cli.main.__file__
    return os.path.exists(importlib.util.cache_from_source(source))


def run_once(argv: list[str], env: dict[str, str] | None = None) -> tuple[float, float]:
    """CPU and wall seconds of one run of ``argv`` (output discarded, must succeed)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(argv, check=True, stdout=subprocess.DEVNULL, env=env)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, wall


def measure(argv: list[str], repeat: int = REPEAT) -> dict[str, Any]:
    """Median CPU and wall seconds of ``repeat`` runs after one untimed run."""
    run_once(argv, {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"})
    runs = [run_once(argv) for _ in range(repeat)]
    return {
        "cpu_seconds": statistics.median(r[0] for r in runs),
        "wall_seconds": statistics.median(r[1] for r in runs),
        "cpu_runs": [r[0] for r in runs],
    }


def rows(result: dict[str, Any]) -> list[dict[str, Any]]:
    """The README rows of a result: each light command against ``import numpy, mpmath``."""
    base = result["commands"]["baseline: import numpy, mpmath"]
    return [
        row(
            f"startup-{name}",
            cpu_s=result["commands"][f"ftvib {name}"]["cpu_seconds"],
            wall_s=result["commands"][f"ftvib {name}"]["wall_seconds"],
            baseline="python -c 'import numpy, mpmath'",
            baseline_cpu_s=base["cpu_seconds"],
            baseline_wall_s=base["wall_seconds"],
            repeats=result["repeat"],
            statistic="median",
        )
        for name in ("frequencies", "response")
    ]


def main() -> dict:
    """Time every command and write ``benchmarks/results/startup.json``."""
    result: dict[str, Any] = {
        "case": "light warm commands, whole process",
        "goal": "light command <= 0.3 s CPU",
        "commands": {name: measure(argv) for name, argv in COMMANDS.items()},
        "repeat": REPEAT,
        "bytecode_cached": bytecode_cached(),
    }
    return write_result("startup", result, TIMING, rows=rows(result))


if __name__ == "__main__":
    show(main())
