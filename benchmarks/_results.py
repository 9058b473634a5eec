"""What every benchmark script shares: timing, the environment record and the result writer.

Results go to ``benchmarks/results/<name>.json`` with an ``environment`` entry
(:func:`environment`): the machine, the versions of Python and of the numerical libraries,
and how the seconds were measured.  Timings are wall-clock (:func:`time.perf_counter`),
best of several calls after one untimed warm-up call (:func:`best_time`), unless a script
says otherwise in ``timing``.

A result file may also carry ``rows``: the measurements behind the README's performance
table (one row of issue 13's table each, :data:`ROWS`), built with :func:`row` and written
with ``write_result(name, result, rows=[...])``.  A row holds the ftvib and the baseline
CPU (user + sys) and wall seconds of the same run; ``benchmarks/readme_table.py`` turns
the rows of every result file into the table and judges each against its goal here.
"""

from __future__ import annotations

import json
import os
import platform
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import Any, TypeVar

from ftvib.cache import atomic_write_text

#: The folder of the result files (kept in the repository).
RESULTS = Path(__file__).resolve().parent / "results"

#: The libraries whose versions are recorded.
LIBRARIES = ("ftvib", "numpy", "scipy", "sympy", "mpmath")

#: How the scripts measure time unless they say otherwise.
WALL_BEST_OF = "wall clock (time.perf_counter), best of the repeats after one untimed warm-up call"

T = TypeVar("T")


@dataclass(frozen=True)
class Row:
    """A row of the README's performance table: what is measured and its goal.

    The goal is met when every limit given holds: the ftvib seconds (CPU, or wall when
    ``goal_on == "wall"``) at most ``goal_seconds``, at most ``goal_ratio`` times the
    baseline's, and the peak memory at most ``goal_peak_mib``.
    """

    key: str
    what: str
    goal: str
    command: str
    goal_seconds: float | None = None
    goal_on: str = "cpu"
    goal_ratio: float | None = None
    goal_peak_mib: float | None = None


_COLD = "python benchmarks/bench_cold_start.py"
_STARTUP = "python benchmarks/bench_startup.py"

#: The rows of the README's performance table, in its order (the rows of issue 13's table).
ROWS: tuple[Row, ...] = (
    Row("cold-frequencies", "`ftvib frequencies`, empty cache", "≤ 4 s CPU", _COLD, 4.0),
    Row("cold-table1", "`ftvib table1`, empty cache", "≤ 4 s CPU", _COLD, 4.0),
    Row("cold-derive", "`ftvib derive`, empty cache", "≤ 10 s CPU", _COLD, 10.0),
    Row("cold-report", "`ftvib report`, empty cache", "≤ 25 s CPU", _COLD, 25.0),
    Row("audit", "`ftvib audit`, warm", "≤ 2 s CPU", "python benchmarks/bench_audit.py", 2.0),
    Row(
        "determinant",
        "`frequencies --method determinant --digits 30`, 10 roots, warm",
        "≤ 0.6 s CPU",
        "python benchmarks/bench_frequencies.py",
        0.6,
    ),
    Row(
        "bulk",
        "first 10 coupled frequencies of 10⁶ parameter sets (closed form)",
        "≤ 2 × baseline CPU, ≤ 300 MiB",
        "python benchmarks/bench_bulk.py",
        goal_ratio=2.0,
        goal_peak_mib=300.0,
    ),
    Row(
        "supports-sweep",
        "`speed-sweep` of 1000 speeds, 32 modes, three-span beam, warm",
        "≤ 2 s CPU",
        "python benchmarks/bench_supports_sweep.py",
        2.0,
    ),
    Row("startup-frequencies", "`ftvib frequencies`, warm", "≤ 0.3 s CPU", _STARTUP, 0.3),
    Row("startup-response", "`ftvib response`, warm", "≤ 0.3 s CPU", _STARTUP, 0.3),
    Row(
        "tests",
        "the test suite, fresh cache",
        "≤ 150 s wall",
        "python benchmarks/bench_tests.py",
        150.0,
        goal_on="wall",
    ),
)

#: :data:`ROWS` by key.
ROW_BY_KEY = {r.key: r for r in ROWS}


