"""Report section for the input's ``[loads]`` table: a convoy of axles.

No equation of the paper is implemented here: the response is the superposition in time
of the paper's single-load solution (Eqs. 17-19), computed by :mod:`ftvib.loads.response`
and :mod:`ftvib.loads.speed_sweep`.  The section shows the axles, the midspan histories of the
convoy against its heaviest axle alone, the extremes, and the dynamic amplification over a
few speeds.  With a ``[damping]`` table every computation of the section uses its modal
damping (the damped closed forms), and the text says so.
"""

from __future__ import annotations

import numpy as np

from ftvib.forced.damping import describe
from ftvib.forced.series import DEFAULT_MODES
from ftvib.loads.axles import Axle, Convoy
from ftvib.loads.response import convoy_response
from ftvib.loads.speed_sweep import convoy_speed_sweep
from ftvib.reports.content.base import ReportData, Section, sci
from ftvib.reports.content.forced import SCALE, SYMBOL, history_spec, sampled
from ftvib.reports.figcache import spec_figure
from ftvib.reports.figures import Figure

#: The section's title.
TITLE = "Beyond the paper: a convoy of axles"

#: Speed used when the ``[loads]`` table gives none (the paper's middle speed), m/s.
DEFAULT_SPEED = 20.0
#: Speeds of the amplification sweep, m/s (kept small: the section builds in about 1 s).
SWEEP_SPEEDS = tuple(np.linspace(5.0, 50.0, 19).tolist())
#: Half-wave numbers of the sweep (the amplification converges far faster than 1e-3).
SWEEP_MODES = 16
#: Most plotted samples per history (the computed histories are decimated to this).
PLOT_POINTS = 1200


def _speed(data: ReportData) -> float:
    c = data.config.loads.speed
    return DEFAULT_SPEED if c is None else float(c)


def _damping_text(data: ReportData) -> str:
    damping = data.config.damping
    if damping is None or damping.undamped:
        return "  The beam is undamped, as in the paper."
    text = (
        f"  The beam is damped by the input's [damping] table ({describe(damping)}; see the "
        "damping section): every result of this section is the damped closed form."
    )
    return text


def _axle_figure(convoy: Convoy) -> Figure:
    series = []
    for k, a in enumerate(convoy.axles):
        series.append(
            {
                "x": [a.offset, a.offset],
                "y": [0.0, a.P / 1e3],
                "panel": 0,
                "style": "solid",
                "label": "axle load" if k == 0 else None,
            }  # fmt: skip
        )
    series.append(
        {
            "x": [a.offset for a in convoy.axles],
            "y": [a.e for a in convoy.axles],
            "panel": 1,
            "style": "points",
        }  # fmt: skip
    )
    spec = {
        "series": series,
        "xlabel": "distance behind the front axle (m)",
        "ylabel": ["$P_j$ (kN)", "$e_j$ (m)"],
        "panels": 2,
        "ncols": 1,
        "width": "column",
        "panel_height_cm": 3.2,
        "legend": False,
    }
    return spec_figure(
        "convoy-axles",
        "The convoy of the input: (a) axle loads against the distance behind the front axle "
        "(the direction of travel is to the left); (b) the eccentricity of each axle.",
        spec,
    )


