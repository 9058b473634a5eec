"""Validation of the sprung-mass vehicle on the modal beam (:mod:`ftvib.vehicle`).

Coverage:

* limit to the paper's model: the response per unit weight of a vehicle of negligible mass
  (``Mv / (m l) = 1e-12``; the code's load is its weight ``(Mv + mw) g``, compared with the
  moving force ``P = (Mv + mw) g``) is the moving-force closed form of Eqs. (17)-(19)
  (:func:`ftvib.forced.response.moving_load_response`; on a modally damped beam its damped closed
  form, docs/damping.md) to the integration tolerance, for ``w``,
  ``v`` and ``theta`` (which checks the sign and size of the eccentric coupling); the
  deviation from the moving force is first order in the mass ratio; the same with a rigid
  suspension (``omega_v`` 1000 times the highest kept beam mode, integrated by BDF), the
  issue's "rigid suspension and small vehicle mass" limit;
* published approximate solution: the sprung mass on the first mode with the bridge
  response of the moving force (Yang & Lin, "Vehicle-bridge interaction dynamics and
  potential applications", J. Sound Vib. 284 (2005) 205-226; Yang, Yau & Wu,
  "Vehicle-Bridge Interaction Dynamics", World Scientific 2004, Ch. 2), re-derived in
  :func:`yang_lin_first_mode`, for the bridge and vehicle data attributed to Yang & Yau,
  J. Struct. Eng. 123(11) (1997) 1512-1518, as commonly quoted, not checked against the
  original (no table or page of a source printing them could be found here);
* physical laws: energy balance (undamped, and with suspension and modal damping, with
  an unsprung mass and an eccentricity), the vehicle's frequency ``sqrt(kv / Mv)`` on a very
  stiff beam; ``e -> 0`` through the full equations (coupled modes kept): ``w`` tends to
  that of ``e = 0``, ``v`` and ``theta`` are proportional to ``e``.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import pytest
from scipy.integrate import cumulative_simpson

from ftvib.forced.damping import Damping
from ftvib.forced.response import moving_load_response
from ftvib.model.beam import Beam, MovingLoad, paper_beam
from ftvib.vehicle.equations import CoupledSystem, bridge_modes
from ftvib.vehicle.integrate import VehicleResponse, vehicle_response
from ftvib.vehicle.model import SprungVehicle

# The data below are those attributed to Yang & Yau (1997) and reused in later
# vehicle-bridge papers, as commonly quoted, NOT checked against the original: no table or
# page of a source printing them was found.  The test does not depend on their provenance
# (it checks the re-derived Yang & Lin approximation for these inputs).
#: The bridge as quoted: L = 25 m, E = 2.943e10 N/m^2, I = 3.81 m^4, m = 2303 kg/m.
YY_L, YY_E, YY_I, YY_m = 25.0, 2.943e10, 3.81, 2303.0
#: The vehicle as quoted: Mv = 5750 kg, kv = 1595 kN/m, speed 100 km/h.
YY_Mv, YY_kv, YY_speed = 5750.0, 1.595e6, 100.0 / 3.6


def yang_yau_beam() -> Beam:
    """The Yang & Yau bridge; only its vertical properties matter (the tests use e = 0)."""
    return Beam(
        span=YY_L, E=YY_E, G=YY_E / 2.6, Jy=YY_I, Jz=1.0, Jd=0.1, CM=1.0, zM=0.5, m=YY_m,
        ThetaM=5000.0,
    )  # fmt: skip


def paper_light_vehicle(ratio: float = 1e-12, e: float = 1.0, speed: float = 20.0):
    """A vehicle of mass ``ratio * m l`` on the paper's bridge, body frequency 24 rad/s.

    24 rad/s is 4 times the bridge's first frequency (6.0 rad/s) and far from every
    ``n pi c / l``, so no resonance of the body hides the limit.
    """
    beam = paper_beam()
    Mv = ratio * beam.m * beam.span
    return beam, SprungVehicle(Mv=Mv, kv=Mv * 24.0**2, e=e, speed=speed)


@cache
def light_response(ratio: float, rtol: float = 1e-8, e: float = 1.0) -> VehicleResponse:
    beam, veh = paper_light_vehicle(ratio, e)
    return vehicle_response(beam, veh, modes=4, rtol=rtol, atol=rtol)


def history_error(resp: VehicleResponse) -> dict[str, float]:
    """Largest difference from the moving-force closed form over its largest magnitude."""
    veh = resp.vehicle
    cf = moving_load_response(
        resp.beam, MovingLoad(veh.weight, veh.e, veh.speed), x=resp.x, modes=resp.modes,
        n_times=resp.t.size,
    )  # fmt: skip
    return {
        q: float(np.max(np.abs(getattr(resp, q) - getattr(cf, q))) / np.max(np.abs(getattr(cf, q))))
        for q in ("w", "v", "theta")
    }


# -- (a) the moving-force limit -----------------------------------------------------------


@pytest.mark.parametrize("rtol", [1e-6, 1e-8])
def test_negligible_mass_gives_the_moving_force_closed_form(rtol: float) -> None:
    """Eqs. (17)-(19): Mv / (m l) = 1e-12, w, v, theta equal the moving force of its weight."""
    err = history_error(light_response(1e-12, rtol))
    # Tolerance 50 rtol: the global error of an error-per-step controlled integration over the
    # ~12 periods of the slowest mode is a small multiple of rtol; measured (N = 4) at
    # rtol 1e-6: w 3e-12, v 5e-8, theta 2.2e-7; at 1e-8: 2e-12, 1.7e-10, 6.7e-10.  The
    # interaction itself is 1e-12 (first order in the mass ratio, next test).
    assert max(err.values()) < 50 * rtol, err


#: Modal damping of the beam in the damped limit test: one ratio, and Rayleigh 2 % at the
#: first vertical frequency (6.0 rad/s) and 3 % at 60 rad/s (every mode of N = 4 stays
#: underdamped: the highest, 522 rad/s, gets 0.25).
BEAM_DAMPING = {
    "ratio 2 %": Damping(ratio=0.02),
    "Rayleigh": Damping(rayleigh=((6.0, 0.02), (60.0, 0.03))),
}


@pytest.mark.parametrize("name", list(BEAM_DAMPING))
def test_negligible_mass_on_a_damped_beam_gives_the_damped_closed_form(name: str) -> None:
    """Damped beam: a vehicle of Mv / (m l) = 1e-12 returns the damped moving-force closed form.

    The reference is :func:`ftvib.forced.response.moving_load_response` with the same damping (the
    damped Duhamel closed form, docs/damping.md); :func:`ftvib.vehicle.compare.compare` must
    compare with exactly that.
    """
    from ftvib.vehicle.compare import compare

    damping = BEAM_DAMPING[name]
    rtol = 1e-8
    beam, veh = paper_light_vehicle(1e-12)
    resp = vehicle_response(beam, veh, modes=4, rtol=rtol, atol=rtol, damping=damping)
    assert resp.damping == damping
    cf = moving_load_response(
        beam, MovingLoad(veh.weight, veh.e, veh.speed), x=resp.x, modes=4,
        n_times=resp.t.size, damping=damping,
    )  # fmt: skip
    undamped = moving_load_response(
        beam, MovingLoad(veh.weight, veh.e, veh.speed), x=resp.x, modes=4, n_times=resp.t.size
    )
    cmp = compare(resp)
    for q in ("w", "v", "theta"):
        scale = float(np.max(np.abs(getattr(cf, q))))
        err = float(np.max(np.abs(getattr(resp, q) - getattr(cf, q)))) / scale
        # Tolerance 50 rtol as in the undamped limit above (the global error of the
        # error-per-step controlled integration over ~12 periods of the slowest mode is a
        # small multiple of rtol; damping only shrinks the solution).  Measured at rtol
        # 1e-8, ratio 2 %: w 5.9e-12, v 3.7e-9, theta 1.5e-8; Rayleigh: 1.6e-12, 5.3e-10,
        # 2.2e-9.  The mass ratio itself contributes 1e-12.
        assert err < 50 * rtol, (q, err)
        # The comparison uses the damped closed form, bit for bit the reference.
        np.testing.assert_array_equal(getattr(cmp.force, q), getattr(cf, q))
        # ... and damping matters far more than the tolerance here (so the test could fail
        # if the undamped closed form were used): measured 4.9-5.8 % of the peak.
        diff = float(np.max(np.abs(getattr(undamped, q) - getattr(cf, q)))) / scale
        assert diff > 1e3 * rtol, (q, diff)


def test_error_decreases_with_the_tolerance() -> None:
    """The difference from the closed form is the integrator's: it shrinks with rtol."""
    coarse = history_error(light_response(1e-12, 1e-6))
    fine = history_error(light_response(1e-12, 1e-8))
    # theta is the quantity with the largest error; 1e-6 -> 1e-8 reduces it ~300 times, a
    # factor 10 is asked.
    assert fine["theta"] < coarse["theta"] / 10


