r"""Mass per length ``m`` and polar mass moment ``ThetaM`` of a section with non-structural mass.

The paper's kinetic energy (:mod:`ftvib.derivation.energy`, leading to Eq. 5) is
``T = 1/2 [m w_t^2 + m v_t^2 + ThetaM theta_t^2]`` with ``v`` the lateral displacement of
the centroid S: the mass centre is taken at S and ``ThetaM`` is the polar mass moment per
unit length **about S**.  Here

.. math::

    m = \rho A + \sum_i m_i,\qquad
    \Theta_M = \rho (J_y + J_z) + \sum_i \left[\Theta_i + m_i r_i^2\right],

with ``m_i`` a non-structural mass per length (deck, surfacing, parapets) at distance
``r_i`` from S and own polar moment ``Theta_i`` (``m_i w_i^2 / 12`` for a uniform strip of
width ``w_i``).  Masses off the axis of symmetry come in mirror pairs (half of ``m_i`` on
each side), so the mass centre G stays on the axis; it lies at the height
``d = zG - zS`` above S.  With ``v`` the motion of S the exact kinetic energy is
``1/2 [m v_t^2 + 2 m d v_t theta_t + ThetaM theta_t^2]``: the model (paper, Eq. 5) neglects
the cross term ``m d v_t theta_t``.  :func:`coupling_ratio` measures it; the frequencies
with it are the model's own, with the term ``mass_centre`` of ``[model]``
(:func:`ftvib.free.mass_centre.mass_centre_shift`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ftvib.crosssection.plates import SectionProperties
from ftvib.model.errors import InputError

#: Steel density in kg/m^3 (EN 1991-1-1, Table A.4: 77-78.5 kN/m^3).
STEEL_DENSITY = 7850.0

#: ``|coupling_ratio|`` above which the CLI and the report warn that the neglected
#: inertial coupling is not negligible.
COUPLING_WARNING = 0.01


@dataclass(frozen=True)
class ExtraMass:
    """A non-structural mass per unit length.

    Attributes
    ----------
    name : str
        What it is (``"deck"``, ``"surfacing"``).
    mass : float
        Mass per length in kg/m (in total: with ``y`` it is split in two equal halves).
    z : float
        Height of its centre in the section's coordinates (m).
    y : float
        Lateral distance of each half from the axis of symmetry (m); 0 for one mass on it.
    polar : float
        Its own polar mass moment per length about its own centre(s) in kg m.
    """

    name: str
    mass: float
    z: float
    y: float = 0.0
    polar: float = 0.0


@dataclass(frozen=True)
class MassProperties:
    """``m`` and ``ThetaM`` (about S) and where the mass centre lies.

    Attributes
    ----------
    m : float
        Mass per length in kg/m.
    ThetaM : float
        Polar mass moment per length about the centroid S in kg m.
    steel_m, steel_ThetaM : float
        The steel's parts of both.
    zG : float
        Height of the mass centre G in the section's coordinates (m).
    offset : float
        ``zG - zS``: height of G above S (m), zero in the paper's model.
    """

    m: float
    ThetaM: float
    steel_m: float
    steel_ThetaM: float
    zG: float
    offset: float


def mass_properties(
    props: SectionProperties, density: float = STEEL_DENSITY, extras: tuple[ExtraMass, ...] = ()
) -> MassProperties:
    """Return the mass properties of the steel section ``props`` with the ``extras``."""
    if not density > 0 or not math.isfinite(density):
        raise InputError("section.density", "must be positive")
    steel_m = density * props.A
    steel_T = density * props.Ip
    m = steel_m + math.fsum(x.mass for x in extras)
    theta = steel_T + math.fsum(x.polar + x.mass * (x.y**2 + (x.z - props.zS) ** 2) for x in extras)
    zG = (steel_m * props.zS + math.fsum(x.mass * x.z for x in extras)) / m
    return MassProperties(
        m=m, ThetaM=theta, steel_m=steel_m, steel_ThetaM=steel_T, zG=zG, offset=zG - props.zS
    )


def coupling_ratio(mass: MassProperties) -> float:
    """``d sqrt(m / ThetaM)``: the neglected cross term ``m d`` over ``sqrt(m ThetaM)``.

    It is the off-diagonal of the mass matrix scaled to unit diagonal; 0 in the paper's
    model, and at most 1 in magnitude (``ThetaM >= m d^2``).
    """
    return mass.offset * math.sqrt(mass.m / mass.ThetaM)
