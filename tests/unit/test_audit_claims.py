"""Unit tests of the claim machinery (:mod:`ftvib.audit.claims`).

Coverage: a statement that is true by Rayleigh's principle (more torsional stiffness ``Jd``
raises every coupled frequency) holds in every range; a false one (more mass ``m`` raises
them) does not hold, robustly; the paper's statement on ``e`` holds for a model in which
``w`` ignores ``e`` and fails for one in which it does not; without a response model the
forced-response claims cannot be checked; the transcribed claims cover Sec. 3.1, 3.2 and
the Conclusions, each text once and quoted verbatim from the paper's text.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from ftvib.audit.cases import LoadCases
from ftvib.audit.claims import CLAIMS, FAILS, HOLDS, UNCHECKED, check_claim, check_claims
from ftvib.audit.context import Claim, ClaimContext, Outcome
from ftvib.audit.freqstudy import FrequencyStudy
from ftvib.model.beam import Beam, paper_beam
from ftvib.paper.printed_table1 import load_table1

#: The paper's extracted text (outside the repository; the quote test skips without it).
PAPER_TEXT = Path("/work/shared/seed/000_779494949905165f.txt")


def context(model=None) -> ClaimContext:  # noqa: ANN001
    beam = paper_beam()
    return ClaimContext(beam, FrequencyStudy(beam), load_table1(), model)


def all_increase(parameter: str):  # noqa: ANN201
    def check(ctx: ClaimContext, rs) -> Outcome:  # noqa: ANN001
        var = ctx.study.variation(parameter, rs)
        return Outcome(all(var.monotone(i) == 1 for i in range(3)), str(var.change))

    return check


def test_true_claim_holds_everywhere() -> None:
    claim = Claim("t", "x", "as J_d increases all ω_σi increase", "Jd", all_increase("Jd"))
    result = check_claim(claim, context())
    assert result.verdict == HOLDS and result.robust


def test_false_claim_does_not_hold() -> None:
    claim = Claim("f", "x", "as m increases all ω_σi increase", "m", all_increase("m"))
    result = check_claim(claim, context())
    assert result.verdict == FAILS and result.robust
    assert "Same verdict in every scope" in result.evidence


def model_w_ignores_e(beam: Beam, cases: LoadCases) -> dict[str, np.ndarray]:
    return {"w": cases.P * cases.speed, "v": -cases.e * cases.P, "theta": cases.e * cases.P}


def model_w_uses_e(beam: Beam, cases: LoadCases) -> dict[str, np.ndarray]:
    out = model_w_ignores_e(beam, cases)
    out["w"] = out["w"] * (1 + 0.1 * cases.e)
    return out


def test_eccentricity_claim_follows_the_model() -> None:
    claim = next(c for c in CLAIMS if c.key == "e-coupled-only")
    assert check_claim(claim, context(model_w_ignores_e)).verdict == HOLDS
    assert check_claim(claim, context(model_w_uses_e)).verdict == FAILS
    assert check_claim(claim, context(None)).verdict == UNCHECKED


def test_transcription_covers_the_sections_once() -> None:
    sections = {c.section for c in CLAIMS}
    assert sections == {"3.1", "3.2", "4"}
    texts = [c.text for c in CLAIMS]
    assert len(set(texts)) == len(texts)


def test_claim_texts_are_quoted_verbatim() -> None:
    if not PAPER_TEXT.is_file():
        pytest.skip(f"the paper's text is not at {PAPER_TEXT}")
    paper = " ".join(PAPER_TEXT.read_text(encoding="utf-8").split())
    for claim in CLAIMS:
        start = 0
        for part in claim.text.split("[...]"):  # "[...]" marks a page break of the source
            found = paper.find(" ".join(part.split()), start)
            assert found >= 0, (claim.key, part)
            start = found


def test_all_claims_run_without_model() -> None:
    results = check_claims(context(None))
    assert len(results) == len(CLAIMS)
    assert all(r.verdict == UNCHECKED for r in results if r.claim.kind == "response")
