r"""Thin-walled (centre-line) properties of an open section of straight plates.

Implements Vlasov's theory of thin-walled open sections as presented by Pilkey, *Analysis and
Design of Elastic Beams*, Wiley, 2002, Ch. 6 (chapter not checked against the book), and
Trahair & Bradford, *The Behaviour and
Design of Steel Structures to EC3*, 4th ed., Taylor & Francis, 2008, Sec. 10.8 and App. 10.9
(also Kollbrunner & Basler, *Torsion in Structures*, Springer, 1969).  With ``dA = t ds``
along the centre line ``s`` and ``Y = y - yS``, ``Z = z - zS`` from the centroid S:

.. math::

    A = \int dA,\quad J_y = \int Z^2 dA,\quad J_z = \int Y^2 dA,\quad
    J_d = \sum_i b_i t_i^3 / 3,

the sectorial coordinate about a pole P, :math:`\omega_P = \int (y - y_P)\,dz - (z - z_P)\,dy`,
the shear centre M from :math:`\int \omega_M Y\,dA = \int \omega_M Z\,dA = 0` and the
warping constant about M, :math:`C_M = \int \bar\omega_M^2 dA` with
:math:`\bar\omega_M = \omega_M - \int \omega_M dA / A` (Pilkey Ch. 6; equation numbers not checked against the book).  On a
straight plate ``y``, ``z`` and ``omega`` are linear in ``s``, so every integral is exact per
plate: :math:`\int_0^L f g\,ds = L (f_a g_a + f_b g_b)/3 + L (f_a g_b + f_b g_a)/6`.

Two terms of order ``t^3`` are added, each stated in its attribute: the plates' own second
moments across their thickness, :math:`L t^3 / 12` along the plate's normal, in ``Jy`` and
``Jz`` (so a single plate's values are those of its rectangle), and the secondary
(through-thickness) warping :math:`\sum (t^3/12) \int \rho_t^2 ds` in ``CM``
(:math:`\rho_t`: projection of the position from M on the plate direction; Trahair &
Bradford, App. 10.9; it gives the tee's ``bf^3 tf^3/144 + h^3 tw^3/36``, otherwise zero).
The centre-line model counts the plates' overlap at junctions twice: an ``O(t^2)`` error
the finite-element check of :mod:`ftvib.checks.section_fe` measures.

Sign of ``zM`` (the paper's, Eqs. 3-5): the shear centre's lateral displacement is
``v + zM theta`` and the load ``P`` (downward) with eccentricity ``e`` along ``+y`` does the
work ``e P theta``, so ``theta`` turns the ``+y`` side down and a point at height ``h`` above
S moves laterally by ``v + h theta``: ``zM = zM_coord - zS`` is the height of M **above** S
(``z`` upward).  The paper's bridge, ``zM = +1.376 m``, has M above S, as in a deck on two
girders (a channel with its web on top).  Reversing the sign of ``zM`` only reverses the
sign of ``v`` (Eq. 5 is invariant under ``v -> -v``, ``zM -> -zM``).  Reading ``e`` along
the axis of ``v`` is an assumption: the paper's sketches (Figs. 1-2) are not in the
available text.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ftvib.crosssection.geometry import REL_TOL, Plate, normalise

Point = tuple[float, float]


@dataclass(frozen=True)
class SectionProperties:
    """Thin-walled properties of a monosymmetric open section (SI units, ``z`` upward).

    Attributes
    ----------
    plates : tuple of Plate
        The plates as given (before splitting at junctions).
    A : float
        Area of the centre-line model, ``sum L t`` (m^2).
    yS, zS : float
        Centroid S in the input's coordinates (m).
    Jy, Jz : float
        Second moments about the horizontal and vertical axes through S (m^4), bending
        ``w`` and ``v``; including the plates' own ``L t^3 / 12`` across their thickness.
    Jy_own, Jz_own : float
        Those own terms (m^4): ``Jy - Jy_own`` is the pure centre-line value.
    Jd : float
        Saint-Venant torsion constant ``sum L t^3 / 3`` (m^4).
    yM, zM_coord : float
        Shear centre M in the input's coordinates (m).
    zM : float
        ``zM_coord - zS``: height of M above S, the paper's signed ``zM`` (m).
    CM : float
        Warping constant about M (m^6), primary plus secondary.
    CM_secondary : float
        The secondary (through-thickness) part of ``CM`` (m^6).
    max_t_over_b : float
        Largest thickness-to-length ratio of a given plate (the theory needs it small).
    """

    plates: tuple[Plate, ...]
    A: float
    yS: float
    zS: float
    Jy: float
    Jz: float
    Jy_own: float
    Jz_own: float
    Jd: float
    yM: float
    zM_coord: float
    zM: float
    CM: float
    CM_secondary: float
    max_t_over_b: float

    @property
    def Ip(self) -> float:
        """Polar second moment of area about S, ``Jy + Jz`` (m^4)."""
        return self.Jy + self.Jz

    def outline(self) -> list[list[Point]]:
        """Each plate's rectangle as a closed polygon of five ``(y, z)`` points (m)."""
        out = []
        for pl in self.plates:
            dy, dz = pl.b[0] - pl.a[0], pl.b[1] - pl.a[1]
            L = math.hypot(dy, dz)
            ny, nz = -dz / L * pl.t / 2, dy / L * pl.t / 2
            corners = [
                (pl.a[0] + ny, pl.a[1] + nz),
                (pl.b[0] + ny, pl.b[1] + nz),
                (pl.b[0] - ny, pl.b[1] - nz),
                (pl.a[0] - ny, pl.a[1] - nz),
            ]
            out.append([*corners, corners[0]])
        return out


