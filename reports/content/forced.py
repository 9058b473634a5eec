"""Report section "Forced vibration": Table 1, the influence lines of Figs. 4-12, a speed sweep.

No equation of the paper is implemented here.  Table 1 is recomputed by
:func:`ftvib.paper.table1.compute_table1` (Eqs. 17-19, modal closed form, passage only) and set
beside the printed values with the relative deviations; nothing is fitted, and the table
says which inputs differ from the paper's (only the assumed E and G by default).  Figs. 4-12
are the cases and line styles of the paper's captions
(:func:`ftvib.forced.influence.paper_figure_cases`), drawn against the position of the slowest
load, as the paper's Sec. 3.2 says.  The speed sweep shows the dynamic amplification.
"""

from __future__ import annotations

import math
from decimal import Decimal
from typing import Any

import numpy as np

from ftvib.forced.influence import LINESTYLES, influence_lines, paper_figure_cases
from ftvib.forced.speed_sweep import speed_sweep
from ftvib.model.beam import ASSUMED_FIELDS, paper_beam
from ftvib.model.units import KP
from ftvib.paper.table1 import compute_table1
from ftvib.reports.content.base import (
    ReportData,
    Section,
    percent,
    sci,
)
from ftvib.reports.figcache import spec_figure
from ftvib.reports.figures import Figure

#: The section's title.
TITLE = "Forced vibration"

#: Points along the abscissa of an influence line.
INFLUENCE_POINTS = 401
#: Speeds of the sweep (m/s) and their number.
SWEEP_RANGE = (2.0, 120.0)
SWEEP_STEPS = 119
#: The load of the sweep (the paper's heavy load at the larger eccentricity), kp and m.
SWEEP_LOAD = (50000.0, 2.0)

#: Display scale and unit of each response.
SCALE = {"w": (1e3, "mm"), "v": (1e3, "mm"), "theta": (1e3, "mrad")}
SYMBOL = {"w": "w", "v": "v", "theta": "\\vartheta"}


def sampled(source: Any, step: int) -> dict[str, Any]:
    """``{"w", "v", "theta"}`` of ``source`` (attributes of that name), every ``step``-th."""
    return {q: np.asarray(getattr(source, q))[::step] for q in ("w", "v", "theta")}


def history_spec(
    curves: list[tuple[Any, dict[str, Any], str, str]],
    xlabel: str,
    at: str = "\\ell/2",
    panel_height_cm: float = 3.4,
    xlim: tuple[float, float] | None = None,
) -> dict[str, Any]:
    """Spec of the three-panel history figure ``w``, ``v``, ``theta`` of several curves.

    Parameters
    ----------
    curves
        ``(x, values, style, label)``: abscissae, ``{"w": ..., "v": ..., "theta": ...}``
        sampled at ``x`` (SI), the line style and the legend label.
    xlabel
        Label of the common abscissa.
    at
        Where the response is taken, in the panels' labels (TeX).
    panel_height_cm
        Height of each panel.
    xlim
        Range of the abscissa (default: the data's).
    """
    series = []
    for p, q in enumerate(("w", "v", "theta")):
        for x, values, style, label in curves:
            series.append(
                {
                    "x": np.asarray(x, dtype=float).tolist(),
                    "y": (np.asarray(values[q], dtype=float) * SCALE[q][0]).tolist(),
                    "panel": p,
                    "style": style,
                    "label": label if p == 0 else None,
                }
            )
    spec: dict[str, Any] = {
        "series": series,
        "xlabel": xlabel,
        "ylabel": [f"${SYMBOL[q]}({at})$ ({SCALE[q][1]})" for q in ("w", "v", "theta")],
        "panels": 3,
        "ncols": 1,
        "width": "column",
        "panel_height_cm": panel_height_cm,
        "legend": "inside",
    }
    if xlim is not None:
        spec["xlim"] = xlim
    return spec


def table1_rows(data: ReportData) -> list[Any]:
    """Table 1 recomputed for the input beam (memoised)."""
    return data.step(  # type: ignore[no-any-return]
        "Table 1: 18 load cases (modal closed form)",
        lambda: compute_table1(data.beam),
    )


def changed_inputs(data: ReportData) -> list[str]:
    """Return the beam fields that differ from the paper's printed or assumed values."""
    ref = paper_beam()
    return [f for f, v in data.beam.as_dict().items() if v != getattr(ref, f)]


