r"""Text helpers shared by the HTML and LaTeX renderers: escaping, inline math, numbers, ids.

No equation of the paper is implemented here; this module only turns strings into safe HTML
or LaTeX.

The type of a text says who wrote it.  A ``str`` in a text field of the report context is
*markup written by the code*: text with ``$...$`` inline math.  Text from the input file or
the command line (a mass name, the config path, an error message quoting them) is
:class:`Plain`, made by :func:`plain`: it is never cut into math, so ``$\input{...}$`` in it
is printed as those characters.  A text field holds one of them or a list mixing both
(:data:`Text`); :func:`text_segments` is the one reader of that type.

* :func:`plain` marks user text; :func:`text_segments` cuts a :data:`Text` into text and
  math segments (:func:`split_inline` for the code's markup).
* :func:`tex_escape` escapes LaTeX's special characters (``# $ % & ~ _ ^ \ { }``) and maps
  common non-ASCII characters to commands that pdfLaTeX with ``inputenc``/``T1`` knows.
* :func:`tex_math` prepares a LaTeX math string for a math environment (Unicode -> commands).
* :func:`format_number` formats a float deterministically for ``"html"``, ``"tex"`` or
  ``"text"``.
* :func:`slugify` makes stable ids for anchors and ``\label`` keys.
"""

from __future__ import annotations

import math
import re
import unicodedata
from collections.abc import Sequence
from typing import Any, Literal, TypedDict, TypeGuard

#: LaTeX's special characters in text mode and their escapes.
_TEX_SPECIALS: dict[str, str] = {
    "\\": r"\textbackslash{}",
    "{": r"\{",
    "}": r"\}",
    "#": r"\#",
    "$": r"\$",
    "%": r"\%",
    "&": r"\&",
    "_": r"\_",
    "^": r"\textasciicircum{}",
    "~": r"\textasciitilde{}",
    "<": r"\textless{}",
    ">": r"\textgreater{}",
    "|": r"\textbar{}",
    '"': r"\textquotedbl{}",
    "\n": " ",
    "\r": " ",
    "\t": " ",
}

_GREEK_LOWER = (
    "alpha beta gamma delta varepsilon zeta eta theta iota kappa lambda mu nu xi o pi "
    "rho varsigma sigma tau upsilon varphi chi psi omega"
).split()
# Capital Greek letters that look Latin are Latin letters in TeX.
_GREEK_UPPER = (
    "A B Gamma Delta E Z H Theta I K Lambda M N Xi O Pi P - Sigma T Upsilon Phi X Psi Omega"
)

#: Non-ASCII characters outside Latin-1 that pdfLaTeX (utf8 + T1) does not know, as math.
_UNICODE_MATH: dict[str, str] = {
    "\u2212": "-",
    "\u00d7": r"\times",
    "\u00b7": r"\cdot",
    "\u00b1": r"\pm",
    "\u2213": r"\mp",
    "\u2264": r"\leq",
    "\u2265": r"\geq",
    "\u2248": r"\approx",
    "\u2260": r"\neq",
    "\u221e": r"\infty",
    "\u2192": r"\rightarrow",
    "\u2190": r"\leftarrow",
    "\u2032": r"'",
    "\u2033": r"''",
    "\u2202": r"\partial",
    "\u2211": r"\sum",
    "\u222b": r"\int",
    "\u2208": r"\in",
    "\u03d1": r"\vartheta",
    "\u03d5": r"\phi",
    "\u03f5": r"\epsilon",
    "\u00b5": r"\mu",
    "\u2113": r"\ell",
    "\u210f": r"\hbar",
    "\u2207": r"\nabla",
    "\u2206": r"\Delta",
    "\u2026": r"\dots",
    "\u22c5": r"\cdot",
}
for _i, _name in enumerate(_GREEK_LOWER):
    _UNICODE_MATH[chr(0x03B1 + _i)] = _name if len(_name) == 1 else "\\" + _name
for _i, _name in enumerate(_GREEK_UPPER.split()):
    if _name != "-":
        _UNICODE_MATH[chr(0x0391 + _i)] = _name if len(_name) == 1 else "\\" + _name

#: Non-ASCII characters in text mode that have text commands (textcomp is in the LaTeX kernel).
_UNICODE_TEXT: dict[str, str] = {
    "\u00a0": "~",
    "\u2013": r"\textendash{}",
    "\u2014": r"\textemdash{}",
    "\u2018": r"\textquoteleft{}",
    "\u2019": r"\textquoteright{}",
    "\u201c": r"\textquotedblleft{}",
    "\u201d": r"\textquotedblright{}",
    "\u2026": r"\dots{}",
    "\u00b0": r"\textdegree{}",
    "\u00b5": r"\textmu{}",
    "\u2009": r"\,",
    "\u202f": r"\,",
    "\u2022": r"\textbullet{}",
}


