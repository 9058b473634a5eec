"""Fuzz of the ``[loads]`` table: a Convoy or an InputError, nothing else.

Properties (hypothesis, fixed seed via the ``ci`` profile, bounded):

* :func:`ftvib.input.loads.parse_loads` on tables built from valid and invalid keys and hostile
  values (bare numbers, wrong units, non-finite and huge quantities, wrong TOML types)
  returns a :class:`ftvib.loads.axles.Convoy` or raises :class:`InputError` whose field starts
  with ``loads``;
* every parsed convoy has axles with finite loads > 0 and offsets >= 0, the front axle at
  offset 0, and its response at midspan (8 half-wave numbers) is finite or refused with an
  InputError (e.g. a history too long for double precision).
"""

from __future__ import annotations

import math

from hypothesis import given, settings
from hypothesis import strategies as st

from ftvib import paper_beam
from ftvib.input.loads import parse_loads
from ftvib.loads.axles import Convoy
from ftvib.loads.response import convoy_response
from ftvib.model.errors import InputError

quantity = st.one_of(
    st.sampled_from(["110 kN", "1.2 m", "0 m", "20 m/s", "-3 m", "1e300 m", "nan m", "5 s", "kN"]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-5, 5),
    st.booleans(),
    st.just([]),
    st.just({}),
)
axle = st.dictionaries(st.sampled_from(["P", "spacing", "e", "x"]), quantity, max_size=4)
good_axle = st.fixed_dictionaries(
    {"P": st.sampled_from(["50 kN", "300 kN", "8 kip"])},
    optional={
        "spacing": st.sampled_from(["1.2 m", "4.3 m", "0 m"]),
        "e": st.sampled_from(["1 m", "-2 m"]),
    },
)
vehicle = st.dictionaries(
    st.sampled_from(["preset", "axles", "e", "gap", "offset", "scale", "name", "lane"]),
    st.one_of(
        quantity,
        st.sampled_from(["tandem", "h20", "tandm", "lm1-tandem"]),
        st.lists(st.one_of(axle, good_axle), max_size=4),
        st.floats(0.1, 3.0),
    ),
    max_size=5,
)
loads = st.dictionaries(
    st.sampled_from(["speed", "vehicle", "presets", "sped"]),
    st.one_of(quantity, st.lists(vehicle, max_size=4), vehicle),
    max_size=3,
)


@settings(max_examples=300)
@given(loads)
def test_parse_loads_value_or_input_error(table: dict) -> None:
    try:
        cv = parse_loads(table)
    except InputError as exc:
        assert exc.field.startswith("loads"), exc.field
        return
    assert isinstance(cv, Convoy)
    axles = cv.axles
    assert all(math.isfinite(a.P) and a.P > 0 and a.offset >= 0 for a in axles)
    assert min(a.offset for a in axles) == 0.0


@settings(max_examples=25)
@given(
    st.lists(
        st.fixed_dictionaries(
            {"axles": st.lists(good_axle, min_size=1, max_size=3)},
            optional={
                "gap": st.sampled_from(["0 m", "3 m", "25 m"]),
                "e": st.sampled_from(["1.5 m"]),
            },
        ),
        min_size=1,
        max_size=3,
    ),
    st.sampled_from(["5 m/s", "20 m/s", "90 m/s"]),
)
def test_parsed_convoys_give_finite_responses(vehicles: list[dict], speed: str) -> None:
    for i, v in enumerate(vehicles):
        v["axles"][0].pop("spacing", None)
        for a in v["axles"][1:]:
            a.setdefault("spacing", "1 m")
        if i == 0:
            v.pop("gap", None)
        else:
            v.setdefault("gap", "2 m")
    cv = parse_loads({"speed": speed, "vehicle": vehicles})
    try:
        r = convoy_response(paper_beam(), cv, modes=8)
    except InputError as exc:
        assert exc.field == "load"
        return
    for q in ("w", "v", "theta"):
        assert all(math.isfinite(r.extremes[q].of(k).value) for k in ("max", "min"))
