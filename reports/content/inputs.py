"""Report section "The beam and its data": the input table (paper Sec. 3.1) and the load cases.

No equation of the paper is implemented here.  Each beam quantity is listed with its
symbol, its value in the paper's technical units (kp, m, s) and in SI; the quantities the
paper does not print (:data:`ftvib.model.beam.ASSUMED_FIELDS`, E and G) are marked as
assumptions.  The load cases are those of the paper's Sec. 3.2 / Table 1.
"""

from __future__ import annotations

from ftvib.derivation.symbols import BEAM_NAMES, BEAM_SYMBOLS
from ftvib.model.beam import ASSUMED_FIELDS, BEAM_FIELDS, paper_beam
from ftvib.model.units import SI_UNITS, registry
from ftvib.reports.content import supports
from ftvib.reports.content.base import ReportData, Section, sci, unit_text
from ftvib.reports.content.mathfmt import paper_latex
from ftvib.reports.texttools import Text, concat, plain

#: The load cases of the paper's Sec. 3.2: (P in kp, speeds in m/s); e = 1 and 2 m each.
PAPER_LOADS: tuple[tuple[float, tuple[float, ...]], ...] = (
    (1500.0, (20.0, 25.0, 30.0, 35.0, 40.0)),
    (50000.0, (10.0, 15.0, 20.0, 25.0)),
)

PAPER_ECCENTRICITIES = (1.0, 2.0)

#: The section's title.
TITLE = "The beam and its data"

#: Short names of the beam quantities for the input table.
SHORT_NAMES = {
    "span": "span",
    "E": "Young's modulus",
    "G": "shear modulus",
    "Jy": "second moment of area, vertical bending",
    "Jz": "second moment of area, lateral bending",
    "Jd": "Saint-Venant torsion constant",
    "CM": "warping constant about $M$",
    "zM": "distance from $S$ to $M$ (signed)",
    "m": "mass per unit length",
    "ThetaM": "polar mass moment of inertia per length",
}

_SYMBOL = dict(zip(BEAM_NAMES, BEAM_SYMBOLS, strict=True))


def symbol_latex(field: str) -> str:
    """Inline-math LaTeX of a beam field's symbol (``"Jz"`` -> ``"$J_{z}$"``)."""
    return "$" + paper_latex(_SYMBOL[field]) + "$"


def in_unit(value_si: float, kind: str, unit: str) -> float:
    """Convert an SI magnitude of ``kind`` to ``unit``."""
    ureg = registry()
    return float(ureg.Quantity(value_si, SI_UNITS[kind]).to(unit).magnitude)


def build(data: ReportData) -> Section:
    """Build the input section: beam table, derived C_S, load cases."""
    beam = data.beam
    sec = Section("inputs", TITLE)
    source: Text = (
        "the embedded default (the paper's bridge)"
        if data.config.source_name.startswith("<default")
        else ["the input file ", plain(data.config.source_name)]
    )
    sec.para(
        concat(
            "The beam is simply supported with fork supports (Fig. 1 of the paper): "
            if not supports.applies(data.config)
            else "The beam has the supports of the next sections (not the paper's forks): ",
            "$w$ is the vertical deflection, $v$ the lateral deflection of the centroid $S$ and "
            "$\\vartheta$ the rotation of the cross-section; the shear centre $M$ lies at the "
            "signed distance $z_M$ from $S$.  Its data are read from ",
            source,
            " (reproduced with its SHA-256 hash in Appendix A).",
        )
    )
    differs = [f for f in BEAM_NAMES if getattr(beam, f) != getattr(paper_beam(), f)]
    rows = []
    for name in BEAM_NAMES:
        kind, unit, _meaning = BEAM_FIELDS[name]
        value = getattr(beam, name)
        if name in ASSUMED_FIELDS:
            status = "ASSUMED"
        elif name in differs:
            status = "input"
        else:
            status = "printed"
        rows.append(
            [
                symbol_latex(name),
                SHORT_NAMES.get(name, name),
                sci(in_unit(value, kind, unit), 6) + "\u00a0" + unit_text(unit),
                sci(value, 6) + "\u00a0" + unit_text(SI_UNITS[kind]),
                status,
            ]
        )
    sec.add(
        "table",
        caption="Beam data in the paper's technical units and in SI (1 kp = 9.80665 N).",
        columns=["Symbol", "Quantity", "Paper's units", "SI", "Source"],
        rows=rows,
        align=["l", "l", "r", "r", "l"],
        notes=[
            "printed: as printed in the paper's Sec. 3.1.  ASSUMED: E and G are not printed "
            "by the paper; the values used are ASSUMPTIONS (the usual steel moduli of the "
            "paper's era, $E = 2.1 \\times 10^{10}$ kp/m$^2$, $G = 8.1 \\times 10^{9}$ "
            "kp/m$^2$, unless the input file gives others).  Every result below depends on "
            "them; the audit section tests how far they explain the differences from the "
            "printed numbers.  input: differs from the paper's bridge.",
            "The paper prints $m = 2512$ with the unit 'kp m/s$^2$' in Sec. 3.1; it is read "
            "as kp s$^2$/m$^2$ (mass per metre), the only reading with the dimension of a "
            "line mass.",
        ],
    )
    if differs:
        sec.para(
            "The input differs from the paper's bridge in: "
            + ", ".join(symbol_latex(f) for f in differs)
            + ".  Comparisons with the paper's printed numbers then compare different beams."
        )
    sec.para(
        "Derived: the warping constant about the centroid, $C_S = C_M + z_M^2 J_z = $ "
        f"{sci(beam.CS, 6)} m$^6$ (the paper's definition after Eq. (8))."
    )
    if supports.applies(data.config):
        return sec  # the paper's load cases are of its fork-supported span
    rows = []
    for P, speeds in PAPER_LOADS:
        for e in PAPER_ECCENTRICITIES:
            rows.append([sci(P), sci(P * 9.80665, 5), sci(e), ", ".join(sci(c) for c in speeds)])
    sec.add(
        "table",
        caption="Moving-load cases of the paper's Sec. 3.2 (a constant force $P_z$ at "
        "eccentricity $e$ crossing the span at speed $v$; the report writes the speed $c$).",
        columns=["$P_z$ (kp)", "$P_z$ (N)", "$e$ (m)", "speeds $c$ (m/s)"],
        rows=rows,
        align=["r", "r", "r", "l"],
    )
    return sec
