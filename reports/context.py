"""Check a report context and number its parts (the model the templates render).

No equation of the paper is implemented here.  A *context* is a plain dict::

    {
        "title": str,                       # plain text (escaped, no math)
        "authors_note": Text | None,        # text (see below)
        "abstract": Text | None,            # text
        "sections": [{"id": str, "title": str, "blocks": [block, ...]}, ...],
        "figures": [Figure, ...] | {name: Figure},
        "figure_start": int,                # optional number of the first figure (default 1)
        "animations": {                     # optional, HTML only (ftvib report --animations)
            "title": str, "intro": str,     # plain
            "items": [{"uri": "data:image/gif;base64,...", "caption": str,  # plain
                       "width": int, "height": int}],
        },
        "appendix": {                       # optional reproducibility appendix
            "versions": {name: version},
            "command": str,
            "input_name": str,              # optional, e.g. "bridge.toml"
            "input_text": str,
            "input_sha256": str,            # computed from input_text (UTF-8) when missing
            "notes": [Text],                # optional, texts
        },
    }

A "text" field is a :data:`~ftvib.reports.texttools.Text`: a ``str`` is the code's markup
and may hold ``$...$`` inline math; user text (from the input or the command line) is
:func:`~ftvib.reports.texttools.plain` and never becomes math; a list mixes both.  A
"plain" field is printed as it is (a ``str`` or a :class:`~ftvib.reports.texttools.Plain`).

Blocks (``kind`` first):

* ``{"kind": "paragraph", "text"}``
* ``{"kind": "subheading", "text"}`` (plain), numbered ``<section>.<n>``
* ``{"kind": "equation", "latex", "label", "status", "note"}``: ``label`` is the paper's
  equation number (``"5a"``, plain; ``None`` for an unnumbered equation), ``status`` the audit
  verdict (plain, see :data:`STATUS_CLASSES`), ``note`` text
* ``{"kind": "table", "caption", "columns", "rows", "notes", "digits", "align"}``: cells are
  ``int``/``float`` (formatted with ``digits`` significant digits, default 4), ``str`` (text)
  or ``None`` (empty); ``align`` is optional, one of ``"l"``, ``"c"``, ``"r"`` per column
  (default: ``"r"`` for all-numeric columns) or ``"pNN"``, a left-aligned column whose text
  wraps at ``0.NN`` of the line width; ``notes`` a str or a list of str; ``size`` optional,
  ``"normal"`` (default), ``"small"`` or ``"footnotesize"``; ``long`` optional: whether the
  table may break across pages (default: more than :data:`LONG_TABLE_ROWS` rows or more than
  :data:`LONG_TABLE_CHARS` characters of cell text); a short table is kept in one piece
* ``{"kind": "figure", "name", "caption"}``: ``name`` of a :class:`~ftvib.reports.figures.Figure`
  in ``figures``; ``caption`` overrides the figure's own
* ``{"kind": "list", "items", "ordered"}``: items are text
* ``{"kind": "code", "text", "caption"}``: ``text`` verbatim, ``caption`` plain (optional)

Tables and figures are numbered in order of appearance; ids are derived from labels and
names, so they are stable.
"""

from __future__ import annotations

import hashlib
import re
from collections.abc import Mapping
from typing import Any

from ftvib.reports.figures import Figure
from ftvib.reports.texttools import Text, is_plain, slugify, text_length, text_parts

#: Audit statuses with their own badge colour; any other string gets the neutral badge.
STATUS_CLASSES: dict[str, str] = {
    "verified": "ok",
    "identical": "ok",
    "equivalent": "ok",
    "supported": "ok",
    "confirmed": "ok",
    "reproduced": "ok",
    "corrected": "warn",
    "typo": "warn",
    "differs": "bad",
    "discrepancy": "bad",
    "wrong": "bad",
    "not supported": "bad",
    "partly supported": "warn",
    "unverified": "none",
    "not checked": "none",
    "not audited": "none",
    "not printed": "none",
    "derived": "none",
}

