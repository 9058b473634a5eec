"""Validation of the moving-load response on any supports (:mod:`ftvib.forced.supported`).

Sources
-------
* Duhamel's integral ``q(t) = int_0^t h(t - tau) f(tau) d tau`` (Clough & Penzien, *Dynamics
  of Structures*, 1993, Sec. 6-2; damped and overdamped impulse responses, Sec. 2-3), here by
  adaptive quadrature (``scipy.integrate.quad``) against the closed form of
  :mod:`ftvib.forced.modal_load`.
* The paper's fork-supported span: today's sine series (Eqs. 17-19,
  :mod:`ftvib.forced.series`), with the same modes.
* The static solution (exact static stiffness, :mod:`ftvib.forced.supported_static`; checked
  against the sine series of :mod:`ftvib.forced.static` on forks): the limit of a slow load.
* The finite elements and Newmark integration of :mod:`ftvib.checks.beam_fe` on the same
  supports (no mode, no Duhamel integral).

Coverage: modal load integral against quadrature (undamped, damped, overdamped, passage and
free phase); fork supports through the general path equal the sine series to 1e-9; the
static limit for clamped and two-span beams; linearity in ``P`` and ``e``; moving-load
extremes against FE Newmark within 0.1 % for a clamped and a two-span beam.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.integrate

from ftvib import paper_beam
from ftvib.checks.beam_fe import fem_response
from ftvib.forced.modal_load import coordinates, pack
from ftvib.forced.series import evaluate as sine_evaluate
from ftvib.forced.series import modal_series
from ftvib.forced.static import static_extremes
from ftvib.forced.supported import Options, evaluate, series_from_modes, supported_response
from ftvib.forced.supported_static import supported_static, supported_static_extremes
from ftvib.free.sine_modes import coupled_modes
from ftvib.free.supports.modes import supported_modes
from ftvib.model.beam import MovingLoad
from ftvib.model.supports import Supports
from ftvib.model.units import KP

BEAM = paper_beam()
L = BEAM.span
TWO_SPAN = Supports("clamped", "fork", (20.0, 30.0))
CLAMPED = Supports("clamped", "clamped", (L,))


def _impulse(omega: float, zeta: float):  # noqa: ANN202
    """``h(s)`` and ``h'(s)`` of one mode (Clough & Penzien, Sec. 2-3)."""
    if zeta < 1:
        od = omega * np.sqrt(1 - zeta**2)

        def h(s: float) -> float:
            return np.exp(-zeta * omega * s) * np.sin(od * s) / od

        def dh(s: float) -> float:
            return (
                np.exp(-zeta * omega * s)
                * (od * np.cos(od * s) - zeta * omega * np.sin(od * s))
                / od
            )

        return h, dh
    r = omega * np.sqrt(zeta**2 - 1)
    n1, n2 = -zeta * omega + r, -zeta * omega - r
    return (
        lambda s: (np.exp(n1 * s) - np.exp(n2 * s)) / (n1 - n2),
        lambda s: (n1 * np.exp(n1 * s) - n2 * np.exp(n2 * s)) / (n1 - n2),
    )


