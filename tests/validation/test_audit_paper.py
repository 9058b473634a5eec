"""Validation: the reproducibility audit of the paper's bridge.

Source: Michaltsos, Sarantithou & Sophianopoulos, J. Sound Vib. 280 (2005) 479-494 --
Table 1 (printed values, ``ftvib/data/table1.csv``), Sec. 3.1 (printed inputs), Sec. 3.2
and the Conclusions (statements); Eqs. (19a, b) for the laws of step 1 (the amplitudes
are proportional to ``P`` and ``e P``); Rayleigh's principle and the parallel-axis theorem
for two verdicts that follow from theorems, not from numbers.

What is asserted here follows from the printed table and from theorems; the fitted values
of step 3 are this project's computation against the printed table (labelled).
"""

from __future__ import annotations

import pytest

from ftvib.audit import AuditReport, run_audit
from ftvib.model.beam import paper_beam

# The whole audit runs once for this module (about 15 s on 2 cores).
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def report() -> AuditReport:
    return run_audit(paper_beam())


def test_table1_one_transposed_entry(report: AuditReport) -> None:
    # Table 1, theta at P = 50000 kp, e = 2 m, 25 m/s is printed 0.01560; the three other
    # entries at 25 m/s give 2 x 0.00825 = 0.01650 (the laws of Eq. 19b; interval from the
    # half-units of the printed digits).  It is the only entry that breaks the laws.
    (v,) = report.consistency.violations
    assert report.table.row(v.row) == {"P": 50000.0, "e": 2.0, "speed": 25.0}
    assert v.column == "theta" and v.decided and v.printed == 0.0156
    assert v.implied_range[0] <= 0.0165 <= v.implied_range[1]
    assert "transposed" in v.note
    assert report.consistency.n_failed == 3  # its three relations, and no other


def test_table1_illegible_entry_is_implied(report: AuditReport) -> None:
    # theta at P = 50000 kp, e = 2 m, 10 m/s is illegible; 2 x 0.00734 +- 2 x 5e-6.
    (m,) = report.consistency.missing
    assert report.table.row(m.row) == {"P": 50000.0, "e": 2.0, "speed": 10.0}
    assert m.implied_range == pytest.approx((0.01467, 0.01469), abs=1e-12)


def test_dependencies(report: AuditReport) -> None:
    # Eq. (19a): w contains P but not e; Eq. (7): only E Jy / m; the derivation and the
    # perturbation of the computed table agree.
    deps = report.dependencies
    assert deps.symbolic["w"] == ["span", "E", "Jy", "m", "P", "speed"]
    assert "Jy" not in deps.symbolic["v"] and "e" in deps.symbolic["theta"]
    assert deps.agree


def test_w_column_explained_by_jy_misprint(report: AuditReport) -> None:
    # This project's closed form against the printed w column: Jy (or E, which w contains
    # only as E Jy) fitted explains it to the rounding level; E at that value would spoil
    # v and theta (which contain E but not Jy), Jy does not; Jy = 0.227, one digit from the
    # printed 0.277, lies within the fit's rounding uncertainty (worst case of +-half a unit
    # in every printed entry) and explains the column as well.
    (w,) = [v for v in report.fit_verdicts if v.column == "w"]
    assert {f.parameter for f in w.explaining} == {"E", "Jy"}
    assert [f.parameter for f in w.consistent] == ["Jy"] and w.stands_out
    jy = w.consistent[0]
    assert abs(jy.fitted - 0.227) <= jy.uncertainty
    assert [(m.printed, m.candidate) for m in w.misprints] == [("0.277", "0.227")]
    (adj,) = report.reconciliation.adjustments
    assert (adj.parameter, adj.adjusted, adj.reason) == ("Jy", 0.227, "misprint")
    # explained = within EXPLAIN_FACTOR (2) x the rounding level of the printed w digits
    assert report.reconciliation.rms_after["w"] <= 2 * w.rounding_level


def test_claim_verdicts_that_follow_from_theorems(report: AuditReport) -> None:
    by_key = {r.claim.key: r for r in report.claims}
    # Rayleigh's principle: Jz adds stiffness and no mass, so with CM fixed no frequency
    # can fall; the paper's "decrease to about 9.50%" fails for every range.
    assert by_key["Jz-decrease"].verdict == "does not hold" and by_key["Jz-decrease"].robust
    # Eq. (19): amplitudes proportional to P, e enters only the coupled amplitudes.
    assert by_key["P-linear"].verdict == "holds"
    assert by_key["e-coupled-only"].verdict == "holds"
    assert len(report.claims) == 15


def test_thetam_about_m_is_impossible(report: AuditReport) -> None:
    # Parallel-axis theorem: about S the moment is ThetaM - m zM^2 = 1476.6 - 2512 x
    # 1.376^2 < 0, so the printed ThetaM cannot be the moment about the shear centre M.
    (about_m,) = [v for v in report.variants if v.name == "ThetaM printed about M"]
    assert not about_m.computable
    assert "-3279.6" in about_m.note


def test_json_document_is_complete(report: AuditReport) -> None:
    doc = report.to_json()
    assert len(doc["consistency"]) == 1
    assert len(doc["fits"]) == 4 + 9 + 9  # w: span, E, Jy, m; v, theta: all but Jy
    assert len(doc["variants"]) == len(report.variants) >= 10
