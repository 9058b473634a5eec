"""``ftvib cache``: not implemented yet."""

from __future__ import annotations

import argparse
import sys


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``cache`` parser."""
    p = sub.add_parser("cache", help="(not implemented yet)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Say that the command does not exist yet."""
    sys.stderr.write("ftvib: error: cache: not implemented yet\n")
    return 2
