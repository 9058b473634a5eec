r"""The moving-load response on any modes: modal superposition with an exact modal load integral.

With the unit-modal-mass modes ``phi_j`` of a supported beam (:mod:`ftvib.free.supports.modes`)
the load ``P`` with eccentricity ``e`` at ``x = c t`` (the work density of
:mod:`ftvib.derivation.energy`) drives the modal coordinates

.. math::

    \ddot q_j + 2\zeta_j\omega_j\dot q_j + \omega_j^2 q_j = f_j(t), \qquad
    f_j(t) = P\,\phi_{w,j}(ct) + e P\,\phi_{\vartheta,j}(ct) \quad (0 \le ct \le L),

and ``f_j = 0`` once the load has left; ``w = sum_j phi_w,j(x) q_j`` (vertical modes, driven by
``P``) and ``(v, theta) = sum_j (phi_v,j, phi_theta,j)(x) q_j`` (coupled modes, driven by ``e P``).
Duhamel's integral ``q_j(t) = int_0^t h_j(t - tau) f_j(tau) d tau`` with the impulse response
``h(s) = Im(e^{nu s}) / omega_D``, ``nu = -zeta omega + i omega_D``, ``omega_D = omega
sqrt(1 - zeta^2)`` (``zeta < 1``; for ``zeta > 1`` ``h(s) = (e^{nu_1 s} - e^{nu_2 s}) / (nu_1 -
nu_2)`` with the two real roots ``nu_1,2`` of ``nu^2 + 2 zeta omega nu + omega^2``) is
evaluated in closed form: on piece ``p`` of the mode (``x_p <= x <= x_p + h_p``, entered at
``tau_p = x_p / c``) the load field is ``sum_k b_pk exp(mu_k (tau - tau_p))`` with ``mu_k = c
lambda_k`` (``lambda_k`` the eigenvalues of ``A(omega_j)``), so

.. math::

    H_p(\Delta) = \int_0^{\Delta} e^{\nu(\Delta - s)} \sum_k b_{pk} e^{\mu_k s}\,ds
      = \sum_k b_{pk}\,\frac{e^{\mu_k\Delta} - e^{\nu\Delta}}{\mu_k - \nu}
      = \sum_k b_{pk}\,e^{\nu\Delta}\,\Delta\,\frac{e^{(\mu_k - \nu)\Delta} - 1}{(\mu_k - \nu)\Delta},

the last form (``numpy.expm1``) where ``|(mu_k - nu) Delta| < 1`` (near the resonance
``mu_k = nu`` of a travelling wave of the mode with the load).  Pieces already crossed enter
through ``R_{p+1} = e^{nu D_p} R_p + H_p(D_p)`` (``D_p = h_p / c``), so at time ``t`` on piece
``p`` (or after the exit, ``p = P``) ``H(t) = e^{nu (t - tau_p)} R_p + H_p(t - tau_p)``: each
term has a real exponent at most ``max Re(lambda) h_p``, and the cost per time is one piece,
not all.  ``q = Im H / omega_D`` and ``dq/dt = Im(nu H) / omega_D``.  The free vibration after
the exit is the same formula (no load term), so both phases are exact.  Accuracy: the terms
are of the size of the mode's exponential parts on a piece (below ``e^{4.73}`` times the
mode's amplitude for bending, the pieces' bound of :mod:`ftvib.free.supports.count`); the
tests compare with adaptive quadrature (``scipy.integrate.quad``) to 1e-10.

A critically damped mode (``|zeta - 1| < 1e-6``), where ``nu_1 = nu_2``, is refused.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ftvib.free.supports.modes import FIELD_INDEX, SupportedMode
from ftvib.model.errors import InputError

#: Largest number of (speed x mode x time x exponent) elements in one array operation.
_CHUNK = 1 << 18

#: Most speeds whose crossed-piece sums one :class:`LoadedModes` keeps.
MAX_CARRIED = 4096

#: Damping ratios this close to 1 (critical damping, a double pole) are refused.
CRITICAL_GAP = 1e-6


@dataclass(frozen=True)
class LoadedModes:
    """The modes of one block, packed for the modal load integral (module docstring).

    Attributes
    ----------
    omega, zeta : ndarray, shape (M,)
        Circular frequencies (rad/s) and modal damping ratios.
    edges : ndarray, shape (M, P + 1)
        Each mode's piece ends in m, padded with the beam's length.
    lam : ndarray, shape (M, K)
        The exponents ``lambda_k`` (1/m, complex).
    b : ndarray, shape (M, P, K)
        The load field's coefficients per piece (``phi_w`` for the vertical block,
        ``phi_theta`` for the coupled one; zero on padded pieces).
    """

    omega: np.ndarray
    zeta: np.ndarray
    edges: np.ndarray
    lam: np.ndarray
    b: np.ndarray
    #: ``R_p`` per (pole, speed): the pieces crossed depend on the speed only (:func:`_crossed`).
    carry: dict = field(default_factory=dict, compare=False, repr=False)

    @property
    def size(self) -> int:
        """The number of modes."""
        return int(self.omega.size)

    def head(self, k: int) -> LoadedModes:
        """Return the first ``k`` modes (the lowest), one object per ``k`` (it keeps its cache)."""
        if k >= self.size:
            return self
        key = ("head", k)
        if key not in self.carry:
            self.carry[key] = LoadedModes(
                self.omega[:k], self.zeta[:k], self.edges[:k], self.lam[:k], self.b[:k]
            )
        return self.carry[key]


def pack(modes: list[SupportedMode], zeta: np.ndarray | None = None) -> LoadedModes:
    """Pack ``modes`` (one block) with their damping ratios (default 0) for :func:`coordinates`.

    Raises
    ------
    InputError
        Naming ``damping`` for a ratio within :data:`CRITICAL_GAP` of 1.
    ValueError
        For a mode without its exponential form (:attr:`SupportedMode.lambdas` empty).
    """
    M = len(modes)
    z = np.zeros(M) if zeta is None else np.asarray(zeta, dtype=float)
    if np.any(np.abs(z - 1.0) < CRITICAL_GAP):
        raise InputError("damping", "a modal ratio of 1 (critical damping) is not supported here")
    if M == 0:
        return LoadedModes(np.zeros(0), z, np.zeros((0, 1)), np.zeros((0, 0)), np.zeros((0, 0, 0)))
    if any(m.lambdas.size == 0 for m in modes):
        raise ValueError("a mode without its exponential form cannot be loaded in closed form")
    P = max(len(m.edges) - 1 for m in modes)
    K = modes[0].lambdas.size
    length = modes[0].length
    edges = np.full((M, P + 1), length)
    b = np.zeros((M, P, K), dtype=complex)
    lam = np.array([m.lambdas for m in modes])
    field = "w" if modes[0].block == "vertical" else "theta"
    for j, m in enumerate(modes):
        n = len(m.edges) - 1
        edges[j, : n + 1] = m.edges
        b[j, :n] = m.coeffs * m.modes[FIELD_INDEX[m.block][field]][None, :]
    omega = np.array([m.omega for m in modes])
    return LoadedModes(omega, z, edges, lam, b)


def _expm1_ratio(w: np.ndarray) -> np.ndarray:
    """``(e^w - 1) / w``, 1 at ``w = 0``."""
    out = np.ones_like(w)
    nz = w != 0
    out[nz] = np.expm1(w[nz]) / w[nz]
    return out


def _piece_integral(b: np.ndarray, mu: np.ndarray, nu: np.ndarray, delta: np.ndarray) -> np.ndarray:
    """``H_p(delta)`` (module docstring); ``b, mu`` (..., K), ``nu, delta`` (...)."""
    z = mu - nu[..., None]
    d = delta[..., None]
    zd = z * d
    e_nu = np.exp(nu * delta)[..., None]
    near = np.abs(zd) < 1.0
    with np.errstate(divide="ignore", invalid="ignore"):
        val = (np.exp(mu * d) - e_nu) / z
    if near.any():
        e_b, d_b = np.broadcast_arrays(e_nu, d, zd)[:2]
        val[near] = e_b[near] * d_b[near] * _expm1_ratio(zd[near])
    return np.einsum("...k,...k->...", b, val)


def _crossed(modes: LoadedModes, pole: int, nu: np.ndarray, c: np.ndarray) -> np.ndarray:
    """``R_p`` of every piece for the speeds ``c`` (S,): (S, M, P + 1), cached per speed."""
    M, P, K = modes.b.shape
    speeds, inverse = np.unique(c, return_inverse=True)
    new = np.array([v for v in speeds if (pole, float(v)) not in modes.carry])
    if new.size:
        tau = modes.edges[None, :, :] / new[:, None, None]
        dur = np.diff(tau, axis=2)
        mu = modes.lam[None, :, :] * new[:, None, None]
        nu_s = np.broadcast_to(nu[None, :], (new.size, M))
        R = np.zeros((new.size, M, P + 1), dtype=complex)
        for p in range(P):
            Hp = _piece_integral(modes.b[None, :, p, :], mu, nu_s, dur[:, :, p])
            R[:, :, p + 1] = np.exp(nu_s * dur[:, :, p]) * R[:, :, p] + Hp
        if len(modes.carry) + new.size > MAX_CARRIED:
            modes.carry.clear()  # the heads too: they are rebuilt on demand
        modes.carry.update({(pole, float(v)): R[i] for i, v in enumerate(new)})
    return np.stack([modes.carry[(pole, float(v))] for v in speeds])[inverse]


def _pole_sum(
    modes: LoadedModes, pole: int, nu: np.ndarray, c: np.ndarray, t: np.ndarray
) -> np.ndarray:
    """``H(t)`` of pole ``nu`` (M,) for speeds ``c`` (S,) at times ``t`` (S, T): (S, M, T)."""
    M, P, K = modes.b.shape
    tau = modes.edges[None, :, :] / c[:, None, None]  # (S, M, P + 1)
    mu = modes.lam[None, :, :] * c[:, None, None]  # (S, M, K)
    # R_p: the pieces already crossed, carried to the entry of piece p
    R = _crossed(modes, pole, nu, c)
    x_load = c[:, None] * t  # (S, T)
    # the piece holding the load: the piece ends passed (padded ends are L; P after the exit)
    p = np.sum(modes.edges[None, :, 1:, None] <= x_load[:, None, None, :], axis=2)  # (S, M, T)
    delta = t[:, None, :] - np.take_along_axis(tau, p, axis=2)
    Rp = np.take_along_axis(R, p, axis=2)
    on = (p < P)[..., None]
    bj = modes.b[np.arange(M)[None, :, None], np.minimum(p, P - 1)] * on  # (S, M, T, K)
    nu_t = np.broadcast_to(nu[None, :, None], delta.shape)
    current = _piece_integral(bj, mu[:, :, None, :], nu_t, delta)
    return np.exp(nu_t * delta) * Rp + current


def _poles(omega: np.ndarray, zeta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return ``(nu_1, nu_2)``: ``nu_2 = conj(nu_1)`` for ``zeta < 1``, the real roots above."""
    under = zeta < 1.0
    root = np.sqrt(np.abs(1.0 - zeta**2))
    nu1 = np.where(under, -zeta * omega + 1j * omega * root, -zeta * omega + omega * root)
    nu2 = np.where(under, np.conj(nu1), -zeta * omega - omega * root)
    return nu1.astype(complex), nu2.astype(complex)


