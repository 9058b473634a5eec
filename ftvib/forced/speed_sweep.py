"""Extreme responses against the load speed: dynamic amplification and critical speeds.

For each speed the refined extremes of ``w, v, theta`` at the section (Eqs. 17-19, see
:mod:`ftvib.forced.response`) are divided by the static reference, the largest static response at
the section over all load positions (:func:`ftvib.forced.static.static_extremes`; for the midspan
section the load at midspan, ``w = P l^3 / (48 E Jy)``).  The amplification of a quantity
is the dynamic extreme of the same sign as its static reference divided by it (``min v`` for
the paper's beam, where ``v = -zM theta`` is negative).  Critical speeds are reported two
ways: the resonant speeds ``c = omega l / (n pi)`` at which the load frequency
``n pi c / l`` of half-wave ``n`` equals a natural frequency of that ``n`` (the classical
``alpha = 1`` of Fryba 1972 for ``n = 1``), and the peaks (local maxima) of each
amplification curve over the sweep.  All speeds are one vectorised batch.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from ftvib.forced.damping import Damping
from ftvib.forced.error_bound import check_rounding
from ftvib.forced.extremes import Extrema, Pair, join_extrema
from ftvib.forced.response import (
    QUANTITIES,
    auto_times,
    batch_extremes,
    check_after_exit,
    damping_summary,
    time_grid,
)
from ftvib.forced.series import DEFAULT_MODES, check_modes, check_section, modal_series
from ftvib.forced.static import static_extremes
from ftvib.free.sine_modes import coupled_modes, vertical_omegas
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.model.units import KP

#: Largest number of speeds evaluated in one batch (memory bound).
_BATCH = 250


@dataclass(frozen=True)
class SweepExtremes(Pair[np.ndarray]):
    """Extremes of one quantity over the speeds of a sweep.

    Attributes
    ----------
    max, min : ndarray
        Largest and smallest value (m or rad) per speed.
    x_load_at_max, x_load_at_min : ndarray
        Load positions (m) where they occur.
    """

    x_load_at_max: np.ndarray
    x_load_at_min: np.ndarray

    def as_dict(self) -> dict[str, list[float]]:
        """``{"max", "min", "x_load_at_max", "x_load_at_min"}`` as lists (JSON)."""
        return {f.name: getattr(self, f.name).tolist() for f in dataclasses.fields(self)}


@dataclass(frozen=True)
class SpeedSweep:
    """Extremes and amplification over a range of speeds.

    Attributes
    ----------
    speeds : ndarray
        Speeds in m/s.
    P, e, x, modes, t_after_exit
        Load (N, m), section (m), half-wave numbers, free-vibration time (s).
    extremes : dict
        ``extremes[q]``: the :class:`SweepExtremes` of ``q`` in ``w, v, theta``.
    static : dict
        ``{q: {"value": ..., "x_load": ...}}`` the static reference.
    amplification : dict
        ``{q: ndarray or None}``: dynamic / static (``None`` if the static value is 0).
    resonant_speeds : list of dict
        ``{"mode", "n", "omega", "speed"}`` for the n = 1 modes and any other
        ``c = omega_n l / (n pi)`` inside the sweep.
    peaks : dict
        ``{q: [{"speed", "amplification"}]}``: local maxima of the amplification curves.
    damping : Damping or None
        The modal damping used (``None``: undamped).
    """

    speeds: np.ndarray
    P: float
    e: float
    x: float
    modes: int
    t_after_exit: float
    extremes: dict[str, SweepExtremes]
    static: dict
    amplification: dict
    resonant_speeds: list
    peaks: dict
    damping: Damping | None = None

    def as_json(self) -> dict:
        """Return the sweep as in ``ftvib speed-sweep --json`` (SI units; ``P`` also in kp)."""
        return {
            "P": self.P / KP,
            "e": self.e,
            "section": self.x,
            "modes": self.modes,
            "t_after_exit": self.t_after_exit,
            "speeds": self.speeds.tolist(),
            **{q: self.extremes[q].as_dict() for q in QUANTITIES},
            "static": self.static,
            "amplification": {
                q: (None if a is None else a.tolist()) for q, a in self.amplification.items()
            },
            "resonant_speeds": self.resonant_speeds,
            "peaks": self.peaks,
            "damping": damping_summary(self.damping),
        }


def _peaks(speeds: np.ndarray, amp: np.ndarray) -> list[dict]:
    """Interior local maxima of ``amp(speeds)``, refined by a parabola through 3 points."""
    out = []
    for i in range(1, len(speeds) - 1):
        if amp[i] > amp[i - 1] and amp[i] >= amp[i + 1]:
            x0, x1, x2 = speeds[i - 1 : i + 2]
            y0, y1, y2 = amp[i - 1 : i + 2]
            denom = (x0 - x1) * (x0 - x2) * (x1 - x2)
            A = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / denom
            B = (x2**2 * (y0 - y1) + x1**2 * (y2 - y0) + x0**2 * (y1 - y2)) / denom
            if A < 0:
                xv = -B / (2 * A)
                yv = y1 + A * (xv - x1) ** 2 + (2 * A * x1 + B) * (xv - x1)
                if x0 <= xv <= x2:
                    out.append({"speed": float(xv), "amplification": float(max(yv, y1))})
                    continue
            out.append({"speed": float(x1), "amplification": float(y1)})
    return out


def resonant_speeds(beam: Beam, modes: int, c_max: float) -> list[dict]:
    """Speeds ``c = omega l / (n pi)`` where ``n pi c / l`` meets a frequency of half-wave n.

    The n = 1 modes are always listed; higher n only if ``c <= c_max``.
    """
    out = []
    omega_w = vertical_omegas(beam, modes)
    cm = coupled_modes(beam, modes)
    for n in range(1, modes + 1):
        items = [("vertical", omega_w[n - 1])]
        items += [(f"coupled ({cm.branch(n - 1, j)})", cm.omega[n - 1, j]) for j in range(2)]
        for name, om in items:
            c = float(om) * beam.span / (n * math.pi)
            if n == 1 or c <= c_max:
                out.append({"mode": name, "n": n, "omega": float(om), "speed": c})
    return sorted(out, key=lambda d: d["speed"])


def speed_sweep(
    beam: Beam,
    P: float,
    e: float,
    speeds: np.ndarray,
    *,
    x: float | None = None,
    modes: int = DEFAULT_MODES,
    n_times: int | None = None,
    t_after_exit: float = 0.0,
    damping: Damping | None = None,
) -> SpeedSweep:
    """Extremes of ``w, v, theta`` at section ``x`` for each speed, and the amplification.

    Parameters
    ----------
    beam : Beam
        The beam.
    P, e : float
        Force in N and eccentricity in m.
    speeds : array_like
        Speeds in m/s (> 0).
    x : float, optional
        Section; default midspan.
    modes : int, optional
        Half-wave numbers.
    n_times : int, optional
        Samples during each passage; default automatic
        (:func:`ftvib.forced.response.auto_times` of the slowest speed of each batch).
    t_after_exit : float, optional
        Free vibration after the load left, s (0: passage only).
    damping : Damping, optional
        Modal damping ratios; default undamped (the paper's model).

    Returns
    -------
    SpeedSweep
    """
    N = check_modes(modes)
    xs = check_section(beam, x)
    t_after = check_after_exit(t_after_exit)
    c_all = np.atleast_1d(np.asarray(speeds, dtype=float))
    if c_all.ndim != 1 or c_all.size == 0 or not np.all(np.isfinite(c_all)):
        raise InputError("speeds", "must be a non-empty 1-D array of finite speeds")
    if np.any(c_all <= 0):
        raise InputError("speeds", "must all be positive")
    series = modal_series(beam, N, xs, damping)
    parts: list[dict[str, Extrema]] = []
    for s0 in range(0, c_all.size, _BATCH):
        c = c_all[s0 : s0 + _BATCH]
        n_pass = n_times or auto_times(series, float(beam.span / c.min()))
        t = time_grid(beam.span, c, n_pass, t_after)
        res = batch_extremes(series, np.full(c.size, P), np.full(c.size, e), c, t, [N])[N]
        scale = {q: res[q].peak() for q in QUANTITIES}
        check_rounding(series, np.full(c.size, P), np.full(c.size, e), c, t[:, -1], scale)
        parts.append(res)
    joined = {q: join_extrema([part[q] for part in parts]) for q in QUANTITIES}
    ext = {
        q: SweepExtremes(r.max, r.min, c_all * r.t_max, c_all * r.t_min) for q, r in joined.items()
    }
    static = static_extremes(beam, P, e, x=xs)
    amp: dict = {}
    peaks: dict = {}
    for q in QUANTITIES:
        ref = static[q]["value"]
        if ref == 0.0 or not math.isfinite(ref):
            amp[q] = None
            peaks[q] = []
            continue
        dyn = ext[q].max if ref > 0 else ext[q].min
        amp[q] = dyn / ref
        order = np.argsort(c_all)
        peaks[q] = _peaks(c_all[order], amp[q][order])
    return SpeedSweep(
        speeds=c_all,
        P=float(P),
        e=float(e),
        x=xs,
        modes=N,
        t_after_exit=t_after,
        extremes=ext,
        static=static,
        amplification=amp,
        resonant_speeds=resonant_speeds(beam, N, float(c_all.max())),
        peaks=peaks,
        damping=series.damping,
    )
