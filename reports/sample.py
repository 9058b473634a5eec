"""Sample report contexts: every block kind, a minimal one, and a hostile one (for tests).

The equations are the paper's Eqs. (5a-c), (7) and (8) as printed (Michaltsos et al. 2005);
the numbers in the table and the curves in the figures are made up to exercise the renderer:
they are *not* results of ftvib and say so in their captions.
"""

from __future__ import annotations

import math
from importlib import metadata
from typing import Any

from ftvib.reports.figures import Figure, line_figure

SAMPLE_INPUT = """\
# ftvib input (sample) -- special characters: $ % & _ ^ ~ \\ { } # "quoted" 'single'
[beam]
span = "25 m"        # ℓ
E = "2.1e10 kp/m^2"
zM = "0.30 m"        # z_M, shear centre below S
ThetaM = "1.2e3 kp*s^2"   # Θ_M

[load]
P = "1500 kp"
e = "1.00 m"
speed = "20 m/s"
"""


#: A string with HTML and every LaTeX special character.
HOSTILE = "<script>alert(1)</script> &_%$#{}\\^~"


def minimal_context(**extra: Any) -> dict[str, Any]:
    """Return a small context without figures (fast to render); ``extra`` updates it."""
    ctx: dict[str, Any] = {
        "title": "Tiny",
        "sections": [
            {
                "id": "s1",
                "title": "One",
                "blocks": [
                    {"kind": "paragraph", "text": "Value $x_1$ here."},
                    {"kind": "equation", "latex": r"a = \frac{b}{c}", "label": "1"},
                ],
            }
        ],
    }
    ctx.update(extra)
    return ctx


def hostile_context() -> dict[str, Any]:
    """Return a context whose every user string is :data:`HOSTILE` (escaping tests)."""
    return {
        "title": HOSTILE,
        "authors_note": HOSTILE,
        "sections": [
            {
                "id": "hostile",
                "title": HOSTILE,
                "blocks": [
                    {"kind": "paragraph", "text": HOSTILE},
                    {"kind": "subheading", "text": HOSTILE},
                    {
                        "kind": "equation",
                        "latex": "x^2",
                        "label": "5a_%",
                        "status": HOSTILE,
                        "note": HOSTILE,
                    },
                    {
                        "kind": "table",
                        "caption": HOSTILE,
                        "columns": [HOSTILE, "n"],
                        "rows": [[HOSTILE, -1.5e-9]],
                        "notes": [HOSTILE],
                    },
                    {"kind": "list", "items": [HOSTILE]},
                    {"kind": "code", "text": HOSTILE + "\n  indented", "caption": HOSTILE},
                ],
            }
        ],
        "appendix": {
            "versions": {HOSTILE: HOSTILE},
            "command": HOSTILE,
            "input_name": HOSTILE,
            "input_text": HOSTILE,
        },
    }


def _influence_figure() -> Any:
    """Three stacked panels sharing x: made-up w, v and theta influence lines."""
    n = 201
    xs = [i / (n - 1) for i in range(n)]
    series = []
    for panel, (amp, name) in enumerate([(12.0, "w"), (3.0, "v"), (0.8, "theta")]):
        for k, (speed, phase) in enumerate([(10, 0.0), (20, 0.05), (40, 0.12)]):
            ys = [
                amp * math.sin(math.pi * x) * (1 + 0.15 * k * math.sin(9 * x + phase)) for x in xs
            ]
            series.append(
                {
                    "x": xs,
                    "y": ys,
                    "panel": panel,
                    "label": f"$c$ = {speed} m/s" if panel == 0 else None,
                }
            )
        del name
    return line_figure(
        series,
        xlabel="load position $x_P/\\ell$ (-)",
        ylabel=["$w$ (mm)", "$v$ (mm)", "$\\vartheta$ (mrad)"],
        panels=3,
        width="full",
        panel_height_cm=4.2,
        panel_titles=["vertical deflection", "lateral deflection", "rotation"],
    )


def _many_series_figure() -> Any:
    """One column-width panel with six series (the line-style cycle plus markers)."""
    xs = [i / 40 for i in range(41)]
    series = [
        {"x": xs, "y": [(k + 1) * x * (1 - x) for x in xs], "label": f"$e$ = {0.5 * k:.1f} m"}
        for k in range(6)
    ]
    return line_figure(series, xlabel="$x/\\ell$ (-)", ylabel="$v$ (mm)")


