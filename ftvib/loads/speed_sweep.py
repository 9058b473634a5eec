r"""Quasi-static response of a convoy and its dynamic amplification over a range of speeds.

The quasi-static response (Eq. 16 without the inertia terms) of the convoy with its front
axle at ``s`` is the superposition of the static influence lines (:func:`ftvib.forced.static.
static_response`) of the axles on the span:

.. math::

    q_{st}(s) = \sum_{j:\; 0 \le s - d_j \le l} P_j\, \eta_q(s - d_j)
    \quad(\times e_j \text{ for } v, \vartheta).

Its envelope over ``0 <= s <= l + L`` is sampled on a grid that contains every position at
which an axle stands on the section (the kinks of the influence lines of ``theta`` and
``v`` under a concentrated torque).  The dynamic amplification of a quantity is the
largest dynamic magnitude over the passage (and free phase) divided by the largest
quasi-static magnitude, as for one load in :mod:`ftvib.forced.speed_sweep`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ftvib.forced.damping import Damping
from ftvib.forced.extremes import Pair, join_extrema
from ftvib.forced.response import QUANTITIES, check_after_exit, damping_summary, time_grid
from ftvib.forced.series import DEFAULT_MODES, check_modes, check_section
from ftvib.forced.static import static_response
from ftvib.loads.axles import Convoy
from ftvib.loads.response import _Axles, convoy_extremes, passage_times, series_for
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError

#: Sine terms of the envelope's static series (the terms fall like ``n^-4``: the
#: truncation error is about ``n^-3 / 3``, 5e-9 relative for 400 terms).
ENVELOPE_TERMS = 400

#: Front-axle positions of the sampled envelope (plus the kinks).
ENVELOPE_POSITIONS = 2001

#: Speeds evaluated per batch (memory bound: speeds x axles x samples x modes).
_BATCH = 50


def convoy_static(
    beam: Beam,
    convoy: Convoy,
    x_front: np.ndarray,
    *,
    x: float | None = None,
    n_terms: int = ENVELOPE_TERMS,
) -> dict[str, np.ndarray]:
    """Quasi-static ``w, v, theta`` at section ``x`` for front-axle positions ``x_front``."""
    xs = check_section(beam, x)
    s = np.asarray(x_front, dtype=float)
    out = {q: np.zeros(s.shape) for q in QUANTITIES}
    for a in convoy.axles:
        pos = s - a.offset
        on = (pos >= 0.0) & (pos <= beam.span)
        st = static_response(beam, a.P, a.e, np.clip(pos, 0.0, beam.span), x=xs, n_terms=n_terms)
        for q in QUANTITIES:
            out[q] += np.where(on, st[q], 0.0)
    return out


def static_envelope(
    beam: Beam, convoy: Convoy, *, x: float | None = None, n_positions: int = ENVELOPE_POSITIONS
) -> dict[str, dict[str, float]]:
    """Largest and smallest quasi-static ``w, v, theta`` over the passage.

    Returns ``{q: {"max", "x_front_at_max", "min", "x_front_at_min"}}``.
    """
    xs = check_section(beam, x)
    d = np.array([a.offset for a in convoy.axles])
    reach = beam.span + convoy.length
    kinks = np.concatenate([xs + d, d, beam.span + d])
    s = np.unique(np.concatenate([np.linspace(0.0, reach, n_positions), kinks]))
    st = convoy_static(beam, convoy, s, x=xs)
    out = {}
    for q in QUANTITIES:
        i, k = int(np.argmax(st[q])), int(np.argmin(st[q]))
        out[q] = {
            "max": float(st[q][i]),
            "x_front_at_max": float(s[i]),
            "min": float(st[q][k]),
            "x_front_at_min": float(s[k]),
        }
    return out


@dataclass(frozen=True)
class ConvoySweep:
    """Extremes and dynamic amplification of a convoy over speeds.

    Attributes
    ----------
    speeds : ndarray
        m/s.
    extremes : dict
        ``extremes[q]``: a :class:`~ftvib.forced.extremes.Pair` of arrays over the speeds
        (``.max``, ``.min``).
    static : dict
        :func:`static_envelope`.
    amplification : dict
        ``{q: ndarray or None}``: ``max |dynamic| / max |quasi-static|`` (``None`` where the
        quasi-static response is identically 0).
    damping : Damping or None
        The modal damping used (``None``: undamped, the paper's model).  The quasi-static
        reference has no inertia and is the same with or without damping.
    """

    speeds: np.ndarray
    extremes: dict[str, Pair[np.ndarray]]
    static: dict[str, dict[str, float]]
    amplification: dict[str, np.ndarray | None]
    damping: Damping | None = None

    def as_json(self) -> dict:
        """JSON-ready dict (lists)."""
        return {
            "speeds": self.speeds.tolist(),
            "extremes": {
                q: {k: v.tolist() for k, v in pair.items()} for q, pair in self.extremes.items()
            },
            "static": self.static,
            "amplification": {
                q: None if a is None else a.tolist() for q, a in self.amplification.items()
            },
            "damping": damping_summary(self.damping),
        }


def convoy_speed_sweep(
    beam: Beam,
    convoy: Convoy,
    speeds: Any,
    *,
    x: float | None = None,
    modes: int = DEFAULT_MODES,
    t_after_exit: float = 0.0,
    damping: Damping | None = None,
) -> ConvoySweep:
    """Refined extremes of the convoy's response and its amplification at each speed.

    Parameters
    ----------
    beam, convoy
        The beam and the axles (the convoy's own speed is ignored).
    speeds : array_like
        Speeds in m/s, each > 0.
    x : float, optional
        Section (default midspan).
    modes : int
        Half-wave numbers.
    t_after_exit : float
        Free vibration after the last axle left, s (0: passage only).
    damping : Damping, optional
        Modal damping ratios of the beam; default undamped (the paper's model).
    """
    N = check_modes(modes)
    xs = check_section(beam, x)
    t_after = check_after_exit(t_after_exit)
    c_all = np.atleast_1d(np.asarray(speeds, dtype=float))
    if c_all.size == 0 or not np.all(np.isfinite(c_all) & (c_all > 0)):
        raise InputError("speeds", "must be one or more finite speeds > 0 m/s")
    axles = _Axles.of(convoy)
    series = series_for(beam, N, xs, damping)
    reach = beam.span + convoy.length
    parts = []
    for b0 in range(0, c_all.size, _BATCH):
        c = c_all[b0 : b0 + _BATCH]
        t = time_grid(reach, c, passage_times(series, reach, float(c.min())), t_after)
        parts.append(convoy_extremes(series, axles, c, t, [N])[N])
    joined = {q: join_extrema([part[q] for part in parts]) for q in QUANTITIES}
    ext = {q: r.values() for q, r in joined.items()}
    static = static_envelope(beam, convoy, x=xs)
    amp: dict[str, np.ndarray | None] = {}
    for q in QUANTITIES:
        ref = max(abs(static[q]["max"]), abs(static[q]["min"]))
        amp[q] = joined[q].peak() / ref if ref > 0 else None
    return ConvoySweep(c_all, ext, static, amp, series.damping)