_SECTION_ID = re.compile(r"^[A-Za-z][A-Za-z0-9_-]*$")
_ALIGN = re.compile(r"^(?:[lcr]|p[0-9]{2})$")
_TABLE_SIZES = ("normal", "small", "footnotesize")
#: A table with more rows than this may break across pages (unless ``long`` says otherwise).
LONG_TABLE_ROWS = 24
#: ... and so may one with more characters of cell text than this.
LONG_TABLE_CHARS = 2500


def _tex_column(align: str) -> str:
    """Return the tabular column spec of one ``align`` entry (``"p30"``: wrapped, 0.30 linewidth)."""
    if align.startswith("p"):
        return r">{\raggedright\arraybackslash}p{0." + align[1:] + r"\linewidth}"
    return align


class ContextError(ValueError):
    """A report context that does not have the documented shape."""


def _text(value: Any, where: str) -> str:
    """Check a plain field: a ``str`` or user text, printed as it is."""
    if is_plain(value):
        return value["plain"]
    if not isinstance(value, str):
        raise ContextError(f"{where}: expected a string, got {type(value).__name__}")
    return value


def _opt_text(value: Any, where: str) -> str | None:
    return None if value is None else _text(value, where)


def _rich(value: Any, where: str) -> Text:
    """Check a text field: the code's markup, user text, or a list of both."""
    if isinstance(value, str) or is_plain(value):
        return value
    if isinstance(value, list | tuple) and text_parts(value) is not None:
        return list(value)
    raise ContextError(f"{where}: expected a text, got {type(value).__name__}")


def _opt_rich(value: Any, where: str) -> Text | None:
    return None if value is None else _rich(value, where)


def _cell(value: Any, where: str) -> dict[str, Any]:
    if value is None:
        return {"kind": "empty"}
    if isinstance(value, bool):
        return {"kind": "text", "value": "yes" if value else "no"}
    if isinstance(value, int | float):
        return {"kind": "num", "value": value}
    if isinstance(value, str | dict | list | tuple):
        return {"kind": "text", "value": _rich(value, where)}
    raise ContextError(f"{where}: table cell must be a number, a text or None")


class _Numbering:
    """Counters and id bookkeeping while walking the context."""

    def __init__(self) -> None:
        self.tables = 0
        self.figures = 0
        self.ids: set[str] = set()

    def unique(self, base: str) -> str:
        ident, n = base, 2
        while ident in self.ids:
            ident, n = f"{base}-{n}", n + 1
        self.ids.add(ident)
        return ident