def _lin(fa: float, fb: float, ga: float, gb: float, L: float) -> float:
    """Exact integral over ``[0, L]`` of the product of two linear functions."""
    return L * ((fa * ga + fb * gb) / 3 + (fa * gb + fb * ga) / 6)


def _sectorial(plates: list[Plate], pole: Point) -> dict[Point, float]:
    """Sectorial coordinate about ``pole`` at every node, 0 at the first plate's start."""
    adj: dict[Point, list[Point]] = {}
    for pl in plates:
        adj.setdefault(pl.a, []).append(pl.b)
        adj.setdefault(pl.b, []).append(pl.a)
    root = plates[0].a
    omega = {root: 0.0}
    stack = [root]
    while stack:
        p = stack.pop()
        for q in adj[p]:
            if q not in omega:
                omega[q] = (
                    omega[p] + (p[0] - pole[0]) * (q[1] - p[1]) - (p[1] - pole[1]) * (q[0] - p[0])
                )
                stack.append(q)
    return omega


def _symmetric_about_horizontal(plates: list[Plate], zS: float, size: float) -> bool:
    tol = 10 * REL_TOL * size

    def image(p: Point) -> Point:
        return (p[0], 2 * zS - p[1])

    def near(u: Point, w: Point) -> bool:
        return math.hypot(u[0] - w[0], u[1] - w[1]) <= tol

    for pl in plates:
        a, b = image(pl.a), image(pl.b)
        if not any(
            abs(q.t - pl.t) <= REL_TOL * pl.t
            and ((near(a, q.a) and near(b, q.b)) or (near(a, q.b) and near(b, q.a)))
            for q in plates
        ):
            return False
    return True


