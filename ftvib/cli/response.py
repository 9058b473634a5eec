"""``ftvib response``: the response at a section to one passage of the eccentric load.

Prints the extremes of ``w``, ``v`` and ``theta`` with the time, load position and phase at
which they occur, and the truncation estimate; ``--csv`` writes the time history.
"""

from __future__ import annotations

import argparse
import sys

from ftvib.cli.moving_options import (
    add_beam_options,
    add_damping_option,
    add_modes_option,
    after_exit,
    chosen_damping,
    modes,
    positive,
    print_json,
    quantity,
    section,
    write_csv,
)
from ftvib.cli.options import load_from_args
from ftvib.forced.damping import describe
from ftvib.model.units import KP


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``response`` parser."""
    p = sub.add_parser(
        "response",
        help="response w, v, theta at a section to a moving eccentric load",
        description="Response at a section (default midspan) to one passage of a constant "
        "force with eccentricity e at constant speed (paper Eqs. 16-19).",
    )
    p.add_argument("--load", required=True, metavar="FORCE", help='the force P, e.g. "1500 kp"')
    p.add_argument(
        "--eccentricity", required=True, metavar="LENGTH", help='eccentricity e, e.g. "1 m"'
    )
    p.add_argument("--speed", required=True, metavar="SPEED", help='speed, e.g. "20 m/s"')
    p.add_argument("--at", metavar="LENGTH", help="section, in [0, span] (default midspan)")
    p.add_argument(
        "--after-exit",
        metavar="TIME",
        help='free vibration to follow after the load left the span, e.g. "2 s" (default 0 s)',
    )
    add_modes_option(p)
    add_damping_option(p)
    p.add_argument(
        "--csv", metavar="FILE", help="write the time history (t, x_load, phase, w, v, theta)"
    )
    add_beam_options(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Compute and print the response."""
    from ftvib.forced.response import moving_load_response
    from ftvib.model.beam import MovingLoad

    P = quantity(args.load, "force", "--load")
    e = quantity(args.eccentricity, "length", "--eccentricity")
    c = positive(quantity(args.speed, "speed", "--speed"), "--speed")
    N = modes(args.modes)
    t_after = after_exit(args.after_exit)
    config = load_from_args(args)
    beam = config.beam
    damping = chosen_damping(args.damping, config.damping)
    x = section(args.at, beam)
    resp = moving_load_response(
        beam,
        MovingLoad(P=P, e=e, speed=c),
        x=x,
        modes=N,
        t_after_exit=t_after,
        damping=damping,
    )
    if args.csv:
        write_csv(
            args.csv,
            ["t_s", "x_load_m", "phase", "w_m", "v_m", "theta_rad"],
            [resp.t, resp.x_load, resp.phase, resp.w, resp.v, resp.theta],
        )
    if args.json:
        print_json(resp.summary())
    else:
        _print_text(resp)
    if resp.truncation_estimate.warning:
        sys.stderr.write(
            "ftvib: warning: the change from "
            f"{resp.modes // 2} to {resp.modes} modes exceeds "
            f"{resp.truncation_estimate.tolerance:.0%} for some extreme; increase --modes\n"
        )
    return 0


def _print_text(resp) -> None:  # noqa: ANN001 - a Response
    ld = resp.load
    print(
        f"Load P = {ld.P / KP:g} kp ({ld.P:.6g} N), e = {ld.e:g} m, speed {ld.speed:g} m/s; "
        f"section x = {resp.x:g} m; passage {resp.beam.span / ld.speed:.6g} s"
        + (f", then {resp.t_after_exit:g} s free vibration" if resp.t_after_exit else "")
    )
    print(f"Modes: n = 1..{resp.modes} (vertical + 2 coupled per n); {describe(resp.damping)}")
    header = (
        f"{'':16}{'extreme':>11}{'t [s]':>11}{'x_load [m]':>12}  phase    {'change N/2->N':>14}"
    )
    print(header)
    units = {"w": "m", "v": "m", "theta": "rad"}
    for q, u in units.items():
        for kind in ("max", "min"):
            ex = resp.extremes[q].of(kind)
            rel = resp.truncation_estimate.changes[q].of(kind).relative
            label = f"{kind} {q} [{u}]"
            print(
                f"{label:<16}{ex.value:>11.5g}{ex.t:>11.5g}{ex.x_load:>12.5g}  {ex.phase:<8} {rel:>14.2e}"
            )
