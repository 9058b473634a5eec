"""``ftvib sweep``: the first coupled frequencies as one beam parameter varies (Fig. 3).

``ftvib sweep --parameter Jz --from "0.8 m^4" --to "3.3 m^4" --steps 41`` prints the
``--count`` (default 3) lowest coupled frequencies ``omega_sigma_i``, ranked over all
``n`` and both branches (closed form, Eq. 11), for evenly spaced values of the parameter
with every other field at its value in ``--config`` (default: the paper's bridge).
``--from``/``--to`` are quantities with a unit ("2000 kp*s^2/m^2", "0.5 m^6"); without
them the range of :func:`ftvib.free.parametric.default_range` is used (``m``: 2000 to 2740
kp s^2/m^2 as in the paper; the others 0.5 to 2 times the basic value).  ``--hold CS``
holds ``CS = CM + zM^2 Jz`` instead of ``CM`` in a sweep of ``Jz`` or ``zM``.
``--csv FILE`` also writes the table as CSV.
"""

from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING

import numpy as np

from ftvib.cli import cost
from ftvib.cli.options import (
    add_csv_argument,
    beam_from_args,
    check_finite,
    excerpt,
    finish_parser,
    integer,
    print_result,
    write_text,
)
from ftvib.model.beam import BEAM_FIELDS
from ftvib.model.errors import InputError

if TYPE_CHECKING:
    from ftvib.free.parametric import Sweep

#: Defaults of the options.
DEFAULT_STEPS = 41
DEFAULT_COUNT = 3


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``sweep`` parser."""
    p = sub.add_parser(
        "sweep",
        help="coupled frequencies as one beam parameter varies (the paper's Fig. 3)",
        description=__doc__.splitlines()[0].split(": ", 1)[1],
    )
    p.add_argument(
        "--parameter",
        required=True,
        metavar="NAME",
        help=f"beam field to vary: {', '.join(BEAM_FIELDS)}",
    )
    p.add_argument(
        "--from", dest="start", metavar="QUANTITY", help='first value with unit, e.g. "0.8 m^4"'
    )
    p.add_argument(
        "--to", dest="stop", metavar="QUANTITY", help='last value with unit, e.g. "3.3 m^4"'
    )
    p.add_argument(
        "--steps",
        default=str(DEFAULT_STEPS),
        metavar="N",
        help=f"number of values (default {DEFAULT_STEPS})",
    )
    p.add_argument(
        "--count",
        default=str(DEFAULT_COUNT),
        metavar="K",
        help=f"ranked frequencies per value (default {DEFAULT_COUNT})",
    )
    p.add_argument(
        "--hold", default="CM", metavar="CM|CS", help="warping constant held fixed (default CM)"
    )
    add_csv_argument(p, "also write the table as CSV to FILE")
    finish_parser(p, run)


def run(args: argparse.Namespace) -> int:
    """Compute and print the sweep; return 0."""
    from ftvib.free.parametric import MAX_COUNT, MAX_STEPS, check_parameter, default_range, sweep
    from ftvib.model.units import parse_quantity

    try:
        parameter = check_parameter(args.parameter)
    except InputError as exc:
        raise InputError("--parameter", exc.problem) from None
    steps = integer(args.steps, "--steps", 2, MAX_STEPS)
    count = integer(args.count, "--count", 1, MAX_COUNT)
    cost.check_sweep(steps, count)
    if args.hold not in ("CM", "CS"):
        raise InputError("--hold", f"unknown value {excerpt(args.hold)}; choose CM or CS")
    beam = beam_from_args(args)
    kind = BEAM_FIELDS[parameter][0]
    if args.start is None or args.stop is None:
        lo, hi = default_range(parameter, beam)
    start = lo if args.start is None else parse_quantity(args.start, kind, "--from")
    stop = hi if args.stop is None else parse_quantity(args.stop, kind, "--to")
    if not start < stop:
        raise InputError(
            "--to", f"must be greater than --from ({excerpt(args.stop)} <= {excerpt(args.start)})"
        )
    try:
        result = sweep(parameter, np.linspace(start, stop, steps), beam, count, args.hold)
    except InputError as exc:
        if exc.field == parameter:
            raise InputError("--from/--to", exc.problem) from None
        raise
    summary = result.as_dict()
    if args.csv:
        check_finite(summary, "beam")
        write_text(args.csv, result.to_csv())
    print_result(summary, "beam", args.json, lambda: sys.stdout.write(_as_text(result)))
    return 0


def _as_text(result: Sweep) -> str:
    count = result.omega.shape[1]
    head = f"{result.parameter + ' [' + result.unit + ']':>18}"
    for i in range(1, count + 1):
        head += f"  {f'omega_sigma_{i} [rad/s]':>22}  {'mode':>6}"
    held = "CS = CM + zM^2 Jz" if result.hold == "CS" else "CM"
    lines = [
        f"First {count} coupled frequencies (closed form, ranked over all n and both branches) vs "
        f"{result.parameter}; other fields at their basic values, {held} held",
        "mode = n and branch (L lateral, T torsional)",
        head,
    ]
    for p, value in enumerate(result.values):
        row = f"{value:>18.8g}"
        for i in range(count):
            mode = f"{result.n[p, i]}{'L' if result.lateral[p, i] else 'T'}"
            row += f"  {result.omega[p, i]:>22.10g}  {mode:>6}"
        lines.append(row)
    change = ", ".join(
        f"omega_sigma_{i + 1} {100 * c:+.2f}%" for i, c in enumerate(result.relative_change())
    )
    lines.append(f"change from first to last value: {change}")
    return "\n".join(lines) + "\n"
