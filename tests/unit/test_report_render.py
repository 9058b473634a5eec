"""Unit tests for rendering a report context and writing the report directory.

Coverage: HTML and LaTeX escaping of hostile user strings, byte-identical output for the
same input (also across processes with different hash seeds), the self-contained HTML (no
script, no network, figures as SVG data URIs, MathML), context validation messages, the
LaTeX environment's safety net, atomic replacement of an existing report, and the
``--out``/``--format`` errors.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

import pytest

from ftvib.model.errors import InputError
from ftvib.reports import (
    MARKER,
    ContextError,
    Figure,
    line_figure,
    normalize_context,
    render_html,
    render_tex,
    write_report,
)
from ftvib.reports import output as output_mod
from ftvib.reports.environments import tex_environment
from ftvib.reports.sample import hostile_context, minimal_context, sample_context


@pytest.fixture(scope="module")
def sample_html() -> str:
    return render_html(sample_context())


@pytest.fixture(scope="module")
def sample_tex() -> tuple[str, dict[str, bytes]]:
    return render_tex(sample_context())


def test_html_escapes_user_strings() -> None:
    html = render_html(hostile_context())
    assert "<script" not in html
    assert "&lt;script&gt;alert(1)&lt;/script&gt; &amp;_%$#{}\\^~" in html


def test_tex_escapes_user_strings() -> None:
    tex, _ = render_tex(hostile_context())
    escaped = (
        r"\textless{}script\textgreater{}alert(1)\textless{}/script\textgreater{} "
        r"\&\_\%\$\#\{\}\textbackslash{}\textasciicircum{}\textasciitilde{}"
    )
    assert rf"\title{{{escaped}}}" in tex
    assert rf"\section{{{escaped}}}" in tex
    # A short table is set in place (\captionof), a long one as a longtable (\caption).
    assert rf"\captionof{{table}}{{{escaped}}}" in tex or rf"\caption{{{escaped}}}" in tex
    assert r"\tag{5a\_\%}" in tex
    assert "<script>" not in tex
    assert r"\ensuremath{-1.500\times 10^{-9}}" in tex


def test_html_is_self_contained(sample_html: str) -> None:
    html = sample_html
    assert html.startswith("<!DOCTYPE html>")
    assert "<script" not in html.lower()
    for attr in ('src="http', "src='http", 'href="http', "url(http", "@import"):
        assert attr not in html
    assert html.count('<img src="data:image/svg+xml;base64,') == 2
    assert '<math xmlns="http://www.w3.org/1998/Math/MathML" display="block">' in html
    assert "<style>" in html and "font-family" in html
    assert "&#34;" not in html.split("</style>")[0]  # CSS is not HTML-escaped
    assert "<table>" in html and "<th " in html


def test_html_numbers_and_badges(sample_html: str) -> None:
    assert '<div class="eq-number">(5a\u2013c)</div>' in sample_html
    assert '<span class="badge badge-ok">verified</span>' in sample_html
    assert '<span class="badge badge-bad">differs</span>' in sample_html
    assert "\u22121.234\u2009\u00d7\u200910<sup>\u22125</sup>" in sample_html
    assert 'id="eq-5a-c"' in sample_html and 'id="fig-influence-lines"' in sample_html
    assert "Fig. 2." in sample_html and "Table 1." in sample_html


def test_tex_structure(sample_tex: tuple[str, dict[str, bytes]]) -> None:
    tex, figures = sample_tex
    assert tex.startswith(r"\documentclass")
    assert r"\tag{5a\textendash{}c}\label{eq:5a-c}" in tex
    assert r"\includegraphics{influence-lines.pdf}" in tex
    assert r"\begin{equation*}" in tex  # the unnumbered equation
    assert set(figures) == {"influence-lines.pdf", "line-styles.pdf"}
    assert all(data.startswith(b"%PDF-") for data in figures.values())
    for pkg in ("amsmath", "amssymb", "graphicx", "booktabs", "lmodern"):
        assert f"{{{pkg}}}" in tex


def test_render_is_deterministic(sample_html: str, sample_tex: tuple) -> None:
    assert render_html(sample_context()) == sample_html  # includes the SVG data URIs
    tex, figs = render_tex(sample_context())
    assert tex == sample_tex[0]
    assert figs == sample_tex[1]
    for marker in ("<dc:date>", "CreationDate", "ModDate"):
        assert marker not in sample_html
        assert all(marker.encode() not in data for data in figs.values())


def test_render_is_deterministic_across_processes(sample_html: str) -> None:
    code = (
        "import hashlib, sys\n"
        "from ftvib.reports import render_html\n"
        "from ftvib.reports.sample import sample_context\n"
        "sys.stdout.write(hashlib.sha256(render_html(sample_context()).encode()).hexdigest())\n"
    )
    env = {**os.environ, "PYTHONHASHSEED": "12345"}
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True
    )
    assert out.stdout == hashlib.sha256(sample_html.encode()).hexdigest()


def test_tex_environment_escapes_unfiltered_strings() -> None:
    env = tex_environment()
    assert env.from_string("((( s )))").render(s="a_b%") == r"a\_b\%"
    assert env.from_string("((( s|tex )))").render(s="a_b") == r"a\_b"  # not escaped twice
    assert env.from_string("((( s|inline )))").render(s="$x_1$ & y") == r"$x_1$ \& y"
    assert env.from_string("((( x|num(3) )))").render(x=-0.5) == r"\ensuremath{-0.500}"
    assert env.from_string("((= hidden =))((* if 1 *))ok((* endif *))").render() == "ok"


@pytest.mark.parametrize(
    ("mutate", "message"),
    [
        (lambda c: c["sections"][0]["blocks"].append({"kind": "poem"}), r"blocks\[2\].*poem"),
        (lambda c: c["sections"][0]["blocks"].append({"kind": "figure", "name": "nope"}), "nope"),
        (lambda c: c["sections"].append(dict(c["sections"][0])), "duplicate section id"),
        (lambda c: c["sections"][0].update(id="bad id"), "must match"),
        (
            lambda c: c["sections"][0]["blocks"].append(
                {"kind": "table", "caption": "", "columns": ["a", "b"], "rows": [[1]]}
            ),
            r"rows\[0\]",
        ),
        (lambda c: c.update(title=None), "title"),
    ],
)
def test_context_errors_name_the_entry(mutate, message: str) -> None:
    ctx = minimal_context()
    mutate(ctx)
    with pytest.raises(ContextError, match=message):
        normalize_context(ctx)


def test_context_numbering_and_alignment() -> None:
    table = {"kind": "table", "caption": "t", "columns": ["name", "x"], "rows": [["a", 1.0]]}
    ctx = minimal_context()
    ctx["sections"][0]["blocks"] += [table, dict(table), {"kind": "subheading", "text": "h"}]
    model = normalize_context(ctx)
    blocks = model["sections"][0]["blocks"]
    assert [b["number"] for b in blocks if b["kind"] == "table"] == [1, 2]
    assert blocks[2]["align"] == ["l", "r"]
    assert blocks[4]["number"] == "1.1"


def test_appendix_sha256_is_computed() -> None:
    model = normalize_context(minimal_context(appendix={"input_text": "a = 1\n"}))
    assert model["appendix"]["input_sha256"] == hashlib.sha256(b"a = 1\n").hexdigest()


# -- write_report ------------------------------------------------------------------------------


def test_write_report_html_and_tex(tmp_path: Path) -> None:
    messages: list[str] = []
    out = tmp_path / "nested" / "report"
    paths = write_report(out, sample_context(), {"html", "tex"}, messages.append)
    assert paths == {"html": out / "report.html", "tex": out / "report.tex"}
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted(
        [
            MARKER,
            "influence-lines.pdf",
            "influence-lines.svg",
            "line-styles.pdf",
            "line-styles.svg",
            "report.html",
            "report.tex",
        ]
    )
    assert any(m.startswith("figure ") for m in messages)
    assert sorted(p.name for p in out.parent.iterdir()) == ["report"]  # no temp dirs left


def failing_figure() -> object:
    raise RuntimeError("figure failed halfway")


def test_existing_report_survives_a_failing_render(tmp_path: Path) -> None:
    out = tmp_path / "report"
    write_report(out, minimal_context(), {"html"})
    (out / "keep.txt").write_text("marker")
    before = (out / "report.html").read_bytes()
    broken = minimal_context(figures=[Figure("boom", "never drawn", failing_figure)])
    broken["sections"][0]["blocks"].append({"kind": "figure", "name": "boom"})
    with pytest.raises(RuntimeError, match="halfway"):
        write_report(out, broken, {"html", "tex"})
    assert (out / "keep.txt").read_text() == "marker"
    assert (out / "report.html").read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report"]


def test_successful_render_replaces_the_whole_report(tmp_path: Path) -> None:
    out = tmp_path / "report"
    write_report(out, minimal_context(), {"html", "tex"})
    (out / "keep.txt").write_text("old")
    write_report(out, minimal_context(title="New"), {"html"})
    assert not (out / "keep.txt").exists()
    assert not (out / "report.tex").exists()
    assert "<h1>New</h1>" in (out / "report.html").read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report"]


def test_out_is_a_file(tmp_path: Path) -> None:
    target = tmp_path / "file.txt"
    target.write_text("x")
    with pytest.raises(InputError) as info:
        write_report(target, minimal_context(), {"html"})
    assert info.value.field == "--out"
    with pytest.raises(InputError) as info:
        write_report(target / "sub", minimal_context(), {"html"})
    assert info.value.field == "--out"
    assert target.read_text() == "x"


def test_out_refuses_a_foreign_directory(tmp_path: Path) -> None:
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "thesis.tex").write_text("precious")
    with pytest.raises(InputError, match="did not write") as info:
        write_report(foreign, minimal_context(), {"html"})
    assert info.value.field == "--out"
    assert (foreign / "thesis.tex").read_text() == "precious"


def test_out_accepts_an_empty_directory(tmp_path: Path) -> None:
    empty = tmp_path / "empty"
    empty.mkdir()
    write_report(empty, minimal_context(), {"html"})
    assert (empty / "report.html").is_file()


@pytest.mark.parametrize("formats", [set(), {"docx"}, {"html", "odt"}])
def test_bad_formats(tmp_path: Path, formats: set[str]) -> None:
    with pytest.raises(InputError) as info:
        write_report(tmp_path / "r", minimal_context(), formats)
    assert info.value.field == "--format"
    assert not (tmp_path / "r").exists()


def test_pdf_without_latex_fails_before_rendering(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    calls: list[str] = []

    def source() -> object:
        calls.append("built")
        return line_figure([{"x": [0, 1], "y": [0, 1]}], "x (m)", "y (m)")

    monkeypatch.setattr(output_mod.shutil, "which", lambda name: None)
    ctx = minimal_context(figures=[Figure("f", "cap", source)])
    ctx["sections"][0]["blocks"].append({"kind": "figure", "name": "f"})
    with pytest.raises(InputError) as info:
        write_report(tmp_path / "r", ctx, {"html", "pdf"})
    assert info.value.field == "--format"
    assert info.value.problem == "pdf needs latexmk and pdflatex, which are not installed"
    assert calls == []
    assert list(tmp_path.iterdir()) == []


def _dead_pid() -> int:
    """The pid of a process that has ended."""
    proc = subprocess.Popen([sys.executable, "-c", "pass"])
    proc.wait()
    return proc.pid


def test_stale_siblings_of_killed_runs_are_removed(tmp_path: Path) -> None:
    """Temporary folders of a process that is gone are removed; a live one's are kept."""
    out = tmp_path / "report"
    write_report(out, minimal_context(), {"html"})
    dead = _dead_pid()
    stale_tmp = tmp_path / f".report.tmp-{dead}-0123abcd"
    stale_old = tmp_path / f".report.old-{dead}-89abcdef"
    live = tmp_path / f".report.tmp-{os.getppid()}-deadbeef"
    other = tmp_path / f".other.tmp-{dead}-0123abcd"
    for p in (stale_tmp, stale_old, live, other):
        p.mkdir()
        (p / MARKER).write_text("x")
    write_report(out, minimal_context(title="New"), {"html"})
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(["report", live.name, other.name])


def test_a_stale_backup_is_put_back_when_the_report_is_missing(tmp_path: Path) -> None:
    """A kill between the two renames of the swap: the next run restores the old report."""
    out = tmp_path / "report"
    write_report(out, minimal_context(title="Old"), {"html"})
    backup = tmp_path / f".report.old-{_dead_pid()}-0123abcd"
    os.rename(out, backup)
    output_mod.remove_stale(out)
    assert "<h1>Old</h1>" in (out / "report.html").read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report"]


def test_a_read_only_report_is_replaced_cleanly(tmp_path: Path) -> None:
    """An earlier report made read-only is replaced (exit 0 in the command), no backup left."""
    out = tmp_path / "report"
    write_report(out, minimal_context(title="Old"), {"html"})
    for p in out.iterdir():
        p.chmod(0o444)
    out.chmod(0o555)
    write_report(out, minimal_context(title="New"), {"html"})
    assert "<h1>New</h1>" in (out / "report.html").read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report"]
