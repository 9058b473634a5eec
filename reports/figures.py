"""Figures for the report: one print style, generic line plots, deterministic SVG and PDF.

No equation of the paper is implemented here.  The style follows a 2005 journal: black lines
told apart by line style (solid, dashed, dotted, dash-dot, then the same with markers),
serif type (DejaVu Serif, which matplotlib ships), inward ticks on all four sides, no grid,
legends without frames, one-column (8.5 cm) or full-width (17 cm) figures.

Only matplotlib's object-oriented API is used (:class:`matplotlib.figure.Figure`, rendered by
the Agg/SVG/PDF backends); pyplot and its global figure registry are never imported.
SVG and PDF output is byte-for-byte reproducible: no dates, a fixed ``svg.hashsalt``, and the
PDF's creation/modification dates and producer removed.  A figure is saved in one format
only, each from a freshly built matplotlib figure (:func:`render_figure`): saving one figure
object twice gives a second file that depends on the first save (the layout is kept), so a
PDF would differ with whether its SVG was rendered before or came from the cache.
"""

from __future__ import annotations

import io
import re
from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any, cast

import matplotlib
from cycler import cycler
from matplotlib.figure import Figure as MplFigure

#: Figure widths in centimetres.
WIDTHS_CM: dict[str, float] = {"column": 8.5, "full": 17.0}

#: Line styles for successive series, as in black-and-white journal figures.
LINESTYLES: tuple[str, ...] = ("solid", "dashed", "dotted", "dashdot")
#: Markers added (one per cycle of the four line styles) when a panel has more than 4 series.
MARKERS: tuple[str | None, ...] = (None, "o", "s", "^", "v", "D")

_STYLE_ALIASES = {"-": "solid", "--": "dashed", ":": "dotted", "-.": "dashdot"}

#: The rcParams of :func:`paper_style`.
PAPER_RC: dict[str, Any] = {
    "font.family": "serif",
    "font.serif": ["DejaVu Serif"],
    "mathtext.fontset": "dejavuserif",
    "font.size": 8.0,
    "axes.titlesize": 8.0,
    "axes.labelsize": 8.0,
    "xtick.labelsize": 7.0,
    "ytick.labelsize": 7.0,
    "legend.fontsize": 7.0,
    "axes.linewidth": 0.6,
    "axes.grid": False,
    "axes.titlelocation": "left",
    "axes.prop_cycle": cycler(marker=["None", "o", "s", "^"]) * cycler(linestyle=list(LINESTYLES))
    + cycler(color=["black"] * 16),
    # Plain tick labels: mathtext would parse every tick label (about 40 % of the rendering
    # time); figures choose units that need no offset text (e.g. "J_d (10^-5 m^4)").
    "axes.formatter.use_mathtext": False,
    "axes.formatter.limits": (-3, 4),
    "axes.unicode_minus": True,
    "lines.linewidth": 0.9,
    "lines.markersize": 3.0,
    "lines.markeredgewidth": 0.6,
    "xtick.direction": "in",
    "ytick.direction": "in",
    "xtick.top": True,
    "ytick.right": True,
    "xtick.major.width": 0.5,
    "ytick.major.width": 0.5,
    "xtick.major.size": 3.0,
    "ytick.major.size": 3.0,
    "legend.frameon": False,
    "legend.handlelength": 3.0,
    "legend.borderaxespad": 0.4,
    "figure.dpi": 100,
    "figure.facecolor": "white",
    "figure.constrained_layout.use": True,
    "savefig.dpi": 300,
    "savefig.facecolor": "white",
    "svg.fonttype": "path",
    "svg.hashsalt": "ftvib-report",
    "pdf.fonttype": 42,
}

_SVG_METADATA = {"Date": None}
_PDF_METADATA = {"CreationDate": None, "ModDate": None, "Producer": None}

_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]*$")


@contextmanager
def paper_style() -> Iterator[None]:
    """Apply :data:`PAPER_RC` while building (and saving) a figure.

    rcParams are read when an artist is created, so build the figure inside the block::

        with paper_style():
            fig = Figure(figsize=figsize("column", 6.0))
            ...
    """
    with matplotlib.rc_context(cast(Any, PAPER_RC)):
        yield


def figsize(width: str | float = "column", height_cm: float | None = None) -> tuple[float, float]:
    """Return a matplotlib ``figsize`` in inches.

    Parameters
    ----------
    width
        ``"column"`` (8.5 cm), ``"full"`` (17 cm) or a width in cm.
    height_cm
        Height in cm; default 0.62 of the width.
    """
    w = WIDTHS_CM[width] if isinstance(width, str) else float(width)
    h = 0.62 * w if height_cm is None else float(height_cm)
    return (w / 2.54, h / 2.54)


