"""Report section "The cross-section from its geometry" (the ``[section]`` table).

No equation of the paper is implemented here.  The section's plates, its thin-walled
properties (:mod:`ftvib.crosssection.plates`), their comparison with a finite-element
analysis of the solid section when ``sectionproperties`` is installed
(:mod:`ftvib.checks.section_fe`), the masses and the position of the mass centre, and
a drawing of the section to scale.  The beam of every other section of the report is the
one these properties give (:attr:`ftvib.input.config.Config.beam`).
"""

from __future__ import annotations

from typing import Any

from ftvib.checks.section_fe import CONVERGED, available, compare
from ftvib.crosssection import SectionInput
from ftvib.crosssection.mass import COUPLING_WARNING
from ftvib.crosssection.shapes import SHAPE_KEYS
from ftvib.free.mass_centre import mass_centre_shift
from ftvib.model.beam import BEAM_FIELDS
from ftvib.model.units import SI_UNITS
from ftvib.reports.content.base import ReportData, Section, percent, sci, unit_text
from ftvib.reports.content.inputs import SHORT_NAMES, symbol_latex
from ftvib.reports.figcache import spec_figure
from ftvib.reports.texttools import plain

#: The section's title.
TITLE = "Beyond the paper: the cross-section from its geometry"

_SHAPE_NAMES = {
    "I": "an I-girder with unequal flanges",
    "T": "a T-section",
    "channel": "a channel with a horizontal web",
    "U": "a U-trough girder",
    "plates": "a general open section of plates",
}


def _mm(x: float) -> str:
    return sci(1000 * x, 5) + "\u00a0mm"


def _geometry_table(sec: Section, s: SectionInput) -> None:
    if s.shape != "plates":
        rows: list[list[Any]] = []
        for key, meaning in SHAPE_KEYS[s.shape].items():
            rows.append([key.replace("_", " "), meaning, _mm(s.dimensions[key])])
        rows += [[k, "option", plain(v)] for k, v in s.dimensions.items() if isinstance(v, str)]
        sec.add(
            "table",
            caption=f"Dimensions of the section (shape {s.shape!r} of the input).",
            columns=["Dimension", "Meaning", "Value"],
            rows=rows,
            align=["l", "l", "r"],
        )
        return
    rows = [
        [str(i), f"({_mm(p.a[0])}, {_mm(p.a[1])})", f"({_mm(p.b[0])}, {_mm(p.b[1])})", _mm(p.t)]
        for i, p in enumerate(s.props.plates, 1)
    ]
    sec.add(
        "table",
        caption="Plates of the section: centre-line end points $(y, z)$ and thickness $t$.",
        columns=["Plate", "from", "to", "$t$"],
        rows=rows,
        align=["r", "r", "r", "r"],
    )


