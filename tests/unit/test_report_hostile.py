"""User text is data in the report: LaTeX and HTML payloads in every string field of the input.

Coverage: every string of the input or the command line that reaches the report -- the
``[[section.mass]]`` names, the ``[report]`` title, the config path (in the inputs section,
the appendix's command and input name), an error message quoting user text (a failed
section) -- is fed LaTeX payloads (``\\input``, ``\\write18``, ``$...$``, ``\\catcode`` and
every special character) and HTML payloads (``<script>``, ``<img onerror>``, ``&``,
quotes).  ``ftvib report`` exits 0 for such input (it is valid data); the LaTeX holds the
payloads only escaped; the HTML (parsed with :mod:`html.parser`) has no ``script`` element,
no ``img`` but the figures' data URIs and no ``on*`` attribute, and its text holds the
payloads literally; where TeX is installed the PDF's text (``pdftotext``) holds them
literally and not the content of the file they try to read.
"""

from __future__ import annotations

import subprocess
from html.parser import HTMLParser
from pathlib import Path

import pytest
from report_tools import require

import ftvib.reports.content as content
import ftvib.reports.content.crosssection as crosssection
from ftvib.cli.main import main
from ftvib.reports import latex_available, render_html, render_tex
from ftvib.reports.content.sections import failed_section
from ftvib.reports.texttools import tex_escape

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "plate_girder_section.toml"

#: Mass names (at most 60 characters each): LaTeX and HTML payloads.
MASS_NAMES = (
    r"$\input{/etc/hostname}$",
    r"\input{/etc/hostname}",
    r"\immediate\write18{touch pwned}",
    r"$\catcode`\%=11$ 100% & #1 ~ ^ _ {x} }{ \\ \$",
    "<script>alert(1)</script>",
    '<img src=x onerror="alert(1)">',
    r"$\text{<script>alert(2)</script>}$",
    'Tom & Jerry\'s "quote" &amp; &lt;b&gt;',
)
#: Strings that must not occur unescaped in the LaTeX source.
TEX_FORBIDDEN = ("\\input{", "\\write18", "\\catcode", "\\immediate")


class _Tags(HTMLParser):
    """Start tags (with attributes) and the text of an HTML page."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.tags: list[tuple[str, list[tuple[str, str | None]]]] = []
        self.text: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags.append((tag, attrs))

    def handle_data(self, data: str) -> None:
        self.text.append(data)


def _check_html(html: str, payloads: list[str]) -> None:
    parser = _Tags()
    parser.feed(html)
    tags = [t for t, _ in parser.tags]
    assert "script" not in tags
    for tag, attrs in parser.tags:
        assert not [name for name, _ in attrs if name.startswith("on")], (tag, attrs)
        if tag == "img":
            assert dict(attrs)["src"].startswith("data:image/svg+xml;base64,"), attrs
    text = "".join(parser.text)
    for p in payloads:
        assert p in text, p


def _check_tex(tex: str, payloads: list[str]) -> None:
    for bad in TEX_FORBIDDEN:
        assert bad not in tex, bad
    for p in payloads:
        assert tex_escape(p) in tex, p


def _hostile_config(tmp_path: Path, secret: Path) -> Path:
    """The example section with payload mass names and title, under a payload path."""
    lines = EXAMPLE.read_text(encoding="utf-8").split("[[section.mass]]")[0].splitlines()
    lines = [ln for ln in lines if not ln.startswith("[report]") and not ln.startswith("title")]
    for i, name in enumerate(MASS_NAMES):
        quoted = name.replace("\\", "\\\\").replace('"', '\\"')
        lines += ["[[section.mass]]", f'name = "{quoted}"', 'mass = "10 kg/m"', f'z = "{i} m"']
    title = rf"$\input{{{secret}}}$ <script>alert(3)</script> & % # ~ ^ \ {{"
    lines += ["[report]", "title = '" + title + "'"]
    # A folder whose name is a payload: $\input{/etc/hostname}$<img src=x onerror=alert(4)>
    folder = tmp_path / "$\\input{" / "etc" / "hostname}$<img src=x onerror=alert(4)>"
    folder.mkdir(parents=True)
    path = folder / "in.toml"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


@pytest.fixture
def hostile_report(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> tuple[Path, Path, Path]:
    """``ftvib report`` of the hostile input (the sections that print user text only)."""
    secret = tmp_path / "secret.tex"
    secret.write_text("SECRETTOKEN4217\n", encoding="utf-8")
    config = _hostile_config(tmp_path, secret)
    monkeypatch.setattr(content, "active_sections", lambda _c: ("inputs", "crosssection"))
    monkeypatch.setattr(crosssection, "available", lambda: False)
    out = tmp_path / "out"
    formats = "html,tex" + (",pdf" if latex_available() else "")
    status = main(["report", "--quiet", "--config", str(config), "--out", str(out),
                   "--format", formats])  # fmt: skip
    assert status == 0
    return out, config, secret


def test_payloads_are_text_in_html_tex_and_pdf(hostile_report: tuple[Path, Path, Path]) -> None:
    """Mass names, title and config path print literally; nothing from them is markup."""
    out, config, secret = hostile_report
    title = rf"$\input{{{secret}}}$ <script>alert(3)</script> & % # ~ ^ \ {{"
    payloads = [*MASS_NAMES, title, str(config)]
    _check_html((out / "report.html").read_text(encoding="utf-8"), payloads)
    _check_tex((out / "report.tex").read_text(encoding="utf-8"), payloads)
    if not latex_available():
        return
    (pdftotext,) = require("the PDF text check", "pdftotext")
    text = subprocess.run(
        [pdftotext, str(out / "report.pdf"), "-"], capture_output=True, text=True, check=True
    ).stdout
    flat = "".join(text.split())
    assert "SECRETTOKEN4217" not in text
    for p in (r"$\input{/etc/hostname}$", "<script>alert(1)</script>", r"\write18{touchpwned}"):
        assert "".join(p.split()) in flat, p


def test_error_message_quoting_user_text_is_text() -> None:
    """A failed section quotes its error (which may hold user text) literally."""
    payload = r"$\input{/etc/hostname}$ <script>alert(5)</script>"
    sec = failed_section("inputs", "Inputs", ValueError(payload))
    context = {"title": "t", "sections": [sec.as_context()]}
    _check_html(render_html(context), [payload])
    tex, _ = render_tex(context)
    _check_tex(tex, [payload])
