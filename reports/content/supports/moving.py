"""Report section "Moving load at the point of interest": influence lines, passages, FE check.

No equation is implemented here.  At the point of interest (:func:`~ftvib.reports.content.supports.modes.point_of_interest`)
the static influence lines are :func:`ftvib.forced.supported_static.influence_lines` (the
exact static stiffness, by reciprocity); the passages and the speed sweep are
:func:`ftvib.forced.supported.supported_response` and
:func:`~ftvib.forced.supported.supported_speed_sweep` (superposition of the exact modes, the
modal load integral in closed form); the independent check is the finite-element Newmark
integration :func:`ftvib.checks.beam_fe.fem_response` on the same supports.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ftvib.checks.beam_fe import fem_response
from ftvib.forced.supported import Options, supported_response, supported_speed_sweep
from ftvib.forced.supported_static import influence_lines
from ftvib.model.beam import MovingLoad
from ftvib.model.units import KP
from ftvib.reports.content.base import ReportData, Section, percent, sci
from ftvib.reports.content.supports.modes import point_of_interest
from ftvib.reports.figcache import spec_figure

#: The section's title.
TITLE = "Moving load at the point of interest"

#: The load: the paper's smaller force (Sec. 3.2) at eccentricity 1 m, in kp and m.
P_KP, ECCENTRICITY = 1500.0, 1.0
#: Speeds of the passages table (m/s): the paper's range.
SPEEDS = (10.0, 20.0, 30.0, 40.0)
#: Vertical modes kept (and twice as many coupled ones).
MODES = 16
#: The speed sweep: from, to (m/s) and the number of speeds.
SWEEP = (5.0, 100.0, 39)
#: Load positions of the influence-line figure.
POSITIONS = 401
#: Finite elements per metre of beam (at least) and Newmark steps per passage of the FE check.
FE_PER_METRE, FE_STEPS = 1.0, 8000
#: The FE check passes when the extremes agree to this fraction (the modes' FE check:
#: within 0.1 %).
AGREEMENT = 1e-3
#: Units of the tables: (factor, unit text) of w, v, theta.
SCALE = {"w": (1e3, "mm"), "v": (1e3, "mm"), "theta": (1e3, "mrad")}


def _options(data: ReportData) -> Options:
    return Options(x=point_of_interest(data.config), modes=MODES)


def _influence_figure(data: ReportData, at: float) -> Any:
    sup = data.config.supports
    assert sup is not None
    lines = data.step(
        f"influence lines at x = {at:g} m", lambda: influence_lines(data.beam, sup, at)
    )
    a = np.linspace(0.0, sup.length, POSITIONS)
    series = []
    for panel, q in enumerate(("w", "v", "theta")):
        series.append(
            {
                "x": a.tolist(),
                "y": (lines[q].at(a) * 1e9).tolist(),
                "panel": panel,
                "style": "solid",
            }
        )
        series.append(
            {
                "x": [at, at],
                "y": [0.0, float(lines[q](at) * 1e9)],
                "panel": panel,
                "style": {"linestyle": "dotted", "color": "0.5"},
            }
        )
    spec = {
        "series": series,
        "xlabel": "load position $a$ (m)",
        "ylabel": ["$w$ (mm/MN)", "$v$ (mm/(MN m))", "$\\vartheta$ (mrad/(MN m))"],
        "panels": 3,
        "ncols": 1,
        "width": "full",
        "panel_height_cm": 3.2,
        "legend": False,
    }
    return spec_figure(
        "supports-influence",
        f"Static influence lines of the response at $x$ = {sci(at, 5)} m (dotted line): (a) "
        "$w$ per unit force $P$, (b) $v$ and (c) $\\vartheta$ per unit torque $e P$, against "
        "the load position; exact static stiffness, by reciprocity.",
        spec,
    )


def _sweep_figure(sweep: Any) -> Any:
    series = [
        {
            "x": sweep.speeds.tolist(),
            "y": np.asarray(sweep.amplification[q]).tolist(),
            "label": label,
        }
        for q, label in (("w", "$w$"), ("v", "$v$"), ("theta", "$\\vartheta$"))
        if sweep.amplification[q] is not None
    ]
    spec = {
        "series": series,
        "xlabel": "speed $c$ (m/s)",
        "ylabel": "dynamic amplification (-)",
        "width": "column",
        "legend": "inside",
    }
    return spec_figure(
        "supports-speed-sweep",
        f"Dynamic amplification (largest magnitude during the passage over the static one) "
        f"at the point of interest, $P_z$ = {P_KP:g} kp, $e$ = {ECCENTRICITY:g} m, "
        f"{SWEEP[2]} speeds; {MODES} vertical and {2 * MODES} coupled exact modes.",
        spec,
    )


def fe_elements(spans: tuple[float, ...]) -> int | None:
    """Return the fewest equal elements, at least :data:`FE_PER_METRE` a metre, with a node on every pier.

    None if no count up to four times that puts a node on every pier.
    """
    length = sum(spans)
    first = max(8, int(np.ceil(FE_PER_METRE * length)))
    piers = np.cumsum(spans)[:-1]
    for n in range(first, 4 * first + 1):
        h = length / n
        if np.all(np.abs(piers / h - np.round(piers / h)) * h <= 1e-9 * length):
            return n
    return None


def _fe_check(
    data: ReportData, load: MovingLoad, at: float, modal: Any
) -> tuple[float, int] | None:
    """Return the largest relative difference of the FE extremes from the modal ones, and the elements."""
    sup = data.config.supports
    assert sup is not None
    n = fe_elements(sup.spans)
    if n is None:
        return None
    fe = data.step(
        f"finite-element passage ({n} elements, {FE_STEPS} Newmark steps)",
        lambda: fem_response(
            data.beam, load, x_out=at, n_elements=n, steps_per_pass=FE_STEPS, supports=sup
        ),
    )
    worst = 0.0
    for q in ("w", "v", "theta"):
        series = np.asarray(getattr(fe, q))
        for kind in ("max", "min"):
            exact = modal.extremes[q].of(kind).value
            approx = float(series.max() if kind == "max" else series.min())
            peak = max(abs(modal.extremes[q].max.value), abs(modal.extremes[q].min.value))
            worst = max(worst, abs(approx - exact) / peak)
    return worst, n


def build(data: ReportData) -> Section:
    """Build the moving-load section."""
    sec = Section("moving", TITLE)
    sup = data.config.supports
    assert sup is not None
    at = point_of_interest(data.config)
    sec.para(
        f"The point of interest is $x$ = {sci(at, 6)} m ("
        + (
            "the input's [report] at"
            if data.config.report_at is not None
            else "the middle of the longest span"
        )
        + ").  The moving force and torque are expanded in the exact modes; each modal "
        "coordinate is Duhamel's integral of the mode's load, evaluated in closed form on the "
        "exponential sums of the modes (no quadrature), and the static reference is the exact "
        "static solution."
    )
    sec.figure(_influence_figure(data, at))
    rows = []
    results = {}
    for c in SPEEDS:
        load = MovingLoad(P=P_KP * KP, e=ECCENTRICITY, speed=c)
        r = data.step(
            f"passage at {c:g} m/s ({MODES} + {2 * MODES} exact modes)",
            lambda load=load: supported_response(data.beam, sup, load, _options(data)),
        )
        results[c] = r
        row: list[Any] = [c]
        for q, kind in (("w", "max"), ("v", "min"), ("theta", "max")):
            e = r.extremes[q].of(kind)
            row += [e.value * SCALE[q][0], e.x_load]
        rows.append(row)
    sec.add(
        "table",
        caption=f"Extremes at $x$ = {sci(at, 5)} m during the passage of $P_z$ = {P_KP:g} kp "
        f"at $e$ = {ECCENTRICITY:g} m, and the load position $a$ where each occurs.",
        columns=[
            "$c$ (m/s)",
            "max $w$ (mm)",
            "at $a$ (m)",
            "min $v$ (mm)",
            "at $a$ (m)",
            "max $\\vartheta$ (mrad)",
            "at $a$ (m)",
        ],
        rows=rows,
        digits=4,
        size="small",
    )
    lo, hi, n = SWEEP
    sweep = data.step(
        f"speed sweep ({n} speeds, {MODES} + {2 * MODES} exact modes)",
        lambda: supported_speed_sweep(
            data.beam, sup, (P_KP * KP, ECCENTRICITY), np.linspace(lo, hi, n), _options(data)
        ),
    )
    sec.figure(_sweep_figure(sweep))
    c0 = SPEEDS[1]
    checked = _fe_check(data, MovingLoad(P=P_KP * KP, e=ECCENTRICITY, speed=c0), at, results[c0])
    if checked is None:
        sec.para(
            "No mesh of equal finite elements puts a node on every pier of these spans; the "
            "independent time integration is not run."
        )
        return sec
    worst, elements = checked
    verdict = "agree" if worst < AGREEMENT else "DIFFER"
    sec.para(
        f"Independent check at $c$ = {c0:g} m/s: finite elements ({elements} Hermite cubics, "
        f"Newmark's average acceleration, {FE_STEPS} steps per passage) on the same supports "
        f"give extremes of $w$, $v$, $\\vartheta$ that {verdict} with the modal solution to "
        f"{percent(worst, 3)} of each peak"
        + ("." if worst < AGREEMENT else f", more than the {percent(AGREEMENT, 1)} expected.")
    )
    sec.summary.append(
        f"At $x$ = {sci(at, 5)} m the exact-mode response to a moving load agrees with a "
        f"finite-element integration to {percent(worst, 3)}."
    )
    return sec
