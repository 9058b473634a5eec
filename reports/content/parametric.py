"""Report section "Parametric study": the paper's Fig. 3 and its quoted changes (Sec. 3.1).

No equation of the paper is implemented here.  :func:`ftvib.free.parametric.fig3_study` gives
the first three coupled frequencies ``omega_sigma_i`` (Eq. 11, closed form) as each of
``Jz, Jd, CM, m, ThetaM`` varies with the other four at their basic values; the figure has
one panel per parameter, and a table lists the change of each frequency over the range
beside what the paper's text says.
"""

from __future__ import annotations

from typing import Any

from ftvib.free.parametric import fig3_study
from ftvib.reports.content.base import (
    ReportData,
    Section,
    percent,
    sci,
    unit_text,
)
from ftvib.reports.content.inputs import symbol_latex
from ftvib.reports.figcache import spec_figure
from ftvib.reports.figures import Figure

#: The section's title.
TITLE = "Free vibration: parametric study"

#: Points per sweep.
STEPS = 61

#: What the paper's Sec. 3.1 says about each parameter (quoted, for the comparison table).
PAPER_SAYS = {
    "Jz": "as $J_z$ increases, $\\omega_{\\sigma 1}$ and $\\omega_{\\sigma 2}$ decrease to "
    "about 9.50 %; effect on $\\omega_{\\sigma 3}$ negligible",
    "Jd": "effect on all three insignificant",
    "CM": "increase of all; $\\cong$ 5-7 % on $\\omega_{\\sigma 1}$, $\\omega_{\\sigma 2}$, "
    "~1 % on $\\omega_{\\sigma 3}$",
    "m": "2000 to 2740: all decrease from 1 % to 5 %, starting from the higher mode",
    "ThetaM": "$\\omega_{\\sigma 1}$, $\\omega_{\\sigma 2}$ decrease to about 2 %, "
    "$\\omega_{\\sigma 3}$ by 7 %",
}

_LINE_STYLES = ("solid", "dashed", "dotted")


def _panel_xlabel(parameter: str, unit: str, power: int = 0) -> str:
    scale = f"$10^{{{power}}}$ " if power else ""
    return f"{symbol_latex(parameter)} ({scale}{_mathtext_unit(unit)})"


def axis_power(values: Any) -> int:
    """Power of ten to factor out of axis values outside [1e-2, 1e4) (0 inside)."""
    import math

    top = max(abs(float(v)) for v in values)
    if top == 0 or 1e-2 <= top < 1e4:
        return 0
    return int(math.floor(math.log10(top)))


def _mathtext_unit(unit: str) -> str:
    """Return a pint unit as matplotlib mathtext (:func:`unit_text` is valid mathtext)."""
    return unit_text(unit)


def figure3(study: dict[str, Any]) -> Figure:
    """Return the five-panel Fig. 3 from a :func:`ftvib.free.parametric.fig3_study` result."""
    params = list(study)
    series: list[dict[str, Any]] = []
    powers = {name: axis_power(study[name].values) for name in params}
    for p, name in enumerate(params):
        sw = study[name]
        factor = 10.0 ** -powers[name]
        for i in range(sw.omega.shape[1]):
            series.append(
                {
                    "x": [float(v) * factor for v in sw.values],
                    "y": [float(w) for w in sw.omega[:, i]],
                    "panel": p,
                    "style": _LINE_STYLES[i % 3],
                    "label": f"$\\omega_{{\\sigma {i + 1}}}$" if p == 0 else None,
                }
            )
        basic = float(sw.basic_si) * float(sw.values[0]) / float(sw.values_si[0]) * factor
        series.append(
            {
                "x": [basic],
                "y": [0.0],
                "panel": p,
                "style": {
                    "linestyle": "none",
                    "marker": "^",
                    "markersize": 4.0,
                    "markerfacecolor": "black",
                    "clip_on": False,
                },
            }
        )
    spec = {
        "series": series,
        "xlabel": [_panel_xlabel(n, study[n].unit, powers[n]) for n in params],
        "ylabel": "$\\omega_{\\sigma i}$ (rad/s)",
        "panels": len(params),
        "ncols": 2,
        "width": "full",
        "panel_height_cm": 4.6,
        "ylim": [(0.0, float(study[n].omega.max()) * 1.08) for n in params],
        "legend": "inside",
    }
    return spec_figure(
        "fig3-parametric",
        "Variation of the first three coupled flexural-torsional circular frequencies "
        "$\\omega_{\\sigma i}$, $i = 1, 2, 3$ (solid, dashed, dotted) with (a) $J_z$, "
        "(b) $J_d$, (c) $C_M$, (d) $m$, (e) $\\Theta_M$, the others at their basic values "
        "(triangle on the axis: the basic value).  As the paper's Fig. 3.",
        spec,
    )


def build(data: ReportData) -> Section:
    """Build the parametric-study section."""
    sec = Section("parametric", TITLE)
    study = data.step(
        f"parametric study, Fig. 3 ({STEPS} points per parameter)",
        lambda: fig3_study(data.beam, steps=STEPS, count=3),
    )
    sec.para(
        "The paper varies $J_z$, $J_d$, $C_M$, $m$ and $\\Theta_M$ one at a time, the other "
        "four at their basic values (and $\\ell$, $J_y$, $z_M$, $E$, $G$ fixed), and plots the "
        "first three coupled frequencies (its Fig. 3).  Its text gives only the range of $m$ "
        "(2000 to 2740 kp s$^2$/m$^2$); the other parameters are varied here from 0.5 to 2 "
        "times their basic values.  The frequencies are ranked over all $n$ and both "
        "branches at every point, as in the paper."
    )
    fig = figure3(study)
    sec.figure(fig)
    rows = []
    for name, sw in study.items():
        lo, hi = float(sw.values[0]), float(sw.values[-1])
        change = sw.relative_change()
        rows.append(
            [
                symbol_latex(name),
                f"{sci(lo, 4)} to {sci(hi, 4)}",
                unit_text(sw.unit),
                *[percent(float(c)) for c in change],
                PAPER_SAYS.get(name, ""),
            ]
        )
    sec.add(
        "table",
        caption="Change of the first three coupled frequencies over the range of each "
        "parameter (last value against first), beside the paper's Sec. 3.1.",
        columns=[
            "parameter",
            "range",
            "unit",
            "$\\Delta\\omega_{\\sigma 1}$",
            "$\\Delta\\omega_{\\sigma 2}$",
            "$\\Delta\\omega_{\\sigma 3}$",
            "the paper says",
        ],
        rows=rows,
        align=["l", "l", "l", "r", "r", "r", "p30"],
        size="small",
        notes=[
            "The paper's ranges for $J_z$, $J_d$, $C_M$ and $\\Theta_M$ are not in its "
            "text, so its percentages are comparable in direction, not in size, except "
            "for $m$.  The ranked frequencies can change mode (n, branch) inside a range; "
            "a kink in a curve of the figure marks such a crossing."
        ],
    )
    return sec
