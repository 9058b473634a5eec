"""The whole audit: :func:`run_audit` runs the five steps and returns an :class:`AuditReport`.

Steps: (1) internal consistency of the printed Table 1
(:mod:`~ftvib.audit.consistency`), (2) the inputs each column depends on
(:mod:`~ftvib.audit.dependencies`), (3) single-input fits (:mod:`~ftvib.audit.fits`),
(4) the paper's claims (:mod:`~ftvib.audit.claims`), (5) model variants
(:mod:`~ftvib.audit.variants`).  :meth:`AuditReport.to_json` gives the ``ftvib audit
--json`` document, :meth:`AuditReport.summary` the findings in plain words.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any

from ftvib.audit.cases import TableModel, at_cases, cases_of
from ftvib.audit.claims import HOLDS, UNCHECKED, ClaimResult, check_claims
from ftvib.audit.consistency import ConsistencyResult, check_consistency, without_blamed
from ftvib.audit.context import ClaimContext, PositionModel
from ftvib.audit.dependencies import INPUTS, Dependencies, dependencies
from ftvib.audit.explain import ColumnVerdict, column_verdicts
from ftvib.audit.fits import Fit, fit_columns
from ftvib.audit.freqstudy import FrequencyStudy, check_varied
from ftvib.audit.reconcile import Reconciliation, reconcile
from ftvib.audit.tablemodel import position_model, response_model
from ftvib.audit.variants import VariantResult, compute_variants
from ftvib.model.beam import Beam, paper_beam
from ftvib.paper.printed_table1 import COLUMNS, PrintedTable, load_table1


def _num(x: float | None) -> float | None:
    """Return a float for JSON: None for missing or non-finite values."""
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


@dataclass
class AuditReport:
    """The five parts of the audit.

    Attributes
    ----------
    beam : Beam
        The beam audited.
    table : PrintedTable
        The printed Table 1.
    consistency : ConsistencyResult
        Step 1.
    dependencies : Dependencies
        Step 2.
    fits : list of Fit
        Step 3, grouped by column, each group ranked by residual after the fit; fitted to
        the printed table without the entries step 1 blames (as are the variants).
    fit_verdicts : list of ColumnVerdict
        Step 3, one verdict per column.
    reconciliation : Reconciliation
        Step 3: the inputs changed to reach agreement and the deviations with the changes.
    claims : list of ClaimResult
        Step 4.
    variants : list of VariantResult
        Step 5, the basic reading first.
    seconds : dict of str to float
        Wall time of each step.
    """

    beam: Beam
    table: PrintedTable
    consistency: ConsistencyResult
    dependencies: Dependencies
    fits: list[Fit]
    fit_verdicts: list[ColumnVerdict]
    reconciliation: Reconciliation
    claims: list[ClaimResult]
    variants: list[VariantResult]
    seconds: dict[str, float] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        """Return the ``ftvib audit --json`` document.

        Its shape is fixed: tests/unit/test_audit_cli.py.
        """
        return {
            "consistency": [
                {
                    "row": self.table.row(v.row),
                    "column": v.column,
                    "printed": _num(v.printed),
                    "implied": _num(v.implied),
                    "note": v.note,
                }
                for v in self.consistency.violations
            ],
            "dependencies": {c: list(self.dependencies.symbolic[c]) for c in COLUMNS},
            "fits": [
                {
                    "column": f.column,
                    "parameter": f.parameter,
                    "printed": _num(f.printed),
                    "fitted": _num(f.fitted),
                    "uncertainty": _num(f.uncertainty),
                    "rms_relative_residual_before": _num(f.rms_before),
                    "rms_relative_residual_after": _num(f.rms_after),
                }
                for f in self.fits
            ],
            "claims": [
                {
                    "section": r.claim.section,
                    "text": r.claim.text,
                    "parameter": r.claim.parameter,
                    "verdict": r.verdict,
                    "evidence": r.evidence,
                }
                for r in self.claims
            ],
            "variants": [
                {
                    "name": v.name,
                    "rms_relative_deviation": {c: _num(v.rms.get(c)) for c in COLUMNS},
                }
                for v in self.variants
            ],
        }

    def summary(self) -> list[str]:
        """Return the findings in plain words, one sentence or two each."""
        out = [_consistency_line(self.consistency)]
        out.extend(v.note for v in self.consistency.violations)
        out.extend(m.note for m in self.consistency.missing)
        out.append(_dependency_line(self.dependencies))
        out.extend(v.text for v in self.fit_verdicts)
        out.append(self.reconciliation.text())
        out.append(_claims_line(self.claims))
        out.extend(
            f'Claim not supported ({r.claim.section}): "{r.claim.text}"'
            + ("" if r.robust else " (verdict depends on the range)")
            for r in self.claims
            if r.verdict not in (HOLDS, UNCHECKED)
        )
        out.extend(_variant_lines(self.variants))
        return out


def _consistency_line(c: ConsistencyResult) -> str:
    decided = sum(v.decided for v in c.violations)
    undecided = len(c.violations) - decided
    line = (
        f"Table 1 consistency: {len(c.relations) - c.n_failed} of {len(c.relations)} relations "
        f"(linear in P; v, theta linear in e; w independent of e) hold within the rounding of "
        f"the printed digits"
    )
    if c.violations:
        line += f"; {decided} entry(ies) blamed by majority, {undecided} undecidable"
    return line + "."


def _dependency_line(d: Dependencies) -> str:
    parts = []
    for c in COLUMNS:
        missing = [p for p in INPUTS if p not in d.symbolic[c]]
        parts.append(f"{c} on {', '.join(d.symbolic[c])} (not {', '.join(missing) or '-'})")
    if d.agree is None:
        check = ""
    elif d.agree:
        check = "; confirmed by perturbing each input"
    else:
        assert d.numeric is not None  # agree is None exactly when numeric is None
        diffs = []
        for c in COLUMNS:
            lost = [p for p in d.symbolic[c] if p not in d.numeric[c]]
            extra = [p for p in d.numeric[c] if p not in d.symbolic[c]]
            if lost:
                diffs.append(f"{c} does not change with {', '.join(lost)} at this beam")
            if extra:
                diffs.append(f"{c} changes with {', '.join(extra)}, absent from the derivation")
        check = "; the numerical check differs: " + "; ".join(diffs)
    return "Dependencies from the derivation: " + "; ".join(parts) + check + "."


def _claims_line(claims: list[ClaimResult]) -> str:
    counts = {w: sum(r.verdict == w for r in claims) for w in (HOLDS, "does not hold", UNCHECKED)}
    return (
        f"Claims: {len(claims)} statements checked: {counts[HOLDS]} hold, "
        f"{counts['does not hold']} do not hold, {counts[UNCHECKED]} cannot be checked."
    )


def _variant_lines(variants: list[VariantResult]) -> list[str]:
    if not variants:
        return []
    out = []
    for c in COLUMNS:
        ok = [
            (rms, v) for v in variants if (rms := v.rms.get(c)) is not None and math.isfinite(rms)
        ]
        basic = variants[0].rms.get(c)
        if not ok or basic is None:
            continue
        best_rms, best = min(ok, key=lambda pair: pair[0])
        if best_rms >= basic * (1.0 - 1e-3):
            out.append(
                f"Model variants, {c}: no reading reproduces Table 1 better than the basic one "
                f"(rms relative deviation {basic:.2%})."
            )
        else:
            out.append(
                f"Model variants, {c}: best '{best.name}' (rms relative deviation "
                f"{best_rms:.2%}; basic reading {basic:.2%})."
            )
    out.extend(f"Variant '{v.name}': {v.note}" for v in variants if v.note and not v.computable)
    return out


def default_models() -> tuple[TableModel, PositionModel]:
    """Return this project's closed-form table and position models (:mod:`ftvib.audit.tablemodel`)."""
    return response_model(), position_model()


