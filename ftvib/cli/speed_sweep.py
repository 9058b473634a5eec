"""``ftvib speed-sweep``: extreme responses and dynamic amplification against the speed."""

from __future__ import annotations

import argparse
import sys

from ftvib.cli import cost
from ftvib.cli.moving_options import (
    add_moving_options,
    after_exit,
    chosen_damping,
    modes,
    quantity,
    section,
    speed_range,
    sweep_csv,
)
from ftvib.cli.options import (
    add_config_argument,
    add_json_argument,
    check_finite,
    integer,
    load_from_args,
    print_json,
)
from ftvib.forced.damping import describe
from ftvib.model.units import KP

#: Most speeds of a sweep (the cost guard, :mod:`ftvib.cli.cost`, bounds speeds x modes).
MAX_STEPS = 100_000
#: The field named when a result is not finite: the inputs that produce it.
FIELD = "load"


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
    p.add_argument("--steps", default="200", metavar="N", help="number of speeds (default 200)")
    add_moving_options(
        p,
        ("at", "after_exit", "modes", "damping"),
        helps={"after_exit": "free vibration after the load left (default 0 s)"},
    )
    p.add_argument(
        "--csv", metavar="FILE", help="write speed, extremes and amplification per speed"
    )
    add_config_argument(p)
    add_json_argument(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run the sweep and print it."""
    import numpy as np

    from ftvib.forced.magnitude import check_moving_load
    from ftvib.forced.speed_sweep import speed_sweep

    P = quantity(args.load, "force", "--load")
    e = quantity(args.eccentricity, "length", "--eccentricity")
    c0, c1 = speed_range(args.c_from, args.c_to)
    steps = integer(args.steps, "--steps", 2, MAX_STEPS)
    N = modes(args.modes)
    t_after = after_exit(args.after_exit)
    config = load_from_args(args)
    beam = config.beam
    damping = chosen_damping(args.damping, config.damping)
    x = section(args.at, beam)
    check_moving_load(beam, P, e, [c0, c1], speed_field="--to", t_after=t_after)
    cost.check_histories(beam, [c0, c1], N, t_after, histories=steps, field="--steps")
    sw = speed_sweep(
        beam,
        P,
        e,
        np.linspace(c0, c1, steps),
        x=x,
        modes=N,
        t_after_exit=t_after,
        damping=damping,
    )
    summary = sw.as_json()
    for warning in sw.warnings:
        sys.stderr.write(f"ftvib: warning: {warning}\n")
    if args.csv:
        sweep_csv(args.csv, sw, FIELD)
    if args.json:
        print_json(summary, FIELD)
        return 0
    check_finite(summary, FIELD)
    print(
        f"Speed sweep: P = {P / KP:g} kp, e = {e:g} m, section x = {sw.x:g} m, "
        f"{steps} speeds {c0:g}..{c1:g} m/s, modes n = 1..{N}; {describe(sw.damping)}"
    )
    st = sw.static
    print(
        "Static reference: "
        + ", ".join(f"{q} = {st[q]['value']:.5g} (load at {st[q]['x_load']:.4g} m)" for q in st)
    )
    for q in ("w", "v", "theta"):
        a = sw.amplification[q]
        if a is None:
            print(f"{q}: static response is zero; no amplification")
            continue
        i = int(np.argmax(a))
        peaks = (
            ", ".join(f"{p['speed']:.4g} m/s ({p['amplification']:.4f})" for p in sw.peaks[q])
            or "none"
        )
        print(
            f"{q}: largest amplification on the grid {a[i]:.4f} at {sw.speeds[i]:.4g} m/s; "
            f"peaks (refined between grid points): {peaks}"
        )
    print(
        "Resonant speeds (n pi c / l = omega_n): "
        + ", ".join(f"{r['mode']} n={r['n']}: {r['speed']:.4g} m/s" for r in sw.resonant_speeds)
    )
    return 0
