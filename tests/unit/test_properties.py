"""Property-based tests over random physical beams and loads (hypothesis, fixed seed).

Beams and loads come from :mod:`physical` (real I- and U-girders and the scaled paper bridge);
the profile in ``tests/conftest.py`` fixes the seed and bounds the examples.

Coverage (each an identity of the paper's model, Eqs. 5-19, that any correct implementation
satisfies exactly or to rounding):

* the moving-load response is linear in ``P`` (all three quantities) and in ``e``
  (``v`` and ``theta``), and ``w`` does not depend on ``e`` nor on the lateral-torsional
  data ``Jz, Jd, CM, zM, ThetaM, G`` (Eq. 16a decouples), bit for bit;
* symmetry: the static influence line is mirror-symmetric (load at ``a``, section ``x``
  vs ``l - a``, ``l - x``) and, for ``w``, reciprocal (Maxwell: ``a`` and ``x`` swapped);
  the response of a slow load is that influence line (static limit as speed -> 0, error
  proportional to the speed), so a slow load is mirror-symmetric too;
* the same beam written in kp-based units, in SI and in a random mix of other units gives
  the same beam and the same frequencies and response to 1e-12; a change of the unit
  system (lengths times ``lam``) scales the frequencies as ``1 / lam``;
* Rayleigh: every ranked coupled and vertical frequency is non-decreasing in each
  stiffness (``E, G, Jy, Jz, Jd, CM``) and non-increasing in each mass (``m, ThetaM``);
  vertical frequencies do not depend on the lateral-torsional data and coupled ones not on
  ``Jy``;
* the closed form and the 8x8 determinant agree (a few draws: the determinant is slow);
* the finite-element check is linear in ``P`` and ``e`` with ``w`` independent of ``e``,
  and its static solution is mirror-symmetric and reciprocal.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from physical import beams, examples, loads, log_uniform

from ftvib.checks.beam_fe import fem_response, fem_static
from ftvib.forced.response import moving_load_response
from ftvib.forced.static import static_response
from ftvib.free.frequencies import coupled_frequencies, vertical_frequencies
from ftvib.free.sine_modes import coupled_modes, vertical_omegas
from ftvib.input.config import beam_to_toml, parse_config
from ftvib.model.beam import BEAM_FIELDS, Beam, MovingLoad
from ftvib.model.units import KP, SI_UNITS, registry

MODES = 8  # half-wave numbers: enough for the properties, fast
#: A vehicle's eccentricity: 0, or 1 cm to 3 m either side (tinier values give results near
#: underflow, with fewer digits than the 1e-12 of the identities below).
ECCENTRICITY = st.one_of(st.just(0.0), st.floats(0.01, 3.0), st.floats(-3.0, -0.01))
TIMES = 301  # a fixed grid, so that histories of different beams can be compared


def respond(beam: Beam, load: MovingLoad, x: float | None = None):  # noqa: ANN201
    return moving_load_response(beam, load, x=x, modes=MODES, n_times=TIMES)


def close(a: np.ndarray, b: np.ndarray, rel: float = 1e-12) -> bool:
    """Histories equal to ``rel`` of their largest magnitude (both zero also counts)."""
    scale = max(np.max(np.abs(a)), np.max(np.abs(b)))
    return bool(np.max(np.abs(a - b)) <= rel * scale) if scale > 0 else True


# ------------------------------------------------------------------ linearity and decoupling


@settings(max_examples=examples(15))
@given(beams(), loads(), st.one_of(st.floats(0.01, 4.0), st.floats(-4.0, -0.01)))
def test_response_is_linear_in_P(beam: Beam, load: MovingLoad, alpha: float) -> None:
    base = respond(beam, load)
    scaled = respond(beam, MovingLoad(alpha * load.P, load.e, load.speed))
    for q in ("w", "v", "theta"):
        # 1e-12: one extra rounding per sample (P times the unit-load history).
        assert close(getattr(scaled, q), alpha * getattr(base, q)), q
        # The maximum of alpha q is alpha times the max (alpha > 0) or min (alpha < 0) of q;
        # 1e-9: both extremes are refined to about that (ftvib.forced.extremes).
        source = base.extremes[q].of("max" if alpha > 0 else "min").value
        scale = max(abs(base.extremes[q].max.value), abs(base.extremes[q].min.value))
        assert abs(scaled.extremes[q].max.value - alpha * source) <= 1e-9 * abs(alpha) * scale


@settings(max_examples=examples(15))
@given(beams(), loads(), ECCENTRICITY)
def test_response_is_linear_in_e_and_w_ignores_it(beam: Beam, load: MovingLoad, e2: float) -> None:
    a = respond(beam, load)
    b = respond(beam, MovingLoad(load.P, e2, load.speed))
    assert np.array_equal(a.w, b.w)  # Eq. (16a) has no e: bit for bit
    ratio = e2 / load.e if load.e != 0 else None
    for q in ("v", "theta"):
        if ratio is None:
            assert np.all(getattr(a, q) == 0.0)
        else:
            assert close(getattr(b, q), ratio * getattr(a, q)), q


LATERAL_TORSIONAL = ("G", "Jz", "Jd", "CM", "zM", "ThetaM")


@settings(max_examples=examples(15))
@given(
    beams(),
    loads(),
    st.sampled_from(LATERAL_TORSIONAL),
    log_uniform(0.3, 3.0),
)
def test_w_ignores_the_lateral_torsional_data(
    beam: Beam, load: MovingLoad, field: str, factor: float
) -> None:
    changed = beam.with_(**{field: getattr(beam, field) * factor})
    assert np.array_equal(respond(beam, load).w, respond(changed, load).w)
    np.testing.assert_array_equal(vertical_omegas(beam, 20), vertical_omegas(changed, 20))


@settings(max_examples=examples(15))
@given(beams(), log_uniform(0.3, 3.0))
def test_coupled_frequencies_ignore_Jy(beam: Beam, factor: float) -> None:
    a = coupled_modes(beam, 12)
    b = coupled_modes(beam.with_(Jy=beam.Jy * factor), 12)
    np.testing.assert_array_equal(a.omega, b.omega)
    np.testing.assert_array_equal(a.r, b.r)


# ------------------------------------------------------------------ symmetry and static limit


@settings(max_examples=examples(25))
@given(beams(), st.floats(0.0, 1.0), st.floats(0.0, 1.0), st.floats(-3.0, 3.0))
def test_static_influence_line_is_mirror_symmetric_and_reciprocal(
    beam: Beam, fa: float, fx: float, e: float
) -> None:
    l, P = beam.span, 1e5
    a, x = fa * l, fx * l
    here = static_response(beam, P, e, a, x=x, n_terms=400)
    mirror = static_response(beam, P, e, l - a, x=l - x, n_terms=400)
    swapped = static_response(beam, P, e, x, x=a, n_terms=400)
    scale = {
        q: np.max(np.abs(static_response(beam, P, e, l / 2, x=l / 2, n_terms=400)[q]))
        for q in ("w", "v", "theta")
    }
    for q in ("w", "v", "theta"):
        # Term by term sin(k (l - a)) sin(k (l - x)) = sin(k a) sin(k x): rounding only.
        assert abs(here[q] - mirror[q]) <= 1e-12 * scale[q] + 1e-300, q
    assert abs(here["w"] - swapped["w"]) <= 1e-12 * scale["w"]  # Maxwell-Betti


@settings(max_examples=examples(6))
@given(beams(), st.sampled_from([0.5, 0.3, 0.8]))
def test_static_limit_as_speed_tends_to_zero(beam: Beam, fx: float) -> None:
    """A slow load's history at each load position tends to the static influence line; the
    dynamic part (the transient excited at entry, about Omega_1 / omega_1 of the static
    response) vanishes linearly with the speed."""
    x = fx * beam.span
    omega1 = float(min(vertical_omegas(beam, 1)[0], coupled_modes(beam, 1).omega.min()))
    errors = []
    for ratio in (1e-3, 1e-4):  # Omega_1 / omega_1 = pi c / (l omega_1)
        speed = ratio * beam.span * omega1 / math.pi
        resp = moving_load_response(beam, MovingLoad(1e5, 1.0, speed), x=x, modes=MODES)
        stat = static_response(beam, 1e5, 1.0, resp.x_load, x=x, n_terms=MODES)
        errors.append(
            max(
                np.max(np.abs(getattr(resp, q) - stat[q])) / np.max(np.abs(stat[q]))
                for q in ("w", "theta")
            )
        )
    # Bounded by a few times Omega/omega of the slowest mode; 10x slower -> ~10x closer.
    assert errors[0] < 30 * 1e-3
    assert errors[1] < errors[0] / 4


@settings(max_examples=examples(6))
@given(beams(), st.floats(0.05, 0.45))
def test_slow_load_is_mirror_symmetric(beam: Beam, fx: float) -> None:
    """A load crossing from the other end, seen at the mirrored section: in the quasi-static
    limit (the API moves loads from x = 0 only) the history at l - x for load position
    l - a equals the history at x for position a, to the dynamic part (< 1e-2 here)."""
    l = beam.span
    omega1 = float(min(vertical_omegas(beam, 1)[0], coupled_modes(beam, 1).omega.min()))
    speed = 1e-4 * l * omega1 / math.pi
    load = MovingLoad(1e5, 1.0, speed)
    here = moving_load_response(beam, load, x=fx * l, modes=MODES, n_times=TIMES)
    there = moving_load_response(beam, load, x=(1 - fx) * l, modes=MODES, n_times=TIMES)
    for q in ("w", "v", "theta"):
        a, b = getattr(here, q), getattr(there, q)[::-1]  # position a <-> l - a
        assert close(a, b, rel=1e-2), q


# ------------------------------------------------------------------ units

UNIT_CHOICES = {
    "span": ["m", "mm", "cm", "km", "ft"],
    "E": ["Pa", "MPa", "GPa", "kp/m^2", "kp/cm^2", "psi", "N/mm^2"],
    "G": ["Pa", "MPa", "GPa", "kp/m^2", "kp/cm^2", "psi", "N/mm^2"],
    "Jy": ["m^4", "cm^4", "mm^4", "in^4"],
    "Jz": ["m^4", "cm^4", "mm^4", "in^4"],
    "Jd": ["m^4", "cm^4", "mm^4", "in^4"],
    "CM": ["m^6", "cm^6", "mm^6", "in^6"],
    "zM": ["m", "mm", "cm", "in"],
    "m": ["kg/m", "t/m", "kp*s^2/m^2", "lb/ft", "kg/mm"],
    "ThetaM": ["kg*m", "t*m", "kp*s^2", "kg*mm", "lb*ft"],
}


def beam_text(beam: Beam, units: dict[str, str]) -> str:
    """The beam as an input file with each value written in the given unit (repr digits)."""
    ureg = registry()
    lines = ["[beam]"]
    for key, (kind, _, _) in BEAM_FIELDS.items():
        value = ureg.Quantity(getattr(beam, key), SI_UNITS[kind]).to(units[key]).magnitude
        lines.append(f'{key} = "{float(value)!r} {units[key]}"')
    return "\n".join(lines) + "\n"


def same_results(a: Beam, b: Beam, rel: float) -> None:
    for fa, fb in zip(coupled_frequencies(a, 6), coupled_frequencies(b, 6), strict=True):
        assert fb.omega == pytest.approx(fa.omega, rel=rel)
        assert (fa.n, fa.branch) == (fb.n, fb.branch)
    for fa, fb in zip(vertical_frequencies(a, 3), vertical_frequencies(b, 3), strict=True):
        assert fb.omega == pytest.approx(fa.omega, rel=rel)
    load = MovingLoad(1500 * KP, 1.0, 20.0)
    ra, rb = respond(a, load), respond(b, load)
    for q in ("w", "v", "theta"):
        assert close(getattr(ra, q), getattr(rb, q), rel=rel), q


@settings(max_examples=examples(15))
@given(beams())
def test_kp_input_and_si_input_give_the_same_results(beam: Beam) -> None:
    """The paper's technical units (kp, m, s) and SI describing the same beam: 1e-12."""
    kp_units = {k: unit for k, (_, unit, _) in BEAM_FIELDS.items()}
    kp = parse_config(beam_text(beam, kp_units), "kp").beam
    si = parse_config(beam_to_toml(beam, "t"), "si").beam
    assert si == beam  # SI written with repr digits reads back exactly
    for key in BEAM_FIELDS:
        # Two conversions by 9.80665 (exact decimal, not binary): a few ulps.
        assert getattr(kp, key) == pytest.approx(getattr(si, key), rel=1e-15, abs=1e-300)
    same_results(kp, si, 1e-12)


