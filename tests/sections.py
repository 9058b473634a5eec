"""Thin-walled section properties of two test beams, computed from their dimensions.

Centre-line (thin-walled) formulas; flange and web thicknesses small against widths, the
own second moments ``b t^3 / 12`` of plates about their long axis are neglected except
where stated.  References:

* [T] N.S. Trahair, *Flexural-Torsional Buckling of Structures*, E & FN Spon, 1993,
  Sec. 5.2 and Appendix (monosymmetric I-beam: shear centre at ``h Iz2 / (Iz1 + Iz2)``
  from the top flange, warping constant ``Iw = h^2 Iz1 Iz2 / (Iz1 + Iz2)``); also
  S. Kitipornchai and N.S. Trahair, "Buckling properties of monosymmetric I-beams",
  J. Struct. Div. ASCE 106 (1980) 941-957.
* [A] P.A. Seaburg and C.J. Carter, *Torsional Analysis of Structural Steel Members*,
  AISC Steel Design Guide 9, 1997, Appendix C (channel: shear centre
  ``e0 = 3 b^2 tf / (6 b tf + h tw)`` from the web centre line, warping constant
  ``Cw = tf b^3 h^2 / 12 * (3 b tf + 2 h tw) / (6 b tf + h tw)``).
* [TG] S.P. Timoshenko and J.M. Gere, *Theory of Elastic Stability*, 2nd ed., McGraw-Hill,
  1961, Sec. 5.2 (Saint-Venant constant of an open thin-walled section ``sum b t^3 / 3``).

Axes are the paper's (Fig. 1): ``z`` vertical and the symmetry axis, ``y`` horizontal;
``Jz`` is the second moment for lateral bending (about the vertical axis), ``Jy`` for
vertical bending.  The channel is used web horizontal with both flanges pointing down
(a U-girder), so that its symmetry axis is vertical as the paper's model requires.
``ThetaM = rho (Jy + Jz)``: the polar mass moment per unit length about the centroid S,
the axis of the rotary inertia in :mod:`ftvib.derivation.energy`.
"""

from __future__ import annotations

from ftvib.model import Beam

#: Steel: E, G (Pa) and density (kg/m^3).
E_STEEL = 210e9
G_STEEL = 81e9
RHO_STEEL = 7850.0


def monosymmetric_i(
    span: float, b1: float, t1: float, b2: float, t2: float, h: float, tw: float
) -> Beam:
    """A monosymmetric I-girder: top flange ``b1 x t1``, bottom flange ``b2 x t2``, web of
    depth ``h`` between flange centre lines and thickness ``tw`` (all in m)."""
    A1, A2, Aw = b1 * t1, b2 * t2, h * tw
    A = A1 + A2 + Aw
    z_c = (A2 * h + Aw * h / 2) / A  # centroid below the top-flange centre line
    Jy = A1 * z_c**2 + A2 * (h - z_c) ** 2 + tw * h**3 / 12 + Aw * (h / 2 - z_c) ** 2
    Iz1, Iz2 = t1 * b1**3 / 12, t2 * b2**3 / 12
    Jz = Iz1 + Iz2 + h * tw**3 / 12
    z_sc = h * Iz2 / (Iz1 + Iz2)  # [T]: shear centre below the top-flange centre line
    CM = h**2 * Iz1 * Iz2 / (Iz1 + Iz2)  # [T]
    Jd = (b1 * t1**3 + b2 * t2**3 + h * tw**3) / 3  # [TG]
    return Beam(
        span=span,
        E=E_STEEL,
        G=G_STEEL,
        Jy=Jy,
        Jz=Jz,
        Jd=Jd,
        CM=CM,
        zM=z_sc - z_c,
        m=RHO_STEEL * A,
        ThetaM=RHO_STEEL * (Jy + Jz),
    )


def channel(span: float, b: float, tf: float, h: float, tw: float) -> Beam:
    """A channel used web horizontal (U-girder): web ``h`` between flange centre lines and
    thickness ``tw``, two flanges of width ``b`` (from the web centre line) and thickness
    ``tf`` (all in m)."""
    Af, Aw = b * tf, h * tw
    A = 2 * Af + Aw
    x_c = b**2 * tf / A  # centroid from the web centre line, towards the flange tips
    # Vertical bending (about the horizontal axis through S, parallel to the web).
    Jy = Aw * x_c**2 + 2 * (tf * b**3 / 12 + Af * (b / 2 - x_c) ** 2)
    # Lateral bending (about the vertical symmetry axis).
    Jz = tw * h**3 / 12 + 2 * Af * (h / 2) ** 2
    e0 = 3 * b**2 * tf / (6 * b * tf + h * tw)  # [A]: shear centre behind the web
    CM = tf * b**3 * h**2 / 12 * (3 * b * tf + 2 * h * tw) / (6 * b * tf + h * tw)  # [A]
    Jd = (2 * b * tf**3 + h * tw**3) / 3  # [TG]
    return Beam(
        span=span,
        E=E_STEEL,
        G=G_STEEL,
        Jy=Jy,
        Jz=Jz,
        Jd=Jd,
        CM=CM,
        zM=x_c + e0,
        m=RHO_STEEL * A,
        ThetaM=RHO_STEEL * (Jy + Jz),
    )


def plate_girder() -> Beam:
    """Monosymmetric plate girder, 30 m span: top flange 400 x 25 mm, bottom flange
    700 x 35 mm, web 1800 x 14 mm (depth between flange centre lines)."""
    return monosymmetric_i(30.0, 0.400, 0.025, 0.700, 0.035, 1.800, 0.014)


def u_girder() -> Beam:
    """Channel used as a U-girder, 20 m span: web 1200 x 16 mm, flanges 500 x 20 mm."""
    return channel(20.0, 0.500, 0.020, 1.200, 0.016)