def test_interaction_is_first_order_in_the_mass_ratio() -> None:
    """Deviation from the moving force ~ Mv / (m l): a factor 10 in mass gives ~10 in deviation."""
    big = history_error(light_response(1e-3))
    small = history_error(light_response(1e-4))
    for q in ("w", "v", "theta"):
        # First order: the ratio is 10 (1 + O(1e-3)); measured 9.99-10.0.  0.5 % margin.
        assert big[q] / small[q] == pytest.approx(10.0, rel=5e-3), (q, big, small)
        # A vehicle of 1e-3 of the beam's mass changes the response by ~2e-3 (measured).
        assert 1e-4 < big[q] < 1e-2


def rigid_light_vehicle(ratio: float) -> VehicleResponse:
    """Mass ``ratio * m l``, ``omega_v`` = 1000 x the highest kept mode (N = 4: 522 rad/s)."""
    beam = paper_beam()
    Mv = ratio * beam.m * beam.span
    omega_b = float(bridge_modes(beam, 4, 1.0).omega.max())
    veh = SprungVehicle(Mv=Mv, kv=Mv * (1000 * omega_b) ** 2, e=1.0, speed=20.0)
    return vehicle_response(beam, veh, modes=4)


def test_rigid_suspension_light_vehicle_gives_the_moving_force() -> None:
    """Rigid suspension and small mass -> the moving-force closed form (Eqs. 17-19).

    ``omega_v = 5.2e5 rad/s``: 1.3e6 rad of explicit work, beyond the budget, so the
    default method switches to BDF (:mod:`ftvib.vehicle.cost`).  A rigid suspension makes
    the body a moving mass; its inertia ``Mv u_c''`` changes the response by a relative
    amount first order in ``Mv / (m l)``.
    """
    small = rigid_light_vehicle(1e-6)
    big = rigid_light_vehicle(1e-4)
    assert small.solver["method"] == "BDF" and big.solver["method"] == "BDF"
    err_small, err_big = history_error(small), history_error(big)
    for q in ("w", "v", "theta"):
        # Mass ratio 1e-6: the interaction is C * 1e-6 with C about 2 (measured at 1e-4:
        # 1.8e-4 w, 2.3e-4 v, 2.0e-4 theta) and the integration error ~ 50 rtol = 5e-7
        # (first test): measured 1.8e-6 / 2.4e-6 / 2.1e-6; 1e-5 is asked (4 C * 1e-6 + 50 rtol).
        assert err_small[q] < 1e-5, (q, err_small)
    # First order in the mass ratio: 100 times the mass, 100 times the deviation in w
    # (measured 99.98 for w; 97.9 v and 93.6 theta, where the 1e-6 case's integration
    # error, up to ~1e-7 of its 2e-6, shows): asked within 10 % for w, the best resolved.
    assert err_big["w"] / err_small["w"] == pytest.approx(100.0, rel=0.1)


