"""What every benchmark script shares: timing, the environment record and the result writer.

Results go to ``benchmarks/results/<name>.json`` with an ``environment`` entry
(:func:`environment`): the machine, the versions of Python and of the numerical libraries,
and how the seconds were measured.  Timings are wall-clock (:func:`time.perf_counter`),
best of several calls after one untimed warm-up call (:func:`best_time`), unless a script
says otherwise in ``timing``.
"""

from __future__ import annotations

import json
import os
import platform
import time
from collections.abc import Callable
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


def timed(fn: Callable[[], T]) -> tuple[T, float]:
    """``fn()`` and its wall time in s (one call, no warm-up)."""
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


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


def write_result(name: str, result: dict[str, Any], timing: str = WALL_BEST_OF) -> dict[str, Any]:
    """Write ``result`` plus its ``environment`` as indented JSON to ``results/<name>.json``.

    Returns the record written.
    """
    record = {**result, "environment": environment(timing)}
    atomic_write_text(RESULTS / f"{name}.json", json.dumps(record, indent=2) + "\n")
    return record


def show(record: dict[str, Any]) -> None:
    """Print a result record as indented JSON (what a script run from the shell prints)."""
    print(json.dumps(record, indent=2))
