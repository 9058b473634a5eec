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
* :mod:`ftvib.reports.figcache`: rendered figures cached by content.
* :mod:`ftvib.reports.gif`: matplotlib frames to a deterministic looping GIF, :class:`~ftvib.reports.gif.Animation`.
* :mod:`ftvib.reports.sectionmotion`: the cross-section's outline moving as a rigid body.
* :mod:`ftvib.reports.animation`: the animated mode pair of ``n = 1`` and passage of the load.
* :mod:`ftvib.reports.content`: the paper's report (one builder per section).
* :mod:`ftvib.reports.command`: ``ftvib report``.
"""

from __future__ import annotations

from importlib import import_module
from typing import Any

#: Public name -> the submodule that defines it.  Imported on first use (PEP 562), so that
#: ``import ftvib.reports.command`` (which every ``ftvib`` command line does, to register
#: ``report``) does not load matplotlib, Jinja and the MathML converter.
_EXPORTS = {
    "STATUS_CLASSES": "context",
    "ContextError": "context",
    "normalize_context": "context",
    "WIDTHS_CM": "figures",
    "Figure": "figures",
    "figsize": "figures",
    "figure_pdf": "figures",
    "figure_svg": "figures",
    "line_figure": "figures",
    "paper_style": "figures",
    "MathConversionError": "mathml",
    "to_mathml": "mathml",
    "FORMATS": "output",
    "MARKER": "output",
    "ReportBuildError": "output",
    "check_formats": "output",
    "latex_available": "output",
    "write_report": "output",
    "render_html": "render",
    "render_tex": "render",
    "format_number": "texttools",
    "plain": "texttools",
    "split_inline": "texttools",
    "tex_escape": "texttools",
}


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        value = getattr(import_module(f"ftvib.reports.{_EXPORTS[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'ftvib.reports' has no attribute {name!r}")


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
    "figsize",
    "figure_pdf",
    "figure_svg",
    "format_number",
    "latex_available",
    "line_figure",
    "normalize_context",
    "paper_style",
    "plain",
    "render_html",
    "render_tex",
    "split_inline",
    "tex_escape",
    "to_mathml",
    "write_report",
]
