"""Timing of the symbolic derivation: cold (SymPy derives everything) and cached (read back).

Each measurement runs in a fresh Python process with its own empty ``FTVIB_CACHE_DIR``, so
the cold time includes importing SymPy, deriving every object of
:mod:`ftvib.derivation.results`, the equation audit and writing the cache; the cached time
is a second process that reads it back (import included).  Baseline in the same run: a
process that only imports SymPy, so the ratios say how much of each is SymPy's start-up.
Also times the kernel generation of :mod:`ftvib.codegen` (cold) and a warm kernel import.

Goals: cold under 20 s, cached under 1 s on the 2-core machine.

Writes ``benchmarks/results/derivation.json``.  Run with ``python benchmarks/bench_derivation.py``.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile

from _results import timed, write_result

CODE = {
    "import_sympy": "import sympy",
    "derive": "from ftvib.derivation.results import load; load().complete()",
    "kernels": (
        "from ftvib.codegen import kernel; from ftvib.codegen.specs import SPECS\n"
        "[kernel(n, b) for n in SPECS for b in ('numpy', 'mpmath')]"
    ),
}


def _run(code: str, cache: str) -> float:
    env = dict(os.environ, FTVIB_CACHE_DIR=cache)
    return timed(lambda: subprocess.run([sys.executable, "-c", code], env=env, check=True))[1]


def main() -> dict:
    """Run the benchmark and write the results file."""
    with tempfile.TemporaryDirectory() as cache:
        baseline = _run(CODE["import_sympy"], cache)
        cold = _run(CODE["derive"], cache)
        cached = _run(CODE["derive"], cache)
        kernels_cold = _run(CODE["kernels"], cache)
        kernels_warm = _run(CODE["kernels"], cache)
    result = {
        "seconds": {
            "baseline_import_sympy": round(baseline, 3),
            "derivation_cold": round(cold, 3),
            "derivation_cached": round(cached, 3),
            "kernels_generate_all_22": round(kernels_cold, 3),
            "kernels_import_all_22_warm": round(kernels_warm, 3),
        },
        "ratios_to_baseline": {
            "derivation_cold": round(cold / baseline, 2),
            "derivation_cached": round(cached / baseline, 2),
            "kernels_import_all_22_warm": round(kernels_warm / baseline, 2),
        },
        "goals": {"derivation_cold_below_s": 20.0, "derivation_cached_below_s": 1.0},
        "met": {"cold": cold < 20.0, "cached": cached < 1.0},
    }
    write_result(
        "derivation", result, timing="wall clock (time.perf_counter) of one fresh process each"
    )
    print(json.dumps(result, indent=2))
    return result


if __name__ == "__main__":
    main()