def sample_context() -> dict[str, Any]:
    """Return a context with every block kind, two figures and an appendix.

    Returns
    -------
    dict
        Ready for :func:`ftvib.reports.write_report`.
    """
    versions = {"ftvib": "0.1.0"}
    for dist in ("matplotlib", "jinja2", "latex2mathml"):
        try:
            versions[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            versions[dist] = "not installed"
    return {
        "title": "Flexural-torsional vibration under an eccentric moving load: sample report",
        "authors_note": "Rendered by ftvib from the sample context; numbers are illustrative.",
        "abstract": (
            "This sample exercises the renderer: inline math such as $\\omega_{\\sigma 1}$ "
            "and $C_M = C_S - z_M^2 J_z$, numbered equations with audit badges, a table, "
            "and a three-panel figure.  Special characters stay literal: 100 % & $5 \\$ _x_ "
            "a^b ~ {braces} #1."
        ),
        "sections": [
            {
                "id": "equations",
                "title": "Equations of motion",
                "blocks": [
                    {
                        "kind": "paragraph",
                        "text": (
                            "The free vibration of the beam is governed by Eqs. (5a-c), where "
                            "$v$ is the lateral deflection of the centroid $S$ and $\\vartheta$ "
                            "the rotation of the cross-section."
                        ),
                    },
                    {
                        "kind": "equation",
                        "latex": (
                            "\\begin{aligned} EJ_y w'''' + m\\ddot{w} &= 0, \\\\ "
                            "EJ_z v'''' + EJ_z z_M \\vartheta'''' + m\\ddot{v} &= 0, \\\\ "
                            "EC_S \\vartheta'''' + EJ_z z_M v'''' - GJ_d \\vartheta'' "
                            "+ \\Theta_M \\ddot{\\vartheta} &= 0 \\end{aligned}"
                        ),
                        "label": "5a\u2013c",
                        "status": "verified",
                        "note": "re-derived from the energy functional",
                    },
                    {"kind": "subheading", "text": "Vertical modes"},
                    {
                        "kind": "equation",
                        "latex": "\\omega_{kn}^2 = \\frac{n^4 \\pi^4 E J_y}{m \\ell^4}, "
                        "\\quad n = 1, 2, \\dots",
                        "label": "7",
                        "status": "corrected",
                        "note": "sample note: the paper prints $\\omega_{kn}$ for $\\omega_{kn}^2$",
                    },
                    {
                        "kind": "equation",
                        "latex": "\\bar{v}(x) = \\frac{1}{m z_M \\omega_\\sigma^2} \\left( "
                        "-EC_S \\bar{\\vartheta}'''' + GJ_d \\bar{\\vartheta}'' "
                        "+ \\Theta_M \\omega_\\sigma^2 \\bar{\\vartheta} \\right)",
                        "label": "8",
                        "status": "differs",
                        "note": "sample badge: a term differs from the re-derivation",
                    },
                    {"kind": "equation", "latex": "C_M = C_S - z_M^2 J_z", "label": None},
                    {
                        "kind": "list",
                        "items": [
                            "$J_y$, $J_z$: second moments of area (m$^4$)",
                            "$C_M$: warping constant about the shear centre $M$ (m$^6$)",
                            "$\\Theta_M$: polar mass moment of inertia per length (kg m)",
                        ],
                    },
                ],
            },
            {
                "id": "results",
                "title": "Frequencies and influence lines",
                "blocks": [
                    {
                        "kind": "table",
                        "caption": "Circular frequencies $\\omega_{\\sigma i}$ (rad/s) "
                        "(illustrative numbers, not results).",
                        "columns": [
                            "Case",
                            "$J_z$ (m$^4$)",
                            "$\\omega_{\\sigma 1}$",
                            "$\\omega_{\\sigma 2}$",
                            "$\\omega_{\\sigma 3}$",
                            "Remark",
                        ],
                        "rows": [
                            ["basic", 0.0125, 6.2831853, 25.13274, 56.548668, "reference"],
                            ["$J_z/2$", 0.00625, 4.4428829, 17.771532, 39.985946, None],
                            ["$2 J_z$", 0.025, 8.8857659, 35.543064, 79.971891, "stiff & heavy"],
                            ["tiny", 1.5e-6, -0.000012345, 123456.789, 0.0, "sign test"],
                        ],
                        "digits": 4,
                        "notes": "Made-up numbers for the renderer test (4 significant digits).",
                    },
                    {"kind": "figure", "name": "influence-lines"},
                    {
                        "kind": "paragraph",
                        "text": "Fig. 2 shows the line-style cycle for six series in one column.",
                    },
                    {"kind": "figure", "name": "line-styles"},
                    {"kind": "code", "text": "ftvib response --speed 20 m/s", "caption": "Command"},
                ],
            },
        ],
        "figures": [
            Figure(
                "influence-lines",
                "Influence lines of $w$, $v$ and $\\vartheta$ at midspan for three speeds "
                "(made-up curves for the renderer test).",
                _influence_figure,
            ),
            Figure(
                "line-styles",
                "Six series in one panel: solid, dashed, dotted, dash-dot, then with markers "
                "(made-up curves).",
                _many_series_figure,
            ),
        ],
        "appendix": {
            "versions": versions,
            "command": "ftvib report sample.toml --out report --format html,tex,pdf",
            "input_name": "sample.toml",
            "input_text": SAMPLE_INPUT,
            "notes": ["Floats are printed with a fixed number of significant digits."],
        },
    }
