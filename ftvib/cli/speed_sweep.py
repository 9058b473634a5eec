"""``ftvib speed-sweep``: extreme responses and dynamic amplification against the speed."""

from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING

from ftvib.cli import cost
from ftvib.cli.moving_options import (
    add_moving_options,
    load_and_eccentricity,
    passage,
    print_amplification,
    print_resonant,
    speed_range,
    sweep_csv,
)
from ftvib.cli.options import (
    add_csv_argument,
    finish_parser,
    integer,
    print_result,
)
from ftvib.forced.damping import describe
from ftvib.input.config import Config
from ftvib.model.units import KP

if TYPE_CHECKING:
    from ftvib.forced.speed_sweep import SpeedSweep

#: Most speeds of a sweep (the cost guard, :mod:`ftvib.cli.cost`, bounds speeds x modes).
MAX_STEPS = 100_000
#: The field named when a result is not finite: the inputs that produce it.
FIELD = "load"


#: Number of speeds when ``--steps`` is not given.
DEFAULT_STEPS = 200


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``speed-sweep`` parser."""
    p = sub.add_parser(
        "speed-sweep",
        help="extreme responses and dynamic amplification over a range of speeds",
        description="Extremes of w, v, theta at a section for evenly spaced speeds, their "
        "amplification over the static response, resonant speeds and amplification peaks.",
    )
    add_moving_options(
        p,
        ("load", "eccentricity"),
        required=("load", "eccentricity"),
        helps={"eccentricity": 'e.g. "1 m"'},
    )
    p.add_argument("--from", dest="c_from", required=True, metavar="SPEED", help='e.g. "5 m/s"')
    p.add_argument("--to", dest="c_to", required=True, metavar="SPEED", help='e.g. "100 m/s"')
    p.add_argument(
        "--steps",
        default=str(DEFAULT_STEPS),
        metavar="N",
        help=f"number of speeds (default {DEFAULT_STEPS})",
    )
    add_moving_options(
        p,
        ("at", "after_exit", "modes", "damping"),
        helps={"after_exit": "free vibration after the load left (default 0 s)"},
    )
    add_csv_argument(p, "write speed, extremes and amplification per speed")
    finish_parser(p, run)


def run(args: argparse.Namespace) -> int:
    """Run the sweep and print it."""
    sw = compute(args)
    for warning in sw.warnings:
        sys.stderr.write(f"ftvib: warning: {warning}\n")
    if args.csv:
        sweep_csv(args.csv, sw, FIELD)
    print_result(sw.as_json(), FIELD, args.json, lambda: _print_text(sw))
    return 0


def compute(args: argparse.Namespace, config: Config | None = None) -> SpeedSweep:
    """Check the options of ``args`` and run the sweep, as ``ftvib speed-sweep`` does.

    ``args`` holds the options by their ``dest`` names (``load, eccentricity, c_from, c_to,
    steps, at, after_exit, modes, damping`` and, unless ``config`` is given, ``config``);
    every bad value raises the command's :class:`~ftvib.model.errors.InputError`.
    """
    import numpy as np

    from ftvib.forced.magnitude import check_moving_load
    from ftvib.forced.speed_sweep import speed_sweep

    P, e = load_and_eccentricity(args)
    c0, c1 = speed_range(args.c_from, args.c_to)
    steps = integer(args.steps, "--steps", 2, MAX_STEPS)
    opts = passage(args, config, any_supports=True)
    beam = opts.config.beam
    check_moving_load(beam, P, e, [c0, c1], speed_field="--to", t_after=opts.t_after)
    cost.check_histories(beam, [c0, c1], opts.modes, opts.t_after, histories=steps, field="--steps")
    speeds = np.linspace(c0, c1, steps)
    supports = opts.config.supports
    if supports is not None and not supports.is_paper:
        from ftvib.forced.supported import Options, supported_speed_sweep

        return supported_speed_sweep(beam, supports, (P, e), speeds, Options(**opts.keywords()))
    return speed_sweep(beam, P, e, speeds, **opts.keywords())


def _print_text(sw) -> None:  # noqa: ANN001 - a SpeedSweep
    c0, c1 = float(sw.speeds[0]), float(sw.speeds[-1])
    print(
        f"Speed sweep: P = {sw.P / KP:g} kp, e = {sw.e:g} m, section x = {sw.x:g} m, "
        f"{sw.speeds.size} speeds {c0:g}..{c1:g} m/s, "
        + (
            f"modes n = 1..{sw.modes}; "
            if sw.supports is None
            else f"{sw.modes} vertical + {2 * sw.modes} coupled exact modes on "
            f"{sw.supports.describe()}; "
        )
        + describe(sw.damping)
    )
    st = sw.static
    print(
        "Static reference: "
        + ", ".join(f"{q} = {st[q]['value']:.5g} (load at {st[q]['x_load']:.4g} m)" for q in st)
    )
    print_amplification(sw, sw.peaks, "static")
    print_resonant("Resonant speeds", sw.resonant_speeds)
