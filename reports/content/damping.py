"""Report section "Damping" (beyond the paper), shown when [damping] is given.

The paper's model is undamped.  With a ``[damping]`` table every mode of Eq. (17) gets a
viscous modal ratio and the closed form of Eq. (19) its damped counterpart
(:mod:`ftvib.derivation.damped`; :mod:`ftvib.forced.damping` for the ratios).  The section shows
the ratios of the first modes, the dynamic amplification against the speed with and without
damping, and the effect on the extremes of a few Table 1 cases.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ftvib.forced.damping import Damping, describe
from ftvib.forced.response import moving_load_response
from ftvib.forced.speed_sweep import speed_sweep
from ftvib.free.sine_modes import coupled_modes, vertical_omegas
from ftvib.model.beam import MovingLoad
from ftvib.model.errors import InputError
from ftvib.model.units import KP
from ftvib.reports.content.base import ReportData, Section, percent, sci
from ftvib.reports.content.forced import SCALE, SYMBOL
from ftvib.reports.figcache import spec_figure

#: The section's title.
TITLE = "Beyond the paper: modal damping"

#: Half-wave numbers of the sweep and of the Table 1 cases (each extreme of the paper's
#: beam changes by < 1e-4 from 16 to 32).
MODES = 16
#: Speeds of the amplification curves, as multiples of the n = 1 vertical resonant speed.
SPEED_RANGE = (0.05, 1.5)
N_SPEEDS = 60
#: Vertical and coupled modes listed in the table of ratios.
LISTED = 4
#: The Table 1 cases compared (P in kp, e in m, speed in m/s).
CASES = ((1500.0, 1.0, 10.0), (1500.0, 1.0, 25.0), (50000.0, 2.0, 40.0))


def _ratio_rows(beam: Any, damping: Damping) -> list[list[Any]]:

    omega_w = vertical_omegas(beam, MODES)
    cm = coupled_modes(beam, MODES)
    zw = damping.vertical_ratios(omega_w)
    zc = damping.coupled_ratios(cm.omega)
    rows: list[list[Any]] = []
    for i in range(LISTED):
        rows.append(["vertical", i + 1, "", omega_w[i] / (2 * np.pi), zw[i]])
    order = np.argsort(cm.omega.ravel(), kind="stable")[:LISTED]
    for rank, flat in enumerate(order):
        n, j = divmod(int(flat), 2)
        rows.append(
            [
                f"coupled ({cm.branch(n, j)})",
                n + 1,
                rank + 1,
                cm.omega[n, j] / (2 * np.pi),
                zc[n, j],
            ]
        )
    return rows


def _sweeps(data: ReportData, damping: Damping) -> tuple[np.ndarray, Any, Any]:
    beam = data.beam
    c_res = float(vertical_omegas(beam, 1)[0]) * beam.span / np.pi
    speeds = np.linspace(*SPEED_RANGE, N_SPEEDS) * c_res
    P, e = 1500 * KP, 1.0
    undamped = data.step(
        f"speed sweep without damping ({N_SPEEDS} speeds)",
        lambda: speed_sweep(beam, P, e, speeds, modes=MODES),
    )
    damped = data.step(
        f"speed sweep with damping ({N_SPEEDS} speeds)",
        lambda: speed_sweep(beam, P, e, speeds, modes=MODES, damping=damping),
    )
    return speeds / c_res, undamped, damped


def _figure(alpha: np.ndarray, undamped: Any, damped: Any, damping: Damping) -> Any:
    series = []
    quantities = [q for q in ("w", "theta") if undamped.amplification[q] is not None]
    for p, q in enumerate(quantities):
        for sw, style, label in ((undamped, "dashed", "undamped"), (damped, "solid", "damped")):
            series.append(
                {
                    "x": alpha.tolist(),
                    "y": np.asarray(sw.amplification[q]).tolist(),
                    "panel": p,
                    "style": style,
                    "label": label if p == 0 else None,
                }
            )
    spec = {
        "series": series,
        "xlabel": "speed parameter $\\alpha = c / c_1$ (-)",
        "ylabel": [f"DAF of ${SYMBOL[q]}(\\ell/2)$ (-)" for q in quantities],
        "panels": len(quantities),
        "ncols": 1,
        "width": "column",
        "panel_height_cm": 3.8,
        "legend": "inside",
    }
    return spec_figure(
        "damping-amplification",
        "Dynamic amplification (largest midspan response during the passage over its "
        "static value) against the speed, $c_1 = \\omega_{k1}\\ell/\\pi$ the resonant "
        f"speed of the first vertical mode: undamped (dashed) and with {describe(damping)} "
        f"(solid); n = 1..{MODES}.",
        spec,
    )


def _case_rows(data: ReportData, damping: Damping) -> list[list[Any]]:

    rows = []
    for P_kp, e, c in CASES:
        load = MovingLoad(P=P_kp * KP, e=e, speed=c)
        r0 = moving_load_response(data.beam, load, modes=MODES)
        r1 = moving_load_response(data.beam, load, modes=MODES, damping=damping)
        row: list[Any] = [sci(P_kp), sci(e), sci(c)]
        for q, kind in (("w", "max"), ("v", "min"), ("theta", "max")):
            a, b = r0.extremes[q].of(kind).value, r1.extremes[q].of(kind).value
            row += [a * SCALE[q][0], b * SCALE[q][0], percent(b / a - 1 if a else None, 2)]
        rows.append(row)
    return rows


def build(data: ReportData) -> Section:
    """Build the damping section (only called when the input has a [damping] table)."""
    sec = Section("damping", TITLE)
    damping: Damping = data.config.damping
    sec.para(
        "The paper's model is undamped.  Here every mode of Eq. (17) carries a viscous "
        "modal damping ratio $\\zeta$, so each modal equation (18) reads "
        "$\\ddot q + 2\\zeta\\omega\\dot q + \\omega^2 q = f(t)$, and Duhamel's integral "
        "(19) is taken with the damped impulse response "
        "$e^{-\\zeta\\omega t}\\sin(\\omega_D t)/\\omega_D$, "
        "$\\omega_D = \\omega\\sqrt{1-\\zeta^2}$ (Chopra, Dynamics of Structures, 2012, "
        "Sec. 4.1); for critically damped and overdamped modes ($\\zeta \\ge 1$, as Rayleigh "
        "damping makes the upper modes) $\\sin(\\omega_D t)/\\omega_D$ continues to $t$ and "
        "to $\\sinh(\\omega\\sqrt{\\zeta^2-1}\\,t)/(\\omega\\sqrt{\\zeta^2-1})$.  The closed "
        "form stays exact; it is evaluated in a form without cancellation for small $\\zeta$ "
        "or near $\\zeta = 1$ and without overflow for long times.  "
        f"Damping used: {describe(damping)}."
    )
    try:
        ratio_rows = data.step(
            "damping ratios of the first modes", lambda: _ratio_rows(data.beam, damping)
        )
        alpha, undamped, damped = _sweeps(data, damping)
        cases = data.step("Table 1 cases with damping", lambda: _case_rows(data, damping))
    except InputError as exc:
        return sec.not_applied("damping", exc.field, exc.problem)
    sec.add(
        "table",
        caption="Damping ratios of the first vertical modes and of the lowest coupled "
        "modes (ranked by ascending frequency, the order of the [damping] table's "
        "coupled list).",
        columns=["mode", "$n$", "rank", "$f$ (Hz)", "$\\zeta$"],
        rows=ratio_rows,
        digits=4,
    )
    sec.figure(_figure(alpha, undamped, damped, damping))
    peak0 = float(np.max(undamped.amplification["w"]))
    peak1 = float(np.max(damped.amplification["w"]))
    sec.para(
        f"Over $0.05 \\le \\alpha \\le 1.5$ the largest amplification of $w$ is "
        f"{sci(peak0)} undamped and {sci(peak1)} damped ({percent(peak1 / peak0 - 1, 2)})."
    )
    cols = ["$P_z$ (kp)", "$e$ (m)", "$c$ (m/s)"]
    for q, head in (("w", "max $w$"), ("v", "min $v$"), ("theta", "max $\\vartheta$")):
        cols += [f"{head} ({SCALE[q][1]})", "damped", "change"]
    sec.add(
        "table",
        caption="Midspan extremes during the passage for some load cases of Table 1, "
        f"undamped (the paper's model) and damped; n = 1..{MODES}.",
        columns=cols,
        rows=cases,
        digits=4,
        size="footnotesize",
    )
    sec.summary.append(
        f"With {describe(damping)} the largest amplification of $w$ over the speed changes "
        f"from {sci(peak0)} to {sci(peak1)}."
    )
    return sec
