r"""A cross-section drawn moving as a rigid body: its outline, the motion, one axes of it.

No equation of the paper is implemented here.  With the conventions of
:mod:`ftvib.derivation.energy` and :mod:`ftvib.crosssection.plates` (``y`` lateral, ``z``
upward; ``v`` the lateral deflection of the centroid S; ``w`` the deflection in the
direction of the load, downward; ``theta`` turning the ``+y`` side down, so that a point at
height ``h`` above S moves laterally by ``v + h theta`` and the shear centre M by
``v + zM theta``), a point at ``(Y, Z)`` from S is drawn at

.. math::

    \bigl(v + Y\cos\vartheta + Z\sin\vartheta,\; -w - Y\sin\vartheta + Z\cos\vartheta\bigr),

the rigid motion whose first-order part is the model's (:func:`rigid_motion`).  The
animations (:mod:`ftvib.reports.animation`) pass it magnified values, the same factor for
the translation and the rotation.

The outline is drawn to scale from the plates of a ``[section]`` table
(:meth:`ftvib.crosssection.plates.SectionProperties.outline`); without one it is a
schematic monosymmetric I-section (:func:`schematic_plates`, not to scale) with S and M at
their distance ``zM``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from matplotlib.artist import Artist
from matplotlib.axes import Axes
from matplotlib.patches import Polygon

from ftvib.crosssection import SectionInput, thin_walled_properties
from ftvib.crosssection.geometry import Plate
from ftvib.model.beam import Beam

REST_COLOUR = "0.85"
MOVED_COLOUR = "#1f4e9a"
MARK_COLOUR = "#c0392b"


@dataclass(frozen=True)
class SectionDrawing:
    """The outline of a cross-section, relative to its centroid S.

    Attributes
    ----------
    plates : tuple of ndarray
        One closed polygon per plate, shape ``(k, 2)``: points ``(Y, Z)`` from S in m.
    M : tuple of float
        The shear centre ``(0, zM)`` from S in m.
    to_scale : bool
        True when drawn from the plates of ``[section]``, False for the schematic.
    """

    plates: tuple[np.ndarray, ...]
    M: tuple[float, float]
    to_scale: bool

    @property
    def points(self) -> np.ndarray:
        """Every vertex of the outline, shape ``(N, 2)``."""
        return np.concatenate(self.plates)

    @property
    def size(self) -> float:
        """Largest extent of the outline (m)."""
        pts = self.points
        return float(max(np.ptp(pts[:, 0]), np.ptp(pts[:, 1])))


def schematic_plates(zM: float, span: float) -> list[Plate]:
    """Return a schematic monosymmetric I-section with its S near the origin, M at ``zM``.

    The depth is ``2.5 |zM|`` (``span / 20`` when ``zM = 0``); the wider flange is on M's
    side, as in every monosymmetric I.  Only the drawing uses it.
    """
    depth = 2.5 * abs(zM) if zM else span / 20.0
    side = 1.0 if zM >= 0 else -1.0
    top, bottom = (side * (abs(zM) + 0.2 * depth), side * (abs(zM) - 0.8 * depth))
    wide, narrow = (0.8 * depth, 0.4 * depth) if zM else (0.6 * depth, 0.6 * depth)
    tf, tw = 0.05 * depth, 0.025 * depth
    return [
        Plate((-wide / 2, top), (wide / 2, top), tf),
        Plate((-narrow / 2, bottom), (narrow / 2, bottom), tf),
        Plate((0.0, bottom), (0.0, top), tw),
    ]


def section_drawing(beam: Beam, section: SectionInput | None = None) -> SectionDrawing:
    """Return the outline to draw: the plates of ``section`` to scale, else the schematic."""
    if section is not None:
        p = section.props
        origin = np.array([p.yS, p.zS])
        polys = tuple(np.asarray(poly, dtype=float) - origin for poly in p.outline())
        return SectionDrawing(polys, (p.yM - p.yS, p.zM), True)
    props = thin_walled_properties(schematic_plates(beam.zM, beam.span))
    polys = tuple(np.asarray(poly, dtype=float) for poly in props.outline())
    return SectionDrawing(polys, (0.0, beam.zM), False)


def rigid_motion(points: np.ndarray, v: float, w: float, theta: float) -> np.ndarray:
    """Return ``points`` ``(Y, Z)`` from S (shape ``(..., 2)``) moved by ``(v, w, theta)``."""
    c, s = math.cos(theta), math.sin(theta)
    Y, Z = points[..., 0], points[..., 1]
    return np.stack([v + c * Y + s * Z, -w - s * Y + c * Z], axis=-1)


def linear_reach(points: np.ndarray, v: np.ndarray, w: np.ndarray, theta: np.ndarray) -> float:
    """Return the largest displacement of ``points`` over the poses, to first order in theta."""
    Y, Z = points[:, 0][None, :], points[:, 1][None, :]
    dy = v[:, None] + theta[:, None] * Z
    dz = -w[:, None] - theta[:, None] * Y
    return float(np.max(np.hypot(dy, dz)))


def nice_factor(x: float) -> float:
    """Return the largest of 1, 2, 5 times a power of ten not above ``x`` (``x > 0``)."""
    p = 10.0 ** math.floor(math.log10(x))
    return next(f * p for f in (5.0, 2.0, 1.0) if f * p <= x * (1 + 1e-12))


class SectionPanel:
    """The section at rest (grey) and moved (blue) in one axes, with S and M marked.

    The moved plates have ``gid`` ``"moved"``, the markers ``"S"`` and ``"M"``.
    """

    def __init__(self, ax: Axes, drawing: SectionDrawing, limits: np.ndarray) -> None:
        self.drawing = drawing
        for poly in drawing.plates:
            ax.add_patch(Polygon(poly, closed=True, fc=REST_COLOUR, ec="none", gid="rest"))
        self.moved = [
            Polygon(poly, closed=True, fc=MOVED_COLOUR, ec="none", gid="moved")
            for poly in drawing.plates
        ]
        for patch in self.moved:
            ax.add_patch(patch)
        ax.plot([0.0], [0.0], "o", ms=3, mfc="none", mec="0.6", gid="S-rest")
        ax.plot([drawing.M[0]], [drawing.M[1]], "x", ms=4, mec="0.6", gid="M-rest")
        (self.S,) = ax.plot([0.0], [0.0], "o", ms=4, color=MARK_COLOUR, gid="S")
        (self.M,) = ax.plot([drawing.M[0]], [drawing.M[1]], "x", ms=5, mew=1.5, color=MARK_COLOUR)
        self.M.set_gid("M")
        self.S_label = ax.text(0.0, 0.0, " S", color=MARK_COLOUR, fontsize=7, va="center")
        self.M_label = ax.text(0.0, 0.0, " M", color=MARK_COLOUR, fontsize=7, va="center")
        ax.set_xlim(*limits[0])
        ax.set_ylim(*limits[1])
        ax.set_aspect("equal", adjustable="box")
        if drawing.to_scale:
            ax.set_xlabel("y [m]", labelpad=1)
            ax.tick_params(length=2, pad=1)
        else:
            ax.set_xticks([])
            ax.set_yticks([])

    @property
    def artists(self) -> list[Artist]:
        """The artists :meth:`pose` moves."""
        return [*self.moved, self.S, self.M, self.S_label, self.M_label]

    def pose(self, v: float, w: float, theta: float) -> None:
        """Draw the section moved by ``(v, w, theta)`` (already magnified)."""
        for patch, poly in zip(self.moved, self.drawing.plates, strict=True):
            patch.set_xy(rigid_motion(poly, v, w, theta))
        S = rigid_motion(np.zeros(2), v, w, theta)
        M = rigid_motion(np.asarray(self.drawing.M), v, w, theta)
        self.S.set_data([S[0]], [S[1]])
        self.M.set_data([M[0]], [M[1]])
        self.S_label.set_position((S[0], S[1]))
        self.M_label.set_position((M[0], M[1]))


def limits(drawing: SectionDrawing, poses: Sequence[tuple[float, float, float]]) -> np.ndarray:
    """Return ``[[y0, y1], [z0, z1]]`` holding the outline at rest and in every pose, padded."""
    pts = [drawing.points, np.asarray([drawing.M])]
    for v, w, th in poses:
        pts.append(rigid_motion(drawing.points, v, w, th))
    allp = np.concatenate(pts)
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    pad = 0.08 * float(max(hi - lo))
    return np.array([[lo[0] - pad, hi[0] + pad], [lo[1] - pad, hi[1] + pad]])
