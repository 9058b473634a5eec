"""``ftvib response``: the response at a section to one passage of the eccentric load.

Prints the extremes of ``w``, ``v`` and ``theta`` with the time, load position and phase at
which they occur, and the truncation estimate; ``--csv`` writes the time history.
"""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

from ftvib.cli import cost
from ftvib.cli.moving_options import (
    add_moving_options,
    load_and_eccentricity,
    passage,
    print_extremes,
    print_history,
    speed,
)
from ftvib.cli.options import (
    add_csv_argument,
    finish_parser,
)
from ftvib.forced.damping import describe
from ftvib.input.config import Config
from ftvib.model.units import KP

if TYPE_CHECKING:
    from ftvib.forced.response import Response

#: The field named when a result is not finite: the inputs that produce it.
FIELD = "load"


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``response`` parser."""
    p = sub.add_parser(
        "response",
        help="response w, v, theta at a section to a moving eccentric load",
        description="Response at a section (default midspan) to one passage of a constant "
        "force with eccentricity e at constant speed (paper Eqs. 16-19).",
    )
    add_moving_options(
        p,
        ("load", "eccentricity", "speed", "at", "after_exit", "modes", "damping"),
        required=("load", "eccentricity", "speed"),
    )
    add_csv_argument(p, "write the time history (t, x_load, phase, w, v, theta)")
    finish_parser(p, run)


def run(args: argparse.Namespace) -> int:
    """Compute and print the response."""
    resp = compute(args)
    print_history(args, resp, resp.summary(), FIELD, "x_load", lambda: _print_text(resp))
    return 0


def compute(args: argparse.Namespace, config: Config | None = None) -> Response:
    """Check the options of ``args`` and compute the response, as ``ftvib response`` does.

    ``args`` holds the options by their ``dest`` names (``load, eccentricity, speed, at,
    after_exit, modes, damping`` and, unless ``config`` is given, ``config``); every bad
    value raises the command's :class:`~ftvib.model.errors.InputError`.
    """
    from ftvib.forced.magnitude import check_moving_load
    from ftvib.forced.response import moving_load_response
    from ftvib.model.beam import MovingLoad

    P, e = load_and_eccentricity(args)
    c = speed(args.speed)
    opts = passage(args, config, any_supports=True)
    beam = opts.config.beam
    check_moving_load(beam, P, e, [c], speed_field="--speed", t_after=opts.t_after)
    cost.check_histories(beam, [c], opts.modes, opts.t_after)
    load = MovingLoad(P=P, e=e, speed=c)
    supports = opts.config.supports
    if supports is not None and not supports.is_paper:
        from ftvib.forced.supported import Options, supported_response

        return supported_response(beam, supports, load, Options(**opts.keywords()))
    return moving_load_response(beam, load, **opts.keywords())


def _print_text(resp) -> None:  # noqa: ANN001 - a Response
    ld = resp.load
    print(
        f"Load P = {ld.P / KP:g} kp ({ld.P:.6g} N), e = {ld.e:g} m, speed {ld.speed:g} m/s; "
        f"section x = {resp.x:g} m; passage {resp.beam.span / ld.speed:.6g} s"
        + (f", then {resp.t_after_exit:g} s free vibration" if resp.t_after_exit else "")
    )
    if resp.supports is not None:
        print(
            f"Modes: {resp.modes} vertical + {2 * resp.modes} coupled exact modes on "
            f"{resp.supports.describe()}; {describe(resp.damping)}"
        )
    else:
        print(f"Modes: n = 1..{resp.modes} (vertical + 2 coupled per n); {describe(resp.damping)}")
    print_extremes(resp, "x_load [m]")
