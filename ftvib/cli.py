"""The ``ftvib`` command line (also ``python -m ftvib``).

Each sub-command lives in its own module, which defines ``register(subparsers)`` (adds its
parser) and ``run(args) -> int``.  The modules are found through the entry-point group
``ftvib.commands`` declared in ``pyproject.toml``: the solver-stage commands live in
:mod:`ftvib.commands`, ``report`` in :mod:`ftvib.reports.command`.  This keeps the
dispatcher free of imports from later stages (data and imports flow derivation -> codegen
-> ftvib -> reports); only the package metadata composes them.  Bad input never gives a
traceback: :class:`ftvib.errors.InputError` and argument errors print one line on stderr,
``ftvib: error: <field>: <problem>``, and exit with status 2.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence
from importlib import metadata

from ftvib.errors import InputError

ENTRY_POINT_GROUP = "ftvib.commands"


def command_modules() -> list[tuple[str, str]]:
    """``(name, module)`` of every registered sub-command, in the order declared."""
    eps = metadata.entry_points(group=ENTRY_POINT_GROUP)
    return [(ep.name, ep.value) for ep in eps]


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line on stderr and exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        sys.stderr.write(f"ftvib: error: {message}\n")
        raise SystemExit(2)


def build_parser() -> argparse.ArgumentParser:
    """Build the parser with every registered sub-command."""
    from ftvib import __version__

    parser = _Parser(prog="ftvib", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"ftvib {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    commands = command_modules()
    if not commands:
        parser.error("no sub-commands are registered: install ftvib (pip install .)")
    for _name, module in commands:
        importlib.import_module(module).register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except InputError as exc:
        sys.stderr.write(f"ftvib: error: {exc}\n")
        return 2
    except KeyboardInterrupt:
        sys.stderr.write("ftvib: interrupted\n")
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