def run_audit(
    config_or_beam: Any = None,
    *,
    table: PrintedTable | None = None,
    model: TableModel | None = None,
    positions: PositionModel | None = None,
    variants: bool = True,
) -> AuditReport:
    """Run the whole audit.

    Parameters
    ----------
    config_or_beam : Config or Beam, optional
        The beam audited (default :func:`ftvib.model.beam.paper_beam`).
    table : PrintedTable, optional
        The printed table (default the paper's Table 1).
    model, positions : callable, optional
        Table and position models (default this project's closed form); give both or none.
    variants : bool
        Compute the model variants (step 5).

    Returns
    -------
    AuditReport
    """
    beam = getattr(config_or_beam, "beam", config_or_beam)
    beam = paper_beam() if beam is None else beam
    check_varied(beam)
    table = load_table1() if table is None else table
    if model is None:
        model, positions = default_models()
    seconds: dict[str, float] = {}
    t0 = time.perf_counter()
    consistency = check_consistency(table)
    seconds["consistency"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    cases = cases_of(table)
    deps = dependencies(model, beam, cases)
    seconds["dependencies"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    beam_model = at_cases(model, cases)
    fit_table = without_blamed(table, consistency)
    fits = fit_columns(beam_model, beam, fit_table, deps.symbolic)
    verdicts = column_verdicts(fits, fit_table, beam_model(beam), beam_model, beam)
    reconciliation = reconcile(verdicts, beam_model, beam, fit_table)
    seconds["fits"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    adjusted = reconciliation.beam if reconciliation.adjustments else None
    ctx = ClaimContext(beam, FrequencyStudy(beam), table, model, positions, adjusted)
    claims = check_claims(ctx)
    seconds["claims"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    results = compute_variants(beam, fit_table) if variants else []
    seconds["variants"] = time.perf_counter() - t0
    return AuditReport(
        beam, table, consistency, deps, fits, verdicts, reconciliation, claims, results, seconds
    )
