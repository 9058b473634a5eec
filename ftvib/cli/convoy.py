"""``ftvib convoy``: the response at a section to one passage of a convoy of axles.

The axles come from the ``[loads]`` table of ``--config`` (see :mod:`ftvib.loads.axles`), or from
one preset vehicle (``--preset NAME`` with ``--e``); ``--speed`` overrides the table's
speed.  The beam's modal damping is the config's ``[damping]`` table unless ``--damping
RATIO`` overrides it.  Prints the axles, then the extremes of ``w``, ``v`` and ``theta`` with
the time, front-axle position and phase at which they occur; ``--csv`` writes the time
history and ``--list-presets`` the presets (the package's and the file's
``[loads.presets]``).  ``--sweep --from SPEED --to SPEED [--steps N]`` runs the convoy
speed sweep instead (:func:`ftvib.loads.speed_sweep.convoy_speed_sweep`, output in
:mod:`ftvib.cli.convoy_sweep`).  Text and JSON name where every input came
from (option, config table or default).

Paper's equations: each axle is the moving load ``P``, ``e`` of Eq. (16); the response is
the superposition in time of the single-load modal solution, Eqs. (17)-(19), computed by
:mod:`ftvib.loads.response` (this module only reads options and prints).
"""

from __future__ import annotations

import argparse
import sys

from ftvib.cli.moving_options import (
    add_beam_options,
    add_damping_option,
    add_modes_option,
    after_exit,
    beam_origin,
    chosen_damping,
    damping_origin,
    integer,
    modes,
    origin,
    origins_line,
    positive,
    print_json,
    quantity,
    section,
    write_csv,
)
from ftvib.cli.options import load_from_args
from ftvib.forced.damping import describe
from ftvib.model.errors import InputError

#: Most speeds of ``--sweep`` (a sweep of 100 speeds of a 6-axle convoy takes about 2 s).
MAX_STEPS = 5000
#: Default number of speeds of ``--sweep``.
DEFAULT_STEPS = 50


def _default_modes_text() -> str:
    from ftvib.forced.series import DEFAULT_MODES

    return str(DEFAULT_MODES)


_DEFAULT_MODES_TEXT = _default_modes_text()


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``convoy`` parser."""
    p = sub.add_parser(
        "convoy",
        help="response w, v, theta at a section to a convoy of axles ([loads] or a preset)",
        description="Response at a section (default midspan) to one passage of a convoy of "
        "axles moving in the same direction at one speed (superposition of the paper's "
        "Eqs. 16-19).  The axles are the [loads] table of --config, or one --preset vehicle.",
    )
    p.add_argument(
        "--preset", metavar="NAME", help="one vehicle of this preset (see --list-presets)"
    )
    p.add_argument(
        "--e",
        "--eccentricity",
        dest="e",
        metavar="LENGTH",
        help='eccentricity of every axle of the --preset vehicle, e.g. "1 m" (default 0 m)',
    )
    p.add_argument(
        "--speed", metavar="SPEED", help='common speed, e.g. "20 m/s" (overrides loads.speed)'
    )
    p.add_argument(
        "--x", "--at", dest="at", metavar="LENGTH", help="section in [0, span] (default midspan)"
    )
    p.add_argument(
        "--after-exit",
        metavar="TIME",
        help='free vibration after the last axle left the span, e.g. "2 s" (default 0 s)',
    )
    add_modes_option(p)
    add_damping_option(p)
    p.add_argument(
        "--sweep",
        action="store_true",
        help="speed sweep: extremes and dynamic amplification for --steps speeds "
        "from --from to --to (instead of one passage at --speed)",
    )
    p.add_argument("--from", dest="c_from", metavar="SPEED", help='sweep start, e.g. "5 m/s"')
    p.add_argument("--to", dest="c_to", metavar="SPEED", help='sweep end, e.g. "50 m/s"')
    p.add_argument(
        "--steps",
        default=None,
        metavar="N",
        help=f"number of speeds of the sweep, 2..{MAX_STEPS} (default {DEFAULT_STEPS})",
    )
    p.add_argument(
        "--csv",
        metavar="FILE",
        help="write the time history (t, x_front, phase, w, v, theta); with --sweep the "
        "extremes and amplification per speed",
    )
    p.add_argument("--list-presets", action="store_true", help="list the vehicle presets and exit")
    add_beam_options(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Compute and print the convoy response (or list the presets)."""
    from ftvib.input.loads import preset_convoy, presets
    from ftvib.loads.response import convoy_response

    cfg = load_from_args(args)
    known = cfg.loads.presets if cfg.loads is not None else presets()
    if args.list_presets:
        _list_presets(known, args.json)
        return 0
    speed = None
    if args.speed is not None:
        speed = positive(quantity(args.speed, "speed", "--speed"), "--speed")
    if args.preset is not None:
        e = quantity(args.e, "length", "--e") if args.e is not None else 0.0
        table_speed = cfg.loads.speed if cfg.loads is not None else None
        convoy = preset_convoy(args.preset, known, e, table_speed)
    else:
        if args.e is not None:
            raise InputError("--e", "only with --preset (the [loads] table gives each vehicle's e)")
        if cfg.loads is None:
            raise InputError(
                "loads", "no axles: give --preset NAME or a --config file with a [loads] table"
            )
        convoy = cfg.loads
    N = modes(args.modes)
    t_after = after_exit(args.after_exit)
    x = section(args.at, cfg.beam)
    damping = chosen_damping(args.damping, cfg.damping)
    origins = {
        "beam": beam_origin(cfg),
        "axles": "option --preset" if args.preset is not None else "config [loads]",
    }
    if args.sweep:
        from ftvib.cli.convoy_sweep import run_sweep

        if args.speed is not None:
            raise InputError("--speed", "not with --sweep (give --from and --to)")
        c0 = positive(quantity(args.c_from, "speed", "--from"), "--from")
        c1 = positive(quantity(args.c_to, "speed", "--to"), "--to")
        if not c1 > c0:
            raise InputError("--to", "must be larger than --from")
        steps = integer(
            args.steps if args.steps is not None else DEFAULT_STEPS, "--steps", 2, MAX_STEPS
        )
        origins["speeds"] = "options --from, --to" + (
            ", --steps" if args.steps is not None else f" (default {DEFAULT_STEPS} steps)"
        )
    else:
        for opt, value in (("--from", args.c_from), ("--to", args.c_to), ("--steps", args.steps)):
            if value is not None:
                raise InputError(opt, "only with --sweep")
        if speed is None and convoy.speed is None:
            raise InputError("--speed", 'is required (the input has no loads.speed), e.g. "20 m/s"')
        origins["speed"] = origin("--speed", speed is not None, "loads.speed", True)
    origins["section"] = origin("--x", args.at is not None) + ("" if args.at else " (midspan)")
    origins["modes"] = origin("--modes", args.modes != _DEFAULT_MODES_TEXT)
    origins["damping"] = damping_origin(args.damping, cfg)
    if args.sweep:
        return run_sweep(args, cfg, convoy, (c0, c1, steps), x, N, t_after, damping, origins)
    resp = convoy_response(
        cfg.beam, convoy, speed=speed, x=x, modes=N, t_after_exit=t_after, damping=damping
    )
    if args.csv:
        write_csv(
            args.csv,
            ["t_s", "x_front_m", "phase", "w_m", "v_m", "theta_rad"],
            [resp.t, resp.x_front, resp.phase, resp.w, resp.v, resp.theta],
        )
    if args.json:
        print_json({**resp.summary(), "inputs": {"config": cfg.source_name, **origins}})
    else:
        print(origins_line(cfg, origins))
        _print_text(resp)
    if resp.truncation_estimate.warning:
        sys.stderr.write(
            f"ftvib: warning: the change from {resp.modes // 2} to {resp.modes} modes exceeds "
            f"{resp.truncation_estimate.tolerance:.0%} for some extreme; increase --modes\n"
        )
    return 0


