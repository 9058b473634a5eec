"""The notebook API's animations: the cross-section moving with a mode or as the load crosses.

:func:`animate_mode` and :func:`animate_passage` return a
:class:`~ftvib.reports.gif.Animation`: a looping GIF (``.data``, ``.save(path)``) that
Jupyter shows as an image (``_repr_html_``, or ``IPython.display.Image(data=a.data)``) and
that opens offline in any browser, without JavaScript.  The drawing is the report's
(:mod:`ftvib.reports.animation`); the response is computed by :func:`ftvib.api.compute.response`,
so a bad value raises the command's :class:`~ftvib.model.errors.InputError`.  The outline
is to scale when the beam comes with a ``[section]`` table (an input file read by
:func:`ftvib.load_config`), a schematic I-section otherwise.  No equation is implemented here.
"""

from __future__ import annotations

from ftvib.api.beams import as_config
from ftvib.api.compute import BeamLike, response
from ftvib.input.supports import require_paper_supports
from ftvib.reports import animation
from ftvib.reports.gif import Animation

#: Free vibration shown after the load left, by default.
AFTER_EXIT = "2 s"


def animate_mode(
    beam: BeamLike = None,
    *,
    frames: int = animation.MODE_FRAMES,
    duration_ms: int = animation.MODE_FRAME_MS,
) -> Animation:
    """Animate the coupled lateral-torsional mode pair of ``n = 1`` (Eq. 14 with sine modes).

    Both modes are drawn side by side at midspan, each over one of its own periods; the
    section translates with ``v`` (its centroid S) and rotates with ``theta`` as a rigid
    body, so that its shear centre M moves by ``v + zM theta``.

    Parameters
    ----------
    beam : Beam or Config, optional
        The beam (default: the paper's bridge); a :class:`Config` with ``[section]`` is
        drawn to scale.
    frames : int
        Frames per period.
    duration_ms : int
        Display time of each frame in milliseconds.

    Returns
    -------
    Animation
        The GIF with its caption (which states how the amplitude was chosen).

    Raises
    ------
    InputError
        Naming ``frames`` or ``duration_ms`` for a bad value.
    """
    config = as_config(beam)
    require_paper_supports(config.supports, "the notebook API")
    return animation.animate_mode(
        config.beam, config.section, frames=frames, duration_ms=duration_ms
    )


def animate_passage(
    beam: BeamLike = None,
    *,
    load: str,
    eccentricity: str,
    speed: str,
    at: str | None = None,
    after_exit: str | None = AFTER_EXIT,
    modes: int | None = None,
    damping: float | str | None = None,
    frames: int = animation.PASSAGE_FRAMES,
    duration_ms: int = animation.PASSAGE_FRAME_MS,
) -> Animation:
    """Animate the section at ``at`` as the load crosses and after it left (Eqs. 17-19).

    The response is :func:`ftvib.response` with the same arguments; the frames are samples
    of its history, evenly spaced in time, the motion magnified by the factor the caption
    states.  The histories of ``w``, ``v`` and ``theta`` are traced beside the section and
    the load's position is shown on an elevation strip.

    Parameters
    ----------
    beam : Beam or Config, optional
        The beam (default: the paper's bridge); a :class:`Config` with ``[section]`` is
        drawn to scale.
    load, eccentricity, speed : str
        The force, its eccentricity and its speed, e.g. ``"50000 kp"``, ``"2 m"``, ``"25 m/s"``.
    at : str, optional
        The section (default midspan).
    after_exit : str, optional
        Free vibration shown after the load left (default ``"2 s"``; ``None`` for none).
    modes : int, optional
        Half-wave numbers of the modal series (default that of ``ftvib response``).
    damping : float or str, optional
        As for :func:`ftvib.response`.
    frames : int
        Number of frames.
    duration_ms : int
        Display time of each frame in milliseconds.

    Returns
    -------
    Animation
        The GIF, its caption and the magnification of the drawn motion.

    Raises
    ------
    InputError
        Naming the option (``--speed``, ``frames``, ...) for a bad value.
    """
    config = as_config(beam)
    result = response(
        config,
        load=load,
        eccentricity=eccentricity,
        speed=speed,
        at=at,
        after_exit=after_exit,
        modes=modes,
        damping=damping,
    )
    return animation.animate_passage(
        result.response, config.section, frames=frames, duration_ms=duration_ms
    )
