"""The thin-walled properties against a finite-element analysis of the true solid section.

The solid is the section as a fabricator cuts it (:func:`solid_polygon`): each plate is the
rectangle of its thickness around its centre line; where plates meet, the rectangles
overlap, and at a corner (two plates meeting at an angle, e.g. a channel's web and flange)
the outer corner block, which the centre-line rectangles leave out, is filled up to the
intersection of the plates' outer faces (a mitred corner).  A T-junction needs no filling:
the continuous plate covers it.  The solid is analysed by ``sectionproperties`` (R. van
Leeuwen, https://github.com/robbievanleeuwen/section-properties; 6-node triangles;
geometric, Saint-Venant torsion and warping analyses after Pilkey, *Analysis and Design of
Elastic Beams*, 2002; chapter numbers not checked) on a mesh refined until ``Jd``, ``CM``
and ``zM`` change by less than :data:`CONVERGED` between two meshes (each refinement halves
the largest triangle area).

The FE solution is that of the solid section: it has no centre-line idealisation, so the
two differ by terms of order ``t / b`` (the overlap of the plates at junctions and the
corner blocks, the torsion of a plate's short ends, the warping across the thickness);
:attr:`SectionCheck.t_over_b` is that order, printed beside each difference so that a
difference of the expected size tells a theory error from a bug.  The tests
(tests/validation/test_crosssection.py) show the difference shrinking with ``t / b``.
``sectionproperties`` is an optional dependency: ``pip install ftvib[sections]``.

No equation of the paper is implemented here: the check compares ``A`` and the stiffness
inputs ``Jy, Jz, Jd, CM, zM`` of the paper's Eqs. (4a-c) and (5a-c) (not ``m`` or
``ThetaM``, which follow from ``A``, ``Jy + Jz`` and the masses).
"""

from __future__ import annotations

import importlib.util
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from ftvib.crosssection.geometry import Plate, Point
from ftvib.crosssection.plates import SectionProperties
from ftvib.model.errors import InputError

#: The compared quantities, in this order.
QUANTITIES = ("A", "Jy", "Jz", "Jd", "zM", "CM")

#: Largest relative change of ``Jd``, ``CM`` and ``zM`` (of the depth) between two meshes at
#: which the mesh counts as converged.
CONVERGED = 1e-3

#: Most refinements of the mesh (each halves the largest triangle area).
MAX_REFINEMENTS = 8

#: A corner whose mitre would reach further than this many plate thicknesses from the node
#: (plates meeting at a very sharp angle) is bevelled instead.
MITRE_LIMIT = 4.0

#: Advice when sectionproperties is missing.
INSTALL_HINT = "pip install ftvib[sections]"


def available() -> bool:
    """Whether ``sectionproperties`` can be imported."""
    return importlib.util.find_spec("sectionproperties") is not None


@dataclass(frozen=True)
class Comparison:
    """One quantity: thin-walled value, FE value, relative difference ``(thin - FE) / |FE|``.

    For ``zM`` the difference is scaled by the section's depth instead (``zM`` may be 0).
    """

    name: str
    thin: float
    fe: float
    rel: float


@dataclass(frozen=True)
class SectionCheck:
    """The comparison of every quantity of :data:`QUANTITIES`, and how the FE was converged.

    Attributes
    ----------
    comparisons : tuple of Comparison
        In the order of :data:`QUANTITIES`.
    t_over_b : float
        Largest thickness-to-length ratio of the plates: the order of the differences that
        thin-walled theory predicts.
    refinements : int
        Mesh refinements done after the first mesh.
    mesh_area : float
        Largest triangle area of the final mesh, m^2.
    elements : int
        Triangles of the final mesh.
    converged : bool
        Whether ``Jd``, ``CM`` and ``zM`` changed by less than :data:`CONVERGED` in the last
        refinement.
    """

    comparisons: tuple[Comparison, ...]
    t_over_b: float
    refinements: int
    mesh_area: float
    elements: int
    converged: bool

    def __iter__(self) -> Any:
        """Iterate over :attr:`comparisons`."""
        return iter(self.comparisons)

    def as_dict(self) -> dict[str, Any]:
        """Return the check as plain data (for ``--json``)."""
        return {
            "quantities": [
                {"name": c.name, "thin": c.thin, "fe": c.fe, "rel": c.rel} for c in self.comparisons
            ],
            "t_over_b": self.t_over_b,
            "refinements": self.refinements,
            "mesh_area": self.mesh_area,
            "elements": self.elements,
            "converged": self.converged,
        }


def _unit(a: Point, b: Point) -> tuple[float, float]:
    dy, dz = b[0] - a[0], b[1] - a[1]
    L = math.hypot(dy, dz)
    return dy / L, dz / L


