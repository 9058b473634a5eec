"""One-dimensional minimisation without SciPy: a grid scan then golden-section search.

SciPy is not a runtime dependency of ftvib.  The audit fits one parameter at a time, so a
bracketing minimiser is enough: the objective is sampled on a grid (which also guards
against the several local minima a resonance can produce) and the best grid point's two
neighbours bracket a golden-section search.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

#: 1 / golden ratio.
_INV_PHI = (math.sqrt(5.0) - 1.0) / 2.0


def golden_section(
    f: Callable[[float], float], a: float, b: float, tol: float = 1e-6, max_iter: int = 200
) -> tuple[float, float]:
    """Minimise ``f`` on ``[a, b]`` by golden-section search.

    Parameters
    ----------
    f : callable
        Objective of one float.
    a, b : float
        Bracket (``f`` assumed unimodal on it).
    tol : float
        Absolute width of the final bracket.
    max_iter : int
        Iteration limit.

    Returns
    -------
    (x, f(x))
        The best point evaluated and its value.
    """
    if a > b:
        a, b = b, a
    c = b - _INV_PHI * (b - a)
    d = a + _INV_PHI * (b - a)
    fc, fd = f(c), f(d)
    best = (c, fc) if fc <= fd else (d, fd)
    for _ in range(max_iter):
        if b - a <= tol:
            break
        if fc <= fd:
            b, d, fd = d, c, fc
            c = b - _INV_PHI * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + _INV_PHI * (b - a)
            fd = f(d)
        for x, fx in ((c, fc), (d, fd)):
            if fx < best[1]:
                best = (x, fx)
    return best


def scan_then_refine(
    values: np.ndarray,
    grid: np.ndarray,
    f: Callable[[float], float],
    tol: float = 1e-6,
) -> tuple[float, float, bool]:
    """Refine the minimum of a sampled objective with golden-section search.

    Parameters
    ----------
    values : ndarray
        ``f`` already evaluated at ``grid`` (NaN where it could not be evaluated).
    grid : ndarray
        Increasing sample points.
    f : callable
        The objective.
    tol : float
        Absolute tolerance of the refinement.

    Returns
    -------
    (x, f(x), at_bound)
        The minimiser, its value, and whether it lies at an end of the grid (the true
        minimum may lie outside the searched range).
    """
    finite = np.where(np.isfinite(values), values, np.inf)
    i = int(np.argmin(finite))
    if not np.isfinite(finite[i]):
        return float("nan"), float("nan"), False
    at_bound = i in (0, len(grid) - 1)
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
    x, fx = golden_section(f, float(lo), float(hi), tol=tol)
    if finite[i] < fx:
        x, fx = float(grid[i]), float(finite[i])
    return x, fx, at_bound
