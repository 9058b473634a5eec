"""Render a report context to HTML and LaTeX strings (no files written here).

No equation of the paper is implemented here.  See :mod:`ftvib.reports.context` for the
shape of the context and :mod:`ftvib.reports.output` for writing a report directory.
"""

from __future__ import annotations

import base64
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from markupsafe import Markup

from ftvib.reports import figcache
from ftvib.reports.context import normalize_context
from ftvib.reports.environments import html_environment, read_css, tex_environment
from ftvib.reports.figures import render_figure

HTML_TEMPLATE = "report.html.j2"
TEX_TEMPLATE = "report.tex.j2"


@dataclass
class RenderedFigures:
    """The figure files of a report: ``{file name: bytes}`` for SVG and for PDF."""

    svg: dict[str, bytes] = field(default_factory=dict)
    pdf: dict[str, bytes] = field(default_factory=dict)


def render_figures(
    model: Mapping[str, Any],
    *,
    svg: bool,
    pdf: bool,
    progress: Callable[[str], None] | None = None,
) -> RenderedFigures:
    """Render each figure of a normalized context as SVG and/or PDF (or take it from the cache).

    Each format comes from its own build of the figure (:func:`render_figure`).
    """
    out = RenderedFigures()
    for name, fig_record in model["figures"].items():
        wanted = [f for f, on in (("svg", svg), ("pdf", pdf)) if on]
        key = fig_record.key
        done = {f: figcache.load(key, f) for f in wanted} if key else {}
        todo = [f for f in wanted if done.get(f) is None]
        if todo:
            if progress:
                progress(f"figure {name}")
            for f in todo:
                done[f] = render_figure(fig_record, f)
                if key:
                    figcache.store(key, f, done[f])
        for f in wanted:
            target = out.svg if f == "svg" else out.pdf
            target[f"{name}.{f}"] = done[f]  # type: ignore[assignment]
    return out


def svg_data_uri(data: bytes) -> str:
    """Return an SVG as a ``data:image/svg+xml;base64,...`` URI."""
    return "data:image/svg+xml;base64," + base64.b64encode(data).decode("ascii")


def html_from_model(model: Mapping[str, Any], figures: RenderedFigures) -> str:
    """Render a normalized context whose figures are already rendered as SVG."""
    uris = {name: svg_data_uri(figures.svg[f"{name}.svg"]) for name in model["figures"]}
    template = html_environment().get_template(HTML_TEMPLATE)
    css = read_css()
    if "</" in css:
        raise ValueError("report.css must not contain '</'")
    return template.render(**model, css=Markup(css), figure_uris=uris)


def tex_from_model(model: Mapping[str, Any]) -> str:
    """Render a normalized context as LaTeX source (figures are included by file name)."""
    template = tex_environment().get_template(TEX_TEMPLATE)
    return template.render(**model)


def render_html(context: Mapping[str, Any]) -> str:
    """Render ``context`` as one self-contained HTML page.

    Returns
    -------
    str
        The page: inline CSS, MathML equations, figures as SVG data URIs, no script.
    """
    model = normalize_context(context)
    return html_from_model(model, render_figures(model, svg=True, pdf=False))


def render_tex(context: Mapping[str, Any]) -> tuple[str, dict[str, bytes]]:
    """Render ``context`` as LaTeX.

    Returns
    -------
    tuple
        The ``.tex`` source and ``{"<name>.pdf": bytes}``, the figure files to put beside it.
    """
    model = normalize_context(context)
    return tex_from_model(model), render_figures(model, svg=False, pdf=True).pdf