@settings(max_examples=examples(15))
@given(beams(), st.fixed_dictionaries({k: st.sampled_from(v) for k, v in UNIT_CHOICES.items()}))
def test_any_units_give_the_same_results(beam: Beam, units: dict[str, str]) -> None:
    mixed = parse_config(beam_text(beam, units), "mixed").beam
    for key in BEAM_FIELDS:
        assert getattr(mixed, key) == pytest.approx(getattr(beam, key), rel=1e-14, abs=1e-300)
    same_results(beam, mixed, 1e-12)


@settings(max_examples=examples(15))
@given(beams(), log_uniform(1e-3, 1e3), log_uniform(1e-3, 1e3))
def test_frequencies_scale_under_a_change_of_units(beam: Beam, lam: float, s: float) -> None:
    """Lengths times ``lam`` (J: lam^4, CM: lam^6, m: lam^-1 ... as in a change of the
    length unit with mass and time fixed) leave omega unchanged; moduli times s^2 (a change
    of the time unit) multiply omega by s."""
    lengths = beam.with_(
        span=beam.span * lam, Jy=beam.Jy * lam**4, Jz=beam.Jz * lam**4, Jd=beam.Jd * lam**4,
        CM=beam.CM * lam**6, zM=beam.zM * lam, E=beam.E / lam, G=beam.G / lam,
        m=beam.m / lam, ThetaM=beam.ThetaM * lam,
    )  # fmt: skip
    faster = beam.with_(E=beam.E * s**2, G=beam.G * s**2)
    base = coupled_modes(beam, 6).omega
    # 1e-12: the scaled inputs are rounded once each; the kernels add ~30 roundings.
    np.testing.assert_allclose(coupled_modes(lengths, 6).omega, base, rtol=1e-12)
    np.testing.assert_allclose(coupled_modes(faster, 6).omega, s * base, rtol=1e-12)
    np.testing.assert_allclose(vertical_omegas(faster, 6), s * vertical_omegas(beam, 6), rtol=1e-12)


