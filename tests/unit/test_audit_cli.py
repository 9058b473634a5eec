"""``ftvib audit``: the JSON document has exactly its documented shape; the text has the five
sections and a summary; a bad ``--config`` exits 2 with one line.

The report is built once with a synthetic table model (defined here, regression-free) so
the test does not pay for the full audit (the paper's audit is tests/validation).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from cli_tools import run

import ftvib.audit
from ftvib.audit.cases import LoadCases
from ftvib.audit.findings import AuditReport, run_audit
from ftvib.model.beam import Beam, paper_beam


def synthetic(beam: Beam, cases: LoadCases) -> dict[str, np.ndarray]:
    k = beam.G * beam.Jd + beam.E * beam.CM * (np.pi / beam.span) ** 2
    w = cases.P * beam.span**3 / (48 * beam.E * beam.Jy) * (1 + cases.speed / 100)
    theta = cases.e * cases.P * beam.span / (4 * k) * (1 + cases.speed / 120)
    return {"w": w, "v": -theta * beam.zM, "theta": theta}


@pytest.fixture(scope="module")
def report() -> AuditReport:
    return run_audit(paper_beam(), model=synthetic, variants=False)


def test_json_shape(
    report: AuditReport, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr(ftvib.audit, "run_audit", lambda config: report)
    code, out, err = run(capsys, "audit", "--json")
    assert (code, err) == (0, "")
    doc = json.loads(out)
    assert list(doc) == ["consistency", "dependencies", "fits", "claims", "variants"]
    (entry,) = doc["consistency"]  # the transposed theta of the printed table
    assert list(entry) == ["row", "column", "printed", "implied", "note"]
    assert entry["row"] == {"P": 50000.0, "e": 2.0, "speed": 25.0}
    assert entry["column"] == "theta"
    assert list(doc["dependencies"]) == ["w", "v", "theta"]
    assert doc["fits"] and all(
        list(f)
        == [
            "column",
            "parameter",
            "printed",
            "fitted",
            "uncertainty",
            "rms_relative_residual_before",
            "rms_relative_residual_after",
        ]
        for f in doc["fits"]
    )
    assert all(
        list(c) == ["section", "text", "parameter", "verdict", "evidence"] for c in doc["claims"]
    )
    verdicts = {c["verdict"] for c in doc["claims"]}
    assert verdicts <= {"holds", "does not hold", "cannot be checked"}
    assert doc["variants"] == []


def test_text_sections(
    report: AuditReport, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr(ftvib.audit, "run_audit", lambda config: report)
    code, out, err = run(capsys, "audit")
    assert (code, err) == (0, "")
    for heading in (
        "1. Internal consistency of Table 1",
        "2. Inputs each column depends on",
        "3. Single-input fits to the printed columns",
        "4. The paper's statements",
        "5. Model variants",
        "Summary",
    ):
        assert heading in out
    assert "0.01560" in out and "transposed" in out


def test_bad_config_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "audit", "--config", str(tmp_path / "missing.toml"))
    assert code == 2 and out == ""
    assert err.startswith("ftvib: error: ") and err.count("\n") == 1