def _properties_table(sec: Section, data: ReportData, s: SectionInput) -> float | None:
    """Add the properties table; return the largest relative FE difference (None without FE)."""
    fe = None
    if available():
        check = data.step("finite-element cross-section", lambda: compare(s.props))
        fe = {c.name: c for c in check}
    p = s.props
    rows: list[list[Any]] = [["$A$", "area", sci(p.A, 5) + "\u00a0" + unit_text("m^2")]]
    for key in ("Jy", "Jz", "Jd", "CM", "zM"):
        kind = BEAM_FIELDS[key][0]
        rows.append(
            [symbol_latex(key), SHORT_NAMES[key], sci(getattr(p, key), 5) + "\u00a0"
             + unit_text(SI_UNITS[kind].replace("**", "^"))]
        )  # fmt: skip
    worst = None
    if fe is not None:
        worst = max(abs(c.rel) for c in fe.values())
        for row, key in zip(rows, ("A", "Jy", "Jz", "Jd", "CM", "zM"), strict=True):
            row += [sci(fe[key].fe, 5), percent(fe[key].rel, 2)]
    columns = ["Symbol", "Quantity", "Thin-walled"] + (["FE", "difference"] if fe else [])
    notes = [
        "Thin-walled: Vlasov's centre-line theory (Pilkey 2002, Ch. 6; Trahair & Bradford "
        "2008, App. 10.9); $J_y$, $J_z$ include the plates' own $L t^3/12$ "
        f"({sci(p.Jy_own, 3)}, {sci(p.Jz_own, 3)} m$^4$), $C_M$ the secondary warping "
        f"({sci(p.CM_secondary, 3)} m$^6$).  $z_M > 0$: the shear centre $M$ lies above "
        "the centroid $S$."
    ]
    if fe is not None:
        notes.append(
            "FE: sectionproperties (6-node triangles) on the true solid section: the "
            "plates' rectangles with their overlaps and the outer corner blocks, on a mesh "
            f"refined {check.refinements} times until $J_d$, $C_M$, $z_M$ changed by less "
            f"than {100 * CONVERGED:g} %"
            + ("" if check.converged else " (not reached: the mesh did not converge)")
            + ".  Difference (thin-walled $-$ FE)/|FE|, for $z_M$ relative to the depth; "
            f"thin-walled theory predicts it of order $t/b$ = {check.t_over_b:.2g} here "
            "(validated: it falls in proportion to the plate thickness)."
        )
    sec.add(
        "table",
        caption="Cross-section properties computed from the geometry"
        + (" and by finite elements." if fe else "."),
        columns=columns,
        rows=rows,
        align=["l", "l", "r"] + (["r", "r"] if fe else []),
        notes=notes,
    )
    return worst


def _mass_text(sec: Section, data: ReportData, s: SectionInput) -> None:
    m = s.mass
    rows = [["steel", sci(m.steel_m, 5), sci(s.props.zS, 4), "0", sci(m.steel_ThetaM, 5)]]
    for x in s.extras:
        rows.append([plain(x.name), sci(x.mass, 5), sci(x.z, 4), f"$\\pm${sci(x.y, 4)}" if x.y else "0",
                     sci(x.polar, 5)])  # fmt: skip
    sec.add(
        "table",
        caption=f"Masses per unit length (steel density {sci(s.density, 5)} kg/m$^3$).",
        columns=["Mass", "$m$ (kg/m)", "$z$ (m)", "$y$ (m)", "own polar (kg m)"],
        rows=rows,
        align=["l", "r", "r", "r", "r"],
        notes=[
            f"Total $m$ = {sci(m.m, 6)} kg/m and $\\Theta_M$ = {sci(m.ThetaM, 6)} kg m about "
            "$S$ (the axis of the paper's rotary inertia), with each mass's own polar "
            "moment and $m_i r_i^2$."
        ],
    )
    text = (
        f"The mass centre lies {sci(abs(m.offset), 4)} m {'above' if m.offset >= 0 else 'below'} "
        f"the centroid $S$ (coupling $d\\sqrt{{m/\\Theta_M}}$ = {sci(s.coupling, 3)}).  "
        "The paper's model (Eq. 5) puts the mass centre at $S$: it neglects the inertial "
        "coupling term $m d\\,\\dot v\\,\\dot\\vartheta$ of the kinetic energy."
    )
    model = data.config.model
    if model is not None and "mass_centre" in model.names:
        _, lo, hi, lo_d, hi_d = mass_centre_shift(data.beam, float(model.mass_centre or 0.0), 1)[0]
        origin = "from this section" if "mass_centre" in model.from_section else "as given"
        text += (
            f"  The input's [model] table includes it (mass centre {sci(model.mass_centre, 4)} "
            f"m above $S$, {origin}): its first coupled frequencies are the model's own, "
            f"{sci(lo_d, 4)} and {sci(hi_d, 4)} rad/s (the exact roots of the $2\\times$2 modal "
            f"problem with the full mass matrix), against {sci(lo, 4)} and {sci(hi, 4)} rad/s "
            f"of the paper's model ({percent(lo_d / lo - 1)}, {percent(hi_d / hi - 1)})."
        )
    elif m.offset != 0:
        _, lo, hi, lo_d, hi_d = mass_centre_shift(data.beam, m.offset, 1)[0]
        text += (
            "  With it included (the 2$\\times$2 modal problem of Eq. 5 for $n = 1$ with the "
            "mass matrix $[[m, m d], [m d, \\Theta_M]]$), the first coupled frequencies "
            f"would be {sci(lo_d, 4)} and {sci(hi_d, 4)} rad/s instead of {sci(lo, 4)} and "
            f"{sci(hi, 4)} rad/s ({percent(lo_d / lo - 1)}, {percent(hi_d / hi - 1)})."
        )
        if abs(s.coupling) > COUPLING_WARNING:
            text += (
                "  This is not negligible: the coupled frequencies and responses of this "
                "report, which follow the paper's model, are affected by this simplification."
            )
    sec.para(text)
    sec.summary.append(
        f"The cross-section was computed from its plates; its mass centre lies "
        f"{sci(m.offset, 3)} m from $S$, which the paper's model neglects."
    )


