"""The report of a beam with ``[supports]`` (:mod:`ftvib.reports.content.supports`).

Coverage: one report of a three-span girder (``examples/three_span_bridge.toml`` with a
hostile title), built once for the module: the support sections appear and the sine-mode
sections are left out with their reasons; each end and pier prints its kinematic and
derived natural conditions; the frequency tables carry the Wittrick-Williams certificate
``J(lo) = k - 1``, ``J(hi) = k`` for every rank; the finite-element check agrees and converges
at order 4; the exact modes are drawn, orthogonal and match the FE modes; the moving-load
section has its influence lines, passages, sweep and an agreeing FE integration; input text
is escaped in HTML and LaTeX.  Without ``[supports]`` the plan is the
paper's (its outputs are compared byte for byte by ``tests/behaviour/record.py``).  The
``[report] at`` key is checked as input.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from report_tools import SessionReport, build_report

from ftvib.input.config import parse_config
from ftvib.model.errors import InputError
from ftvib.reports.content import (
    OPTIONAL_SECTIONS,
    active_sections,
    requested_sections,
    supports,
)
from ftvib.reports.content.supports import modes
from ftvib.reports.texttools import plain_text, tex_escape

pytestmark = pytest.mark.xdist_group("supports_report")

EXAMPLE = Path(__file__).parents[2] / "examples" / "three_span_bridge.toml"
PAPER = Path(__file__).parents[2].joinpath("ftvib", "data", "paper_bridge.toml").read_text()
#: Markup of HTML, LaTeX and the report's inline math, which must all come out as text.
HOSTILE = r"Girder <b>&amp; $\alpha$ {\bf 50} % #_^~ \\end{document}"


@pytest.fixture(scope="module")
def report(tmp_path_factory: pytest.TempPathFactory, ftvib_cache_dir: Path) -> SessionReport:
    """The report of the three-span example with a hostile title: HTML, TeX (and the PDF)."""
    from ftvib.reports import latex_available

    text = EXAMPLE.read_text().replace(
        'title = "A three-span', "title = '''" + HOSTILE + "'''\n# was: \"A three-span"
    )
    path = tmp_path_factory.mktemp("supports-report") / "three <span> & $x$.toml"
    path.write_text(text)
    out = path.parent / "report"
    return build_report(out, path, ["html", "tex"] + (["pdf"] if latex_available() else []))


def _section(report: SessionReport, ident: str) -> dict:
    (sec,) = [s for s in report.context["sections"] if s["id"] == ident]
    return sec


def _tables(sec: dict) -> list[dict]:
    return [b for b in sec["blocks"] if b["kind"] == "table"]


def test_sections_of_the_supports_report(report: SessionReport) -> None:
    ids = [s["id"] for s in report.context["sections"]]
    assert ids == ["inputs", "derivation", "supports", "exact", "fecheck", "modes", "moving"]
    assert not report.failures
    assert report.context["title"] == HOSTILE
    text = " ".join(
        plain_text(b["text"])
        for b in _section(report, "supports")["blocks"]
        if b["kind"] == "paragraph"
    )
    for name, reason in supports.OMITTED.items():
        if name in OPTIONAL_SECTIONS:
            assert plain_text(reason) not in text  # no such table in the input
        else:
            assert plain_text(reason) in text
    assert (report.out / "report.html").is_file() and (report.out / "report.tex").is_file()


def test_each_support_prints_kinematic_and_natural_conditions(report: SessionReport) -> None:
    sec = _section(report, "supports")
    equations = [b["latex"] for b in sec["blocks"] if b["kind"] == "equation"]
    # two forks: each w = v = theta = 0 and three natural conditions (moments, bimoment)
    assert sum(eq == r"w = v = \vartheta = 0" for eq in equations) == 2
    for force in ("F_{w'} = ", "F_{v'} = ", "F_{\\vartheta'} = "):
        assert sum(eq.startswith(force) and eq.endswith("= 0") for eq in equations) == 2
    # the torque about S has its Saint-Venant and warping parts, from the energy
    (forces,) = [eq for eq in equations if eq.startswith(r"\begin{aligned}")]
    assert "G J_{d}" in forces and "C_{M}" in forces
    assert any("[\\![ F_{\\vartheta'} ]\\!]" in eq for eq in equations)  # the piers
    supports_rows = _tables(sec)[0]["rows"]
    assert [plain_text(r[0]) for r in supports_rows] == [
        "left end",
        "pier 1",
        "pier 2",
        "right end",
    ]


def test_frequency_tables_carry_the_certified_count(report: SessionReport) -> None:
    tables = _tables(_section(report, "exact"))
    structure, vertical, coupled = tables
    assert [len(t["rows"]) for t in (vertical, coupled)] == [6, 8]
    for table in (vertical, coupled):
        for k, row in enumerate(table["rows"], 1):
            rank, omega, _f, lo, hi, j_lo, j_hi = row
            assert rank == k and (j_lo, j_hi) == (k - 1, k)
            assert lo < float(plain_text(omega)) <= hi
    # the piers restrain w (vertical block) and v, theta (coupled block) at 40 m and 90 m
    restrained = [plain_text(r[3]) for r in structure["rows"]]
    assert "40 m" in restrained[0] and "90 m" in restrained[1]
    html = (report.out / "report.html").read_text()
    assert "Wittrick-Williams" in html


def test_fe_check_agrees_and_converges(report: SessionReport) -> None:
    sec = _section(report, "fecheck")
    paragraphs = [plain_text(b["text"]) for b in sec["blocks"] if b["kind"] == "paragraph"]
    assert "confirmed independently" in paragraphs[-1]
    fe = report.data._memo[next(k for k in report.data._memo if k.startswith("finite-element"))]
    exact = report.data._memo[
        next(k for k in report.data._memo if k.startswith("exact frequencies"))
    ]
    for block in ("vertical", "coupled"):
        for k, f in enumerate(exact[block]):
            coarse, fine = (float(getattr(fe[n], block)[k]) for n in (16, 32))
            # Hermite cubics: from above, within 1e-4 on 32 elements a span (the eighth mode
            # has four elements per half-wave: about 1e-5)
            assert fine >= f.omega * (1 - 1e-9) and (fine - f.omega) / f.omega < 1e-4
            d_coarse, d_fine = coarse - f.omega, fine - f.omega
            if d_fine > 1e-6 * f.omega:  # above the eigensolver's rounding
                assert math.log2(d_coarse / d_fine) == pytest.approx(4.0, abs=0.3)


def test_modes_are_drawn_and_orthogonal(report: SessionReport) -> None:
    sec = _section(report, "modes")
    names = [b["name"] for b in sec["blocks"] if b["kind"] == "figure"]
    assert names == ["supports-modes-vertical", "supports-modes-coupled"]
    at_table, mass_table = _tables(sec)
    assert "65 m" in plain_text(at_table["caption"])  # the input's [report] at
    mass = [row[1:] for row in mass_table["rows"]]
    for i, row in enumerate(mass):
        for j, value in enumerate(row):
            # unit modal mass and orthogonality; Gauss-Legendre quadrature of exact modes
            # (the modes' own test measures 1e-15..2e-12)
            assert value == pytest.approx(float(i == j), abs=1e-10)
    # spans 40-50-40 on forks are symmetric about x = 65 m: the vertical modes alternate
    # symmetric (1, 3) and antisymmetric (2, 4: zero there, printed as 0)
    (first,) = [r for r in at_table["rows"] if r[0] == "vertical" and r[1] == 1]
    assert first[3] != 0.0
    assert all(r[3] == 0.0 for r in at_table["rows"] if r[0] == "vertical" and r[1] in (2, 4))
    # FE modes (64 Hermite cubics a span) against the exact ones: h^4-small (measured 3e-7)
    exact = report.data._memo[next(k for k in report.data._memo if k.startswith("exact modes"))]
    shapes = modes.fe_shape_differences(report.data, exact)
    assert max(max(d) for d in shapes.values()) < 1e-5


def test_moving_load_at_the_point_of_interest(report: SessionReport) -> None:
    sec = _section(report, "moving")
    names = [b["name"] for b in sec["blocks"] if b["kind"] == "figure"]
    assert names == ["supports-influence", "supports-speed-sweep"]
    (passages,) = _tables(sec)
    assert [row[0] for row in passages["rows"]] == [10.0, 20.0, 30.0, 40.0]
    paragraphs = [plain_text(b["text"]) for b in sec["blocks"] if b["kind"] == "paragraph"]
    # FE Newmark (130 elements, 8000 steps) against 16 + 32 exact modes: within 0.1 % of
    # each peak (measured 0.07 %; the modes' own test: 0.1 %)
    assert "that agree with the modal solution" in paragraphs[-1]


def test_input_text_is_escaped(report: SessionReport) -> None:
    html = (report.out / "report.html").read_text()
    assert "<b>&amp;" not in html and "&lt;b&gt;&amp;amp;" in html
    assert "three &lt;span&gt; &amp; $x$.toml" in html
    tex = (report.out / "report.tex").read_text()
    assert tex_escape(HOSTILE) in tex and HOSTILE not in tex
    if "pdf" in report.formats:
        assert (report.out / "report.pdf").stat().st_size > 10_000


def test_without_supports_the_plan_is_the_papers() -> None:
    paper = parse_config(PAPER, "paper.toml")
    names = active_sections(paper)
    assert names == tuple(n for n in requested_sections(paper) if n not in supports.SECTIONS)
    assert {"free", "forced", "audit"} <= set(names)
    forks = parse_config(PAPER + '\n[supports]\nleft = "fork"\n', "forks.toml")
    assert active_sections(forks) == names  # the paper's own supports: the paper's report


def test_the_model_section_is_left_out_on_other_supports() -> None:
    """With [model] the paper's supports keep the Model section; other supports omit it."""
    model = '\n[model]\nmass_centre = "0.2 m"\n'
    forks = parse_config(PAPER + model, "forks.toml")
    assert "model" in active_sections(forks)
    clamped = parse_config(PAPER + model + '\n[supports]\nleft = "clamped"\n', "clamped.toml")
    assert "model" in requested_sections(clamped)
    assert "model" not in active_sections(clamped) and "model" in supports.OMITTED


@pytest.mark.parametrize(
    ("supports_table", "at", "words"),
    [
        ("", '"25 m"', "with [supports]"),
        ('left = "clamped"', '"0 m"', "on the support"),
        ('spans = ["20 m", "30 m"]', '"20 m"', "on the support at 20 m"),
        ('left = "clamped"', '"51 m"', "from 0 m to 50 m"),
        ('left = "clamped"', "25", "no unit"),
        ('left = "clamped"', '"25 s"', "length"),
    ],
)
def test_report_at_is_checked(supports_table: str, at: str, words: str) -> None:
    text = PAPER.replace("[report]\n", f"[report]\nat = {at}\n")
    if supports_table:
        text += f"\n[supports]\n{supports_table}\n"
        if "spans" in supports_table:
            text = text.replace('span = "50 m"', "")
    with pytest.raises(InputError) as info:
        parse_config(text, "at.toml")
    assert info.value.field == "report.at" and words in str(info.value)


def test_report_at_on_a_free_end_is_accepted() -> None:
    text = PAPER.replace("[report]\n", '[report]\nat = "50 m"\n')
    text += '\n[supports]\nleft = "clamped"\nright = "free"\n'
    assert parse_config(text, "cantilever.toml").report_at == 50.0
