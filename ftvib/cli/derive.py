"""``ftvib derive``: the symbolic derivation and the audit of the paper's printed equations.

Prints, for each audited equation of the paper (Eqs. 5, 8, 9, 10, 11, 12, 16, 18, 19), its
label, what it is, the audit status (``identical``, ``equivalent`` or ``differs``), the
note and the derived equation in LaTeX (SymPy's printer).  ``--json`` prints
``{"equations": [{"label", "latex", "expression", "status", "note"}, ...]}``.  It loads every
step of the derivation (:mod:`ftvib.derivation.steps`): the first run derives the missing
steps with SymPy and caches each; later runs read the cache.
"""

from __future__ import annotations

import argparse
import sys
import time
from typing import Any

from ftvib.cli.options import add_json_argument, print_json


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``derive`` parser."""
    p = sub.add_parser(
        "derive",
        help="derive the equations of motion with SymPy and audit the paper's printed equations",
        description=__doc__.splitlines()[0],
    )
    add_json_argument(p)
    p.set_defaults(func=run)


def _progress() -> object:
    start = time.perf_counter()

    def report(step: str) -> None:
        sys.stderr.write(f"[{time.perf_counter() - start:6.1f} s] {step}\n")

    return report


def run(args: argparse.Namespace) -> int:
    """Derive (or load from the cache) and print the audited equations; return 0."""
    from ftvib.derivation.results import load

    derived = load(progress=_progress()).complete()  # type: ignore[arg-type]
    if args.json:
        print_json(as_json(derived.audit))
        return 0
    out = sys.stdout
    for a in derived.audit:
        out.write(f"Eq. ({a['label']}) {a['title']}: {a['status']}\n")
        out.write(f"  note:  {a['note']}\n")
        out.write(f"  latex: {a['latex']}\n\n")
    counts = {
        s: sum(a["status"] == s for a in derived.audit)
        for s in ("identical", "equivalent", "differs")
    }
    out.write(", ".join(f"{v} {k}" for k, v in counts.items()) + "\n")
    return 0


def as_json(audit: list[dict[str, Any]]) -> dict[str, Any]:
    """Return the content of ``ftvib derive --json``: the audited equations.

    ``audit`` is the ``audit`` of :func:`ftvib.derivation.results.load`; each entry has the keys
    ``label, latex, expression, status, note`` (the module docstring).
    """
    return {
        "equations": [
            {
                "label": a["label"],
                "latex": a["latex"],
                "expression": a["expression"],
                "status": a["status"],
                "note": a["note"],
            }
            for a in audit
        ]
    }
