"""``ftvib response``: not implemented yet."""

from __future__ import annotations

import argparse
import sys


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``response`` parser."""
    p = sub.add_parser("response", help="(not implemented yet)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Say that the command does not exist yet."""
    sys.stderr.write("ftvib: error: response: not implemented yet\n")
    return 2