def printed_in(text: str | None, scale: float) -> str | None:
    """Return a printed decimal number in the table's unit, every printed digit kept.

    ``scale`` is a power of ten (m -> mm, rad -> mrad), so the conversion only moves the
    decimal point: ``"0.01560"`` rad is ``"15.60"`` mrad, not 15.6.
    """
    if text is None:
        return None
    shift = round(math.log10(scale))
    if 10.0**shift != scale:
        raise ValueError(f"scale {scale} is not a power of ten")
    return format(Decimal(text).scaleb(shift), "f")


def table1_cells(rows: list[Any]) -> list[list[Any]]:
    """Table 1 rows as cells: P, e, c, then computed, printed and deviation per column."""
    cells = []
    for r in rows:
        row: list[Any] = [sci(r.P_kp), sci(r.e), sci(r.speed)]
        for q in ("w", "v", "theta"):
            row += [
                r.computed[q] * SCALE[q][0],
                printed_in(r.printed[q], SCALE[q][0]),
                percent(r.deviation[q], 1),
            ]
        cells.append(row)
    return cells


def _table1(sec: Section, data: ReportData, rows: list[Any]) -> None:
    changed = changed_inputs(data)
    cells = table1_cells(rows)
    cols = ["$P_z$ (kp)", "$e$ (m)", "$c$ (m/s)"]
    for q, head in (("w", "max $w$"), ("v", "min $v$"), ("theta", "max $\\vartheta$")):
        unit = SCALE[q][1]
        cols += [f"{head} ({unit})", "paper", "dev."]
    if changed:
        inputs_note = (
            "Inputs changed from the paper's bridge: "
            + ", ".join(changed)
            + " (see the input table); the comparison is then with a different beam."
        )
    else:
        inputs_note = (
            "No input was changed to reach agreement: the computed values use the paper's "
            "printed data with the assumed "
            + " and ".join(ASSUMED_FIELDS)
            + " (the defaults), nothing is fitted.  The audit section asks which single "
            "input would reproduce each printed column, and by how much it would have to "
            "change."
        )
    sec.add(
        "table",
        caption="Table 1 of the paper recomputed: maximum midspan deformations during the "
        "passage, computed (modal closed form, Eqs. 17-19, "
        f"{rows[0].modes} half-waves) beside the printed values, with the relative "
        "deviation (computed $-$ printed)/|printed|.",
        columns=cols,
        rows=cells,
        digits=3,
        size="footnotesize",
        align=["r"] * len(cols),
        notes=[
            inputs_note,
            "The paper prints $v$ as a negative extreme (min $v$); $\\vartheta$ for "
            "$P_z = 50000$ kp, $e = 2$ m, $c = 10$ m/s is illegible in the source and left "
            "empty.",
        ],
    )
    devs = {
        q: [abs(r.deviation[q]) for r in rows if r.deviation[q] is not None]
        for q in ("w", "v", "theta")
    }
    parts = [
        f"${SYMBOL[q]}$ from {percent(min(d), 0)} to {percent(max(d), 0)}".replace("+", "")
        for q, d in devs.items()
        if d
    ]
    sec.summary.append(
        "Recomputed with the printed data"
        + (" and the assumed E and G" if not changed else "")
        + ", Table 1 deviates from the printed values by "
        + "; ".join(parts)
        + " (absolute relative deviations)."
    )
    sec.para(
        "Absolute deviations from the printed Table 1: " + "; ".join(parts) + ".  The "
        "audit section discusses them (internal consistency of the printed numbers, and "
        "which single input would explain each column)."
    )


def _influence_figure(number: int, case: Any, lines: dict[str, Any], styles: dict) -> Figure:
    responses = list(case.responses)
    x = [float(v) for v in lines["x"]]
    series = []
    for curve, res in zip(case.curves, lines["cases"], strict=True):
        label = _curve_label(case, curve)
        for p, q in enumerate(responses):
            scale = SCALE[q][0]
            series.append(
                {
                    "x": x,
                    "y": (np.asarray(res[q]) * scale).tolist(),
                    "panel": p,
                    "label": label if p == 0 else None,
                    "style": {"linestyle": styles[curve.style], "color": "black"},
                }
            )
    spec = {
        "series": series,
        "xlabel": "load position $x$ (m)",
        "ylabel": [f"${SYMBOL[q]}(\\ell/2)$ ({SCALE[q][1]})" for q in responses],
        "panels": len(responses),
        "ncols": 1,
        "width": "column",
        "panel_height_cm": 3.6,
        "xlim": (0.0, x[-1]),
        "legend": "outside" if len(case.curves) > 2 else "inside",
    }
    several_speeds = len({c.speed for c in case.curves}) > 1
    caption = (
        f"As the paper's Fig. {number}: {case.caption}"
        + _style_text(case)
        + (
            ".  Abscissa: the position of the slowest load (the paper's Sec. 3.2); a faster "
            "load has left the span before the end of the axis and its curve continues in "
            "free vibration."
            if several_speeds
            else ".  Abscissa: the position of the load."
        )
    )
    return spec_figure(f"fig{number}-influence", caption, spec)


