"""Unit tests for the report's text helpers: escaping, inline math, numbers, MathML.

Coverage: every LaTeX special character, Unicode in TeX, the ``$...$`` splitter's edge
cases (escaped, unmatched and empty dollars), deterministic number formatting for the three
targets, MathML conversion of the paper's aligned equations and primes, and the errors for
math the converter cannot handle.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest

from ftvib.reports.mathml import MathConversionError, to_mathml
from ftvib.reports.texttools import (
    concat,
    format_number,
    plain,
    plain_text,
    slugify,
    split_inline,
    tex_code_line,
    tex_escape,
    tex_math,
    text_segments,
)


@pytest.mark.parametrize(
    ("char", "escaped"),
    [
        ("#", r"\#"),
        ("$", r"\$"),
        ("%", r"\%"),
        ("&", r"\&"),
        ("~", r"\textasciitilde{}"),
        ("_", r"\_"),
        ("^", r"\textasciicircum{}"),
        ("\\", r"\textbackslash{}"),
        ("{", r"\{"),
        ("}", r"\}"),
        ("<", r"\textless{}"),
        (">", r"\textgreater{}"),
    ],
)
def test_tex_escape_specials(char: str, escaped: str) -> None:
    assert tex_escape(f"a{char}b") == f"a{escaped}b"


def test_tex_escape_unicode_and_newlines() -> None:
    out = tex_escape("θ − 5 × é\n\nnext 中")
    assert r"\ensuremath{\theta}" in out
    assert r"\ensuremath{-}" in out
    assert r"\ensuremath{\times}" in out
    assert "é" in out  # Latin-1 is typeset by inputenc/T1 directly
    assert "\n" not in out  # a blank line would end the paragraph inside \caption
    assert "[U+4E2D]" in out  # no glyph in pdfLaTeX: written as its code point


def test_tex_code_line_keeps_spaces_and_quotes() -> None:
    out = tex_code_line("  a = 'x' -- `y`")
    assert out.startswith(r"\ \ a")
    assert r"\textquotesingle{}" in out
    assert "-{}-{}" in out  # no en-dash ligature in code
    assert r"\textasciigrave{}" in out


def test_tex_math_maps_unicode_and_drops_blank_lines() -> None:
    out = tex_math("θ\n\n+ 1")
    assert out.split() == [r"\theta", "+", "1"]
    assert "\n\n" not in out
    assert tex_math(r"\frac{a}{b}") == r"\frac{a}{b}"


@pytest.mark.parametrize(
    ("text", "segments"),
    [
        ("plain", [("text", "plain")]),
        ("a $x$ b", [("text", "a "), ("math", "x"), ("text", " b")]),
        (r"costs \$5", [("text", "costs $5")]),
        ("a $ b", [("text", "a $ b")]),  # unmatched: literal
        ("a $$ b", [("text", "a $$ b")]),  # empty: literal
        (r"$\$x$", [("math", r"\$x")]),  # escaped dollar inside math stays math
        ("$a$$b$", [("math", "a"), ("math", "b")]),
    ],
)
def test_split_inline(text: str, segments: list[tuple[str, str]]) -> None:
    assert split_inline(text) == segments


def test_plain_text_and_user_text_segments() -> None:
    """Markup is cut into math; user text (plain) is one text segment, whatever it holds."""
    assert plain_text(r"$\omega_1$ (rad/s)") == r"\omega_1 (rad/s)"
    raw = "a\\$\\input{x}$ \\"
    user = plain(raw)
    assert text_segments(user) == [("text", raw)]
    assert text_segments(["$x$ of ", user, " $y$"]) == [
        ("math", "x"),
        ("text", " of " + raw + " "),
        ("math", "y"),
    ]
    assert concat("a ", "$b$") == "a $b$"
    assert concat("a", user) == ["a", user]


@pytest.mark.parametrize(
    ("x", "digits", "text", "html", "tex"),
    [
        (12.3, 4, "12.30", "12.30", "12.30"),
        (-12.345678, 4, "-12.35", "\u221212.35", r"\ensuremath{-12.35}"),
        (0.0, 3, "0.00", "0.00", "0.00"),
        (-0.0, 3, "0.00", "0.00", "0.00"),
        (
            123456.0,
            4,
            "1.235e+05",
            "1.235\u2009\u00d7\u200910<sup>5</sup>",
            r"\ensuremath{1.235\times 10^{5}}",
        ),
        (
            -2.5e-7,
            2,
            "-2.5e-07",
            "\u22122.5\u2009\u00d7\u200910<sup>\u22127</sup>",
            r"\ensuremath{-2.5\times 10^{-7}}",
        ),
        (0.001234, 4, "0.001234", "0.001234", "0.001234"),
        (100.0, 3, "100", "100", "100"),
        (-42, 4, "-42", "\u221242", r"\ensuremath{-42}"),
        (1234567, 2, "1234567", "1234567", "1234567"),  # integers are exact
    ],
)
def test_format_number(x: float, digits: int, text: str, html: str, tex: str) -> None:
    assert format_number(x, digits, "text") == text
    assert format_number(x, digits, "html") == html
    assert format_number(x, digits, "tex") == tex


def test_format_number_special_values() -> None:
    assert format_number(float("nan"), 4, "html") == "NaN"
    assert format_number(float("-inf"), 4, "tex") == r"\ensuremath{-\infty}"
    with pytest.raises(ValueError, match="digits"):
        format_number(1.0, 0)
    with pytest.raises(TypeError):
        format_number(True)


def test_slugify() -> None:
    assert slugify("5a") == "5a"
    assert slugify("Eq. 4 b") == "eq-4-b"
    assert slugify("5a\u2013c") == "5a-c"
    assert slugify("ω") == "x"


def _mathml(latex: str, display: bool = False) -> ET.Element:
    return ET.fromstring(to_mathml(latex, display))


def test_mathml_display_and_namespace() -> None:
    root = _mathml(r"\frac{a}{b}", display=True)
    assert root.tag == "{http://www.w3.org/1998/Math/MathML}math"
    assert root.get("display") == "block"
    assert root.find(".//{http://www.w3.org/1998/Math/MathML}mfrac") is not None
    assert _mathml("x").get("display") == "inline"


def test_mathml_aligned_becomes_table_with_right_left_columns() -> None:
    root = _mathml(r"\begin{aligned} a &= b, \\ c + d &= e \end{aligned}", display=True)
    ns = "{http://www.w3.org/1998/Math/MathML}"
    rows = root.findall(f".//{ns}mtr")
    assert len(rows) == 2
    assert [td.get("columnalign") for td in rows[0].findall(f"{ns}mtd")] == ["right", "left"]


def test_mathml_primes_follow_their_base() -> None:
    ns = "{http://www.w3.org/1998/Math/MathML}"
    root = _mathml("EJ_y w'''' + v_S'''' + \\vartheta''")
    primes = [mo.text for mo in root.iter(f"{ns}mo") if mo.text and mo.text[0] in "′″‴⁗"]
    assert primes == ["\u2057", "\u2057", "\u2033"]
    assert root.find(f".//{ns}msup") is None  # no prime left as a superscript


@pytest.mark.parametrize("bad", [r"\frac{a", "a}", r"\nosuchcommand x"])
def test_mathml_rejects_what_it_cannot_convert(bad: str) -> None:
    with pytest.raises(MathConversionError):
        to_mathml(bad)


def test_mathml_output_is_well_formed_xml() -> None:
    # latex2mathml emits a bare '&' for some inputs; it must come out escaped.
    ET.fromstring(to_mathml(r"a \& b"))
