"""``ftvib config``: not implemented yet."""

from __future__ import annotations

import argparse
import sys


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``config`` parser."""
    p = sub.add_parser("config", help="(not implemented yet)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Say that the command does not exist yet."""
    sys.stderr.write("ftvib: error: config: not implemented yet\n")
    return 2
