"""The thin-walled properties against a finite-element analysis of the solid section.

The plates' rectangles (:meth:`~ftvib.crosssection.plates.SectionProperties.outline`) are
merged into one polygon (shapely) and analysed by ``sectionproperties`` (R. van Leeuwen,
https://github.com/robbievanleeuwen/section-properties; 6-node triangles; geometric,
Saint-Venant torsion and warping analyses after Pilkey, *Analysis and Design of Elastic
Beams*, 2002; chapter numbers not checked).  The FE solution is that of the solid section: it has no
centre-line idealisation, so the two differ by terms of order ``t / b`` (overlap of the
plates at junctions, the torsion of a plate's short ends, the true warping across the
thickness); the tests (tests/validation/test_crosssection.py) show the difference shrinking with
``t / b``.  ``sectionproperties`` is an optional dependency: ``pip install ftvib[sections]``.

No equation of the paper is implemented here: the check compares ``A`` and the stiffness
inputs ``Jy, Jz, Jd, CM, zM`` of the paper's Eqs. (4a-c) and (5a-c) (not ``m`` or
``ThetaM``, which follow from ``A``, ``Jy + Jz`` and the masses).
"""

from __future__ import annotations

import importlib.util
from dataclasses import dataclass

from ftvib.crosssection.plates import SectionProperties
from ftvib.model.errors import InputError

#: The compared quantities, in this order.
QUANTITIES = ("A", "Jy", "Jz", "Jd", "zM", "CM")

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


def fe_properties(props: SectionProperties, mesh_size: float = 0.0) -> dict[str, float]:
    """FE values of :data:`QUANTITIES` for the solid section of ``props``' plates.

    Parameters
    ----------
    props
        The thin-walled properties (their plates give the geometry).
    mesh_size
        Largest triangle area in m^2; 0 lets the mesher choose from the geometry (about
        two elements across a plate's thickness).

    Raises
    ------
    InputError
        With field ``--check`` if ``sectionproperties`` is not installed.
    """
    if not available():
        raise InputError(
            "--check", f"the finite-element check needs sectionproperties: {INSTALL_HINT}"
        )
    from sectionproperties.analysis.section import Section
    from sectionproperties.pre.geometry import Geometry
    from shapely.geometry import Polygon
    from shapely.ops import unary_union

    solid = unary_union([Polygon(ring) for ring in props.outline()])
    geometry = Geometry(solid)
    geometry.create_mesh(mesh_sizes=[mesh_size])
    sec = Section(geometry)
    sec.calculate_geometric_properties()
    sec.calculate_warping_properties()
    cy, cz = sec.get_c()
    ixx, iyy, _ = sec.get_ic()
    _, sz = sec.get_sc()
    return {
        "A": float(sec.get_area()),
        "Jy": float(ixx),
        "Jz": float(iyy),
        "Jd": float(sec.get_j()),
        "zM": float(sz - cz),
        "CM": float(sec.get_gamma()),
    }


def compare(props: SectionProperties, mesh_size: float = 0.0) -> list[Comparison]:
    """Thin-walled against FE for every quantity of :data:`QUANTITIES`."""
    fe = fe_properties(props, mesh_size)
    zs = [c for pl in props.plates for c in (pl.a[1], pl.b[1])]
    depth = max(zs) - min(zs) or max(pl.length for pl in props.plates)
    out = []
    for name in QUANTITIES:
        thin = float(getattr(props, name))
        scale = depth if name == "zM" else abs(fe[name])
        out.append(Comparison(name, thin, fe[name], (thin - fe[name]) / scale))
    return out
