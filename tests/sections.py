"""Two test beams and two section families, computed from their dimensions by the package.

The properties come from :mod:`ftvib.crosssection` (Vlasov's thin-walled centre-line
theory, validated against textbook closed forms and finite elements in
``tests/validation/test_crosssection.py``); the dimensions here are centre-line ones as in
the textbooks (``h`` between flange centre lines).  Axes are the paper's (Fig. 1): ``z``
vertical (upward) and the symmetry axis, ``y`` horizontal; ``Jz`` is the second moment for
lateral bending, ``Jy`` for vertical bending; ``zM`` is the height of the shear centre
above the centroid.  The channel is used web horizontal with both flanges pointing down
(a U-girder), so that its symmetry axis is vertical as the paper's model requires.
``ThetaM = rho (Jy + Jz)``: the polar mass moment per unit length about the centroid S,
the axis of the rotary inertia in :mod:`ftvib.derivation.energy`.
"""

from __future__ import annotations

from ftvib.crosssection import section_input, shapes
from ftvib.model.beam import Beam

#: The ``[beam]`` table of an input file with a ``[section]``: span and steel.
BEAM_TOML = '[beam]\nspan = "30 m"\nE = "210 GPa"\nG = "81 GPa"\n'

#: The plate girder of the input-file documentation (``ftvib.input.section``): dimensions.
GIRDER_DIMENSIONS = {
    "shape": "I",
    "depth": "1860 mm",
    "top_width": "400 mm",
    "top_thickness": "25 mm",
    "bottom_width": "700 mm",
    "bottom_thickness": "35 mm",
    "web_thickness": "14 mm",
}

#: That girder as a ``[section]`` table.
GIRDER_TOML = "[section]\n" + "".join(f'{k} = "{v}"\n' for k, v in GIRDER_DIMENSIONS.items())

#: Steel: E, G (Pa) and density (kg/m^3).
E_STEEL = 210e9
G_STEEL = 81e9
RHO_STEEL = 7850.0


def _beam(span: float, shape: str, plates: list) -> Beam:
    fields = section_input(shape, plates, density=RHO_STEEL).fields()
    return Beam(span=span, E=E_STEEL, G=G_STEEL, **fields)


def monosymmetric_i(
    span: float, b1: float, t1: float, b2: float, t2: float, h: float, tw: float
) -> Beam:
    """A monosymmetric I-girder: top flange ``b1 x t1``, bottom flange ``b2 x t2``, web of
    depth ``h`` between flange centre lines and thickness ``tw`` (all in m)."""
    plates = shapes.i_girder(h + (t1 + t2) / 2, b1, t1, b2, t2, tw)
    return _beam(span, "I", plates)


def channel(span: float, b: float, tf: float, h: float, tw: float) -> Beam:
    """A channel used web horizontal (U-girder): web ``h`` between flange centre lines and
    thickness ``tw``, two flanges of width ``b`` (from the web centre line) and thickness
    ``tf`` (all in m)."""
    plates = shapes.channel(b + tw / 2, h + tf, tw, tf, opening="down")
    return _beam(span, "channel", plates)


def plate_girder() -> Beam:
    """Monosymmetric plate girder, 30 m span: top flange 400 x 25 mm, bottom flange
    700 x 35 mm, web 1800 x 14 mm (depth between flange centre lines)."""
    return monosymmetric_i(30.0, 0.400, 0.025, 0.700, 0.035, 1.800, 0.014)


def u_girder() -> Beam:
    """Channel used as a U-girder, 20 m span: web 1200 x 16 mm, flanges 500 x 20 mm."""
    return channel(20.0, 0.500, 0.020, 1.200, 0.016)
