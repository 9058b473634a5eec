"""``ftvib vehicle``: the sprung-mass vehicle of the ``[vehicle]`` table riding over the beam.

Integrates the vehicle-bridge interaction (:mod:`ftvib.vehicle`) and prints the extremes of
``w``, ``v``, ``theta`` at the section with those of the moving-force closed form of the
same weight (paper Eqs. 17-19), the body's largest acceleration and the range of the
contact force.  ``--speed``, ``--x`` and ``--modes`` override the table; the beam's modal
damping comes from ``[damping]`` if present, or from ``--damping RATIO`` (which overrides
it), and the moving force is the closed form with the same damping.  Text and JSON name
where every input came from.  A negative contact force (loss of contact, outside the
model) is reported on stderr.
"""

from __future__ import annotations

import argparse
import sys
import warnings
from typing import Any

from ftvib.cli.moving_options import (
    add_moving_options,
    after_exit,
    beam_origin,
    chosen_damping,
    damping_origin,
    history_columns,
    modes,
    origin,
    origins_line,
    section,
    speed,
)
from ftvib.cli.options import (
    add_config_argument,
    add_csv_argument,
    add_json_argument,
    load_from_args,
    print_result,
    write_csv,
)
from ftvib.forced.damping import describe
from ftvib.model.errors import InputError

#: The field named when a result is not finite: the inputs that produce it.
FIELD = "vehicle"


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``vehicle`` parser."""
    p = sub.add_parser(
        "vehicle",
        help="sprung-mass vehicle of the [vehicle] table riding over the beam (interaction)",
        description="Vehicle-bridge interaction: the [vehicle] table's sprung mass crossing "
        "the modal beam, compared with the moving force of the same weight.",
    )
    add_config_argument(p)
    add_moving_options(
        p,
        ("speed", "at", "modes", "after_exit", "damping"),
        helps={
            "speed": 'override the speed, e.g. "20 m/s"',
            "at": "section of w, v, theta (default midspan)",
            "after_exit": 'free vibration after the exit, e.g. "1 s"',
        },
        modes_default=16,
    )
    add_csv_argument(
        p,
        "write the histories (t, x_vehicle, phase, w, v, theta, y, acc, F and the "
        "moving force's w, v, theta)",
    )
    add_json_argument(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Integrate and print."""
    from ftvib.vehicle.compare import compare
    from ftvib.vehicle.integrate import DEFAULT_MODES, VehicleWarning, vehicle_response
    from ftvib.vehicle.model import MAX_MODES

    config = load_from_args(args)
    if config.vehicle is None:
        raise InputError(
            "vehicle",
            f"{config.source_name} has no [vehicle] table (see docs/vehicle.md for its keys)",
        )
    veh = config.vehicle.vehicle
    if args.speed is not None:
        veh = veh.with_(speed=speed(args.speed))
    x = config.vehicle.x
    if args.at is not None:
        x = section(args.at, config.beam, "--x")
    elif x is not None and not 0 <= x <= config.beam.span:
        raise InputError("vehicle.x", f"must lie in [0, {config.beam.span:g}] m (the span)")
    N = modes(args.modes, config.vehicle.modes or DEFAULT_MODES, MAX_MODES)
    t_after = after_exit(args.after_exit)
    damping = chosen_damping(args.damping, config.damping)
    origins = {
        "beam": beam_origin(config),
        "vehicle": "config [vehicle]",
        "speed": origin("--speed", args.speed is not None, "vehicle.speed", True),
        "section": origin("--x", args.at is not None, "vehicle.x", config.vehicle.x is not None),
        "modes": origin(
            "--modes", args.modes is not None, "vehicle.modes", bool(config.vehicle.modes)
        ),
        "damping": damping_origin(args.damping, config),
    }
    if origins["section"] == "default":
        origins["section"] = "default (midspan)"
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", VehicleWarning)
        try:
            resp = vehicle_response(
                config.beam, veh, x=x, modes=N, damping=damping, t_after_exit=t_after
            )
        except InputError as exc:
            raise _as_option(exc, args) from None
    cmp = compare(resp)
    summary = {**_summary(cmp), "inputs": {"config": config.source_name, **origins}}
    if args.csv:
        _write_csv(args.csv, cmp)

    def text() -> None:
        print(origins_line(config, origins))
        _print_text(cmp)

    print_result(summary, FIELD, args.json, text)
    for w in caught:
        if issubclass(w.category, VehicleWarning):
            sys.stderr.write(f"ftvib: warning: {w.message}\n")
    return 0


