"""Report section for the ``[vehicle]`` table: the sprung-mass vehicle against the moving force.

No equation is implemented here: :func:`ftvib.vehicle.integrate.vehicle_response` integrates
the vehicle-bridge interaction and :func:`ftvib.vehicle.compare.compare` evaluates the
paper's moving-force closed form (Eqs. 17-19) of the same weight, with the beam's modal
damping of the ``[damping]`` table if there is one (in both).  The section gives the
vehicle data, the midspan histories of both (figure), the contact force and the body's
acceleration (figure) and a table of extremes.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ftvib.forced.damping import describe
from ftvib.reports.content.base import ReportData, Section, sci
from ftvib.reports.content.forced import SCALE, SYMBOL, history_spec, sampled
from ftvib.reports.figcache import spec_figure
from ftvib.reports.figures import Figure
from ftvib.vehicle.compare import compare
from ftvib.vehicle.integrate import DEFAULT_MODES, vehicle_response

#: The section's title.
TITLE = "Beyond the paper: a sprung-mass vehicle"

#: Most points per plotted line (the histories are decimated to this).
PLOT_POINTS = 600


def _compute(data: ReportData) -> Any:
    vin = data.config.vehicle
    resp = vehicle_response(
        data.beam,
        vin.vehicle,
        x=vin.x,
        modes=vin.modes or DEFAULT_MODES,
        damping=data.config.damping,
    )
    return compare(resp)


def _every(n: int) -> int:
    return max(1, n // PLOT_POINTS)


def _history_figure(cmp: Any, span: float) -> Figure:
    resp, force = cmp.vehicle, cmp.force
    k = _every(resp.t.size)
    x = np.asarray(resp.x_vehicle[::k]) / span
    curves = [
        (x, sampled(resp, k), "solid", "sprung mass"),
        (x, sampled(force, k), "dashed", "moving force"),
    ]
    spec = history_spec(curves, "vehicle position $c t / \\ell$ (-)", at="x")
    return spec_figure(
        "vehicle-histories",
        f"Response at $x$ = {resp.x:g} m during the passage of the sprung-mass vehicle (solid) "
        "and of the moving force of the same weight (dashed, paper's Eqs. 17-19); "
        f"beam {describe(resp.damping)}.",
        spec,
    )


def _vehicle_figure(cmp: Any, span: float) -> Figure:
    resp = cmp.vehicle
    k = _every(resp.t.size)
    on = resp.phase == "passage"
    x = (np.asarray(resp.x_vehicle[on][::k]) / span).tolist()
    weight = resp.vehicle.weight
    series = [
        {"x": x, "y": (resp.F[on][::k] / weight).tolist(), "panel": 0, "style": "solid"},
        {"x": x, "y": resp.acc[on][::k].tolist(), "panel": 1, "style": "solid"},
    ]
    spec = {
        "series": series,
        "xlabel": "vehicle position $c t / \\ell$ (-)",
        "ylabel": ["$F / (M_v + m_w) g$ (-)", "$\\ddot y$ (m/s$^2$)"],
        "panels": 2,
        "ncols": 1,
        "width": "column",
        "panel_height_cm": 3.4,
        "legend": False,
    }
    return spec_figure(
        "vehicle-contact",
        "Contact force over the static weight (a) and the body's vertical acceleration (b) "
        "during the passage.",
        spec,
    )


def build(data: ReportData) -> Section:
    """Build the vehicle section (only when the input has a ``[vehicle]`` table)."""
    sec = Section("vehicle", TITLE)
    cmp = data.step("sprung-mass vehicle: integration and moving force", lambda: _compute(data))
    resp = cmp.vehicle
    veh = resp.vehicle
    sec.para(
        "The paper replaces the vehicle by a constant force and notes that a mass-spring "
        "vehicle has no analytical solution.  Here a sprung mass $M_v$ on a suspension of "
        "stiffness $k_v$ and damping $c_v$, over an unsprung mass $m_w$ that follows the deck, "
        "crosses the span at speed $c$ and eccentricity $e$.  The contact force $F$ loads the "
        "vertical modes and, through the torque $e F$, the coupled modes of Eq. (17), exactly "
        "as $P$ does in Eq. (18); the coupled modal and vehicle equations are integrated "
        f"numerically ({resp.solver['method']}, rtol {sci(resp.solver['rtol'], 2)}, "
        f"$n = 1..{resp.modes}$), starting from the vehicle's static equilibrium at the support."
    )
    sec.add(
        "table",
        caption="The vehicle of the input file.",
        columns=[
            "$M_v$ (kg)",
            "$k_v$ (N/m)",
            "$c_v$ (N s/m)",
            "$m_w$ (kg)",
            "$e$ (m)",
            "$c$ (m/s)",
            "$\\sqrt{k_v/M_v}$ (rad/s)",
        ],  # fmt: skip
        rows=[[veh.Mv, veh.kv, veh.cv, veh.mw, veh.e, veh.speed, veh.omega_v]],
        digits=4,
    )
    rows = []
    for q, row in cmp.table().items():
        for kind in ("max", "min"):
            r = row[kind]
            ratio = "--" if r["ratio"] is None else f"{r['ratio']:.4f}"
            s = SCALE[q][0]
            rows.append(
                [
                    f"{kind} ${SYMBOL[q]}$ ({SCALE[q][1]})",
                    r["vehicle"] * s,
                    r["moving_force"] * s,
                    ratio,
                ]
            )
    F, acc = resp.extremes["F"], resp.extremes["acc"]
    sec.add(
        "table",
        caption=f"Extremes at $x$ = {resp.x:g} m over the passage: sprung-mass vehicle and the "
        "moving force of the same weight (ratio -- where the moving-force extreme is below "
        "1 % of its peak).",
        columns=["", "sprung mass", "moving force", "ratio"],
        rows=rows,
        digits=4,
    )
    damped = resp.damping is not None
    sec.para(
        f"The contact force ranges from {sci(F.min.value / veh.weight, 4)} to "
        f"{sci(F.max.value / veh.weight, 4)} times the weight "
        f"$(M_v + m_w) g$ = {sci(veh.weight, 4)} N; the body's acceleration reaches "
        f"{sci(max(abs(acc.max.value), abs(acc.min.value)), 3)} m/s$^2$."
        + (
            "  The contact force becomes negative: the vehicle would lose contact, which the "
            "model (permanent contact) does not describe, so the results after that are not "
            "physical."
            if resp.contact_loss
            else ""
        )
        + (
            f"  The beam is damped by the input's [damping] table ({describe(resp.damping)}; "
            "see the damping section), in the integration and in the moving force it is "
            "compared with (the damped closed form of Eqs. 17-19 with the same modal ratios)."
            if damped
            else "  The beam is undamped, as in the paper."
        )
    )
    ratio = cmp.peak_ratio("w")
    sec.summary.append(
        f"A sprung-mass vehicle of {sci(veh.Mv, 3)} kg changes the peak vertical deflection by "
        f"{sci(100 * (ratio - 1), 2)} % relative to the moving force of the same weight."
    )
    sec.figure(_history_figure(cmp, data.beam.span))
    sec.figure(_vehicle_figure(cmp, data.beam.span))
    sec.para(
        "Validation (tests/validation/test_vehicle.py): a vehicle of negligible mass returns "
        "the moving-force closed form to the integration tolerance; the first-mode solution "
        "of Yang and Lin (J. Sound Vib. 284, 2005) for the bridge and vehicle of Yang and Yau "
        "(J. Struct. Eng. 123, 1997) is reproduced within its neglected interaction; energy "
        "is conserved when the work of the drive is included."
    )
    return sec
