r"""Bulk evaluation: the first 10 coupled frequencies of 10^6 parameter sets.

ftvib's path is :func:`ftvib.free.parametric.ranked_coupled_batch` (the guarded closed form
of :mod:`ftvib.free.closed_form`: natural units, envelope check, mode vectors, ranking).
The baseline, timed in the same run, is plain chunked numpy of the same closed form written
out by hand here (Eq. 11 as the quadratic ``M11 M22 w^4 - (K11 M22 + K22 M11) w^2 + K11 K22
- K12^2 = 0`` with the modal stiffness and mass of Sec. 2, lower root by Vieta), ranked the
same way; the script checks that both give the same frequencies (to 1e-12 relative) before
it times anything.

The parameter sets are the paper's beam with ``Jz``, ``Jd``, ``CM``, ``m`` and ``ThetaM``
each scaled by a factor drawn uniformly in ``[0.5, 2]`` (seed 13).  Each measurement runs
in a fresh child process (``multiprocessing``, spawn): CPU time (user + sys of the child,
:func:`resource.getrusage`), wall time, and the child's peak resident set size
(``ru_maxrss``), which includes the interpreter and numpy (measured alone as
``idle_rss_mib``); the system time and minor page faults of the computation are recorded
too (a page-fault-bound pass shows there).  Medians of :data:`REPEAT` runs.

Writes ``benchmarks/results/bulk.json``.  Run with ``python benchmarks/bench_bulk.py``
(a warm kernel cache is assumed, as for a user's second run).
"""

from __future__ import annotations

import multiprocessing as mp
import resource
import statistics
import time
from typing import Any

import numpy as np
from _results import row, show, write_result

#: Parameter sets, ranked frequencies per set, rows per baseline chunk.
SETS, COUNT, CHUNK = 1_000_000, 10, 1 << 14

#: Child processes per method.
REPEAT = 3

TIMING = (
    "each run in a fresh spawned child: CPU = user + sys of the child (resource.getrusage), "
    "wall = time.perf_counter, peak RSS = ru_maxrss of the child; medians of the repeats; "
    "each run is (cpu, wall, rss MiB, sys, minor faults)"
)


def parameter_sets(sets: int = SETS) -> tuple[Any, ...]:
    """The packed beam tuple with five fields as arrays of ``sets`` random values."""
    from ftvib import paper_beam
    from ftvib.free.sine_modes import beam_args

    rng = np.random.default_rng(13)
    args: list[Any] = list(beam_args(paper_beam()))
    for i in (4, 5, 6, 8, 9):  # Jz, Jd, CM, m, ThetaM
        args[i] = args[i] * rng.uniform(0.5, 2.0, sets)
    return tuple(args)


def plain_numpy(args: tuple[Any, ...], count: int = COUNT) -> np.ndarray:
    """The ranked frequencies by hand-written chunked numpy (the baseline)."""
    sets = max(np.size(a) for a in args)
    full = [np.broadcast_to(np.asarray(a, dtype=float), (sets,)) for a in args]
    out = np.empty((sets, count))
    n = np.arange(1, count + 1, dtype=float)[:, None]
    step = max(1, CHUNK // count)
    for i in range(0, sets, step):
        l, E, G, Jy, Jz, Jd, CM, zM, m, Th = (a[i : i + step] for a in full)
        k2 = (n * np.pi / l) ** 2  # (count, chunk)
        K11 = E * Jz * k2 * k2
        K12 = zM * K11
        K22 = (E * (CM + zM * zM * Jz) * k2 + G * Jd) * k2
        b = K11 * Th + K22 * m
        c = K11 * K22 - K12 * K12
        mt = m * Th
        upper = (b + np.sqrt(b * b - 4.0 * mt * c)) / (2.0 * mt)
        lower = c / (mt * upper)
        both = np.concatenate([lower, upper])
        both.sort(axis=0)
        out[i : i + step] = np.sqrt(both[:count]).T
    return out


def ftvib_path(args: tuple[Any, ...], count: int = COUNT) -> np.ndarray:
    """The ranked frequencies through ftvib's guarded closed form."""
    from ftvib.free.parametric import ranked_coupled_batch

    return ranked_coupled_batch(args, count)[0]


METHODS = {"ftvib": ftvib_path, "plain_numpy": plain_numpy}


def _child(method: str, queue: Any) -> None:
    args = parameter_sets() if method != "idle" else None
    t0, r0 = time.perf_counter(), resource.getrusage(resource.RUSAGE_SELF)
    if args is not None:
        METHODS[method](args)
    r1 = resource.getrusage(resource.RUSAGE_SELF)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    faults = r1.ru_minflt - r0.ru_minflt
    queue.put(
        (cpu, time.perf_counter() - t0, r1.ru_maxrss / 1024.0, r1.ru_stime - r0.ru_stime, faults)
    )


def measure(method: str, repeat: int = REPEAT) -> dict[str, Any]:
    """Medians of ``repeat`` child runs of ``method``: CPU s, wall s, peak RSS MiB."""
    ctx = mp.get_context("spawn")
    runs = []
    for _ in range(repeat):
        queue = ctx.Queue()
        proc = ctx.Process(target=_child, args=(method, queue))
        proc.start()
        runs.append(queue.get())
        proc.join()
    cpu, wall, rss, sys_cpu, faults = (statistics.median(r[k] for r in runs) for k in range(5))
    return {
        "cpu_seconds": cpu,
        "wall_seconds": wall,
        "peak_rss_mib": rss,
        "sys_seconds": sys_cpu,
        "minor_page_faults": faults,
        "runs": runs,
    }


def rows(result: dict[str, Any]) -> list[dict[str, Any]]:
    """The README row of a result (ftvib against plain chunked numpy, medians of the repeats)."""
    ours, base = result["ftvib"], result["plain_numpy"]
    return [
        row(
            "bulk",
            cpu_s=ours["cpu_seconds"],
            wall_s=ours["wall_seconds"],
            baseline="plain chunked numpy of the same closed form",
            baseline_cpu_s=base["cpu_seconds"],
            baseline_wall_s=base["wall_seconds"],
            repeats=result["repeat"],
            statistic="median",
            peak_mib=ours["peak_rss_mib"],
            baseline_peak_mib=base["peak_rss_mib"],
        )
    ]


def main() -> dict:
    """Check the baseline against ftvib on a slice, time both, write ``results/bulk.json``."""
    small = tuple(a[:20_000] if np.ndim(a) else a for a in parameter_sets())
    ref, base = ftvib_path(small), plain_numpy(small)
    agreement = float(np.max(np.abs(base / ref - 1.0)))
    if agreement > 1e-12:
        raise SystemExit(f"the baseline disagrees with ftvib: {agreement:.3g} relative")
    result: dict[str, Any] = {
        "case": f"first {COUNT} coupled frequencies of {SETS} parameter sets",
        "agreement_relative": agreement,
        "idle_rss_mib": measure("idle", 1)["peak_rss_mib"],
        **{name: measure(name) for name in METHODS},
        "goal": "ftvib CPU <= 2x plain numpy, peak RSS <= 300 MiB",
        "repeat": REPEAT,
    }
    result["ratio_cpu"] = result["ftvib"]["cpu_seconds"] / result["plain_numpy"]["cpu_seconds"]
    return write_result("bulk", result, TIMING, rows=rows(result))


if __name__ == "__main__":
    show(main())
