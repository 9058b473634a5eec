"""Unit tests for the report's content helpers and the ``ftvib report`` command.

Coverage: the paper-style LaTeX printer (primes, dots, eighth derivative, evaluation at a
point, ``\\ell``, the Dirac load, plain parentheses, line breaking), number and text
formatting (``sci``, ``percent``, ASCII notes to inline math, agreeing digits), the table
extensions of the context (wrapped columns, sizes), and the command: ``--format`` and
``--out`` errors (exit 2, one line), pdf without TeX (other formats still written), and the
progress lines.  The command tests replace the content builder by a minimal context, so
they do not compute the real report (tests/validation/test_report_paper.py does).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
import sympy as sp

from ftvib.cli import main as cli
from ftvib.derivation import symbols as dsym
from ftvib.reports import ContextError, normalize_context, render_html, render_tex
from ftvib.reports import command as cmd
from ftvib.reports.content import BuiltReport
from ftvib.reports.content.base import agreeing_digits, note_text, percent, sci
from ftvib.reports.content.mathfmt import (
    equation_latex,
    paper_latex,
    plain_parentheses,
    visual_width,
)
from ftvib.reports.sample import minimal_context
from ftvib.reports.texttools import plain_text

# -- printer ---------------------------------------------------------------------------------


def test_derivatives_in_the_papers_notation() -> None:
    w, th, thb = dsym.w, dsym.theta, dsym.thb
    x, t = dsym.x, dsym.t
    assert paper_latex(sp.Derivative(w, (x, 4))) == "w''''"
    assert paper_latex(sp.Derivative(th, (t, 2))) == r"\ddot{\vartheta}"
    assert paper_latex(sp.Derivative(thb, (x, 8))) == r"\bar{\vartheta}^{(8)}"
    assert paper_latex(sp.Subs(sp.Derivative(thb, (x, 2)), x, 0)) == r"\bar{\vartheta}''(0)"
    assert paper_latex(sp.Derivative(dsym.Phi_n, (t, 2))) == r"\ddot{\Phi}_{n}"
    assert paper_latex(thb.subs(x, dsym.l)) == r"\bar{\vartheta}(\ell)"


def test_dirac_load_and_span() -> None:
    expr = dsym.P * sp.DiracDelta(dsym.x - dsym.c * dsym.t)
    assert paper_latex(expr) == r"P \delta(x - c t)"
    assert paper_latex(dsym.l**4) == r"\ell^{4}"


def test_plain_parentheses_keep_tall_content() -> None:
    assert plain_parentheses(r"\left(a + b\right)") == "(a + b)"
    tall = r"\left(\frac{a}{b}\right)"
    assert plain_parentheses(tall) == tall
    assert plain_parentheses(r"\left(x \left(y\right)\right)^{2}") == "(x (y))^{2}"


def test_visual_width_counts_fractions_by_their_wider_part() -> None:
    assert visual_width("abc") == 3
    assert visual_width(r"\frac{abcd}{e}") == pytest.approx(4.4)
    assert visual_width(r"x^{2}") == pytest.approx(1.6)
    assert visual_width(r"\left(a\right)") == 3


def test_long_equations_are_broken_after_a_term() -> None:
    terms = sp.Add(*[sp.Symbol(f"a_{i}") * sp.Symbol(f"b_{i}") for i in range(30)])
    out = equation_latex(sp.Eq(terms, 0), width=40)
    assert out.startswith(r"\begin{aligned}")
    assert out.count(r"\\") >= 2
    assert out.count("&=") == 1
    short = equation_latex(sp.Eq(dsym.x, 1))
    assert short == "x = 1"


def test_systems_are_aligned_with_commas() -> None:
    out = equation_latex([sp.Eq(dsym.x, 1), sp.Eq(dsym.t, 2)])
    assert out == r"\begin{aligned} x &= 1, \\ t &= 2 \end{aligned}"


# -- formatting ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("x", "digits", "text"),
    [
        (50.0, 6, "50"),
        (0.277, 6, "0.277"),
        (1476.6, 6, "1476.6"),
        (1476.6, 4, "1477"),
        (6e-5, 6, r"$6 \times 10^{-5}$"),
        (2.1e10 * 9.80665, 5, r"$2.0594 \times 10^{11}$"),
        (1e5, 3, "$10^{5}$"),
        (-0.0031, 3, "$-0.0031$"),
        (0.0, 3, "0"),
    ],
)
def test_sci(x: float, digits: int, text: str) -> None:
    assert sci(x, digits) == text


def test_percent() -> None:
    assert percent(0.1234) == "+12.3\u00a0%"
    assert percent(-0.5, 0) == "$-$50\u00a0%"
    assert percent(None) is None


def test_note_text_turns_ascii_maths_into_inline_math() -> None:
    assert note_text("with C_S = C_M + z_M^2 J_z") == "with $C_{S}$ = $C_{M}$ + $z_{M}^{2}$ $J_{z}$"
    assert note_text("theta-bar and omega_sigma_n^2") == (
        r"$\bar{\vartheta}$ and $\omega_{\sigma n}^{2}$"
    )
    assert note_text("costs $5 and plain words") == r"costs \$5 and plain words"


def test_agreeing_digits() -> None:
    assert agreeing_digits("1.23456", "1.23457") == 5
    assert agreeing_digits("2.5", "2.5") == 50
    assert agreeing_digits("1", "2") == 0


# -- context extensions ----------------------------------------------------------------------


def _table_context(**table: object) -> dict:
    block = {"kind": "table", "caption": "c", "columns": ["a", "b"], "rows": [["x", 1.0]]}
    block.update(table)
    return minimal_context(sections=[{"id": "s", "title": "S", "blocks": [block]}])


def test_wrapped_columns_and_sizes_render() -> None:
    ctx = _table_context(align=["p30", "r"], size="small")
    model = normalize_context(ctx)
    table = model["sections"][0]["blocks"][0]
    assert table["html_align"] == ["p", "r"]
    assert table["tex_spec"] == r">{\raggedright\arraybackslash}p{0.30\linewidth}r"
    tex, _ = render_tex(ctx)
    assert r"\small" in tex and r"p{0.30\linewidth}" in tex
    assert 'class="table table-small"' in render_html(ctx)


@pytest.mark.parametrize(("key", "value"), [("align", ["p3", "r"]), ("size", "huge")])
def test_bad_table_options_are_rejected(key: str, value: object) -> None:
    with pytest.raises(ContextError, match=key):
        normalize_context(_table_context(**{key: value}))


# -- command ---------------------------------------------------------------------------------


@pytest.fixture
def fake_content(monkeypatch: pytest.MonkeyPatch) -> list[list[str]]:
    """Replace the real content by a minimal context; record the formats asked for."""
    calls: list[list[str]] = []

    def build_context(config, progress=None, formats=None):  # type: ignore[no-untyped-def]
        calls.append(list(formats or []))
        if progress:
            progress("computing (fake)")
        return BuiltReport(context=minimal_context(), data=None)  # type: ignore[arg-type]

    monkeypatch.setattr("ftvib.reports.content.build_context", build_context)
    return calls


def _run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str]:
    status = cli.main(["report", *argv])
    return status, capsys.readouterr().err


def test_out_is_an_existing_file(tmp_path: Path, capsys, fake_content) -> None:  # type: ignore[no-untyped-def]
    target = tmp_path / "file"
    target.write_text("x")
    status, err = _run(["--out", str(target), "--format", "html"], capsys)
    assert status == 2
    errors = [ln for ln in err.splitlines() if ln.startswith("ftvib: error:")]
    assert errors == [f"ftvib: error: --out: {target} exists and is not a directory"]


def test_out_cannot_be_created(tmp_path: Path, capsys, fake_content) -> None:  # type: ignore[no-untyped-def]
    blocker = tmp_path / "file"
    blocker.write_text("x")
    status, err = _run(["--out", str(blocker / "sub" / "report"), "--format", "html"], capsys)
    assert status == 2
    (line,) = [ln for ln in err.splitlines() if ln.startswith("ftvib: error:")]
    assert line.startswith("ftvib: error: --out: cannot create")


def test_unknown_format_fails_before_computing(tmp_path: Path, capsys, fake_content) -> None:  # type: ignore[no-untyped-def]
    status, err = _run(["--out", str(tmp_path / "r"), "--format", "html,docx"], capsys)
    assert status == 2
    assert err.strip().splitlines()[-1] == (
        "ftvib: error: --format: unknown format 'docx'; choose from html, tex, pdf"
    )
    assert fake_content == []


def test_pdf_without_tex_writes_the_rest_and_exits_2(
    tmp_path: Path, capsys, fake_content, monkeypatch: pytest.MonkeyPatch
) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setattr(cmd, "missing_latex", lambda: ["latexmk", "pdflatex"])
    out = tmp_path / "r"
    status, err = _run(["--out", str(out), "--format", "html,tex,pdf"], capsys)
    assert status == 2
    assert (out / "report.html").is_file() and (out / "report.tex").is_file()
    assert not (out / "report.pdf").exists()
    (line,) = [ln for ln in err.splitlines() if ln.startswith("ftvib: error:")]
    assert line == (
        "ftvib: error: --format: pdf needs latexmk and pdflatex, which are not installed "
        "(wrote html, tex)"
    )
    assert fake_content == [["html", "tex"]]


def test_default_formats_follow_tex(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(cmd, "missing_latex", lambda: ["pdflatex"])
    assert cmd.parse_formats(None) == (["html", "tex"], False)
    monkeypatch.setattr(cmd, "missing_latex", lambda: [])
    assert cmd.parse_formats(None) == (["html", "tex", "pdf"], False)
    assert cmd.parse_formats(" HTML, tex,html") == (["html", "tex"], True)


def test_progress_lines_have_elapsed_times(tmp_path: Path, capsys, fake_content) -> None:  # type: ignore[no-untyped-def]
    status, err = _run(["--out", str(tmp_path / "r"), "--format", "html"], capsys)
    assert status == 0
    lines = err.splitlines()
    assert lines, "no progress"
    assert all(ln.startswith("ftvib report: [") and " s] " in ln for ln in lines)
    assert any("computing (fake)" in ln for ln in lines)
    assert lines[-1].split("] ", 1)[1].startswith("done: ")


def test_units_are_one_upright_math_piece() -> None:
    from ftvib.reports import to_mathml
    from ftvib.reports.content.base import unit_text

    assert unit_text("kp*s^2/m^2") == r"$\mathrm{kp\,s^{2}/m^{2}}$"
    assert unit_text("m**6") == r"$\mathrm{m^{6}}$"
    mathml = to_mathml(unit_text("kp*s^2/m^2")[1:-1])
    assert mathml.count('mathvariant="normal"') == 4  # k, p, s, m: none in italics


def test_long_tables_may_break_short_ones_do_not() -> None:
    short = _table_context()
    tex, _ = render_tex(short)
    assert r"\captionof{table}" in tex and r"\begin{longtable}" not in tex
    many = _table_context(rows=[["x", float(i)] for i in range(40)])
    tex, _ = render_tex(many)
    assert r"\begin{longtable}" in tex and r"\endhead" in tex
    forced = _table_context(long=True)
    assert r"\begin{longtable}" in render_tex(forced)[0]


# -- section store and worker ----------------------------------------------------------------


def test_section_json_round_trip_keeps_tuples_and_figures() -> None:
    from ftvib.reports.content.base import Section
    from ftvib.reports.content.store import section_from_json, section_to_json
    from ftvib.reports.figcache import spec_figure

    spec = {
        "series": [{"x": [0.0, 1.0], "y": [1.0, 2.5], "style": {"linestyle": (0, (4, 3))}}],
        "xlabel": "x (m)",
        "ylabel": "y (m)",
        "xlim": (0.0, 1.0),
    }
    sec = Section("s", "S", [{"kind": "paragraph", "text": "a $b$"}], summary=["one."])
    sec.figure(spec_figure("f1", "caption", spec))
    back = section_from_json(section_to_json(sec))
    assert back.blocks == sec.blocks and back.summary == ["one."]
    (fig,) = back.figures
    assert fig.spec == spec and fig.key == sec.figures[0].key
    assert isinstance(fig.spec["xlim"], tuple)
    assert fig.build() is not None  # the spec still draws (tuples where matplotlib needs them)


def test_worker_builds_a_section_like_this_process() -> None:
    from ftvib.input.config import load_config
    from ftvib.reports.content import build_section, worker
    from ftvib.reports.content.base import ReportData
    from ftvib.reports.content.store import section_to_json

    config = load_config(None)
    job = worker.start(config, ["inputs"])
    assert job is not None
    (remote,) = job.join() or [None]
    assert remote is not None
    local = build_section("inputs", ReportData(config))
    assert section_to_json(remote) == section_to_json(local)


def test_a_failing_section_says_so_and_the_command_exits_1(
    tmp_path: Path, capsys, monkeypatch: pytest.MonkeyPatch
) -> None:  # type: ignore[no-untyped-def]
    import types

    import ftvib.reports.content.sections as sections

    broken = types.ModuleType("broken")
    broken.TITLE = "Broken"  # type: ignore[attr-defined]

    def build(data):  # type: ignore[no-untyped-def]
        return 1 / 0

    broken.build = build  # type: ignore[attr-defined]
    with monkeypatch.context() as m:
        m.setitem(sections.MODULES, "broken", broken)
        failed = sections.build_section("broken", None)  # type: ignore[arg-type]
    assert failed.title == "Broken"
    assert failed.failures and failed.failures[0].startswith("ZeroDivisionError: division by zero")
    assert "could not be computed" in plain_text(failed.blocks[0]["text"])

    def build_context(config, progress=None, formats=None):  # type: ignore[no-untyped-def]
        return BuiltReport(
            context=minimal_context(),
            data=None,
            failures=["audit: boom"],  # type: ignore[arg-type]
        )

    monkeypatch.setattr("ftvib.reports.content.build_context", build_context)
    status, err = _run(["--out", str(tmp_path / "r"), "--format", "html"], capsys)
    assert status == 1
    assert (tmp_path / "r" / "report.html").is_file()
    assert err.splitlines() == [  # one line: no progress lines before it
        "ftvib: error: report: written, but section(s) audit failed (the report says why)"
    ]


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write into read-only folders")
def test_read_only_out_parent_is_refused_before_computing(
    tmp_path: Path, capsys, fake_content
) -> None:  # type: ignore[no-untyped-def]
    """A parent folder without write permission: exit 2, one line, nothing computed."""
    parent = tmp_path / "ro"
    parent.mkdir()
    parent.chmod(0o555)
    try:
        status, err = _run(["--out", str(parent / "report"), "--format", "html"], capsys)
    finally:
        parent.chmod(0o755)
    assert status == 2
    assert err.splitlines() == [f"ftvib: error: --out: cannot write in {parent}"]
    assert fake_content == []


def test_progress_lines_come_after_success_and_quiet_drops_them(
    tmp_path: Path, capsys, fake_content
) -> None:  # type: ignore[no-untyped-def]
    """Without a terminal the progress lines are printed at the end of a successful run."""
    status, err = _run(["--out", str(tmp_path / "r"), "--format", "html"], capsys)
    assert status == 0
    lines = err.splitlines()
    assert any(ln.endswith("computing (fake)") for ln in lines)
    assert lines[-1].startswith("ftvib report: [") and " done: " in lines[-1]
    status, err = _run(["--quiet", "--out", str(tmp_path / "r"), "--format", "html"], capsys)
    assert (status, err) == (0, "")


def test_a_run_failing_after_computing_prints_one_line(
    tmp_path: Path, capsys, fake_content, monkeypatch: pytest.MonkeyPatch
) -> None:  # type: ignore[no-untyped-def]
    """Progress lines of a run that fails while writing are not printed, only its error."""
    from ftvib.model.errors import InputError

    def fail(*_args, **_kwargs):  # type: ignore[no-untyped-def]
        raise InputError("--out", "disk full (simulated)")

    monkeypatch.setattr("ftvib.reports.output.write_report", fail)
    status, err = _run(["--out", str(tmp_path / "r"), "--format", "html"], capsys)
    assert status == 2
    assert fake_content == [["html"]]
    assert err.splitlines() == ["ftvib: error: --out: disk full (simulated)"]


def test_progress_is_live_on_a_terminal() -> None:
    """On a terminal each line is written at once (nothing kept for the end)."""
    import io

    class Tty(io.StringIO):
        def isatty(self) -> bool:
            return True

    stream = Tty()
    progress = cmd.Progress(stream)
    progress("step one")
    assert stream.getvalue().endswith("step one\n") and progress.kept == []
    buffered = io.StringIO()
    progress = cmd.Progress(buffered)
    progress("step two")
    assert buffered.getvalue() == ""
    progress.flush()
    assert buffered.getvalue().endswith("step two\n")