@dataclass(frozen=True)
class Figure:
    """A named report figure.

    Parameters
    ----------
    name
        File stem: ``[A-Za-z0-9][A-Za-z0-9_-]*``; saved as ``<name>.svg`` and ``<name>.pdf``.
    caption
        Plain text with optional ``$...$`` inline math (a figure block's caption overrides it).
    source
        A :class:`matplotlib.figure.Figure`, or a callable with no arguments returning one.
        A callable is called inside :func:`paper_style`, only when the report is rendered.
    key
        Optional cache key of the rendered files (see :mod:`ftvib.reports.figcache`): a
        figure with a key is rendered only if the cache does not hold it.
    spec
        Optional keyword arguments of :func:`line_figure` that ``source`` draws (kept so
        the figure can be stored and rebuilt; see :func:`ftvib.reports.figcache.spec_figure`).
    """

    name: str
    caption: str
    source: MplFigure | Callable[[], MplFigure]
    key: str | None = None
    spec: Mapping[str, Any] | None = None

    def __post_init__(self) -> None:
        """Check that the name matches ``_NAME`` (it names the figure files)."""
        if not isinstance(self.name, str) or not _NAME.match(self.name):
            raise ValueError(f"figure name {self.name!r} must match {_NAME.pattern}")

    def build(self) -> MplFigure:
        """Return the matplotlib figure (calling ``source`` under :func:`paper_style`)."""
        if isinstance(self.source, MplFigure):
            return self.source
        with paper_style():
            fig = self.source()
        if not isinstance(fig, MplFigure):
            raise TypeError(
                f"figure {self.name!r}: source returned {type(fig).__name__}, "
                "not a matplotlib.figure.Figure"
            )
        return fig


def figure_svg(fig: MplFigure) -> bytes:
    """Render ``fig`` as SVG (text as paths, so it looks the same without fonts)."""
    buf = io.BytesIO()
    with paper_style():
        fig.savefig(buf, format="svg", metadata=_SVG_METADATA)
    return buf.getvalue()


def figure_pdf(fig: MplFigure) -> bytes:
    """Render ``fig`` as a vector PDF (TrueType fonts embedded, no dates)."""
    buf = io.BytesIO()
    with paper_style():
        fig.savefig(buf, format="pdf", metadata=_PDF_METADATA)
    return buf.getvalue()


#: The renderer of each file format.
RENDERERS: dict[str, Callable[[MplFigure], bytes]] = {"svg": figure_svg, "pdf": figure_pdf}


def render_figure(fig: Figure, fmt: str) -> bytes:
    """Render ``fig`` as ``fmt`` (``"svg"`` or ``"pdf"``) from a freshly built figure.

    The one rendering path of the report: the bytes depend on the figure alone, never on
    what else was rendered before (a figure given as a ready matplotlib object is the
    exception: it can only be saved as it is).
    """
    return RENDERERS[fmt](fig.build())


