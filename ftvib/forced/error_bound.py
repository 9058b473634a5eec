r"""A-priori rounding-error bound of the modal sums of the moving-load response (Eqs. 17-19).

The response is ``q(t) = s sum_j a_j I(Omega_j, omega_j, t)`` (:mod:`ftvib.forced.series`; ``s = P``
for ``w`` and ``e P`` for ``v`` and ``theta``).  In double precision each term carries an
error of a few units of rounding ``u`` of its own size, plus the phase error of
``sin(omega t)``: ``omega`` is rounded, so the phase ``omega t`` is off by about
``u omega t``.  Two regimes make the sum lose all its digits although every term is right:

* very long histories (slow loads, long free-vibration tails): ``u omega t`` grows until
  the phase is noise (``omega t ~ 1e15`` rad);
* loads far above the critical speed: the passage is an impulse, ``v`` is a near-perfect
  cancellation between the two coupled branches of each ``n``, and its value falls below
  the rounding of the terms.

Each modal function is computed from terms of size at most

.. math::

    T_p = \frac{\min(1, \omega t_e) + \min(\omega t_e, 2\omega/|\Omega - \omega|)}
               {\Omega + \omega}

during the passage (the two terms of the stable form of Eq. 19, ``t <= t_e = l / c``;
``omega t sinc(d t / 2) <= 2 omega / |d|``), and for the free vibration after ``t_e`` of
``T_f = T_p + Omega min(t_e, 2/|Omega - omega|) / (Omega + omega)`` (the state ``I(t_e)``
and ``I'(t_e) / omega``).  The rounding error of the sum is bounded by

.. math::

    \varepsilon_q = u\,(F + M) \sum_j |a_j|\, T_j\, (1 + \omega_j t_{max} + \Omega_j t_e)

with ``F`` = :data:`FLOPS` operations per term, ``M`` terms, and the last factor the growth
of the phase error; times the load, plus ``(F + M)`` times the spacing of subnormal
numbers (4.9e-324) for results near underflow.  :func:`check_rounding`
refuses (``InputError`` naming ``load``) a response whose bound exceeds
:data:`MAX_RELATIVE_ROUNDING` of the largest magnitude of the quantity, instead of printing
rounding noise.  Damped modes (:mod:`ftvib.derivation.damped`) use the same bound: the
terms of their stable form are at most the undamped ones with ``omega_D`` for ``omega``
(they divide by ``|a + i delta| >= |Omega - omega_D|`` and carry ``exp(-a t) <= 1``), an
estimate, not a proof, that is conservative for long free-vibration tails.  Heavily damped
modes (``zeta >= 1/2``, :mod:`ftvib.derivation.overdamped`) have terms of at most ``2 omega /
(omega^2 + Omega^2)`` times bounded free responses, below the undamped terms as well.  ``tests/unit/test_numerics_hard.py`` compares the bound with the actual
error against an mpmath evaluation of the same series.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ftvib.model.errors import InputError

#: Unit roundoff of doubles.
UNIT_ROUNDOFF = float(np.finfo(float).eps) / 2

_SUBNORMAL = float(np.finfo(float).smallest_subnormal)

#: Floating-point operations per modal term (kernels ``duhamel``/``duhamel_free``).
FLOPS = 16

#: Largest estimated rounding error of a reported extreme, relative to the quantity's
#: largest magnitude.
MAX_RELATIVE_ROUNDING = 1e-6


def rounding_bounds(series: Any, c: np.ndarray, t_max: np.ndarray) -> dict[str, np.ndarray]:
    """Bounds of the absolute rounding error of the unit-load sums, per speed.

    Parameters
    ----------
    series : ftvib.forced.series.ModalSeries
        The modal terms (weights per unit load).
    c : ndarray, shape (S,)
        Speeds in m/s.
    t_max : ndarray, shape (S,)
        Last time of each history in s.

    Returns
    -------
    dict
        ``{"w": (S,), "v": (S,), "theta": (S,)}``: ``w`` per N, ``v`` and ``theta`` per N m.
    """
    c = np.asarray(c, dtype=float)[:, None]
    t_e = series.beam.span / c
    t_max = np.asarray(t_max, dtype=float)[:, None]
    out = {}
    families = {
        "w": (series.k_w, series.omega_w, series.a_w),
        "v": (series.k_c, series.omega_c, series.a_v),
        "theta": (series.k_c, series.omega_c, series.a_theta),
    }
    with np.errstate(divide="ignore", over="ignore"):
        for q, (k, omega, a) in families.items():
            Om = k[None, :] * c
            om = omega[None, :]
            gap = np.abs(Om - om)
            T = (np.minimum(1.0, om * t_e) + np.minimum(om * t_e, 2.0 * om / gap)) / (Om + om)
            free = T + Om * np.minimum(t_e, 2.0 / gap) / (Om + om)
            T = np.where(t_max > t_e * (1.0 + 1e-12), free, T)
            growth = 1.0 + om * t_max + Om * t_e
            terms = np.abs(a)[None, :] * T * growth
            out[q] = UNIT_ROUNDOFF * (FLOPS + a.size) * np.sum(terms, axis=1)
    return out


def check_rounding(
    series: Any,
    P: np.ndarray,
    e: np.ndarray,
    c: np.ndarray,
    t_max: np.ndarray,
    scale: dict[str, np.ndarray],
) -> None:
    """Refuse results that would be rounding noise (see the module docstring).

    Parameters
    ----------
    series : ftvib.forced.series.ModalSeries
        The modal terms.
    P, e, c, t_max : ndarray, shape (S,)
        Force (N), eccentricity (m), speed (m/s) and last time (s) of each history.
    scale : dict
        ``{q: (S,)}``: the largest magnitude of each computed quantity (``max(|max|, |min|)``).

    Raises
    ------
    InputError
        Naming ``load``, with the quantity, the speed and the estimated relative error.
    """
    P, e, c = (np.asarray(x, dtype=float) for x in (P, e, c))
    bounds = rounding_bounds(series, c, t_max)
    for q, b in bounds.items():
        load = np.abs(P) if q == "w" else np.abs(e * P)
        # Plus the absolute spacing of subnormal numbers, for results near underflow.
        terms = series.a_w.size if q == "w" else series.a_v.size
        absolute = b * load + (FLOPS + terms) * _SUBNORMAL
        s = np.asarray(scale[q], dtype=float)
        with np.errstate(divide="ignore", invalid="ignore"):
            rel = np.where(s > 0, absolute / s, 0.0)
        bad = np.nonzero(~(rel <= MAX_RELATIVE_ROUNDING))[0]
        if bad.size:
            i = bad[np.argmax(np.nan_to_num(rel[bad], nan=np.inf))]
            raise InputError(
                "load",
                f"the {q} history at {c[i]:.6g} m/s is not resolved in double precision: "
                f"its rounding error is estimated at {rel[i]:.1e} of its largest value "
                f"(at most {MAX_RELATIVE_ROUNDING:g} is reported); the passage is too fast "
                "or the history too long for its frequencies",
            )
