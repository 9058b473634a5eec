"""The report's animations (``ftvib report --animations``): the mode pair and a passage, as GIFs.

No equation of the paper is implemented here.  :func:`build` draws, for the input's beam
(its ``[section]`` to scale when given), the coupled mode pair of ``n = 1``
(:func:`ftvib.reports.animation.animate_mode`) and the midspan section under the paper's
heaviest load case, the one of its Fig. 11 (:data:`PASSAGE`: ``P = 50000 kp``,
``e = 2 m``, 25 m/s, Eqs. 17-19), followed by as long a free phase as the passage
(:func:`ftvib.reports.animation.animate_passage`), with the input's ``[damping]``.

The GIFs go into the HTML as ``data:`` URIs: the report stays one self-contained file,
as its figures are.  The LaTeX and PDF get nothing of them (a printed still of a moving
section says less than the report's figures); only the rebuild command of the appendix
names the option.
"""

from __future__ import annotations

from typing import Any

from ftvib.forced.response import moving_load_response
from ftvib.input.config import Config
from ftvib.model.beam import MovingLoad
from ftvib.model.units import KP
from ftvib.reports.animation import animate_mode, animate_passage
from ftvib.reports.gif import Animation

TITLE = "Animations"
#: The passage shown: the paper's Fig. 11 case, ``(P in kp, e in m, speed in m/s)``.
PASSAGE = (50000.0, 2.0, 25.0)
#: The command-line option that adds them.
OPTION = "--animations"


def item(anim: Animation) -> dict[str, Any]:
    """Return one animation as the report context's ``animations.items`` entry."""
    return {
        "uri": anim.data_uri(),
        "caption": anim.caption,
        "width": anim.width,
        "height": anim.height,
    }


def passage(config: Config) -> Animation:
    """Return the passage of :data:`PASSAGE` at midspan, then as long a free phase."""
    beam = config.beam
    P_kp, e, speed = PASSAGE
    resp = moving_load_response(
        beam,
        MovingLoad(P=P_kp * KP, e=e, speed=speed),
        t_after_exit=beam.span / speed,
        damping=config.damping,
    )
    return animate_passage(resp, config.section)


def build(config: Config) -> dict[str, Any]:
    """Return the context's ``animations`` entry: title, introduction and the two GIFs."""
    return {
        "title": TITLE,
        "intro": (
            "The cross-section drawn as a rigid body in its plane: its centroid S moves by "
            "(v, w), it turns by theta, and so its shear centre M moves sideways by "
            "v + zM theta. The animations loop; they are in the HTML report only."
        ),
        "items": [
            item(animate_mode(config.beam, config.section)),
            item(passage(config)),
        ],
    }
