"""Time integration of the vehicle-bridge interaction (:mod:`ftvib.vehicle.equations`).

The coupled linear time-varying system has no closed-form solution (the paper, Sec. 2.2, end);
it is integrated with :func:`scipy.integrate.solve_ivp` in two phases:

* the passage ``0 <= t <= t_e = l / c``: the coupled equations, starting from rest with the
  beam undeformed and the vehicle in static equilibrium (suspension compressed by
  ``Mv g / kv``, ``y = 0``) at the support ``x = 0``, where every mode shape vanishes, so the
  start is free of any transient other than the one the passage itself excites;
* after the vehicle left (``t_e < t <= t_e + t_after_exit``): the beam vibrates freely (with
  its modal damping) and the vehicle runs on a rigid road (``u_c = 0``).

Tolerances: ``rtol`` as given, ``atol`` times a per-component scale (the static response of
the family's first mode to the vehicle's weight, :meth:`CoupledSystem.scales`), so the
absolute tolerance is a fraction of the response and independent of the units and of the
size of the vehicle.  Histories come from the integrator's dense output; extremes are
located on the grid and refined on the dense output (:func:`ftvib.forced.extremes.minimise_bracketed`).

Paper's equations: the beam part is the modal expansion of Eq. (17), whose modal equations
(18) are driven by the contact force instead of the constant ``P`` (frequencies of Eq. 7,
coupled modes of Eqs. 8-13, from :mod:`ftvib.free.sine_modes` through
:mod:`ftvib.vehicle.equations`); since that force is not known in advance, numerical
integration replaces the closed form of Eq. (19).  The vehicle's equations are not in the
paper.

Before integrating, :func:`ftvib.vehicle.cost.choose_method` estimates the work: DOP853 by
default, BDF with the analytic Jacobian for a stiff suspension (``omega_v`` far above the
kept beam modes) that an explicit method could not afford, and an
:class:`~ftvib.model.errors.InputError` naming the responsible input when neither fits the budget.
After it, an :class:`OutsideModelWarning` is given when the vehicle is heavier than the span
(``Mv + mw > m l``) or the response leaves small-displacement linear theory
(``|theta| > 0.1 rad`` or ``|w|, |v| > l / 100``).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp

from ftvib.forced.damping import Damping
from ftvib.forced.extremes import Pair, minimise_bracketed
from ftvib.forced.magnitude import check_load_size, check_speeds
from ftvib.forced.response import Extreme, check_after_exit, check_times, extremes_record, peak
from ftvib.forced.series import check_modes, check_section
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.vehicle import cost
from ftvib.vehicle.equations import BridgeModes, CoupledSystem, bridge_modes
from ftvib.vehicle.model import SprungVehicle

#: Default half-wave numbers of the modal beam (each: one vertical, two coupled modes).
#: benchmarks/results/vehicle.json: the midspan extremes of the paper's bridge at 20 m/s
#: differ from those with 32 by 1.5e-3 (N = 4), 7e-5 (8) and 1.3e-5 (16).
DEFAULT_MODES = 16
#: Default relative tolerance.  The benchmark's convergence study (negligible vehicle mass
#: against the moving-force closed form): at 1e-8 the histories agree to 1.4e-7 and the
#: extremes to 8e-8 for N = 4..16; for N >= 8 the step is limited by stability (the highest
#: coupled frequency, 8.4e3 rad/s at N = 16), so a looser rtol saves little time.
DEFAULT_RTOL = 1e-8
#: Default absolute tolerance, as a fraction of the component scales.
DEFAULT_ATOL = 1e-8
#: Integration methods accepted: ``auto`` (the rule of :mod:`ftvib.vehicle.cost`), explicit
#: DOP853, implicit Radau or BDF with the analytic Jacobian.
METHODS = cost.METHODS
#: Fewest samples of the passage in the histories.
HISTORY_TIMES = 1001
#: Samples per period of the fastest n = 1 mode or of the vehicle (whichever is faster).
SAMPLES_PER_PERIOD = 16
#: Most samples of the passage.
MAX_TIMES = 20001
#: The reported quantities: w, v, theta at the section, the body's y and y'', the force F.
QUANTITIES = ("w", "v", "theta", "y", "acc", "F")


#: Largest rotation (rad) and deflection (fraction of the span) of small-displacement theory.
MAX_THETA = 0.1
MAX_DEFLECTION = 0.01


class VehicleWarning(UserWarning):
    """A result of :func:`vehicle_response` lies outside the model (base class)."""


class ContactLossWarning(VehicleWarning):
    """The contact force became negative: the vehicle would lift off (the model assumes contact)."""


class OutsideModelWarning(VehicleWarning):
    """Vehicle heavier than the span, or a response beyond small-displacement linear theory."""


@dataclass(frozen=True)
class VehicleResponse:
    """Histories and extremes of one passage of the sprung-mass vehicle.

    Attributes
    ----------
    beam, vehicle
        The inputs.
    x : float
        Section of ``w, v, theta``, m.
    modes : int
        Half-wave numbers ``n = 1..modes``.
    t_after_exit : float
        Free vibration computed after the vehicle left the span, s.
    t, x_vehicle, phase : ndarray
        Times (s), vehicle position ``c t`` (m), ``"passage"`` or ``"free"``.
    w, v, theta : ndarray
        Response at the section: vertical deflection (m), lateral deflection of the
        centroid (m), rotation (rad).
    y, acc : ndarray
        Body displacement from its static equilibrium (m, downward) and acceleration (m/s^2).
    F, u_c : ndarray
        Contact force on the deck (N, downward; on the road after the exit) and the contact
        point's displacement ``w + e theta`` (m).
    extremes : dict
        ``extremes[q]``: a :class:`~ftvib.forced.extremes.Pair` of
        :class:`ftvib.forced.response.Extreme` for ``q`` in
        :data:`QUANTITIES` (``F`` over the passage only).
    contact_loss : bool
        True if ``F < 0`` somewhere during the passage.
    solver : dict
        ``method, rtol, atol, nfev, njev, bridge_modes`` of the integration.
    bridge_modes : BridgeModes
        The beam's modes in the state.
    state : ndarray, shape (2M+2, T)
        The state ``(q, qdot, y, ydot)`` at ``t`` (:class:`CoupledSystem`).
    damping : Damping or None
        The beam's modal damping (``None``: undamped, the paper's model); the moving-force
        comparison (:func:`ftvib.vehicle.compare.moving_force`) uses the same.
    """

    beam: Beam
    vehicle: SprungVehicle
    x: float
    modes: int
    t_after_exit: float
    t: np.ndarray
    x_vehicle: np.ndarray
    phase: np.ndarray
    w: np.ndarray
    v: np.ndarray
    theta: np.ndarray
    y: np.ndarray
    acc: np.ndarray
    F: np.ndarray
    u_c: np.ndarray
    extremes: dict[str, Pair[Extreme]]
    contact_loss: bool
    solver: dict = field(default_factory=dict)
    bridge_modes: BridgeModes | None = None
    state: np.ndarray | None = None
    damping: Damping | None = None

    def summary(self) -> dict:
        """JSON summary (SI units) of the extremes and the solver."""
        out: dict = {}
        for q in QUANTITIES:
            out[q] = extremes_record(self.extremes[q], "x_vehicle")
        out["contact_loss"] = self.contact_loss
        out["modes"] = self.modes
        out["solver"] = self.solver
        return out


class _Solution:
    """Dense output of both phases: state and derived quantities at any times."""

    def __init__(self, passage, free, systems, x: float, modes: BridgeModes) -> None:  # noqa: ANN001
        self.pieces = [(passage, systems[0])] + ([(free, systems[1])] if free is not None else [])
        self.t_exit = systems[0].t_exit
        self.shape_x = np.sin(modes.k * x)
        self.modes = modes

    def __call__(self, t: np.ndarray) -> dict[str, np.ndarray]:
        t = np.atleast_1d(np.asarray(t, dtype=float))
        M = self.modes.size
        out = {q: np.empty(t.shape) for q in (*QUANTITIES, "u_c")}
        out["state"] = np.empty((2 * M + 2, t.size))
        for i, (sol, system) in enumerate(self.pieces):
            sel = t <= self.t_exit if i == 0 else t > self.t_exit
            if not np.any(sel):
                continue
            z = sol(t[sel])
            terms = system.terms(t[sel], z)
            q = z[:M]
            md = self.modes
            out["w"][sel] = (md.cw * self.shape_x) @ q
            out["v"][sel] = (md.cv * self.shape_x) @ q
            out["theta"][sel] = (md.ct * self.shape_x) @ q
            out["y"][sel] = z[2 * M]
            out["acc"][sel] = terms["ydd"]
            out["F"][sel] = terms["F"]
            out["u_c"][sel] = terms["u"]
            out["state"][:, sel] = z
        return out


def _n_times(modes: BridgeModes, vehicle: SprungVehicle, t_e: float) -> int:
    omega = max(float(modes.omega[modes.n == 1].max()), vehicle.omega_v)
    n = math.ceil(SAMPLES_PER_PERIOD * t_e * omega / (2 * math.pi)) + 1
    return int(min(max(n, HISTORY_TIMES), MAX_TIMES))


def _solve(system: CoupledSystem, span: tuple[float, float], z0, method, rtol, atol):  # noqa: ANN001, ANN202
    kwargs = {"jac": system.jac} if method in ("Radau", "BDF") else {}
    sol = solve_ivp(
        system.rhs,
        span,
        z0,
        method=method,
        rtol=rtol,
        atol=atol * system.scales(),
        dense_output=True,
        **kwargs,
    )
    if sol.status != 0 or not np.all(np.isfinite(sol.y[:, -1])):
        raise InputError(
            "vehicle",
            f"the integration failed ({str(sol.message)[:50]}); check the units of its "
            "mass, stiffness, damping, e and speed",
        )
    return sol


def vehicle_response(
    beam: Beam,
    vehicle: SprungVehicle,
    *,
    x: float | None = None,
    modes: int = DEFAULT_MODES,
    damping: Damping | None = None,
    t_after_exit: float = 0.0,
    rtol: float = DEFAULT_RTOL,
    atol: float = DEFAULT_ATOL,
    method: str = "auto",
    n_times: int | None = None,
) -> VehicleResponse:
    """Integrate one passage of the sprung-mass vehicle over the modal beam.

    Parameters
    ----------
    beam : Beam
        The beam (SI).
    vehicle : SprungVehicle
        The vehicle (its ``e`` and ``speed`` define the path).
    x : float, optional
        Section of ``w, v, theta`` in m (default midspan).
    modes : int, optional
        Half-wave numbers ``n = 1..modes`` of the modal beam.
    damping : Damping, optional
        Modal damping ratios of the beam (default undamped, as the paper).
    t_after_exit : float, optional
        Free vibration after the vehicle left the span, s.
    rtol, atol : float, optional
        Tolerances of :func:`scipy.integrate.solve_ivp`; ``atol`` is relative to the
        component scales (module docstring).
    method : {"auto", "DOP853", "Radau", "BDF"}
        Integrator; ``auto`` chooses DOP853, or BDF for a stiff suspension
        (:mod:`ftvib.vehicle.cost`).  The one used is ``solver["method"]``.
    n_times : int, optional
        Samples of the passage in the histories (default: 16 per period of the fastest
        ``n = 1`` mode or of the vehicle, at least 1001).

    Returns
    -------
    VehicleResponse

    Raises
    ------
    InputError
        For bad arguments, and when the estimated work exceeds
        :data:`ftvib.vehicle.cost.WORK_BUDGET` (naming ``vehicle.stiffness``,
        ``vehicle.speed`` or ``t_after_exit``).

    Warns
    -----
    ContactLossWarning
        If the contact force becomes negative during the passage.
    OutsideModelWarning
        If ``Mv + mw > m l``, or ``|theta| > 0.1 rad`` or ``|w|`` or ``|v| > l / 100``.
    """
    if not isinstance(vehicle, SprungVehicle):
        raise InputError("vehicle", "must be a SprungVehicle")
    N = check_modes(modes)
    xs = check_section(beam, x)
    t_after = check_after_exit(t_after_exit)
    n_pass = check_times(n_times)
    if method not in METHODS:
        raise InputError("method", f"must be one of {', '.join(METHODS)} (got {method!r})")
    for name, tol in (("rtol", rtol), ("atol", atol)):
        if isinstance(tol, bool) or not isinstance(tol, (int, float)) or not 0 < tol < 1:
            raise InputError(name, f"must be a number in (0, 1) (got {tol!r})")
    check_load_size(vehicle.weight, vehicle.e, "vehicle", "weight (mass + unsprung_mass) g: ")
    check_speeds(beam, [vehicle.speed], "vehicle.speed", t_after)
    md = bridge_modes(beam, N, vehicle.e, damping)
    passage = CoupledSystem(md, vehicle, beam.span)
    free = CoupledSystem(md, vehicle, beam.span, free=True)
    t_e = passage.t_exit
    method = cost.choose_method(method, float(md.omega.max()), vehicle.omega_v, t_e, t_after, N)
    n_pass = n_pass or _n_times(md, vehicle, t_e)
    n_free = max(math.ceil(t_after * (n_pass - 1) / t_e), 1) if t_after > 0 else 0
    cost.check_samples(n_pass + n_free)
    sol1 = _solve(passage, (0.0, t_e), np.zeros(2 * md.size + 2), method, rtol, atol)
    sol2 = None
    if t_after > 0:
        sol2 = _solve(free, (t_e, t_e + t_after), sol1.y[:, -1], method, rtol, atol)
    dense = _Solution(sol1.sol, sol2.sol if sol2 else None, (passage, free), xs, md)
    t = np.linspace(0.0, t_e, n_pass)
    if t_after > 0:
        t = np.concatenate([t, t_e + t_after * np.arange(1, n_free + 1) / n_free])
    hist = dense(t)
    extremes = {q: _extremes(dense, q, t, hist[q], vehicle.speed, t_e) for q in QUANTITIES}
    contact_loss = extremes["F"].min.value < 0
    if contact_loss:
        ex = extremes["F"].min
        warnings.warn(
            f"the contact force becomes negative ({ex.value:.4g} N at x = {ex.x_load:.4g} m): "
            "the vehicle would lose contact, which the model does not describe",
            ContactLossWarning,
            stacklevel=2,
        )
    _warn_outside_model(beam, vehicle, extremes)
    nfev = sol1.nfev + (sol2.nfev if sol2 else 0)
    njev = sol1.njev + (sol2.njev if sol2 else 0)
    return VehicleResponse(
        beam=beam,
        vehicle=vehicle,
        x=xs,
        modes=N,
        t_after_exit=t_after,
        t=t,
        x_vehicle=vehicle.speed * t,
        phase=np.where(t <= t_e, "passage", "free"),
        w=hist["w"],
        v=hist["v"],
        theta=hist["theta"],
        y=hist["y"],
        acc=hist["acc"],
        F=hist["F"],
        u_c=hist["u_c"],
        extremes=extremes,
        contact_loss=bool(contact_loss),
        solver={
            "method": method,
            "rtol": rtol,
            "atol": atol,
            "nfev": int(nfev),
            "njev": int(njev),
            "bridge_modes": md.size,
        },
        bridge_modes=md,
        state=hist["state"],
        damping=None if damping is None or damping.undamped else damping,
    )


def _extremes(
    dense: _Solution, q: str, t: np.ndarray, values: np.ndarray, speed: float, t_e: float
) -> Pair[Extreme]:
    """Grid extremes of ``q`` refined on the dense output (``F``: the passage only)."""
    sel = np.flatnonzero(t <= t_e) if q == "F" else np.arange(t.size)
    out = {}
    for kind, sign in (("max", 1.0), ("min", -1.0)):
        i = sel[np.argmax(sign * values[sel])]
        best_t, best = float(t[i]), float(values[i])
        lo, hi = t[max(i - 1, sel[0])], t[min(i + 1, sel[-1])]
        if hi > lo:

            def downhill(tt: float, sign: float = sign) -> float:
                return -sign * float(dense(np.array([tt]))[q][0])

            t_ref, f_ref = minimise_bracketed(downhill, float(lo), float(hi), 1e-9 * max(t_e, 1.0))
            cand = -sign * f_ref
            if sign * cand > sign * best:
                best_t, best = t_ref, cand
        out[kind] = Extreme(
            value=best,
            t=best_t,
            x_load=speed * best_t,
            phase="passage" if best_t <= t_e else "free",
        )
    return Pair(**out)


def _warn_outside_model(
    beam: Beam, vehicle: SprungVehicle, extremes: dict[str, Pair[Extreme]]
) -> None:
    """One :class:`OutsideModelWarning` listing every input or result outside the model."""
    problems = []
    span_mass = beam.m * beam.span
    if vehicle.Mv + vehicle.mw > span_mass:
        problems.append(
            f"the vehicle (Mv + mw = {vehicle.Mv + vehicle.mw:.4g} kg) is heavier than the "
            f"span (m l = {span_mass:.4g} kg)"
        )
    peaks = {q: peak(pair) for q, pair in extremes.items()}
    if peaks["theta"] > MAX_THETA:
        problems.append(f"|theta| reaches {peaks['theta']:.4g} rad (> {MAX_THETA:g} rad)")
    limit = MAX_DEFLECTION * beam.span
    for q in ("w", "v"):
        if peaks[q] > limit:
            problems.append(f"|{q}| reaches {peaks[q]:.4g} m (> l/100 = {limit:.4g} m)")
    if problems:
        warnings.warn(
            "; ".join(problems)
            + ": outside the small-displacement linear model, the results are not physical",
            OutsideModelWarning,
            stacklevel=3,
        )
