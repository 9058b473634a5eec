"""The moving-load options of ``response``, ``speed-sweep``, ``table1``, ``convoy``, ``vehicle``.

Defined once, with their parsing and the output pieces those commands share.

:func:`add_moving_options` declares ``--load``, ``--eccentricity`` (alias ``--e``),
``--speed``, ``--at`` (alias ``--x``), ``--after-exit``, ``--modes`` and ``--damping``
(each command picks the ones it takes).  Quantities are unit strings read by
:func:`ftvib.model.units.parse_quantity` (``"1500 kp"``, ``"20 m/s"``); a bare number is an
error naming the expected unit.  Every bad value raises :class:`ftvib.model.errors.InputError`
with the option's name as the field.  No equation of the paper is implemented here.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from ftvib.cli.options import excerpt, integer, load_from_args, print_result, write_csv
from ftvib.input.config import Config
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.model.units import parse_quantity

#: Largest ``--modes`` accepted by the closed-form commands (the cost guard,
#: :mod:`ftvib.cli.cost`, bounds modes times samples further).
MAX_MODES = 1000

#: ``name -> (flags, metavar, help)`` of every moving-load option.
OPTIONS: dict[str, tuple[tuple[str, ...], str, str]] = {
    "load": (("--load",), "FORCE", 'the force P, e.g. "1500 kp"'),
    "eccentricity": (("--eccentricity", "--e"), "LENGTH", 'eccentricity e, e.g. "1 m"'),
    "speed": (("--speed",), "SPEED", 'speed, e.g. "20 m/s"'),
    "at": (("--at", "--x"), "LENGTH", "section, in [0, span] (default midspan)"),
    "after_exit": (
        ("--after-exit",),
        "TIME",
        'free vibration to follow after the load left the span, e.g. "2 s" (default 0 s)',
    ),
    "modes": (
        ("--modes",),
        "N",
        "half-wave numbers n = 1..N, each one vertical and two coupled modes (default {default})",
    ),
    "damping": (
        ("--damping",),
        "RATIO",
        'modal damping ratio of every mode, e.g. 0.02 or "2 %%" (overrides the '
        "config's [damping] table; default: that table, else undamped as in the paper)",
    ),
}


def default_modes() -> int:
    """Return the default ``--modes`` of the closed-form commands."""
    from ftvib.forced.series import DEFAULT_MODES

    return DEFAULT_MODES


def add_moving_options(
    p: argparse.ArgumentParser,
    names: tuple[str, ...],
    *,
    required: tuple[str, ...] = (),
    helps: dict[str, str] | None = None,
    modes_default: int | None = None,
) -> None:
    """Add the moving-load options ``names`` (keys of :data:`OPTIONS`) to ``p``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    names : tuple of str
        Which options, in the order of ``--help``.
    required : tuple of str
        The ones that must be given.
    helps : dict, optional
        Help texts replacing the defaults of :data:`OPTIONS` for this command.
    modes_default : int, optional
        The default of ``--modes`` shown in the help (default :func:`default_modes`).
    """
    for name in names:
        flags, metavar, text = OPTIONS[name]
        text = (helps or {}).get(name, text)
        if name == "modes":
            text = text.format(default=modes_default or default_modes())
        p.add_argument(*flags, dest=name, metavar=metavar, required=name in required, help=text)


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


def speed(text: str | None, field: str = "--speed") -> float:
    """Parse a speed option: a quantity > 0 m/s."""
    return positive(quantity(text, "speed", field), field)


def speed_range(c_from: str | None, c_to: str | None) -> tuple[float, float]:
    """``--from`` and ``--to`` of a speed sweep: two speeds > 0 with ``--to`` > ``--from``."""
    c0, c1 = speed(c_from, "--from"), speed(c_to, "--to")
    if not c1 > c0:
        raise InputError("--to", "must be larger than --from")
    return c0, c1


def section(text: str | None, beam: Beam, field: str = "--at") -> float | None:
    """``--at``: a position in ``[0, l]`` (``None`` for midspan)."""
    if text is None:
        return None
    x = quantity(text, "length", field)
    if x < 0 or x > beam.span:
        raise InputError(field, f"{excerpt(text)} is outside the span [0, {beam.span:g} m]")
    return x


def modes(text: str | int | None, default: int | None = None, high: int = MAX_MODES) -> int:
    """``--modes``: an integer in ``[1, high]`` (``default`` if not given)."""
    if text is None:
        return default or default_modes()
    return integer(text, "--modes", 1, high)


def after_exit(text: str | None) -> float:
    """``--after-exit``: a time >= 0 (default 0)."""
    if text is None:
        return 0.0
    t = quantity(text, "time", "--after-exit")
    if t < 0 or not math.isfinite(t):
        raise InputError("--after-exit", "must be a time >= 0")
    return t


def load_and_eccentricity(args: argparse.Namespace) -> tuple[float, float]:
    """``--load`` and ``--eccentricity``: the force ``P`` in N and ``e`` in m."""
    P = quantity(args.load, "force", "--load")
    return P, quantity(args.eccentricity, "length", "--eccentricity")


@dataclass(frozen=True)
class Passage:
    """The parsed options of a closed-form history (:func:`passage`).

    ``response``, ``speed-sweep`` and ``convoy`` share them.

    Attributes
    ----------
    config : Config
        The input file of ``--config``.
    modes : int
        ``--modes``.
    t_after : float
        ``--after-exit`` in s.
    damping : Damping or None
        ``--damping`` if given, else the config's ``[damping]``.
    x : float or None
        The section in m (``None`` for midspan).
    """

    config: Config
    modes: int
    t_after: float
    damping: Any
    x: float | None

    def keywords(self) -> dict[str, Any]:
        """Return the solvers' keyword arguments ``x, modes, t_after_exit, damping``."""
        return {
            "x": self.x,
            "modes": self.modes,
            "t_after_exit": self.t_after,
            "damping": self.damping,
        }


