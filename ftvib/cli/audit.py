"""``ftvib audit``: reproducibility audit of the paper's printed inputs, Table 1 and claims.

Runs :func:`ftvib.audit.run_audit` for the beam of ``--config`` (default the paper's
bridge) and prints the five parts (consistency, dependencies, fits, claims, variants) as
text, or with ``--json`` the audit document (:meth:`ftvib.audit.findings.AuditReport.to_json`).
"""

from __future__ import annotations

import argparse
import sys

from ftvib.cli.options import (
    finish_parser,
    load_from_args,
    print_json,
)


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``audit`` parser."""
    p = sub.add_parser(
        "audit",
        help="audit the paper: Table 1 consistency, dependencies, fits, claims, model variants",
        description="Reproducibility audit of the paper's printed inputs, Table 1 and claims: "
        "(1) Table 1 against itself, (2) the inputs each column depends on, (3) single-input "
        "fits of each column (values in the paper's units), (4) verdicts on the statements of "
        "Sec. 3.1, 3.2 and the Conclusions, (5) Table 1 under other readings of the text. "
        "Takes about 15 s.",
    )
    finish_parser(p, run)


def run(args: argparse.Namespace) -> int:
    """Run the audit and print it."""
    from ftvib.audit import run_audit
    from ftvib.audit.text import format_report

    config = load_from_args(args)
    report = run_audit(config)
    if args.json:
        print_json(report.to_json())
    else:
        sys.stdout.write(format_report(report, config.source_name))
    return 0