def thin_walled_properties(plates: list[Plate] | tuple[Plate, ...]) -> SectionProperties:
    """Compute the thin-walled properties of an open monosymmetric section.

    Parameters
    ----------
    plates
        The plates (see :mod:`ftvib.crosssection.geometry`); T-junctions may be given
        with an end point on the inside of another plate.

    Raises
    ------
    ftvib.model.errors.InputError
        If the plates do not form one open section symmetric about a vertical axis.
    """
    given = tuple(plates)
    parts = normalise(list(given))
    L = [pl.length for pl in parts]
    A = math.fsum(Li * pl.t for Li, pl in zip(L, parts, strict=True))
    yS = math.fsum(Li * pl.t * (pl.a[0] + pl.b[0]) / 2 for Li, pl in zip(L, parts, strict=True)) / A
    zS = math.fsum(Li * pl.t * (pl.a[1] + pl.b[1]) / 2 for Li, pl in zip(L, parts, strict=True)) / A
    omega_S = _sectorial(parts, (yS, zS))
    Iyy, Izz, IwY = [], [], []
    Jy_own, Jz_own = [], []
    for Li, pl in zip(L, parts, strict=True):
        Ya, Za, Yb, Zb = pl.a[0] - yS, pl.a[1] - zS, pl.b[0] - yS, pl.b[1] - zS
        wa, wb = omega_S[pl.a], omega_S[pl.b]
        Iyy.append(pl.t * _lin(Za, Zb, Za, Zb, Li))
        Izz.append(pl.t * _lin(Ya, Yb, Ya, Yb, Li))
        IwY.append(pl.t * _lin(wa, wb, Ya, Yb, Li))
        own = Li * pl.t**3 / 12
        Jy_own.append(own * ((Yb - Ya) / Li) ** 2)
        Jz_own.append(own * ((Zb - Za) / Li) ** 2)
    Jy_cl, Jz_cl = math.fsum(Iyy), math.fsum(Izz)
    size = max(max(abs(c) for pl in parts for c in (*pl.a, *pl.b)), max(L))
    # M lies on every axis of symmetry: on the vertical one always (checked by normalise),
    # on the horizontal one through S when the section has it (then zM = 0 exactly).
    if _symmetric_about_horizontal(parts, zS, size) or Jz_cl == 0:
        # (Jz_cl == 0: every plate on the vertical axis, omega = 0 about any point of it;
        # M is taken at S, its position along the line only changes the t^3 terms.)
        dz = 0.0
    else:
        dz = -math.fsum(IwY) / Jz_cl
    yM, zM_coord = yS, zS + dz
    omega_M = {p: w + dz * (p[0] - yS) for p, w in omega_S.items()}
    mean = math.fsum(
        pl.t * Li * (omega_M[pl.a] + omega_M[pl.b]) / 2 for Li, pl in zip(L, parts, strict=True)
    )
    mean /= A
    CM_primary = math.fsum(
        pl.t * _lin(wa, wb, wa, wb, Li)
        for Li, pl in zip(L, parts, strict=True)
        for wa, wb in [(omega_M[pl.a] - mean, omega_M[pl.b] - mean)]
    )
    CM_sec = []
    for Li, pl in zip(L, parts, strict=True):
        d = ((pl.b[0] - pl.a[0]) / Li, (pl.b[1] - pl.a[1]) / Li)
        ra = (pl.a[0] - yM) * d[0] + (pl.a[1] - zM_coord) * d[1]
        rb = ra + Li
        CM_sec.append(pl.t**3 / 12 * Li * (ra * ra + ra * rb + rb * rb) / 3)
    return SectionProperties(
        plates=given,
        A=A,
        yS=yS,
        zS=zS,
        Jy=Jy_cl + math.fsum(Jy_own),
        Jz=Jz_cl + math.fsum(Jz_own),
        Jy_own=math.fsum(Jy_own),
        Jz_own=math.fsum(Jz_own),
        Jd=math.fsum(Li * pl.t**3 / 3 for Li, pl in zip(L, parts, strict=True)),
        yM=yM,
        zM_coord=zM_coord,
        zM=dz,
        CM=CM_primary + math.fsum(CM_sec),
        CM_secondary=math.fsum(CM_sec),
        max_t_over_b=max(pl.t / pl.length for pl in given),
    )