def passage(
    args: argparse.Namespace,
    config: Config | None = None,
    at_field: str = "--at",
    any_supports: bool = False,
) -> Passage:
    """Parse the options of a closed-form history into a :class:`Passage`.

    In this order: ``--modes``, ``--after-exit``, ``--config`` (unless ``config`` is given;
    ``any_supports``: the command solves any ``[supports]``), ``--damping`` and the section
    ``--at`` (named ``at_field``).
    """
    N = modes(args.modes)
    t_after = after_exit(args.after_exit)
    config = config if config is not None else load_from_args(args, any_supports)
    damping = chosen_damping(args.damping, config.damping)
    return Passage(config, N, t_after, damping, section(args.at, config.beam, at_field))


def chosen_damping(text: str | None, from_config: Any) -> Any:
    """``--damping RATIO`` if given (one ratio for all modes), else the config's [damping]."""
    if text is None:
        return from_config
    from ftvib.input.damping import damping_option

    return damping_option(text)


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


#: The responses and their units.
UNITS = {"w": "m", "v": "m", "theta": "rad"}


def print_extremes(resp: Any, position: str) -> None:
    """Print the table of extremes of ``w, v, theta`` of a single-load or a convoy response.

    Its columns: value, time, load position, phase, change from ``N/2`` to ``N`` modes.
    """
    print(f"{'':16}{'extreme':>11}{'t [s]':>11}{position:>12}  phase    {'change N/2->N':>14}")
    for q, u in UNITS.items():
        for kind in ("max", "min"):
            ex = resp.extremes[q].of(kind)
            rel = resp.truncation_estimate.changes[q].of(kind).relative
            label = f"{kind} {q} [{u}]"
            print(
                f"{label:<16}{ex.value:>11.5g}{ex.t:>11.5g}{ex.x_load:>12.5g}  {ex.phase:<8} {rel:>14.2e}"
            )


