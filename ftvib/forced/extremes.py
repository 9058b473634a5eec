"""Extremes of sampled analytic time functions, refined so that they do not depend on the grid.

The response histories of :mod:`ftvib.forced.series` are sums of closed-form functions of time whose
derivatives are also closed forms (the ``duhamel_rate`` kernels).  An extreme is found in two
steps: on a dense grid the largest few discrete local maxima and the two end points of the
window are taken as candidates; from each candidate the zero of the analytic derivative
uphill of it is bracketed (probing one grid step away, doubling the step until the
derivative changes sign) and found by the Illinois variant of regula falsi (Dowell & Jarratt, *BIT* 11 (1971)
168-174), which keeps the root bracketed and converges superlinearly.  The largest refined
value is the maximum.  When the probing reaches an end of the time window first, the extreme
is on the boundary and the end point is kept.

Everything is vectorised over rows (loads) and candidates.  :func:`minimise_bracketed` is the
package's one minimiser of a scalar function on an interval (SciPy's bounded Brent method),
for the refinements that are not time histories (static influence lines, the vehicle's
dense output, the audit's fits).  The results are named records:
:class:`Extrema` (the refined maxima and minima of the rows) and :class:`Pair` (a maximum
and a minimum of any kind, e.g. one :class:`ftvib.forced.response.Extreme` each).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Generic, TypeVar

import numpy as np

#: Number of grid local maxima (per row) refined as candidates for the global maximum.
N_CANDIDATES = 3

#: Relative bracket width at which the root search stops.
_XTOL = 1e-9  # times the initial bracket width

_MAX_ITER = 60

#: Doublings of the probe step when bracketing the zero of the derivative.
_MAX_EXPAND = 12

Fn = Callable[[np.ndarray, np.ndarray], np.ndarray]

#: The two senses of an extreme, in output order.
KINDS = ("max", "min")

T = TypeVar("T")


@dataclass(frozen=True)
class Pair(Generic[T]):
    """A maximum and a minimum (of values, arrays or :class:`~ftvib.forced.response.Extreme`).

    Attributes
    ----------
    max, min : T
    """

    max: T
    min: T

    def of(self, kind: str) -> T:
        """``max`` or ``min`` by the name of its sense (one of :data:`KINDS`)."""
        if kind not in KINDS:
            raise KeyError(kind)
        return self.max if kind == "max" else self.min

    def items(self) -> Iterator[tuple[str, T]]:
        """``("max", max), ("min", min)``."""
        yield "max", self.max
        yield "min", self.min


@dataclass(frozen=True)
class Extrema:
    """Refined maxima and minima of ``S`` rows and the times they occur.

    Attributes
    ----------
    max, t_max, min, t_min : ndarray, shape (S,)
        Largest value and its time (s), smallest value and its time.
    """

    max: np.ndarray
    t_max: np.ndarray
    min: np.ndarray
    t_min: np.ndarray

    def time(self, kind: str) -> np.ndarray:
        """``t_max`` or ``t_min`` (``kind`` one of :data:`KINDS`)."""
        return self.t_max if kind == "max" else self.t_min

    def values(self) -> Pair[np.ndarray]:
        """``Pair(max, min)`` of the values."""
        return Pair(self.max, self.min)

    def peak(self) -> np.ndarray:
        """Largest magnitude per row, ``max(|max|, |min|)``."""
        return np.maximum(np.abs(self.max), np.abs(self.min))


def minimise_bracketed(
    f: Callable[[float], float], lo: float, hi: float, xatol: float
) -> tuple[float, float]:
    """Minimum of ``f`` on ``[lo, hi]`` by :func:`scipy.optimize.minimize_scalar` (bounded).

    Parameters
    ----------
    f : callable
        Objective of one float.
    lo, hi : float
        The bracket, ``lo < hi``.
    xatol : float
        Absolute tolerance in ``x``.

    Returns
    -------
    (x, f(x))
        The minimiser found and its value (the caller compares it with its grid point:
        Brent's method may end at a local minimum if ``f`` is not unimodal on the bracket).
    """
    from scipy.optimize import minimize_scalar  # ~0.2 s to import: only when refining

    res = minimize_scalar(f, bounds=(lo, hi), method="bounded", options={"xatol": xatol})
    return float(res.x), float(res.fun)


def join_extrema(parts: list[Extrema]) -> Extrema:
    """Return the :class:`Extrema` of the rows of ``parts`` one after another (batches joined)."""
    return Extrema(
        *(np.concatenate([getattr(p, f) for p in parts]) for f in ("max", "t_max", "min", "t_min"))
    )


def _candidates(f: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """Return the indices (S, k + 2) of both end points and the k largest local maxima, and validity."""
    S, T = f.shape
    mask = np.zeros_like(f, dtype=bool)
    if T > 2:
        mask[:, 1:-1] = (f[:, 1:-1] >= f[:, :-2]) & (f[:, 1:-1] >= f[:, 2:])
    score = np.where(mask, f, -np.inf)
    k = min(k, T)
    idx = np.argpartition(-score, k - 1, axis=1)[:, :k]
    valid = np.isfinite(np.take_along_axis(score, idx, axis=1))
    ends = np.broadcast_to(np.array([0, T - 1]), (S, 2))
    return np.concatenate([ends, idx], axis=1), np.concatenate(
        [np.ones((S, 2), bool), valid], axis=1
    )


def _illinois(a, b, ga, gb, g: Fn, tol: np.ndarray) -> np.ndarray:
    """Zeros of ``g`` in brackets ``a < b`` with ``g(a) > 0 > g(b)`` (flat arrays).

    Only the brackets not yet narrower than ``tol`` are evaluated in each step.
    """
    idx = np.arange(a.size)
    root = 0.5 * (a + b)
    side = np.zeros_like(a)
    for _ in range(_MAX_ITER):
        if idx.size == 0:
            break
        xn = np.clip((a * gb - b * ga) / (gb - ga), a, b)
        gx = g(idx, xn)
        hit = gx == 0
        root_left = gx < 0  # the zero is in [a, xn]
        b = np.where(root_left, xn, b)
        gb = np.where(root_left, gx, gb)
        a = np.where(root_left, a, xn)
        ga = np.where(root_left, ga, gx)
        # Illinois: halve the value at an end kept twice in a row.
        ga = np.where(root_left & (side == 1), ga / 2, ga)
        gb = np.where(~root_left & (side == -1), gb / 2, gb)
        side = np.where(root_left, 1.0, -1.0)
        root[idx] = np.where(hit, xn, 0.5 * (a + b))
        keep = ~hit & (b - a > tol[idx])
        idx, a, b, ga, gb, side = idx[keep], a[keep], b[keep], ga[keep], gb[keep], side[keep]
    return root


@dataclass(frozen=True)
class Candidates:
    """The candidates of :func:`refine` of ``S`` rows, flattened (``2 K`` per row).

    Attributes
    ----------
    rows : ndarray of int
        Row of each candidate (``K`` for the maximum, then ``K`` for the minimum, per row).
    sign : ndarray
        ``+1`` (a maximum) or ``-1`` (a minimum).
    t_i, h, t_lo, t_hi : ndarray
        Grid time of the candidate, half the span of its neighbours, ends of its row's window.
    ok : ndarray of bool
        The candidate is a grid local extreme (or an end point).
    n_rows, per_row : int
        ``S`` and ``2 K``.
    same : ndarray of int
        Index of the first candidate of the same row and grid time (the end points of a row's
        window are candidates of both senses): the function and its rate are evaluated there
        once.
    """

    rows: np.ndarray
    sign: np.ndarray
    t_i: np.ndarray
    h: np.ndarray
    t_lo: np.ndarray
    t_hi: np.ndarray
    ok: np.ndarray
    n_rows: int
    per_row: int
    same: np.ndarray


def candidates(t: np.ndarray, f: np.ndarray, n_candidates: int = N_CANDIDATES) -> Candidates:
    """Return the :class:`Candidates` of :func:`refine` (``t``, ``f`` of shape (S, T))."""
    S, T = t.shape
    i_max, ok_max = _candidates(f, n_candidates)  # f only locates the candidates
    i_min, ok_min = _candidates(-f, n_candidates)
    K = i_max.shape[1]
    idx = np.concatenate([i_max, i_min], axis=1).ravel()
    ok = np.concatenate([ok_max, ok_min], axis=1).ravel()
    rows = np.repeat(np.arange(S), 2 * K)
    sign = np.tile(np.concatenate([np.ones(K), -np.ones(K)]), S)
    h = 0.5 * (t[rows, np.minimum(idx + 1, T - 1)] - t[rows, np.maximum(idx - 1, 0)])
    # The two end points open both senses' lists (_candidates): those of the minimum are
    # those of the maximum.
    same = np.arange(rows.size).reshape(S, 2 * K)
    same[:, K : K + 2] = same[:, 0:2]
    return Candidates(
        rows, sign, t[rows, idx], h, t[rows, 0], t[rows, -1], ok, S, 2 * K, same.ravel()
    )


def join_candidates(parts: list[Candidates]) -> Candidates:
    """Join the candidates of the rows of ``parts``, one after another (same ``per_row``)."""
    offsets = np.cumsum([0] + [p.n_rows for p in parts[:-1]])
    starts = np.cumsum([0] + [p.rows.size for p in parts[:-1]])
    joined = {
        f: np.concatenate([getattr(p, f) for p in parts])
        for f in ("sign", "t_i", "h", "t_lo", "t_hi", "ok")
    }
    return Candidates(
        rows=np.concatenate([p.rows + o for p, o in zip(parts, offsets, strict=True)]),
        n_rows=sum(p.n_rows for p in parts),
        per_row=parts[0].per_row,
        same=np.concatenate([p.same + o for p, o in zip(parts, starts, strict=True)]),
        **joined,
    )


def refine(
    t: np.ndarray,
    f: np.ndarray,
    value: Fn,
    rate: Fn,
    *,
    n_candidates: int = N_CANDIDATES,
) -> Extrema:
    """Maximum and minimum of each row of ``f(t)``, refined on the analytic function.

    Parameters
    ----------
    t : ndarray, shape (S, T)
        Increasing sample times per row.
    f : ndarray, shape (S, T)
        Samples of ``f(t)`` (or of an approximation to it) used only to locate the
        candidates; their values are recomputed with ``value``.
    value, rate : callable
        ``value(rows, tq)`` and ``rate(rows, tq)`` evaluate ``f`` and ``df/dt`` of rows
        ``rows`` (int array) at times ``tq`` (same shape), returning an array of that shape.
    n_candidates : int
        Grid local maxima refined per row and per sense.

    Returns
    -------
    Extrema
        ``max``, ``t_max``, ``min``, ``t_min``: arrays of shape (S,).
    """
    return refine_candidates(candidates(t, f, n_candidates), value, rate)


def refine_candidates(cand: Candidates, value: Fn, rate: Fn) -> Extrema:
    """:func:`refine` from its :class:`Candidates` (of one or several joined batches).

    Every candidate is refined independently of the others (elementwise), so the extremes
    of joined batches are those of each batch refined alone.
    """
    rows, sign, t_i, ok = cand.rows, cand.sign, cand.t_i, cand.ok
    S, K2 = cand.n_rows, cand.per_row
    K = K2 // 2
    t_lo, t_hi, h = cand.t_lo, cand.t_hi, cand.h.copy()
    once = np.flatnonzero(cand.same == np.arange(rows.size))  # each (row, time) once
    at = np.empty(rows.size, dtype=np.intp)
    at[once] = np.arange(once.size)
    at = at[cand.same]
    f_i = value(rows[once], t_i[once])[at]
    g_i = sign * rate(rows[once], t_i[once])[at]
    # Bracket the zero of g = sign * f' uphill of the candidate: probe t_i + d h 2^j
    # (d the uphill direction) until g changes sign; a probe clipped to the window's end
    # without a sign change means the extreme is on the boundary.
    d = np.sign(g_i)
    a, ga = t_i.copy(), g_i.copy()  # last point with the sign of g_i
    b, gb = t_i.copy(), g_i.copy()
    x = t_i.copy()
    found = np.zeros(rows.size, dtype=bool)
    pending = np.flatnonzero(ok & (d != 0))
    for _ in range(_MAX_EXPAND):
        if pending.size == 0:
            break
        probe = np.clip(a[pending] + d[pending] * h[pending], t_lo[pending], t_hi[pending])
        gp = sign[pending] * rate(rows[pending], probe)
        crossed = d[pending] * gp < 0
        at_end = ~crossed & ((probe == t_lo[pending]) | (probe == t_hi[pending]))
        moved = ~crossed & ~at_end
        b[pending[crossed]], gb[pending[crossed]] = probe[crossed], gp[crossed]
        x[pending[at_end]] = probe[at_end]
        a[pending[moved]], ga[pending[moved]] = probe[moved], gp[moved]
        found[pending[crossed]] = True
        h[pending] *= 2.0
        pending = pending[moved]
    sel = np.flatnonzero(found)
    if sel.size:
        up = d[sel] > 0  # order each bracket as lo < hi with g(lo) > 0 > g(hi)
        lo = np.where(up, a[sel], b[sel])
        hi = np.where(up, b[sel], a[sel])
        glo = np.where(up, ga[sel], gb[sel])
        ghi = np.where(up, gb[sel], ga[sel])
        tol = _XTOL * (hi - lo)

        def g(j: np.ndarray, tq: np.ndarray) -> np.ndarray:
            return sign[sel[j]] * rate(rows[sel[j]], tq)

        x[sel] = _illinois(lo, hi, glo, ghi, g, tol)
    fx = f_i.copy()  # where the candidate did not move, its value is f_i
    moved = np.flatnonzero(x != t_i)
    fx[moved] = value(rows[moved], x[moved])
    better = sign * fx >= sign * f_i
    x = np.where(better, x, t_i).reshape(S, K2)
    fx = np.where(better, fx, f_i).reshape(S, K2)
    score = np.where(ok.reshape(S, K2), sign.reshape(S, K2) * fx, -np.inf)
    # The best candidate; among equal values (e.g. a response that is zero throughout) the
    # earliest.
    best = []
    for part in (slice(0, K), slice(K, 2 * K)):
        sc, xx = score[:, part], x[:, part]
        tie = sc == sc.max(axis=1, keepdims=True)
        best.append(part.start + np.argmin(np.where(tie, xx, np.inf), axis=1))
    best_max, best_min = best
    r = np.arange(S)
    return Extrema(
        max=fx[r, best_max], t_max=x[r, best_max], min=fx[r, best_min], t_min=x[r, best_min]
    )
