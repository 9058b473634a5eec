"""``ftvib.paper_audit()``: the notebook API's audit against ``ftvib audit --json``.

Coverage: ``to_dict()`` equals ``json.loads`` of the command's ``--json`` for the same
report (exact equality: both from :meth:`ftvib.audit.findings.AuditReport.to_json`);
``_repr_html_()`` is one well-formed XHTML element with the findings and a table per part (reconciliation its own),
the source name escaped; ``plot()`` draws one axes per column of Table 1; supports other
than the paper's are refused with the command's line.

The report is built once with a synthetic table model (defined here: a closed form in the
inputs each column depends on, no regression values), so the test does not pay for the
paper's audit, which ``tests/validation`` and the notebook ``auditing_a_paper.py`` run.
"""

from __future__ import annotations

import json
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

import ftvib
import ftvib.api.compute
import ftvib.audit
from ftvib.audit.cases import LoadCases
from ftvib.audit.findings import AuditReport, run_audit
from ftvib.input.config import default_config_text
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from tests.cli_tools import run


def static_like(beam: Beam, cases: LoadCases) -> dict[str, np.ndarray]:
    """Midspan extremes shaped like the static ones, growing with the speed."""
    growth = 1 + (cases.speed / 150) ** 2
    w = growth * cases.P * beam.span**3 / (48 * beam.E * beam.Jy)
    theta = growth * cases.e * cases.P * beam.span / (4 * beam.G * beam.Jd + 40 * beam.E * beam.CM)
    return {"w": w, "v": -beam.zM * theta, "theta": theta}


@pytest.fixture(scope="module")
def report() -> AuditReport:
    return run_audit(ftvib.paper_beam(), model=static_like, variants=False)


@pytest.fixture
def patched(report: AuditReport, monkeypatch: pytest.MonkeyPatch) -> AuditReport:
    monkeypatch.setattr(ftvib.audit, "run_audit", lambda config: report)
    monkeypatch.setattr(ftvib.api.compute, "run_audit", lambda config: report)
    return report


def test_to_dict_is_the_command_json(
    patched: AuditReport, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = run(capsys, "audit", "--json")
    assert (code, err) == (0, "")
    result = ftvib.paper_audit()
    assert result.report is patched
    assert result.to_dict() == json.loads(out)
    assert result.summary() == patched.summary()


def test_repr_html_and_plot(patched: AuditReport, tmp_path: Path) -> None:
    from matplotlib.figure import Figure
    from matplotlib.pyplot import close

    name = "bridge <b>&\"'.toml"
    path = tmp_path / name
    path.write_text(default_config_text(), encoding="utf-8")
    result = ftvib.paper_audit(ftvib.load_config(path))
    page = result._repr_html_()
    root = ET.fromstring(page)  # well-formed: raises on an unclosed tag or a bare & or <
    assert root.tag == "div" and len(root.findall(".//table")) == 6
    text = "".join(root.itertext())
    assert name in text and "<b>" not in page
    assert all(line in text for line in result.summary())
    assert "the digits look transposed (0.01650 printed as 0.01560)" in text  # step 1
    fig = result.plot()
    assert isinstance(fig, Figure) and len(fig.axes) == 3
    assert all(ax.lines for ax in fig.axes)
    close(fig)
    # The computed columns are this project's closed form at Table 1's cases, and the
    # reconciled ones at the reconciliation's beam: equal where nothing was changed.
    assert set(result.computed) == {"w", "v", "theta"}
    if not patched.reconciliation.adjustments:
        for c in result.computed:
            np.testing.assert_array_equal(result.computed[c], result.reconciled[c])


def test_other_supports_are_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "clamped.toml"
    path.write_text(default_config_text() + '\n[supports]\nleft = "clamped"\n', encoding="utf-8")
    assert "beam" in tomllib.loads(path.read_text(encoding="utf-8"))
    code, _out, err = run(capsys, "audit", "--config", str(path))
    assert code == 2
    with pytest.raises(InputError) as exc:
        ftvib.paper_audit(ftvib.load_config(path))
    assert err == f"ftvib: error: {exc.value}\n"
