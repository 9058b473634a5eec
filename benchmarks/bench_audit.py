"""Timing of the whole reproducibility audit (:func:`ftvib.audit.run_audit`) for the paper's bridge.

Target: under 60 s on this machine (2 cores).  The baseline is one
:func:`ftvib.paper.table1.compute_table1` call (the 18 cases of Table 1 for one beam); the audit
costs a few hundred such evaluations (the single-input fits dominate), so the ratio says
how many Table 1 evaluations the audit is worth.  The kernels and the derivation are
generated beforehand (a warm cache), as for a user's second run.

Writes ``benchmarks/results/audit.json``: best-of-``repeat`` wall times, their ratio, the
time of each audit step and the number of findings.  Run with
``python benchmarks/bench_audit.py``.
"""

from __future__ import annotations

from _results import best_of, show, write_result

from ftvib import paper_beam
from ftvib.audit import run_audit
from ftvib.paper.table1 import compute_table1

REPEAT_BASELINE = 20
REPEAT_AUDIT = 2


def time_baseline(repeat: int = REPEAT_BASELINE) -> float:
    """Best wall time of one Table 1 evaluation for a beam not seen before (no cache hit)."""
    beam = paper_beam()
    fresh = (beam.with_(E=beam.E * (1.0 + 1e-6 * (i + 1))) for i in range(repeat))
    return best_of(lambda: compute_table1(next(fresh)), repeat)[0]


def time_audit(repeat: int = REPEAT_AUDIT) -> tuple[float, object]:
    """Best wall time of the whole audit, and the last report."""
    return best_of(lambda: run_audit(paper_beam()), repeat)


def main() -> dict:
    """Run the benchmark and write ``benchmarks/results/audit.json``."""
    compute_table1()  # warm the kernel cache
    baseline = time_baseline()
    seconds, report = time_audit()
    doc = report.to_json()
    result = {
        "case": "run_audit(paper_beam()): consistency, dependencies, fits, claims, variants",
        "audit_seconds": seconds,
        "baseline": "one compute_table1 call (18 cases) for a new beam",
        "baseline_seconds": baseline,
        "ratio": seconds / baseline,
        "target_seconds": 60.0,
        "step_seconds": report.seconds,
        "counts": {k: len(v) for k, v in doc.items()},
        "repeat": {"audit": REPEAT_AUDIT, "baseline": REPEAT_BASELINE},
    }
    return write_result("audit", result)


if __name__ == "__main__":
    show(main())
