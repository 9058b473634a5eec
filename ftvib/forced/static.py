"""Static response to a force ``P`` and torque ``e P`` at ``x = a``.

The reference of the dynamic amplification (Eqs. 16 with the inertia terms dropped).

Computed as sine series over ``n = 1..n_terms`` without any eigen decomposition:

* vertical, Eq. (18a) without inertia: ``T_n = F_n / omega_kn^2`` with
  ``F_n = (2 P / (m l)) sin(k a)``, i.e. ``amp_vertical(omega_kn, P) / omega_kn`` (kernels
  ``amp_vertical`` and ``omega_k2``);
* lateral-torsional: ``K_n q_n = f_n`` with the 2 x 2 stiffness of mode ``n`` in
  ``(v, theta) = q_n sin(k x)`` from the strain energy and the generalized force of the
  torque, ``f_n = (0, e P sin(k a))``; ``K_n^-1 (0, 1)`` is derived symbolically
  (:func:`ftvib.derivation.modal.torque_flexibility`, kernel ``torque_flex``) as
  ``(-zM, 1) / S_n`` with the shear-centre torsional stiffness ``S_n = (l/2) k^2 (E CM k^2
  + G Jd)``, so no determinant is formed in floating point (it cancels for a tee).

With no lateral load ``v + zM theta`` (the shear-centre displacement) vanishes and
``E CM theta'''' - G Jd theta'' = e P delta(x - a)``; the tests compare the series with the
closed forms ``P l^3 / (48 E Jy)`` and the fork-supported beam's
``theta(l/2) = e P / (2 G Jd kappa) (kappa l/2 - tanh(kappa l/2))`` for a midspan load.
The series terms fall like ``n^-4``; the default 2000 terms leave a truncation error of about
1e-10 relative.
"""

from __future__ import annotations

import math

import numpy as np

from ftvib.codegen import kernel
from ftvib.forced.extremes import minimise_bracketed
from ftvib.forced.series import check_section
from ftvib.free.sine_modes import beam_args, vertical_omegas
from ftvib.model.beam import Beam

#: Default number of sine terms of the static series.
STATIC_TERMS = 2000


def _coefficients(
    beam: Beam, n_terms: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per unit load: ``(k, cw, cv, ctheta)`` with ``q(x; a) = sum c sin(k a) sin(k x)``."""
    n = np.arange(1, n_terms + 1)
    args = beam_args(beam)
    omega = vertical_omegas(beam, n_terms)
    cw = np.asarray(kernel("amp_vertical")(omega, 1.0, args), dtype=float) / omega
    # K^-1 (0, 1) as derived (kernel torque_flex): 1/S and -zM/S with the shear-centre
    # stiffness S = K22 - K12^2/K11 = (l/2) k^2 (E CM k^2 + G Jd), never the difference
    # K11 K22 - K12^2, which cancels log10(zM^2 Jz / CM) digits (a tee: CM << zM^2 Jz).
    cv, ctheta = (np.asarray(a, dtype=float) for a in kernel("torque_flex")(n, args))
    return n * math.pi / beam.span, cw, cv, ctheta


def static_response(
    beam: Beam,
    P: float,
    e: float,
    x_load: float | np.ndarray,
    *,
    x: float | None = None,
    n_terms: int = STATIC_TERMS,
) -> dict[str, np.ndarray]:
    """Return the static ``w, v, theta`` at section ``x`` (default midspan) for the load at ``x_load``.

    Parameters
    ----------
    beam : Beam
        The beam.
    P, e : float
        Force (N) and eccentricity (m); the torque is ``e P``.
    x_load : float or array_like
        Load position(s) in m.
    x : float, optional
        Section in m; default midspan.
    n_terms : int
        Sine terms.

    Returns
    -------
    dict
        ``{"w": ..., "v": ..., "theta": ...}`` (m, m, rad), each shaped like ``x_load``.
    """
    xs = check_section(beam, x)
    k, cw, cv, ct = _coefficients(beam, n_terms)
    a = np.asarray(x_load, dtype=float)
    basis = np.sin(np.multiply.outer(a, k)) * np.sin(k * xs)
    return {
        "w": P * basis @ cw,
        "v": e * P * basis @ cv,
        "theta": e * P * basis @ ct,
    }


def static_extremes(
    beam: Beam,
    P: float,
    e: float,
    *,
    x: float | None = None,
    n_terms: int = STATIC_TERMS,
    n_positions: int = 401,
) -> dict[str, dict[str, float]]:
    """Return the largest static response at section ``x`` over all load positions.

    For each quantity the signed extreme of largest magnitude of the static influence line
    (sampled at ``n_positions`` load positions, then refined by
    :func:`ftvib.forced.extremes.minimise_bracketed` between the best sample's neighbours).

    Returns
    -------
    dict
        ``{q: {"value": ..., "x_load": ...}}`` for ``q`` in ``w, v, theta``.
    """
    xs = check_section(beam, x)
    k, cw, cv, ct = _coefficients(beam, n_terms)
    coef = np.stack([cw * P, cv * e * P, ct * e * P]) * np.sin(k * xs)  # (3, n)

    grid = np.linspace(0.0, beam.span, n_positions)
    vals = coef @ np.sin(np.multiply.outer(k, grid))
    i = np.argmax(np.abs(vals), axis=1)
    h = beam.span / (n_positions - 1)
    out = {}
    for j, q in enumerate(("w", "v", "theta")):
        sign = 1.0 if vals[j, i[j]] >= 0 else -1.0
        lo = max(grid[i[j]] - h, 0.0)
        hi = min(grid[i[j]] + h, beam.span)

        def downhill(a: float, j: int = j, sign: float = sign) -> float:
            return -sign * float(coef[j] @ np.sin(a * k))

        x_best, f_best = minimise_bracketed(downhill, float(lo), float(hi), 1e-10 * beam.span)
        if abs(f_best) < abs(vals[j, i[j]]):  # keep the grid point if refinement lost
            out[q] = {"value": float(vals[j, i[j]]), "x_load": float(grid[i[j]])}
        else:
            out[q] = {"value": -sign * f_best, "x_load": x_best}
    return out
