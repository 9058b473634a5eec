"""Validation of the damped convoy response (damping and convoys together).

The damped modal equations ``q'' + 2 zeta omega q' + omega^2 q = Q(t)`` are still linear in
the load, so the convoy is still the superposition in time of one load's (now damped)
closed form (docs/convoy.md, docs/damping.md).  Checked here:

* a one-axle damped convoy is exactly the damped :func:`ftvib.forced.response.moving_load_response`
  (the same series, grid and refinement): the limit back to one load, with a common ratio
  and with Rayleigh damping;
* two coincident axles ``P`` under damping are one damped load ``2 P``;
* linearity with damping: the convoy ``A + B`` is the sum of ``A`` and ``B``, and scaling
  every ``P`` scales the response;
* ``Damping(ratio=0)`` is bit for bit the undamped convoy; damping changes the response
  (so the checks above are not the undamped ones again) and the free vibration after the
  convoy left decays as the damped modes do;
* the damped speed sweep at one speed has the extremes of the damped response.
"""

from __future__ import annotations

import numpy as np
import pytest

from ftvib import MovingLoad, paper_beam
from ftvib.forced.damping import Damping
from ftvib.forced.response import moving_load_response
from ftvib.loads.axles import Axle, Convoy
from ftvib.loads.response import convoy_history, convoy_response
from ftvib.loads.speed_sweep import convoy_speed_sweep

BEAM = paper_beam()
Q = ("w", "v", "theta")
#: Relative agreement "to rounding": sums of a few double-precision terms of the same
#: histories; 1e-13 is a few hundred units of rounding of the largest value.
ROUNDING = 1e-13
#: Rayleigh damping 2 % at the first vertical frequency (6.0 rad/s) and 3 % at 60 rad/s
#: (a = 0.206 1/s, b = 9.43e-4 s): used with 6 half-wave numbers, whose highest mode (the
#: upper coupled root of n = 6, 1175 rad/s) gets the ratio 0.55; it would reach 1 near
#: 2.1e3 rad/s (n = 8), which is refused.
RAYLEIGH = Damping(rayleigh=((6.0, 0.02), (60.0, 0.03)))
DAMPINGS = {"ratio 2 %": (Damping(ratio=0.02), 32), "Rayleigh": (RAYLEIGH, 6)}


def _rel(a: np.ndarray, b: np.ndarray) -> float:
    scale = max(np.max(np.abs(a)), np.max(np.abs(b)))
    return float(np.max(np.abs(a - b)) / scale) if scale > 0 else 0.0


@pytest.mark.parametrize("name", list(DAMPINGS))
@pytest.mark.parametrize(("P", "e", "c", "x"), [(1e5, 1.0, 20.0, None), (5e4, -2.0, 7.5, 12.0)])
def test_one_damped_axle_is_the_damped_moving_load(
    name: str, P: float, e: float, c: float, x: float | None
) -> None:
    """One axle at offset 0 with damping: identical to the damped single load, bit for bit."""
    damping, modes = DAMPINGS[name]
    single = moving_load_response(
        BEAM, MovingLoad(P=P, e=e, speed=c), x=x, modes=modes, t_after_exit=1.0, damping=damping
    )
    conv = convoy_response(
        BEAM, Convoy.from_axles([Axle(P, e, 0.0)], c), x=x, modes=modes, t_after_exit=1.0,
        damping=damping,
    )  # fmt: skip
    assert conv.damping == single.damping == damping
    for q in Q:
        np.testing.assert_array_equal(getattr(conv, q), getattr(single, q))
        for kind in ("max", "min"):
            assert conv.extremes[q].of(kind) == single.extremes[q].of(kind)
    assert conv.truncation_estimate == single.truncation_estimate
    assert conv.summary()["damping"] == single.summary()["damping"]


@pytest.mark.parametrize("name", list(DAMPINGS))
def test_two_coincident_damped_axles_are_one_load_2P(name: str) -> None:
    """Two axles ``P`` at the same offset, damped: the damped single load ``2 P``."""
    damping, modes = DAMPINGS[name]
    P, e, c = 1.1e5, 1.5, 18.0
    two = Convoy.from_axles([Axle(P, e, 0.0), Axle(P, e, 0.0)], c)
    a = convoy_response(BEAM, two, modes=modes, t_after_exit=0.5, damping=damping)
    b = moving_load_response(
        BEAM, MovingLoad(P=2 * P, e=e, speed=c), modes=modes, t_after_exit=0.5, damping=damping
    )
    for q in Q:
        assert _rel(getattr(a, q), getattr(b, q)) < ROUNDING
        scale = max(abs(b.extremes[q].max.value), abs(b.extremes[q].min.value))
        for kind in ("max", "min"):
            assert (
                abs(a.extremes[q].of(kind).value - b.extremes[q].of(kind).value) <= ROUNDING * scale
            )


