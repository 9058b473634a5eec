"""``ftvib speed-sweep``: extreme responses and dynamic amplification against the speed."""

from __future__ import annotations

import argparse

from ftvib.cli.moving_options import (
    add_beam_options,
    add_damping_option,
    add_modes_option,
    after_exit,
    chosen_damping,
    integer,
    modes,
    positive,
    print_json,
    quantity,
    section,
    write_csv,
)
from ftvib.cli.options import load_from_args
from ftvib.forced.damping import describe
from ftvib.model.errors import InputError
from ftvib.model.units import KP


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``speed-sweep`` parser."""
    p = sub.add_parser(
        "speed-sweep",
        help="extreme responses and dynamic amplification over a range of speeds",
        description="Extremes of w, v, theta at a section for evenly spaced speeds, their "
        "amplification over the static response, resonant speeds and amplification peaks.",
    )
    p.add_argument("--load", required=True, metavar="FORCE", help='the force P, e.g. "1500 kp"')
    p.add_argument("--eccentricity", required=True, metavar="LENGTH", help='e.g. "1 m"')
    p.add_argument("--from", dest="c_from", required=True, metavar="SPEED", help='e.g. "5 m/s"')
    p.add_argument("--to", dest="c_to", required=True, metavar="SPEED", help='e.g. "100 m/s"')
    p.add_argument("--steps", default="200", metavar="N", help="number of speeds (default 200)")
    p.add_argument("--at", metavar="LENGTH", help="section, in [0, span] (default midspan)")
    p.add_argument(
        "--after-exit", metavar="TIME", help="free vibration after the load left (default 0 s)"
    )
    add_modes_option(p)
    add_damping_option(p)
    p.add_argument(
        "--csv", metavar="FILE", help="write speed, extremes and amplification per speed"
    )
    add_beam_options(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run the sweep and print it."""
    import numpy as np

    from ftvib.forced.speed_sweep import speed_sweep

    P = quantity(args.load, "force", "--load")
    e = quantity(args.eccentricity, "length", "--eccentricity")
    c0 = positive(quantity(args.c_from, "speed", "--from"), "--from")
    c1 = positive(quantity(args.c_to, "speed", "--to"), "--to")
    if c1 <= c0:
        raise InputError("--to", "must be larger than --from")
    steps = integer(args.steps, "--steps", 2, 100_000)
    N = modes(args.modes)
    t_after = after_exit(args.after_exit)
    config = load_from_args(args)
    beam = config.beam
    damping = chosen_damping(args.damping, config.damping)
    x = section(args.at, beam)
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
    if args.csv:
        # No amplification where the static response is zero (e.g. v and theta for e = 0):
        # an empty cell, not "nan".
        amp = {
            q: (
                sw.amplification[q]
                if sw.amplification[q] is not None
                else np.full(sw.speeds.size, "", dtype=object)
            )
            for q in ("w", "v", "theta")
        }
        cols = [sw.speeds]
        head = ["speed_m_s"]
        for q, u in (("w", "m"), ("v", "m"), ("theta", "rad")):
            cols += [sw.extremes[q].max, sw.extremes[q].min, amp[q]]
            head += [f"max_{q}_{u}", f"min_{q}_{u}", f"amplification_{q}"]
        write_csv(args.csv, head, cols)
    if args.json:
        print_json(sw.as_json())
        return 0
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
        print(f"{q}: largest amplification {a[i]:.4f} at {sw.speeds[i]:.4g} m/s; peaks: {peaks}")
    print(
        "Resonant speeds (n pi c / l = omega_n): "
        + ", ".join(f"{r['mode']} n={r['n']}: {r['speed']:.4g} m/s" for r in sw.resonant_speeds)
    )
    return 0
