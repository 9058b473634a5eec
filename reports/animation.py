"""Animations of the cross-section: the coupled mode pair of ``n = 1`` and a passage of the load.

No equation of the paper is implemented here: the mode shapes are those of
:func:`ftvib.free.sine_modes.coupled_modes` (Eq. 11 and Eq. 14 with sine modes, at midspan
where ``sin(pi x / l) = 1``), the passage is a :class:`ftvib.forced.response.Response`
(Eqs. 17-19, the history at its section); this module draws them with
:mod:`ftvib.reports.sectionmotion` (the section as a rigid body) and writes them as looping
GIFs with :mod:`ftvib.reports.gif`.

* :func:`animate_mode`: both modes of ``n = 1`` side by side, each over one of its own
  periods, so that the pair loops together.  A free mode has no amplitude of its own: each
  is drawn with its largest displacement :data:`REACH` of the section's size.
* :func:`animate_passage`: the section at the response's point moving with ``w, v, theta``
  as the load crosses and in the free phase after it left, magnified by one factor
  (1, 2 or 5 times a power of ten: the largest drawn displacement about :data:`REACH` of
  the section's size), the three histories traced beside it and the load's position on an
  elevation strip below.  Frames are samples of the response's own history, evenly spaced
  in time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import matplotlib
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ftvib.crosssection import SectionInput
from ftvib.forced.response import Response
from ftvib.free.sine_modes import coupled_modes
from ftvib.model.beam import Beam
from ftvib.model.validate import check_int
from ftvib.reports.gif import Animation, Scene, animation
from ftvib.reports.sectionmotion import (
    MARK_COLOUR,
    MOVED_COLOUR,
    SectionDrawing,
    SectionPanel,
    limits,
    linear_reach,
    nice_factor,
    section_drawing,
)

#: Largest drawn displacement of the outline, as a fraction of the section's size.
REACH = 0.15
#: Frames of one period of a mode, and the display time of each (ms).
MODE_FRAMES = 32
MODE_FRAME_MS = 60
#: Frames of a passage with its free phase, and the display time of each (ms).
PASSAGE_FRAMES = 100
PASSAGE_FRAME_MS = 60
#: Largest number of frames and range of the display time of a frame (ms).
MAX_FRAMES = 400
DURATION_RANGE = (20, 2000)
#: Pixels per inch of the frames.
DPI = 80
#: Text and line style of the frames (fixed, so that the bytes do not follow the user's rc).
RC: dict[str, object] = {
    "font.family": "sans-serif",
    "font.sans-serif": ["DejaVu Sans"],
    "font.size": 8.0,
    "axes.titlesize": 8.0,
    "axes.labelsize": 7.0,
    "xtick.labelsize": 6.0,
    "ytick.labelsize": 6.0,
    "axes.linewidth": 0.6,
    "lines.linewidth": 1.0,
    "figure.facecolor": "white",
    "axes.unicode_minus": True,
    "axes.formatter.use_mathtext": False,
}
#: Display units of the histories: name -> (label, factor from SI).
HISTORY_UNITS = {"w": ("w [mm]", 1e3), "v": ("v [mm]", 1e3), "theta": ("θ [mrad]", 1e3)}


class ModeShape:
    """One coupled mode at midspan: ``v = Z q``, ``theta = Psi q`` (Eq. 14 with ``n = 1``).

    Parameters
    ----------
    branch : str
        ``"lateral"`` or ``"torsional"``.
    omega : float
        Circular frequency (rad/s).
    Z, Psi : float
        The mode vector (m, rad), ``Z^2 + Psi^2 = 1``.
    """

    def __init__(self, branch: str, omega: float, Z: float, Psi: float) -> None:
        self.branch, self.omega, self.Z, self.Psi = branch, omega, Z, Psi

    @property
    def ratio(self) -> float:
        """``Z / Psi`` (m/rad); infinite for a mode without rotation."""
        return self.Z / self.Psi if self.Psi else math.inf


def check_frames(frames: object, duration_ms: object) -> tuple[int, int]:
    """Validate a number of frames (2..:data:`MAX_FRAMES`) and a frame time in ms."""
    return (
        check_int(frames, "frames", 2, MAX_FRAMES),
        check_int(duration_ms, "duration_ms", *DURATION_RANGE),
    )


def mode_pair(beam: Beam) -> tuple[ModeShape, ModeShape]:
    """Return the two coupled modes of ``n = 1``, lower frequency first."""
    modes = coupled_modes(beam, 1)
    pair = sorted(
        (
            ModeShape(
                modes.branch(0, j),
                float(modes.omega[0, j]),
                float(modes.v_part[0, j]),
                float(modes.theta_part[0, j]),
            )
            for j in range(2)
        ),
        key=lambda m: m.omega,
    )
    return pair[0], pair[1]


def _figure(width: float, height: float) -> Figure:
    return Figure(figsize=(width, height), dpi=DPI)


def outline_note(drawing: SectionDrawing) -> str:
    """Say how the outline is drawn."""
    return (
        "section drawn to scale from its plates"
        if drawing.to_scale
        else "schematic I-section (not to scale), S and M at their distance zM"
    )


@dataclass
class ModeScene:
    """The scene of the ``n = 1`` mode pair (:func:`mode_scene`), with what it draws.

    Attributes
    ----------
    scene : Scene
        The figure and its frames.
    drawing : SectionDrawing
        The outline.
    modes : tuple of ModeShape
        The two modes, lower frequency first (left panel first).
    amplitudes : tuple of float
        The drawn amplitude ``a`` of each: frame ``j`` shows ``q = a cos(2 pi j / frames)``.
    panels : list of SectionPanel
        The two panels.
    """

    scene: Scene
    drawing: SectionDrawing
    modes: tuple[ModeShape, ModeShape]
    amplitudes: tuple[float, float]
    panels: list[SectionPanel]


def mode_scene(
    beam: Beam, section: SectionInput | None = None, frames: int = MODE_FRAMES
) -> ModeScene:
    """Return the scene of the ``n = 1`` mode pair: one panel per mode, each over its own period."""
    drawing = section_drawing(beam, section)
    modes = mode_pair(beam)
    pts = drawing.points
    amps = tuple(
        REACH * drawing.size / linear_reach(pts, np.array([m.Z]), np.zeros(1), np.array([m.Psi]))
        for m in modes
    )
    phases = np.cos(2 * np.pi * np.arange(frames) / frames)
    poses = [(a * m.Z, 0.0, a * m.Psi) for m, a in zip(modes, amps, strict=True)]
    box = limits(drawing, poses + [(-v, 0.0, -t) for v, _, t in poses])
    with matplotlib.rc_context(RC):  # type: ignore[arg-type]
        fig = _figure(6.4, 3.4)
        panels = []
        for i, (mode, amp) in enumerate(zip(modes, amps, strict=True)):
            ax = fig.add_axes((0.06 + 0.5 * i, 0.24, 0.41, 0.56))
            panels.append(SectionPanel(ax, drawing, box))
            h = -mode.ratio  # the point of the symmetry axis that does not move laterally
            if math.isfinite(h) and box[1][0] < h < box[1][1]:
                ax.plot([0.0], [h], "+", ms=8, mew=1.0, color="0.3", gid="C")
                ax.text(0.0, h, "   C", fontsize=7, color="0.3", va="center")
            ax.set_title(
                f"n = 1, {mode.branch} branch: ω = {mode.omega:.4g} rad/s, "
                f"T = {2 * math.pi / mode.omega:.3g} s\nZ/Ψ = {mode.ratio:.4g} m/rad, "
                f"drawn θ amplitude {math.degrees(amp * abs(mode.Psi)):.3g}°",
                fontsize=7,
            )
        fig.text(
            0.5,
            0.03,
            f"{outline_note(drawing)}; C: centre of rotation, at height −Z/Ψ above S",
            ha="center",
            fontsize=7,
        )
        clock = fig.text(0.5, 0.085, "", ha="center", fontsize=7)

    def update(j: int) -> None:
        for panel, mode, amp in zip(panels, modes, amps, strict=True):
            q = amp * float(phases[j])
            panel.pose(q * mode.Z, 0.0, q * mode.Psi)
        clock.set_text(f"t/T = {j / frames:.2f}  (each mode over one of its own periods)")

    moving = [clock, *(a for p in panels for a in p.artists)]
    return ModeScene(Scene(fig, update, frames, moving), drawing, modes, amps, panels)


def animate_mode(
    beam: Beam,
    section: SectionInput | None = None,
    *,
    frames: int = MODE_FRAMES,
    duration_ms: int = MODE_FRAME_MS,
) -> Animation:
    """Animate the coupled mode pair of ``n = 1`` at midspan as a looping GIF.

    Parameters
    ----------
    beam : Beam
        The beam.
    section : SectionInput, optional
        Its ``[section]`` (the outline to scale); default a schematic I-section.
    frames : int
        Frames per period.
    duration_ms : int
        Display time of each frame (ms).

    Returns
    -------
    Animation
        The GIF and its caption; ``magnification`` is NaN (a free mode has no amplitude).
    """
    frames, duration_ms = check_frames(frames, duration_ms)
    scene = mode_scene(beam, section, frames)
    low, high = scene.modes
    caption = (
        "The coupled lateral-torsional mode pair of n = 1 at midspan (Eq. 14 with sine modes): "
        f"omega = {low.omega:.4g} rad/s ({low.branch} branch, Z/Psi = {low.ratio:.4g} m/rad) "
        f"and {high.omega:.4g} rad/s ({high.branch} branch, Z/Psi = {high.ratio:.4g} m/rad), "
        "each over one of its own periods. A free mode has no amplitude of its own: each is "
        f"drawn with its largest displacement {REACH:.0%} of the section's size; "
        f"{outline_note(scene.drawing)}. C is the point of the symmetry axis that does not "
        "move sideways."
    )
    return animation(scene.scene, duration_ms, math.nan, caption)


def passage_frames(resp: Response, frames: int) -> np.ndarray:
    """Return the indices of ``frames`` samples of the history, evenly spaced in time."""
    t = resp.t
    targets = np.linspace(float(t[0]), float(t[-1]), frames)
    return np.unique(np.searchsorted(t, targets).clip(0, t.size - 1))


@dataclass
class PassageScene:
    """The scene of a passage (:func:`passage_scene`), with what it draws.

    Attributes
    ----------
    scene : Scene
        The figure and its frames.
    drawing : SectionDrawing
        The outline.
    magnification : float
        Drawn displacements and rotations over the computed ones.
    samples : ndarray of int
        The index into the response's history of each frame.
    panel : SectionPanel
        The section's panel.
    """

    scene: Scene
    drawing: SectionDrawing
    magnification: float
    samples: np.ndarray
    panel: SectionPanel


def passage_scene(
    resp: Response, section: SectionInput | None = None, frames: int = PASSAGE_FRAMES
) -> PassageScene:
    """Return the scene of a passage: the section, the three histories, the elevation strip."""
    beam = resp.beam
    drawing = section_drawing(beam, section)
    idx = passage_frames(resp, frames)
    w, v, th = resp.w[idx], resp.v[idx], resp.theta[idx]
    reach = linear_reach(drawing.points, v, w, th)
    k = nice_factor(REACH * drawing.size / reach) if reach > 0 else 1.0
    box = limits(drawing, [(k * a, k * b, k * c) for a, b, c in zip(v, w, th, strict=True)])
    t_exit = beam.span / resp.load.speed
    with matplotlib.rc_context(RC):  # type: ignore[arg-type]
        fig = _figure(6.4, 4.2)
        ax = fig.add_axes((0.03, 0.30, 0.42, 0.58))
        panel = SectionPanel(ax, drawing, box)
        ax.set_title(f"section at x = {resp.x:g} m, displacements and rotation ×{k:g}", fontsize=7)
        traces = []
        for i, (q, (label, f)) in enumerate(HISTORY_UNITS.items()):
            hx = fig.add_axes((0.58, 0.68 - 0.19 * i, 0.39, 0.16))
            hx.plot(resp.t, f * getattr(resp, q), color="0.8", lw=0.8)
            hx.axvline(t_exit, color="0.6", ls=":", lw=0.8)
            (line,) = hx.plot([], [], color=MOVED_COLOUR, lw=1.0)
            (dot,) = hx.plot([], [], "o", ms=3, color=MARK_COLOUR)
            hx.set_ylabel(label, labelpad=1)
            hx.tick_params(length=2, pad=1)
            if i < 2:
                hx.set_xticklabels([])
            traces.append((q, f, line, dot))
        hx.set_xlabel("t [s]", labelpad=1)
        strip = fig.add_axes((0.05, 0.06, 0.90, 0.12))
        _elevation(strip, beam.span, resp.x)
        (arrow,) = strip.plot([], [], "v", ms=7, color=MARK_COLOUR)
        clock = strip.text(0.5 * beam.span, 0.9, "", ha="center", fontsize=7)
        ld = resp.load
        fig.text(
            0.5,
            0.955,
            f"P = {ld.P / 1e3:.4g} kN, e = {ld.e:g} m, c = {ld.speed:g} m/s; {outline_note(drawing)}",
            ha="center",
            fontsize=7,
        )

    def update(j: int) -> None:
        s = int(idx[j])
        panel.pose(k * float(resp.v[s]), k * float(resp.w[s]), k * float(resp.theta[s]))
        for q, f, line, dot in traces:
            line.set_data(resp.t[: s + 1], f * getattr(resp, q)[: s + 1])
            dot.set_data([resp.t[s]], [f * getattr(resp, q)[s]])
        t, xl = float(resp.t[s]), float(resp.x_load[s])
        if xl <= beam.span:
            arrow.set_data([xl], [0.35])
            clock.set_text(f"t = {t:.2f} s, load at {xl:.1f} m")
        else:
            arrow.set_data([], [])
            clock.set_text(f"t = {t:.2f} s, free vibration (the load left at {t_exit:.2f} s)")

    moving = [*panel.artists, *(a for *_, line, dot in traces for a in (line, dot)), arrow, clock]
    return PassageScene(Scene(fig, update, int(idx.size), moving), drawing, k, idx, panel)


def _elevation(a: Axes, span: float, x: float) -> None:
    """Draw the span, its supports and the section of the response on the strip ``a``."""
    a.plot([0.0, span], [0.0, 0.0], color="0.2", lw=2.0)
    a.plot([0.0, span], [-0.25, -0.25], "^", ms=7, color="0.2")
    a.plot([x, x], [-0.35, 0.35], color=MOVED_COLOUR, lw=1.0)
    a.text(x, -0.8, f"x = {x:g} m", ha="center", fontsize=6, color=MOVED_COLOUR)
    a.set_xlim(-0.03 * span, 1.03 * span)
    a.set_ylim(-1.0, 1.2)
    a.set_axis_off()


def animate_passage(
    resp: Response,
    section: SectionInput | None = None,
    *,
    frames: int = PASSAGE_FRAMES,
    duration_ms: int = PASSAGE_FRAME_MS,
) -> Animation:
    """Animate the section of a response as the load crosses and after it left, as a GIF.

    Parameters
    ----------
    resp : Response
        The response history (:func:`ftvib.forced.response.moving_load_response`; give it
        ``t_after_exit`` to see the free phase).
    section : SectionInput, optional
        The beam's ``[section]`` (the outline to scale); default a schematic I-section.
    frames : int
        Number of frames, evenly spaced over the history.
    duration_ms : int
        Display time of each frame (ms).

    Returns
    -------
    Animation
        The GIF, its caption and the magnification of the drawn motion.
    """
    frames, duration_ms = check_frames(frames, duration_ms)
    scene = passage_scene(resp, section, frames)
    ld = resp.load
    real = float(resp.t[-1] - resp.t[0])
    shown = scene.scene.frames * duration_ms / 1000
    caption = (
        f"The section at x = {resp.x:g} m moving with w, v and theta (Eqs. 17-19) as the load "
        f"P = {ld.P:.6g} N with eccentricity e = {ld.e:g} m crosses at {ld.speed:g} m/s"
        + (f" and {resp.t_after_exit:g} s after it left" if resp.t_after_exit else "")
        + f"; displacements and rotation drawn {scene.magnification:g} times larger than "
        f"computed; {real:.3g} s shown in {shown:.3g} s; {outline_note(scene.drawing)}."
    )
    return animation(scene.scene, duration_ms, scene.magnification, caption)
