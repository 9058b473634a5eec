"""Helpers shared by the CLI sub-commands: the ``--config`` and ``--json`` options.

Every command that needs a beam calls :func:`add_config_argument` in its ``register`` and
:func:`load_from_args` in its ``run``; every command with machine-readable output calls
:func:`add_json_argument` and prints with :func:`print_json`.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from ftvib.input.config import Config, load_config
from ftvib.model.beam import Beam


def add_config_argument(parser: argparse.ArgumentParser) -> None:
    """Add ``--config FILE`` (default: the paper's bridge)."""
    parser.add_argument(
        "--config",
        metavar="FILE",
        default=None,
        help="TOML input file with a [beam] table (default: the paper's bridge; "
        "see `ftvib config --show`)",
    )


def load_from_args(args: argparse.Namespace) -> Config:
    """Load the input named by ``--config`` (the embedded default if it was not given).

    Raises
    ------
    ftvib.model.errors.InputError
        If the file is missing or invalid (the CLI prints one line and exits 2).
    """
    return load_config(getattr(args, "config", None))


def beam_from_args(args: argparse.Namespace) -> Beam:
    """The beam of ``--config`` (the paper's bridge if not given)."""
    return load_from_args(args).beam


def add_json_argument(parser: argparse.ArgumentParser) -> None:
    """Add ``--json`` (print machine-readable JSON on stdout instead of text)."""
    parser.add_argument("--json", action="store_true", help="print machine-readable JSON on stdout")


def _to_json(obj: Any) -> Any:
    if isinstance(obj, Path):
        return str(obj)
    tolist = getattr(obj, "tolist", None)  # numpy arrays and scalars, without importing numpy
    if callable(tolist):
        return tolist()
    raise TypeError(f"{type(obj).__name__} is not JSON serialisable")


def print_json(obj: Any) -> None:
    """Print ``obj`` as JSON on stdout: keys in insertion order, indent 2, no NaN/Infinity.

    numpy arrays and scalars and :class:`pathlib.Path` are converted; a NaN or infinite
    value raises :class:`ValueError` (it would not be valid JSON).
    """
    sys.stdout.write(json.dumps(obj, indent=2, allow_nan=False, default=_to_json) + "\n")