def _curve_label(case: Any, curve: Any) -> str:
    """Legend text naming what varies between the curves of a figure."""
    Ps = {c.P_kp for c in case.curves}
    es = {c.e for c in case.curves}
    if len(Ps) > 1:
        return f"$P$ = {curve.P_kp:g} kp"
    if len(es) > 1:
        return f"$e$ = {curve.e:.2f} m"
    return f"$c$ = {curve.speed:g} m/s"


def _style_text(case: Any) -> str:
    names = {
        "solid": "solid",
        "long dashes": "long dashes",
        "dashes": "dashes",
        "dash-dot": "dash-dot",
        "dots": "dots",
    }
    parts = [f"{names.get(c.style, c.style)}: {_curve_label(case, c)}" for c in case.curves]
    return " (" + "; ".join(parts) + ")"


def _influence(sec: Section, data: ReportData) -> None:
    cases = paper_figure_cases()
    sec.para(
        "Figs. 4-12 repeat the paper's influence lines: the midspan deformations against "
        "the load position, for the cases and with the line styles of the paper's captions "
        "(the paper's speed $v$ is $c$ here)."
    )
    for number in sorted(cases):
        case = cases[number]
        lines = data.step(
            f"influence lines, Fig. {number}",
            lambda case=case: influence_lines(
                data.beam, case.curves, n_points=INFLUENCE_POINTS, abscissa="slowest"
            ),
        )
        sec.figure(_influence_figure(number, case, lines, LINESTYLES))


def _sweep(sec: Section, data: ReportData) -> None:
    P_kp, e = SWEEP_LOAD
    speeds = np.linspace(*SWEEP_RANGE, SWEEP_STEPS)
    sw = data.step(
        f"speed sweep ({SWEEP_STEPS} speeds)",
        lambda: speed_sweep(data.beam, P_kp * KP, e, speeds),
    )

    series = []
    for q, style in (("w", "solid"), ("v", "dashed"), ("theta", "dotted")):
        amp = sw.amplification.get(q)
        if amp is None:
            continue
        series.append(
            {
                "x": np.asarray(sw.speeds).tolist(),
                "y": np.asarray(amp).tolist(),
                "style": style,
                "label": f"${SYMBOL[q]}$",
            }
        )
    spec = {
        "series": series,
        "xlabel": "load speed $c$ (m/s)",
        "ylabel": "dynamic amplification (-)",
        "width": "column",
        "panel_height_cm": 5.5,
        "legend": "inside",
    }
    fig = spec_figure(
        "speed-sweep",
        f"Dynamic amplification at midspan against the load speed ($P_z$ = {P_kp:g} kp, "
        f"$e$ = {e:.2f} m; by linearity it does not depend on them): the extreme during the "
        "passage divided by the static extreme (load at midspan); solid $w$, dashed $v$, "
        "dotted $\\vartheta$.",
        spec,
    )
    sec.sub("Speed sweep")
    sec.para(
        "Beyond the paper's speeds, the sweep shows how the amplification grows towards the "
        "first critical speeds $c = \\omega_1 \\ell / \\pi$ of the vertical and coupled "
        "modes:"
        + ", ".join(
            f" {sci(r['speed'], 4)} m/s ({r['mode']}, $n$ = {r['n']})"
            for r in sw.resonant_speeds
            if r["n"] == 1
        )
        + "."
    )
    sec.figure(fig)


def build(data: ReportData) -> Section:
    """Build the forced-vibration section."""
    sec = Section("forced", TITLE)
    rows = table1_rows(data)
    sec.sub("Table 1")
    _table1(sec, data, rows)
    sec.sub("Influence lines")
    _influence(sec, data)
    _sweep(sec, data)
    return sec
