"""ftvib.reports: the paper-style report (HTML and LaTeX/PDF), driven by a plain context dict.

The last stage of the pipeline (see :mod:`ftvib`); nothing here computes physics.

* :mod:`ftvib.reports.context`: the context's shape, checked and numbered.
* :mod:`ftvib.reports.texttools`: escaping, ``$...$`` splitting, number formatting, ids.
* :mod:`ftvib.reports.mathml`: LaTeX math to MathML.
* :mod:`ftvib.reports.environments`: the HTML and LaTeX Jinja environments and filters.
* :mod:`ftvib.reports.figures`: print style, :class:`Figure`, :func:`line_figure`.
* :mod:`ftvib.reports.render`: context -> HTML / LaTeX strings.
* :mod:`ftvib.reports.output`: :func:`write_report` (atomic directory, latexmk).
* :mod:`ftvib.reports.sample`: :func:`sample_context`.
"""

from ftvib.reports.context import STATUS_CLASSES, ContextError, normalize_context
from ftvib.reports.figures import (
    WIDTHS_CM,
    Figure,
    figsize,
    figure_pdf,
    figure_svg,
    line_figure,
    paper_style,
)
from ftvib.reports.mathml import MathConversionError, to_mathml
from ftvib.reports.output import (
    FORMATS,
    MARKER,
    ReportBuildError,
    check_formats,
    latex_available,
    write_report,
)
from ftvib.reports.render import render_html, render_tex
from ftvib.reports.texttools import escape_dollars, format_number, split_inline, tex_escape

__all__ = [
    "FORMATS",
    "MARKER",
    "STATUS_CLASSES",
    "WIDTHS_CM",
    "ContextError",
    "Figure",
    "MathConversionError",
    "ReportBuildError",
    "check_formats",
    "escape_dollars",
    "figsize",
    "figure_pdf",
    "figure_svg",
    "format_number",
    "latex_available",
    "line_figure",
    "normalize_context",
    "paper_style",
    "render_html",
    "render_tex",
    "split_inline",
    "tex_escape",
    "to_mathml",
    "write_report",
]
