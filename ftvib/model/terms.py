r"""The optional terms of the energy functional in force for a beam (the ``[model]`` table).

Each key of ``[model]`` switches on one term of :mod:`ftvib.derivation.terms` (its energy
density and source are stated there):

================  ===================  ==========================================================
key               term                 data (SI)
================  ===================  ==========================================================
``mass_centre``   ``mass_centre``      ``z_G``: height of the mass centre G above S, along ``zM``'s
                                       axis (m; may be negative)
``axial_force``   ``axial_force``      ``N``: constant axial force through S, tension positive (N);
                                       needs ``area`` (Wagner's term ``N (Jy + Jz)/A theta'^2``)
``area``          (data only)          ``A``: the section's area (m^2)
``density``       ``rotary_inertia``   ``varrho``: the material's density (kg/m^3): rotary inertia of
                                       bending and warping inertia ``varrho Jy, varrho Jz, varrho CM``
================  ===================  ==========================================================

A term is *in force* (:attr:`ModelTerms.names`) when its data make it contribute: ``z_G != 0``,
``N != 0``, a density given.  So ``mass_centre = "0 m"`` or ``axial_force = "0 N"`` is the
paper's model exactly (the same kernels, the same numbers).  No equation is solved here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from fractions import Fraction

from ftvib.derivation import cases
from ftvib.model.errors import InputError

#: The names of the optional terms (:data:`ftvib.derivation.cases.TERM_NAMES`).
TERM_NAMES: tuple[str, ...] = tuple(cases.TERM_NAMES)

#: ``[model]`` key -> (unit kind, what it is); the order of messages and of the output.
MODEL_FIELDS: Mapping[str, tuple[str, str]] = {
    "mass_centre": ("length", "height of the mass centre above the centroid S (along zM)"),
    "axial_force": ("force", "constant axial force through S, tension positive"),
    "area": ("area", "area of the section (for Wagner's term of the axial force)"),
    "density": ("density", "density of the material (rotary and warping inertia)"),
}

#: The keys whose value may be ``"section"`` (taken from the ``[section]`` table).
FROM_SECTION = ("mass_centre", "area")


@dataclass(frozen=True)
class ModelTerms:
    """The data of the optional energy terms (SI floats; ``None``: key not given).

    Attributes
    ----------
    mass_centre : float or None
        ``z_G`` in m, signed like ``zM``.
    axial_force : float or None
        ``N`` in N, tension positive.
    area : float or None
        ``A`` in m^2, positive.
    density : float or None
        ``varrho`` in kg/m^3, positive.
    from_section : tuple of str
        The keys whose value was computed from ``[section]`` (of :data:`FROM_SECTION`).
    exact : Mapping
        Exact values of the keys written as decimal numbers (for the mpmath routes).

    Raises
    ------
    InputError
        Naming ``model.<key>``: a value that is not finite, an area or density that is not
        positive, an axial force without an area.
    """

    mass_centre: float | None = None
    axial_force: float | None = None
    area: float | None = None
    density: float | None = None
    from_section: tuple[str, ...] = ()
    exact: Mapping[str, Fraction] = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self) -> None:
        """Check each value and the combination (an axial force needs the area)."""
        for key in MODEL_FIELDS:
            value = getattr(self, key)
            if value is None:
                continue
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise InputError(f"model.{key}", "must be a real number")
            if not math.isfinite(value):
                raise InputError(f"model.{key}", "must be finite")
            if key in ("area", "density") and not value > 0:
                raise InputError(f"model.{key}", f"must be positive (got {value!r})")
        if self.axial_force is not None and self.area is None:
            raise InputError(
                "model.axial_force",
                "needs the section's area for Wagner's term: add area = \"<area> m^2\" "
                '(or area = "section" with a [section] table)',
            )
        for key in self.from_section:
            if key not in FROM_SECTION:
                raise InputError(f"model.{key}", "cannot be taken from [section]")

    @property
    def names(self) -> frozenset[str]:
        """The derivation's names of the terms in force (:data:`TERM_NAMES`)."""
        on = {
            "mass_centre": bool(self.mass_centre),
            "axial_force": bool(self.axial_force),
            "rotary_inertia": self.density is not None,
        }
        return frozenset(name for name in TERM_NAMES if on[name])

    def args(self) -> tuple[float, float, float, float]:
        """Return the packed model data every model kernel takes: ``(zG, N, A, varrho)``.

        A term not in force contributes 0 (its kernels do not read its data; ``A = 1`` is
        a placeholder only read together with ``N``).
        """
        return (
            self.mass_centre or 0.0,
            self.axial_force or 0.0,
            self.area if self.area is not None else 1.0,
            self.density if self.density is not None else 0.0,
        )

    def as_dict(self) -> dict[str, object]:
        """Return the terms in force and the data given (SI), for ``--json`` and the output."""
        return {
            "terms": sorted(self.names, key=TERM_NAMES.index),
            **{k: getattr(self, k) for k in MODEL_FIELDS if getattr(self, k) is not None},
            "from_section": list(self.from_section),
        }