# quad warns that epsrel 1e-13 is at its rounding limit; the asserted tolerances are looser
@pytest.mark.filterwarnings("ignore::scipy.integrate.IntegrationWarning")
@pytest.mark.parametrize("zeta", [0.0, 0.05, 2.0])
@pytest.mark.parametrize("block", ["vertical", "coupled"])
def test_modal_load_integral_against_quadrature(block: str, zeta: float) -> None:
    """Closed form = adaptive quadrature (epsrel 1e-13, breakpoints at the piece ends).

    Tolerance 1e-10 of the coordinate's size for ``q`` and 1e-9 for ``dq/dt`` (quadrature of
    an oscillating integrand; measured 1e-12 and 1e-10).  Times on the beam and after the
    load left (``t > L / c``).
    """
    modes = supported_modes(BEAM, TWO_SPAN, 5, block)
    loaded = pack(modes, np.full(len(modes), zeta))
    c = np.array([7.0, 23.0])
    t = np.array([[1.0, 3.3, 9.0], [0.5, 2.0, 4.0]])
    q = coordinates(loaded, c, t)
    dq = coordinates(loaded, c, t, rate=True)
    field = 0 if block == "vertical" else 2
    for j, mode in enumerate(modes):
        h, dh = _impulse(mode.omega, zeta)
        for s in range(2):
            for k in range(3):
                ref, dref = (_duhamel(g, mode, field, float(c[s]), float(t[s, k])) for g in (h, dh))
                assert abs(q[s, j, k] - ref) < 1e-10 * np.abs(q[s, j]).max()
                assert abs(dq[s, j, k] - dref) < 1e-9 * np.abs(dq[s, j]).max()


def _duhamel(g, mode, field: int, c: float, t: float) -> float:  # noqa: ANN001
    """``int_0^min(t, L/c) g(t - tau) phi(c tau) d tau`` by ``quad``, breakpoints at the pieces."""
    te = min(t, L / c)
    pts = [x / c for x in mode.edges if x / c < te]

    def integrand(tau: float) -> float:
        return g(t - tau) * float(mode.shape(c * tau)[field])

    kw = {"points": pts, "limit": 500, "epsabs": 0.0, "epsrel": 1e-13}
    return scipy.integrate.quad(integrand, 0.0, te, **kw)[0]


def _sine_matched_modes(n_max: int) -> dict[str, list]:
    """The fork span's exact modes that the sine series of ``n <= n_max`` holds."""
    closed = np.sort(coupled_modes(BEAM, n_max).omega, axis=None)
    # every coupled mode up to the highest of them (lower branches of larger n between)
    everything = coupled_modes(BEAM, 4 * n_max).omega
    count = int(np.sum(everything <= closed[-1] * (1 + 1e-9)))
    supports = Supports(spans=(L,))
    many = supported_modes(BEAM, supports, count, "coupled")
    coupled = [m for m in many if np.min(np.abs(closed / m.omega - 1)) < 1e-12]
    assert len(coupled) == 2 * n_max
    return {"vertical": supported_modes(BEAM, supports, n_max, "vertical"), "coupled": coupled}


def test_fork_supports_equal_the_sine_series() -> None:
    """Forks through the general path = today's sine series with the same modes (1e-9)."""
    N = 4
    series = series_from_modes(BEAM, Supports(spans=(L,)), 17.0, _sine_matched_modes(N))
    sine = modal_series(BEAM, N, 17.0)
    c = np.array([12.0, 40.0])
    t = np.stack([np.linspace(0.0, 1.3 * L / ci, 301) for ci in c])
    for rate in (False, True):
        ours = evaluate(series, c, t, [N], rate=rate)[0]
        ref = sine_evaluate(sine, c, t, [N], rate=rate)[0]
        for j in range(3):
            assert np.max(np.abs(ours[j] - ref[j])) < 1e-9 * np.max(np.abs(ref[j]))


def test_static_solution_on_forks_is_the_sine_series() -> None:
    """The exact static solution on forks = the 2000-term sine series (its 1e-10 truncation)."""
    P, e = 1500 * KP, 1.0
    ours = supported_static_extremes(BEAM, Supports(spans=(L,)), P, e, 25.0)
    ref = static_extremes(BEAM, P, e, x=25.0)
    for q in ("w", "v", "theta"):
        assert ours[q]["value"] == pytest.approx(ref[q]["value"], rel=1e-9)