@pytest.mark.parametrize("name", list(DAMPINGS))
def test_linearity_holds_with_damping(name: str) -> None:
    """Damped: ``response(A + B) = response(A) + response(B)``; ``response(3 A) = 3 response(A)``."""
    damping, modes = DAMPINGS[name]
    A = [Axle(3e5, 1.75, 0.0), Axle(3e5, 1.75, 1.2)]
    B = [Axle(2e5, -1.75, 0.6), Axle(7.85e4, 1.75, 21.2), Axle(1.765e5, 1.75, 26.2)]
    c = 22.0
    both = Convoy.from_axles(A + B, c)
    t = np.linspace(0.0, (BEAM.span + both.length) / c + 1.5, 3001)
    ha = convoy_history(BEAM, Convoy.from_axles(A, c), t, modes=modes, damping=damping)
    hb = convoy_history(BEAM, Convoy.from_axles(B, c), t, modes=modes, damping=damping)
    hab = convoy_history(BEAM, both, t, modes=modes, damping=damping)
    h3 = convoy_history(
        BEAM, Convoy.from_axles([Axle(3 * a.P, a.e, a.offset) for a in A], c), t,
        modes=modes, damping=damping,
    )  # fmt: skip
    for q in Q:
        assert _rel(hab[q], ha[q] + hb[q]) < ROUNDING
        assert _rel(h3[q], 3 * ha[q]) < ROUNDING


def test_zero_damping_is_the_undamped_convoy_and_damping_matters() -> None:
    """``ratio = 0`` is bit for bit the paper's model; 2 % changes the free vibration."""
    convoy = Convoy.from_axles([Axle(3e5, 1.75, 0.0), Axle(3e5, 1.75, 1.2)], 22.0)
    und = convoy_response(BEAM, convoy, modes=8, t_after_exit=2.0)
    zero = convoy_response(BEAM, convoy, modes=8, t_after_exit=2.0, damping=Damping(ratio=0.0))
    damped = convoy_response(BEAM, convoy, modes=8, t_after_exit=2.0, damping=Damping(ratio=0.02))
    for q in Q:
        np.testing.assert_array_equal(getattr(zero, q), getattr(und, q))
    assert zero.summary()["damping"] == {"model": "undamped"}
    assert damped.summary()["damping"] == {"model": "modal", "ratio": 0.02}
    free = und.phase == "free"
    # 2 s of free vibration at 2 % in the first vertical mode (6.0 rad/s) is a decay of
    # exp(-0.02 * 6.0 * 2) = 0.79 at the end; the free phase differs by far more than 1 %.
    assert _rel(und.w[free], damped.w[free]) > 0.01


def test_free_vibration_after_the_convoy_decays_as_the_damped_mode() -> None:
    """One vertical mode, damped: the free amplitude falls as ``exp(-zeta omega t)``.

    With ``modes = 1`` the free vibration of ``w`` after the convoy left is
    ``A exp(-zeta omega s) cos(omega_D s - phi)`` (Chopra Eq. 2.2.4): its envelope
    ``sqrt(w^2 + ((w' + zeta omega w) / omega_D)^2)`` is ``A exp(-zeta omega s)`` exactly.
    """
    zeta = 0.05
    convoy = Convoy.from_axles([Axle(1e5, 0.0, 0.0), Axle(1e5, 0.0, 4.3), Axle(1e5, 0.0, 8.6)])
    c = 15.0
    t_exit = (BEAM.span + convoy.length) / c
    s = np.linspace(0.0, 3.0, 301)
    damping = Damping(ratio=zeta)
    h = convoy_history(BEAM, convoy, t_exit + s, speed=c, modes=1, damping=damping)
    r = convoy_history(BEAM, convoy, t_exit + s, speed=c, modes=1, rate=True, damping=damping)
    omega = float(np.sqrt(BEAM.E * BEAM.Jy / BEAM.m) * (np.pi / BEAM.span) ** 2)
    omega_d = omega * np.sqrt(1 - zeta**2)
    env = np.hypot(h["w"], (r["w"] + zeta * omega * h["w"]) / omega_d)
    # The envelope is exact for one damped mode; 1e-10 relative covers the rounding of the
    # closed form over 3 s (omega t ~ 20 rad of phase).
    np.testing.assert_allclose(env, env[0] * np.exp(-zeta * omega * s), rtol=1e-10)


def test_damped_sweep_at_one_speed_has_the_damped_extremes() -> None:
    """The damped sweep's extremes at 20 m/s are those of the damped convoy response."""
    convoy = Convoy.from_axles([Axle(3e5, 1.75, 0.0), Axle(2e5, -1.75, 0.0), Axle(3e5, 1.75, 1.2)])
    damping = Damping(ratio=0.02)
    sw = convoy_speed_sweep(BEAM, convoy, [20.0], modes=8, damping=damping)
    resp = convoy_response(BEAM, convoy, speed=20.0, modes=8, damping=damping)
    assert sw.damping == damping and sw.as_json()["damping"]["ratio"] == 0.02
    for q in Q:
        scale = max(abs(resp.extremes[q].max.value), abs(resp.extremes[q].min.value))
        for kind in ("max", "min"):
            # Both are refined to the analytic extreme of the same function (1e-9 relative
            # is far above the refinement's rounding, far below the damping's effect).
            assert abs(sw.extremes[q].of(kind)[0] - resp.extremes[q].of(kind).value) < 1e-9 * scale
