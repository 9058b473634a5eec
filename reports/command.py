"""``ftvib report``: not implemented yet (the reports stage registers it)."""

from __future__ import annotations

import argparse
import sys


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``report`` parser."""
    p = sub.add_parser("report", help="(not implemented yet)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Say that the command does not exist yet."""
    sys.stderr.write("ftvib: error: report: not implemented yet\n")
    return 2
