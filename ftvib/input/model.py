"""The ``[model]`` table of an input file, read into a :class:`~ftvib.model.terms.ModelTerms`.

Syntax (every key optional; each switches on one term of the energy functional beyond the
paper's model, :mod:`ftvib.model.terms`)::

    [model]
    mass_centre = "0.287 m"      # height of the mass centre G above S (along zM), or "section"
    axial_force = "-20 MN"       # constant axial force through S, tension positive
    area = "0.62 m^2"            # needed by axial_force (Wagner's term), or "section"
    density = "7850 kg/m^3"      # rotary inertia of bending and warping inertia

With a ``[section]`` table, ``mass_centre = "section"`` takes the height of the mass centre
above S that the section's masses give, ``area = "section"`` the area of its plates.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

import numpy as np

from ftvib.codegen import kernel
from ftvib.derivation.cases import model_tag
from ftvib.input.fields import quantity, reject_unknown
from ftvib.model.beam import BEAM_FIELDS, Beam
from ftvib.model.errors import InputError
from ftvib.model.terms import FROM_SECTION, MODEL_FIELDS, ModelTerms
from ftvib.model.units import SI_UNITS, exact_quantity

_EXAMPLES = {
    "mass_centre": '"0.287 m"',
    "axial_force": '"-20 MN"',
    "area": '"0.62 m^2"',
    "density": '"7850 kg/m^3"',
}


def _from_section(key: str, section: Any) -> float:
    """Return the value of ``key`` computed from the ``[section]`` table (a SectionInput)."""
    if section is None:
        raise InputError(f"model.{key}", '= "section" needs a [section] table')
    return float(section.mass.offset if key == "mass_centre" else section.props.A)


def parse_model(table: object, section: Any = None) -> ModelTerms:
    """Parse the ``[model]`` table (syntax: module docstring).

    Parameters
    ----------
    table
        The TOML table.
    section
        The parsed ``[section]`` table (:class:`ftvib.crosssection.SectionInput`), or None.

    Raises
    ------
    InputError
        Naming ``model`` or ``model.<key>``: an unknown key, a value without a unit or of
        the wrong kind, ``"section"`` without a ``[section]`` table, a negative area, an
        axial force without an area.
    """
    if not isinstance(table, dict):
        raise InputError("model", "must be a table: write [model] followed by key = value lines")
    reject_unknown("model", table, tuple(MODEL_FIELDS), "key", prefix="model.")
    values: dict[str, float] = {}
    exact: dict[str, Fraction] = {}
    taken: list[str] = []
    for key, (kind, _meaning) in MODEL_FIELDS.items():
        if key not in table:
            continue
        raw = table[key]
        if key in FROM_SECTION and isinstance(raw, str) and raw.strip() == "section":
            values[key] = _from_section(key, section)
            taken.append(key)
            continue
        field = f"model.{key}"
        example = f"{key} = {_EXAMPLES[key]} (SI: {SI_UNITS[kind].replace('**', '^')})"
        values[key] = quantity(raw, kind, field, example, f"with a unit of {kind}")
        exact[key] = exact_quantity(raw, kind, field)
    return ModelTerms(**values, from_section=tuple(taken), exact=exact)  # type: ignore[arg-type]


def require_paper_model(model: ModelTerms | None, command: str) -> None:
    """Refuse ``[model]`` terms in force for a ``command`` that uses only the paper's functional.

    Raises
    ------
    InputError
        With field ``model``, naming the terms in force.
    """
    if model is None or not model.names:
        return
    terms = ", ".join(sorted(model.names))
    raise InputError(
        "model",
        f"`ftvib {command}` uses only the paper's energy functional; it cannot yet use the "
        f"[model] terms {terms}",
    )


#: Half-wave numbers searched for the lowest buckling load of the sine modes.
BUCKLING_MODES = 8


def _stable(beam: Beam, model: ModelTerms, axial_force: float) -> bool:
    """Whether every sine mode on forks has ``omega^2 > 0`` under ``axial_force``.

    ``omega^2`` of the vertical modes and the lower root of the coupled ones (kernels
    ``omega_k2@<tag>``, ``omega2_coupled@<tag>``, :mod:`ftvib.codegen.specs`) for
    ``n = 1..BUCKLING_MODES``: zero at a buckling load, negative beyond it.
    """
    tag = model_tag(model.names)
    zG, _, A, varrho = model.args()
    args = (*(getattr(beam, name) for name in BEAM_FIELDS), zG, axial_force, A, varrho)
    n = np.arange(1, BUCKLING_MODES + 1)
    vertical = np.asarray(kernel(f"omega_k2@{tag}")(n, args))
    lower = np.asarray(kernel(f"omega2_coupled@{tag}")(n, args)[0])
    return bool(np.all(vertical > 0) and np.all(lower > 0))


def check_model(beam: Beam, model: ModelTerms | None) -> None:
    """Check the ``[model]`` data against the beam: the mass centre, then buckling.

    ``ThetaM`` is the polar mass moment about S, so the one about the mass centre G,
    ``ThetaM - m zG^2``, must be positive (else the mass matrix is not positive definite);
    then :func:`check_buckling`.

    Raises
    ------
    InputError
        Naming ``model.mass_centre`` or ``model.axial_force``.
    """
    if model is None:
        return
    zG = model.mass_centre or 0.0
    if not beam.ThetaM > beam.m * zG * zG:
        raise InputError(
            "model.mass_centre",
            f"{zG!r} m puts the mass centre so far from S that the polar mass moment about it, "
            f"ThetaM - m zG^2 = {beam.ThetaM - beam.m * zG * zG:.6g} kg m, is not positive "
            "(ThetaM is the moment about S)",
        )
    check_buckling(beam, model)


def check_buckling(beam: Beam, model: ModelTerms | None) -> None:
    """Refuse an axial compression at or above the lowest buckling load (fork supports).

    The buckling load is where the lowest squared frequency of the sine modes reaches zero
    (Euler's load for ``w``, the flexural-torsional load for ``(v, theta)``); it is found by
    bisection on ``N`` with the model's own kernels, so no buckling formula is typed here.

    Raises
    ------
    InputError
        Naming ``model.axial_force``, with the buckling load.
    """
    if model is None or "axial_force" not in model.names or model.axial_force is None:
        return
    if model.axial_force > 0 or _stable(beam, model, model.axial_force):
        return
    low, high = 0.0, model.axial_force  # stable at low, buckled at high (both <= 0)
    for _ in range(200):
        mid = (low + high) / 2
        if mid in (low, high):
            break
        low, high = (mid, high) if _stable(beam, model, mid) else (low, mid)
    raise InputError(
        "model.axial_force",
        f"a compression of {-model.axial_force:.6g} N is at or above the lowest buckling load of "
        f"the beam on forks, {-high:.6g} N (the lowest squared frequency of the sine modes "
        "reaches zero there)",
    )
