"""Fuzz of the ``[section]`` table: a config or an InputError, nothing else.

Properties (hypothesis, fixed seed, bounded): a shape table with one value replaced by
hostile text or a TOML value of another type, and random plate sets (mirrored or not,
any magnitudes) either load, with finite properties and ``Beam`` fields, or raise
:class:`~ftvib.model.errors.InputError` naming a ``section`` field.
"""

from __future__ import annotations

import math

from hypothesis import given, settings
from hypothesis import strategies as st
from physical import examples
from sections import BEAM_TOML, GIRDER_DIMENSIONS

from ftvib.input.config import parse_config
from ftvib.model.errors import InputError

BEAM = BEAM_TOML
KEYS = {k: v for k, v in GIRDER_DIMENSIONS.items() if k != "shape"}
hostile = st.one_of(
    st.sampled_from(['"0 m"', '"-1 m"', '"1e308 m"', '"1e-300 m"', '"nan m"', '"1 kg"', "3",
                     "true", '["1 m"]', "{a = 1}", '"m"', '""', '"1e4 km"']),
    st.floats(allow_nan=False, allow_infinity=False).map(lambda x: f'"{x!r} m"'),
)  # fmt: skip


def _outcome(text: str) -> None:
    try:
        config = parse_config(text, "fuzz.toml")
    except InputError as exc:
        assert exc.field.startswith(("section", "beam")), exc.field
        return
    for value in config.beam.as_dict().values():
        assert math.isfinite(value)
    assert math.isfinite(config.section.coupling)


@settings(max_examples=examples(60))
@given(st.sampled_from(sorted(KEYS)), hostile)
def test_hostile_dimension(key: str, value: str) -> None:
    lines = [f'{k} = {value if k == key else repr(v).replace(chr(39), chr(34))}'
             for k, v in KEYS.items()]  # fmt: skip
    _outcome(BEAM + '[section]\nshape = "I"\n' + "\n".join(lines) + "\n")


coordinate = st.one_of(
    st.floats(-5.0, 5.0, allow_nan=False), st.sampled_from([0.0, 1e-12, 1e5, -1e5, 1e-200])
)
plate = st.tuples(coordinate, coordinate, coordinate, coordinate, st.floats(1e-9, 0.5))


@settings(max_examples=examples(80))
@given(st.lists(plate, min_size=1, max_size=5), st.booleans())
def test_random_plates(plates: list[tuple[float, ...]], mirror: bool) -> None:
    entries = list(plates)
    if mirror:
        entries += [(-ya, za, -yb, zb, t) for ya, za, yb, zb, t in plates]
    body = "".join(
        f'[[section.plate]]\nfrom = ["{ya!r} m", "{za!r} m"]\nto = ["{yb!r} m", "{zb!r} m"]\n'
        f't = "{t!r} m"\n'
        for ya, za, yb, zb, t in entries
    )
    _outcome(BEAM + '[section]\nshape = "plates"\n' + body)
