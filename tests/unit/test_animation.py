"""Animations of the cross-section (ftvib.reports.animation): GIF files, drawn geometry, report.

Coverage:

* the GIF: frame count, frame time, endless loop, pixel size as recorded, under 1 MB with
  the default frames, the same bytes on a second run;
* the drawn geometry of a frame, read back from the figure's artists: the moved outline is
  the rest outline turned and shifted as one rigid body; its lateral shift per rotation is
  the mode's ``Z/Psi`` of ``ftvib.frequencies`` (the coupling the animation exists to show);
  the sign convention of ``derivation/energy.py`` (``theta`` turns the ``+y`` side down, a
  point at height ``h`` above S moves by ``v + h theta``); the passage's frames are the
  response's samples times one magnification, a 1-2-5 number;
* the outline: to scale from ``[section]`` (the plates' own outline), else the schematic with
  M at ``zM`` above S;
* the report: ``--animations`` in ``ftvib report --help``; the section and its GIFs in the
  HTML with the option and absent without it; the LaTeX unchanged but for the rebuild
  command; the context check refuses a malformed entry;
* the notebook API: ``ftvib.animate_mode`` / ``animate_passage``, bad options refused
  naming the field.
"""

from __future__ import annotations

import dataclasses
import io
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import ftvib
from ftvib.forced.response import moving_load_response
from ftvib.model.beam import MovingLoad
from ftvib.model.units import KP
from ftvib.reports import animation, normalize_context
from ftvib.reports.context import ContextError
from ftvib.reports.sample import sample_context
from ftvib.reports.sectionmotion import SectionPanel, rigid_motion, section_drawing
from tests.report_tools import SessionReport

ROOT = Path(__file__).resolve().parents[2]
SECTION_INPUT = ROOT / "examples" / "plate_girder_section.toml"
#: The brief's limit on one animation file.
MAX_BYTES = 1_000_000
#: Geometry read back from float artists: only rounding separates it from the formula.
GEOMETRY_RTOL = 1e-9


@pytest.fixture(scope="module")
def paper() -> ftvib.Beam:
    return ftvib.paper_beam()


@pytest.fixture(scope="module")
def passage(paper: ftvib.Beam):  # noqa: ANN201 - a Response
    # The paper's Fig. 11 case (P = 50000 kp, e = 2 m, 25 m/s) with 2 s of free vibration.
    return moving_load_response(
        paper, MovingLoad(P=50000 * KP, e=2.0, speed=25.0), modes=8, t_after_exit=2.0
    )


def frames_of(data: bytes) -> tuple[int, dict, tuple[int, int]]:
    im = Image.open(io.BytesIO(data))
    return im.n_frames, dict(im.info), im.size


def rigid_fit(rest: np.ndarray, moved: np.ndarray) -> tuple[float, np.ndarray, float]:
    """Best rigid motion rest -> moved: (clockwise angle, shift of the origin, worst residual)."""
    c0, c1 = rest.mean(axis=0), moved.mean(axis=0)
    a, b = rest - c0, moved - c1
    # Counter-clockwise angle from the 2-D Procrustes solution.
    ccw = math.atan2(np.sum(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]), np.sum(a * b))
    R = np.array([[math.cos(ccw), -math.sin(ccw)], [math.sin(ccw), math.cos(ccw)]])
    shift = c1 - R @ c0  # where the origin (S) goes
    residual = float(np.max(np.abs(rest @ R.T + shift - moved)))
    return -ccw, shift, residual


def drawn_pose(panel: SectionPanel) -> tuple[float, np.ndarray, float]:
    rest = np.concatenate(panel.drawing.plates)
    moved = np.concatenate(
        [p.get_xy()[: len(q)] for p, q in zip(panel.moved, panel.drawing.plates, strict=True)]
    )
    return rigid_fit(rest, moved)


# -- the GIF files ------------------------------------------------------------------------


def test_mode_gif_frames_loop_size_and_bytes(paper: ftvib.Beam) -> None:
    a = animation.animate_mode(paper)
    n, info, size = frames_of(a.data)
    assert n == a.frames == animation.MODE_FRAMES
    assert info["loop"] == 0  # forever
    assert info["duration"] == a.duration_ms == animation.MODE_FRAME_MS
    assert size == (a.width, a.height)
    assert len(a.data) < MAX_BYTES
    assert animation.animate_mode(paper).data == a.data  # deterministic
    assert math.isnan(a.magnification)
    assert "15%" in a.caption and "own periods" in a.caption


