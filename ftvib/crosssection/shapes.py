"""Common monosymmetric girders built from plates, from the dimensions of a drawing.

Every shape is symmetric about the vertical axis ``y = 0``; ``z`` is upward from the
underside ``z = 0``.  Dimensions are those of the steel plates (overall depth and widths,
plate thicknesses, in m); the plates' centre lines meet at the junctions (the centre-line
model of :mod:`ftvib.crosssection.plates`).

* :func:`i_girder`: I-girder with unequal flanges (a plate girder);
* :func:`tee`: T-section, flange on top or at the bottom;
* :func:`channel`: channel with its web horizontal, legs pointing down (a deck on two
  girders) or up (a trough without top flanges);
* :func:`u_trough`: two vertical webs on a bottom flange, a top flange centred on each web.

No equation of the paper is implemented here: the plates feed
:func:`ftvib.crosssection.plates.thin_walled_properties`, whose ``Jy, Jz, Jd, CM, zM`` are
coefficients of the paper's Eqs. (4a-c) and (5a-c).  :mod:`ftvib.crosssection.closed_form`
holds the textbook formulas of the first three, used to validate the general plate
computation.
"""

from __future__ import annotations

from collections.abc import Callable

from ftvib.crosssection.geometry import Plate
from ftvib.model.errors import InputError

#: Each shape's dimensions (keyword arguments and ``[section]`` keys) and their meaning.
SHAPE_KEYS: dict[str, dict[str, str]] = {
    "I": {
        "depth": "overall depth, underside of the bottom flange to top of the top flange",
        "top_width": "width of the top flange",
        "top_thickness": "thickness of the top flange",
        "bottom_width": "width of the bottom flange",
        "bottom_thickness": "thickness of the bottom flange",
        "web_thickness": "thickness of the web",
    },
    "T": {
        "depth": "overall depth, flange face to web tip",
        "width": "width of the flange",
        "flange_thickness": "thickness of the flange",
        "web_thickness": "thickness of the web",
    },
    "channel": {
        "depth": "overall depth, web face to leg tips",
        "width": "overall width, outer face to outer face of the legs",
        "web_thickness": "thickness of the (horizontal) web",
        "flange_thickness": "thickness of the two (vertical) legs",
    },
    "U": {
        "depth": "overall depth, underside of the bottom flange to top of the top flanges",
        "width": "overall width of the bottom flange, outer faces of the webs",
        "bottom_thickness": "thickness of the bottom flange",
        "web_thickness": "thickness of the two webs",
        "top_width": "width of each top flange (centred on its web)",
        "top_thickness": "thickness of the top flanges",
    },
}

#: Choices of the shapes that have one: key, allowed values (the first is the default).
SHAPE_OPTIONS: dict[str, tuple[str, tuple[str, ...]]] = {
    "T": ("flange", ("top", "bottom")),
    "channel": ("opening", ("down", "up")),
}


def _positive(**values: float) -> None:
    for key, value in values.items():
        if not value > 0:
            raise InputError(f"section.{key}", "must be positive")


def _less(small: str, big: str, a: float, b: float, what: str) -> None:
    if not a < b:
        raise InputError(f"section.{small}", f"must be smaller than {big} ({what})")


def i_girder(
    depth: float,
    top_width: float,
    top_thickness: float,
    bottom_width: float,
    bottom_thickness: float,
    web_thickness: float,
) -> list[Plate]:
    """Plates of an I-girder with unequal flanges (dimensions in m)."""
    _positive(
        depth=depth,
        top_width=top_width,
        top_thickness=top_thickness,
        bottom_width=bottom_width,
        bottom_thickness=bottom_thickness,
        web_thickness=web_thickness,
    )
    _less(
        "top_thickness",
        "depth - bottom_thickness",
        top_thickness,
        depth - bottom_thickness,
        "the web needs a height",
    )
    _less(
        "web_thickness",
        "top_width",
        web_thickness,
        top_width,
        "the flange must be wider than the web",
    )
    _less(
        "web_thickness",
        "bottom_width",
        web_thickness,
        bottom_width,
        "the flange must be wider than the web",
    )
    zb, zt = bottom_thickness / 2, depth - top_thickness / 2
    return [
        Plate((-top_width / 2, zt), (top_width / 2, zt), top_thickness),
        Plate((0.0, zb), (0.0, zt), web_thickness),
        Plate((-bottom_width / 2, zb), (bottom_width / 2, zb), bottom_thickness),
    ]


