r"""Response of a beam to a convoy of axles: the superposition of Eqs. (17)-(19) in time.

Eq. (16) is linear in the load, so the response at a section ``x`` to axles
``(P_j, e_j, d_j)`` (force, eccentricity, offset behind the front axle) moving at the
common speed ``c`` is

.. math::

    w(x,t) = \sum_j P_j\, g_w(t - t_j), \qquad
    (v, \vartheta)(x,t) = \sum_j e_j P_j\, (g_v, g_\vartheta)(t - t_j),
    \qquad t_j = d_j / c,

with ``g`` the unit-load response of the paper's single moving load (the modal series of
:mod:`ftvib.forced.series`: Duhamel's integral of Eq. 19 while the axle is on the span, the free
vibration after it left at ``t_j + l/c``) and ``g(t) = 0`` for ``t < 0`` (``g`` and its
rate vanish at ``t = 0``, so the sum is continuous with a continuous rate).  The front axle
enters at ``t = 0``; the last leaves at ``t_L = (l + L)/c``, ``L`` the convoy length.

Extremes over the passage ``[0, t_L]`` and an optional free phase after it are located on a
grid and refined on the analytic sums (:func:`ftvib.forced.extremes.refine`); the truncation
estimate and the rounding check are those of :mod:`ftvib.forced.response`.

Not covered: vehicles at different speeds or in opposite directions, braking, the
vehicles' mass and suspension (``[vehicle]``).  Modal damping (``damping=`` a
:class:`ftvib.forced.damping.Damping`, the ``[damping]`` table) damps every axle's modal series
(the damped closed forms of :func:`ftvib.forced.series.modal_series`); the superposition is
unchanged, since the damped equations are still linear in the load.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ftvib.forced.damping import Damping
from ftvib.forced.error_bound import check_rounding
from ftvib.forced.extremes import Fn, Pair, refine
from ftvib.forced.response import (
    GRID_MODES,
    HISTORY_TIMES,
    QUANTITIES,
    BatchExtrema,
    Extreme,
    TruncationEstimate,
    auto_times,
    check_after_exit,
    check_times,
    damping_summary,
    extremes_record,
    passage_extremes,
    time_grid,
)
from ftvib.forced.series import (
    DEFAULT_MODES,
    Family,
    ModalSeries,
    check_modes,
    check_section,
    evaluate,
    family_sum,
    modal_series,
)
from ftvib.loads.axles import Convoy
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError

#: Most samples of a convoy's passage; a long convoy at a low speed that needs more is
#: refused (each axle's passage over the span must be sampled as finely as one load's).
MAX_CONVOY_TIMES = 400_001


def passage_times(series: ModalSeries, reach: float, c: float) -> int:
    """Return the number of samples from the front axle's entry to the last axle's exit at speed ``c``.

    The step is that of one load's passage (:func:`ftvib.forced.response.auto_times`, at least
    :data:`ftvib.forced.response.HISTORY_TIMES` samples over ``l / c``), so a convoy of length
    ``L`` gets ``(l + L) / l`` times as many samples (exactly as many for one axle).

    Raises
    ------
    InputError
        Naming ``loads`` if more than :data:`MAX_CONVOY_TIMES` would be needed.
    """
    span = series.beam.span
    n_single = max(HISTORY_TIMES, auto_times(series, span / c))
    n = math.ceil(reach / span * (n_single - 1)) + 1
    if n > MAX_CONVOY_TIMES:
        raise InputError(
            "loads",
            f"a convoy {reach - span:.6g} m long at {c:.6g} m/s needs {float(n):.3g} time samples "
            f"(at most {MAX_CONVOY_TIMES}); split it into shorter convoys",
        )
    return n


def series_for(beam: Beam, n_max: int, x: float, damping: Damping | None = None) -> ModalSeries:
    """Build the convoy code's :class:`~ftvib.forced.series.ModalSeries` (the one place it does).

    ``damping`` (a :class:`ftvib.forced.damping.Damping` or ``None``) is passed to
    :func:`ftvib.forced.series.modal_series`: the same series, damped or not, as one load's.
    """
    return modal_series(beam, n_max, x, damping=damping)


@dataclass(frozen=True)
class _Axles:
    """Axle arrays: loads ``P`` (N), ``eP`` (N m) and offsets ``d`` (m), shape (J,)."""

    P: np.ndarray
    eP: np.ndarray
    d: np.ndarray

    @classmethod
    def of(cls, convoy: Convoy) -> _Axles:
        """Return the convoy's axles, those at the same offset merged into one load.

        Coincident axles (two wheel lines, two lanes side by side) act at the same times,
        so their ``P`` and ``e P`` are summed before the modal series is evaluated: fewer
        evaluations, and opposite torques cancel exactly.
        """
        if not isinstance(convoy, Convoy):
            raise InputError("convoy", "must be a Convoy")
        merged: dict[float, list[float]] = {}
        for a in convoy.axles:
            m = merged.setdefault(a.offset, [0.0, 0.0])
            m[0] += a.P
            m[1] += a.e * a.P
        d = sorted(merged)
        return cls(
            np.array([merged[k][0] for k in d]),
            np.array([merged[k][1] for k in d]),
            np.array(d),
        )

    def scale(self, q: str) -> np.ndarray:
        return self.P if q == "w" else self.eP


def _shifted(c: np.ndarray, t: np.ndarray, d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-axle times ``t - d_j / c`` clipped at 0 (S*J, T) and the on-bridge mask."""
    ts = t[:, None, :] - (d[None, :] / c[:, None])[:, :, None]  # (S, J, T)
    on = ts >= 0.0
    return np.maximum(ts, 0.0).reshape(-1, t.shape[1]), on


