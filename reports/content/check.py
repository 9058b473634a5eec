"""Report section "Independent check": modal closed form against finite elements (Eq. 16).

No equation of the paper is implemented here.  The closed form (:mod:`ftvib.forced.response`,
:mod:`ftvib.paper.table1`: modal superposition with Duhamel's integral, Eqs. 17-19) and the
finite-element model (:mod:`ftvib.checks.beam_fe`: Hermite-cubic thin-walled beam elements integrated
by Newmark's average-acceleration method) share only the beam and load data.  Their
extremes are compared for all 18 load cases of Table 1, and the time histories of one case
are overlaid.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ftvib.checks.beam_fe import fem_extremes, fem_response
from ftvib.forced.response import moving_load_response
from ftvib.model.beam import MovingLoad
from ftvib.model.units import KP
from ftvib.reports.content.base import (
    ReportData,
    Section,
    percent,
    sci,
)
from ftvib.reports.content.forced import SCALE, history_spec, sampled, table1_rows
from ftvib.reports.figcache import spec_figure
from ftvib.reports.figures import Figure

#: The section's title.
TITLE = "Independent check: closed form against finite elements"

#: Finite-element resolution (the defaults of :func:`ftvib.checks.beam_fe.fem_response`).
N_ELEMENTS = 40
STEPS_PER_PASS = 2000
#: The case whose histories are overlaid: the paper's worst (heavy load, large e, 25 m/s).
HISTORY_CASE = (50000.0, 2.0, 25.0)
#: Samples of the closed-form history during the passage.
HISTORY_TIMES = 1001

#: Relative difference below which the check passes.  The FE validation tests observe
#: at most 1.1e-4 at this resolution for the paper's beam; 1e-3 leaves a margin.
AGREEMENT = 1e-3
#: Above :data:`AGREEMENT`, the worst case is rerun with twice the elements and steps; the
#: difference is the FE's discretisation error when it falls below this fraction of itself
#: (Newmark's method is second order in time: halving the step would quarter its error;
#: the sampled extremes converge more slowly, 0.14 % -> 0.084 % for the example plate girder).
REFINED_FALL = 0.75


def _fe_extremes(data: ReportData, rows: list[Any]) -> list[dict[str, float]]:
    """FE extremes of the Table 1 cases; one run per speed, scaled by linearity in P, e.

    ``w`` is proportional to ``P`` and independent of ``e``; ``v`` and ``theta`` are
    proportional to ``e P`` (Eq. 16 is linear, and the torque is the only load on the
    coupled block), so one run with ``P = 1 kp``, ``e = 1 m`` per speed gives every case.
    """

    def compute() -> dict[float, dict[str, float]]:
        out = {}
        for c in sorted({r.speed for r in rows}):
            load = MovingLoad(P=1.0 * KP, e=1.0, speed=c)
            out[c] = fem_extremes(data.beam, load, N_ELEMENTS, STEPS_PER_PASS)
        return out

    unit = data.step(
        f"finite elements: {len({r.speed for r in rows})} speeds ({N_ELEMENTS} elements, "
        f"{STEPS_PER_PASS} steps per passage)",
        compute,
    )
    res = []
    for r in rows:
        u = unit[r.speed]
        res.append(
            {
                "w": u["max_w"] * r.P_kp,
                "v": u["min_v"] * r.P_kp * r.e,
                "theta": u["max_theta"] * r.P_kp * r.e,
            }
        )
    return res


def _largest_difference(row: Any, fe: dict[str, float]) -> float:
    """Largest relative difference |FE - closed form| / |closed form| of ``w, v, theta``."""
    cf = row.computed
    return max(abs(fe[q] - cf[q]) / abs(cf[q]) if cf[q] else 0.0 for q in ("w", "v", "theta"))


def _refined_difference(data: ReportData, row: Any) -> float:
    """Return the largest difference of case ``row`` with twice the FE elements and time steps."""
    load = MovingLoad(P=row.P_kp * KP, e=row.e, speed=row.speed)
    fine = data.step(
        f"finite elements refined: {2 * N_ELEMENTS} elements, {2 * STEPS_PER_PASS} steps",
        lambda: fem_extremes(data.beam, load, 2 * N_ELEMENTS, 2 * STEPS_PER_PASS),
    )
    fe = {"w": fine["max_w"], "v": fine["min_v"], "theta": fine["max_theta"]}
    return _largest_difference(row, fe)


def _history_figure(data: ReportData) -> Figure:
    P_kp, e, c = HISTORY_CASE
    load = MovingLoad(P=P_kp * KP, e=e, speed=c)
    cf = data.step(
        "closed-form time history",
        lambda: moving_load_response(data.beam, load, n_times=HISTORY_TIMES),
    )
    fe = data.step(
        "finite-element time history",
        lambda: fem_response(data.beam, load, n_elements=N_ELEMENTS, steps_per_pass=STEPS_PER_PASS),
    )

    span = data.beam.span
    step = max(1, len(fe.t) // 40)
    curves = [
        (np.asarray(cf.x_load) / span, sampled(cf, 1), "solid", "closed form"),
        (np.asarray(fe.x_load[::step]) / span, sampled(fe, step), "points", "finite elements"),
    ]
    spec = history_spec(
        curves, "load position $c t / \\ell$ (-)", panel_height_cm=3.6, xlim=(0.0, 1.0)
    )
    return spec_figure(
        "check-histories",
        f"Midspan response to $P_z$ = {P_kp:g} kp, $e$ = {e:.2f} m, $c$ = {c:g} m/s during "
        "the passage: modal closed form (solid line) and finite elements "
        f"({N_ELEMENTS} elements, Newmark, {STEPS_PER_PASS} steps; every "
        f"{step}th step marked).",
        spec,
    )


def build(data: ReportData) -> Section:
    """Build the independent-check section."""
    sec = Section("check", TITLE)
    sec.para(
        "A second method solves Eq. (16) without modes, sine series or Duhamel's integral: "
        f"{N_ELEMENTS} Hermite-cubic thin-walled beam elements for $w$, $v$ and $\\vartheta$ "
        "(warping included, consistent mass, fork supports), integrated in time by "
        "Newmark's average-acceleration method with the moving force and torque "
        "distributed by the element's shape functions.  The only shared inputs are the "
        "beam and load data."
    )
    rows = table1_rows(data)
    fe = _fe_extremes(data, rows)
    cells = []
    worst = 0.0
    worst_row = rows[0]
    for r, f in zip(rows, fe, strict=True):
        row: list[Any] = [sci(r.P_kp), sci(r.e), sci(r.speed)]
        largest = _largest_difference(r, f)
        for q in ("w", "v", "theta"):
            row += [r.computed[q] * SCALE[q][0], f[q] * SCALE[q][0]]
        if largest > worst:
            worst, worst_row = largest, r
        row.append(percent(largest, 3))
        cells.append(row)
    cols = ["$P_z$ (kp)", "$e$ (m)", "$c$ (m/s)"]
    for q, head in (("w", "max $w$"), ("v", "min $v$"), ("theta", "max $\\vartheta$")):
        cols += [f"{head} ({SCALE[q][1]})", "FE"]
    cols.append("largest diff.")
    sec.add(
        "table",
        caption="Extremes of the midspan response during the passage for the 18 load cases "
        "of Table 1: modal closed form and finite elements (FE), and the largest relative "
        "difference |FE $-$ closed form|/|closed form| of the three.",
        columns=cols,
        rows=cells,
        digits=4,
        size="footnotesize",
        notes=[
            "FE: one run per speed with $P_z$ = 1 kp, $e$ = 1 m, scaled to each case by "
            "linearity ($w \\propto P_z$; $v, \\vartheta \\propto e P_z$)."
        ],
    )
    sec.summary.append(
        "A finite-element time integration reproduces the closed-form extremes of all 18 "
        f"load cases to {sci(100 * worst, 2)} %."
    )
    if worst < AGREEMENT:
        sec.para(
            f"The two methods agree to {sci(100 * worst, 2)} % or better in every extreme "
            "of every case: the closed form (and the derivation it is generated from) is "
            "confirmed independently, so differences from the printed Table 1 are not "
            "errors of the solution method."
        )
    else:
        refined = _refined_difference(data, worst_row)
        where = (
            f"$P_z$ = {sci(worst_row.P_kp)} kp, $e$ = {sci(worst_row.e)} m, "
            f"$c$ = {sci(worst_row.speed)} m/s"
        )
        if refined < REFINED_FALL * worst:
            sec.para(
                f"The two methods differ by up to {sci(100 * worst, 2)} %, more than the "
                f"{sci(100 * AGREEMENT, 2)} % observed for the paper's beam at this FE "
                f"resolution.  With twice the elements and time steps ({2 * N_ELEMENTS} "
                f"elements, {2 * STEPS_PER_PASS} steps) the largest difference of that case "
                f"({where}) falls to {sci(100 * refined, 2)} %: the finite elements converge "
                "to the closed form, and the difference is their discretisation error."
            )
        else:
            sec.para(
                f"The two methods differ by up to {sci(100 * worst, 2)} %, more than the "
                f"{sci(100 * AGREEMENT, 2)} % expected of the FE resolution, and twice the "
                f"elements and time steps leave {sci(100 * refined, 2)} % for that case "
                f"({where}): the check FAILS for this input and the closed-form results "
                "above are in doubt."
            )
    fig = _history_figure(data)
    if fig is not None:
        sec.figure(fig)
    return sec
