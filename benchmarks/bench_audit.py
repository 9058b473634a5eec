"""Timing of ``ftvib audit`` with a warm cache (the whole reproducibility audit, as a user runs it).

Two rows in the same run, each several whole-process repeats (CPU user + sys of the child from
:func:`resource.getrusage` of the children, and wall time; medians and minima):

* ``ftvib audit --json`` of this checkout;
* the baseline: the same command of another checkout (``--baseline PATH``, put first on
  ``PYTHONPATH``, e.g. ``git archive`` of the commit before a change, described by
  ``--label``), its runs taking turns with this checkout's, and its output compared byte for
  byte with this checkout's.

and, in this process, the fit grid of the audit (33 values of each of the 10 fitted inputs,
330 beams at Table 1's 18 load cases) evaluated in one batch
(:func:`ftvib.audit.cases.evaluate_many`) and one beam at a time (the scalar path), CPU time.

The kernels and the derivation are generated beforehand (a warm cache), as for a user's
second run.  Writes ``benchmarks/results/audit.json``.  Run with
``python benchmarks/bench_audit.py [--baseline PATH --label TEXT] [--repeat N]``.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import time
from typing import Any

import numpy as np
from _results import row as table_row
from _results import show, write_result

from ftvib.audit.cases import at_cases, cases_of, evaluate_many
from ftvib.audit.fits import log_grid
from ftvib.audit.tablemodel import response_model
from ftvib.model.beam import paper_beam
from ftvib.paper.printed_table1 import load_table1

REPEAT = 3

#: The inputs the audit fits (every field whose default is nonzero and that a column depends on).
FITTED = ("m", "E", "G", "Jy", "Jz", "Jd", "CM", "ThetaM", "zM", "span")

TIMING = (
    "whole-process runs: CPU user + sys of the child (resource.getrusage(RUSAGE_CHILDREN)) and "
    "wall clock, median and minimum of the repeats after one untimed warm-up run; in-process "
    "rows: time.process_time, one run each"
)


def child(argv: list[str], pythonpath: str | None = None) -> tuple[float, float, bytes]:
    """CPU (user + sys) and wall seconds of one child process, and its stdout."""
    env = dict(os.environ)
    if pythonpath:
        env["PYTHONPATH"] = pythonpath + os.pathsep + env.get("PYTHONPATH", "")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    # ``python -m`` puts the working directory first on sys.path: run in the checkout timed.
    cwd = pythonpath or os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    run = subprocess.run(argv, capture_output=True, env=env, check=True, cwd=cwd)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, wall, run.stdout


def time_commands(repeat: int, pythonpaths: list[str | None]) -> list[tuple[dict[str, Any], bytes]]:
    """Rows of ``ftvib audit --json`` of each checkout and their outputs.

    ``repeat`` runs of each after one warm-up each (the kernel cache), the checkouts taking
    turns run by run, so that a change of the machine's load falls on all of them alike.
    """
    argv = [sys.executable, "-m", "ftvib", "audit", "--json"]
    outs = [child(argv, path)[2] for path in pythonpaths]  # warm-up: the kernel cache
    runs: list[list[tuple[float, float, bytes]]] = [[] for _ in pythonpaths]
    for _ in range(repeat):
        for i, path in enumerate(pythonpaths):
            runs[i].append(child(argv, path))
    result = []
    for these, out in zip(runs, outs, strict=True):
        cpu, wall = [r[0] for r in these], [r[1] for r in these]
        row = {
            "cpu_seconds_median": statistics.median(cpu),
            "cpu_seconds_min": min(cpu),
            "wall_seconds_median": statistics.median(wall),
            "wall_seconds_min": min(wall),
            "cpu_seconds": cpu,
            "wall_seconds": wall,
        }
        result.append((row, out))
    return result


def time_fit_grid() -> dict[str, float]:
    """CPU seconds of the audit's fit grid: one batch against one beam at a time."""
    cases = cases_of(load_table1())
    model = at_cases(response_model(), cases)
    beam = paper_beam()
    beams = [
        beam.with_(**{p: getattr(beam, p) * float(np.exp(s))}) for p in FITTED for s in log_grid()
    ]
    model(beam)  # warm-up
    t0 = time.process_time()
    batched = evaluate_many(model, beams)
    t_batch = time.process_time() - t0
    t0 = time.process_time()
    scalar = [model(b) for b in beams]
    t_scalar = time.process_time() - t0
    same = all(np.array_equal(a[q], b[q]) for a, b in zip(batched, scalar, strict=True) for q in a)
    return {
        "beams": len(beams),
        "batched_cpu_seconds": t_batch,
        "one_at_a_time_cpu_seconds": t_scalar,
        "identical": same,
    }


def rows(result: dict[str, Any]) -> list[dict[str, Any]]:
    """The README row of a result: ``ftvib audit`` warm against the baseline checkout."""
    ours, base = result["ftvib"], result.get("baseline")
    return [
        table_row(
            "audit",
            cpu_s=ours["cpu_seconds_median"],
            wall_s=ours["wall_seconds_median"],
            baseline=base.get("label", "the same command on the baseline checkout")
            if base
            else "—",
            baseline_cpu_s=base["cpu_seconds_median"] if base else None,
            baseline_wall_s=base["wall_seconds_median"] if base else None,
            repeats=len(ours["cpu_seconds"]),
            statistic="median",
        )
    ]


def main(argv: list[str] | None = None) -> dict:
    """Run the benchmark and write ``benchmarks/results/audit.json``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", help="checkout of the baseline (first on PYTHONPATH)")
    parser.add_argument(
        "--label",
        default="the same command on the baseline checkout",
        help="what the baseline is, for the README row (e.g. 'the same command on <commit>')",
    )
    parser.add_argument("--repeat", type=int, default=REPEAT)
    args = parser.parse_args(argv)
    timed = time_commands(args.repeat, [None, *([args.baseline] if args.baseline else [])])
    row, out = timed[0]
    result: dict[str, Any] = {
        "case": "ftvib audit --json (paper's bridge), warm cache",
        "goal_cpu_seconds": 2.0,
        "ftvib": row,
    }
    if args.baseline:
        base, base_out = timed[1]
        result["baseline"] = {"checkout": args.baseline, "label": args.label, **base}
        result["output_identical_to_baseline"] = out == base_out
        result["cpu_ratio"] = row["cpu_seconds_median"] / base["cpu_seconds_median"]
    result["fit_grid"] = time_fit_grid()
    result["load_average"] = os.getloadavg()
    return write_result("audit", result, timing=TIMING, rows=rows(result))


if __name__ == "__main__":
    show(main())
