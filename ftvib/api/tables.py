"""HTML tables of the notebook API's results (``_repr_html_``), every text escaped.

Well-formed XHTML fragments: every element closed, every text and attribute value passed
through :func:`html.escape`, no script and no style.  No equation is implemented here.
"""

from __future__ import annotations

import html
import math
from collections.abc import Iterable, Sequence


def number(value: object, digits: int = 6) -> str:
    """Return ``value`` as text: numbers with ``digits`` significant digits, ``None`` as ``-``."""
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.{digits}g}" if math.isfinite(value) else str(value)
    return str(value)


def table(caption: str, header: Sequence[str], rows: Iterable[Sequence[object]]) -> str:
    """Return an HTML table: ``caption``, one header row and the ``rows`` (cells as text).

    Every cell is converted by :func:`number` and escaped.
    """
    esc = html.escape
    head = "".join(f"<th>{esc(h)}</th>" for h in header)
    body = "".join(
        "<tr>" + "".join(f"<td>{esc(number(c))}</td>" for c in row) + "</tr>" for row in rows
    )
    return (
        f'<table class="ftvib"><caption>{esc(caption)}</caption>'
        f"<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"
    )


def notes(lines: Iterable[str]) -> str:
    """Return ``lines`` as an HTML list (empty text for no lines)."""
    items = "".join(f"<li>{html.escape(s)}</li>" for s in lines)
    return f"<ul>{items}</ul>" if items else ""


def block(*parts: str) -> str:
    """Return the fragments ``parts`` in one ``div`` (a single element for the notebook)."""
    return '<div class="ftvib-result">' + "".join(parts) + "</div>"