# ------------------------------------------------------------------ Rayleigh monotonicity

STIFFNESS = ("E", "G", "Jy", "Jz", "Jd", "CM")
MASS = ("m", "ThetaM")


def ranked(beam: Beam) -> tuple[np.ndarray, np.ndarray]:
    return (
        np.array([c.omega for c in coupled_frequencies(beam, 8)]),
        vertical_omegas(beam, 8),
    )


@settings(max_examples=examples(40))
@given(beams(), st.sampled_from(STIFFNESS + MASS), log_uniform(1.0001, 3.0))
def test_frequencies_are_monotone_in_stiffness_and_mass(
    beam: Beam, field: str, factor: float
) -> None:
    """Rayleigh's principle: more strain energy cannot lower, more kinetic energy cannot
    raise, any ranked frequency (each is a min-max of U / T)."""
    before = ranked(beam)
    after = ranked(beam.with_(**{field: getattr(beam, field) * factor}))
    for b, a in zip(before, after, strict=True):
        # 1e-13 relative slack: rounding of the closed form only.
        if field in STIFFNESS:
            assert np.all(a >= b * (1 - 1e-13)), field
        else:
            assert np.all(a <= b * (1 + 1e-13)), field


# ------------------------------------------------------------------ closed form vs determinant


@pytest.mark.slow
@settings(max_examples=examples(3))
@given(beams())
def test_closed_form_and_determinant_agree(beam: Beam) -> None:
    """The determinant of Eqs. (12)-(13) does not assume the sine shape; its roots are the
    closed-form frequencies (Eq. 11 with sine modes), ranking and branch included."""
    assume(beam.zM != 0.0)
    det = coupled_frequencies(beam, 3, 15, "determinant")
    closed = coupled_frequencies(beam, 3)
    for a, b in zip(closed, det, strict=True):
        # 1e-12: the determinant root is certified to 15 digits; both are doubles.
        assert b.omega == pytest.approx(a.omega, rel=1e-12)
        assert (a.n, a.branch) == (b.n, b.branch)


