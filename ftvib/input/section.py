"""The ``[section]`` table of an input file: a cross-section from its geometry.

A shape with its dimensions (each ``"<number> <unit>"``)::

    [section]
    shape = "I"                  # "I", "T", "channel", "U" or "plates"
    depth = "1860 mm"
    top_width = "400 mm"
    top_thickness = "25 mm"
    bottom_width = "700 mm"
    bottom_thickness = "35 mm"
    web_thickness = "14 mm"
    density = "7850 kg/m^3"      # optional (default: steel, 7850 kg/m^3)

    [[section.mass]]             # optional, any number: non-structural mass per length
    name = "deck"
    mass = "2500 kg/m"           # total of the entry
    z = "2.0 m"                  # height of its centre (the section's z, upward)
    y = ["-1.5 m", "1.5 m"]      # optional: two halves, symmetric about the axis
    width = "3 m"                # optional: a uniform strip (own polar m width^2 / 12)
    # polar = "100 kg*m"         # or its own polar mass moment (not both)

The keys of each shape are :data:`ftvib.crosssection.shapes.SHAPE_KEYS`; ``T`` also takes
``flange = "top" | "bottom"`` and ``channel`` ``opening = "down" | "up"`` (defaults: the
first).  A general open section is ``shape = "plates"`` with one ``[[section.plate]]`` per
plate: ``from = ["<y>", "<z>"]``, ``to = ["<y>", "<z>"]`` (centre-line end points) and
``t = "<thickness>"``.  Every bad input raises :class:`~ftvib.model.errors.InputError` naming the
key (``section.top_thickness``, ``section.plate[2].t``, ``section.mass[1].z``).

No equation of the paper is implemented here: the table gives the plates (from which
``Jy, Jz, Jd, CM, zM`` of the paper's Eqs. 4a-c and 5a-c are computed), the density and
the non-structural masses (from which ``m`` and ``ThetaM`` of Eqs. 5a-c are computed);
:func:`ftvib.input.section.parse_section` then puts these seven values in ``[beam]``.
"""

from __future__ import annotations

from typing import Any

from ftvib.crosssection import SectionInput, section_input, thin_walled_properties
from ftvib.crosssection.geometry import MAX_PLATES, Plate
from ftvib.crosssection.mass import STEEL_DENSITY, ExtraMass
from ftvib.crosssection.shapes import BUILDERS, SHAPE_KEYS, SHAPE_OPTIONS
from ftvib.input import fields
from ftvib.input.fields import reject_unknown
from ftvib.model.errors import InputError
from ftvib.model.units import SI_UNITS

#: The ``shape`` values.
SHAPES = (*SHAPE_KEYS, "plates")
_COMMON = ("shape", "density", "mass")
_MASS_KEYS = ("name", "mass", "z", "y", "width", "polar")
_PLATE_KEYS = ("from", "to", "t")
#: Largest number of ``[[section.mass]]`` entries.
MAX_MASSES = 50


def quantity(value: object, kind: str, field: str) -> float:
    """``value`` (a ``"<number> <unit>"`` string) in SI, with a hint for a bare number."""
    number = value if isinstance(value, (int, float)) and not isinstance(value, bool) else 1
    return fields.quantity(value, kind, field, f'"{number} {SI_UNITS[kind].replace("**", "^")}"')


def parse_shape(table: dict[str, Any]) -> tuple[str, dict[str, Any], list[Plate]]:
    """Parse the shape name, its dimensions/options (SI floats and strings) and its plates."""
    if "shape" not in table:
        raise InputError("section.shape", f"missing; one of {', '.join(map(repr, SHAPES))}")
    shape = table["shape"]
    if not isinstance(shape, str) or shape not in SHAPES:
        raise InputError(
            "section.shape", f"must be one of {', '.join(map(repr, SHAPES))} (got {shape!r})"
        )
    if shape == "plates":
        reject_unknown("section", table, (*_COMMON, "plate"), "key", prefix="section.")
        return shape, {}, _parse_plates(table.get("plate"))
    keys = SHAPE_KEYS[shape]
    option = SHAPE_OPTIONS.get(shape)
    allowed = (*_COMMON, *keys, *((option[0],) if option else ()))
    reject_unknown("section", table, allowed, "key", prefix="section.")
    missing = [k for k in keys if k not in table]
    if missing:
        raise InputError(
            f"section.{missing[0]}", f'missing ({keys[missing[0]]}); e.g. {missing[0]} = "20 mm"'
        )
    dims: dict[str, Any] = {k: quantity(table[k], "length", f"section.{k}") for k in keys}
    if option:
        name, choices = option
        value = table.get(name, choices[0])
        if value not in choices:
            raise InputError(
                f"section.{name}", f"must be one of {', '.join(map(repr, choices))} (got {value!r})"
            )
        dims[name] = value
    return shape, dims, BUILDERS[shape](**dims)


