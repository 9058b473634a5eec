"""Options shared by the moving-load commands (``response``, ``table1``, ``speed-sweep``).

Quantities are unit strings read by :func:`ftvib.model.units.parse_quantity` (``"1500 kp"``,
``"20 m/s"``); a bare number is an error naming the expected unit.  Every bad value raises
:class:`ftvib.model.errors.InputError` with the option's name as the field.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.model.units import parse_quantity


def add_beam_options(p: argparse.ArgumentParser) -> None:
    """``--config FILE`` and ``--json``."""
    p.add_argument(
        "--config",
        metavar="FILE",
        default=None,
        help="TOML input file with a [beam] table (default: the paper's bridge)",
    )
    p.add_argument("--json", action="store_true", help="print machine-readable JSON on stdout")


def add_modes_option(p: argparse.ArgumentParser) -> None:
    """``--modes N``."""
    from ftvib.forced.series import DEFAULT_MODES

    p.add_argument(
        "--modes",
        default=str(DEFAULT_MODES),
        metavar="N",
        help=f"half-wave numbers n = 1..N, each one vertical and two coupled modes "
        f"(default {DEFAULT_MODES})",
    )


def add_damping_option(p: argparse.ArgumentParser) -> None:
    """``--damping RATIO``: one modal damping ratio for every mode, over ``[damping]``."""
    p.add_argument(
        "--damping",
        metavar="RATIO",
        help='modal damping ratio of every mode, e.g. 0.02 or "2 %%" (overrides the '
        "config's [damping] table; default: that table, else undamped as in the paper)",
    )


def quantity(text: str | None, kind: str, field: str) -> float:
    """Parse a unit string to SI (``InputError`` naming ``field`` otherwise)."""
    if text is None:
        raise InputError(field, "is required")
    return parse_quantity(text, kind, field)


def positive(value: float, field: str) -> float:
    """``value`` if it is > 0, else ``InputError``."""
    if not value > 0:
        raise InputError(field, "must be positive")
    return value


def section(text: str | None, beam: Beam) -> float | None:
    """``--at``: a position in ``[0, l]`` (``None`` for midspan)."""
    if text is None:
        return None
    x = quantity(text, "length", "--at")
    if x < 0 or x > beam.span:
        raise InputError("--at", f"{text!r} is outside the span [0, {beam.span:g} m]")
    return x


#: Largest ``--modes`` accepted (memory: three modes per half-wave, times the time grid).
MAX_MODES = 1000


def integer(text: str | int, field: str, low: int, high: int) -> int:
    """An integer option in ``[low, high]`` (``InputError`` naming ``field`` otherwise)."""
    try:
        value = int(str(text).strip())
    except ValueError:
        raise InputError(field, f"must be an integer (got {text!r})") from None
    if not low <= value <= high:
        raise InputError(field, f"must be between {low} and {high} (got {value})")
    return value


def modes(text: str | int) -> int:
    """``--modes``: an integer in ``[1, MAX_MODES]``."""
    return integer(text, "--modes", 1, MAX_MODES)


def after_exit(text: str | None) -> float:
    """``--after-exit``: a time >= 0 (default 0)."""
    if text is None:
        return 0.0
    t = quantity(text, "time", "--after-exit")
    if t < 0 or not math.isfinite(t):
        raise InputError("--after-exit", "must be a time >= 0")
    return t


def chosen_damping(text: str | None, from_config: Any) -> Any:
    """``--damping RATIO`` if given (one ratio for all modes), else the config's [damping]."""
    if text is None:
        return from_config
    from ftvib.input.damping import damping_option

    return damping_option(text)


def print_json(obj: Any) -> None:
    """JSON on stdout (indent 2; NaN is an error, numpy values are converted)."""

    def default(o: Any) -> Any:
        tolist = getattr(o, "tolist", None)
        if callable(tolist):
            return tolist()
        raise TypeError(f"{type(o).__name__} is not JSON serialisable")

    sys.stdout.write(json.dumps(obj, indent=2, allow_nan=False, default=default) + "\n")


def write_csv(path_text: str, header: list[str], columns: list[Any]) -> None:
    """Write columns to ``path_text`` atomically (floats with 17 significant digits)."""
    from ftvib.cache import atomic_write_text

    lines = [",".join(header)]
    for row in zip(*columns, strict=True):
        lines.append(",".join(v if isinstance(v, str) else repr(float(v)) for v in row))
    try:
        atomic_write_text(Path(path_text), "\n".join(lines) + "\n")
    except OSError as exc:
        raise InputError("--csv", f"cannot write {path_text}: {exc.strerror or exc}") from None


def origin(option: str, given: bool, config_key: str = "", in_config: bool = False) -> str:
    """Where an input came from: ``"option --x"``, ``"config <key>"`` or ``"default"``.

    ``given`` says whether the command-line option was used (it overrides the config);
    ``in_config`` whether the input file has ``config_key``.
    """
    if given:
        return f"option {option}"
    if in_config:
        return f"config {config_key}"
    return "default"


def beam_origin(config: Any) -> str:
    """Where the beam came from: the file's ``[beam]`` (and ``[section]``) or the default."""
    from ftvib.input.config import DEFAULT_NAME

    if config.source_name == DEFAULT_NAME:
        return "default (the paper's bridge)"
    return "config [beam] + [section]" if config.section is not None else "config [beam]"


def damping_origin(text: str | None, config: Any) -> str:
    """Where the damping came from: ``--damping``, the ``[damping]`` table, or undamped."""
    if text is not None:
        return "option --damping"
    if config.damping is not None:
        return "config [damping]"
    return "default (undamped, as the paper)"


def origins_line(config: Any, origins: dict[str, str]) -> str:
    """One text line naming the input file and the origin of each input."""
    return f"Inputs ({config.source_name}): " + "; ".join(
        f"{k} from {v}" for k, v in origins.items()
    )
