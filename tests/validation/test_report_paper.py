"""The real report of the paper's bridge: `ftvib report` for Michaltsos, Sarantithou &
Sophianopoulos, J. Sound Vib. 280 (2005) 479-494.

Coverage: every section of the paper's order is present and computed (none says "not
available in this build"); every equation the derivation audits is in the report with the
paper's equation number and its audit status, in HTML and LaTeX; Table 1 has the paper's 18
load cases; Figs. 3-12 of the paper are present (HTML data URIs, LaTeX includes, figure
files); the HTML and LaTeX are byte-identical when rebuilt in another process with another
hash seed and without the figure cache; the PDF builds (marker ``tex``); Chromium renders
the page non-blank with MathML laid out (marker ``browser``).  The report is built once per
test session (the session fixture ``paper_report`` of ``conftest.py``, shared with the other
tests that inspect it); the rebuild reuses the session's derivation cache.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from html import unescape
from pathlib import Path

import pytest
from report_tools import (
    SessionReport,
    chromium,
    dark_fraction,
    equation_page,
    ink_box,
    require,
    screenshot,
)

from ftvib.reports.environments import read_css

#: Section ids in the paper's order (the appendix is rendered separately).
SECTIONS = (
    "inputs",
    "derivation",
    "free",
    "parametric",
    "forced",
    "check",
    "audit",
    "conclusions",
)
#: Figure names of the paper's Figs. 3-12.
PAPER_FIGURES = ("fig3-parametric", *(f"fig{n}-influence" for n in range(4, 13)))

#: Under ``pytest -n N --dist loadgroup`` the tests of the session's report share a worker.
pytestmark = pytest.mark.xdist_group("paper_report")


@pytest.fixture(scope="session")
def report_dir(paper_report: SessionReport) -> Path:
    """The paper's report, built once per session (with the PDF when TeX is installed)."""
    return paper_report.out


@pytest.fixture(scope="session")
def html(report_dir: Path) -> str:
    return (report_dir / "report.html").read_text(encoding="utf-8")


@pytest.fixture(scope="session")
def tex(report_dir: Path) -> str:
    return (report_dir / "report.tex").read_text(encoding="utf-8")


@pytest.fixture(scope="session")
def derived():  # type: ignore[no-untyped-def]
    from ftvib.derivation.results import load

    return load()


def test_sections_in_order_and_all_computed(html: str, tex: str) -> None:
    positions = [html.find(f'<section id="sec-{s}">') for s in SECTIONS]
    assert all(p >= 0 for p in positions), dict(zip(SECTIONS, positions, strict=True))
    assert positions == sorted(positions)
    assert 'id="sec-appendix-reproducibility"' in html
    for s in SECTIONS:
        assert f"\\label{{sec:{s}}}" in tex
    # A section whose solver is missing says so; at the end of the work none may.
    assert "not available in this build" not in html
    assert "not available in this build" not in tex
    assert "could not be computed for this input" not in html


def _equation_blocks(html: str) -> dict[str, str]:
    """``{html id: block}`` of every displayed equation."""
    blocks = re.findall(r'<div class="equation" id="([^"]+)">(.*?)\n</div>', html, re.S)
    return dict(blocks)


def test_every_audited_equation_has_its_label_and_status(html: str, tex: str, derived) -> None:  # type: ignore[no-untyped-def]
    blocks = _equation_blocks(html)
    assert derived.audit, "the derivation audits no equation"
    for entry in derived.audit:
        label, status = entry["label"], entry["status"]
        block = blocks.get(f"eq-{label}")
        assert block is not None, f"Eq. ({label}) missing from the HTML"
        assert f'<div class="eq-number">({label})</div>' in block
        assert f">{status}</span>" in block, (label, status)
        assert "<math" in block
        tex_block = re.search(
            rf"\\tag\{{{re.escape(label)}\}}\\label\{{eq:{label}\}}\n\\end\{{equation\}}\n"
            r"\\eqaudit\{\\auditbadge\{\w+\}\{([^}]*)\}\}",
            tex,
        )
        assert tex_block is not None, f"Eq. ({label}) missing from the LaTeX"
        assert tex_block.group(1) == status


def test_numbered_equations_in_the_papers_order(html: str) -> None:
    labels = re.findall(r'<div class="eq-number">\(([^)]+)\)</div>', html)
    expected = ["5", "7", "8", "9", "10", "11", "12", "13", "14", "16", "18", "19"]
    assert labels == expected


def test_boundary_matrix_is_structural(html: str) -> None:
    """Eq. (13): the 8x8 matrix is shown through the operators B_i, never expanded."""
    block = _equation_blocks(html)["eq-13"]
    # Rows B_1..B_4 at x = 0 and x = l, four shown columns each (rho_1, rho_2, ..., rho_8).
    assert block.count("<mi>B</mi>") >= 24
    # The expanded matrix would contain the operators' coefficients (Theta_M, C_M, ...).
    assert "&#x00398;" not in block  # Theta


