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

from ftvib.input.fields import quantity, reject_unknown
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
