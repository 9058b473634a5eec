"""Fuzz of the unit parser and the TOML input files: a value or an InputError, nothing else.

Properties (hypothesis, fixed seed, bounded):

* :func:`ftvib.model.units.parse_quantity` on arbitrary text, and on text built from a grammar of
  numbers (finite, huge, tiny, non-finite, malformed) and unit expressions (known units,
  powers, products, arithmetic, unknown names), returns a finite float or raises
  :class:`InputError` naming the field, quickly (pint evaluates arithmetic: an exponent
  tower must not hang);
* :func:`ftvib.input.config.parse_config` on mutated input files (a value replaced by hostile
  text, keys added, removed, renamed or retyped, tables added, text spliced) and on
  arbitrary text, and :func:`ftvib.input.config.load_config` on arbitrary bytes, return a config
  or raise :class:`InputError`;
* every config that loads gives frequencies that are finite and positive, or an
  :class:`InputError` (the guards of :mod:`ftvib.free.closed_form`): absurd magnitudes are never
  turned into NaN, inf or 0.
"""

from __future__ import annotations

import math
import time
import tomllib
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from physical import examples

from ftvib.free.frequencies import coupled_frequencies, vertical_frequencies
from ftvib.input.config import default_config_text, load_config, parse_config
from ftvib.model.beam import BEAM_FIELDS
from ftvib.model.errors import InputError
from ftvib.model.units import DIMENSIONS, parse_quantity

KINDS = sorted(DIMENSIONS)

number_text = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**30), 10**30).map(str),
    st.sampled_from(
        [
            "nan",
            "inf",
            "-inf",
            "Infinity",
            "1e999",
            "-1e-999",
            "1e-320",
            "0",
            "-0",
            ".5",
            "5.",
            "1e",
            "e5",
            "0x1p3",
            "1_000",
            "١٢",
            "--1",
            "+1",
            "1e+308",
            "4.9e-324",
        ]
    ),  # fmt: skip
)
unit_name = st.sampled_from(
    ["m", "mm", "km", "s", "kp", "N", "kN", "Pa", "GPa", "kg", "t", "lb", "ft", "in", "µm",
     "furlong", "pi", "percent", "degC", "rad", "kilogram_force", "nope", "m2", "", "%"]
)  # fmt: skip
unit_text = st.recursive(
    unit_name,
    lambda inner: st.one_of(
        st.tuples(inner, st.sampled_from(["*", "/", " ", "·"]), inner).map("".join),
        st.tuples(
            inner,
            st.sampled_from(["^", "**"]),
            st.sampled_from(["2", "-4", "(6)", "(-1)", "13", "0.5", "(10**10**10)", "99", "x"]),
        ).map("".join),  # fmt: skip
        inner.map(lambda u: f"({u})"),
    ),
    max_leaves=6,
)


def assert_value_or_input_error(text: str, kind: str) -> None:
    start = time.perf_counter()
    try:
        value = parse_quantity(text, kind, "x")
    except InputError as exc:
        assert exc.field == "x" and exc.problem
        assert "\n" not in str(exc) or "\n" in text  # user text is shown escaped (repr)
    else:
        assert isinstance(value, float) and math.isfinite(value)
    # A generous bound; the point is that nothing runs away (10**10**10 would never end).
    assert time.perf_counter() - start < 2.0


@settings(max_examples=examples(300))
@given(st.text(max_size=60), st.sampled_from(KINDS))
def test_parse_quantity_on_arbitrary_text(text: str, kind: str) -> None:
    assert_value_or_input_error(text, kind)


@settings(max_examples=examples(300))
@given(number_text, st.sampled_from(["", " ", "  "]), unit_text, st.sampled_from(KINDS))
def test_parse_quantity_on_numbers_and_units(number: str, sep: str, unit: str, kind: str) -> None:
    assert_value_or_input_error(f"{number}{sep}{unit}", kind)


def test_exponent_tower_is_refused_quickly() -> None:
    """Regression: pint evaluated ``m**(10**10**10)`` (a 10^10-digit integer): a 20-byte
    input file hung the program for ever."""
    for text in ("1 m**(10**10**10)", "1 m^(10)^(10)^(10)", "1 m^99"):
        with pytest.raises(InputError, match="exponent"):
            parse_quantity(text, "length", "x")


@pytest.mark.parametrize("text", ["1 pi*m", "1 m%", "3 percent*m", "2 m2"])
def test_arithmetic_in_units_is_refused(text: str) -> None:
    """Regression: ``pi*m`` was read as 3.14 m and ``m%`` as 0.01 m (pint constants and
    operators in the unit), against the documented 'no arithmetic' rule."""
    with pytest.raises(InputError):
        parse_quantity(text, "length", "x")


def test_cancelled_unknown_unit_is_refused() -> None:
    """Regression (found by the thorough fuzz): ``m*nope/nope`` passed pint's parser (it
    cancels the unknown names) and then raised UndefinedUnitError with a traceback."""
    with pytest.raises(InputError, match="nope"):
        parse_quantity("0.0 m*nope/nope", "area_moment", "x")


