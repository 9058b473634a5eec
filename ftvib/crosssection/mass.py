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
the cross term ``m d v_t theta_t``.  :func:`coupling_ratio` measures it, and
:func:`frequency_shift` computes the first coupled frequencies with and without it (the
2x2 modal problem of Eq. 5 for ``sin(n pi x / l)``, mass matrix ``[[m, m d], [m d, ThetaM]]``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ftvib.codegen import kernel
from ftvib.crosssection.plates import SectionProperties
from ftvib.model.errors import InputError

#: The packed beam order of the kernels (:func:`ftvib.free.sine_modes.beam_args`).
_BEAM_ORDER = ("span", "E", "G", "Jy", "Jz", "Jd", "CM", "zM", "m", "ThetaM")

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


def frequency_shift(
    fields: dict[str, float], offset: float, n_max: int = 3
) -> list[tuple[int, float, float, float, float]]:
    """Return the coupled frequencies of Eq. (5) without and with the inertial coupling ``m d``.

    Parameters
    ----------
    fields
        The beam fields in SI (``span, E, G, Jz, Jd, CM, zM, m, ThetaM``).
    offset
        ``d``, the height of the mass centre above S (m).
    n_max
        Half-waves ``n = 1..n_max``.

    Returns
    -------
    list of (n, omega_low, omega_high, omega_low_d, omega_high_d)
        In rad/s; ``_d`` with the cross term.  The stiffness of mode ``sin(k x)``,
        ``k = n pi / l``, is ``(l/2) (k^4 [[E Jz, E Jz zM], [E Jz zM, E CS]] + k^2 [[0, 0], [0,
        G Jd]])`` (Eq. 5b-c; ``CS = CM + zM^2 Jz``; kernel ``modal_KM``), its determinant
        ``K11 S`` with ``S = (l/2) k^2 (E CM k^2 + G Jd)`` (kernel ``torsion_S``).
    """
    f = fields
    args = tuple(float(f.get(name, 0.0)) for name in _BEAM_ORDER)  # Jy is not used
    out = []
    for n in range(1, n_max + 1):
        # The generated stiffness of Eq. (5) (kernel modal_KM, times l/2) and its determinant
        # as K11 times the derived shear-centre stiffness (kernel torsion_S): forming
        # K11 K22 - K12^2 in doubles cancels log10(zM^2 Jz / CM) digits for a tee.
        K11, K12, K22, _, _ = (float(q) for q in kernel("modal_KM")(n, args))
        det = K11 * float(kernel("torsion_S")(n, args))
        half = f["span"] / 2
        plain = _eig2((K11, K12, K22), (half * f["m"], 0.0, half * f["ThetaM"]), det)
        M = (half * f["m"], half * f["m"] * offset, half * f["ThetaM"])
        coupled = _eig2((K11, K12, K22), M, det)
        out.append((n, *plain, *coupled))
    return out


def _eig2(
    K: tuple[float, float, float], M: tuple[float, float, float], det_K: float
) -> tuple[float, float]:
    """Square roots of the eigenvalues of the symmetric pencil ``K - omega^2 M`` (2x2).

    ``det_K`` is ``K11 K22 - K12^2``, passed in accurately by the caller.
    """
    k11, k12, k22 = K
    m11, m12, m22 = M
    a = m11 * m22 - m12**2
    b = -(k11 * m22 + k22 * m11 - 2 * k12 * m12)
    c = det_K
    disc = math.sqrt(max(b * b - 4 * a * c, 0.0))
    # Stable roots of a x^2 + b x + c (b < 0 for a positive definite pencil).
    hi = (-b + disc) / (2 * a)
    lo = c / (a * hi)
    return math.sqrt(lo), math.sqrt(hi)