def _summary(cmp: Any) -> dict:
    from ftvib.forced.response import damping_summary

    resp = cmp.vehicle
    veh = resp.vehicle
    F = resp.extremes["F"]
    return {
        "vehicle": {
            "Mv": veh.Mv,
            "kv": veh.kv,
            "cv": veh.cv,
            "mw": veh.mw,
            "e": veh.e,
            "speed": veh.speed,
            "weight": veh.weight,
            "omega_v": veh.omega_v,
        },
        "x": resp.x,
        "modes": resp.modes,
        "bridge_damped": resp.damping is not None,
        "bridge": cmp.table(),
        "body": {
            "y_max": resp.extremes["y"].max.value,
            "y_min": resp.extremes["y"].min.value,
            "acc_max": resp.extremes["acc"].max.value,
            "acc_min": resp.extremes["acc"].min.value,
        },
        "contact_force": {"min": F.min.value, "max": F.max.value, "static": veh.weight},
        "contact_loss": resp.contact_loss,
        "solver": resp.solver,
        "damping": damping_summary(resp.damping),
    }


def _print_text(cmp: Any) -> None:
    resp = cmp.vehicle
    veh = resp.vehicle
    print(
        f"Vehicle: Mv = {veh.Mv:.6g} kg, kv = {veh.kv:.6g} N/m, cv = {veh.cv:.6g} N s/m, "
        f"mw = {veh.mw:.6g} kg, e = {veh.e:g} m, speed {veh.speed:g} m/s "
        f"(omega_v = {veh.omega_v:.4g} rad/s, weight {veh.weight:.6g} N)"
    )
    print(
        f"Section x = {resp.x:g} m; modes n = 1..{resp.modes}; passage "
        f"{resp.beam.span / veh.speed:.6g} s"
        + (f", then {resp.t_after_exit:g} s free vibration" if resp.t_after_exit else "")
        + (
            f"; beam: {describe(resp.damping)} (the moving force with the same damping)"
            if resp.damping is not None
            else "; beam undamped"
        )
    )
    print(f"{'':16}{'vehicle':>13}{'moving force':>14}{'ratio':>9}")
    units = {"w": "m", "v": "m", "theta": "rad"}
    for q, row in cmp.table().items():
        for kind in ("max", "min"):
            r = row[kind]
            label = f"{kind} {q} [{units[q]}]"
            ratio = "-" if r["ratio"] is None else f"{r['ratio']:.4f}"
            print(f"{label:<16}{r['vehicle']:>13.5g}{r['moving_force']:>14.5g}{ratio:>9}")
    print("(ratio '-': the moving-force extreme is below 1 % of its peak)")
    acc = resp.extremes["acc"]
    F = resp.extremes["F"]
    peak = max(abs(acc.max.value), abs(acc.min.value))
    print(f"Body: max |acceleration| {peak:.5g} m/s^2")
    print(
        f"Contact force: min {F.min.value:.6g} N, max {F.max.value:.6g} N "
        f"(static {veh.weight:.6g} N)"
    )


def _write_csv(path: str, cmp: Any) -> None:
    resp, force = cmp.vehicle, cmp.force
    header, cols = history_columns(resp, "x_vehicle")
    cols += [resp.y, resp.acc, resp.F, force.w, force.v, force.theta]
    header += ["y_m", "acc_m_s2", "F_N", "w_force_m", "v_force_m", "theta_force_rad"]
    write_csv(path, header, cols, FIELD)


def _as_option(exc: InputError, args: argparse.Namespace) -> InputError:
    """``exc`` naming the command-line option that set the input, where one did."""
    options = {"t_after_exit": "--after-exit"}
    if args.speed is not None:
        options["vehicle.speed"] = "--speed"
    field = options.get(exc.field)
    if field is None:
        return exc
    return InputError(field, exc.problem.replace(" (--after-exit in the CLI)", ""))
