"""Numerically hard cases: each either computes accurately or is refused with a clear error.

References: the same formulas evaluated in mpmath at 40 digits (the kernels' mpmath backend,
:mod:`mpref` for the moving-load series), so every difference is rounding error of doubles.

Coverage:

* the closed form (Eqs. 7, 11, mode vectors) inside the envelope of :mod:`ftvib.free.closed_form`,
  corners included and ``n`` up to 1e6, agrees with mpmath to 1e-12 *without* the mpmath
  fallback; arbitrary inputs over 600 decades are either exact or refused with
  :class:`InputError` (never NaN, inf, 0 or a wrong finite number);
* very high mode numbers: ``omega2_coupled`` at ``n = 1e5``; 1e5 vertical modes;
* ``zM = 0`` exactly (and ``-0.0``): finite modes, ``Z/Psi = inf`` or 0, ``v == 0`` in the
  response, the determinant's decoupled problems;
* very slender and very stocky sections (``G Jd l^2 / (E CM)`` from 1e-5 to 1e12): closed
  form, determinant (where it applies; refused with a message where the double scan cannot
  resolve the roots) and response; no floating-point warnings although ``exp(r l)``
  overflows for the unused basis;
* exact resonance and speeds within 1e-12 of it: accurate, and continuous across it;
* speeds far above the critical one: accurate up to 1e6 m/s, refused (rounding noise)
  beyond the bound of :mod:`ftvib.forced.error_bound`;
* long free-vibration tails and very slow loads: accurate, refused where the phase
  ``omega t`` is noise; the rounding bound is never below the actual error.
"""

from __future__ import annotations

import math
import warnings
from unittest import mock

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from mpref import mp_history
from physical import beams, examples, log_uniform
from sections import plate_girder

import ftvib.free.closed_form as guarded
from ftvib.codegen import kernel
from ftvib.forced.error_bound import MAX_RELATIVE_ROUNDING, rounding_bounds
from ftvib.forced.response import moving_load_response
from ftvib.forced.series import modal_series
from ftvib.free.determinant.modes import energy_branch
from ftvib.free.determinant.roots import UnresolvedError, find_roots
from ftvib.free.frequencies import coupled_frequencies
from ftvib.free.sine_modes import beam_args, coupled_modes, vertical_omegas
from ftvib.model.beam import Beam, MovingLoad, paper_beam
from ftvib.model.errors import InputError

KP = 9.80665
TINY = float(np.finfo(float).tiny)
P_PAPER = 1500 * KP  # a 1500 kp vehicle, as in the paper's Table 1


def mp_closed_form(n: float, beam: Beam, dps: int = 40) -> tuple[list[float], list[tuple]]:
    """``omega_sigma^2`` (lower, upper), and unit mode vectors, from the mpmath kernels."""
    kc, kKM = kernel("omega2_coupled", "mpmath"), kernel("modal_KM", "mpmath")
    with mpmath.workdps(dps):
        B = [mpmath.mpf(float(b)) for b in beam_args(beam)]
        nn = mpmath.mpf(n)
        roots, KM = kc(nn, B), kKM(nn, B)
        vecs = [
            guarded.normalise(*guarded._null_vector(KM, w2, mpmath, j), mpmath)
            for j, w2 in enumerate(roots)
        ]
        return [float(w) for w in roots], [(float(v), float(t)) for v, t in vecs]


def mp_vertical(n: float, beam: Beam) -> float:
    with mpmath.workdps(40):
        B = [mpmath.mpf(float(b)) for b in beam_args(beam)]
        return float(kernel("omega_k2", "mpmath")(mpmath.mpf(n), B))


def residual_ok(n: float, beam: Beam, w2: float, v: float, th: float) -> bool:
    """Backward accuracy of a mode, in natural units (where it is computed):
    ``|(K' - omega'^2 M') x'| <= 1e-12 (|K'| + omega'^2 |M'|) |x'|`` (max norms), evaluated in
    mpmath.  Valid however close two roots are (their mode vectors are ill-conditioned)."""
    with mpmath.workdps(40):
        B = [mpmath.mpf(float(b)) for b in beam_args(beam)]
        span, E, G, Jy, Jz, Jd, CM, zM, m, ThetaM = B
        groups = [1, 1, G / E, Jy / span**4, Jz / span**4, Jd / span**4, CM / span**6,
                  zM / span, 1, ThetaM / (m * span**2)]  # fmt: skip
        K11, K12, K22, M11, M22 = kernel("modal_KM", "mpmath")(mpmath.mpf(n), groups)
        W = mpmath.mpf(w2) * m / E
        x = (mpmath.mpf(v) / span, mpmath.mpf(th))
        r1 = (K11 - W * M11) * x[0] + K12 * x[1]
        r2 = K12 * x[0] + (K22 - W * M22) * x[1]
        scale = max(abs(K11) + abs(K12), abs(K12) + abs(K22)) + W * max(M11, M22)
        return max(abs(r1), abs(r2)) <= 1e-12 * scale * max(abs(x[0]), abs(x[1]))


