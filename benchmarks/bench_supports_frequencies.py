"""Exact frequencies on any supports: the first 20 coupled roots of a three-span beam at 30 digits.

The case: the paper's section on three spans of 20, 30 and 20 m with forks at every support
(:func:`case`), the coupled (lateral-torsional) block, 20 roots, 30 significant digits, warm
kernel cache.  Timed in one run:

* ``ftvib``: :func:`ftvib.free.supports.roots.certified_frequencies` as it is (the count
  isolates each root in double precision; Illinois on the sign of the transfer-matrix
  determinant in Arb ball arithmetic gives the certified digits), median of :data:`REPEAT`
  calls after one untimed call; the share of the Arb refinement is timed by wrapping
  :func:`ftvib.free.supports.roots.certified_root`, the rest is the count (isolation);
* baseline ``stiffness-determinant mpmath``: the previous path on the same roots, the count's
  intervals, Brent's method in double precision, then the Illinois method on the mpmath
  determinant of the assembled dynamic stiffness (mpmath ``expm`` and ``det`` each step;
  :func:`ftvib.free.supports.roots.refine_stiffness_mp`), median of :data:`BASELINE_REPEAT`;
* a reference of the same size: the closed form of the fork-supported single span of 70 m
  (:func:`ftvib.free.frequencies.coupled_frequencies`, 20 roots, 30 digits);
* the ``ftvib`` path again in child processes: with ``MPMATH_NOGMPY=1`` (mpmath's pure-Python
  integers instead of gmpy2) and with ``OPENBLAS_NUM_THREADS=1`` (the count's small LAPACK
  calls without BLAS threads), to say what those change.

CPU time is :func:`time.process_time` (user + sys of every thread of the process, so the
spinning of idle BLAS threads counts), wall time :func:`time.perf_counter`.  Writes
``benchmarks/results/supports_frequencies.json`` and the README row
``supports-frequencies``.  Run from the repository root:
``python benchmarks/bench_supports_frequencies.py``.
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from typing import Any

import mpmath
from _results import row, show, write_result

from ftvib.free import frequencies as closed
from ftvib.free.sine_modes import beam_args
from ftvib.free.supports import roots
from ftvib.free.supports.count import make_mesh
from ftvib.free.supports.member import member_model
from ftvib.free.supports.roots import certified_frequencies, refine_stiffness_mp
from ftvib.model.beam import Beam, paper_beam
from ftvib.model.supports import Supports

#: Timed calls of the ftvib path, and of the (slow) baseline.
REPEAT = 5
BASELINE_REPEAT = 2

COUNT = 20
DIGITS = 30
BLOCK = "coupled"

TIMING = (
    "CPU = time.process_time (user + sys, all threads), wall = time.perf_counter; medians of "
    "the repeats after one untimed call (the baseline: no warm-up call, its kernels are warm)"
)


def case() -> tuple[Beam, Supports]:
    """The benchmark's beam: the paper's section on spans of 20, 30 and 20 m, forks."""
    return paper_beam().with_(span=70.0), Supports("fork", "fork", spans=(20.0, 30.0, 20.0))


def timed(fn: Callable[[], Any]) -> tuple[float, float, Any]:
    """CPU and wall seconds of one call of ``fn``, and its result."""
    c0, t0 = time.process_time(), time.perf_counter()
    out = fn()
    return time.process_time() - c0, time.perf_counter() - t0, out


def median_of(fn: Callable[[], Any], repeat: int) -> dict[str, Any]:
    """Median CPU and wall seconds of ``repeat`` calls of ``fn``, with every run's CPU."""
    runs = [timed(fn) for _ in range(repeat)]
    return {
        "cpu_s": statistics.median(r[0] for r in runs),
        "wall_s": statistics.median(r[1] for r in runs),
        "cpu_runs": [r[0] for r in runs],
        "result": runs[-1][2],
    }


def ftvib_path() -> list[Any]:
    """The roots as ftvib computes them."""
    beam, supports = case()
    return certified_frequencies(beam, supports, BLOCK, COUNT, DIGITS)


