r"""Coupled equations of the sprung-mass vehicle and the modal beam (vehicle-bridge interaction).

The beam is the paper's modal model (Eq. 17): vertical modes ``X_n = sin(k_n x)``,
``k_n = n pi / l``, with ``omega_kn`` (Eq. 7) and modal mass ``m l / 2``; coupled
lateral-torsional modes ``(Z_n, Psi_n) = (v_nj, theta_nj) sin(k_n x)`` (Eq. 11, the
normalised shapes of :func:`ftvib.free.sine_modes.coupled_modes`) with modal mass
``(l/2)(m v_nj^2 + ThetaM theta_nj^2)`` (= ``theta_nj^2 (l/2)(m r^2 + ThetaM)`` of Eq. 19b).
The work of a vertical force ``F`` at ``x = c t`` with eccentricity ``e`` is
``F [w(ct) + e theta(ct)]`` (:func:`ftvib.derivation.energy.load_work_density`), so the
contact point's work-conjugate displacement and the generalized forces are

.. math::

    u_c = \sum_i \phi_i(t)\, q_i, \qquad Q_i = F\,\phi_i(t), \qquad
    \phi_i = a_i \sin(k_i c t),\quad a_i = 1 \text{ (vertical)},\ e\,\theta_{nj}
    \text{ (coupled)},

(zero once the vehicle has left, ``t > t_e = l / c``).  Downward is positive, as the paper's
``P``.  The vehicle's body displacement ``y`` is measured from its static equilibrium on a
rigid road, the suspension stretch is ``s = y - u_c`` (``u_c`` with its total time
derivative, convective terms included), and the unsprung mass ``m_w`` moves with ``u_c``:

.. math::

    M_i (\ddot q_i + 2\zeta_i\omega_i\dot q_i + \omega_i^2 q_i) &= F\,\phi_i, \\
    M_v \ddot y + k_v s + c_v \dot s &= 0, \\
    F &= (M_v + m_w) g + k_v s + c_v \dot s - m_w \ddot u_c,

with ``ddot u_c = phi . ddot q + 2 phidot . qdot + phiddot . q``.  The ``m_w`` term makes the
mass matrix ``diag(M) + m_w phi phi^T``, inverted by the Sherman-Morrison formula.  The
load is tied to the vehicle's weight ``(M_v + m_w) g``, so it vanishes with the mass; in the
limit ``M_v / (m l) -> 0`` (``m_w = 0``) the inertia terms drop out relative to the weight,
``F / ((M_v + m_w) g) -> 1``, and the response per unit weight tends to the moving-force
solution of the paper's Eq. (18) (per unit ``P``); the deviation is first order in
``M_v / (m l)``.  Not covered: loss of contact (the model assumes contact; a negative
``F`` is reported), road roughness, pitching, second-order effects.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ftvib.forced.damping import Damping
from ftvib.free.sine_modes import coupled_modes, vertical_omegas
from ftvib.model.beam import Beam
from ftvib.vehicle.model import SprungVehicle


@dataclass(frozen=True)
class BridgeModes:
    """The modes of the beam loaded by the vehicle (vertical first, then coupled).

    Attributes
    ----------
    k : ndarray, shape (M,)
        Wave numbers ``n pi / l``, 1/m.
    omega : ndarray, shape (M,)
        Circular frequencies, rad/s.
    zeta : ndarray, shape (M,)
        Modal damping ratios.
    mass : ndarray, shape (M,)
        Modal masses, kg (vertical, q in m) or kg m^2 (coupled, q in rad).
    a : ndarray, shape (M,)
        Amplitude of ``phi_i``: 1 (vertical) or ``e theta_nj`` (coupled), m per unit ``q``.
    cw, cv, ct : ndarray, shape (M,)
        ``w``, ``v``, ``theta`` per unit ``q`` times ``sin(k x)``: (1, 0, 0) vertical and
        ``(0, v_nj, theta_nj)`` coupled.
    n : ndarray of int, shape (M,)
        Half-wave number of each mode.
    vertical : ndarray of bool, shape (M,)
        True for the vertical modes.
    """

    k: np.ndarray
    omega: np.ndarray
    zeta: np.ndarray
    mass: np.ndarray
    a: np.ndarray
    cw: np.ndarray
    cv: np.ndarray
    ct: np.ndarray
    n: np.ndarray
    vertical: np.ndarray

    @property
    def size(self) -> int:
        """Number of modes ``M``."""
        return int(self.k.size)


def bridge_modes(beam: Beam, n_max: int, e: float, damping: Damping | None = None) -> BridgeModes:
    """Return the vertical and coupled modes ``n = 1..n_max`` that the eccentric vehicle loads.

    Coupled modes without rotation (``theta_nj = 0``: the pure lateral modes of ``zM = 0``)
    and, for ``e = 0``, all coupled modes are not loaded and are left out (exact).
    """
    damping = damping or Damping()
    n = np.arange(1, n_max + 1)
    k = n * np.pi / beam.span
    omega_w = vertical_omegas(beam, n_max)
    zeta_w = np.asarray(damping.vertical_ratios(omega_w), dtype=float)
    cm = coupled_modes(beam, n_max)
    zeta_c = np.asarray(damping.coupled_ratios(cm.omega), dtype=float)
    keep = (cm.theta_part != 0) & (e != 0)
    nn = np.broadcast_to(n[:, None], cm.omega.shape)[keep]
    kc = np.broadcast_to(k[:, None], cm.omega.shape)[keep]
    vp, tp = cm.v_part[keep], cm.theta_part[keep]
    Mw = np.full(n_max, beam.m * beam.span / 2)
    Mc = beam.span / 2 * (beam.m * vp**2 + beam.ThetaM * tp**2)
    Mvert, Mcoup = n_max, int(nn.size)
    return BridgeModes(
        k=np.concatenate([k, kc]),
        omega=np.concatenate([omega_w, cm.omega[keep]]),
        zeta=np.concatenate([zeta_w, zeta_c[keep]]),
        mass=np.concatenate([Mw, Mc]),
        a=np.concatenate([np.ones(Mvert), e * tp]),
        cw=np.concatenate([np.ones(Mvert), np.zeros(Mcoup)]),
        cv=np.concatenate([np.zeros(Mvert), vp]),
        ct=np.concatenate([np.zeros(Mvert), tp]),
        n=np.concatenate([n, nn]),
        vertical=np.concatenate([np.ones(Mvert, bool), np.zeros(Mcoup, bool)]),
    )


class CoupledSystem:
    """First-order form ``z' = f(t, z)`` of the coupled equations (module docstring).

    The state is ``z = (q, qdot, y, ydot)`` of length ``2 M + 2``.  All methods accept
    ``t`` of shape (T,) with ``z`` of shape (2M+2, T) as well as a scalar ``t`` with ``z``
    of shape (2M+2,).

    Parameters
    ----------
    modes : BridgeModes
        The beam's modes.
    vehicle : SprungVehicle
        The vehicle.
    span : float
        Span ``l`` in m (the vehicle is on it for ``0 <= c t <= l``).
    free : bool
        The phase after the exit: the vehicle on a rigid road (``phi = 0`` for every ``t``).
    """

    def __init__(
        self, modes: BridgeModes, vehicle: SprungVehicle, span: float, free: bool = False
    ) -> None:
        self.free = free
        self.modes = modes
        self.vehicle = vehicle
        self.span = span
        self.t_exit = span / vehicle.speed
        self.M = modes.size
        self._Kd = modes.omega**2  # K_i / M_i
        self._Cd = 2.0 * modes.zeta * modes.omega  # C_i / M_i
        self._kc = modes.k * vehicle.speed
        self._kc2 = self._kc**2
        self._akc = modes.a * self._kc
        self._inv = 1.0 / modes.mass

    def shape(self, t: np.ndarray | float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``phi, dphi/dt, d2phi/dt2`` at the contact point, shape (M,) or (M, T)."""
        tt = np.asarray(t, dtype=float)
        arg = np.multiply.outer(self._kc, tt)
        on = (tt >= 0) & (tt <= self.t_exit) & (not self.free)
        a = self.modes.a.reshape((-1,) + (1,) * tt.ndim)
        phi = a * np.sin(arg) * on
        dphi = a * np.cos(arg) * self._kc.reshape(a.shape) * on
        ddphi = -(self._kc.reshape(a.shape) ** 2) * phi
        return phi, dphi, ddphi

    def terms(self, t: np.ndarray | float, z: np.ndarray) -> dict[str, np.ndarray]:
        """Everything at ``(t, z)``: ``qddot, yddot, F, u_c, udot_c, uddot_c, s``."""
        veh = self.vehicle
        M = self.M
        q, qd = z[:M], z[M : 2 * M]
        y, yd = z[2 * M], z[2 * M + 1]
        phi, dphi, ddphi = self.shape(t)
        u = np.sum(phi * q, axis=0)
        ud = np.sum(phi * qd, axis=0) + np.sum(dphi * q, axis=0)
        s, sd = y - u, yd - ud
        susp = veh.kv * s + veh.cv * sd
        G = veh.weight + susp - veh.mw * (2 * np.sum(dphi * qd, axis=0) + np.sum(ddphi * q, axis=0))
        inv = (1.0 / self.modes.mass).reshape((-1,) + (1,) * (q.ndim - 1))
        Kd = self._Kd.reshape(inv.shape)
        Cd = self._Cd.reshape(inv.shape)
        base = -Kd * q - Cd * qd + inv * phi * G  # qddot without the m_w phi.qddot term
        if veh.mw:
            dphi_inv = inv * phi
            beta = veh.mw / (1.0 + veh.mw * np.sum(phi * dphi_inv, axis=0))
            qdd = base - dphi_inv * beta * np.sum(phi * base, axis=0)
        else:
            qdd = base
        udd = np.sum(phi * qdd, axis=0) + 2 * np.sum(dphi * qd, axis=0) + np.sum(ddphi * q, axis=0)
        F = veh.weight + susp - veh.mw * udd
        return {"qdd": qdd, "ydd": -susp / veh.Mv, "F": F, "u": u, "ud": ud, "udd": udd, "s": s}

    def rhs(self, t: float, z: np.ndarray) -> np.ndarray:
        """``z'`` for :func:`scipy.integrate.solve_ivp` (scalar ``t``; same as :meth:`terms`)."""
        veh = self.vehicle
        M = self.M
        q, qd = z[:M], z[M : 2 * M]
        y, yd = z[2 * M], z[2 * M + 1]
        out = np.empty_like(z)
        out[:M] = qd
        out[2 * M] = yd
        base = -self._Kd * q - self._Cd * qd
        if self.free or not 0.0 <= t <= self.t_exit:
            susp = veh.kv * y + veh.cv * yd
            out[M : 2 * M] = base
            out[2 * M + 1] = -susp / veh.Mv
            return out
        arg = self._kc * t
        phi = self.modes.a * np.sin(arg)
        dphi = self._akc * np.cos(arg)
        conv = dphi @ q  # convective part of u_c'
        susp = veh.kv * (y - phi @ q) + veh.cv * (yd - phi @ qd - conv)
        G = veh.weight + susp
        if veh.mw:
            G -= veh.mw * (2.0 * (dphi @ qd) - self._kc2 @ (phi * q))
        w = self._inv * phi
        base += w * G
        if veh.mw:
            base -= w * (veh.mw * (phi @ base) / (1.0 + veh.mw * (phi @ w)))
        out[M : 2 * M] = base
        out[2 * M + 1] = -susp / veh.Mv
        return out

    def jac(self, t: float, z: np.ndarray) -> np.ndarray:
        """``df/dz`` (the system is linear: ``f = A(t) z + b(t)``), shape (2M+2, 2M+2)."""
        veh = self.vehicle
        M = self.M
        phi, dphi, ddphi = self.shape(t)
        inv = 1.0 / self.modes.mass
        # d G / d(q, qdot, y, ydot) and the rows of D^-1 (-K q - C qdot + phi G).
        dG_q = -veh.kv * phi - veh.cv * dphi - veh.mw * ddphi
        dG_qd = -veh.cv * phi - 2 * veh.mw * dphi
        B = np.zeros((M, 2 * M + 2))
        B[:, :M] = np.diag(-self._Kd) + np.outer(inv * phi, dG_q)
        B[:, M : 2 * M] = np.diag(-self._Cd) + np.outer(inv * phi, dG_qd)
        B[:, 2 * M] = inv * phi * veh.kv
        B[:, 2 * M + 1] = inv * phi * veh.cv
        if veh.mw:
            w = inv * phi
            beta = veh.mw / (1.0 + veh.mw * float(phi @ w))
            B = B - np.outer(w * beta, phi @ B)
        J = np.zeros((2 * M + 2, 2 * M + 2))
        J[:M, M : 2 * M] = np.eye(M)
        J[M : 2 * M] = B
        J[2 * M, 2 * M + 1] = 1.0
        J[2 * M + 1, :M] = (veh.kv * phi + veh.cv * dphi) / veh.Mv
        J[2 * M + 1, M : 2 * M] = veh.cv * phi / veh.Mv
        J[2 * M + 1, 2 * M] = -veh.kv / veh.Mv
        J[2 * M + 1, 2 * M + 1] = -veh.cv / veh.Mv
        return J

    def scales(self) -> np.ndarray:
        """Magnitude of each state component for the absolute tolerance, shape (2M+2,).

        ``q_i``: the static response of the family's ``n = 1`` mode to the weight at its
        antinode, ``W |a_1| / K_1`` (coupled: the largest of the two branches); ``y``: the
        vertical one.  Rates: the same times the family's lowest ``omega``.
        """
        md = self.modes
        static = self.vehicle.weight * np.abs(md.a) / (md.mass * md.omega**2)
        sq = np.empty(self.M)
        rate = np.empty(self.M)
        for fam in (md.vertical, ~md.vertical):
            if np.any(fam):
                first = fam & (md.n == md.n[fam].min())
                sq[fam] = static[first].max()
                rate[fam] = sq[fam] * md.omega[first].min()
        return np.concatenate([sq, rate, [sq[0], rate[0]]])