def check_against_mpmath(n: float, beam: Beam) -> None:
    w2, v, th = guarded.coupled(np.array([n]), beam_args(beam))
    ref_w2, ref_vec = mp_closed_form(n, beam)
    # Two nearly equal roots have ill-conditioned mode vectors: forward accuracy 1e-15 / gap.
    gap = (ref_w2[1] - ref_w2[0]) / ref_w2[1]
    vec_tol = 1e-12 if gap >= 1e-3 else min(2.0, 1e-15 / max(gap, 1e-300))
    for j in range(2):
        # 1e-12: the kernels' ~30 roundings, far below any printed digit.
        assert w2[0, j] == pytest.approx(ref_w2[j], rel=1e-12)
        # Unit vector (m, rad) in each component.  Its sign convention (theta_part > 0,
        # else v_part > 0) is only defined where theta_part is a double.
        rv, rt = ref_vec[j]
        if abs(rt) < TINY:
            v0, t0 = np.copysign(v[0, j], rv), np.copysign(1.0, rv) * np.sign(v[0, j]) * th[0, j]
        else:
            v0, t0 = v[0, j], th[0, j]
        assert abs(v0 - rv) <= vec_tol
        assert abs(t0 - rt) <= vec_tol
        assert residual_ok(n, beam, w2[0, j], v[0, j], th[0, j])
    assert guarded.vertical_omega2(np.array([n]), beam_args(beam))[0] == pytest.approx(
        mp_vertical(n, beam), rel=1e-12
    )


# ------------------------------------------------------------------ closed form: envelope

LOW, HIGH = guarded.ENVELOPE_LOW * 1.01, guarded.ENVELOPE_HIGH / 1.01
group = st.one_of(st.sampled_from([LOW, HIGH, 1.0]), log_uniform(LOW, HIGH))


@st.composite
def envelope_beams(draw: st.DrawFn) -> Beam:
    """A beam whose natural-unit groups are anywhere in the envelope, corners included."""
    span, E, m = (
        draw(log_uniform(0.1, 1e3)),
        draw(log_uniform(1e6, 1e12)),
        draw(log_uniform(1, 1e5)),
    )
    g = {k: draw(group) for k in ("G", "Jy", "Jz", "Jd", "CM", "ThetaM")}
    zM = draw(st.one_of(group, st.just(0.0))) * draw(st.sampled_from([1.0, -1.0]))
    return Beam(
        span=span, E=E, G=g["G"] * E, Jy=g["Jy"] * span**4, Jz=g["Jz"] * span**4,
        Jd=g["Jd"] * span**4, CM=g["CM"] * span**6, zM=zM * span, m=m,
        ThetaM=g["ThetaM"] * m * span**2,
    )  # fmt: skip


@settings(max_examples=examples(150))
@given(envelope_beams(), st.sampled_from([1.0, 2.0, 7.0, 1e3, 1e5, 1e6]))
def test_inside_the_envelope_doubles_are_exact_without_fallback(beam: Beam, n: float) -> None:
    """The claim of ftvib.free.closed_form: inside the envelope the double-precision kernels (no
    mpmath fallback) agree with mpmath to 1e-12."""
    with (
        mock.patch.object(guarded, "_fallback_coupled", side_effect=AssertionError("fallback")),
        mock.patch.object(guarded, "_fallback_points", side_effect=AssertionError("fallback")),
    ):
        check_against_mpmath(n, beam)


wild = log_uniform(1e-300, 1e300)