def baseline_path() -> list[str]:
    """The previous path: Brent in double, then Illinois on the mpmath stiffness determinant."""
    beam, supports = case()
    model = member_model(BLOCK, beam_args(beam))
    out = []
    for f in certified_frequencies(beam, supports, BLOCK, COUNT):
        lo, hi = f.bracket
        mesh = make_mesh(beam, supports, BLOCK, hi)
        omega = roots._refine(model, mesh, f.rank, lo, hi)
        value = refine_stiffness_mp(beam, mesh, BLOCK, omega, lo, hi, DIGITS, 1)
        out.append(closed.format_digits(value, DIGITS))
    return out


def closed_form_path() -> list[Any]:
    """The fork single span of the same length and size: the closed form in mpmath."""
    beam, _ = case()
    return closed.coupled_frequencies(beam, COUNT, digits=DIGITS)


def split_of_ftvib() -> dict[str, float]:
    """CPU seconds of one ftvib call, split into the Arb refinement and the rest (the count)."""
    spent = [0.0]
    original = roots.certified_root

    def wrapped(*args: Any, **kwargs: Any) -> Any:
        c0 = time.process_time()
        try:
            return original(*args, **kwargs)
        finally:
            spent[0] += time.process_time() - c0

    roots.certified_root = wrapped  # type: ignore[assignment]
    try:
        total, _, _ = timed(ftvib_path)
    finally:
        roots.certified_root = original
    return {"total_cpu_s": total, "arb_refinement_cpu_s": spent[0], "count_cpu_s": total - spent[0]}


def child(env: dict[str, str]) -> dict[str, Any]:
    """Median CPU and wall of the ftvib path in a child process with ``env`` added."""
    code = (
        "import json, sys; sys.path.insert(0, 'benchmarks');"
        "import bench_supports_frequencies as b, mpmath.libmp as l;"
        "b.ftvib_path(); r = b.median_of(b.ftvib_path, b.REPEAT); r.pop('result');"
        "r['mpmath_backend'] = l.BACKEND; print(json.dumps(r))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code],
        check=True,
        capture_output=True,
        text=True,
        env={**os.environ, **env},
    )
    return {"env": env, **json.loads(out.stdout)}


def rows(result: dict[str, Any]) -> list[dict[str, Any]]:
    """The README row: the ftvib path against the previous mpmath path."""
    ours, base = result["ftvib"], result["baseline"]
    return [
        row(
            "supports-frequencies",
            cpu_s=ours["cpu_s"],
            wall_s=ours["wall_s"],
            baseline=base["name"],
            baseline_cpu_s=base["cpu_s"],
            baseline_wall_s=base["wall_s"],
            repeats=ours["repeats"],
            statistic="median",
        )
    ]


def main() -> dict[str, Any]:
    """Time every path and write ``benchmarks/results/supports_frequencies.json``."""
    ftvib_path()  # warm-up: kernels, python-flint
    ours = median_of(ftvib_path, REPEAT)
    got = [f.omega_digits for f in ours.pop("result")]
    base = median_of(baseline_path, BASELINE_REPEAT)
    reference = base.pop("result")
    closed_form_path()
    fork = median_of(closed_form_path, REPEAT)
    fork.pop("result")
    beam, supports = case()
    result: dict[str, Any] = {
        "case": (
            f"first {COUNT} {BLOCK} frequencies at {DIGITS} digits, spans "
            f"{list(supports.spans)} m, {supports.left}-{supports.right}, the paper's section"
        ),
        "goal": "under 5 s CPU warm",
        "ftvib": {**ours, "repeats": REPEAT, "split": split_of_ftvib()},
        "baseline": {
            "name": "previous path: mpmath Illinois on the assembled dynamic stiffness",
            **base,
            "repeats": BASELINE_REPEAT,
        },
        "same_digits_as_baseline": got == reference,
        "closed_form_fork_single_span_70m": {**fork, "repeats": REPEAT},
        "without_gmpy2": child({"MPMATH_NOGMPY": "1"}),
        "one_blas_thread": child({"OPENBLAS_NUM_THREADS": "1"}),
        "mpmath_backend": mpmath.libmp.BACKEND,
        "omega_digits": got,
        "beam_span_m": beam.span,
    }
    return write_result("supports_frequencies", result, TIMING, rows=rows(result))


if __name__ == "__main__":
    show(main())