def row(
    key: str,
    *,
    cpu_s: float,
    wall_s: float,
    baseline: str,
    baseline_cpu_s: float | None,
    baseline_wall_s: float | None,
    repeats: int,
    statistic: str,
    peak_mib: float | None = None,
    baseline_peak_mib: float | None = None,
) -> dict[str, Any]:
    """One measured row of the performance table (``key`` one of :data:`ROWS`).

    Parameters
    ----------
    key
        The row's key in :data:`ROWS`.
    cpu_s, wall_s
        ftvib's CPU (user + sys, of the process or child that did the work) and wall seconds.
    baseline
        What the baseline is ("—" for none); its seconds are None when there is none.
    baseline_cpu_s, baseline_wall_s
        The baseline's CPU and wall seconds, measured in the same run.
    repeats
        How many timed repeats each number summarises.
    statistic
        How they are summarised ("median", "best", "single run").
    peak_mib, baseline_peak_mib
        Peak resident memory in MiB, where the goal has a memory limit.

    Returns
    -------
    dict
        The row as written to the result file.
    """
    if key not in ROW_BY_KEY:
        raise ValueError(f"unknown performance row {key!r}; known: {', '.join(ROW_BY_KEY)}")
    return {
        "row": key,
        "ftvib": {"cpu_s": cpu_s, "wall_s": wall_s, "peak_mib": peak_mib},
        "baseline": {
            "name": baseline,
            "cpu_s": baseline_cpu_s,
            "wall_s": baseline_wall_s,
            "peak_mib": baseline_peak_mib,
        },
        "repeats": repeats,
        "statistic": statistic,
    }


def timed(fn: Callable[[], T]) -> tuple[T, float]:
    """``fn()`` and its wall time in s (one call, no warm-up)."""
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def cpu_wall_best_of(fn: Callable[[], T], repeat: int) -> tuple[float, float, T]:
    """Smallest CPU (user + sys of this process) and wall times of ``repeat`` calls of ``fn``.

    Returns ``(cpu_s, wall_s, last result)``; no warm-up call.
    """
    best_cpu, best_wall, out = float("inf"), float("inf"), None
    for _ in range(repeat):
        c0, t0 = time.process_time(), time.perf_counter()
        out = fn()
        best_wall = min(best_wall, time.perf_counter() - t0)
        best_cpu = min(best_cpu, time.process_time() - c0)
    return best_cpu, best_wall, out  # type: ignore[return-value]


def best_of(fn: Callable[[], T], repeat: int) -> tuple[float, T]:
    """Smallest wall time of ``repeat`` calls of ``fn`` and its last result (no warm-up)."""
    best, out = float("inf"), None
    for _ in range(repeat):
        out, seconds = timed(fn)
        best = min(best, seconds)
    return best, out  # type: ignore[return-value]


def best_time(fn: Callable[[], object], repeat: int) -> float:
    """Best wall time of ``repeat`` calls after one untimed warm-up call."""
    fn()
    return best_of(fn, repeat)[0]


def _version(name: str) -> str | None:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return None


def environment(timing: str = WALL_BEST_OF) -> dict[str, Any]:
    """The machine, the library versions and the timing method, for a result file."""
    return {
        "machine": platform.machine(),
        "platform": platform.platform(),
        "cpu_count": os.cpu_count(),
        "python": platform.python_version(),
        **{name: _version(name) for name in LIBRARIES},
        "timing": timing,
    }


def write_result(
    name: str,
    result: dict[str, Any],
    timing: str = WALL_BEST_OF,
    rows: Sequence[dict[str, Any]] = (),
) -> dict[str, Any]:
    """Write ``result`` plus its ``environment`` as indented JSON to ``results/<name>.json``.

    ``rows`` (from :func:`row`) go under the key ``rows``, for ``readme_table.py``.
    Returns the record written.
    """
    record = {
        **result,
        **({"rows": list(rows)} if rows else {}),
        "environment": environment(timing),
    }
    atomic_write_text(RESULTS / f"{name}.json", json.dumps(record, indent=2) + "\n")
    return record


def show(record: dict[str, Any]) -> None:
    """Print a result record as indented JSON (what a script run from the shell prints)."""
    print(json.dumps(record, indent=2))
