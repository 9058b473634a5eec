"""One-dimensional minimisation of the audit's fits: a grid scan, then a bracketed refinement.

The audit fits one parameter at a time.  The objective is sampled on a grid (which guards
against the several local minima a resonance can produce) and the best grid point's two
neighbours bracket the refinement by :func:`ftvib.forced.extremes.minimise_bracketed`
(SciPy's bounded Brent method, the package's one 1-D minimiser).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ftvib.forced.extremes import minimise_bracketed


def scan_then_refine(
    values: np.ndarray,
    grid: np.ndarray,
    f: Callable[[float], float],
    tol: float = 1e-6,
) -> tuple[float, float, bool]:
    """Refine the minimum of a sampled objective between the best sample's neighbours.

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
    x, fx = minimise_bracketed(f, float(lo), float(hi), xatol=tol)
    if not fx <= finite[i]:  # the grid point is better (or the refinement gave NaN)
        x, fx = float(grid[i]), float(finite[i])
    return x, fx, at_bound
