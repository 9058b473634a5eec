"""Report section "The paper's conclusions": each with whether this computation supports it.

No equation of the paper is implemented here.  The paper's two conclusions (its Sec. 4) are
quoted; each is split into the statements the audit checks (:mod:`ftvib.audit.claims`:
Conclusion 1 is one claim; Conclusion 2 repeats statements of Sec. 3.2, which the audit
transcribes there, plus one on the speed), and its verdict is: supported (every part
holds), partly supported, not supported, or cannot be checked.
"""

from __future__ import annotations

from typing import Any

from ftvib.reports.content.audit import audit_report, claims_table
from ftvib.reports.content.base import ReportData, Section

#: The paper's conclusions (Sec. 4), quoted, and the audit claims each consists of.
CONCLUSIONS: tuple[tuple[str, tuple[str, ...]], ...] = (
    (
        "The coupled out-of-plane lateral-torsional free motions of the beam are "
        "significantly affected primarily by the change of the strong-axis moment of "
        "inertia of the cross-section, and secondarily by the change of the warping "
        "coefficient; the effect of the remaining cross-sectional and geometrical "
        "properties on the free vibration characteristics of the beam can be considered as "
        "negligible.",
        ("conclusion-1",),
    ),
    (
        "The corresponding forced vibrations are strongly affected by the magnitude of the "
        "moving load, a fact valid for all deformations, while the eccentricity affects "
        "only the coupled motions.  The velocity of the moving load also has a considerable "
        "effect on the dynamic deflections and rotations, with the worst combination of "
        "loading parameters being a heavy load traversing the beam with moderate speed and "
        "large eccentricity.",
        ("P-linear", "e-coupled-only", "conclusion-2-speed", "worst-case"),
    ),
)

SUPPORTED, PARTLY, NOT_SUPPORTED, UNCHECKABLE = (
    "supported",
    "partly supported",
    "not supported",
    "cannot be checked",
)

#: The section's title.
TITLE = "The paper's conclusions"


def verdict(results: list[Any]) -> str:
    """Return the verdict on a conclusion from the verdicts of its parts."""
    words = [r.verdict for r in results]
    checked = [w for w in words if w != "cannot be checked"]
    if not checked:
        return UNCHECKABLE
    if all(w == "holds" for w in checked):
        return SUPPORTED if len(checked) == len(words) else PARTLY
    if any(w == "holds" for w in checked):
        return PARTLY
    return NOT_SUPPORTED


def build(data: ReportData) -> Section:
    """Build the conclusions section."""
    sec = Section("conclusions", TITLE)
    rep = audit_report(data)
    by_key = {r.claim.key: r for r in rep.claims}
    summary = []
    for number, (text, keys) in enumerate(CONCLUSIONS, start=1):
        parts = [by_key[k] for k in keys if k in by_key]
        word = verdict(parts) if parts else UNCHECKABLE
        summary.append([f"({number})", text, word.upper()])
        sec.sub(f"Conclusion ({number}): {word}")
        sec.para(f"The paper: \u201c{text}\u201d")
        if parts:
            claims_table(sec, parts, f"The parts of Conclusion ({number}) and their verdicts.")
        sec.para(f"Verdict: {word.upper()}.")
    sec.summary.append(
        "The paper's conclusions: "
        + "; ".join(f"{row[0]} {row[2].lower()}" for row in summary)
        + "."
    )
    sec.add(
        "table",
        caption="The paper's conclusions and whether this computation supports them.",
        columns=["", "conclusion", "verdict"],
        rows=summary,
        align=["l", "p66", "l"],
        size="small",
    )
    return sec
