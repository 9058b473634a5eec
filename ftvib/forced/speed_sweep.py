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

Peaks are refined, not read off the grid: each interior local maximum of the sampled
amplification is maximised over the speed between its two grid neighbours (one bounded
Brent search, :func:`ftvib.forced.extremes.minimise_bracketed`, of the same amplification
computed at one speed) to :data:`PEAK_XTOL` of the speed.  Where the refined peak is more
than :data:`COARSE_GRID` above the best grid value next to it, the grid is too coarse to
resolve that resonance and :attr:`SpeedSweep.warnings` says so.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ftvib.forced.damping import Damping
from ftvib.forced.error_bound import check_rounding
from ftvib.forced.extremes import Extrema, Pair, join_extrema, minimise_bracketed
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
from ftvib.model.supports import Supports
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
        ``{q: [{"speed", "amplification", "grid_amplification"}]}``: the local maxima of the
        amplification curves, refined between grid points (``grid_amplification``: the
        largest sampled value next to it).
    damping : Damping or None
        The modal damping used (``None``: undamped).
    supports : Supports or None
        The supports of the exact modes used (:mod:`ftvib.forced.supported`); ``None``: the
        paper's forks and sine modes.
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
    #: One sentence per peak the grid resolves too coarsely (see the module docstring).
    warnings: tuple[str, ...] = ()
    supports: Supports | None = None

    def as_json(self) -> dict:
        """Return the sweep as in ``ftvib speed-sweep --json`` (SI units, but ``P`` in kp).

        Returns
        -------
        dict
            The inputs, the speeds, the extremes of ``w``, ``v``, ``theta`` per speed, the
            static reference, the amplification, the resonant speeds, the refined peaks,
            the damping and the warnings.
        """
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
            "warnings": list(self.warnings),
        }


#: Relative tolerance in speed of a refined peak: at a smooth maximum the amplification is
#: then within about its curvature times 1e-10 of the peak, far below the 1e-4 it is shown to.
PEAK_XTOL = 1e-5

#: A refined peak more than this (relative) above the grid's values next to it means that
#: the grid is too coarse for that resonance.
COARSE_GRID = 1e-3


def _peaks(
    speeds: np.ndarray, amp: np.ndarray, at: Callable[[float], float]
) -> tuple[list[dict], list[str]]:
    """Return the interior local maxima of ``amp(speeds)`` and the coarse-grid warnings.

    Each maximum is refined by maximising ``at(c)`` (the amplification at one speed)
    between its grid neighbours.
    """
    out: list[dict] = []
    warnings: list[str] = []
    for i in range(1, len(speeds) - 1):
        if not (amp[i] > amp[i - 1] and amp[i] >= amp[i + 1]):
            continue
        lo, hi = float(speeds[i - 1]), float(speeds[i + 1])
        c, neg = minimise_bracketed(lambda v: -at(v), lo, hi, PEAK_XTOL * hi)
        best, value = (c, -neg) if -neg > amp[i] else (float(speeds[i]), float(amp[i]))
        out.append({"speed": best, "amplification": value, "grid_amplification": float(amp[i])})
        if value - amp[i] > COARSE_GRID * abs(value):
            step = max(float(speeds[i] - speeds[i - 1]), float(speeds[i + 1] - speeds[i]))
            warnings.append(
                f"the speed grid (step {step:.3g} m/s) is too coarse for the peak near "
                f"{best:.4g} m/s: refined {value:.5g}, on the grid {float(amp[i]):.5g}; "
                "use more steps"
            )
    return out, warnings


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


def check_speeds(speeds: object) -> np.ndarray:
    """Return ``speeds`` as a 1-D array of positive finite speeds or raise :class:`InputError`."""
    c_all = np.atleast_1d(np.asarray(speeds, dtype=float))
    if c_all.ndim != 1 or c_all.size == 0 or not np.all(np.isfinite(c_all)):
        raise InputError("speeds", "must be a non-empty 1-D array of finite speeds")
    if np.any(c_all <= 0):
        raise InputError("speeds", "must all be positive")
    return c_all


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
    c_all = check_speeds(speeds)
    series = modal_series(beam, N, xs, damping)

    def extremes_at(c: np.ndarray) -> dict[str, Extrema]:
        n_pass = n_times or auto_times(series, float(beam.span / c.min()))
        t = time_grid(beam.span, c, n_pass, t_after)
        res = batch_extremes(series, np.full(c.size, P), np.full(c.size, e), c, t, [N])[N]
        scale = {q: res[q].peak() for q in QUANTITIES}
        check_rounding(series, np.full(c.size, P), np.full(c.size, e), c, t[:, -1], scale)
        return res

    return sweep_from(
        c_all,
        extremes_at,
        static_extremes(beam, P, e, x=xs),
        resonant_speeds(beam, N, float(c_all.max())),
        SweepInputs(float(P), float(e), xs, N, t_after, series.damping),
    )


@dataclass(frozen=True)
class SweepInputs:
    """The inputs a :class:`SpeedSweep` reports: load (N, m), section (m), modes, free time (s)."""

    P: float
    e: float
    x: float
    modes: int
    t_after_exit: float
    damping: Damping | None


def sweep_from(
    c_all: np.ndarray,
    extremes_at: Callable[[np.ndarray], dict[str, Extrema]],
    static: dict,
    resonant: list[dict],
    inputs: SweepInputs,
) -> SpeedSweep:
    """Return the :class:`SpeedSweep` of ``extremes_at(c)`` (the extremes of a batch of speeds).

    The speeds are evaluated in batches of :data:`_BATCH`; the amplification is over the
    ``static`` reference, its peaks refined between the grid points with ``extremes_at`` of
    one speed.  Any modal series (sines or the exact modes of other supports) gives its
    sweep through this function.
    """
    parts = [extremes_at(c_all[s0 : s0 + _BATCH]) for s0 in range(0, c_all.size, _BATCH)]
    joined = {q: join_extrema([part[q] for part in parts]) for q in QUANTITIES}
    ext = {
        q: SweepExtremes(r.max, r.min, c_all * r.t_max, c_all * r.t_min) for q, r in joined.items()
    }
    amp: dict = {}
    peaks: dict = {}
    warnings: list[str] = []
    memo: dict[float, dict[str, Extrema]] = {}  # one evaluation per speed for all q

    def extremes_once(c: float) -> dict[str, Extrema]:
        if c not in memo:
            memo[c] = extremes_at(np.array([c]))
        return memo[c]

    for q in QUANTITIES:
        ref = static[q]["value"]
        if ref == 0.0 or not math.isfinite(ref):
            amp[q] = None
            peaks[q] = []
            continue
        dyn = ext[q].max if ref > 0 else ext[q].min
        amp[q] = dyn / ref

        def at(c: float, q: str = q, ref: float = ref) -> float:
            one = extremes_once(c)[q]
            return float((one.max if ref > 0 else one.min)[0] / ref)

        order = np.argsort(c_all)
        peaks[q], found = _peaks(c_all[order], amp[q][order], at)
        warnings += [f"{q}: {w}" for w in found]
    return SpeedSweep(
        speeds=c_all,
        P=inputs.P,
        e=inputs.e,
        x=inputs.x,
        modes=inputs.modes,
        t_after_exit=inputs.t_after_exit,
        extremes=ext,
        static=static,
        amplification=amp,
        resonant_speeds=resonant,
        peaks=peaks,
        damping=inputs.damping,
        warnings=tuple(warnings),
    )
