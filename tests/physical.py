"""Hypothesis strategies for physical beams and loads, shared by the property tests.

Two families of beams:

* *sections*: monosymmetric I-girders and U-girders (:mod:`sections`) with plate sizes drawn
  over the range of steel bridge and building girders (flanges 0.1-1.5 m wide, 6-80 mm
  thick, webs 0.3-4 m deep, spans 5-150 m), so every property is consistent with the
  others (``Jd``, ``CM``, ``zM`` and ``ThetaM`` follow from the plates);
* *scaled*: the paper's bridge with each field multiplied by an independent factor in
  ``[1/5, 5]`` (log-uniform) and ``zM`` of either sign, for combinations no real section
  has.

:func:`examples` scales a test's number of examples with the active hypothesis profile
(``ci``: as given; ``thorough``: 20 times as many), so the CI run stays bounded.
"""

from __future__ import annotations

import math
import os

from hypothesis import strategies as st
from sections import channel, monosymmetric_i

from ftvib.model.beam import BEAM_FIELDS, Beam, MovingLoad, paper_beam


def examples(n: int) -> int:
    """``n`` examples in CI; 20 ``n`` with ``HYPOTHESIS_PROFILE=thorough``."""
    return n * 20 if os.environ.get("HYPOTHESIS_PROFILE") == "thorough" else n


def log_uniform(lo: float, hi: float) -> st.SearchStrategy[float]:
    """Floats ``lo * (hi/lo)**u`` with ``u`` uniform in [0, 1] (a ratio drawn evenly in decades)."""
    a, b = math.log10(lo), math.log10(hi)
    return st.floats(0.0, 1.0).map(lambda u: min(max(10 ** (a + (b - a) * u), lo), hi))


#: Log-uniform ranges (m) of the dimensions of :func:`i_girders`: span, top flange width
#: and thickness, bottom flange width and thickness, depth, web thickness.
I_GIRDER_RANGES = (
    (5.0, 150.0), (0.1, 1.5), (0.008, 0.08), (0.1, 1.5), (0.008, 0.08), (0.3, 4.0), (0.006, 0.04)
)  # fmt: skip

#: The same for :func:`u_girders`: span, flange width and thickness, web depth and thickness.
U_GIRDER_RANGES = ((5.0, 60.0), (0.1, 1.0), (0.008, 0.05), (0.3, 3.0), (0.006, 0.04))


def _dimensions(draw: st.DrawFn, ranges: tuple[tuple[float, float], ...]) -> list[float]:
    return [draw(log_uniform(lo, hi)) for lo, hi in ranges]


@st.composite
def i_girders(draw: st.DrawFn) -> Beam:
    """A monosymmetric plate girder (``zM`` of either sign: the bigger flange is on top or below)."""
    return monosymmetric_i(*_dimensions(draw, I_GIRDER_RANGES))


@st.composite
def u_girders(draw: st.DrawFn) -> Beam:
    """A channel used as a U-girder."""
    return channel(*_dimensions(draw, U_GIRDER_RANGES))


@st.composite
def scaled_paper_beams(draw: st.DrawFn) -> Beam:
    """The paper's bridge with every field scaled independently by a factor in [1/5, 5]."""
    base = paper_beam()
    fields = {k: getattr(base, k) * draw(log_uniform(0.2, 5.0)) for k in BEAM_FIELDS}
    fields["zM"] *= draw(st.sampled_from([1.0, -1.0]))
    return Beam(**fields)


def beams() -> st.SearchStrategy[Beam]:
    """Any physical beam: real sections or the scaled paper bridge."""
    return st.one_of(i_girders(), u_girders(), scaled_paper_beams())


def loads(max_speed: float = 120.0) -> st.SearchStrategy[MovingLoad]:
    """A vehicle: 1 kN - 1 MN, eccentricity 0 or 1 cm - 3 m either side, speed 1 m/s ..
    ``max_speed``."""
    return st.builds(
        MovingLoad,
        P=log_uniform(1e3, 1e6),
        e=st.one_of(st.just(0.0), st.floats(0.01, 3.0), st.floats(-3.0, -0.01)),
        speed=log_uniform(1.0, max_speed),
    )
