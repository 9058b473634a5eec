"""Unit tests for the report's figures: print style, multi-panel line plots, reproducible files.

Coverage: the 3-panel stacked layout sharing x (w, v, theta influence lines), a 5-panel
grid with one x label per panel (parametric study), the line-style cycle, figure widths,
label and data validation, the Figure record, and byte-identical SVG/PDF without dates.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib
import pytest
from matplotlib.figure import Figure as MplFigure
from report_tools import require

from ftvib.reports import WIDTHS_CM, Figure, figure_pdf, figure_svg, line_figure, paper_style


def ramp_series(n_series: int, panel: int = 0) -> list[dict]:
    xs = [0.0, 0.25, 0.5, 0.75, 1.0]
    return [
        {"x": xs, "y": [(k + 1) * x for x in xs], "label": f"s{k}", "panel": panel}
        for k in range(n_series)
    ]


def visible_axes(fig: MplFigure) -> list:
    return [ax for ax in fig.axes if ax.axison]


def test_three_stacked_panels_share_x() -> None:
    series = [s for p in range(3) for s in ramp_series(2, p)]
    fig = line_figure(
        series, "x/L (-)", ["w (mm)", "v (mm)", "theta (mrad)"], panels=3, width="full"
    )
    axes = visible_axes(fig)
    assert len(axes) == 3
    assert [ax.get_xlabel() for ax in axes] == ["", "", "x/L (-)"]
    assert [ax.get_ylabel() for ax in axes] == ["w (mm)", "v (mm)", "theta (mrad)"]
    assert [ax.get_title(loc="left") for ax in axes] == ["(a)", "(b)", "(c)"]
    assert axes[0].get_shared_x_axes().joined(axes[0], axes[2])
    width_cm = fig.get_figwidth() * 2.54
    assert width_cm == pytest.approx(WIDTHS_CM["full"])


def test_five_panel_grid_with_own_x_labels() -> None:
    names = ["Jz", "Jd", "CM", "m", "ThetaM"]
    series = [s for p in range(5) for s in ramp_series(3, p)]
    fig = line_figure(
        series,
        [f"{n} (rel.)" for n in names],
        "omega (rad/s)",
        panels=5,
        ncols=2,
        panel_titles=names,
    )
    axes = visible_axes(fig)
    assert len(axes) == 5  # the sixth grid cell is switched off
    assert len(fig.axes) == 6
    assert [ax.get_xlabel() for ax in axes] == [f"{n} (rel.)" for n in names]
    assert axes[4].get_title(loc="left") == "(e) ThetaM"


def test_line_style_cycle() -> None:
    fig = line_figure(ramp_series(6), "x (m)", "y (m)")
    lines = fig.axes[0].get_lines()
    assert [ln.get_linestyle() for ln in lines[:4]] == ["-", "--", ":", "-."]
    assert [ln.get_marker() for ln in lines[:4]] == ["None"] * 4
    assert lines[4].get_marker() == "o" and lines[4].get_linestyle() == "-"
    assert {ln.get_color() for ln in lines} == {"black"}
    assert fig.axes[0].get_legend() is not None


def test_explicit_styles_and_default_width() -> None:
    series = [
        {"x": [0, 1], "y": [0, 1], "style": "dashed", "label": "a"},
        {"x": [0, 1], "y": [1, 0], "style": "points", "label": "paper"},
        {"x": [0, 1], "y": [1, 1], "style": {"linestyle": ":", "linewidth": 2.0}},
    ]
    fig = line_figure(series, "x (m)", "y (m)", title="T")
    a, pts, c = fig.axes[0].get_lines()
    assert a.get_linestyle() == "--"
    assert pts.get_linestyle() == "None" and pts.get_marker() == "o"
    assert c.get_linewidth() == 2.0
    assert fig.get_figwidth() * 2.54 == pytest.approx(WIDTHS_CM["column"])


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"series": ramp_series(1), "xlabel": "", "ylabel": "y (m)"}, "label"),
        ({"series": ramp_series(1, panel=2), "xlabel": "x", "ylabel": "y", "panels": 2}, "panel"),
        ({"series": [{"x": [0, 1], "y": [0]}], "xlabel": "x", "ylabel": "y"}, "points"),
        ({"series": ramp_series(1), "xlabel": ["x"], "ylabel": "y", "panels": 2}, "xlabel"),
        (
            {"series": [{"x": [0], "y": [0], "style": "wavy"}], "xlabel": "x", "ylabel": "y"},
            "style",
        ),
    ],
)
def test_line_figure_rejects_bad_input(kwargs: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        line_figure(**kwargs)


def test_figure_record() -> None:
    with pytest.raises(ValueError, match="must match"):
        Figure("bad name", "c", lambda: None)
    with pytest.raises(TypeError, match="not a matplotlib"):
        Figure("f", "c", lambda: "nope").build()
    built = Figure("f", "c", lambda: line_figure(ramp_series(1), "x (m)", "y (m)")).build()
    assert isinstance(built, MplFigure)


def test_paper_style_is_scoped() -> None:
    before = matplotlib.rcParams["font.family"]
    with paper_style():
        assert matplotlib.rcParams["font.family"] == ["serif"]
        assert matplotlib.rcParams["svg.hashsalt"] == "ftvib-report"
    assert matplotlib.rcParams["font.family"] == before


def test_figure_files_are_reproducible() -> None:
    def build() -> MplFigure:
        return line_figure([s for p in range(3) for s in ramp_series(2, p)], "x", "y", panels=3)

    svg1, svg2 = figure_svg(build()), figure_svg(build())
    pdf1, pdf2 = figure_pdf(build()), figure_pdf(build())
    assert svg1 == svg2
    assert pdf1 == pdf2
    assert b"<dc:date>" not in svg1
    assert b"CreationDate" not in pdf1 and b"ModDate" not in pdf1
    assert svg1.startswith(b"<?xml") and pdf1.startswith(b"%PDF-")


#: A figure whose PDF, saved after its SVG from the same matplotlib object, differs from
#: the PDF saved alone (two panels, a legend outside): the case of the report's Fig. 3.
TWO_PANEL_SPEC = {
    "series": [
        {"x": [0, 1, 2, 3], "y": [0, 1, 4, 9], "label": "$w$ (mm)", "panel": 0},
        {"x": [0, 1, 2, 3], "y": [1, 2, 1, 0], "label": "$v$", "panel": 1},
    ],
    "xlabel": "$x/\\ell$ (-)",
    "ylabel": ["$w$", "$v$"],
    "panels": 2,
    "ncols": 1,
    "width": "column",
    "legend": "outside",
}


def test_a_figure_renders_the_same_whatever_was_rendered_before() -> None:
    """One rendering path: the PDF does not depend on an SVG rendered first (or cached)."""
    from ftvib.reports.figcache import spec_figure
    from ftvib.reports.figures import render_figure

    fig = spec_figure("two-panels", "caption", TWO_PANEL_SPEC)
    alone = render_figure(fig, "pdf")
    render_figure(fig, "svg")
    assert render_figure(fig, "pdf") == alone


def test_report_pdf_is_the_same_from_a_cold_and_a_warm_cache(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """report.pdf byte for byte: cold cache (HTML and PDF), SVG cached before, warm cache."""
    require("the PDF build", "latexmk", "pdflatex")
    from ftvib.reports import figcache, write_report
    from ftvib.reports.figcache import spec_figure
    from ftvib.reports.sample import minimal_context

    def context() -> dict:
        ctx = minimal_context(figures=[spec_figure("two-panels", "Two panels.", TWO_PANEL_SPEC)])
        ctx["sections"][0]["blocks"].append({"kind": "figure", "name": "two-panels"})
        return ctx

    pdfs = []
    for cache, steps in (("a", [{"html", "pdf"}, {"html", "pdf"}]), ("b", [{"html"}, {"pdf"}])):
        monkeypatch.setenv("FTVIB_CACHE_DIR", str(tmp_path / cache))
        monkeypatch.setattr(figcache, "_MEMORY", {})
        for i, formats in enumerate(steps):
            out = tmp_path / f"{cache}{i}"
            write_report(out, context(), formats)
            if "pdf" in formats:
                pdfs.append((out / "report.pdf").read_bytes())
    assert len(pdfs) == 3
    assert pdfs[0] == pdfs[1] == pdfs[2]