def _block(
    b: Any, where: str, sec_no: int, state: dict[str, int], num: _Numbering, figs: dict
) -> dict[str, Any]:
    if not isinstance(b, Mapping) or "kind" not in b:
        raise ContextError(f"{where}: a block is a dict with a 'kind'")
    kind = b["kind"]
    if kind == "paragraph":
        return {"kind": kind, "text": _rich(b.get("text"), f"{where}.text")}
    if kind == "subheading":
        state["sub"] += 1
        number = f"{sec_no}.{state['sub']}"
        return {
            "kind": kind,
            "text": _text(b.get("text"), f"{where}.text"),
            "number": number,
            "html_id": num.unique("sec-" + number.replace(".", "-")),
        }
    if kind == "equation":
        latex = _text(b.get("latex"), f"{where}.latex")
        label = _opt_text(b.get("label"), f"{where}.label")
        status = _opt_text(b.get("status"), f"{where}.status")
        ident = num.unique("eq-" + slugify(label)) if label else num.unique("eq")
        return {
            "kind": kind,
            "latex": latex,
            "label": label,
            "status": status,
            "status_class": STATUS_CLASSES.get((status or "").strip().lower(), "other"),
            "note": _opt_rich(b.get("note"), f"{where}.note"),
            "html_id": ident,
            "tex_label": ident.replace("eq-", "eq:", 1),
        }
    if kind == "table":
        columns = b.get("columns")
        rows = b.get("rows")
        if not isinstance(columns, list | tuple) or not columns:
            raise ContextError(f"{where}.columns: a non-empty list of column headings")
        cols = [_rich(c, f"{where}.columns[{j}]") for j, c in enumerate(columns)]
        if not isinstance(rows, list | tuple):
            raise ContextError(f"{where}.rows: a list of rows")
        cells = []
        for i, row in enumerate(rows):
            if not isinstance(row, list | tuple) or len(row) != len(cols):
                raise ContextError(f"{where}.rows[{i}]: a list of {len(cols)} cells")
            cells.append([_cell(v, f"{where}.rows[{i}][{j}]") for j, v in enumerate(row)])
        align = b.get("align")
        if align is None:
            align = [
                "r" if cells and all(r[j]["kind"] in ("num", "empty") for r in cells) else "l"
                for j in range(len(cols))
            ]
        align = list(align)
        if len(align) != len(cols) or not all(
            isinstance(a, str) and _ALIGN.match(a) for a in align
        ):
            raise ContextError(f"{where}.align: one of 'l', 'c', 'r', 'pNN' per column")
        size = b.get("size", "normal")
        if size not in _TABLE_SIZES:
            raise ContextError(f"{where}.size: one of {', '.join(_TABLE_SIZES)}")
        long = b.get("long")
        if long is None:
            chars = sum(text_length(c["value"]) for r in cells for c in r if c["kind"] == "text")
            long = len(cells) > LONG_TABLE_ROWS or chars > LONG_TABLE_CHARS
        if not isinstance(long, bool):
            raise ContextError(f"{where}.long: true or false")
        notes = b.get("notes") or []
        notes = [notes] if isinstance(notes, str | dict) else list(notes)
        digits = b.get("digits", 4)
        if not isinstance(digits, int) or isinstance(digits, bool) or digits < 1:
            raise ContextError(f"{where}.digits: a positive integer")
        num.tables += 1
        return {
            "kind": kind,
            "caption": _rich(b.get("caption", ""), f"{where}.caption"),
            "columns": cols,
            "rows": cells,
            "align": align,
            "html_align": [a[0] for a in align],
            "tex_spec": "".join(_tex_column(a) for a in align),
            "size": size,
            "long": long,
            "notes": [_rich(n, f"{where}.notes") for n in notes],
            "digits": digits,
            "number": num.tables,
            "html_id": num.unique(f"tab-{num.tables}"),
            "tex_label": f"tab:{num.tables}",
        }
    if kind == "figure":
        name = _text(b.get("name"), f"{where}.name")
        if name not in figs:
            raise ContextError(f"{where}: no figure named {name!r} in context['figures']")
        caption = b.get("caption")
        num.figures += 1
        return {
            "kind": kind,
            "name": name,
            "caption": _rich(figs[name].caption if caption is None else caption, where),
            "number": num.figures,
            "html_id": num.unique("fig-" + slugify(name)),
            "tex_label": "fig:" + slugify(name),
            "svg_file": f"{name}.svg",
            "pdf_file": f"{name}.pdf",
        }
    if kind == "list":
        items = b.get("items")
        if not isinstance(items, list | tuple):
            raise ContextError(f"{where}.items: a list of strings")
        return {
            "kind": kind,
            "items": [_rich(it, f"{where}.items[{i}]") for i, it in enumerate(items)],
            "ordered": bool(b.get("ordered", False)),
        }
    if kind == "code":
        return {
            "kind": kind,
            "text": _text(b.get("text"), f"{where}.text"),
            "caption": _opt_text(b.get("caption"), f"{where}.caption"),
        }
    raise ContextError(f"{where}: unknown block kind {kind!r}")


def _figures(value: Any) -> dict[str, Figure]:
    if value is None:
        return {}
    items = list(value.values()) if isinstance(value, Mapping) else list(value)
    out: dict[str, Figure] = {}
    for f in items:
        if not isinstance(f, Figure):
            raise ContextError("figures: expected ftvib.reports.Figure records")
        if f.name in out:
            raise ContextError(f"figures: two figures named {f.name!r}")
        out[f.name] = f
    return out