def test_passage_gif_frames_loop_size_and_bytes(paper: ftvib.Beam, passage) -> None:  # noqa: ANN001
    a = animation.animate_passage(passage)
    n, info, size = frames_of(a.data)
    assert n == a.frames == animation.PASSAGE_FRAMES
    assert info["loop"] == 0 and info["duration"] == animation.PASSAGE_FRAME_MS
    assert size == (a.width, a.height)
    assert len(a.data) < MAX_BYTES
    assert animation.animate_passage(passage).data == a.data
    assert f"drawn {a.magnification:g} times larger" in a.caption


def test_frame_count_follows_the_option(paper: ftvib.Beam) -> None:
    a = animation.animate_mode(paper, frames=5, duration_ms=200)
    n, info, _ = frames_of(a.data)
    assert (n, info["duration"]) == (5, 200)


# -- the drawn geometry -------------------------------------------------------------------


@pytest.mark.parametrize("j", [0, 3, 11])
def test_mode_frame_turns_by_the_modes_ratio(paper: ftvib.Beam, j: int) -> None:
    """Each panel's outline is a rigid motion whose v / theta is the mode's Z / Psi."""
    scene = animation.mode_scene(paper)
    scene.scene.update(j)
    table = ftvib.frequencies(paper, count=10).coupled
    for panel, mode in zip(scene.panels, scene.modes, strict=True):
        expected = next(c for c in table if c.n == 1 and c.branch == mode.branch)
        theta, S, residual = drawn_pose(panel)
        assert residual < 1e-12 * paper.span  # rigid: the plates neither stretch nor bend
        assert theta != 0.0
        assert S[0] / theta == pytest.approx(expected.lateral_per_rotation, rel=GEOMETRY_RTOL)
        assert S[1] == pytest.approx(0.0, abs=1e-15)  # no vertical motion in a coupled mode
        # The drawn S marker is where the outline's S went.
        assert np.allclose(np.ravel(panel.S.get_data()), S, rtol=0, atol=1e-12)
        # M, at zM above S, moves sideways by v + zM sin(theta) (v + zM theta to first order).
        mx = float(np.ravel(panel.M.get_data()[0])[0])
        assert mx == pytest.approx(S[0] + paper.zM * math.sin(theta), rel=GEOMETRY_RTOL)


def test_mode_pair_is_the_n1_pair_and_coupling_shows(paper: ftvib.Beam) -> None:
    low, high = animation.mode_pair(paper)
    assert low.omega < high.omega
    assert {low.branch, high.branch} == {"lateral", "torsional"}
    # Both turn and shift (zM != 0 couples them), with opposite signs of Z/Psi: the two
    # modes of a pair are orthogonal in m Z Z' + ThetaM Psi Psi' (Eq. 15).
    assert low.Z and low.Psi and high.Z and high.Psi
    orth = paper.m * low.Z * high.Z + paper.ThetaM * low.Psi * high.Psi
    assert abs(orth) < 1e-9 * (paper.m + paper.ThetaM)


def test_uncoupled_section_only_turns_in_the_torsional_mode() -> None:
    """Limit zM = 0: the torsional mode turns about S (no shift), the lateral one only shifts."""
    paper = ftvib.paper_beam()
    exact = {k: v for k, v in paper.exact.items() if k != "zM"}
    beam = dataclasses.replace(paper, zM=0.0, exact=exact)
    scene = animation.mode_scene(beam, frames=4)
    scene.scene.update(0)
    for panel, mode in zip(scene.panels, scene.modes, strict=True):
        theta, S, _ = drawn_pose(panel)
        if mode.branch == "torsional":
            assert abs(S[0]) < 1e-12 and theta != 0.0
        else:
            assert abs(theta) < 1e-12 and S[0] != 0.0


def test_rigid_motion_follows_the_energy_convention() -> None:
    """theta turns the +y side down; a point at height h above S moves by v + h theta."""
    h, theta, v, w = 2.0, 1e-6, 0.3, 0.1
    top = rigid_motion(np.array([0.0, h]), v, w, theta)
    side = rigid_motion(np.array([1.0, 0.0]), v, w, theta)
    assert top[0] == pytest.approx(v + h * theta, rel=1e-12)
    assert side[1] < -w  # the +y side goes down (w is downward, z upward)