def _list_presets(known: dict, as_json: bool) -> None:
    if as_json:
        print_json(
            {
                name: {
                    "description": p.description,
                    "source": p.source,
                    "axles": [{"P": a.P, "offset": a.offset, "e": a.e} for a in p.axles],
                }
                for name, p in known.items()
            }
        )
        return
    for name, p in known.items():
        loads = ", ".join(f"{a.P / 1e3:.4g}" for a in p.axles)
        offsets = ", ".join(f"{a.offset:.4g}" for a in p.axles)
        print(f"{name}: {p.description}")
        print(f"    axles [kN]: {loads}; at [m]: {offsets}")
        if p.source:
            print(f"    source: {p.source}")


def _print_text(resp) -> None:  # noqa: ANN001 - a ConvoyResponse
    cv = resp.convoy
    print(
        f"Convoy: {len(cv.axles)} axles, length {cv.length:g} m, speed {cv.speed:g} m/s; "
        f"section x = {resp.x:g} m; passage {resp.t_exit:.6g} s"
        + (f", then {resp.t_after_exit:g} s free vibration" if resp.t_after_exit else "")
    )
    print(f"{'vehicle':<22}{'axle':>5}{'P [kN]':>10}{'e [m]':>8}{'offset [m]':>12}")
    for a in cv.describe():
        print(
            f"{a['vehicle'][:21]:<22}{a['axle']:>5}{a['P'] / 1e3:>10.4g}{a['e']:>8.4g}{a['offset']:>12.4g}"
        )
    print(f"Modes: n = 1..{resp.modes} (vertical + 2 coupled per n); {describe(resp.damping)}")
    print(f"{'':16}{'extreme':>11}{'t [s]':>11}{'x_front [m]':>12}  phase    {'change N/2->N':>14}")
    units = {"w": "m", "v": "m", "theta": "rad"}
    for q, u in units.items():
        for kind in ("max", "min"):
            ex = resp.extremes[q].of(kind)
            rel = resp.truncation_estimate.changes[q].of(kind).relative
            label = f"{kind} {q} [{u}]"
            print(
                f"{label:<16}{ex.value:>11.5g}{ex.t:>11.5g}{ex.x_load:>12.5g}  {ex.phase:<8} {rel:>14.2e}"
            )
