"""Report section "Audit of the paper": printed equations, Table 1, claims.

No equation of the paper is implemented here.  The equation audit is the derivation's
(:mod:`ftvib.derivation.compare_printed`: each printed equation against the derived one by symbolic
identity); the numbers and statements come from :func:`ftvib.audit.run_audit`: the internal
consistency of the printed Table 1, the inputs each column depends on, single-input fits
(which one input, changed by how much, would reproduce a printed column), other readings
of the text, and the statements of Secs. 3.1-3.2 with verdicts and evidence.
"""

from __future__ import annotations

from typing import Any

from ftvib.audit import AuditReport, run_audit
from ftvib.paper.table1 import compute_table1
from ftvib.reports.content.base import (
    ReportData,
    Section,
    mixed_text,
    note_text,
    percent,
    sci,
    unit_text,
)
from ftvib.reports.content.forced import SCALE, table1_cells
from ftvib.reports.content.inputs import symbol_latex

#: The section's title.
TITLE = "Audit of the paper"

#: The Table 1 columns and how the report names them.
COLUMN_NAMES = {"w": "max $w$", "v": "min $v$", "theta": "max $\\vartheta$"}


def audit_report(data: ReportData) -> AuditReport:
    """:func:`ftvib.audit.run_audit` for the input (memoised)."""
    return data.step(  # type: ignore[no-any-return]
        "audit: Table 1 consistency, fits, claims, variants", lambda: run_audit(data.config)
    )


def _equations(sec: Section, data: ReportData) -> None:
    sec.sub("Printed equations")
    rows = [
        [f"({a['label']})", a["title"], a["status"], note_text(a["note"])]
        for a in data.derived.audit
    ]
    sec.add(
        "table",
        caption="The paper's printed equations against the derivation (symbolic identity, "
        "$\\mathrm{simplify}(a - b) = 0$).",
        columns=["Eq.", "what", "status", "note"],
        rows=rows,
        align=["l", "p28", "l", "p46"],
        size="small",
    )
    differs = [a["label"] for a in data.derived.audit if a["status"] == "differs"]
    if differs:
        sec.para(
            "Equations that differ from the derivation as printed: "
            + ", ".join(f"({d})" for d in differs)
            + "; the notes say what differs.  The computation uses the derived forms."
        )
    else:
        sec.para("Every audited equation of the paper agrees with the derivation.")


#: The load inputs' symbols (the beam's come from :func:`symbol_latex`).
LOAD_SYMBOLS = {"P": "$P_z$", "e": "$e$", "speed": "$c$"}


def _param(name: str) -> str:
    if name in LOAD_SYMBOLS:
        return LOAD_SYMBOLS[name]
    try:
        return symbol_latex(name)
    except KeyError:
        return name


def _consistency(sec: Section, rep: Any) -> None:
    c = rep.consistency
    sec.sub("Table 1: internal consistency")
    sec.para(
        "Eq. (16) is linear: every printed column must be proportional to $P_z$; $v$ and "
        "$\\vartheta$ to $e$; $w$ must not depend on $e$.  In interval arithmetic on the "
        f"printed digits, {len(c.relations) - c.n_failed} of {len(c.relations)} such "
        "relations between entries of Table 1 hold."
    )
    if c.violations:
        rows = []
        for v in c.violations:
            case = rep.table.row(v.row)
            rows.append(
                [
                    f"{case['P']:g} kp, {case['e']:g} m, {case['speed']:g} m/s",
                    COLUMN_NAMES.get(v.column, v.column),
                    v.printed,
                    v.implied,
                    "yes" if v.decided else "no",
                    note_text(v.note),
                ]
            )
        sec.add(
            "table",
            caption="Printed entries of Table 1 that break the linearity of Eq. (16), with "
            "the value the other entries imply.",
            columns=["case", "column", "printed", "implied", "blamed", "note"],
            rows=rows,
            align=["l", "l", "r", "r", "l", "p40"],
            digits=4,
            size="small",
        )
    for m in getattr(c, "missing", []):
        sec.para(note_text(m.note))


def _fits(sec: Section, rep: Any) -> None:
    sec.sub("Table 1: which single input would explain it")
    deps = rep.dependencies
    sec.para(
        "From the free symbols of the derived expressions, "
        + "; ".join(
            f"{COLUMN_NAMES[c]} depends on " + ", ".join(_param(p) for p in deps.symbolic[c])
            for c in COLUMN_NAMES
            if c in deps.symbolic
        )
        + (
            " (confirmed by perturbing each input)."
            if deps.agree
            else "."
            if deps.agree is None
            else " (the perturbation check DISAGREES)."
        )
        + "  Each printed column is fitted by least squares varying one of these inputs "
        "at a time, the others at their values in the input table; nothing in the rest of "
        "the report uses a fitted value."
    )
    rows = []
    for f in rep.fits:
        rows.append(
            [
                COLUMN_NAMES.get(f.column, f.column),
                _param(f.parameter) + (" (assumed)" if f.assumed else ""),
                f"{sci(f.printed, 5)}",
                f"{sci(f.fitted, 5)}",
                percent(f.ratio - 1.0, 1),
                percent(f.rms_before, 1),
                percent(f.rms_after, 2),
                "yes" if f.explains else ("at bound" if f.at_bound else "no"),
            ]
        )
    sec.add(
        "table",
        caption="Single-input least-squares fits of the printed Table 1 columns: the input "
        "varied, its value used here and the value that fits best (the paper's units), the "
        "change needed, and the rms relative residual before and after.",
        columns=[
            "column",
            "input",
            "used",
            "fitted",
            "change",
            "rms before",
            "rms after",
            "explains",
        ],
        rows=rows,
        align=["l", "l", "r", "r", "r", "r", "r", "l"],
        size="small",
        notes=[
            "explains: the fit leaves residuals at the level the rounding of the printed digits alone would leave."
        ],
    )
    sec.add("list", items=[note_text(v.text) for v in rep.fit_verdicts])