@settings(max_examples=examples(100))
@given(
    st.fixed_dictionaries({k: wild for k in ("span", "E", "G", "Jy", "Jz", "Jd", "CM", "m")}),
    wild,
    st.one_of(wild, st.just(0.0)),
    st.sampled_from([1.0, 3.0, 1000.0]),
)
def test_any_magnitude_is_exact_or_refused(
    fields: dict, ThetaM: float, zM: float, n: float
) -> None:
    """Regression (bug found here): SI inputs of extreme size gave OverflowError tracebacks,
    NaN, inf, 0 or roots off by a factor of 2 (an underflowed term); now exact or refused."""
    beam = Beam(**fields, zM=zM, ThetaM=ThetaM)
    try:
        check_against_mpmath(n, beam)
    except InputError as exc:
        assert exc.field == "beam" and "outside the range of double precision" in exc.problem


@pytest.mark.parametrize(
    ("changes", "words"),
    [
        ({"span": 1e308}, "omega"),
        ({"span": 1e-300}, "omega"),
        ({"span": 1e80}, "1.35e-311"),
        ({"zM": 1e300}, "omega_sigma"),
        ({"m": 1e-300}, "omega_sigma"),
    ],
)
def test_absurd_magnitudes_refused_with_the_value(changes: dict, words: str) -> None:
    """Regression: ``span = 1e308 m`` raised OverflowError (python float ** 4) in the kernel,
    ``span = 1e-300 m`` printed inf, ``zM = 1e300 m`` printed 0 rad/s."""
    with pytest.raises(InputError, match="outside the range of double precision") as info:
        coupled_frequencies(paper_beam().with_(**changes), 3)
    assert words in info.value.problem


def test_representable_extremes_are_computed_not_refused() -> None:
    """Regression: CM = 1e300 m^6 gave NaN and inf, ThetaM = 1e300 a silent factor-2 error;
    the mpmath fallback gives the right doubles."""
    for changes in ({"CM": 1e300}, {"ThetaM": 1e300}, {"Jz": 1e-300}, {"E": 1e200}):
        beam = paper_beam().with_(**changes)
        check_against_mpmath(1.0, beam)
        modes = coupled_modes(beam, 3)
        assert np.all(np.isfinite(modes.omega)) and np.all(modes.omega > 0)


# ------------------------------------------------------------------ very high mode numbers


@pytest.mark.parametrize("beam", [paper_beam(), plate_girder()], ids=["paper", "plate"])
@pytest.mark.parametrize("n", [1e3, 1e4, 1e5])
def test_omega2_coupled_at_high_n(beam: Beam, n: float) -> None:
    """n^8 terms at n = 1e5 (about 1e40 times the data) stay far from overflow."""
    check_against_mpmath(n, beam)


def test_hundred_thousand_vertical_modes() -> None:
    omega = vertical_omegas(paper_beam(), 100_000)
    n = np.arange(1, 100_001)
    assert np.all(np.isfinite(omega))
    # Eq. (7): omega_n = n^2 omega_1 exactly; 1e-13 for the roundings of n^4 and sqrt.
    np.testing.assert_allclose(omega, n**2 * omega[0], rtol=1e-13)


# ------------------------------------------------------------------ zM = 0 exactly


@pytest.mark.parametrize("zM", [0.0, -0.0])
def test_zero_zM_modes_are_finite_and_decoupled(zM: float) -> None:
    modes = coupled_modes(paper_beam().with_(zM=zM), 6)
    assert np.all(np.isfinite(modes.omega))
    assert np.all(np.isfinite(modes.v_part)) and np.all(np.isfinite(modes.theta_part))
    assert set(np.unique(modes.r).tolist()) <= {0.0, math.inf}
    assert not np.signbit(modes.v_part).any() and not np.signbit(modes.theta_part).any()


@pytest.mark.parametrize("zM", [0.0, -0.0])
def test_zero_zM_response_has_no_lateral_deflection(zM: float) -> None:
    beam = paper_beam().with_(zM=zM)
    resp = moving_load_response(beam, MovingLoad(P_PAPER, 1.0, 20.0), modes=8)
    assert np.all(resp.v == 0.0)
    assert np.all(np.isfinite(resp.theta)) and resp.extremes["theta"].max.value > 0


def test_negative_zero_zM_determinant_decouples() -> None:
    """zM = -0.0 is zM = 0: the lateral and torsional problems of the degenerate section."""
    modes = find_roots(paper_beam().with_(zM=-0.0), 2, 15)
    assert [m.n for m in modes] == [1, 1]
    assert {energy_branch(m, paper_beam())[0] for m in modes} == {"lateral", "torsional"}


# ------------------------------------------------------------------ slender and stocky