def coordinates(
    modes: LoadedModes, c: np.ndarray, t: np.ndarray, *, rate: bool = False
) -> np.ndarray:
    """Return the modal coordinates ``q_j(t)`` per unit load (or ``dq_j/dt``): shape (S, M, T).

    Parameters
    ----------
    modes : LoadedModes
        The packed modes of one block.
    c : ndarray, shape (S,)
        Speeds in m/s.
    t : ndarray, shape (S, T)
        Times in s from the load's entry at ``x = 0``.
    rate : bool
        Return ``dq/dt``.
    """
    c = np.asarray(c, dtype=float)
    t = np.asarray(t, dtype=float)
    S, T = t.shape
    M = modes.size
    out = np.zeros((S, M, T))
    if M == 0:
        return out
    nu1, nu2 = _poles(modes.omega, modes.zeta)
    under = modes.zeta < 1.0
    K = max(1, modes.lam.shape[1])
    t_step = max(1, min(T, _CHUNK // (M * K)))
    s_step = max(1, _CHUNK // (M * K * t_step))
    for s0 in range(0, S, s_step):
        sl = slice(s0, s0 + s_step)
        for t0 in range(0, T, t_step):
            tl = slice(t0, t0 + t_step)
            H1 = _pole_sum(modes, 1, nu1, c[sl], t[sl, tl])
            f1 = nu1[None, :, None] * H1 if rate else H1
            part = np.imag(f1) / (np.imag(nu1)[None, :, None] + ~under[None, :, None])
            if np.any(~under):
                H2 = _pole_sum(modes, 2, nu2, c[sl], t[sl, tl])
                f2 = nu2[None, :, None] * H2 if rate else H2
                over = np.real(f1 - f2) / np.real(nu1 - nu2 + under)[None, :, None]
                part = np.where(under[None, :, None], part, over)
            out[sl, :, tl] = part
    return out


def shapes_at(modes: list[SupportedMode], x: float) -> np.ndarray:
    """Return ``(phi_w, phi_v, phi_theta)`` of each mode at ``x``: shape (3, M)."""
    if not modes:
        return np.zeros((3, 0))
    return np.array([[float(f) for f in m.shape(x)] for m in modes]).T
