"""The two Jinja environments of the report: HTML (autoescaped) and LaTeX (TeX-safe).

No equation of the paper is implemented here.

HTML uses Jinja's usual delimiters with autoescape on.  LaTeX uses delimiters that never
occur in TeX source: blocks ``((* ... *))``, variables ``((( ... )))``, comments
``((= ... =))``; line statements are off and autoescape is off, with an explicit ``|tex``
filter.  As a safety net, a plain ``str`` printed without a filter is escaped anyway (the
environment's ``finalize``), and filters return :class:`TexSafe` so nothing is escaped twice.

User text is data.  Filters in both environments: ``inline`` (a
:data:`~ftvib.reports.texttools.Text`: ``$...$`` math in the code's markup becomes math,
user text (:class:`~ftvib.reports.texttools.Plain`) and everything else is escaped),
``num(x, digits=4)``, ``plain`` (the characters of a text, without math markers).  HTML only: ``mathml(latex, display=False)``.  LaTeX
only: ``tex`` (escape), ``texmath`` (math source), ``texcode`` (verbatim lines).
"""

from __future__ import annotations

import re
from importlib import resources
from typing import Any

import jinja2
from markupsafe import Markup, escape

from ftvib.reports.mathml import to_mathml
from ftvib.reports.texttools import (
    Text,
    format_number,
    is_plain,
    plain_text,
    tex_code_line,
    tex_escape,
    tex_math,
    text_segments,
)


class TexSafe(str):
    """A string that is already valid LaTeX and must not be escaped again."""


def _load_template(name: str) -> str:
    return resources.files("ftvib.templates").joinpath(name).read_text(encoding="utf-8")


def read_css() -> str:
    """Return the report stylesheet ``templates/report.css``."""
    return _load_template("report.css")


# -- HTML filters -----------------------------------------------------------------------------


def html_inline(text: Text) -> Markup:
    """Escape ``text`` for HTML, converting the code's ``$...$`` segments to inline MathML."""
    parts = []
    for kind, value in text_segments(text):
        parts.append(Markup(to_mathml(value)) if kind == "math" else escape(value))
    return Markup("").join(parts)


def html_num(x: float | int, digits: int = 4) -> Markup:
    """Format a number for HTML (Unicode minus, ``× 10<sup>n</sup>``)."""
    return Markup(format_number(x, digits, "html"))


def html_mathml(latex: str, display: bool = False) -> Markup:
    """Convert LaTeX math to MathML markup."""
    return Markup(to_mathml(latex, display))


# -- LaTeX filters ----------------------------------------------------------------------------


def tex_filter(text: Any) -> TexSafe:
    """Escape plain text (a ``str`` or user text) for LaTeX."""
    if isinstance(text, TexSafe):
        return text
    return TexSafe(tex_escape(text["plain"] if is_plain(text) else str(text)))


def tex_inline(text: Text) -> TexSafe:
    """Escape ``text`` for LaTeX, keeping the code's ``$...$`` segments as math."""
    return TexSafe(
        "".join(
            "$" + tex_math(value) + "$" if kind == "math" else tex_escape(value)
            for kind, value in text_segments(text)
        )
    )


_TEX_SPEC = re.compile(
    r"^(?:[lcr]|>\{\\raggedright\\arraybackslash\}p\{0\.[0-9]{2}\\linewidth\})+$"
)


def tex_colspec(spec: str) -> TexSafe:
    """Return a tabular column specification made by :mod:`ftvib.reports.context` (checked)."""
    if not _TEX_SPEC.match(spec):
        raise ValueError(f"not a column specification of the report: {spec!r}")
    return TexSafe(spec)


def tex_num(x: float | int, digits: int = 4) -> TexSafe:
    """Format a number for LaTeX (valid in text and in math mode)."""
    return TexSafe(format_number(x, digits, "tex"))


def tex_mathsrc(latex: str) -> TexSafe:
    """Mark LaTeX math source as TeX (Unicode symbols become commands)."""
    return TexSafe(tex_math(latex))


def tex_code(text: str) -> TexSafe:
    r"""Typeset verbatim text: one ``\par`` per line, spaces kept."""
    lines = str(text).expandtabs(4).rstrip("\n").split("\n")
    return TexSafe(
        "\n".join((tex_code_line(line) if line.strip() else r"\mbox{}") + r"\par" for line in lines)
    )


def _tex_finalize(value: Any) -> Any:
    if isinstance(value, TexSafe):
        return value
    if isinstance(value, bool):
        raise TypeError("refusing to print a boolean into LaTeX")
    if isinstance(value, int):
        return str(value)
    if value is None:
        raise TypeError("refusing to print None into LaTeX")
    if not isinstance(value, str | float):
        raise TypeError(f"refusing to print a {type(value).__name__} into LaTeX unfiltered")
    return tex_escape(str(value))


def html_environment() -> jinja2.Environment:
    """Return the HTML environment (autoescape on, strict undefined)."""
    env = jinja2.Environment(
        loader=jinja2.FunctionLoader(_load_template),
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )
    env.filters.update(inline=html_inline, num=html_num, mathml=html_mathml, plain=plain_text)
    return env


def tex_environment() -> jinja2.Environment:
    """Return the LaTeX environment (``((* *))``, ``((( )))``, ``((= =))`` delimiters)."""
    env = jinja2.Environment(
        loader=jinja2.FunctionLoader(_load_template),
        block_start_string="((*",
        block_end_string="*))",
        variable_start_string="(((",
        variable_end_string=")))",
        comment_start_string="((=",
        comment_end_string="=))",
        line_statement_prefix=None,
        line_comment_prefix=None,
        autoescape=False,
        finalize=_tex_finalize,
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )
    env.filters.update(
        tex=tex_filter,
        colspec=tex_colspec,
        inline=tex_inline,
        num=tex_num,
        texmath=tex_mathsrc,
        texcode=tex_code,
        plain=plain_text,
    )
    return env