def _tex_char(ch: str) -> str:
    """Return the text-mode LaTeX for one character."""
    if ch in _TEX_SPECIALS:
        return _TEX_SPECIALS[ch]
    if ch < "\u0080":
        return ch if ch >= " " else ""
    if ch in _UNICODE_TEXT:
        return _UNICODE_TEXT[ch]
    if ch in _UNICODE_MATH:
        return r"\ensuremath{" + _UNICODE_MATH[ch] + "}"
    if ch <= "\u00ff":
        # Latin-1: inputenc's utf8 with the T1/TS1 encodings knows these.
        return ch
    return f"[U+{ord(ch):04X}]"


def tex_escape(text: str) -> str:
    r"""Escape plain text for LaTeX text mode.

    Parameters
    ----------
    text
        Any string.  Line breaks become spaces (a blank line would end a paragraph, which is
        an error inside ``\caption`` and table cells).

    Returns
    -------
    str
        Text that typesets as ``text`` under ``pdflatex`` with ``inputenc`` and ``T1``;
        characters pdfLaTeX cannot typeset are written as ``[U+XXXX]``.
    """
    return "".join(_tex_char(ch) for ch in str(text))


def tex_code_line(line: str) -> str:
    r"""Escape one line of verbatim code for ``\ttfamily``: spaces kept, no ligatures."""
    out = []
    for ch in line:
        if ch == " ":
            out.append(r"\ ")
        elif ch == "\t":
            out.append(r"\ " * 4)
        elif ch == "'":
            out.append(r"\textquotesingle{}")
        elif ch == "`":
            out.append(r"\textasciigrave{}")
        elif ch == "-":
            out.append("-{}")
        else:
            out.append(_tex_char(ch))
    return "".join(out)


def tex_math(latex: str) -> str:
    """Prepare LaTeX math for a math environment.

    Unicode symbols become commands, and blank lines (a TeX error inside math) are removed.
    The math itself is not escaped: it is LaTeX by contract.
    """
    out = "".join(
        (" " + _UNICODE_MATH[ch] + " " if ch in _UNICODE_MATH and ch > "\u007f" else ch)
        for ch in str(latex)
    )
    return re.sub(r"\n\s*\n", "\n", out).strip()


def _add_segment(segments: list[tuple[str, str]], kind: str, value: str) -> None:
    """Append a non-empty ``(kind, value)`` to ``segments``.

    A text value is merged into a text segment that ends the list.
    """
    if not value:
        return
    if kind == "text" and segments and segments[-1][0] == "text":
        segments[-1] = ("text", segments[-1][1] + value)
    else:
        segments.append((kind, value))


def split_inline(text: str) -> list[tuple[str, str]]:
    r"""Split plain text into ``("text", ...)`` and ``("math", ...)`` segments.

    Inline math is written between single dollar signs, ``$\omega_1$``.  ``\$`` is a literal
    dollar sign.  A ``$`` without a closing partner, and an empty ``$$``, are kept as literal
    text, so a stray dollar in a user string never swallows the rest of a paragraph.

    Parameters
    ----------
    text
        Plain text, optionally with inline math.

    Returns
    -------
    list of (kind, value)
        ``kind`` is ``"text"`` or ``"math"``; adjacent text pieces are merged.
    """
    segments: list[tuple[str, str]] = []
    text = str(text)
    i = 0
    buf: list[str] = []
    n = len(text)
    while i < n:
        ch = text[i]
        if ch == "\\" and i + 1 < n and text[i + 1] == "$":
            buf.append("$")
            i += 2
            continue
        if ch == "$":
            j = _closing_dollar(text, i + 1)
            if j is None or j == i + 1:
                buf.append(text[i : (j + 1 if j is not None else i + 1)])
                i = j + 1 if j is not None else i + 1
                continue
            _add_segment(segments, "text", "".join(buf))
            buf = []
            _add_segment(segments, "math", text[i + 1 : j])
            i = j + 1
            continue
        buf.append(ch)
        i += 1
    _add_segment(segments, "text", "".join(buf))
    return segments


def _closing_dollar(text: str, start: int) -> int | None:
    """Index of the next ``$`` not preceded by a backslash, from ``start``."""
    i = start
    while i < len(text):
        if text[i] == "\\":
            i += 2
            continue
        if text[i] == "$":
            return i
        i += 1
    return None


class Plain(TypedDict):
    """Text from the input or the command line: literal characters, never markup.

    A dict rather than a ``str`` subclass, so that it stays what it is through the JSON of
    the section cache and of the second process.
    """

    plain: str


#: A text field of the report context: the code's markup (``str``), user text
#: (:class:`Plain`), or a sequence mixing both.
Text = str | Plain | Sequence[str | Plain]


def plain(text: object) -> Plain:
    """Mark ``text`` (from the input or the command line) as literal text."""
    return {"plain": str(text)}


def is_plain(value: object) -> TypeGuard[Plain]:
    """Whether ``value`` is user text made by :func:`plain`."""
    return isinstance(value, dict) and set(value) == {"plain"} and isinstance(value["plain"], str)