def _table(html: str, caption_start: str) -> str:
    m = re.search(
        r'<figure class="table[^"]*" id="tab-\d+">\s*<figcaption><span class="caption-label">'
        r"Table \d+\.</span> " + re.escape(caption_start) + r".*?</figure>",
        html,
        re.S,
    )
    assert m is not None, f"no table whose caption starts {caption_start!r}"
    return m.group(0)


def test_table1_has_the_18_load_cases(html: str) -> None:
    """Paper, Table 1: 18 rows (1500 kp at 20-40 m/s, 50000 kp at 10-25 m/s, e = 1, 2 m)."""
    table = _table(html, "Table 1 of the paper recomputed")
    body = table.split("<tbody>")[1].split("</tbody>")[0]
    rows = re.findall(r"<tr>(.*?)</tr>", body, re.S)
    assert len(rows) == 18
    first = re.findall(r"<td[^>]*>(.*?)</td>", rows[0])
    assert first[:3] == ["1500", "1", "20"]
    assert "No input was changed" in unescape(table)


def test_papers_figures_are_present(html: str, tex: str, report_dir: Path) -> None:
    for name in PAPER_FIGURES:
        assert f'id="fig-{name}"' in html, name
        assert f"\\includegraphics{{{name}.pdf}}" in tex, name
        assert (report_dir / f"{name}.pdf").stat().st_size > 5_000
    assert html.count('src="data:image/svg+xml;base64,') >= len(PAPER_FIGURES) + 2
    text = unescape(html)
    for n in range(4, 13):
        assert f"Fig. {n}.</span> As the paper's Fig. {n}:" in text


@pytest.mark.slow
def test_rebuild_is_byte_identical(report_dir: Path, tmp_path: Path) -> None:
    """Same input -> same bytes: another process, another hash seed, another set of formats,
    everything recomputed and re-rendered (the report caches off)."""
    out = tmp_path / "again"
    env = {**os.environ, "PYTHONHASHSEED": "12345", "FTVIB_REPORT_CACHE": "off"}
    subprocess.run(
        [sys.executable, "-m", "ftvib", "report", "--out", str(out), "--format", "html,tex"],
        env=env,
        check=True,
        capture_output=True,
        timeout=600,
    )
    for name in ("report.html", "report.tex"):
        assert (out / name).read_bytes() == (report_dir / name).read_bytes(), name
    for pdf in sorted(out.glob("*.pdf")):
        assert pdf.read_bytes() == (report_dir / pdf.name).read_bytes(), pdf.name


@pytest.mark.tex
def test_pdf_builds(report_dir: Path) -> None:
    require("the pdf build", "latexmk", "pdflatex")
    pdf = (report_dir / "report.pdf").read_bytes()
    assert pdf.startswith(b"%PDF-")
    assert len(pdf) > 200_000  # 10 vector figures and ~20 pages of text
    if require("the pdf text check", "pdftotext"):
        text = subprocess.run(
            ["pdftotext", str(report_dir / "report.pdf"), "-"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        assert "Table 1 of the paper recomputed" in text
        assert "Reproducibility" in text


@pytest.mark.browser
def test_report_renders_in_chromium(report_dir: Path, tmp_path: Path) -> None:
    page = report_dir / "report.html"
    img = screenshot(tmp_path, page, "report", "1100,1600")
    # Text, tables and equations cover several percent of the first screen; a blank page or
    # an error page almost nothing.
    assert dark_fraction(img) > 0.005
    dom = chromium(tmp_path, page, "--dump-dom").stdout
    assert dom.count("<math") >= 100
    assert "<script" not in dom


@pytest.mark.browser
def test_report_mathml_is_laid_out(html: str, tmp_path: Path) -> None:
    """Eq. (8) of the report (fractions) is laid out taller than one line of its letters."""
    eq8 = _equation_blocks(html)["eq-8"]
    math = re.search(r"<math.*?</math>", eq8, re.S)
    assert math is not None
    flat = re.sub(r"<[^>]+>", " ", math.group(0))
    flat = re.sub(r"&#x[0-9A-Fa-f]+;", "x", flat)
    css = read_css()

    def page(body: str, name: str) -> Path:
        return equation_page(tmp_path, css, body, name, 30)

    eq_box = ink_box(screenshot(tmp_path, page(math.group(0), "eq8"), "eq8", "1400,400"))
    text_box = ink_box(screenshot(tmp_path, page(flat, "flat"), "flat", "1400,400"))
    assert eq_box is not None and text_box is not None
    # Eq. (8) has three stacked fractions: about 2.5 times the height of its letters set on
    # one line.  Unrendered MathML shows the letters on one line, the height of `flat`.
    assert eq_box[3] - eq_box[1] > 1.6 * (text_box[3] - text_box[1]), (eq_box, text_box)
