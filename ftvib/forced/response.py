"""Forced vibration under the eccentric moving load: Eqs. (16)-(19) by modal superposition.

A constant force ``P`` with eccentricity ``e`` (torque ``e P`` about the shear centre,
Eq. 16c) crosses the simply supported span at constant speed ``c``.  The response at a
section ``x`` is the modal sum of :mod:`ftvib.forced.series` over ``n = 1..N`` (one vertical and
two coupled lateral-torsional modes per ``n``), with the closed-form Duhamel integrals of
Eq. (19) during the passage (``0 <= t <= t_e = l / c``) and the closed-form free vibration
afterwards.  The resonant case ``n pi c / l = omega`` needs no special treatment: the
kernels use the form of Duhamel's integral without the removable singularity
(:func:`ftvib.derivation.forced.duhamel_stable`).

Extremes are located on a dense grid and refined on the analytic time functions
(:mod:`ftvib.forced.extremes`), so they do not depend on the grid.  The truncation error is
estimated as the change of each extreme from ``N // 2`` to ``N`` half-wave numbers.

Modal viscous damping (beyond the paper) is optional: ``damping=`` a
:class:`ftvib.forced.damping.Damping` uses the damped closed forms of
:mod:`ftvib.derivation.damped` for every mode with a ratio > 0; without it (the default)
the results are the paper's undamped model, bit for bit.

Not covered: the mass and suspension of the vehicle, second-order terms.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ftvib.forced.damping import Damping
from ftvib.forced.error_bound import check_rounding
from ftvib.forced.extremes import (
    KINDS,
    Extrema,
    Fn,
    Pair,
    candidates,
    join_candidates,
    refine,
    refine_candidates,
)
from ftvib.forced.series import (
    DEFAULT_MODES,
    Family,
    ModalSeries,
    Stacked,
    check_modes,
    check_section,
    evaluate,
    family_sum,
    modal_series,
    rows_sum,
    stacked_modes,
)
from ftvib.model.beam import Beam, MovingLoad
from ftvib.model.errors import InputError
from ftvib.model.supports import Supports

#: The responses, their family of modes and their unit.
QUANTITIES: dict[str, tuple[Family, str]] = {
    "w": (Family.VERTICAL, "m"),
    "v": (Family.COUPLED, "m"),
    "theta": (Family.COUPLED, "rad"),
}

#: Refined extremes of a batch of loads: ``ext[N][q]`` for truncation ``N`` and quantity ``q``.
BatchExtrema = dict[int, dict[str, Extrema]]

#: Relative change from N/2 to N modes above which the truncation estimate warns.
TRUNCATION_TOLERANCE = 0.01

#: Samples per period of the fastest n = 1 mode used by the automatic time grid.
SAMPLES_PER_PERIOD = 16

#: Bounds of the automatic number of samples during the passage.
MIN_TIMES, MAX_TIMES = 201, 20001

#: Fewest samples of a passage in a :class:`Response` history (for plots and CSV output).
HISTORY_TIMES = 1001

#: Half-wave numbers of the series that locates the extreme candidates on the grid of a
#: batch (the refinement then uses all modes); higher modes shift a hump by far less than a
#: grid step.
GRID_MODES = 8

#: Largest number of samples in the free-vibration phase.
MAX_FREE_TIMES = 200_000


@dataclass(frozen=True)
class Extreme:
    """One extreme of a response history.

    Attributes
    ----------
    value : float
        The extreme (m or rad).
    t : float
        Time in s.
    x_load : float
        Load position ``c t`` in m (``> l`` once the load has left the span).
    phase : str
        ``"passage"`` (load on the span) or ``"free"`` (after it left).
    """

    value: float
    t: float
    x_load: float
    phase: str


@dataclass(frozen=True)
class Response:
    """Response at a section to one passage of the load.

    Attributes
    ----------
    beam : Beam
    load : MovingLoad
    x : float
        Section in m.
    modes : int
        Half-wave numbers ``n = 1..modes`` included (3 modes each).
    t_after_exit : float
        Free-vibration time computed after the load left, s.
    t, x_load : ndarray
        Sample times (s) and load positions ``c t`` (m).
    w, v, theta : ndarray
        Vertical deflection (m), lateral deflection of the centroid (m), rotation (rad).
    phase : ndarray of str
        ``"passage"`` or ``"free"`` per sample.
    extremes : dict
        ``extremes[q]`` is a :class:`~ftvib.forced.extremes.Pair` of :class:`Extreme`
        (``.max``, ``.min``) for ``q`` in ``w, v, theta`` (refined, not the sampled values).
    truncation_estimate : TruncationEstimate
        The change of each extreme from ``N // 2`` to ``N`` half-wave numbers.
    damping : Damping or None
        The modal damping used (``None``: undamped, the paper's model).
    supports : Supports or None
        The supports of the exact modes used (:mod:`ftvib.forced.supported`); ``None``: the
        paper's forks and sine modes.
    """

    beam: Beam
    load: MovingLoad
    x: float
    modes: int
    t_after_exit: float
    t: np.ndarray
    x_load: np.ndarray
    w: np.ndarray
    v: np.ndarray
    theta: np.ndarray
    phase: np.ndarray
    extremes: dict[str, Pair[Extreme]]
    truncation_estimate: TruncationEstimate
    damping: Damping | None = None
    supports: Supports | None = None

    def summary(self) -> dict:
        """Return the JSON summary of ``ftvib response --json`` (SI units: m, rad, s).

        Returns
        -------
        dict
            For ``w``, ``v`` and ``theta`` their extremes with time, load position and
            phase; ``modes``, ``truncation_estimate`` and ``damping``.
        """
        out: dict = {}
        for q in QUANTITIES:
            record = extremes_record(self.extremes[q], "x_load")
            out[q] = {k: record[k] for k in _SUMMARY_ORDER}
        out["modes"] = self.modes
        out["truncation_estimate"] = self.truncation_estimate.as_dict()
        out["damping"] = damping_summary(self.damping)
        return out


def peak(pair: Pair[Extreme]) -> float:
    """Largest magnitude of a quantity, ``max(|max|, |min|)``."""
    return max(abs(pair.max.value), abs(pair.min.value))


def extremes_record(pair: Pair[Extreme], position: str) -> dict:
    """``{kind, t_at_kind, <position>_at_kind, phase_at_kind}`` for kind = max, min (JSON)."""
    out: dict = {}
    for kind, ex in pair.items():
        out[kind] = ex.value
        out[f"t_at_{kind}"] = ex.t
        out[f"{position}_at_{kind}"] = ex.x_load
        out[f"phase_at_{kind}"] = ex.phase
    return out


@dataclass(frozen=True)
class Change:
    """Change of one extreme from ``N // 2`` to ``N`` half-wave numbers.

    Attributes
    ----------
    absolute, relative, warning : float, float, bool
        ``extreme(N) - extreme(N // 2)`` (m or rad); ``|absolute|`` over the quantity's
        peak with ``N`` modes (0 if that is 0); ``relative > tolerance``.
    """

    absolute: float
    relative: float
    warning: bool


@dataclass(frozen=True)
class TruncationEstimate:
    """The truncation estimate of a response (:func:`truncation_estimate`).

    Attributes
    ----------
    compared_modes : tuple of int
        ``(N // 2, N)``.
    tolerance : float
        Relative change above which an extreme warns.
    changes : dict
        ``changes[q]``: a :class:`~ftvib.forced.extremes.Pair` of :class:`Change`.
    warning : bool
        Any extreme warns.
    """

    compared_modes: tuple[int, int]
    tolerance: float
    changes: dict[str, Pair[Change]]
    warning: bool

    def as_dict(self) -> dict:
        """``{compared_modes, tolerance, q: {kind: {absolute, relative, warning}}, warning}``."""
        out: dict = {"compared_modes": list(self.compared_modes), "tolerance": self.tolerance}
        for q, pair in self.changes.items():
            out[q] = {kind: dataclasses.asdict(ch) for kind, ch in pair.items()}
        out["warning"] = self.warning
        return out


def damping_summary(damping: Damping | None) -> dict:
    """JSON record of the damping used: ``{"model": "undamped"}`` or the ratios."""
    if damping is None or damping.undamped:
        return {"model": "undamped"}
    return {"model": "modal", **damping.as_dict()}


_SUMMARY_ORDER = (*KINDS, *(f"{p}_at_{k}" for k in KINDS for p in ("t", "x_load", "phase")))


def check_times(n_times: object, field: str = "n_times") -> int | None:
    """``None`` (automatic) or an int >= 3."""
    if n_times is None:
        return None
    if isinstance(n_times, bool) or not isinstance(n_times, (int, np.integer)) or n_times < 3:
        raise InputError(field, f"must be an integer >= 3 (got {n_times!r})")
    return int(n_times)


def check_after_exit(t_after_exit: object, field: str = "t_after_exit") -> float:
    """Return ``t_after_exit`` checked to be a finite time >= 0 in s."""
    if isinstance(t_after_exit, bool) or not isinstance(t_after_exit, (int, float, np.floating)):
        raise InputError(field, "must be a time in s")
    if not math.isfinite(t_after_exit) or t_after_exit < 0:
        raise InputError(field, "must be a finite time >= 0 s")
    return float(t_after_exit)


def auto_times(series: ModalSeries, t_e: float) -> int:
    """Return the number of samples during the passage.

    ``SAMPLES_PER_PERIOD`` per period of the fastest n = 1 mode, bounded by :data:`MIN_TIMES`
    and :data:`MAX_TIMES`.  The grid only has to put a sample near the global extreme; the value
    is refined on the analytic function.
    """
    first = np.concatenate([series.omega_w[series.n_w == 1], series.omega_c[series.n_c == 1]])
    omega = float(first.max()) if first.size else float(max(series.omega_w.max(initial=0), 1.0))
    n = math.ceil(SAMPLES_PER_PERIOD * t_e * omega / (2 * math.pi)) + 1
    return int(min(max(n, MIN_TIMES), MAX_TIMES))


def time_grid(span: float, c: np.ndarray, n_pass: int, t_after_exit: float) -> np.ndarray:
    """Return the times (S, T): ``n_pass`` samples on ``[0, t_e]`` per speed, then the free phase.

    The free phase ``(t_e, t_e + t_after_exit]`` is sampled with the passage's step of the
    fastest row (at most :data:`MAX_FREE_TIMES` samples).
    """
    t_e = span / np.asarray(c, dtype=float)
    tau = np.linspace(0.0, 1.0, n_pass)
    t = t_e[:, None] * tau[None, :]
    if t_after_exit > 0:
        dt = float(t_e.min()) / (n_pass - 1)
        n_free = int(min(max(math.ceil(t_after_exit / dt), 1), MAX_FREE_TIMES))
        extra = t_e[:, None] + t_after_exit * np.arange(1, n_free + 1)[None, :] / n_free
        t = np.concatenate([t, extra], axis=1)
    return t


def batch_extremes(
    series: ModalSeries,
    P: ArrayLike,
    e: ArrayLike,
    c: ArrayLike,
    t: np.ndarray,
    truncations: list[int],
    grid: np.ndarray | None = None,
) -> BatchExtrema:
    """Refined extremes of ``w, v, theta`` for a batch of loads, at several truncations.

    Parameters
    ----------
    series : ModalSeries
        Modal terms at the section.
    P, e, c : ndarray, shape (S,)
        Force (N), eccentricity (m) and speed (m/s) of each load.
    t : ndarray, shape (S, T)
        Sample grid per load.
    truncations : list of int
        Values of ``N`` (half-wave numbers kept), e.g. ``[N, N // 2]``.
    grid : ndarray, optional
        :func:`ftvib.forced.series.evaluate` of ``(series, c, t, truncations)`` if already computed;
        otherwise the candidates are located with the series truncated at
        ``min(N, GRID_MODES)`` (the refinement and the values use all ``N``).

    Returns
    -------
    dict
        ``ext[N][q]``: the :class:`~ftvib.forced.extremes.Extrema` (arrays of shape (S,)).
    """
    P, e, c = (np.asarray(a, dtype=float) for a in (P, e, c))
    out: BatchExtrema = {}
    if grid is None:
        grid = evaluate(series, c, t, [min(n, GRID_MODES) for n in truncations])
    scale = {"w": P, "v": e * P, "theta": e * P}
    for i, n in enumerate(truncations):
        weights = dict(zip(("w", "v", "theta"), series.weights(n), strict=True))
        out[n] = {}
        for j, q in enumerate(QUANTITIES):
            fam = QUANTITIES[q][0]
            a = weights[q][None, :]
            s = scale[q]

            value, rate = _track(series, fam, a, s, c)
            out[n][q] = refine(t, s[:, None] * grid[i, j], value, rate)
    return out


def batch_extremes_many(
    series: list[ModalSeries],
    P: list[np.ndarray],
    e: list[np.ndarray],
    c: list[np.ndarray],
    t: list[np.ndarray],
    N: int,
) -> list[dict[str, Extrema]]:
    """:func:`batch_extremes` of several batches (beams) at one truncation, refined together.

    Batch ``b`` (``series[b]`` with loads ``P[b], e[b], c[b]`` on grid ``t[b]``) gives
    exactly ``batch_extremes(series[b], P[b], e[b], c[b], t[b], [N])[N]``: its candidates are
    located on its own grid, and the refinement of every candidate is elementwise, so joining
    the candidates of all batches into one refinement (one kernel call per step for all
    beams, :func:`ftvib.forced.series.rows_sum`) changes no number.  Damped series, or series
    with different numbers of modes, are refined one batch after another.

    Returns
    -------
    list of dict
        ``out[b][q]``: the :class:`~ftvib.forced.extremes.Extrema` of batch ``b``.
    """
    loads = [tuple(np.asarray(x, dtype=float) for x in xs) for xs in zip(P, e, c, strict=True)]
    weights = [dict(zip(QUANTITIES, s.weights(N), strict=True)) for s in series]
    try:
        stacks = {
            q: stacked_modes(series, QUANTITIES[q][0], [w[q] for w in weights]) for q in QUANTITIES
        }
    except ValueError:
        return [
            batch_extremes(s, ld[0], ld[1], ld[2], tt, [N])[N]
            for s, ld, tt in zip(series, loads, t, strict=True)
        ]
    grids = [
        evaluate(s, ld[2], tt, [min(N, GRID_MODES)])
        for s, ld, tt in zip(series, loads, t, strict=True)
    ]
    sizes = [tt.shape[0] for tt in t]
    of = np.repeat(np.arange(len(series)), sizes)
    c_all = np.concatenate([ld[2] for ld in loads])
    out: list[dict[str, Extrema]] = [{} for _ in series]
    for j, q in enumerate(QUANTITIES):
        scales = [ld[0] if q == "w" else ld[1] * ld[0] for ld in loads]
        parts = [
            candidates(tt, s[:, None] * g[0, j]) for tt, s, g in zip(t, scales, grids, strict=True)
        ]
        value, rate = _track_rows(stacks[q], np.concatenate(scales), of, c_all)
        ext = refine_candidates(join_candidates(parts), value, rate)
        start = 0
        for b, n in enumerate(sizes):
            sl = slice(start, start + n)
            out[b][q] = Extrema(ext.max[sl], ext.t_max[sl], ext.min[sl], ext.t_min[sl])
            start += n
    return out


def _track_rows(stacked: Stacked, s: np.ndarray, of: np.ndarray, c: np.ndarray) -> tuple[Fn, Fn]:
    """``value(rows, tq)`` and ``rate(rows, tq)`` of rows of several series (:func:`rows_sum`)."""

    def value(rows: np.ndarray, tq: np.ndarray) -> np.ndarray:
        return s[rows] * rows_sum(stacked, of[rows], c[rows], tq)

    def rate(rows: np.ndarray, tq: np.ndarray) -> np.ndarray:
        return s[rows] * rows_sum(stacked, of[rows], c[rows], tq, rate=True)

    return value, rate


def _track(
    series: ModalSeries, fam: Family, a: np.ndarray, s: np.ndarray, c: np.ndarray
) -> tuple[Fn, Fn]:
    """``value(rows, tq)`` and ``rate(rows, tq)`` of one quantity for :func:`refine`."""

    def value(rows: np.ndarray, tq: np.ndarray) -> np.ndarray:
        return s[rows] * family_sum(series, fam, a, c[rows], tq[:, None])[0, :, 0]

    def rate(rows: np.ndarray, tq: np.ndarray) -> np.ndarray:
        return s[rows] * family_sum(series, fam, a, c[rows], tq[:, None], rate=True)[0, :, 0]

    return value, rate


def truncation_estimate(
    full: dict[str, Pair[float]],
    half: dict[str, Pair[float]],
    compared: tuple[int, int],
    tolerance: float = TRUNCATION_TOLERANCE,
) -> TruncationEstimate:
    """Change of each extreme from ``N // 2`` to ``N`` half-wave numbers.

    ``relative`` is ``|absolute|`` over the larger magnitude of the quantity's max and min
    with ``N`` modes (so a min near zero does not blow up), and 0 for a quantity that is
    identically zero; ``warning`` is ``relative > tolerance``.
    """
    changes: dict[str, Pair[Change]] = {}
    for q in QUANTITIES:
        scale = max(abs(full[q].max), abs(full[q].min))
        entry = {}
        for kind in KINDS:
            absolute = full[q].of(kind) - half[q].of(kind)
            rel = abs(absolute) / scale if scale > 0 else 0.0
            entry[kind] = Change(absolute, rel, bool(rel > tolerance))
        changes[q] = Pair(**entry)
    warn = any(ch.warning for pair in changes.values() for _, ch in pair.items())
    return TruncationEstimate(tuple(compared), tolerance, changes, warn)  # type: ignore[arg-type]


def passage_extremes(
    ext: BatchExtrema, N: int, speed: float, t_exit: float
) -> tuple[dict[str, Pair[Extreme]], TruncationEstimate, dict[str, np.ndarray]]:
    """Return the extremes of one passage (row 0 of ``ext``), its truncation estimate and peaks.

    Parameters
    ----------
    ext : dict
        :func:`batch_extremes` (or the convoy's) at the truncations ``N`` and ``N // 2``.
    N : int
        Half-wave numbers of the response.
    speed : float
        Speed in m/s (``x_load = speed t``).
    t_exit : float
        Time the load (the last axle) leaves the span, s: ``phase`` is ``"passage"`` up to it.

    Returns
    -------
    (dict, TruncationEstimate, dict)
        ``extremes[q]`` (a :class:`~ftvib.forced.extremes.Pair` of :class:`Extreme`), the
        estimate from ``N // 2`` to ``N``, and ``peaks[q]`` = ``[max(|max|, |min|)]`` with
        ``N`` modes (the input of the rounding check).
    """

    def at(n: int, q: str) -> Pair[float]:
        return Pair(float(ext[n][q].max[0]), float(ext[n][q].min[0]))

    extremes: dict[str, Pair[Extreme]] = {}
    for q in QUANTITIES:
        pair = {}
        for kind in KINDS:
            tq = float(ext[N][q].time(kind)[0])
            pair[kind] = Extreme(
                value=at(N, q).of(kind),
                t=tq,
                x_load=speed * tq,
                phase="passage" if tq <= t_exit else "free",
            )
        extremes[q] = Pair(**pair)
    full = {q: at(N, q) for q in QUANTITIES}
    half = {q: at(N // 2, q) for q in QUANTITIES}
    peaks = {q: np.array([max(abs(full[q].max), abs(full[q].min))]) for q in QUANTITIES}
    return extremes, truncation_estimate(full, half, (N // 2, N)), peaks


def moving_load_response(
    beam: Beam,
    load: MovingLoad,
    *,
    x: float | None = None,
    modes: int = DEFAULT_MODES,
    n_times: int | None = None,
    t_after_exit: float = 0.0,
    damping: Damping | None = None,
) -> Response:
    """Response ``w, v, theta`` at section ``x`` to one passage of the load (Eqs. 17-19).

    Parameters
    ----------
    beam : Beam
        The beam (SI units).
    load : MovingLoad
        ``P`` (N), ``e`` (m), ``speed`` (m/s).
    x : float, optional
        Section in m, in ``[0, l]``; default midspan.
    modes : int, optional
        Half-wave numbers ``n = 1..modes`` (each one vertical and two coupled modes); the
        default :data:`ftvib.forced.series.DEFAULT_MODES` = 32 converges the deflections to about
        1e-5 (see the truncation estimate).
    n_times : int, optional
        Samples during the passage (default the larger of :data:`HISTORY_TIMES` and
        :func:`auto_times`); the free phase is sampled with the same step.  The extremes
        do not depend on it (they are refined on the analytic functions).
    t_after_exit : float, optional
        Free vibration to compute after the load left the span, in s.
    damping : Damping, optional
        Modal damping ratios; default undamped (the paper's model).

    Returns
    -------
    Response
    """
    N, xs, n_times, t_after = check_passage(beam, load, modes, x, n_times, t_after_exit)
    series = modal_series(beam, N, xs, damping)
    c, t_e, t = passage_times(
        beam.span, load.speed, n_times, t_after, lambda t_e: auto_times(series, t_e)
    )
    truncs = [N, N // 2]
    grid = evaluate(series, c, t, truncs)
    ext = batch_extremes(series, [load.P], [load.e], c, t, truncs, grid=grid)
    extremes, estimate, peaks = passage_extremes(ext, N, load.speed, t_e)
    check_rounding(series, np.array([load.P]), np.array([load.e]), c, t[:, -1], peaks)
    return response_from(
        beam, load, xs, (N, t_after), t[0], grid, (extremes, estimate), series.damping
    )


def passage_times(
    span: float, speed: float, n_times: int | None, t_after: float, auto: Callable[[float], int]
) -> tuple[np.ndarray, float, np.ndarray]:
    """Return ``(c, t_e, t)`` of one passage: the speed as an array, the exit time, the grid.

    ``n_times`` samples on the beam (default the larger of :data:`HISTORY_TIMES` and
    ``auto(t_e)``), then the free phase (:func:`time_grid`).
    """
    c = np.array([speed])
    t_e = span / speed
    n_pass = n_times if n_times is not None else max(HISTORY_TIMES, auto(t_e))
    return c, t_e, time_grid(span, c, n_pass, t_after)


def check_passage(
    beam: Beam, load: object, modes: object, x: float | None, n_times: object, t_after_exit: object
) -> tuple[int, float, int | None, float]:
    """Return the checked ``(modes, x, n_times, t_after_exit)`` of one passage of ``load``."""
    N = check_modes(modes)
    xs = check_section(beam, x)
    n = check_times(n_times)
    t_after = check_after_exit(t_after_exit)
    if not isinstance(load, MovingLoad):
        raise InputError("load", "must be a MovingLoad")
    return N, xs, n, t_after


def response_from(
    beam: Beam,
    load: MovingLoad,
    x: float,
    options: tuple[int, float],
    t: np.ndarray,
    grid: np.ndarray,
    found: tuple[dict[str, Pair[Extreme]], TruncationEstimate],
    damping: Damping | None,
) -> Response:
    """Return the :class:`Response` of a unit-load history ``grid`` (``evaluate``'s row 0) on ``t``.

    ``options`` is ``(modes, t_after_exit)``, ``found`` the extremes and truncation estimate
    (:func:`passage_extremes`); any modal series gives its response through this function.
    """
    t_e = beam.span / load.speed
    return Response(
        beam=beam,
        load=load,
        x=x,
        modes=options[0],
        t_after_exit=options[1],
        t=t,
        x_load=load.speed * t,
        w=load.P * grid[0, 0, 0],
        v=load.e * load.P * grid[0, 1, 0],
        theta=load.e * load.P * grid[0, 2, 0],
        phase=np.where(t <= t_e, "passage", "free"),
        extremes=found[0],
        truncation_estimate=found[1],
        damping=damping,
    )
