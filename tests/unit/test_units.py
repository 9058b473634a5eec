"""Unit tests of :mod:`ftvib.model.units`: the kilopond and the "<number> <unit>" grammar.

Coverage: 1 kp = 9.80665 N exactly (definition of the kilogram-force, CGPM 1901); the
paper's technical units (kp/m^2, kp/cm^2, kp s^2/m^2, kp s^2) against hand conversions;
bare numbers rejected naming the expected unit; wrong dimensions, non-finite values,
arithmetic and malformed text rejected.
"""

from __future__ import annotations

import pytest

from ftvib.model.errors import InputError
from ftvib.model.units import KP, parse_quantity, registry


def test_kp_is_exactly_9_80665_newton() -> None:
    assert KP == 9.80665
    assert parse_quantity("1 kp", "force", "P") == 9.80665
    assert parse_quantity("1500 kp", "force", "P") == 1500 * 9.80665
    assert registry().Quantity(1, "kp").to("N").magnitude == 9.80665


def test_kp_per_cm2_equals_1e4_kp_per_m2() -> None:
    # 1 cm^2 = 1e-4 m^2, so 2.1e6 kp/cm^2 = 2.1e10 kp/m^2 (the paper's assumed steel E).
    a = parse_quantity("2.1e6 kp/cm^2", "stress", "beam.E")
    b = parse_quantity("2.1e10 kp/m^2", "stress", "beam.E")
    assert a == b == 2.1e10 * 9.80665


@pytest.mark.parametrize(
    ("text", "kind", "expected"),
    [
        ("2512 kp*s^2/m^2", "line_mass", 2512 * 9.80665),  # kp s^2/m^2 = 9.80665 kg/m
        ("2512 kp s^2 / m^2", "line_mass", 2512 * 9.80665),
        ("1476.6 kp*s^2", "line_inertia", 1476.6 * 9.80665),  # kp s^2 = 9.80665 kg m
        ("50 m", "length", 50.0),
        ("50m", "length", 50.0),
        ("-1.376 m", "length", -1.376),
        ("6e-5 m^4", "area_moment", 6e-5),
        ("0.88 m**6", "warping", 0.88),
        ("1 GPa", "stress", 1e9),
        ("72 km/h", "speed", 20.0),
    ],
)
def test_parse_to_si(text: str, kind: str, expected: float) -> None:
    assert parse_quantity(text, kind, "x") == pytest.approx(expected, rel=1e-15, abs=0)


@pytest.mark.parametrize(
    ("kind", "unit"),
    [("length", "m"), ("stress", "Pa"), ("line_mass", "kg/m"), ("area_moment", "m**4")],
)
def test_bare_number_names_the_expected_unit(kind: str, unit: str) -> None:
    with pytest.raises(InputError) as info:
        parse_quantity("50", kind, "beam.x")
    assert info.value.field == "beam.x"
    assert "no unit" in info.value.problem
    assert unit in info.value.problem
    assert kind in info.value.problem


def test_non_string_rejected() -> None:
    with pytest.raises(InputError, match="string"):
        parse_quantity(50.0, "length", "beam.span")


@pytest.mark.parametrize(
    ("text", "kind"),
    [
        ("50 s", "length"),
        ("2512 kp", "line_mass"),  # a force, not a mass per length
        ("2.1e10 kp/m", "stress"),
        ("1 m^3", "area_moment"),
        ("50 dimensionless", "length"),
    ],
)
def test_wrong_dimension_rejected(text: str, kind: str) -> None:
    with pytest.raises(InputError) as info:
        parse_quantity(text, kind, "beam.q")
    assert info.value.field == "beam.q"


@pytest.mark.parametrize(
    "text",
    ["", "m", "abc", "2*3 m", "50 m / 2", "5 e3 m", "nanometer", "__import__('os') m", "50 %"],
)
def test_malformed_rejected(text: str) -> None:
    with pytest.raises(InputError):
        parse_quantity(text, "length", "beam.span")


@pytest.mark.parametrize("text", ["nan m", "inf m", "-Infinity m", "1e400 m"])
def test_non_finite_rejected(text: str) -> None:
    with pytest.raises(InputError, match="finite"):
        parse_quantity(text, "length", "beam.span")


def test_too_long_rejected() -> None:
    with pytest.raises(InputError, match="too long"):
        parse_quantity("1" * 300 + " m", "length", "beam.span")


def test_accepted_units_have_the_factors_of_pints_full_registry() -> None:
    """ftvib's registry holds a subset of pint's definitions (``ftvib/data/units.txt``):
    every unit in it, alone and with each prefix, converts to SI by exactly the factor of
    pint's full default registry (the kilopond as its ``kilogram_force``)."""
    import pint

    from ftvib.model.units import registry

    ours = registry()
    full = pint.UnitRegistry()
    names = [n for n in ours._units if not n.startswith("_")]
    assert {"kilopond", "kp", "meter", "newton", "pound_force", "kip", "psi"} <= set(names)
    checked = 0
    for name in names:
        for prefix in ("", "milli", "kilo"):
            unit = prefix + name
            dims = ours.Quantity(1.0, unit).dimensionality
            si = " * ".join(
                f"{base} ** {dims.get(dim, 0)}"
                for dim, base in (("[length]", "m"), ("[mass]", "kg"), ("[time]", "s"))
            )
            ref_name = unit.replace("kilopond", "kilogram_force")
            if ref_name in ("kp", "millikp", "kilokp"):
                ref_name = ref_name.replace("kp", "kilogram_force")
            mine = ours.Quantity(1.0, unit).to(si).magnitude
            theirs = full.Quantity(1.0, ref_name).to(si).magnitude
            assert mine == theirs, unit
            checked += 1
    assert checked > 100


def test_unknown_unit_is_refused_cleanly() -> None:
    """A unit outside the accepted list (a furlong) is refused naming the field."""
    from ftvib.model.errors import InputError
    from ftvib.model.units import parse_quantity

    with pytest.raises(InputError) as err:
        parse_quantity("5 furlong", "length", "beam.span")
    assert err.value.field == "beam.span" and "furlong" in str(err.value)