def torsion_parameter(beam: Beam) -> float:
    """``K = l sqrt(G Jd / (E CM))``: exp(K) overflows doubles for K > 709."""
    return beam.span * math.sqrt(beam.G * beam.Jd / (beam.E * beam.CM))


@pytest.mark.parametrize("CM", [1e4, 1e2, 0.88, 1e-3, 1e-6, 1e-9, 1e-15, 1e-18])
def test_closed_form_over_torsion_parameter_decades(CM: float) -> None:
    beam = paper_beam().with_(CM=CM)
    for n in (1.0, 10.0, 100.0):
        check_against_mpmath(n, beam)


@pytest.mark.slow
@pytest.mark.filterwarnings("error")
@pytest.mark.parametrize("CM", [1e3, 0.88, 1e-6, 1e-12])
def test_determinant_agrees_for_slender_and_stocky_sections(CM: float) -> None:
    """K = l sqrt(G Jd/(E CM)) from 0.01 to 2.4e5 (exp(K l) far beyond doubles); the scaled
    basis keeps every entry bounded, and no overflow warning escapes.  Regression: the
    unused basis raised RuntimeWarnings (overflow in exp) on stderr."""
    beam = paper_beam().with_(CM=CM)
    closed = coupled_frequencies(beam, 3)
    det = coupled_frequencies(beam, 3, 15, "determinant")
    for a, b in zip(closed, det, strict=True):
        # 1e-13: both are double roundings of the same root (det certified to 15 digits).
        assert b.omega == pytest.approx(a.omega, rel=1e-13)
        assert (a.n, a.branch) == (b.n, b.branch)


@pytest.mark.parametrize(
    ("changes", "words"),
    [
        ({"CM": 1e-16}, "span"),  # s roots span 8.9e14
        ({"CM": 1e-20}, "outside"),  # CM / l^6 below the envelope
        ({"CM": 1e300}, "outside"),
        ({"E": 1e200}, "outside"),
        ({"E": 1e160, "G": 4e159, "m": 1e155, "ThetaM": 1e154}, "overflow"),
        ({"span": 1e80}, "outside"),
    ],
)
def test_determinant_refuses_what_it_cannot_resolve(changes: dict, words: str) -> None:
    """Regression: these beams hung (span 1e80 m: a scan grid of 1e78 phases), raised
    LinAlgError, OverflowError or TypeError from mpmath, or 'not certified' RuntimeError."""
    beam = paper_beam().with_(**changes)
    with pytest.raises(UnresolvedError, match="use the closed form") as info:
        find_roots(beam, 2, 15)
    assert words in info.value.problem


@pytest.mark.slow
def test_determinant_weak_coupling_skips_uncertified_candidates() -> None:
    """Regression: zM = 1e-8 m failed with 'root near 0.93 rad/s not certified' (a
    near-zero of |det| without a root); it is skipped, and completeness is still checked."""
    beam = paper_beam().with_(zM=1e-8)
    det = coupled_frequencies(beam, 2, 15, "determinant")
    closed = coupled_frequencies(beam, 2)
    for a, b in zip(closed, det, strict=True):
        assert b.omega == pytest.approx(a.omega, rel=1e-13)  # as above


@pytest.mark.parametrize("CM", [1e2, 1e-12])
def test_response_of_slender_and_stocky_sections(CM: float) -> None:
    beam = paper_beam().with_(CM=CM, Jd=1e-8 if CM > 1 else 6e-5)
    check_history(beam, MovingLoad(P_PAPER, 1.0, 20.0), modes=16)


# ------------------------------------------------------------------ moving load


def check_history(
    beam: Beam, load: MovingLoad, modes: int, t_after: float = 0.0, tol: float = 1e-12
) -> None:
    """The double history agrees with the mpmath series to ``tol`` of each quantity's
    largest value, and the actual error is below the bound of ftvib.forced.error_bound."""
    resp = moving_load_response(beam, load, modes=modes, t_after_exit=t_after)
    idx = np.linspace(0, resp.t.size - 1, 21).astype(int)
    ref = mp_history(beam, load, resp.x, modes, resp.t[idx].tolist())
    series = modal_series(beam, modes, resp.x)
    bound = rounding_bounds(series, np.array([load.speed]), np.array([resp.t[-1]]))
    for q in ("w", "v", "theta"):
        got, want = getattr(resp, q)[idx], np.array(ref[q])
        scale = np.max(np.abs(want))
        if scale == 0.0:
            assert np.all(got == 0.0)
            continue
        err = np.max(np.abs(got - want))
        assert err <= tol * scale, q
        load_scale = abs(load.P) if q == "w" else abs(load.e * load.P)
        assert err <= bound[q][0] * load_scale, q


