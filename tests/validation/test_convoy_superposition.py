"""Validation of the convoy response (superposition of the paper's Eqs. 17-19 in time).

Coverage:

* (a) coincident axles ``P1``, ``P2`` are one load ``P1 + P2`` (linearity of Eq. 16);
* (b) a one-axle convoy is exactly :func:`ftvib.forced.response.moving_load_response` (the limit
  back to the paper's model);
* (c) speed -> 0: the response tends to the quasi-static superposition of the static
  influence lines (:mod:`ftvib.forced.static`), inside a rigorous bound derived below;
* (d) a train of ``N`` equal loads at spacing ``d``: the free vibration of mode ``n`` after
  the train is the single-load residual times ``|sin(N phi) / sin(phi)|``,
  ``phi = omega_n d / (2 c)``; hence resonance (build-up ``N``) at
  ``c = omega_n d / (2 pi i)`` and cancellation of one load's residual at
  ``c = omega_n l / ((2i - 1) pi)`` (odd ``n``).  These are the resonance and cancellation
  conditions of Yang, Yau & Hsu, "Vibration of simple beams due to trains moving at high
  speeds", Eng. Struct. 19 (1997) 936-944 (the paper was not available; volume and pages
  not checked), and of Xia, Li, Guo & De Roeck, J. Eng. Mech. ASCE (2014),
  doi:10.1061/(ASCE)EM.1943-7889.0000714 (checked from its abstract: resonance, and the
  cancellation of a single load's and of a load pair's free vibration), derived here from
  the modal solution (derivation in the test docstrings and docs/convoy.md);
* (e) two lanes: equal axles at ``+e`` and ``-e`` give ``v = theta = 0`` and twice ``w``;
* physical laws: linearity in each axle's ``P`` and ``e``; independence of the order of the
  axles (superposition).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from ftvib import MovingLoad, paper_beam
from ftvib.forced.response import moving_load_response
from ftvib.free.sine_modes import vertical_omegas
from ftvib.loads.axles import Axle, Convoy, train
from ftvib.loads.response import convoy_history, convoy_response, series_for
from ftvib.loads.speed_sweep import convoy_static

BEAM = paper_beam()
Q = ("w", "v", "theta")
#: Relative agreement "to rounding": a sum of a few double-precision terms of the same
#: histories; 1e-13 is a few hundred units of rounding of the largest value.
ROUNDING = 1e-13


def _rel(a: np.ndarray, b: np.ndarray) -> float:
    scale = max(np.max(np.abs(a)), np.max(np.abs(b)))
    return float(np.max(np.abs(a - b)) / scale) if scale > 0 else 0.0


def test_coincident_axles_are_one_load() -> None:
    """(a) Two axles at the same offset: ``P1 g + P2 g = (P1 + P2) g``."""
    two = Convoy.from_axles([Axle(1e5, 1.5, 3.0), Axle(2.5e5, 1.5, 3.0), Axle(1e5, 0.0, 0.0)])
    one = Convoy.from_axles([Axle(3.5e5, 1.5, 3.0), Axle(1e5, 0.0, 0.0)])
    a = convoy_response(BEAM, two, speed=22.0, t_after_exit=0.5)
    b = convoy_response(BEAM, one, speed=22.0, t_after_exit=0.5)
    for q in Q:
        assert _rel(getattr(a, q), getattr(b, q)) < ROUNDING
        for kind in ("max", "min"):
            ea, eb = a.extremes[q].of(kind), b.extremes[q].of(kind)
            scale = max(abs(a.extremes[q].max.value), abs(a.extremes[q].min.value))
            assert abs(ea.value - eb.value) <= ROUNDING * scale


@pytest.mark.parametrize(("P", "e", "c", "x"), [(1e5, 1.0, 20.0, None), (5e4, -2.0, 7.5, 12.0)])
def test_one_axle_is_the_paper_model(P: float, e: float, c: float, x: float | None) -> None:
    """(b) One axle at offset 0: the same series, grid and refinement -> identical numbers."""
    single = moving_load_response(BEAM, MovingLoad(P=P, e=e, speed=c), x=x, t_after_exit=1.0)
    conv = convoy_response(BEAM, Convoy.from_axles([Axle(P, e, 0.0)], c), x=x, t_after_exit=1.0)
    for q in Q:
        np.testing.assert_array_equal(getattr(conv, q), getattr(single, q))
        for kind in ("max", "min"):
            assert conv.extremes[q].of(kind) == single.extremes[q].of(kind)
    assert conv.truncation_estimate == single.truncation_estimate


def _quasi_static_bound(convoy: Convoy, c: float, modes: int) -> dict[str, float]:
    """Bound of ``|q(t) - q_st(t)|`` from the single-mode solution of Eq. (18).

    Each modal coordinate is ``I(t) = (sin Omega t - r sin omega t) / (omega (1 - r^2))``
    (Eq. 19 with ``r = Omega / omega``) while the axle is on the span, its quasi-static part
    ``sin(Omega t) / omega``; the difference is at most ``r / (omega (1 - r))``, and after
    the axle left the free vibration has amplitude at most ``2 r / (omega (1 - r^2))``.  So
    ``|q - q_st| <= sum_j |s_j| sum_m |a_m| 2 r_m / (omega_m (1 - r_m^2))`` with
    ``s_j = P_j`` (``w``) or ``e_j P_j`` (``v, theta``), summed over the modes kept.
    """
    s = series_for(BEAM, modes, BEAM.span / 2)
    out = {}
    fam = {"w": (s.k_w, s.omega_w, s.a_w), "v": (s.k_c, s.omega_c, s.a_v)}
    fam["theta"] = (s.k_c, s.omega_c, s.a_theta)
    for q, (k, om, a) in fam.items():
        r = k * c / om
        per_unit = float(np.sum(np.abs(a) * 2 * r / (om * (1 - r**2))))
        weight = sum(abs(ax.P if q == "w" else ax.e * ax.P) for ax in convoy.axles)
        out[q] = weight * per_unit
    return out


def test_slow_convoy_tends_to_quasi_static_superposition() -> None:
    """(c) ``c -> 0``: the dynamic histories approach ``sum_j P_j eta(s - d_j)``.

    The quasi-static reference is the static series (:func:`ftvib.forced.static.static_response`)
    with as many sine terms as the dynamic series has half-wave numbers, which is exactly
    the quasi-static limit of the same modal series (``K^-1`` of each ``n`` is the sum of
    its two coupled modes' static parts), so the only difference is the dynamic one,
    bounded by :func:`_quasi_static_bound` (a rigorous bound, rounding aside).  The bound
    falls like ``c``: the test also checks that it becomes small.
    """
    modes = 16
    convoy = Convoy.from_axles(
        [Axle(1.1e5, 1.8, 0.0), Axle(1.1e5, 1.8, 1.2), Axle(3.5e4, -0.9, 9.0)]
    )
    errors = []
    for c in (4.0, 1.0, 0.25):
        s = np.linspace(0.0, BEAM.span + convoy.length + 5.0, 601)  # front-axle positions
        dyn = convoy_history(BEAM, convoy, s / c, speed=c, modes=modes)
        st = convoy_static(BEAM, convoy, s, n_terms=modes)
        bound = _quasi_static_bound(convoy, c, modes)
        for q in Q:
            err = float(np.max(np.abs(dyn[q] - st[q])))
            peak = float(np.max(np.abs(st[q])))
            assert err <= bound[q] * (1 + 1e-9) + 1e-12 * peak, (q, c)
        errors.append(max(np.max(np.abs(dyn[q] - st[q])) / np.max(np.abs(st[q])) for q in Q))
        if c == 0.25:
            # The bound at 0.25 m/s is 5-6e-3 of the peak (the errors 1-2e-3; r_1 = 2.6e-3).
            for q in Q:
                assert bound[q] < 0.02 * np.max(np.abs(st[q]))
    # The static series converges: the N-term and the 2000-term quasi-static lines agree to
    # the truncation of the dynamic series (w, theta like n^-4: 2e-4 relative for N = 16).
    s = np.linspace(0.0, BEAM.span + convoy.length, 201)
    a, b = (
        convoy_static(BEAM, convoy, s, n_terms=modes),
        convoy_static(BEAM, convoy, s, n_terms=2000),
    )
    for q in Q:
        assert _rel(a[q], b[q]) < 2e-3
    assert errors[2] < errors[0]


def _mode1_amplitude(convoy: Convoy, c: float, t: np.ndarray) -> np.ndarray:
    """Amplitude ``sqrt(w^2 + (w'/omega_1)^2)`` of the free vibration of vertical mode 1.

    With ``modes=1`` and ``e = 0`` the midspan ``w`` is the one vertical mode ``n = 1``, a
    pure sinusoid of ``omega_1`` after the last axle left: its amplitude is constant.
    """
    w = convoy_history(BEAM, convoy, t, speed=c, modes=1)["w"]
    rate = convoy_history(BEAM, convoy, t, speed=c, modes=1, rate=True)["w"]
    return np.sqrt(w**2 + (rate / vertical_omegas(BEAM, 1)[0]) ** 2)


@pytest.mark.parametrize("c", [9.5614, 13.0, 21.7])
@pytest.mark.parametrize("N", [2, 3, 6])
def test_train_residual_is_array_factor(N: int, c: float) -> None:
    """(d) The residual of ``N`` equal loads is ``|sin(N phi) / sin(phi)|`` times one load's.

    Derivation: after the train has left, axle ``j`` contributes the same free vibration
    as the first, delayed by ``j d / c``: ``Re(A e^{i omega (t - j d / c)})``.  The sum of
    the ``N`` phasors has modulus ``|A| |sin(N phi) / sin(phi)|``, ``phi = omega d / (2 c)``.
    Exact for the one-mode series; the tolerance is rounding (the amplitudes are of order
    1e-3 m and computed from sums of a few terms).
    """
    d, P = 10.0, 1e5
    om = vertical_omegas(BEAM, 1)[0]
    t = (BEAM.span + (N - 1) * d) / c + np.linspace(0.1, 5.0, 7)
    single = _mode1_amplitude(train(1, P, d), c, t)
    many = _mode1_amplitude(train(N, P, d), c, t)
    phi = om * d / (2 * c)
    factor = abs(math.sin(N * phi) / math.sin(phi))
    np.testing.assert_allclose(many, factor * single, rtol=1e-9, atol=1e-12 * single.max())


def test_train_resonance_builds_up_linearly() -> None:
    """(d) At ``c = omega_1 d / (2 pi)`` the free vibration grows like ``N`` (all modes).

    Mode 1 exactly (array factor ``N``); the full 32-mode series within 0.5 %: at midspan
    only odd ``n`` contribute and the ``n = 3`` residual is below 1 % of mode 1's here
    (measured 0.4 %), and it does not build up (its phasors are not in phase).
    """
    d, P = 10.0, 1e5
    c = vertical_omegas(BEAM, 1)[0] * d / (2 * math.pi)
    amp, free = {}, {}
    for N in (1, 4, 8):
        t = (BEAM.span + (N - 1) * d) / c + np.linspace(0.1, 2.0, 5)
        mode1 = _mode1_amplitude(train(N, P, d), c, t)
        amp[N] = mode1[0]
        np.testing.assert_allclose(mode1, amp[N], rtol=1e-9)  # constant: a free sinusoid
        full = convoy_response(BEAM, train(N, P, d), speed=c, t_after_exit=3.0)
        free[N] = np.max(np.abs(full.w[full.phase == "free"]))
    for N in (4, 8):
        assert free[N] == pytest.approx(N * free[1], rel=5e-3)
    assert amp[4] == pytest.approx(4 * amp[1], rel=1e-9)
    assert amp[8] == pytest.approx(8 * amp[1], rel=1e-9)


@pytest.mark.parametrize("i", [2, 3])
def test_cancellation_speed_of_one_load(i: int) -> None:
    """(d) At ``c = omega_1 l / ((2i - 1) pi)`` one load leaves no mode-1 vibration.

    Derivation: the residual of ``q'' + omega^2 q = sin(Omega t)`` on ``0 < t < l/c`` with
    ``Omega l / c = pi`` is ``2 Omega |cos(omega l / (2c))| / |omega^2 - Omega^2|``; it
    vanishes for ``omega l / c = (2i - 1) pi``, ``i >= 2`` (``i = 1`` is the resonance
    ``Omega = omega``).  So every train at this speed leaves mode 1 at rest.  Tolerance:
    1e-7 of the residual at a nearby speed (the phase ``omega t`` carries ~1e-15 relative
    rounding of ``omega t ~ 100``, and ``omega_1`` itself is rounded).
    """
    om = vertical_omegas(BEAM, 1)[0]
    c = om * BEAM.span / ((2 * i - 1) * math.pi)
    for N in (1, 5):
        t = (BEAM.span + (N - 1) * 7.0) / c + np.linspace(0.1, 3.0, 5)
        zero = _mode1_amplitude(train(N, 1e5, 7.0), c, t)
        ref = _mode1_amplitude(train(1, 1e5, 7.0), 1.1 * c, t)
        assert np.all(zero < 1e-7 * ref.max())


def test_two_lanes_cancel_torsion() -> None:
    """(e) Equal axles at ``+e`` and ``-e`` side by side: ``v = theta = 0`` exactly, ``w`` x 2.

    ``e P g + (-e) P g`` is an exact zero in floating point; ``P g + P g = 2 P g`` exactly.
    """
    tandem = [Axle(3e5, 0.0, 0.0), Axle(3e5, 0.0, 1.2)]
    two = Convoy.from_axles([Axle(a.P, s * 2.0, a.offset) for s in (1, -1) for a in tandem])
    one = Convoy.from_axles([Axle(a.P, 2.0, a.offset) for a in tandem])
    r2 = convoy_response(BEAM, two, speed=25.0, t_after_exit=1.0)
    r1 = convoy_response(BEAM, one, speed=25.0, t_after_exit=1.0)
    assert np.all(r2.v == 0.0) and np.all(r2.theta == 0.0)
    for kind in ("max", "min"):
        assert r2.extremes["v"].of(kind).value == 0.0
        assert r2.extremes["theta"].of(kind).value == 0.0
    np.testing.assert_array_equal(r2.w, 2 * r1.w)
    assert r2.extremes["w"].max.value == 2 * r1.extremes["w"].max.value


def test_two_lanes_cancel_when_evaluated_separately() -> None:
    """(e) without the merge of coincident axles: each lane evaluated on its own.

    The convoy code merges axles at one offset before evaluating (so the test above checks
    that merge).  Here each lane is a convoy of its own, evaluated through the whole modal
    series; the antisymmetry of Eq. (16c) in ``e`` must make the two rotations and lateral
    deflections opposite to rounding (1e-13 of their range, as ``ROUNDING``), while each is
    far from zero.
    """
    tandem = [(3e5, 0.0), (3e5, 1.2)]
    lanes = [Convoy.from_axles([Axle(P, s * 2.0, d) for P, d in tandem]) for s in (1, -1)]
    plus, minus = (convoy_response(BEAM, c, speed=25.0, t_after_exit=1.0) for c in lanes)
    for q in ("v", "theta"):
        a, b = getattr(plus, q), getattr(minus, q)
        assert np.max(np.abs(a)) > 0.0
        assert np.max(np.abs(a + b)) <= ROUNDING * np.max(np.abs(a))
    np.testing.assert_allclose(plus.w, minus.w, rtol=0, atol=ROUNDING * np.max(np.abs(plus.w)))


def test_linearity_and_order_independence() -> None:
    """Linearity in each axle's ``P`` and ``e``; any order of the axles gives the same sum."""
    rng = np.random.default_rng(20261214)
    axles = [
        Axle(float(P), float(e), float(d))
        for P, e, d in zip(
            rng.uniform(3e4, 3e5, 5), rng.uniform(-2, 2, 5), rng.uniform(0, 20, 5), strict=True
        )
    ]
    c = 17.0
    t = np.linspace(0.0, (BEAM.span + 25.0) / c, 400)
    base = convoy_history(BEAM, Convoy.from_axles(axles), t, speed=c)
    shuffled = [axles[i] for i in rng.permutation(5)]
    perm = convoy_history(BEAM, Convoy.from_axles(shuffled), t, speed=c)
    parts = [convoy_history(BEAM, Convoy.from_axles([a]), t, speed=c) for a in axles]
    k = 2
    scaled = list(axles)
    scaled[k] = Axle(3.0 * axles[k].P, axles[k].e, axles[k].offset)
    lin_P = convoy_history(BEAM, Convoy.from_axles(scaled), t, speed=c)
    scaled[k] = Axle(axles[k].P, -0.5 * axles[k].e, axles[k].offset)
    lin_e = convoy_history(BEAM, Convoy.from_axles(scaled), t, speed=c)
    for q in Q:
        assert _rel(perm[q], base[q]) < ROUNDING
        assert _rel(sum(p[q] for p in parts), base[q]) < ROUNDING
        expect = base[q] + 2.0 * parts[k][q]
        assert _rel(lin_P[q], expect) < ROUNDING
        if q != "w":
            assert _rel(lin_e[q], base[q] - 1.5 * parts[k][q]) < ROUNDING
        else:  # w does not depend on e
            assert _rel(lin_e[q], base[q]) < ROUNDING
