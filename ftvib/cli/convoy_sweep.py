"""``ftvib convoy --sweep``: the convoy's extremes and dynamic amplification over speeds.

The computation is :func:`ftvib.loads.speed_sweep.convoy_speed_sweep` (the superposition of the
paper's Eqs. 17-19 over the axles, at each speed; the quasi-static reference superposes the
static influence lines).  The JSON output follows ``ftvib speed-sweep --json`` where it
applies (``section, modes, t_after_exit, speeds, w, v, theta, static, amplification,
resonant_speeds, peaks, damping``), with the convoy's ``axles`` and ``length`` instead of
``P`` and ``e``, and ``inputs`` naming where each input came from.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from typing import Any

from ftvib.cli.moving_options import (
    UNITS,
    Passage,
    origins_line,
    print_amplification,
    print_resonant,
    sweep_csv,
)
from ftvib.cli.options import print_result
from ftvib.forced.damping import describe
from ftvib.forced.response import damping_summary

#: The field named when a result is not finite: the inputs that produce it.
FIELD = "loads"


def sweep_json(
    sw: Any, convoy: Any, x: float, N: int, t_after: float, peaks: dict, res: list
) -> dict:
    """Return the JSON record of a convoy sweep (SI units: N, m, rad, s)."""
    return {
        "axles": convoy.describe(),
        "length": convoy.length,
        "section": x,
        "modes": N,
        "t_after_exit": t_after,
        "speeds": sw.speeds.tolist(),
        **{q: {k: v.tolist() for k, v in sw.extremes[q].items()} for q in UNITS},
        "static": sw.static,
        "amplification": {
            q: (None if a is None else a.tolist()) for q, a in sw.amplification.items()
        },
        "resonant_speeds": res,
        "peaks": peaks,
        "damping": damping_summary(sw.damping),
    }


def run_sweep(
    args: argparse.Namespace,
    convoy: Any,
    speeds: tuple[float, float, int],
    opts: Passage,
    origins: dict[str, str],
) -> int:
    """Run the convoy sweep of ``convoy`` on ``opts.config.beam`` and print it (text or JSON)."""
    import numpy as np

    from ftvib.forced.series import check_section
    from ftvib.forced.speed_sweep import _peaks, resonant_speeds
    from ftvib.loads.speed_sweep import convoy_speed_sweep

    c0, c1, steps = speeds
    cfg, N = opts.config, opts.modes
    beam = cfg.beam
    xs = check_section(beam, opts.x)
    keywords = replace(opts, x=xs).keywords()
    sw = convoy_speed_sweep(beam, convoy, np.linspace(c0, c1, steps), **keywords)
    peaks: dict[str, list[dict]] = {}
    memo: dict[float, dict] = {}
    for q in UNITS:
        amp = sw.amplification[q]
        if amp is None:
            peaks[q] = []
            continue

        def at(c: float, q: str = q) -> float:
            if c not in memo:  # one evaluation per speed for all q
                memo[c] = convoy_speed_sweep(beam, convoy, np.array([c]), **keywords).amplification
            return float(np.asarray(memo[c][q])[0])

        peaks[q], warnings = _peaks(sw.speeds, amp, at)
        for warning in warnings:
            sys.stderr.write(f"ftvib: warning: {q}: {warning}\n")
    res = resonant_speeds(beam, N, c1)
    out = sweep_json(sw, convoy, xs, N, opts.t_after, peaks, res)
    out["inputs"] = {"config": cfg.source_name, **origins}
    if args.csv:
        sweep_csv(args.csv, sw, FIELD)

    def text() -> None:
        print(origins_line(cfg, origins))
        print(
            f"Convoy speed sweep: {len(convoy.axles)} axles, length {convoy.length:g} m; section "
            f"x = {xs:g} m; {steps} speeds {c0:g}..{c1:g} m/s; modes n = 1..{N}; "
            f"{describe(sw.damping)}"
        )
        print(
            "Quasi-static envelope: "
            + ", ".join(
                f"{q} {sw.static[q]['min']:.5g}..{sw.static[q]['max']:.5g} {u}"
                for q, u in UNITS.items()
            )
        )
        print_amplification(sw, peaks, "quasi-static")
        print_resonant("Resonant speeds of one axle", res)

    print_result(out, FIELD, args.json, text)
    return 0