def _figure(s: SectionInput) -> Any:
    p = s.props
    series: list[dict[str, Any]] = []
    for i, ring in enumerate(p.outline()):
        series.append(
            {
                "x": [q[0] for q in ring],
                "y": [q[1] for q in ring],
                "style": {"color": "black", "linestyle": "solid", "linewidth": 0.8},
                "label": "plates (to scale)" if i == 0 else None,
            }
        )
    zs = [q[1] for ring in p.outline() for q in ring] + [p.zM_coord, *(x.z for x in s.extras)]
    series.append(
        {
            "x": [p.yS, p.yS],
            "y": [min(zs), max(zs)],
            "style": {"color": "black", "linestyle": "dashdot", "linewidth": 0.5},
            "label": "axis of symmetry $z$",
        }
    )
    markers = [
        ([p.yS], [p.zS], "o", "centroid $S$"),
        ([p.yM], [p.zM_coord], "s", "shear centre $M$"),
        ([p.yS], [s.mass.zG], "^", "mass centre"),
    ]
    if s.extras:
        ys = [v for x in s.extras for v in ((p.yS - x.y, p.yS + x.y) if x.y else (p.yS,))]
        zz = [x.z for x in s.extras for _ in ((0, 1) if x.y else (0,))]
        markers.append((ys, zz, "v", "non-structural masses"))
    for xs, ys_, marker, label in markers:
        series.append(
            {
                "x": xs,
                "y": ys_,
                "style": {"color": "black", "linestyle": "none", "marker": marker,
                          "markerfacecolor": "white", "markersize": 4},
                "label": label,
            }
        )  # fmt: skip
    spec = {
        "series": series,
        "xlabel": "$y$ (m)",
        "ylabel": "$z$ (m)",
        "width": "full",
        "panel_height_cm": 7.0,
        "legend": "outside",
        "aspect": "equal",
    }
    return spec_figure(
        "crosssection-outline",
        "The cross-section to scale: plates of the input with their thickness, the centroid "
        "$S$, the shear centre $M$ and the mass centre ($y$ lateral, $z$ upward).",
        spec,
    )


def build(data: ReportData) -> Section:
    """Build the cross-section section."""
    s: SectionInput = data.config.section
    sec = Section("crosssection", TITLE)
    sec.para(
        f"The input gives the cross-section by its geometry, {_SHAPE_NAMES[s.shape]} "
        f"({len(s.props.plates)} plates), instead of the properties "
        "$J_y, J_z, J_d, C_M, z_M, m, \\Theta_M$; these are computed here by the theory of "
        "thin-walled open sections and used as the beam of every other section of this "
        "report (with the span, $E$ and $G$ of the input)."
    )
    _geometry_table(sec, s)
    worst = _properties_table(sec, data, s)
    if worst is None:
        sec.para(
            "The finite-element check is not available in this build (install it with "
            "pip install ftvib[sections])."
        )
    else:
        sec.para(
            f"The thin-walled values and the finite elements agree to {sci(100 * worst, 2)} % "
            "or better; the difference is that of the centre-line idealisation, of order "
            "$t/b$."
        )
    for w in s.warnings:
        if "mass centre" not in w:
            sec.para(["Warning: ", plain(w), "."])
    _mass_text(sec, data, s)
    sec.figure(_figure(s))
    return sec