def tee(
    depth: float,
    width: float,
    flange_thickness: float,
    web_thickness: float,
    flange: str = "top",
) -> list[Plate]:
    """Plates of a T-section; ``flange = "top"`` (a T) or ``"bottom"`` (an inverted T)."""
    _positive(
        depth=depth, width=width, flange_thickness=flange_thickness, web_thickness=web_thickness
    )
    _less("flange_thickness", "depth", flange_thickness, depth, "the web needs a height")
    _less("web_thickness", "width", web_thickness, width, "the flange must be wider than the web")
    if flange == "top":
        zf, tip = depth - flange_thickness / 2, 0.0
    elif flange == "bottom":
        zf, tip = flange_thickness / 2, depth
    else:
        raise InputError("section.flange", f'must be "top" or "bottom", not {flange!r}')
    return [
        Plate((-width / 2, zf), (width / 2, zf), flange_thickness),
        Plate((0.0, zf), (0.0, tip), web_thickness),
    ]


def channel(
    depth: float,
    width: float,
    web_thickness: float,
    flange_thickness: float,
    opening: str = "down",
) -> list[Plate]:
    """Plates of a channel with a horizontal web; legs pointing ``"down"`` or ``"up"``."""
    _positive(
        depth=depth, width=width, web_thickness=web_thickness, flange_thickness=flange_thickness
    )
    _less("web_thickness", "depth", web_thickness, depth, "the legs need a height")
    _less("flange_thickness", "width / 2", flange_thickness, width / 2, "the web needs a width")
    yl = (width - flange_thickness) / 2
    if opening == "down":
        zw, tip = depth - web_thickness / 2, 0.0
    elif opening == "up":
        zw, tip = web_thickness / 2, depth
    else:
        raise InputError("section.opening", f'must be "down" or "up", not {opening!r}')
    return [
        Plate((-yl, tip), (-yl, zw), flange_thickness),
        Plate((-yl, zw), (yl, zw), web_thickness),
        Plate((yl, zw), (yl, tip), flange_thickness),
    ]


def u_trough(
    depth: float,
    width: float,
    bottom_thickness: float,
    web_thickness: float,
    top_width: float,
    top_thickness: float,
) -> list[Plate]:
    """Plates of a U-trough girder: bottom flange, two vertical webs, two top flanges."""
    _positive(
        depth=depth,
        width=width,
        bottom_thickness=bottom_thickness,
        web_thickness=web_thickness,
        top_width=top_width,
        top_thickness=top_thickness,
    )
    _less(
        "top_thickness",
        "depth - bottom_thickness",
        top_thickness,
        depth - bottom_thickness,
        "the webs need a height",
    )
    _less("web_thickness", "width / 2", web_thickness, width / 2, "the bottom flange needs a width")
    _less(
        "web_thickness",
        "top_width",
        web_thickness,
        top_width,
        "the flange must be wider than the web",
    )
    yw = (width - web_thickness) / 2
    zb, zt = bottom_thickness / 2, depth - top_thickness / 2
    if top_width / 2 >= yw:
        raise InputError("section.top_width", "the two top flanges overlap; make them narrower")
    plates = [Plate((-yw, zb), (yw, zb), bottom_thickness)]
    for side in (-1.0, 1.0):
        y = side * yw
        plates.append(Plate((y, zb), (y, zt), web_thickness))
        plates.append(Plate((y - top_width / 2, zt), (y + top_width / 2, zt), top_thickness))
    return plates


#: The shape constructors by ``[section] shape`` name.
BUILDERS: dict[str, Callable[..., list[Plate]]] = {
    "I": i_girder,
    "T": tee,
    "channel": channel,
    "U": u_trough,
}