# ------------------------------------------------------------------ finite elements


FEM = {"n_elements": 6, "steps_per_pass": 120}


@settings(max_examples=examples(10))
@given(
    beams(),
    loads(),
    ECCENTRICITY,
    st.one_of(st.just(0.0), st.floats(0.01, 4.0), st.floats(-4.0, -0.01)),
)
def test_fem_is_linear_and_w_ignores_e(
    beam: Beam, load: MovingLoad, e2: float, alpha: float
) -> None:
    a = fem_response(beam, load, **FEM)
    b = fem_response(beam, MovingLoad(alpha * load.P, e2, load.speed), **FEM)
    assert close(b.w, alpha * a.w)  # Newmark is linear: rounding only
    if load.e != 0:
        for q in ("v", "theta"):
            assert close(getattr(b, q), alpha * e2 / load.e * getattr(a, q)), q
    c = fem_response(beam, MovingLoad(load.P, e2, load.speed), **FEM)
    assert np.array_equal(a.w, c.w)  # the vertical block never sees e


@settings(max_examples=examples(15))
@given(beams(), st.integers(0, 12), st.integers(0, 12))
def test_fem_static_is_mirror_symmetric_and_reciprocal(beam: Beam, ia: int, ix: int) -> None:
    """On a uniform mesh of 12 elements, node positions mirror onto node positions."""
    l, h = beam.span, beam.span / 12
    a, x = min(ia * h, l), min(ix * h, l)
    here = fem_static(beam, 1e5, 1.2, a, x, n_elements=12)
    mirror = fem_static(beam, 1e5, 1.2, l - a, l - x, n_elements=12)
    swapped = fem_static(beam, 1e5, 1.2, x, a, n_elements=12)
    scale = fem_static(beam, 1e5, 1.2, l / 2, l / 2, n_elements=12)
    for q in ("w", "v", "theta"):
        # Solving K u = f with a symmetric K: ~1e-12 of the largest value (cond(K) ~ 1e4).
        assert abs(here[q] - mirror[q]) <= 1e-10 * abs(scale[q]) + 1e-300, q
    assert abs(here["w"] - swapped["w"]) <= 1e-10 * abs(scale["w"])
