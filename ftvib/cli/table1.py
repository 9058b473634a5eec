"""``ftvib table1``: the paper's Table 1 recomputed beside the printed values."""

from __future__ import annotations

import argparse

from ftvib.cli import cost
from ftvib.cli.moving_options import add_moving_options, modes
from ftvib.cli.options import (
    beam_from_args,
    finish_parser,
    print_result,
)

#: The field named when a result is not finite.
FIELD = "beam"


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``table1`` parser."""
    p = sub.add_parser(
        "table1",
        help="the 18 load cases of the paper's Table 1, computed beside the printed values",
        description="Maximum midspan w, extreme (negative) v and maximum theta while the load "
        "crosses, for the 18 cases of Table 1, with the printed values and relative deviations.",
    )
    add_moving_options(p, ("modes",))
    finish_parser(p, run)


def run(args: argparse.Namespace) -> int:
    """Compute and print Table 1."""
    from ftvib.paper.table1 import compute_table1, printed_table1

    N = modes(args.modes)
    beam = beam_from_args(args)
    cases = printed_table1()
    cost.check_histories(beam, [float(cases.speed.min())], N, 0.0, histories=len(cases))
    rows = compute_table1(beam, modes=N)
    summary = {"rows": [r.as_json() for r in rows]}
    print_result(summary, FIELD, args.json, lambda: _print_text(rows, N))
    return 0


def _print_text(rows: list, N: int) -> None:
    print(f"Table 1 at midspan, modes n = 1..{N}; deviation = (computed - paper) / |paper|")
    print(
        f"{'P [kp]':>7} {'e [m]':>5} {'v [m/s]':>7} | {'max w [m]':>9} {'paper':>8} {'dev':>7}"
        f" | {'min v [m]':>9} {'paper':>8} {'dev':>7} | {'max th [rad]':>12} {'paper':>8} {'dev':>7}"
    )
    for r in rows:
        cells = []
        for q in ("w", "v", "theta"):
            p, d = r.paper[q], r.deviation[q]
            cells.append(
                f"{r.computed[q]:>{12 if q == 'theta' else 9}.5f} "
                f"{'-' if p is None else f'{p:.5f}':>8} {'-' if d is None else f'{d:+.1%}':>7}"
            )
        print(f"{r.P_kp:>7g} {r.e:>5g} {r.speed:>7g} | " + " | ".join(cells))
