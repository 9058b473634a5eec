"""Benchmark of the free-vibration solvers; writes ``benchmarks/results/frequencies.json``.

Measured, each as the best of several repeats with a warm kernel cache (the one-off kernel
generation, ~20 s in a fresh cache, is excluded):

1. ``closed_form``: kernel ``omega2_coupled`` (both roots of Eq. 11 for ``n = 1``) on
   10^6 random parameter sets (``Jz, Jd, CM, zM, m, ThetaM`` each scaled by 0.5-2, seeded).
   Baseline: ``numpy.linalg.eigvals`` of the 2x2 problem ``M^-1/2 K M^-1/2`` of the same
   sets (``K, M`` from kernel ``modal_KM``), vectorised over the sets.  Target < 1 s.
2. ``determinant``: the first 10 coupled frequencies of the paper's beam as roots of the
   8x8 determinant at 30 significant digits (:func:`ftvib.free.determinant.roots.find_roots`).
   Baseline: the same 10 frequencies from ``numpy.linalg.eigvals`` of the 2x2 problems of
   ``n = 1..10`` of that beam (double precision).  Target < 10 s.  Both are also timed in
   CPU seconds (best of the same repeats) for the README's performance row ``determinant``.

Run from the repository root: ``python benchmarks/bench_frequencies.py``.
"""

from __future__ import annotations

import json
import sys

import numpy as np
from _results import best_of, cpu_wall_best_of, row, write_result

from ftvib.codegen import kernel
from ftvib.free.determinant.roots import find_roots
from ftvib.free.sine_modes import beam_args
from ftvib.model.beam import paper_beam

SETS = 1_000_000


def random_args(count: int) -> tuple[np.ndarray | float, ...]:
    rng = np.random.default_rng(479494)
    args = list(beam_args(paper_beam()))
    for i in (4, 5, 6, 7, 8, 9):  # Jz, Jd, CM, zM, m, ThetaM
        args[i] = args[i] * rng.uniform(0.5, 2.0, size=count)
    return tuple(args)


def eig_baseline(n: np.ndarray | float, args: tuple) -> np.ndarray:
    """Sorted omega (rad/s) of each 2x2 problem via numpy.linalg.eigvals (shape (..., 2))."""
    K11, K12, K22, M11, M22 = kernel("modal_KM")(n, args)
    shape = np.broadcast(K11, K12, K22, M11, M22).shape
    A = np.empty(shape + (2, 2))
    A[..., 0, 0] = K11 / M11
    A[..., 1, 1] = K22 / M22
    A[..., 0, 1] = A[..., 1, 0] = K12 / np.sqrt(M11 * M22)
    return np.sqrt(np.sort(np.linalg.eigvals(A).real, axis=-1))


def main() -> int:
    for name in ("omega2_coupled", "modal_KM", "charpoly", "bc_column"):
        kernel(name), kernel(name, "mpmath")  # warm the cache
    args = random_args(SETS)
    k = kernel("omega2_coupled")

    t_cf, (low, high) = best_of(lambda: k(1.0, args), 5)
    t_eig, eig = best_of(lambda: eig_baseline(1.0, args), 3)
    agree_cf = float(np.max(np.abs(np.stack([low, high], -1) / eig**2 - 1.0)))

    beam = paper_beam()
    cpu_det, t_det, modes = cpu_wall_best_of(lambda: find_roots(beam, 10, 30), 3)
    n = np.arange(1, 11, dtype=float)
    cpu_eig10, t_eig10, eig10 = cpu_wall_best_of(lambda: eig_baseline(n, beam_args(beam)), 50)
    ranked = np.sort(eig10.ravel())[:10]
    agree_det = max(abs(float(m.omega) / w - 1.0) for m, w in zip(modes, ranked, strict=True))

    result = {
        "description": __doc__.splitlines()[0],
        "closed_form": {
            "parameter_sets": SETS,
            "seconds": t_cf,
            "target_seconds": 1.0,
            "meets_target": t_cf < 1.0,
            "baseline": "numpy.linalg.eigvals of the 2x2 problem (K, M from kernel modal_KM)",
            "baseline_seconds": t_eig,
            "ratio_to_baseline": t_cf / t_eig,
            "max_relative_difference_omega2": agree_cf,
        },
        "determinant": {
            "roots": 10,
            "digits": 30,
            "seconds": t_det,
            "cpu_seconds": cpu_det,
            "target_seconds": 10.0,
            "meets_target": t_det < 10.0,
            "baseline": "numpy.linalg.eigvals of the 2x2 problems n = 1..10, double precision",
            "baseline_seconds": t_eig10,
            "baseline_cpu_seconds": cpu_eig10,
            "ratio_to_baseline": t_det / t_eig10,
            "max_relative_difference_to_baseline": agree_det,
        },
    }
    determinant = row(
        "determinant",
        cpu_s=cpu_det,
        wall_s=t_det,
        baseline=result["determinant"]["baseline"],
        baseline_cpu_s=cpu_eig10,
        baseline_wall_s=t_eig10,
        repeats=3,
        statistic="best",
    )
    write_result("frequencies", result, rows=[determinant])
    sys.stdout.write(json.dumps(result, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