def warn_truncation(resp: Any) -> None:
    """Print the stderr warning when the change from ``N/2`` to ``N`` modes exceeds the tolerance."""
    if resp.truncation_estimate.warning:
        sys.stderr.write(
            f"ftvib: warning: the change from {resp.modes // 2} to {resp.modes} modes exceeds "
            f"{resp.truncation_estimate.tolerance:.0%} for some extreme; increase --modes\n"
        )


def history_columns(resp: Any, position: str) -> tuple[list[str], list[Any]]:
    """Return the header and columns of a history's ``--csv``.

    The columns: ``t``, the load position (the attribute ``position`` of ``resp``, in m),
    phase, ``w, v, theta``.
    """
    header = ["t_s", f"{position}_m", "phase", *(f"{q}_{u}" for q, u in UNITS.items())]
    return header, [resp.t, getattr(resp, position), resp.phase, resp.w, resp.v, resp.theta]


def print_history(
    args: argparse.Namespace,
    resp: Any,
    summary: dict,
    field: str,
    position: str,
    text: Callable[[], object],
) -> None:
    """Print the output of one history.

    ``--csv`` (:func:`history_columns`), then ``summary`` as JSON or the text of ``text()``
    (:func:`~ftvib.cli.options.print_result`), then the truncation warning.
    """
    if args.csv:
        write_csv(args.csv, *history_columns(resp, position), field)
    print_result(summary, field, args.json, text)
    warn_truncation(resp)


def print_amplification(sw: Any, peaks: dict[str, list[dict]], reference: str) -> None:
    """Print one line per response of a speed sweep: its largest amplification and peaks.

    ``reference`` names the static reference where it is zero (no amplification).
    """
    import numpy as np

    for q in UNITS:
        a = sw.amplification[q]
        if a is None:
            print(f"{q}: {reference} response is zero; no amplification")
            continue
        i = int(np.argmax(a))
        text = (
            ", ".join(f"{p['speed']:.4g} m/s ({p['amplification']:.4f})" for p in peaks[q])
            or "none"
        )
        print(
            f"{q}: largest amplification on the grid {a[i]:.4f} at {sw.speeds[i]:.4g} m/s; "
            f"peaks (refined between grid points): {text}"
        )


def print_resonant(label: str, resonant: list[dict]) -> None:
    """Print the line of resonant speeds, ``<label> (n pi c / l = omega_n): ...``.

    Exact modes of other supports have ``n`` None: their speed is that of the mode's
    dominant wave (:func:`ftvib.forced.supported.resonant_speeds`).
    """
    if any(r["n"] is None for r in resonant):
        print(
            f"{label} (c |Im lambda| = omega of each mode's dominant wave): "
            + ", ".join(
                f"{r['mode']} {r['omega']:.5g} rad/s: {r['speed']:.4g} m/s" for r in resonant
            )
        )
        return
    print(
        f"{label} (n pi c / l = omega_n): "
        + ", ".join(f"{r['mode']} n={r['n']}: {r['speed']:.4g} m/s" for r in resonant)
    )


def sweep_csv(path: str, sw: Any, field: str) -> None:
    """Write a speed sweep (single load or convoy): speed, extremes and amplification.

    No amplification where the static response is zero (e.g. ``v`` and ``theta`` for
    ``e = 0``): an empty cell, not ``nan``.
    """
    import numpy as np

    cols: list = [sw.speeds]
    head = ["speed_m_s"]
    for q, u in UNITS.items():
        amp = sw.amplification[q]
        cols += [
            sw.extremes[q].max,
            sw.extremes[q].min,
            amp if amp is not None else np.full(sw.speeds.size, "", dtype=object),
        ]
        head += [f"max_{q}_{u}", f"min_{q}_{u}", f"amplification_{q}"]
    write_csv(path, head, cols, field)