#: Largest number of (speed x axle x time) samples of the per-axle histories held at once.
_AXLE_CHUNK = 1_000_000


def unit_histories(
    series: ModalSeries, axles: _Axles, c: np.ndarray, t: np.ndarray, truncations: list[int]
) -> np.ndarray:
    """``(w, v, theta)`` of the convoy at times ``t`` (S, T), shape (Q, 3, S, T).

    Evaluated in blocks of time so that the per-axle histories never exceed
    :data:`_AXLE_CHUNK` samples per quantity and truncation.
    """
    S, T = t.shape
    J = axles.P.size
    out = np.empty((len(truncations), 3, S, T))
    step = max(1, _AXLE_CHUNK // (S * J))
    for t0 in range(0, T, step):
        tb = t[:, t0 : t0 + step]
        ts, on = _shifted(c, tb, axles.d)
        g = evaluate(series, np.repeat(c, J), ts, truncations)
        g = g.reshape(len(truncations), 3, S, J, tb.shape[1]) * on[None, None]
        for k, q in enumerate(QUANTITIES):
            out[:, k, :, t0 : t0 + step] = np.einsum("qsjt,j->qst", g[:, k], axles.scale(q))
    return out


def _track(
    series: ModalSeries, fam: Family, a: np.ndarray, s: np.ndarray, d: np.ndarray, c: np.ndarray
) -> tuple[Fn, Fn]:
    """``value(rows, tq)`` and ``rate(rows, tq)`` of one quantity of the convoy."""
    J = s.size

    def make(rate: bool) -> Fn:
        def fn(rows: np.ndarray, tq: np.ndarray) -> np.ndarray:
            ts = tq[:, None] - d[None, :] / c[rows][:, None]  # (R, J)
            on = ts >= 0.0
            vals = family_sum(
                series,
                fam,
                a,
                np.repeat(c[rows], J),
                np.maximum(ts, 0.0).reshape(-1, 1),
                rate=rate,
            )[0, :, 0].reshape(ts.shape)
            return (vals * on) @ s

        return fn

    return make(False), make(True)


def convoy_extremes(
    series: ModalSeries,
    axles: _Axles,
    c: np.ndarray,
    t: np.ndarray,
    truncations: list[int],
    grid: np.ndarray | None = None,
) -> BatchExtrema:
    """Refined extremes of ``w, v, theta`` of the convoy at speeds ``c`` (S,) on grids ``t``.

    Like :func:`ftvib.forced.response.batch_extremes`: ``grid`` is :func:`unit_histories` at the
    same truncations if already computed, otherwise the candidates are located with
    ``min(N, GRID_MODES)`` half-wave numbers.  Returns ``ext[N][q]``, the
    :class:`~ftvib.forced.extremes.Extrema` (arrays of shape (S,)).
    """
    if grid is None:
        grid = unit_histories(series, axles, c, t, [min(n, GRID_MODES) for n in truncations])
    out: BatchExtrema = {}
    for i, n in enumerate(truncations):
        weights = dict(zip(QUANTITIES, series.weights(n), strict=True))
        out[n] = {}
        for j, q in enumerate(QUANTITIES):
            value, rate = _track(
                series, QUANTITIES[q][0], weights[q][None, :], axles.scale(q), axles.d, c
            )
            out[n][q] = refine(t, grid[i, j], value, rate)
    return out


@dataclass(frozen=True)
class ConvoyResponse:
    """Response at a section to one passage of a convoy.

    Attributes
    ----------
    beam : Beam
    convoy : Convoy
        With the speed used.
    x : float
        Section in m.
    modes : int
        Half-wave numbers ``n = 1..modes``.
    t_after_exit : float
        Free vibration computed after the last axle left, s.
    t_exit : float
        Time the last axle leaves the span, ``(l + L) / c``, s.
    t, x_front : ndarray
        Sample times (s) and positions of the front axle ``c t`` (m).
    w, v, theta : ndarray
        Vertical, lateral (centroid) deflection (m) and rotation (rad).
    phase : ndarray of str
        ``"passage"`` (some axle on the span or still to come) or ``"free"``.
    extremes : dict
        ``extremes[q]``: a :class:`~ftvib.forced.extremes.Pair` of
        :class:`ftvib.forced.response.Extreme` whose ``x_load`` is the position of the
        front axle.
    truncation_estimate : TruncationEstimate
        As :func:`ftvib.forced.response.truncation_estimate`.
    damping : Damping or None
        The modal damping used (``None``: undamped, the paper's model).
    """

    beam: Beam
    convoy: Convoy
    x: float
    modes: int
    t_after_exit: float
    t_exit: float
    t: np.ndarray
    x_front: np.ndarray
    w: np.ndarray
    v: np.ndarray
    theta: np.ndarray
    phase: np.ndarray
    extremes: dict[str, Pair[Extreme]]
    truncation_estimate: TruncationEstimate
    damping: Damping | None = None

    def summary(self) -> dict:
        """Return the JSON summary of ``ftvib convoy --json`` (SI units: N, m, rad, s)."""
        out: dict = {
            "speed": self.convoy.speed,
            "x": self.x,
            "length": self.convoy.length,
            "t_exit": self.t_exit,
            "axles": self.convoy.describe(),
        }
        for q in QUANTITIES:
            out[q] = extremes_record(self.extremes[q], "x_front")
        out["modes"] = self.modes
        out["truncation_estimate"] = self.truncation_estimate.as_dict()
        out["damping"] = damping_summary(self.damping)
        return out


def _speed(convoy: Convoy, speed: float | None) -> float:
    c = convoy.speed if speed is None else speed
    if c is None:
        raise InputError("speed", "the convoy has no speed: give one (loads.speed or --speed)")
    if isinstance(c, bool) or not isinstance(c, (int, float)) or not np.isfinite(c) or c <= 0:
        raise InputError("speed", f"must be a finite speed > 0 m/s (got {c!r})")
    return float(c)


def convoy_response(
    beam: Beam,
    convoy: Convoy,
    *,
    speed: float | None = None,
    x: float | None = None,
    modes: int = DEFAULT_MODES,
    n_times: int | None = None,
    t_after_exit: float = 0.0,
    damping: Damping | None = None,
) -> ConvoyResponse:
    """Response ``w, v, theta`` at section ``x`` to one passage of ``convoy``.

    Parameters
    ----------
    beam : Beam
        The beam (SI units).
    convoy : Convoy
        The axles; its speed is used unless ``speed`` is given.
    speed : float, optional
        Common speed in m/s (overrides ``convoy.speed``).
    x : float, optional
        Section in m (default midspan).
    modes : int, optional
        Half-wave numbers ``n = 1..modes``.
    n_times : int, optional
        Samples from the front axle's entry to the last axle's exit (default
        :func:`passage_times`: the step of one load's passage); the free phase uses the
        same step.  The extremes are refined and do not depend on it (given a grid fine
        enough to put a sample on each hump).
    t_after_exit : float, optional
        Free vibration after the last axle left, s.
    damping : Damping, optional
        Modal damping ratios of the beam; default undamped (the paper's model).

    Returns
    -------
    ConvoyResponse
    """
    N = check_modes(modes)
    xs = check_section(beam, x)
    n_times = check_times(n_times)
    t_after = check_after_exit(t_after_exit)
    axles = _Axles.of(convoy)
    c0 = _speed(convoy, speed)
    series = series_for(beam, N, xs, damping)
    reach = beam.span + convoy.length  # distance travelled from entry to exit
    t_exit = reach / c0
    c = np.array([c0])
    n_pass = n_times if n_times is not None else passage_times(series, reach, c0)
    t = time_grid(reach, c, n_pass, t_after)
    truncs = [N, N // 2]
    grid = unit_histories(series, axles, c, t, truncs)
    ext = convoy_extremes(series, axles, c, t, truncs, grid=grid)
    extremes, estimate, peaks = passage_extremes(ext, N, c0, t_exit)
    _check_rounding(series, axles, c, t[:, -1], peaks)
    tt = t[0]
    return ConvoyResponse(
        beam=beam,
        convoy=convoy.with_speed(c0),
        x=xs,
        modes=N,
        t_after_exit=t_after,
        t_exit=t_exit,
        t=tt,
        x_front=c0 * tt,
        w=grid[0, 0, 0],
        v=grid[0, 1, 0],
        theta=grid[0, 2, 0],
        phase=np.where(tt <= t_exit, "passage", "free"),
        extremes=extremes,
        truncation_estimate=estimate,
        damping=series.damping,
    )


def _check_rounding(
    series: ModalSeries,
    axles: _Axles,
    c: np.ndarray,
    t_max: np.ndarray,
    peaks: dict[str, np.ndarray],
) -> None:
    """Return the rounding check of one load with ``|P| = sum |P_j|``, ``|e P| = sum |e_j P_j|``.

    The error bound of a sum of axle responses is at most the sum of their bounds, and each
    axle's own history is no longer than the whole window, so this is conservative.
    """
    P = float(np.abs(axles.P).sum())
    eP = float(np.abs(axles.eP).sum())
    check_rounding(
        series,
        np.array([P]),
        np.array([eP / P if P > 0 else 0.0]),
        c,
        t_max,
        peaks,
    )


def convoy_history(
    beam: Beam,
    convoy: Convoy,
    t: np.ndarray,
    *,
    speed: float | None = None,
    x: float | None = None,
    modes: int = DEFAULT_MODES,
    rate: bool = False,
    damping: Damping | None = None,
) -> dict[str, np.ndarray]:
    """``w, v, theta`` (or their time derivatives) of the convoy at arbitrary times ``t``.

    ``t`` is measured from the entry of the front axle (any values, in s); the result has
    the shape of ``t``.  Unrefined direct evaluation of the superposition (no extremes).
    """
    N = check_modes(modes)
    xs = check_section(beam, x)
    axles = _Axles.of(convoy)
    c = np.array([_speed(convoy, speed)])
    series = series_for(beam, N, xs, damping)
    tt = np.asarray(t, dtype=float)
    ts, on = _shifted(c, tt.reshape(1, -1), axles.d)
    g = evaluate(series, np.repeat(c, axles.P.size), ts, [N], rate=rate)[0] * on[0]  # (3, J, T)
    return {
        q: (np.einsum("jt,j->t", g[k], axles.scale(q))).reshape(tt.shape)
        for k, q in enumerate(QUANTITIES)
    }