def resonant_speed(beam: Beam) -> float:
    """n = 1 vertical resonance: pi c / l = omega_k1."""
    return float(vertical_omegas(beam, 1)[0]) * beam.span / math.pi


@pytest.mark.parametrize("detune", [0.0, 1e-15, 1e-12, -1e-12])
def test_exact_resonance_is_accurate(detune: float) -> None:
    beam = paper_beam()
    # 1e-12 of the largest value: the stable Duhamel form has no 0/0 at resonance.
    check_history(beam, MovingLoad(P_PAPER, 1.0, resonant_speed(beam) * (1 + detune)), 16)


def test_response_is_continuous_across_resonance() -> None:
    beam = paper_beam()
    c = resonant_speed(beam)
    at = moving_load_response(beam, MovingLoad(P_PAPER, 1.0, c), modes=16)
    for detune in (1e-12, -1e-12):
        near = moving_load_response(beam, MovingLoad(P_PAPER, 1.0, c * (1 + detune)), modes=16)
        for q in ("w", "v", "theta"):
            # The extremes move by O(detune); 1e-10 leaves room for the refinement tolerance.
            assert near.extremes[q].max.value == pytest.approx(at.extremes[q].max.value, rel=1e-10)


@pytest.mark.parametrize("speed", [1e3, 1e4, 1e6])
def test_far_above_critical_speed_is_accurate(speed: float) -> None:
    """10 to 10^4 times the critical speed (96 m/s): v is a cancellation between the
    branches, still accurate to 1e-9 of its largest value at 1e6 m/s (measured 4e-13)."""
    check_history(paper_beam(), MovingLoad(P_PAPER, 1.0, speed), 16, tol=1e-9)


def test_far_above_critical_speed_noise_is_refused() -> None:
    """Regression: at 1e11 m/s v was printed although it was rounding noise (error 4e-3 of
    its value against mpmath)."""
    with pytest.raises(InputError, match="not resolved in double precision") as info:
        moving_load_response(paper_beam(), MovingLoad(P_PAPER, 1.0, 1e11), modes=16)
    assert info.value.field == "load" and "v history" in info.value.problem


@pytest.mark.parametrize(("speed", "t_after"), [(20.0, 100.0), (20.0, 1e4), (1e-3, 0.0)])
def test_long_histories_are_accurate(speed: float, t_after: float) -> None:
    """A long free-vibration tail or a slow passage: the phase error u omega t grows
    linearly; 1e-9 of the largest value at omega t ~ 1e6 (measured 1e-11)."""
    check_history(paper_beam(), MovingLoad(P_PAPER, 1.0, speed), 16, t_after, tol=1e-9)


@pytest.mark.parametrize(("speed", "t_after"), [(20.0, 1e9), (1e-7, 0.0)])
def test_histories_too_long_for_doubles_are_refused(speed: float, t_after: float) -> None:
    """Regression: a 1e9 s tail (omega t ~ 3e10 rad) was returned with a phase error of
    1e-6 and growing; beyond the bound it is refused."""
    with pytest.raises(InputError, match=f"at most {MAX_RELATIVE_ROUNDING:g}"):
        moving_load_response(paper_beam(), MovingLoad(P_PAPER, 1.0, speed), t_after_exit=t_after)


@settings(max_examples=examples(6))
@given(
    beams(),
    st.sampled_from([0.5, 20.0, 300.0, 3e4]),
    st.sampled_from([0.0, 3.0]),
)
def test_rounding_bound_covers_the_actual_error(beam: Beam, speed: float, t_after: float) -> None:
    """The a-priori bound of ftvib.forced.error_bound is never below the actual error (any beam)."""
    try:
        check_history(beam, MovingLoad(P_PAPER, 0.7, speed), 8, t_after, tol=1e-6)
    except InputError as exc:
        assert exc.field == "load"  # refused by the bound itself: nothing printed


def test_no_floating_point_warnings_escape() -> None:
    """Overflowing intermediate values are handled, not printed as RuntimeWarnings."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        coupled_modes(paper_beam().with_(CM=1e300), 4)
        with pytest.raises(InputError):
            coupled_modes(paper_beam().with_(span=1e80), 4)