def test_passage_frames_are_the_response_magnified(passage) -> None:  # noqa: ANN001
    scene = animation.passage_scene(passage)
    k = scene.magnification
    mantissa = k / 10 ** math.floor(math.log10(k))
    assert min(abs(mantissa - f) for f in (1, 2, 5)) < 1e-9
    t = passage.t[scene.samples]
    assert t[0] == passage.t[0] and t[-1] == passage.t[-1]
    assert np.all(np.diff(t) > 0)
    for j in (7, 40, scene.scene.frames - 1):
        scene.scene.update(j)
        s = scene.samples[j]
        theta, S, residual = drawn_pose(scene.panel)
        assert residual < 1e-9
        assert theta == pytest.approx(k * passage.theta[s], rel=GEOMETRY_RTOL)
        assert S[0] == pytest.approx(k * passage.v[s], rel=GEOMETRY_RTOL)
        assert S[1] == pytest.approx(-k * passage.w[s], rel=GEOMETRY_RTOL)  # w is downward
    # The magnification is the largest 1-2-5 number keeping the drawing within REACH.
    pts = scene.drawing.points
    idx = scene.samples
    disp = animation.linear_reach(pts, passage.v[idx], passage.w[idx], passage.theta[idx])
    assert k * disp <= animation.REACH * scene.drawing.size
    assert 2.5 * k * disp > animation.REACH * scene.drawing.size


def test_outline_to_scale_from_section_else_schematic(paper: ftvib.Beam) -> None:
    config = ftvib.load_config(SECTION_INPUT)
    drawing = section_drawing(config.beam, config.section)
    p = config.section.props
    assert drawing.to_scale
    assert drawing.M == pytest.approx((p.yM - p.yS, p.zM))
    outline = np.concatenate(p.outline()) - [p.yS, p.zS]
    assert np.allclose(drawing.points, outline)
    schematic = section_drawing(paper)
    assert not schematic.to_scale
    assert schematic.M == (0.0, paper.zM)
    pts = schematic.points
    assert pts[:, 1].min() < 0.0 < paper.zM < pts[:, 1].max()  # S and M inside its depth


# -- the report ---------------------------------------------------------------------------


def test_report_help_names_the_option() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "ftvib.cli.main", "report", "--help"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    assert "--animations" in out


def test_context_with_and_without_animations() -> None:
    from ftvib.reports import render_html

    plain = render_html(sample_context())
    assert "sec-animations" not in plain and "image/gif" not in plain
    a = animation.animate_mode(ftvib.paper_beam(), frames=3)
    entry = {
        "title": "Animations",
        "intro": "x < y",
        "items": [{"uri": a.data_uri(), "caption": a.caption, "width": 5, "height": 4}],
    }
    page = render_html({**sample_context(), "animations": entry})
    assert '<section id="sec-animations">' in page
    assert f'<img src="{a.data_uri()}" width="5" height="4"' in page
    assert "x &lt; y" in page  # plain text, escaped
    bad = {**entry, "items": [{**entry["items"][0], "uri": "javascript:alert(1)"}]}
    with pytest.raises(ContextError, match=r"animations.items\[0\].uri"):
        normalize_context({**sample_context(), "animations": bad})


@pytest.mark.xdist_group("paper_report")  # one worker builds the session's report
def test_report_animations_only_with_the_option(
    tmp_path: Path, paper_report: SessionReport
) -> None:
    html = (paper_report.out / "report.html").read_text(encoding="utf-8")
    assert "sec-animations" not in html and "data:image/gif" not in html
    out = tmp_path / "report"
    from ftvib.reports.command import build_report as build

    build(None, str(out), ["html", "tex"], None, None, True)
    with_anim = (out / "report.html").read_text(encoding="utf-8")
    assert with_anim.count('<img src="data:image/gif;base64,') == 2
    assert "Animation 2." in with_anim and "ftvib report --animations" in with_anim
    tex = (out / "report.tex").read_text(encoding="utf-8")
    before = (paper_report.out / "report.tex").read_text(encoding="utf-8")
    # Only the rebuild command differs (TeX writes "--" as "-{}-{}").
    changed = [(a, b) for a, b in zip(tex.splitlines(), before.splitlines(), strict=True) if a != b]
    assert changed == [("ftvib\\ report\\ -{}-{}animations\\par", "ftvib\\ report\\par")]


# -- the notebook API ---------------------------------------------------------------------


def test_api_animations_and_their_checks() -> None:
    a = ftvib.animate_mode(frames=3)
    assert isinstance(a, ftvib.Animation)
    assert a.data_uri() in a._repr_html_()
    config = ftvib.load_config(SECTION_INPUT)
    p = ftvib.animate_passage(
        config, load="1500 kp", eccentricity="1 m", speed="20 m/s", modes=4, frames=6
    )
    assert p.frames == 6 and "to scale" in p.caption
    with pytest.raises(ftvib.InputError, match="frames"):
        ftvib.animate_mode(frames=1)
    with pytest.raises(ftvib.InputError, match="duration_ms"):
        ftvib.animate_mode(duration_ms=1.5)  # type: ignore[arg-type]
    with pytest.raises(ftvib.InputError, match="--speed"):
        ftvib.animate_passage(load="1500 kp", eccentricity="1 m", speed="-2 m/s")