def _series_style(index: int, style: Any, npoints: int) -> dict[str, Any]:
    """Line2D keyword arguments for the ``index``-th series of a panel."""
    if style is None:
        kw: dict[str, Any] = {"color": "black", "linestyle": LINESTYLES[index % 4]}
        marker = MARKERS[(index // 4) % len(MARKERS)]
        if marker is not None:
            kw.update(marker=marker, markevery=max(1, npoints // 8), markerfacecolor="white")
        return kw
    if isinstance(style, str):
        if style == "points":
            return {
                "color": "black",
                "linestyle": "none",
                "marker": "o",
                "markerfacecolor": "white",
            }
        ls = _STYLE_ALIASES.get(style, style)
        if ls not in LINESTYLES:
            raise ValueError(f"unknown series style {style!r}; use one of {LINESTYLES}, 'points'")
        return {"color": "black", "linestyle": ls, "marker": "None"}
    if isinstance(style, Mapping):
        # No marker unless asked for: the axes' property cycle would add one per series.
        return {"color": "black", "marker": "None", **style}
    raise TypeError(f"series style must be None, a str or a dict, not {type(style).__name__}")


def _per_panel(value: Any, n: int, what: str) -> list[Any]:
    if value is None or isinstance(value, str | tuple):
        return [value] * n
    values = list(value)
    if len(values) != n:
        raise ValueError(f"{what} has {len(values)} entries for {n} panels")
    return values


def line_figure(
    series: Sequence[Mapping[str, Any]],
    xlabel: str | Sequence[str],
    ylabel: str | Sequence[str],
    title: str | None = None,
    *,
    panels: int = 1,
    ncols: int = 1,
    panel_titles: Sequence[str] | None = None,
    width: str | float = "column",
    panel_height_cm: float | None = None,
    xlim: tuple[float, float] | Sequence[tuple[float, float] | None] | None = None,
    ylim: tuple[float, float] | Sequence[tuple[float, float] | None] | None = None,
    legend: bool | str = "auto",
    aspect: str | None = None,
    xscale: str = "linear",
    yscale: str = "linear",
    xticks: Sequence[float] | None = None,
) -> MplFigure:
    """Plot line series on one or several panels, in the report's print style.

    Parameters
    ----------
    series
        Dicts with ``x``, ``y`` (sequences of equal length), optional ``label`` (legend text,
        may use ``$...$`` mathtext), ``panel`` (index, default 0) and ``style`` (``None`` for
        the next line style of the panel; ``"solid"``, ``"dashed"``, ``"dotted"``,
        ``"dashdot"`` or ``"points"``; or a dict of Line2D keyword arguments).
    xlabel, ylabel
        Axis labels with units, e.g. ``"x/L (-)"`` or ``"w (mm)"``; one string for every panel
        or one per panel.  Must not be empty.
    title
        Optional figure title (usually left to the caption).
    panels
        Number of panels.  Panels fill a grid of ``ncols`` columns row by row; unused grid
        cells are left empty.
    ncols
        Grid columns.  With one column and a single ``xlabel`` the panels share the x axis and
        only the bottom one is labelled (e.g. three stacked panels for w, v and theta).
    panel_titles
        Optional text after the panel letter, ``"(a) ..."``; letters are added when
        ``panels > 1``.
    width
        ``"column"`` (8.5 cm), ``"full"`` (17 cm) or a width in cm.
    panel_height_cm
        Height of one grid row; default 0.62 of the panel width, clipped to 3.5-6 cm.
    xlim, ylim
        One ``(lo, hi)`` for every panel or one (or ``None``) per panel.
    legend
        ``"auto"`` (inside, at the best place, for up to four labelled series; outside to the
        right for more), ``"inside"``, ``"outside"`` or ``False`` for none.  A legend is drawn
        in each panel that has labelled series.
    aspect
        ``"equal"`` for one unit of x as long as one of y (a drawing to scale, e.g. a
        cross-section); default automatic.
    xscale, yscale
        ``"linear"`` (default) or ``"log"`` for every panel (e.g. a convergence plot).
    xticks
        Optional major ticks of every x axis, labelled as plain numbers (no minor ticks).

    Returns
    -------
    matplotlib.figure.Figure
    """
    if panels < 1 or ncols < 1:
        raise ValueError("panels and ncols must be at least 1")
    if legend not in (True, False, "auto", "inside", "outside"):
        raise ValueError(f"legend must be 'auto', 'inside', 'outside' or False, not {legend!r}")
    xlabels = _per_panel(xlabel, panels, "xlabel")
    ylabels = _per_panel(ylabel, panels, "ylabel")
    for lab in [*xlabels, *ylabels]:
        if not isinstance(lab, str) or not lab.strip():
            raise ValueError("every panel needs a non-empty x and y label (with units)")
    ptitles = _per_panel(panel_titles, panels, "panel_titles")
    xlims = _per_panel(xlim, panels, "xlim")
    ylims = _per_panel(ylim, panels, "ylim")
    ncols = min(ncols, panels)
    nrows = -(-panels // ncols)
    w_cm = WIDTHS_CM[width] if isinstance(width, str) else float(width)
    if panel_height_cm is None:
        panel_height_cm = min(6.0, max(3.5, 0.62 * w_cm / ncols))
    h_cm = nrows * panel_height_cm + (0.6 if title else 0.0)
    shared = ncols == 1 and isinstance(xlabel, str) and panels > 1

    with paper_style():
        fig = MplFigure(figsize=figsize(w_cm, h_cm))
        grid = fig.subplots(nrows, ncols, sharex=shared, squeeze=False)
        axes = [grid[i // ncols][i % ncols] for i in range(panels)]
        for extra in range(panels, nrows * ncols):
            grid[extra // ncols][extra % ncols].set_axis_off()
        counts = [0] * panels
        for k, s in enumerate(series):
            p = int(s.get("panel", 0))
            if not 0 <= p < panels:
                raise ValueError(f"series {k} has panel {p}, but there are {panels} panels")
            x, y = list(s["x"]), list(s["y"])
            if len(x) != len(y):
                raise ValueError(f"series {k}: x has {len(x)} points, y has {len(y)}")
            kw = _series_style(counts[p], s.get("style"), len(x))
            counts[p] += 1
            axes[p].plot(x, y, label=s.get("label"), **kw)
        for i, ax in enumerate(axes):
            if not shared or i == panels - 1:
                ax.set_xlabel(xlabels[i])
            ax.set_ylabel(ylabels[i])
            if panels > 1:
                letter = f"({chr(ord('a') + i)})"
                ax.set_title(f"{letter} {ptitles[i]}" if ptitles[i] else letter)
            if xscale != "linear":
                ax.set_xscale(xscale)
            if yscale != "linear":
                ax.set_yscale(yscale)
            if xticks is not None:
                ax.set_xticks(list(xticks), [f"{t:g}" for t in xticks])
                ax.minorticks_off()
            if xlims[i] is not None:
                ax.set_xlim(*xlims[i])
            if ylims[i] is not None:
                ax.set_ylim(*ylims[i])
            if aspect is not None:
                ax.set_aspect(aspect, adjustable="datalim")
            labelled = [ln for ln in ax.get_lines() if ln.get_label()[:1] not in ("", "_")]
            if legend and labelled:
                where = legend if legend in ("inside", "outside") else "auto"
                if where == "outside" or (where == "auto" and len(labelled) > 4):
                    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
                else:
                    ax.legend(loc="best")
        if shared:
            for ax in axes[:-1]:
                ax.tick_params(labelbottom=False)
        if title:
            fig.suptitle(title)
    return fig