# -- (b) the published approximate solution ------------------------------------------------


def yang_lin_first_mode(veh: SprungVehicle, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Midspan ``w`` and body ``y`` of the first-mode approximation (Yang & Lin 2005).

    For ``Mv << m L`` the bridge responds as under the moving force ``P = Mv g`` in its
    first mode, ``q_b = Delta/(1 - S^2) (sin Omega t - S sin omega_b t)`` with
    ``Omega = pi c / L``, ``S = Omega / omega_b`` and ``Delta = 2 P L^3 / (pi^4 E I)``; the
    (undamped) body is driven by the contact displacement ``u_c = q_b sin Omega t``,
    ``y'' + omega_v^2 y = omega_v^2 u_c`` from rest.  Writing ``u_c`` as a sum of cosines
    (frequencies 0, 2 Omega, omega_b -+ Omega) gives ``y`` in closed form; the ``cos omega_v t``
    terms are the body's own vibration.
    """
    L = YY_L
    wb = (math.pi / L) ** 2 * math.sqrt(YY_E * YY_I / YY_m)
    Om = math.pi * veh.speed / L
    S = Om / wb
    A = 2 * veh.weight * L**3 / (math.pi**4 * YY_E * YY_I) / (1 - S**2)
    wv = veh.omega_v
    parts = [(A / 2, 0.0), (-A / 2, 2 * Om), (-A * S / 2, wb - Om), (A * S / 2, wb + Om)]
    y = sum(a * wv**2 / (wv**2 - nu**2) * (np.cos(nu * t) - np.cos(wv * t)) for a, nu in parts)
    w = A * (np.sin(Om * t) - S * np.sin(wb * t))
    return w, np.asarray(y)


@pytest.mark.parametrize(
    ("mass_ratio", "tolerance"),
    [
        # The Yang & Yau vehicle itself, Mv / (m L) = 0.0999.  The approximation neglects
        # the interaction, of relative size ~ (Mv / m L)(omega_v / omega_b)^2 = 0.1 * 0.023
        # = 2.3e-3 (measured 1.8e-3 in y, 3.6e-3 in w): 1 % is asked.
        (YY_Mv / (YY_m * YY_L), 1e-2),
        # The same vehicle scaled to 1e-4 of the bridge mass (same omega_v): the
        # approximation becomes exact; estimated 2.3e-6, measured 1.8e-6 (y), 3.5e-6 (w).
        (1e-4, 1e-5),
    ],
)
def test_first_mode_sprung_mass_matches_yang_lin(mass_ratio: float, tolerance: float) -> None:
    """Yang & Lin (2005) closed form for the Yang & Yau (1997) bridge and vehicle, first mode."""
    Mv = mass_ratio * YY_m * YY_L
    veh = SprungVehicle(Mv=Mv, kv=Mv * YY_kv / YY_Mv, speed=YY_speed)
    resp = vehicle_response(yang_yau_beam(), veh, modes=1)
    w, y = yang_lin_first_mode(veh, resp.t)
    assert np.max(np.abs(resp.y - y)) / np.max(np.abs(y)) < tolerance
    assert np.max(np.abs(resp.w - w)) / np.max(np.abs(w)) < tolerance


# -- (c) physical laws ---------------------------------------------------------------------


@pytest.mark.parametrize("damped", [False, True])
def test_energy_balance(damped: bool) -> None:
    """Energy: d/dt (T + U of beam and vehicle - W u_c) = -F c u_x(ct) - dissipation.

    Undamped (``cv = 0``, undamped beam) the only non-conservative force is the horizontal
    one that keeps the speed constant while the contact point runs along the deflected deck;
    its power is ``-F c dw_c/dx``.  Damped, the dashpot dissipates ``cv s'^2`` and the modal
    damping ``sum 2 zeta_i omega_i M_i q_i'^2`` in addition.  An unsprung mass and an
    eccentricity are included so that the ``m_w`` inertia, the convective terms and the
    torque all take part.
    """
    beam = paper_beam()
    cv = 4e4 if damped else 0.0
    damping = Damping(ratio=0.02) if damped else None
    veh = SprungVehicle(
        Mv=20000.0, kv=20000.0 * (5 * math.pi) ** 2, cv=cv, mw=3000.0, e=2.0, speed=25.0
    )
    resp = vehicle_response(
        beam, veh, modes=4, n_times=20001, rtol=1e-10, atol=1e-10, damping=damping
    )
    md, z, t = resp.bridge_modes, resp.state, resp.t
    assert md is not None and z is not None
    M = md.size
    system = CoupledSystem(md, veh, beam.span)
    terms = system.terms(t, z)
    _, dphi, _ = system.shape(t)
    q, qd, yd = z[:M], z[M : 2 * M], z[2 * M + 1]
    beam_energy = 0.5 * np.sum(md.mass[:, None] * (qd**2 + md.omega[:, None] ** 2 * q**2), axis=0)
    vehicle_energy = (
        0.5 * veh.Mv * yd**2
        + 0.5 * veh.kv * terms["s"] ** 2
        + 0.5 * veh.mw * terms["ud"] ** 2
        - veh.weight * terms["u"]  # potential of gravity (y, u_c from static equilibrium)
    )
    sd = yd - terms["ud"]
    dissipation = veh.cv * sd**2 + np.sum(
        (2 * md.zeta * md.omega * md.mass)[:, None] * qd**2, axis=0
    )
    power = -terms["F"] * np.sum(dphi * q, axis=0) - dissipation
    work = cumulative_simpson(power, x=t, initial=0.0)
    balance = beam_energy + vehicle_energy - work
    # The drive's work is of the order of the energies (measured max 2.4e3 J against 4.2e3 J
    # undamped), so leaving it out would fail by ~50 %.  Measured imbalance 4e-12 of the beam
    # energy; 1e-8 allows for the Simpson rule on the 20001-point grid (error ~ (omega dt)^4).
    assert np.max(np.abs(work)) > 0.1 * np.max(beam_energy)
    if damped:  # the dissipated energy is not negligible either
        assert cumulative_simpson(dissipation, x=t)[-1] > 0.01 * np.max(beam_energy)
    assert np.max(np.abs(balance)) < 1e-8 * np.max(beam_energy)


def test_body_frequency_on_a_very_stiff_beam() -> None:
    """On a rigid-like deck the suspension vibrates at sqrt(kv / Mv) (series spring -> kv)."""
    base = paper_beam()
    beam = base.with_(E=base.E * 1e4)  # omega_1 ~ 600 rad/s against omega_v = 20 rad/s
    Mv = 0.01 * beam.m * beam.span
    veh = SprungVehicle(Mv=Mv, kv=Mv * 20.0**2, speed=5.0)  # 10 s passage, 32 body periods
    resp = vehicle_response(beam, veh, modes=1, n_times=4001)
    s = resp.y - resp.u_c
    s = (s - s.mean()) * np.hanning(s.size)
    n = 1 << 16
    omega = 2 * np.pi * np.fft.rfftfreq(n, d=resp.t[1] - resp.t[0])
    # The forced parts of the stretch are at 0 and 2 pi c / l = 0.63 rad/s (the deck's
    # quasi-static deflection) and near omega_1 = 600 rad/s; the body's own vibration is
    # looked for between them, from 5 * 2 pi / T = 3.1 rad/s to omega_1 / 2.
    band = (omega > 5 * 2 * np.pi / resp.t[-1]) & (omega < 300.0)
    spectrum = np.abs(np.fft.rfft(s, n))
    peak = omega[band][np.argmax(spectrum[band])]
    # The suspension sees kv in series with the deck's stiffness, kv / K_b ~ 2e-5 here, so
    # the frequency is omega_v (1 - 1e-5).  The peak of a Hann-windowed record of 32 periods
    # lies within a fraction of 2 pi / T (3 % of omega_v); measured 0.09 %, 1 % is asked.
    assert peak == pytest.approx(veh.omega_v, rel=1e-2)


def test_eccentricity_to_zero_through_the_full_equations() -> None:
    """e -> 0 with the coupled modes kept (Eq. 16c, torque e F): the limit is the e = 0 model.

    ``e = 0`` leaves the coupled modes out (:func:`bridge_modes`); this checks that the full
    equations tend to it: ``w`` differs from that of ``e = 0`` by O(e^2) (the rotation feeds
    back on the contact point's displacement ``w + e theta`` only through ``e theta``), and
    ``v / e``, ``theta / e`` are the same for e = 1e-6 as for e = 1e-3.
    """
    zero = light_response(1e-3, e=0.0)
    tiny = light_response(1e-3, e=1e-6)
    ref = light_response(1e-3, e=1e-3)
    assert tiny.bridge_modes is not None and not np.all(tiny.bridge_modes.vertical)
    scale = np.max(np.abs(zero.w))
    # O(e^2) ~ 1e-12 relative; the integration error of the two runs (rtol 1e-8, below
    # 50 rtol in the first test) dominates: measured 4.4e-10, 1e-6 is asked.
    assert np.max(np.abs(tiny.w - zero.w)) < 1e-6 * scale
    for q in ("v", "theta"):
        a, b = getattr(tiny, q) / 1e-6, getattr(ref, q) / 1e-3
        # Linear in e up to terms of relative size O(e^2) (the torque's feedback on u_c
        # through e theta: ~1e-6 for e = 1e-3) plus the integration error (< 50 rtol =
        # 5e-7): measured 5.7e-10 (v), 8.4e-10 (theta); 1e-5 is asked.
        assert np.max(np.abs(a - b)) < 1e-5 * np.max(np.abs(b)), q


def test_small_eccentricity_is_linear() -> None:
    """v and theta are proportional to e as e -> 0 (the torque is e F, Eq. 16c)."""
    a = light_response(1e-3, e=1e-2)
    b = light_response(1e-3, e=1e-3)
    for q in ("v", "theta"):
        ratio = np.max(np.abs(getattr(a, q))) / np.max(np.abs(getattr(b, q)))
        # The feedback of the rotation on the contact force is of order e^2; measured ratio
        # 10 within 1e-6.  1e-4 allows the integration error (rtol 1e-8).
        assert ratio == pytest.approx(10.0, rel=1e-4), q