def _appendix(value: Any) -> dict[str, Any] | None:
    if value is None:
        return None
    if not isinstance(value, Mapping):
        raise ContextError("appendix: a dict")
    versions = value.get("versions") or {}
    if not isinstance(versions, Mapping):
        raise ContextError("appendix.versions: a dict of name -> version")
    text = _opt_text(value.get("input_text"), "appendix.input_text")
    sha = _opt_text(value.get("input_sha256"), "appendix.input_sha256")
    if sha is None and text is not None:
        sha = hashlib.sha256(text.encode("utf-8")).hexdigest()
    notes = value.get("notes") or []
    notes = [notes] if isinstance(notes, str | dict) else list(notes)
    return {
        "versions": [(str(k), str(v)) for k, v in versions.items()],
        "command": _opt_text(value.get("command"), "appendix.command"),
        "input_name": _opt_text(value.get("input_name"), "appendix.input_name"),
        "input_text": text,
        "input_sha256": sha,
        "notes": [_rich(n, "appendix.notes") for n in notes],
    }


def normalize_context(context: Mapping[str, Any]) -> dict[str, Any]:
    """Check ``context`` and return the numbered model the templates render.

    Raises
    ------
    ContextError
        Naming the first misshapen entry, e.g. ``sections[1].blocks[3].latex``.
    """
    if not isinstance(context, Mapping):
        raise ContextError("the report context is a dict")
    figs = _figures(context.get("figures"))
    num = _Numbering()
    start = context.get("figure_start", 1)
    if not isinstance(start, int) or isinstance(start, bool) or start < 1:
        raise ContextError("figure_start: a positive integer")
    num.figures = start - 1
    sections: list[dict[str, Any]] = []
    raw_sections = context.get("sections") or []
    for s_no, sec in enumerate(raw_sections, start=1):
        where = f"sections[{s_no - 1}]"
        if not isinstance(sec, Mapping):
            raise ContextError(f"{where}: a dict with id, title and blocks")
        sid = _text(sec.get("id"), f"{where}.id")
        if not _SECTION_ID.match(sid):
            raise ContextError(f"{where}.id: {sid!r} must match {_SECTION_ID.pattern}")
        html_id = "sec-" + sid
        if html_id in num.ids:
            raise ContextError(f"{where}.id: duplicate section id {sid!r}")
        num.ids.add(html_id)
        state = {"sub": 0}
        blocks = [
            _block(b, f"{where}.blocks[{i}]", s_no, state, num, figs)
            for i, b in enumerate(sec.get("blocks") or [])
        ]
        sections.append(
            {
                "id": sid,
                "html_id": html_id,
                "tex_label": "sec:" + sid,
                "number": s_no,
                "title": _text(sec.get("title"), f"{where}.title"),
                "blocks": blocks,
            }
        )
    used = {b["name"] for s in sections for b in s["blocks"] if b["kind"] == "figure"}
    return {
        "title": _text(context.get("title"), "title"),
        "authors_note": _opt_rich(context.get("authors_note"), "authors_note"),
        "abstract": _opt_rich(context.get("abstract"), "abstract"),
        "sections": sections,
        "figure_start": start,
        "figures": {k: v for k, v in figs.items() if k in used},
        "appendix": _appendix(context.get("appendix")),
        "animations": _animations(context.get("animations")),
    }


def _animations(value: Any) -> dict[str, Any] | None:
    """Check the optional ``animations`` entry (``ftvib report --animations``, HTML only)."""
    if value is None:
        return None
    if not isinstance(value, Mapping) or not isinstance(value.get("items"), list):
        raise ContextError("animations: a dict with title, intro and a list of items")
    items = []
    for i, it in enumerate(value["items"]):
        uri = _text(it.get("uri"), f"animations.items[{i}].uri")
        if not uri.startswith("data:image/gif;base64,"):
            raise ContextError(f"animations.items[{i}].uri: a data:image/gif;base64 URI")
        size = (it.get("width"), it.get("height"))
        if not all(isinstance(n, int) and n > 0 for n in size):
            raise ContextError(f"animations.items[{i}]: positive integer width and height")
        caption = _text(it.get("caption"), f"animations.items[{i}].caption")
        items.append({"uri": uri, "caption": caption, "width": size[0], "height": size[1]})
    return {
        "title": _text(value.get("title"), "animations.title"),
        "intro": _text(value.get("intro"), "animations.intro"),
        "items": items,
    }