def _corner_fills(plates: Sequence[Plate]) -> list[list[Point]]:
    """Return the outer corner blocks.

    At every node, each gap of more than 180 degrees between two neighbouring plates is
    filled up to the intersection of their outer faces.
    """
    arms: dict[Point, list[tuple[float, tuple[float, float], float]]] = {}
    for pl in plates:
        for node, other in ((pl.a, pl.b), (pl.b, pl.a)):
            d = _unit(node, other)
            arms.setdefault(node, []).append((math.atan2(d[1], d[0]), d, pl.t))
    fills = []
    for node, here in arms.items():
        if len(here) < 2:
            continue  # a free end: cut square
        here.sort()
        for k, (ang_i, d_i, t_i) in enumerate(here):
            ang_j, d_j, t_j = here[(k + 1) % len(here)]
            gap = (ang_j - ang_i) % (2 * math.pi)
            if gap <= math.pi * (1 + 1e-9):
                continue  # a re-entrant corner or a straight continuation: nothing missing
            # Going counter-clockwise from arm i to arm j through the gap: arm i's face on
            # its left, arm j's face on its right.
            n_i = (-d_i[1], d_i[0])
            n_j = (d_j[1], -d_j[0])
            p_i = (node[0] + n_i[0] * t_i / 2, node[1] + n_i[1] * t_i / 2)
            p_j = (node[0] + n_j[0] * t_j / 2, node[1] + n_j[1] * t_j / 2)
            # p_i + s d_i = p_j + u d_j
            det = d_i[0] * (-d_j[1]) + d_j[0] * d_i[1]
            mitre = None
            if abs(det) > 1e-12:
                rhs = (p_j[0] - p_i[0], p_j[1] - p_i[1])
                s = (rhs[0] * (-d_j[1]) + d_j[0] * rhs[1]) / det
                m = (p_i[0] + s * d_i[0], p_i[1] + s * d_i[1])
                if math.hypot(m[0] - node[0], m[1] - node[1]) <= MITRE_LIMIT * max(t_i, t_j):
                    mitre = m
            ring = [node, p_i, mitre, p_j] if mitre is not None else [node, p_i, p_j]
            fills.append([*ring, node])  # type: ignore[list-item]
    return fills


def solid_polygon(props: SectionProperties) -> Any:
    """Return the true solid of the section (a shapely polygon): plates, overlaps and corners."""
    from shapely.geometry import Polygon
    from shapely.ops import unary_union

    rings = props.outline() + _corner_fills(props.plates)
    return unary_union([Polygon(ring) for ring in rings])


def _analyse(solid: Any, mesh_area: float) -> tuple[dict[str, float], int]:
    from sectionproperties.analysis.section import Section
    from sectionproperties.pre.geometry import Geometry

    geometry = Geometry(solid)
    geometry.create_mesh(mesh_sizes=[mesh_area])
    sec = Section(geometry)
    sec.calculate_geometric_properties()
    sec.calculate_warping_properties()
    cy, cz = sec.get_c()
    ixx, iyy, _ = sec.get_ic()
    _, sz = sec.get_sc()
    values = {
        "A": float(sec.get_area()),
        "Jy": float(ixx),
        "Jz": float(iyy),
        "Jd": float(sec.get_j()),
        "zM": float(sz - cz),
        "CM": float(sec.get_gamma()),
    }
    return values, len(sec.mesh["triangles"])


def _depth(props: SectionProperties) -> float:
    zs = [c for pl in props.plates for c in (pl.a[1], pl.b[1])]
    return max(zs) - min(zs) or max(pl.length for pl in props.plates)


def _change(new: dict[str, float], old: dict[str, float], depth: float) -> float:
    return max(
        abs(new["Jd"] / old["Jd"] - 1),
        abs(new["CM"] / old["CM"] - 1),
        abs(new["zM"] - old["zM"]) / depth,
    )


def compare(props: SectionProperties, max_refinements: int = MAX_REFINEMENTS) -> SectionCheck:
    """Thin-walled against FE on the true solid for every quantity of :data:`QUANTITIES`.

    The first mesh has triangles of at most ``t_min^2`` (``t_min`` the thinnest plate);
    each refinement halves that area, until ``Jd``, ``CM`` and ``zM`` change by less than
    :data:`CONVERGED` or ``max_refinements`` were made.

    Raises
    ------
    InputError
        With field ``--check`` if ``sectionproperties`` is not installed.
    """
    if not available():
        raise InputError(
            "--check", f"the finite-element check needs sectionproperties: {INSTALL_HINT}"
        )
    solid = solid_polygon(props)
    depth = _depth(props)
    area = min(pl.t for pl in props.plates) ** 2
    fe, elements = _analyse(solid, area)
    refinements, converged = 0, False
    while refinements < max_refinements:
        finer, n = _analyse(solid, area / 2)
        refinements += 1
        area /= 2
        converged = _change(finer, fe, depth) < CONVERGED
        fe, elements = finer, n
        if converged:
            break
    out = []
    for name in QUANTITIES:
        thin = float(getattr(props, name))
        scale = depth if name == "zM" else abs(fe[name])
        out.append(Comparison(name, thin, fe[name], (thin - fe[name]) / scale))
    return SectionCheck(
        comparisons=tuple(out),
        t_over_b=props.max_t_over_b,
        refinements=refinements,
        mesh_area=area,
        elements=elements,
        converged=converged,
    )