def _history_figure(convoy_resp, single_resp, heaviest: Axle) -> Figure:  # noqa: ANN001
    span = convoy_resp.beam.span
    curves = []
    for resp, style, label in (
        (convoy_resp, "solid", "convoy"),
        (single_resp, "dashed", "heaviest axle alone"),
    ):
        step = max(1, len(resp.t) // PLOT_POINTS)
        x = np.asarray(resp.t[::step]) * convoy_resp.convoy.speed / span
        curves.append((x, sampled(resp, step), style, label))
    spec = history_spec(curves, "front-axle position $c t / \\ell$ (-)")
    return spec_figure(
        "convoy-histories",
        f"Midspan response to the convoy at {sci(convoy_resp.convoy.speed)} m/s (solid) and to "
        f"its heaviest axle alone ($P$ = {sci(heaviest.P / 1e3)} kN, $e$ = "
        f"{sci(heaviest.e)} m; dashed), until the last axle leaves the span.",
        spec,
    )


def _sweep_figure(sweep, modes: int) -> Figure:  # noqa: ANN001 - a ConvoySweep
    series = []
    for q in ("w", "v", "theta"):
        amp = sweep.amplification[q]
        if amp is not None:
            series.append(
                {"x": sweep.speeds.tolist(), "y": amp.tolist(), "label": f"${SYMBOL[q]}$"}
            )
    spec = {
        "series": series,
        "xlabel": "speed $c$ (m/s)",
        "ylabel": "amplification (-)",
        "width": "column",
        "legend": "inside",
    }
    return spec_figure(
        "convoy-amplification",
        "Dynamic amplification of the convoy at midspan: the largest dynamic magnitude "
        "during the passage divided by the largest quasi-static magnitude of the "
        f"superposed static influence lines ({modes} half-wave numbers; "
        f"{describe(sweep.damping)}).",
        spec,
    )


def build(data: ReportData) -> Section:
    """Build the convoy section (only when the input has a ``[loads]`` table)."""
    convoy: Convoy = data.config.loads
    c = _speed(data)
    sec = Section("convoy", TITLE)
    heavy = convoy.heaviest
    damping = data.config.damping
    N = DEFAULT_MODES
    N_sweep = SWEEP_MODES
    sec.para(
        f"The input's [loads] table gives {len(convoy.vehicles)} vehicle(s) with "
        f"{len(convoy.axles)} axles over a length of {sci(convoy.length)} m, all moving in "
        f"the same direction at {sci(c)} m/s"
        + (" (no speed in the input: the paper's 20 m/s is used)" if convoy.speed is None else "")
        + ".  Eq. (16) is linear, so the response is the sum over the axles of the paper's "
        "single-load solution (Eqs. 17-19), each axle entering the span at $t_j = d_j / c$ "
        "($d_j$ its distance behind the front axle) and leaving it at $(\\ell + d_j)/c$."
        + _damping_text(data)
    )
    sec.figure(_axle_figure(convoy))
    resp = data.step(
        "convoy response",
        lambda: convoy_response(data.beam, convoy, speed=c, modes=N, damping=damping),
    )
    single = data.step(
        "convoy: heaviest axle alone",
        lambda: convoy_response(
            data.beam, Convoy.from_axles([Axle(heavy.P, heavy.e, 0.0)]), speed=c,
            t_after_exit=convoy.length / c, modes=N, damping=damping,
        ),
    )  # fmt: skip
    sec.figure(_history_figure(resp, single, heavy))
    rows = []
    for q in ("w", "v", "theta"):
        for kind in ("max", "min"):
            ex, one = resp.extremes[q].of(kind), single.extremes[q].of(kind)
            rows.append(
                [
                    f"{kind} ${SYMBOL[q]}$ ({SCALE[q][1]})",
                    ex.value * SCALE[q][0],
                    ex.t,
                    ex.x_load,
                    one.value * SCALE[q][0],
                ]  # fmt: skip
            )
    sec.add(
        "table",
        caption=f"Extremes of the midspan response to the convoy at {sci(c)} m/s during the "
        "passage (front-axle position $s = c t$), and to its heaviest axle alone "
        f"({describe(resp.damping)}).",
        columns=["quantity", "convoy", "$t$ (s)", "$s$ (m)", "heaviest axle"],
        rows=rows,
        digits=4,
    )
    sweep = data.step(
        "convoy speed sweep",
        lambda: convoy_speed_sweep(data.beam, convoy, SWEEP_SPEEDS, modes=N_sweep, damping=damping),
    )
    sec.figure(_sweep_figure(sweep, N_sweep))
    amp = sweep.amplification["w"]
    if amp is not None:
        k = int(np.argmax(amp))
        at = f"at {sci(float(sweep.speeds[k]))} m/s"
        if k == len(amp) - 1:
            # The sweep covers road speeds only; its top end is not a maximum of the curve.
            at += " (the upper end of the range: it may grow at higher speeds)"
        sec.summary.append(
            f"A convoy of {len(convoy.axles)} axles reaches a dynamic amplification of "
            f"{sci(float(amp[k]))} of the midspan $w$ {at} "
            f"(speeds {sci(SWEEP_SPEEDS[0])}-{sci(SWEEP_SPEEDS[-1])} m/s, "
            f"{describe(sweep.damping)})."
        )
        sec.para(
            f"Over {sci(SWEEP_SPEEDS[0])}-{sci(SWEEP_SPEEDS[-1])} m/s the largest amplification "
            f"of $w$ is {sci(float(amp[k]))}, {at}.  Torsion of "
            "axles with opposite eccentricities cancels (two lanes loaded symmetrically give "
            "$v = \\vartheta = 0$); see docs/convoy.md for the validation."
        )
    return sec
