"""Cross-section properties of thin-walled open monosymmetric sections from their geometry.

A ``[section]`` table (:mod:`~ftvib.input.section`) replaces the
``Jy, Jz, Jd, CM, zM, m, ThetaM`` of ``[beam]`` (the paper's Sec. 2.1 symbols) by values
computed from the plates of the section.

* :mod:`~ftvib.crosssection.geometry`: plates, checks (open, connected, monosymmetric);
* :mod:`~ftvib.crosssection.plates`: Vlasov's thin-walled centre-line theory
  (:func:`thin_walled_properties`);
* :mod:`~ftvib.crosssection.shapes`: I, T, channel, U-trough from a drawing's dimensions;
* :mod:`~ftvib.crosssection.closed_form`: textbook formulas (validation);
* :mod:`~ftvib.crosssection.mass`: ``m`` and ``ThetaM`` about S with non-structural mass;
* :mod:`~ftvib.checks.section_fe`: the same section by finite elements
  (``sectionproperties``, optional: ``pip install ftvib[sections]``).

:func:`ftvib.input.section.parse_section` reads the ``[section]`` table into a :class:`SectionInput`.

Paper's equations fed: the section's stiffness properties ``Jy, Jz, Jd, CM, zM`` are the
coefficients of Eqs. (1)-(4a-c) and of the equations of motion (5a-c); ``m`` and ``ThetaM``
are the inertia coefficients of Eqs. (5a-c) (and so of the frequencies, Eq. 7, and the
coupled modes, Eqs. 8-13).  No equation of the paper is implemented in this package; it
computes their inputs.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ftvib.crosssection.geometry import Plate
from ftvib.crosssection.mass import (
    COUPLING_WARNING,
    STEEL_DENSITY,
    ExtraMass,
    MassProperties,
    coupling_ratio,
    mass_properties,
)
from ftvib.crosssection.plates import SectionProperties, thin_walled_properties
from ftvib.crosssection.shapes import channel, i_girder, tee, u_trough
from ftvib.model.errors import InputError

__all__ = [
    "ExtraMass",
    "MassProperties",
    "Plate",
    "SectionInput",
    "SectionProperties",
    "channel",
    "i_girder",
    "section_input",
    "section_properties",
    "tee",
    "thin_walled_properties",
    "u_trough",
]

#: The beam fields a section gives (:data:`ftvib.input.config.SECTION_FIELDS`).
FIELDS = ("Jy", "Jz", "Jd", "CM", "zM", "m", "ThetaM")


@dataclass(frozen=True)
class SectionInput:
    """A section from its geometry, with its computed properties.

    Attributes
    ----------
    shape : str
        ``"I"``, ``"T"``, ``"channel"``, ``"U"`` or ``"plates"``.
    dimensions : dict
        The shape's dimensions in m (and its option, a string); empty for ``"plates"``.
    density : float
        Density of the plates in kg/m^3.
    extras : tuple of ExtraMass
        Non-structural masses.
    props : SectionProperties
        The thin-walled properties.
    mass : MassProperties
        ``m``, ``ThetaM`` and the mass centre.
    """

    shape: str
    dimensions: dict[str, Any]
    density: float
    extras: tuple[ExtraMass, ...]
    props: SectionProperties
    mass: MassProperties
    warnings: tuple[str, ...] = field(default=())

    def fields(self) -> dict[str, float]:
        """``{Jy, Jz, Jd, CM, zM, m, ThetaM}`` in SI for :class:`ftvib.model.beam.Beam`."""
        p = self.props
        return {
            "Jy": p.Jy,
            "Jz": p.Jz,
            "Jd": p.Jd,
            "CM": p.CM,
            "zM": p.zM,
            "m": self.mass.m,
            "ThetaM": self.mass.ThetaM,
        }

    @property
    def coupling(self) -> float:
        """:func:`~ftvib.crosssection.mass.coupling_ratio` of the mass-centre offset."""
        return coupling_ratio(self.mass)


#: Largest plate thickness-to-length ratio before a warning (thin-walled theory).
THICK_WARNING = 0.2


def section_input(
    shape: str,
    plates: list[Plate],
    dimensions: dict[str, Any] | None = None,
    density: float = STEEL_DENSITY,
    extras: tuple[ExtraMass, ...] = (),
    props: SectionProperties | None = None,
) -> SectionInput:
    """Compute a :class:`SectionInput` from plates (see :mod:`~ftvib.crosssection.shapes`).

    ``props``, if given, are the already computed :func:`thin_walled_properties` of ``plates``.

    Raises
    ------
    InputError
        If the section is not open, connected and monosymmetric, or a property that
        :class:`ftvib.model.beam.Beam` needs positive is not (``CM = Jd = 0``: no torsional
        stiffness; ``CM = 0`` alone, plates all meeting in one point without thickness
        warping, is a degenerate section the solvers treat).
    """
    props = props if props is not None else thin_walled_properties(plates)
    for x in extras:
        if x.y < 0:
            raise InputError("section.mass", f"{x.name}: y must not be negative")
    mass = mass_properties(props, density, extras)
    if not (props.CM > 0 or props.Jd > 0):
        raise InputError(
            "section",
            "the warping constant CM and the torsion constant Jd are both zero: the section "
            "has no torsional stiffness",
        )
    warnings = []
    if props.max_t_over_b > THICK_WARNING:
        warnings.append(
            f"a plate is thick (t/b = {props.max_t_over_b:.2g} > {THICK_WARNING}): thin-walled "
            "theory is inaccurate; compare with the finite-element check (--check)"
        )
    kappa = coupling_ratio(mass)
    if abs(kappa) > COUPLING_WARNING:
        warnings.append(
            f"the mass centre is {mass.offset:+.4g} m above S (coupling d sqrt(m/ThetaM) = "
            f"{kappa:+.3g}); the paper's model puts it at S and neglects this inertial coupling"
        )
    return SectionInput(
        shape=shape,
        dimensions=dict(dimensions or {}),
        density=density,
        extras=tuple(extras),
        props=props,
        mass=mass,
        warnings=tuple(warnings),
    )


def section_properties(plates: list[Plate]) -> SectionProperties:
    """Thin-walled properties of ``plates`` (alias of :func:`thin_walled_properties`)."""
    return thin_walled_properties(plates)