@pytest.mark.parametrize("supports", [CLAMPED, TWO_SPAN], ids=["clamped", "two-span"])
def test_static_limit(supports: Supports) -> None:
    """A very slow load (0.01 m/s) gives the static deflection at every load position.

    The modal sum with ``N`` modes differs from the exact static solution by its truncation
    (the dynamic part at this speed is below 1e-9: the same differences at 0.001 m/s); the
    bound is the change from ``N / 2`` to ``N`` (terms falling like ``N^-3`` or faster leave
    less than that change; measured 0.1-0.6 of it) plus 1e-9 relative.
    """
    N = 16
    x = 0.3 * supports.length  # inside the first span (the pier is at 0.4 L)
    series = series_from_modes(
        BEAM,
        supports,
        x,
        {
            "vertical": supported_modes(BEAM, supports, N, "vertical"),
            "coupled": supported_modes(BEAM, supports, 2 * N, "coupled"),
        },
    )
    c = np.array([0.01])
    positions = np.linspace(0.05, 0.95, 7) * supports.length
    hist = evaluate(series, c, (positions / c[0])[None, :], [N, N // 2])
    for k, a in enumerate(positions):
        static = supported_static(BEAM, supports, 1.0, 1.0, x, float(a))
        for j, q in enumerate(("w", "v", "theta")):
            full, half = hist[0, j, 0, k], hist[1, j, 0, k]
            scale = abs(static[q])
            assert abs(full - static[q]) <= abs(full - half) + 1e-9 * scale


def test_linear_in_load_and_eccentricity() -> None:
    """Doubling ``P`` doubles every extreme; ``-e`` swaps the extremes of ``v``, ``theta`` (1e-12)."""
    base = supported_response(BEAM, TWO_SPAN, MovingLoad(1000 * KP, 1.0, 25.0), Options(modes=6))
    double = supported_response(BEAM, TWO_SPAN, MovingLoad(2000 * KP, 1.0, 25.0), Options(modes=6))
    flipped = supported_response(
        BEAM, TWO_SPAN, MovingLoad(1000 * KP, -1.0, 25.0), Options(modes=6)
    )
    for q in ("w", "v", "theta"):
        b = base.extremes[q]
        assert double.extremes[q].max.value == pytest.approx(2 * b.max.value, rel=1e-12)
        assert double.extremes[q].min.value == pytest.approx(2 * b.min.value, rel=1e-12)
    for q in ("v", "theta"):
        b = base.extremes[q]
        assert flipped.extremes[q].max.value == pytest.approx(-b.min.value, rel=1e-12)
        assert flipped.extremes[q].min.value == pytest.approx(-b.max.value, rel=1e-12)
    assert flipped.extremes["w"].max.value == pytest.approx(base.extremes["w"].max.value, rel=1e-12)


@pytest.mark.parametrize("supports", [CLAMPED, TWO_SPAN], ids=["clamped", "two-span"])
def test_extremes_agree_with_fe_newmark(supports: Supports) -> None:
    """Passage extremes within 0.1 % of FE/Newmark (100 elements, 4000 steps per passage).

    The FE history at this resolution is about 1e-4 accurate (the fork-supported convergence
    of ``tests/validation/test_fem_vs_closed_form.py``); the modal sum with 32 modes changes
    by at most 1.2e-3 from 16 to 32 (its truncation estimate), so by less from 32 on
    (measured: the two agree to 7e-5 .. 2e-4 of the peak).
    """
    load = MovingLoad(50000 * KP, 2.0, 25.0)
    x = 0.3 * supports.length  # inside the first span (the pier is at 0.4 L)
    ours = supported_response(BEAM, supports, load, Options(x=x, modes=32))
    fe = fem_response(BEAM, load, x_out=x, n_elements=100, steps_per_pass=4000, supports=supports)
    for q in ("w", "v", "theta"):
        f = getattr(fe, q)
        scale = max(abs(ours.extremes[q].max.value), abs(ours.extremes[q].min.value))
        assert np.max(f) == pytest.approx(ours.extremes[q].max.value, abs=1e-3 * scale)
        assert np.min(f) == pytest.approx(ours.extremes[q].min.value, abs=1e-3 * scale)
