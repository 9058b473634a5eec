r"""LaTeX math to MathML (MathML Core, rendered natively by current browsers, no JavaScript).

Wraps :func:`latex2mathml.converter.convert` and fixes what it does not do:

* ``aligned``/``align``/``gathered`` environments (the paper writes Eqs. (1a-c), (4a-c),
  (5a-c) and (6a-c) as ``aligned`` blocks) are rewritten as ``array`` with alternating
  right/left columns, which latex2mathml lays out as an ``mtable``;
* primes (the paper's notation for x-derivatives) are set after their base as one
  ``<mo>`` (U+2032..U+2057) instead of a superscript of a prime glyph, which browsers raise
  twice;
* an unknown command (latex2mathml silently emits it as text such as ``<mi>\foo</mi>``) and
  unbalanced braces raise :class:`MathConversionError` instead of reaching the page.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from functools import lru_cache

from latex2mathml.converter import convert

from ftvib.reports.texttools import tex_math


class MathConversionError(ValueError):
    """A LaTeX math string that cannot be converted to MathML."""


_ALIGN_ENV = re.compile(r"\\begin\{(aligned|align\*?|gathered|split)\}(.*?)\\end\{\1\}", re.DOTALL)


def _rewrite_aligned(latex: str) -> str:
    """Rewrite alignment environments as ``array`` (which latex2mathml supports)."""

    def repl(m: re.Match[str]) -> str:
        env, body = m.group(1), m.group(2)
        rows = re.split(r"\\\\", body)
        if env == "gathered":
            spec = "c"
        else:
            ncols = max(row.count("&") for row in rows) + 1
            spec = ("rl" * ncols)[:ncols]
        return r"\begin{array}{" + spec + "}" + body + r"\end{array}"

    return _ALIGN_ENV.sub(repl, latex)


MATHML_NS = "http://www.w3.org/1998/Math/MathML"
_PRIMES = "\u2032\u2033\u2034\u2057"
_PRIME_COUNT = {ch: i + 1 for i, ch in enumerate(_PRIMES)}
_NS = "{" + MATHML_NS + "}"


def _prime_count(el: ET.Element) -> int:
    """Count the primes if ``el`` holds only prime glyphs (``<mi>′</mi>`` or an mrow of them)."""
    tag = el.tag.removeprefix(_NS)
    if tag in ("mi", "mo") and el.text and len(el) == 0:
        text = el.text.strip()
        if text and all(ch in _PRIME_COUNT for ch in text):
            return sum(_PRIME_COUNT[ch] for ch in text)
        return 0
    if tag == "mrow" and len(el):
        counts = [_prime_count(child) for child in el]
        return sum(counts) if all(counts) else 0
    return 0


def _prime_text(n: int) -> str:
    return "\u2057" * (n // 4) + ("", "\u2032", "\u2033", "\u2034")[n % 4]


def _unscript_one(parent: ET.Element) -> bool:
    """Rewrite the first primed superscript among ``parent``'s children; report a change."""
    for idx, child in enumerate(list(parent)):
        tag = child.tag.removeprefix(_NS)
        if tag == "msup" and len(child) == 2 and _prime_count(child[1]):
            n, base = _prime_count(child[1]), child[0]
        elif tag == "msubsup" and len(child) == 3 and _prime_count(child[2]):
            n = _prime_count(child[2])
            base = ET.Element(_NS + "msub")
            base.extend([child[0], child[1]])
        else:
            continue
        row = ET.Element(_NS + "mrow")
        if base.tag == _NS + "mrow" and len(base) and _prime_count(base[-1]):
            # v_S'''' parses as (v_S')''': merge the primes into one operator.
            n += _prime_count(base[-1])
            base.remove(base[-1])
        row.append(base)
        ET.SubElement(row, _NS + "mo").text = _prime_text(n)
        parent.remove(child)
        parent.insert(idx, row)
        return True
    return False


def _unscript_primes(mathml: str) -> str:
    """Replace ``<msup>base primes</msup>`` by ``<mrow>base <mo>primes</mo></mrow>``."""
    ET.register_namespace("", MATHML_NS)
    root = ET.fromstring(mathml)
    while any(_unscript_one(el) for el in reversed(list(root.iter()))):
        pass
    return ET.tostring(root, encoding="unicode")


_MATHRM_LETTER = re.compile(r"\\mathrm\{([A-Za-z])\}")


def _upright_letters(latex: str) -> str:
    r"""Write ``\mathrm{m}`` as ``\text{m}``.

    latex2mathml drops the upright variant of a single letter (it keeps it for longer
    content such as ``\mathrm{kg}``).
    """
    return _MATHRM_LETTER.sub(r"\\text{\1}", latex)


def _check_braces(latex: str) -> None:
    depth = 0
    i = 0
    while i < len(latex):
        ch = latex[i]
        if ch == "\\":
            i += 2
            continue
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
            if depth < 0:
                raise MathConversionError(f"unbalanced '}}' in math {latex!r}")
        i += 1
    if depth:
        raise MathConversionError(f"unbalanced '{{' in math {latex!r}")


@lru_cache(maxsize=4096)
def to_mathml(latex: str, display: bool = False) -> str:
    """Convert LaTeX math to a ``<math>`` element.

    Parameters
    ----------
    latex
        Math-mode LaTeX, without ``$`` delimiters.
    display
        ``True`` for a displayed equation (``display="block"``), else inline.

    Returns
    -------
    str
        MathML markup (safe to insert in HTML as is).

    Raises
    ------
    MathConversionError
        For unbalanced braces or a command latex2mathml does not know.
    """
    src = tex_math(latex)
    _check_braces(src)
    try:
        out = convert(
            _upright_letters(_rewrite_aligned(src)), display="block" if display else "inline"
        )
    except Exception as exc:  # latex2mathml raises bare exceptions of several kinds
        raise MathConversionError(f"cannot convert math {latex!r}: {exc}") from exc
    unknown = re.search(r">(\\[A-Za-z]+)<", out)
    if unknown:
        raise MathConversionError(
            f"math {latex!r} uses {unknown.group(1)}, which the MathML converter does not know"
        )
    # TeX sets the solidus as an ordinary symbol (no space around it), MathML as an operator.
    out = out.replace("<mo>&#x0002F;</mo>", '<mo lspace="0" rspace="0">&#x0002F;</mo>')
    # latex2mathml leaves a bare '&' in some outputs; a bare ampersand is not valid XML.
    out = re.sub(r"&(?!#x?[0-9A-Fa-f]+;|[A-Za-z]+;)", "&amp;", out)
    if re.search(r"&#x0*(2032|2033|2034|2057);|[\u2032-\u2034\u2057]", out):
        out = _unscript_primes(out)
    return out