def text_parts(value: Any) -> list[str | Plain] | None:
    """Return the parts of a :data:`Text`, or ``None`` if ``value`` is not one."""
    parts = list(value) if isinstance(value, list | tuple) else [value]
    if all(isinstance(p, str) or is_plain(p) for p in parts):
        return parts
    return None


def text_segments(text: Text) -> list[tuple[str, str]]:
    """Cut a :data:`Text` into ``("text", ...)`` and ``("math", ...)`` segments.

    The code's markup is split by :func:`split_inline`; user text (:class:`Plain`) is one
    text segment whatever it holds.  Adjacent text segments are merged.
    """
    parts = text_parts(text)
    if parts is None:
        raise TypeError(f"not a report text: {type(text).__name__}")
    out: list[tuple[str, str]] = []
    for part in parts:
        pieces = [("text", part["plain"])] if is_plain(part) else split_inline(str(part))
        for kind, value in pieces:
            _add_segment(out, kind, value)
    return out


def concat(*texts: Text) -> Text:
    """Return one :data:`Text` made of ``texts`` in order.

    Adjacent markup is joined; the result is a ``str`` if none of them holds user text.
    """
    out: list[str | Plain] = []
    for t in texts:
        parts = text_parts(t)
        if parts is None:
            raise TypeError(f"not a report text: {type(t).__name__}")
        for part in parts:
            if isinstance(part, str) and out and isinstance(out[-1], str):
                out[-1] += part
            else:
                out.append(part)
    if all(isinstance(p, str) for p in out):
        return "".join(p for p in out if isinstance(p, str))
    return out


def plain_text(text: Text) -> str:
    """``text`` with inline math markers removed (for ``alt`` attributes and summaries)."""
    return "".join(value for _, value in text_segments(text))


def text_length(text: Text) -> int:
    """Return the number of characters ``text`` prints (markers removed)."""
    return len(plain_text(text))


_SLUG_BAD = re.compile(r"[^a-z0-9]+")


def slugify(text: str) -> str:
    """Return a stable id of ``[a-z0-9-]``: ``"5a"`` -> ``"5a"``, ``"Eq. 4 b"`` -> ``"eq-4-b"``."""
    kept = "".join(ch if ch.isalnum() else "-" for ch in str(text))
    norm = unicodedata.normalize("NFKD", kept).encode("ascii", "ignore").decode()
    slug = _SLUG_BAD.sub("-", norm.lower()).strip("-")
    return slug or "x"


Target = Literal["html", "tex", "text"]

_MINUS = {"html": "\u2212", "text": "-", "tex": "-"}


def format_number(x: float | int, digits: int = 4, target: Target = "text") -> str:
    r"""Format a number deterministically.

    Floats get ``digits`` significant digits, trailing zeros kept (``12.30``); scientific
    notation is used when the decimal exponent is below -4 or at least ``digits`` (the rule
    of Python's ``g`` format), written ``1.234 × 10^5`` rather than ``1.234e+05``.  Integers
    (``int``) are written in full.  ``-0.0`` is written ``0``.

    Parameters
    ----------
    x
        The number.
    digits
        Significant digits, at least 1.
    target
        ``"html"`` (Unicode minus ``−``, ``×`` and ``<sup>``: the result is HTML markup),
        ``"tex"`` (``\ensuremath{...}`` when a sign or exponent needs math mode, so it is valid
        in text and in math), or ``"text"`` (ASCII, ``1.234e+05`` style).

    Returns
    -------
    str
    """
    if digits < 1:
        raise ValueError(f"digits must be at least 1, got {digits}")
    if isinstance(x, bool):
        raise TypeError("format_number does not format booleans")
    if isinstance(x, int):
        mant, exp = str(abs(x)), None
        negative = x < 0
    else:
        xf = float(x)
        if math.isnan(xf):
            return "NaN"
        if math.isinf(xf):
            neg = xf < 0
            if target == "html":
                return ("\u2212" if neg else "") + "\u221e"
            if target == "tex":
                return r"\ensuremath{" + ("-" if neg else "") + r"\infty}"
            return "-inf" if neg else "inf"
        if xf == 0.0:
            xf = 0.0
        negative = xf < 0
        s = f"{abs(xf):#.{digits}g}"
        if "e" in s:
            mant, e = s.split("e")
            exp = int(e)
        else:
            mant, exp = s, None
        mant = mant.rstrip(".")
    if target == "text":
        return ("-" if negative else "") + mant + (f"e{exp:+03d}" if exp is not None else "")
    minus = _MINUS[target]
    if target == "html":
        body = mant
        if exp is not None:
            esign = "\u2212" if exp < 0 else ""
            body += f"\u2009\u00d7\u200910<sup>{esign}{abs(exp)}</sup>"
        return (minus if negative else "") + body
    # tex
    body = mant + (rf"\times 10^{{{exp}}}" if exp is not None else "")
    if negative or exp is not None:
        return r"\ensuremath{" + ("-" if negative else "") + body + "}"
    return body