def _point(value: object, field: str) -> tuple[float, float]:
    if not isinstance(value, list) or len(value) != 2:
        raise InputError(field, 'must be a pair ["<y> m", "<z> m"]')
    return quantity(value[0], "length", field), quantity(value[1], "length", field)


def _parse_plates(entries: object) -> list[Plate]:
    if entries is None:
        raise InputError("section.plate", "missing; give one [[section.plate]] per plate")
    if not isinstance(entries, list) or not all(isinstance(e, dict) for e in entries):
        raise InputError("section.plate", "must be an array of tables: write [[section.plate]]")
    if not entries or len(entries) > MAX_PLATES:
        raise InputError("section.plate", f"needs 1 to {MAX_PLATES} plates (got {len(entries)})")
    plates = []
    for i, entry in enumerate(entries, 1):
        field = f"section.plate[{i}]"
        reject_unknown(field, entry, _PLATE_KEYS, "key", prefix=f"{field}.")
        for k in _PLATE_KEYS:
            if k not in entry:
                raise InputError(f"{field}.{k}", "missing")
        t = quantity(entry["t"], "length", f"{field}.t")
        plates.append(
            Plate(_point(entry["from"], f"{field}.from"), _point(entry["to"], f"{field}.to"), t)
        )
    return plates


def parse_density(table: dict[str, Any]) -> float:
    """``section.density`` in kg/m^3 (default :data:`STEEL_DENSITY`)."""
    if "density" not in table:
        return STEEL_DENSITY
    value = quantity(table["density"], "density", "section.density")
    if not value > 0:
        raise InputError("section.density", "must be positive")
    return value


def parse_masses(entries: object, axis_y: float) -> tuple[ExtraMass, ...]:
    """Parse the ``[[section.mass]]`` entries (``y`` pairs must be symmetric about ``axis_y``)."""
    if entries is None:
        return ()
    if not isinstance(entries, list) or not all(isinstance(e, dict) for e in entries):
        raise InputError("section.mass", "must be an array of tables: write [[section.mass]]")
    if len(entries) > MAX_MASSES:
        raise InputError("section.mass", f"at most {MAX_MASSES} entries (got {len(entries)})")
    out = []
    for i, e in enumerate(entries, 1):
        field = f"section.mass[{i}]"
        reject_unknown(field, e, _MASS_KEYS, "key", prefix=f"{field}.")
        for k in ("mass", "z"):
            if k not in e:
                raise InputError(f"{field}.{k}", "missing")
        name = e.get("name", f"mass {i}")
        if not isinstance(name, str) or not name.strip() or len(name) > 60:
            raise InputError(f"{field}.name", "must be a non-empty string of at most 60 characters")
        mass = quantity(e["mass"], "line_mass", f"{field}.mass")
        if not mass > 0:
            raise InputError(f"{field}.mass", "must be positive")
        z = quantity(e["z"], "length", f"{field}.z")
        y = 0.0
        if "y" in e:
            y1, y2 = _point(e["y"], f"{field}.y")
            d1, d2 = y1 - axis_y, y2 - axis_y
            if abs(d1 + d2) > 1e-9 * max(abs(d1), abs(d2), 1e-300):
                raise InputError(
                    f"{field}.y",
                    f"the two positions must be symmetric about the axis y = {axis_y:.6g} m "
                    "(a mass on one side would make the section unsymmetric)",
                )
            y = abs(d1)
        if "width" in e and "polar" in e:
            raise InputError(f"{field}.polar", "give width or polar, not both")
        polar = 0.0
        if "width" in e:
            w = quantity(e["width"], "length", f"{field}.width")
            if not w > 0:
                raise InputError(f"{field}.width", "must be positive")
            polar = mass * w**2 / 12
        if "polar" in e:
            polar = quantity(e["polar"], "line_inertia", f"{field}.polar")
            if polar < 0:
                raise InputError(f"{field}.polar", "must not be negative")
        out.append(ExtraMass(name=name.strip(), mass=mass, z=z, y=y, polar=polar))
    return tuple(out)


def parse_section(table: object) -> tuple[SectionInput, dict[str, float]]:
    """Parse ``[section]``: return the section input and ``{Jy, Jz, Jd, CM, zM, m, ThetaM}`` in SI.

    Raises
    ------
    InputError
        Naming the offending key (see :mod:`ftvib.input.section`).
    """
    if not isinstance(table, dict):
        raise InputError(
            "section", "must be a table: write [section] followed by key = value lines"
        )
    shape, dims, plates = parse_shape(table)
    density = parse_density(table)
    props = thin_walled_properties(plates)
    extras = parse_masses(table.get("mass"), props.yS)
    section = section_input(shape, plates, dims, density, extras, props)
    return section, section.fields()