def _reconciliation(sec: Section, data: ReportData, rep: Any) -> None:
    rec = getattr(rep, "reconciliation", None)
    if rec is None:
        return
    sec.sub("Table 1: the inputs that would reach agreement")
    if not rec.adjustments:
        sec.para(
            "No column of Table 1 singles out one input that explains it: no input is "
            "changed, and Table 1 stays as computed with the defaults in the forced-vibration section."
        )
        return
    rows = [
        [
            _param(a.parameter),
            sci(a.printed, 5),
            sci(a.adjusted, 5),
            unit_text(a.unit),
            percent(a.adjusted / a.printed - 1.0, 1),
            "one-digit misprint" if a.reason == "misprint" else "least-squares fit",
            COLUMN_NAMES.get(a.column, a.column),
        ]
        for a in rec.adjustments
    ]
    sec.para(
        "The forced-vibration section computes Table 1 with the inputs as given (no change).  "
        "Where the fits single out one input for a column (and it leaves the other columns "
        "as they are), the audit changes it, to the one-digit misprint of the printed "
        "numeral that explains the column if there is one, else to the fitted value, and "
        "recomputes the table with all changes together:"
    )
    sec.add(
        "table",
        caption="Inputs changed to reach agreement with the printed Table 1, and by how much.",
        columns=["input", "printed or assumed", "changed to", "unit", "change", "how", "for"],
        rows=rows,
        align=["l", "r", "r", "l", "r", "l", "l"],
        size="small",
        notes=(
            [f"Two columns ask for different values of: {', '.join(rec.conflicts)}; not changed."]
            if rec.conflicts
            else []
        ),
    )
    sec.add(
        "table",
        caption="Rms relative deviation of each Table 1 column from the printed values, with "
        "the defaults and with the changed inputs.",
        columns=["column", "defaults", "changed inputs"],
        rows=[
            [COLUMN_NAMES[c], percent(rec.rms_before[c], 2), percent(rec.rms_after[c], 2)]
            for c in COLUMN_NAMES
            if c in rec.rms_before
        ],
        align=["l", "r", "r"],
        size="small",
    )
    _reconciled_table1(sec, data, rec.beam)


def _reconciled_table1(sec: Section, data: ReportData, beam: Any) -> None:
    rows = data.step("Table 1 with the reconciled inputs", lambda: compute_table1(beam))
    cells = table1_cells(rows)
    cols = ["$P_z$ (kp)", "$e$ (m)", "$c$ (m/s)"]
    for q in ("w", "v", "theta"):
        cols += [f"{COLUMN_NAMES[q]} ({SCALE[q][1]})", "paper", "dev."]
    sec.add(
        "table",
        caption="Table 1 recomputed with the changed inputs of the table above, beside the "
        "printed values (compare the table of the forced-vibration section, computed with "
        "the inputs as given).",
        columns=cols,
        rows=cells,
        digits=3,
        size="footnotesize",
        align=["r"] * len(cols),
    )


def _variants(sec: Section, rep: Any) -> None:
    if not rep.variants:
        return
    sec.sub("Table 1 under other readings of the text")
    rows = []
    for v in rep.variants:
        rows.append(
            [
                note_text(v.name),
                note_text(v.description) + ("" if v.computable else f" ({note_text(v.note)})"),
                *[
                    percent(v.rms.get(c), 1) if v.rms.get(c) is not None else None
                    for c in COLUMN_NAMES
                ],
            ]
        )
    sec.add(
        "table",
        caption="Rms relative deviation of the recomputed Table 1 from the printed one under "
        "several readings of the paper (the first is the reading used in this report).",
        columns=["reading", "description", *COLUMN_NAMES.values()],
        rows=rows,
        align=["p22", "p30", "r", "r", "r"],
        size="small",
    )


def claims_table(sec: Section, claims: list[Any], caption: str) -> None:
    """Append a table of claim results (statement, verdict, evidence)."""
    rows = [
        [
            r.claim.section,
            mixed_text(r.claim.text),
            r.verdict.replace(" ", "\u00a0"),
            note_text(r.evidence),
        ]
        for r in claims
    ]
    sec.add(
        "table",
        caption=caption,
        columns=["Sec.", "the paper says", "verdict", "evidence (this computation)"],
        rows=rows,
        align=["l", "p30", "l", "p42"],
        size="footnotesize",
    )


def build(data: ReportData) -> Section:
    """Build the audit section."""
    sec = Section("audit", TITLE)
    _equations(sec, data)
    rep = audit_report(data)
    _consistency(sec, rep)
    _fits(sec, rep)
    _reconciliation(sec, data, rep)
    _variants(sec, rep)
    sec.sub("The statements of Secs. 3.1 and 3.2")
    claims = [r for r in rep.claims if r.claim.section != "4"]
    claims_table(
        sec,
        claims,
        "The paper's statements on its results, each checked against this computation.",
    )
    return sec
