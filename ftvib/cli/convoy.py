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

from ftvib.cli import cost
from ftvib.cli.moving_options import (
    add_moving_options,
    beam_origin,
    damping_origin,
    origin,
    origins_line,
    passage,
    print_extremes,
    print_history,
    quantity,
    speed,
    speed_range,
)
from ftvib.cli.options import (
    add_csv_argument,
    finish_parser,
    integer,
    load_from_args,
    print_json,
)
from ftvib.forced.damping import describe
from ftvib.model.errors import InputError

#: Most speeds of ``--sweep`` (the cost guard, :mod:`ftvib.cli.cost`, bounds speeds x axles
#: x modes further).
MAX_STEPS = 5000
#: Default number of speeds of ``--sweep``.
DEFAULT_STEPS = 50
#: The field named when a result is not finite: the inputs that produce it.
FIELD = "loads"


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
    add_moving_options(
        p,
        ("eccentricity", "speed", "at", "after_exit", "modes", "damping"),
        helps={
            "eccentricity": "eccentricity of every axle of the --preset vehicle, "
            'e.g. "1 m" (default 0 m)',
            "speed": 'common speed, e.g. "20 m/s" (overrides loads.speed)',
            "after_exit": 'free vibration after the last axle left the span, e.g. "2 s" '
            "(default 0 s)",
        },
    )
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
    add_csv_argument(
        p,
        "write the time history (t, x_front, phase, w, v, theta); with --sweep the "
        "extremes and amplification per speed",
    )
    p.add_argument("--list-presets", action="store_true", help="list the vehicle presets and exit")
    finish_parser(p, run)


def run(args: argparse.Namespace) -> int:
    """Compute and print the convoy response (or list the presets)."""
    from ftvib.forced.magnitude import check_load_size, check_speeds
    from ftvib.input.loads import preset_convoy, presets
    from ftvib.loads.response import convoy_response

    cfg = load_from_args(args)
    known = cfg.loads.presets if cfg.loads is not None else presets()
    if args.list_presets:
        _list_presets(known, args.json)
        return 0
    c = None if args.speed is None else speed(args.speed)
    if args.preset is not None:
        e = 0.0
        if args.eccentricity is not None:
            e = quantity(args.eccentricity, "length", "--eccentricity")
        table_speed = cfg.loads.speed if cfg.loads is not None else None
        convoy = preset_convoy(args.preset, known, e, table_speed)
    else:
        if args.eccentricity is not None:
            raise InputError(
                "--eccentricity", "only with --preset (the [loads] table gives each vehicle's e)"
            )
        if cfg.loads is None:
            raise InputError(
                "loads", "no axles: give --preset NAME or a --config file with a [loads] table"
            )
        convoy = cfg.loads
    opts = passage(args, cfg, "--x")
    origins = {
        "beam": beam_origin(cfg),
        "axles": "option --preset" if args.preset is not None else "config [loads]",
    }
    for i, axle in enumerate(convoy.axles, start=1):
        check_load_size(axle.P, axle.e, FIELD, f"axle {i}: ")
    if args.sweep:
        from ftvib.cli.convoy_sweep import run_sweep

        if args.speed is not None:
            raise InputError("--speed", "not with --sweep (give --from and --to)")
        c0, c1 = speed_range(args.c_from, args.c_to)
        steps = integer(
            args.steps if args.steps is not None else DEFAULT_STEPS, "--steps", 2, MAX_STEPS
        )
        speeds, histories, field = [c0, c1], steps, "--steps"
        origins["speeds"] = "options --from, --to" + (
            ", --steps" if args.steps is not None else f" (default {DEFAULT_STEPS} steps)"
        )
    else:
        for opt, value in (("--from", args.c_from), ("--to", args.c_to), ("--steps", args.steps)):
            if value is not None:
                raise InputError(opt, "only with --sweep")
        if c is None and convoy.speed is None:
            raise InputError("--speed", 'is required (the input has no loads.speed), e.g. "20 m/s"')
        speeds, histories, field = (
            [c if c is not None else float(convoy.speed or 0.0)],
            1,
            "--modes",
        )
        origins["speed"] = origin("--speed", c is not None, "loads.speed", True)
    check_speeds(cfg.beam, speeds, "--to" if args.sweep else "--speed", opts.t_after)
    cost.check_histories(
        cfg.beam,
        speeds,
        opts.modes,
        opts.t_after,
        histories=histories,
        axles=len(convoy.axles),
        reach=convoy.length,
        field=field,
    )
    origins["section"] = origin("--x", args.at is not None) + ("" if args.at else " (midspan)")
    origins["modes"] = origin("--modes", args.modes is not None)
    origins["damping"] = damping_origin(args.damping, cfg)
    if args.sweep:
        return run_sweep(args, convoy, (c0, c1, steps), opts, origins)
    resp = convoy_response(cfg.beam, convoy, speed=c, **opts.keywords())
    summary = {**resp.summary(), "inputs": {"config": cfg.source_name, **origins}}

    def text() -> None:
        print(origins_line(cfg, origins))
        _print_text(resp)

    print_history(args, resp, summary, FIELD, "x_front", text)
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
    print_extremes(resp, "x_front [m]")
