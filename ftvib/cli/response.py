"""``ftvib response``: the response at a section to one passage of the eccentric load.

Prints the extremes of ``w``, ``v`` and ``theta`` with the time, load position and phase at
which they occur, and the truncation estimate; ``--csv`` writes the time history.
"""

from __future__ import annotations

import argparse

from ftvib.cli import cost
from ftvib.cli.moving_options import (
    add_moving_options,
    after_exit,
    chosen_damping,
    modes,
    print_extremes,
    quantity,
    section,
    speed,
    warn_truncation,
)
from ftvib.cli.options import (
    add_config_argument,
    add_json_argument,
    check_finite,
    load_from_args,
    print_json,
    write_csv,
)
from ftvib.forced.damping import describe
from ftvib.model.units import KP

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
    p.add_argument(
        "--csv", metavar="FILE", help="write the time history (t, x_load, phase, w, v, theta)"
    )
    add_config_argument(p)
    add_json_argument(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Compute and print the response."""
    from ftvib.forced.magnitude import check_moving_load
    from ftvib.forced.response import moving_load_response
    from ftvib.model.beam import MovingLoad

    P = quantity(args.load, "force", "--load")
    e = quantity(args.eccentricity, "length", "--eccentricity")
    c = speed(args.speed)
    N = modes(args.modes)
    t_after = after_exit(args.after_exit)
    config = load_from_args(args)
    beam = config.beam
    damping = chosen_damping(args.damping, config.damping)
    x = section(args.at, beam)
    check_moving_load(beam, P, e, [c], speed_field="--speed", t_after=t_after)
    cost.check_histories(beam, [c], N, t_after)
    resp = moving_load_response(
        beam,
        MovingLoad(P=P, e=e, speed=c),
        x=x,
        modes=N,
        t_after_exit=t_after,
        damping=damping,
    )
    summary = resp.summary()
    if args.csv:
        write_csv(
            args.csv,
            ["t_s", "x_load_m", "phase", "w_m", "v_m", "theta_rad"],
            [resp.t, resp.x_load, resp.phase, resp.w, resp.v, resp.theta],
            FIELD,
        )
    if args.json:
        print_json(summary, FIELD)
    else:
        check_finite(summary, FIELD)
        _print_text(resp)
    warn_truncation(resp)
    return 0


def _print_text(resp) -> None:  # noqa: ANN001 - a Response
    ld = resp.load
    print(
        f"Load P = {ld.P / KP:g} kp ({ld.P:.6g} N), e = {ld.e:g} m, speed {ld.speed:g} m/s; "
        f"section x = {resp.x:g} m; passage {resp.beam.span / ld.speed:.6g} s"
        + (f", then {resp.t_after_exit:g} s free vibration" if resp.t_after_exit else "")
    )
    print(f"Modes: n = 1..{resp.modes} (vertical + 2 coupled per n); {describe(resp.damping)}")
    print_extremes(resp, "x_load [m]")
