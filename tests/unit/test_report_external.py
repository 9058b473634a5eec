"""Tests that run the report through external programs: LaTeX (latexmk) and headless Chromium.

Coverage: the sample report builds to a PDF with the minimal TeX Live of ``.ci/run``
(texlive-latex-base, texlive-latex-recommended, lmodern, latexmk), hostile strings compile,
a LaTeX failure keeps the old report and names the log; the HTML report renders to a
non-blank page in Chromium, its DOM has MathML and the figures, and a MathML fraction is
laid out as a fraction (taller than a single line), i.e. the browser renders the MathML.

Outside CI a missing program skips these tests; in CI (``CI`` set) it fails them, because
``.ci/run`` installs TeX and ``chromium-headless-shell``.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
from report_tools import chromium, dark_fraction, equation_page, ink_box, require, screenshot

from ftvib.reports import ReportBuildError, render_html, to_mathml, write_report
from ftvib.reports.environments import read_css
from ftvib.reports.sample import HOSTILE, hostile_context, minimal_context, sample_context

# -- LaTeX -------------------------------------------------------------------------------------


@pytest.mark.tex
def test_sample_pdf_builds(tmp_path: Path) -> None:
    require("the pdf build", "latexmk", "pdflatex")
    out = tmp_path / "report"
    paths = write_report(out, sample_context(), {"tex", "pdf"})
    pdf = paths["pdf"].read_bytes()
    assert pdf.startswith(b"%PDF-")
    assert len(pdf) > 10_000
    names = {p.name for p in out.iterdir()}
    assert "report.log" not in names and "_latex" not in names  # build files removed
    assert {"report.tex", "influence-lines.pdf", "report.pdf"} <= names


@pytest.fixture(scope="module")
def hostile_pdf_only(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The hostile sample written as a PDF only (one LaTeX run shared by two tests)."""
    require("the pdf build", "latexmk", "pdflatex")
    out = tmp_path_factory.mktemp("hostile-pdf") / "report"
    write_report(out, hostile_context(), {"pdf"})
    return out


@pytest.mark.tex
def test_pdf_only_keeps_only_the_pdf(hostile_pdf_only: Path) -> None:
    out = hostile_pdf_only
    assert sorted(p.name for p in out.iterdir()) == [".ftvib-report", "report.pdf"]


@pytest.mark.tex
def test_hostile_strings_typeset(hostile_pdf_only: Path) -> None:
    if shutil.which("pdftotext") is None:
        pytest.skip("pdftotext (poppler-utils) is not installed")
    out = hostile_pdf_only
    text = subprocess.run(
        ["pdftotext", str(out / "report.pdf"), "-"], capture_output=True, text=True, check=True
    ).stdout
    # The title, section title, paragraph, captions, cells and list item each print the
    # hostile string literally.
    assert text.count(HOSTILE) >= 8, text


@pytest.mark.tex
def test_latex_failure_keeps_old_report_and_names_log(tmp_path: Path) -> None:
    require("the pdf build", "latexmk", "pdflatex")
    out = tmp_path / "report"
    write_report(out, minimal_context(), {"html"})
    broken = minimal_context()
    # Valid for the HTML side, fatal for TeX: an undefined control sequence.
    broken["sections"][0]["blocks"].append(
        {"kind": "equation", "latex": r"\undefinedmacroxyz x", "label": "9"}
    )
    with pytest.raises(ReportBuildError) as info:
        write_report(out, broken, {"tex", "pdf"})
    log = info.value.log
    assert log is not None and log.is_file()
    assert str(log) in str(info.value)
    assert log.parent.parent == tmp_path / "report.failed"
    assert "undefinedmacroxyz" in log.read_text(errors="replace")
    assert (out / "report.html").is_file() and not (out / "report.pdf").exists()


# -- Chromium ----------------------------------------------------------------------------------


@pytest.mark.browser
def test_sample_report_renders_in_chromium(tmp_path: Path) -> None:
    page = tmp_path / "report.html"
    page.write_text(render_html(sample_context()), encoding="utf-8")
    img = screenshot(tmp_path, page, "report")
    # A blank or unstyled-error page has (almost) no dark pixels; the report's first screen
    # is full of text, equations and a figure.  0.5 % is far below what text covers (~5 %).
    assert dark_fraction(img) > 0.005
    dom = chromium(tmp_path, page, "--dump-dom").stdout
    assert dom.count("<math") >= 10
    assert dom.count('src="data:image/svg+xml;base64,') == 2
    assert "<script" not in dom


@pytest.mark.browser
def test_mathml_fraction_is_laid_out(tmp_path: Path) -> None:
    css = read_css()

    def page(body: str, name: str) -> Path:
        return equation_page(tmp_path, css, body, name, 40)

    empty = ink_box(screenshot(tmp_path, page("", "empty"), "empty", "600,400"))
    line = ink_box(screenshot(tmp_path, page(to_mathml("ab", True), "line"), "line", "600,400"))
    frac = ink_box(
        screenshot(tmp_path, page(to_mathml(r"\frac{a}{b}", True), "frac"), "frac", "600,400")
    )
    assert empty is None
    assert line is not None and frac is not None
    line_h, frac_h = line[3] - line[1], frac[3] - frac[1]
    # A fraction stacks numerator, bar and denominator: about twice the height of "ab".
    # Unrendered MathML shows the letters on one line ("ab"), the same height as `line`.
    assert frac_h > 1.6 * line_h, (line, frac)
