"""Helpers shared by every CLI sub-command: ``--config``, ``--json``, integers and outputs.

Every command that needs a beam gets ``--config`` (and ``--json``) from
:func:`finish_parser` (or :func:`add_config_argument`) in its ``register`` and calls
:func:`load_from_args` in its ``run``; every integer option is read by :func:`integer`;
every command with machine-readable output calls :func:`add_json_argument` and prints with
:func:`print_json`; every ``--csv`` is written by :func:`write_csv`.  The two printers are
the place where a result that is not a finite number is refused: a NaN or an infinity never
leaves with exit status 0, it becomes an :class:`~ftvib.model.errors.InputError` naming the
inputs (exit status 2).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from ftvib.input.config import Config, load_config
from ftvib.input.model import require_paper_model
from ftvib.input.supports import require_paper_supports
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.model.validate import check_int


def add_config_argument(parser: argparse.ArgumentParser) -> None:
    """Add ``--config FILE`` (default: the paper's bridge)."""
    parser.add_argument(
        "--config",
        metavar="FILE",
        default=None,
        help="TOML input file with a [beam] table (default: the paper's bridge; "
        "see `ftvib config --show`)",
    )


def load_from_args(
    args: argparse.Namespace, any_supports: bool = False, any_model: bool = False
) -> Config:
    """Load the input named by ``--config`` (the embedded default if it was not given).

    ``any_supports`` says that the command solves any ``[supports]``; the others refuse
    supports other than the paper's.  ``any_model`` says that it uses the energy terms of
    ``[model]``; the others refuse a ``[model]`` with a term in force.

    Raises
    ------
    ftvib.model.errors.InputError
        If the file is missing or invalid (the CLI prints one line and exits 2), or if it has
        ``[supports]`` other than the paper's, which the command does not yet solve
        (:func:`ftvib.input.supports.require_paper_supports`), or ``[model]`` terms it does
        not yet use (:func:`ftvib.input.model.require_paper_model`).
    """
    config = load_config(getattr(args, "config", None))
    command = str(getattr(args, "command", None) or "this command")
    if not any_supports:
        require_paper_supports(config.supports, command)
    if not any_model:
        require_paper_model(config.model, command)
    return config


def beam_from_args(args: argparse.Namespace) -> Beam:
    """Return the beam of ``--config`` (the paper's bridge if not given)."""
    return load_from_args(args).beam


def add_json_argument(parser: argparse.ArgumentParser) -> None:
    """Add ``--json`` (print machine-readable JSON on stdout instead of text)."""
    parser.add_argument("--json", action="store_true", help="print machine-readable JSON on stdout")


def add_csv_argument(parser: argparse.ArgumentParser, what: str) -> None:
    """Add ``--csv FILE``; ``what`` says what the file holds (its help)."""
    parser.add_argument("--csv", metavar="FILE", help=what)


def finish_parser(
    parser: argparse.ArgumentParser, run: Callable[[argparse.Namespace], int]
) -> None:
    """Add ``--config`` and ``--json`` and make ``run`` the command's function.

    The two options come last in the command's ``--help``.
    """
    add_config_argument(parser)
    add_json_argument(parser)
    parser.set_defaults(func=run)


def excerpt(text: object, limit: int = 40) -> str:
    """``repr`` of at most the first ``limit`` characters of ``text`` (``...`` if cut)."""
    s = str(text)
    return repr(s[:limit]) + ("..." if len(s) > limit else "")


def integer(text: object, field: str, low: int, high: int) -> int:
    """Parse an integer option or key in ``[low, high]`` (``InputError`` naming ``field`` otherwise).

    ``text`` is the command-line string (surrounding blanks allowed) or an int; the range
    check is :func:`ftvib.model.validate.check_int`.
    """
    if isinstance(text, int) and not isinstance(text, bool):
        return check_int(text, field, low, high)
    s = str(text).strip()
    if not (s.isascii() and s.lstrip("+-").isdigit()):
        raise InputError(field, f"must be an integer (got {excerpt(text)})")
    if len(s) > 30:
        raise InputError(field, f"must be between {low} and {high} (got {excerpt(s, 20)})")
    return check_int(int(s), field, low, high)


def check_finite(obj: Any, field: str, path: str = "") -> None:
    """Raise :class:`InputError` naming ``field`` if ``obj`` holds a NaN or an infinity.

    ``obj`` is a number, a numpy array or scalar, or dicts, lists and tuples of them
    (strings, booleans and ``None`` are ignored); ``path`` locates the value in messages.
    """
    if isinstance(obj, dict):
        for k, v in obj.items():
            check_finite(v, field, f"{path}.{k}" if path else str(k))
        return
    if isinstance(obj, (list, tuple)):
        for i, v in enumerate(obj):
            check_finite(v, field, f"{path}[{i}]")
        return
    tolist = getattr(obj, "tolist", None)  # numpy arrays and scalars, without importing numpy
    if callable(tolist) and not isinstance(obj, (str, bytes)):
        value = tolist()
        if isinstance(value, list):
            if getattr(obj, "dtype", None) is not None and obj.dtype.kind == "f":
                bad = [i for i, v in enumerate(obj.ravel().tolist()) if not math.isfinite(v)]
                if bad:
                    _not_finite(field, f"{path}[{bad[0]}]")
                return
            check_finite(value, field, path)
            return
        obj = value
    if isinstance(obj, float) and not math.isfinite(obj):
        _not_finite(field, path)


def _not_finite(field: str, where: str) -> None:
    raise InputError(
        field,
        f"the result {where or 'value'} is not a finite number: these inputs overflow "
        "double precision together (check their units and magnitudes)",
    )


def _to_json(obj: Any) -> Any:
    if isinstance(obj, Path):
        return str(obj)
    tolist = getattr(obj, "tolist", None)  # numpy arrays and scalars, without importing numpy
    if callable(tolist):
        return tolist()
    raise TypeError(f"{type(obj).__name__} is not JSON serialisable")


def print_json(obj: Any, field: str = "input") -> None:
    """Print ``obj`` as JSON on stdout: keys in insertion order, indent 2.

    numpy arrays and scalars and :class:`pathlib.Path` are converted.  A NaN or infinite
    value is refused before anything is printed (:func:`check_finite`, naming ``field``).
    """
    check_finite(obj, field)
    sys.stdout.write(json.dumps(obj, indent=2, allow_nan=False, default=_to_json) + "\n")


def json_data(obj: Any, field: str = "input") -> Any:
    """Return ``obj`` as the plain data that :func:`print_json` prints and ``json.load`` reads.

    Lists for tuples and numpy arrays, floats for numpy scalars, strings for paths; a NaN
    or infinite value is refused the same way (naming ``field``).
    """
    check_finite(obj, field)
    return json.loads(json.dumps(obj, allow_nan=False, default=_to_json))


def print_result(summary: Any, field: str, as_json: bool, text: Callable[[], object]) -> None:
    """Print ``summary`` as JSON (``--json``), else the text that ``text()`` prints.

    Either way a NaN or infinite value in ``summary`` is refused before anything is printed
    (:func:`check_finite`, naming ``field``).
    """
    if as_json:
        print_json(summary, field)
    else:
        check_finite(summary, field)
        text()


def write_text(path_text: str, text: str, field: str = "--csv") -> None:
    """Write ``text`` to the file ``path_text`` atomically (the previous file is kept on failure).

    An unwritable path is an :class:`InputError` naming ``field``, the option.
    """
    from ftvib.cache import atomic_write_text

    path = Path(path_text)
    if path.is_dir():
        raise InputError(field, f"{excerpt(path_text)} is a directory")
    try:
        atomic_write_text(path, text)
    except OSError as exc:
        raise InputError(
            field, f"cannot write {excerpt(path_text)}: {exc.strerror or exc}"
        ) from None


def write_csv(path_text: str, header: list[str], columns: list[Any], field: str = "input") -> None:
    """Write columns to ``path_text`` as ``--csv`` (floats with 17 significant digits).

    String cells are written as they are (an empty cell for "no value"); a NaN or infinite
    number is refused before the file is touched (naming ``field``).
    """
    for name, col in zip(header, columns, strict=True):
        if getattr(col, "dtype", None) is None or col.dtype.kind == "f":
            check_finite(col, field, name)
    lines = [",".join(header)]
    for row in zip(*columns, strict=True):
        lines.append(",".join(v if isinstance(v, str) else repr(float(v)) for v in row))
    write_text(path_text, "\n".join(lines) + "\n")
