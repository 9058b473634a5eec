"""Timing of the whole test suite with a fresh cache; writes ``benchmarks/results/tests.json``.

Runs the README's test command as CI does (``.ci/run``): ``python -m pytest -q -p
no:cacheprovider`` with ``HYPOTHESIS_PROFILE=ci`` and an empty ``FTVIB_CACHE_DIR``, in a
child process, and records its wall time and its CPU time (user + sys of the child and of
every process it waited for: ``resource.getrusage(RUSAGE_CHILDREN)``).  **One** run: the
suite takes minutes, so a repeat would cost as much again; the number is a single run, not
a best or a median, and says so in its row.  There is no baseline (the issue's table has
none): the goal is an absolute wall time.  Extra arguments are passed on to pytest (e.g.
``-n 2`` for pytest-xdist over two cores).

Run from the repository root: ``python benchmarks/bench_tests.py [PYTEST-ARGS...]``.
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _results import row, show, write_result

ROOT = Path(__file__).resolve().parents[1]
COMMAND = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider"]


def run_suite(extra: list[str]) -> tuple[int, float, float, str, tuple[float, float]]:
    """``(exit status, CPU s, wall s, pytest's last line, load average before and after)``
    of one suite run with a fresh cache."""
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="ftvib-bench-tests-") as cache:
        env = dict(os.environ, FTVIB_CACHE_DIR=cache, HYPOTHESIS_PROFILE="ci")
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        run = subprocess.run(
            [*COMMAND, *extra], cwd=ROOT, env=env, capture_output=True, text=True, check=False
        )
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    lines = run.stdout.strip().splitlines()
    last = lines[-1] if lines else run.stderr[-300:]
    return run.returncode, cpu, wall, last, (load_before, os.getloadavg()[0])


def main(extra: list[str]) -> int:
    """Run the suite once and write the result; exit 1 if the suite failed."""
    status, cpu, wall, summary, load = run_suite(extra)
    suite = row(
        "tests",
        cpu_s=cpu,
        wall_s=wall,
        baseline="—",
        baseline_cpu_s=None,
        baseline_wall_s=None,
        repeats=1,
        statistic="single run",
    )
    result = {
        "description": __doc__.splitlines()[0],
        "command": " ".join(["python", *COMMAND[1:], *extra]),
        "pytest_addopts": os.environ.get("PYTEST_ADDOPTS", ""),
        "load_average_1min_before_after": load,
        "exit_status": status,
        "pytest_summary": summary,
        "cpu_seconds": cpu,
        "wall_seconds": wall,
    }
    if status != 0:
        show(result)
        print("the suite failed: nothing written", file=sys.stderr)
        return 1
    show(
        write_result(
            "tests",
            result,
            timing="one run of the whole suite in a child process: wall (time.perf_counter) "
            "and CPU (user + sys, resource.getrusage(RUSAGE_CHILDREN))",
            rows=[suite],
        )
    )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
