"""The ``ftvib`` command line (also ``python -m ftvib``).

Each sub-command lives in its own module, which defines ``register(subparsers)`` (adds its
parser) and ``run(args) -> int``.  The modules are found through the entry-point group
``ftvib.commands`` declared in ``pyproject.toml``: the solver-stage commands live in
:mod:`ftvib.commands`, ``report`` in :mod:`ftvib.reports.command`.  This keeps the
dispatcher free of imports from later stages (data and imports flow derivation -> codegen
-> ftvib -> reports); only the package metadata composes them.

Exit status and stderr (never a traceback):

* 0: success (stderr may carry progress lines and cache notices).
* 2: bad input: :class:`ftvib.model.errors.InputError`, an argument error or an operating-system
  error (missing or unwritable file, full disk) print one line,
  ``ftvib: error: <field>: <problem>``; control characters and line breaks of user text
  in it are escaped, so it is always exactly one line.
* 1: a bug: any other exception prints one line, ``ftvib: internal error: ...``; set
  ``FTVIB_DEBUG=1`` to get the traceback instead.
* 130: interrupted (Ctrl-C).
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import warnings
from collections.abc import Sequence
from importlib import metadata

from ftvib.cache import CacheError
from ftvib.model.errors import InputError

ENTRY_POINT_GROUP = "ftvib.commands"


def command_modules() -> list[tuple[str, str]]:
    """``(name, module)`` of every registered sub-command, in the order declared."""
    eps = metadata.entry_points(group=ENTRY_POINT_GROUP)
    return [(ep.name, ep.value) for ep in eps]


def one_line(text: str) -> str:
    """Return ``text`` as exactly one printable line.

    Every non-printable character (line breaks, tabs, control characters, lone surrogates) is
    written as its Python escape, so that it prints as exactly one line.
    """
    return "".join(
        c if c.isprintable() else c.encode("unicode_escape", "backslashreplace").decode("ascii")
        for c in text
    )


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line on stderr and exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        sys.stderr.write(error_line(message))
        raise SystemExit(2)


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """Build the parser with every registered sub-command, or only with ``command``.

    A sub-command's module imports what its command runs, so registering only the one
    named on the command line (when it is a registered name; argparse matches sub-command
    names exactly) keeps the other commands' libraries out of a light command's start-up.
    The parser then reads that command line exactly as the full one does.
    """
    from ftvib import __version__

    parser = _Parser(prog="ftvib", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"ftvib {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    commands = command_modules()
    if not commands:
        parser.error("no sub-commands are registered: install ftvib (pip install .)")
    if command in {name for name, _ in commands}:
        commands = [(name, module) for name, module in commands if name == command]
    for _name, module in commands:
        importlib.import_module(module).register(sub)
    return parser


def _check_argv(parser: argparse.ArgumentParser, argv: Sequence[str]) -> None:
    """Refuse what a real command line cannot hold but a Python caller's list can.

    That is NUL characters (argv entries are C strings) and lone surrogates that are not the
    escapes of undecodable bytes (they cannot be file names).
    """
    for arg in argv:
        if "\x00" in arg:
            parser.error("an argument contains a NUL character")
        try:
            os.fsencode(arg)
        except UnicodeEncodeError:
            parser.error(f"argument {arg[:60]!r} is not valid text (a lone surrogate)")


#: Longest error line written to stderr, in characters.
MAX_MESSAGE_CHARS = 200


def error_line(text: str) -> str:
    """``ftvib: error: <text>`` on one line of at most :data:`MAX_MESSAGE_CHARS` characters."""
    line = f"ftvib: error: {one_line(text)}"
    if len(line) > MAX_MESSAGE_CHARS:
        line = line[: MAX_MESSAGE_CHARS - 3] + "..."
    return line + "\n"


def _role(args: argparse.Namespace, filename: object) -> str:
    """Return the role of the file an operating-system error names.

    One of ``config``, ``--out``, ``--csv``, ``FTVIB_CACHE_DIR`` or ``system`` (never the
    user's file name).
    """
    if filename is None:
        return "system"
    path = os.path.abspath(os.fsdecode(filename))  # type: ignore[arg-type]
    roles = [(getattr(args, "config", None), "config"), (getattr(args, "out", None), "--out")]
    roles += [(getattr(args, "csv", None), "--csv")]
    roles += [(os.environ.get("FTVIB_CACHE_DIR"), "FTVIB_CACHE_DIR")]
    for given, role in roles:
        if isinstance(given, (str, os.PathLike)) and given:
            root = os.path.abspath(os.fsdecode(given))
            if path == root or path.startswith(root.rstrip(os.sep) + os.sep):
                return role
    return "system"


def _shown(filename: object, limit: int = 120) -> str:
    name = os.fsdecode(filename) if isinstance(filename, (str, bytes, os.PathLike)) else ""
    return name if len(name) <= limit else "..." + name[-(limit - 3) :]


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status.

    The command runs with numerical warnings (numpy's ``RuntimeWarning``) silenced: a
    result that is not finite is refused by the printers (:mod:`ftvib.cli.options`), so
    the warnings would only repeat it on stderr.
    """
    given = sys.argv[1:] if argv is None else argv
    parser = build_parser(given[0] if given else None)
    if argv is not None:
        _check_argv(parser, argv)
    args = parser.parse_args(argv)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            return int(args.func(args) or 0)
    except InputError as exc:
        sys.stderr.write(error_line(str(exc)))
        return 2
    except KeyboardInterrupt:
        sys.stderr.write("ftvib: interrupted\n")
        return 130
    except BrokenPipeError:
        return 0
    except CacheError as exc:  # names the cache's role itself (FTVIB_CACHE_DIR)
        sys.stderr.write(error_line(f"{exc.filename}: {exc.strerror}"))
        return 2
    except OSError as exc:
        role = _role(args, exc.filename)
        name = _shown(exc.filename)
        sys.stderr.write(error_line(f"{role}: {name + ': ' if name else ''}{exc.strerror or exc}"))
        return 2
    except RecursionError:
        sys.stderr.write(error_line("input: nested too deeply"))
        return 2
    except Exception as exc:
        if os.environ.get("FTVIB_DEBUG"):
            raise
        what = f"{type(exc).__name__}: {exc}"
        sys.stderr.write(
            f"ftvib: internal error: {one_line(what)[:500]} "
            "(a bug: please report it; FTVIB_DEBUG=1 shows the traceback)\n"
        )
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
