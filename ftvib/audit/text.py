"""Plain-text rendering of an :class:`~ftvib.audit.findings.AuditReport` (``ftvib audit``)."""

from __future__ import annotations

import textwrap

from ftvib.audit.findings import AuditReport
from ftvib.paper.printed_table1 import COLUMNS

_WIDTH = 100


def _wrap(text: str, indent: str = "    ") -> str:
    return textwrap.fill(text, _WIDTH, initial_indent=indent, subsequent_indent=indent)


def _fmt(x: float | None, spec: str = ".4g") -> str:
    return "-" if x is None or x != x else format(x, spec)


def format_report(report: AuditReport, source: str = "") -> str:
    """Return the report as readable text: five numbered sections and a summary."""
    out = [
        "Reproducibility audit of Michaltsos, Sarantithou & Sophianopoulos, "
        "J. Sound Vib. 280 (2005) 479-494",
    ]
    if source:
        out.append(f"Beam: {source}")
    out += ["", "1. Internal consistency of Table 1", _consistency(report), ""]
    out += ["2. Inputs each column depends on", _dependencies(report), ""]
    out += ["3. Single-input fits to the printed columns", _fits(report), ""]
    out += ["4. The paper's statements", _claims(report), ""]
    out += ["5. Model variants (readings of the text)", _variants(report), ""]
    out += ["Summary"]
    out += [
        textwrap.fill(line, _WIDTH, initial_indent="  - ", subsequent_indent="    ")
        for line in report.summary()
    ]
    return "\n".join(out) + "\n"


def _consistency(report: AuditReport) -> str:
    c = report.consistency
    lines = [
        _wrap(
            f"{len(c.relations)} relations between entries of one column at one speed "
            f"(w = P u_w(c); v = e P u_v(c); theta = e P u_theta(c)), each allowing half a "
            f"unit of the last printed digit: {len(c.relations) - c.n_failed} hold, "
            f"{c.n_failed} fail."
        )
    ]
    for v in c.violations:
        row = report.table.row(v.row)
        lines.append(
            f"    {v.column:<6} P={row['P']:g} kp, e={row['e']:g} m, v={row['speed']:g} m/s: "
            f"printed {v.printed:.5f}, implied {v.implied:.5f} "
            f"({'blamed' if v.decided else 'undecidable'})"
        )
        lines.append(_wrap(v.note, "        "))
    for m in c.missing:
        lines.append(_wrap(m.note))
    return "\n".join(lines)


def _dependencies(report: AuditReport) -> str:
    d = report.dependencies
    lines = [f"    {c:<6} {', '.join(d.symbolic[c])}" for c in COLUMNS]
    if d.agree is not None:
        word = "confirms" if d.agree else "DOES NOT confirm"
        lines.append(_wrap(f"Perturbing each input by 10 % {word} these lists."))
    return "\n".join(lines)


def _fits(report: AuditReport) -> str:
    head = (
        f"    {'column':<6} {'input':<7} {'printed':>11} {'fitted':>11} {'+-':>9} "
        f"{'ratio':>7} {'rms before':>10} {'rms after':>10}  explains"
    )
    blamed = [v for v in report.consistency.violations if v.decided]
    lines = [
        _wrap(
            "Each column against each input it depends on, one at a time (others at their "
            "defaults); relative least squares"
            + (
                f", without the {len(blamed)} entr{'y' if len(blamed) == 1 else 'ies'} "
                "step 1 blames"
                if blamed
                else ""
            )
            + ". Values in the paper's units; +- is the worst-case effect of the rounding of "
            "the printed digits."
        ),
        head,
    ]
    for f in report.fits:
        lines.append(
            f"    {f.column:<6} {f.parameter:<7} {_fmt(f.printed):>11} {_fmt(f.fitted):>11} "
            f"{_fmt(f.uncertainty, '.2g'):>9} {_fmt(f.ratio, '.4f'):>7} "
            f"{_fmt(f.rms_before, '.2%'):>10} {_fmt(f.rms_after, '.2%'):>10}  "
            f"{'yes' if f.explains else 'at bound' if f.at_bound else 'no'}"
            + (" (assumed input)" if f.assumed else "")
        )
    lines.append("")
    lines.extend(_wrap(v.text) for v in report.fit_verdicts)
    lines.append(_wrap(report.reconciliation.text()))
    return "\n".join(lines)


def _claims(report: AuditReport) -> str:
    lines = []
    for r in report.claims:
        robust = "" if r.robust is None else " (robust)" if r.robust else " (depends on the range)"
        lines.append(_wrap(f'[{r.claim.section}] "{r.claim.text}"'))
        lines.append(f"        -> {r.verdict.upper()}{robust}")
        lines.append(_wrap(r.evidence, "        "))
    return "\n".join(lines)


def _variants(report: AuditReport) -> str:
    if not report.variants:
        return "    (not computed)"
    lines = [f"    {'reading':<44} {'w':>8} {'v':>8} {'theta':>8}"]
    for v in report.variants:
        cells = " ".join(f"{_fmt(v.rms.get(c), '.2%'):>8}" for c in COLUMNS)
        lines.append(f"    {v.name:<44} {cells}")
        if v.note:
            lines.append(_wrap(v.note, "        "))
    return "\n".join(lines)