@pytest.mark.parametrize("text", ["1 m^(-1)*m^2", "2 (m)", "3 m ^ 2 / m", "4 m**-1 * m**2"])
def test_unit_expressions_still_accepted(text: str) -> None:
    assert parse_quantity(text, "length", "x") == float(text.split()[0])


# ------------------------------------------------------------------ input files

DEFAULT = default_config_text()
DOC = tomllib.loads(DEFAULT)
KEYS = list(BEAM_FIELDS)
HOSTILE_VALUES = st.one_of(
    st.builds(lambda n, u: f"{n} {u}", number_text, unit_text),
    st.text(max_size=40),
    st.sampled_from(["1e300 m", "1e-300 m", "0 m^6", "-1 m^4", "nan kp", "1e80 m", "1 s"]),
)
TOML_VALUES = st.one_of(
    HOSTILE_VALUES.map(lambda s: '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'),
    st.sampled_from(
        [
            "50",
            "5e300",
            "true",
            "[1, 2]",
            "{a = 1}",
            "1979-05-27",
            "inf",
            "nan",
            '"""x"""',
            "'50 m'",
            '"\\u0000"',
            '"\\ud800"',
        ]
    ),  # fmt: skip
)


@st.composite
def mutated_files(draw: st.DrawFn) -> str:
    lines = DEFAULT.splitlines()
    for _ in range(draw(st.integers(1, 3))):
        op = draw(st.sampled_from(["value", "drop", "rename", "add", "table", "splice"]))
        beam_rows = [i for i, s in enumerate(lines) if s.split("=")[0].strip() in KEYS]
        if op == "value" and beam_rows:
            i = draw(st.sampled_from(beam_rows))
            lines[i] = lines[i].split("=")[0] + "= " + draw(TOML_VALUES)
        elif op == "drop" and beam_rows:
            del lines[draw(st.sampled_from(beam_rows))]
        elif op == "rename" and beam_rows:
            i = draw(st.sampled_from(beam_rows))
            name = draw(st.sampled_from(["jz", "J_z", "CM ", "Jz2", '"Jz"', "x" * 300]))
            lines[i] = name + " =" + lines[i].split("=", 1)[1]
        elif op == "add":
            lines.insert(draw(st.integers(0, len(lines))), f"extra = {draw(TOML_VALUES)}")
        elif op == "table":
            lines.append(draw(st.sampled_from(["[beam]", "[report]", "[units]", "[[beam]]"])))
        else:
            i = draw(st.integers(0, len(lines)))
            lines.insert(i, draw(st.text(max_size=30)))
    return "\n".join(lines) + "\n"


def assert_config_or_input_error(text: str) -> None:
    try:
        config = parse_config(text, "fuzz.toml")
    except InputError as exc:
        assert exc.field and exc.problem
        return
    assert_frequencies_or_input_error(config.beam)


def assert_frequencies_or_input_error(beam) -> None:  # noqa: ANN001
    try:
        coupled = coupled_frequencies(beam, 3)
        vertical = vertical_frequencies(beam, 3)
    except InputError as exc:
        assert exc.field == "beam"
        return
    for f in [*coupled, *vertical]:
        assert math.isfinite(f.omega) and f.omega > 0


@settings(max_examples=examples(200))
@given(mutated_files())
def test_mutated_input_files(text: str) -> None:
    assert_config_or_input_error(text)


@settings(max_examples=examples(100))
@given(st.text(max_size=400))
def test_arbitrary_text_as_input_file(text: str) -> None:
    assert_config_or_input_error(text)


@settings(max_examples=examples(60))
@given(
    st.fixed_dictionaries(
        {
            k: st.sampled_from(["1e300", "1e-300", "1e150", "1e-150", "1", "1e30", "1e-30"])
            for k in KEYS
        }  # fmt: skip
    )
)
def test_absurd_magnitudes_in_files(exponents: dict[str, str]) -> None:
    """Every field at an absurd magnitude (SI): exact frequencies or a refusal."""
    rows = [f'{k} = "{exponents[k]} {BEAM_FIELDS[k][1] if k != "zM" else "m"}"' for k in KEYS]
    assert_config_or_input_error("[beam]\n" + "\n".join(rows) + "\n")


def test_arbitrary_bytes_as_input_file(tmp_path_factory: pytest.TempPathFactory) -> None:
    folder = tmp_path_factory.mktemp("bytes")

    @settings(max_examples=examples(60))
    @given(st.one_of(st.binary(max_size=300), mutated_files().map(str.encode)))
    def fuzz(data: bytes) -> None:
        path = Path(folder) / "in.toml"
        path.write_bytes(data)
        try:
            config = load_config(path)
        except InputError as exc:
            assert exc.field and exc.problem
            return
        assert_frequencies_or_input_error(config.beam)

    fuzz()
