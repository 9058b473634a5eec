"""Unit tests of :mod:`ftvib.forced.extremes` on functions with known extremes.

Coverage: :func:`refine` finds an interior maximum and minimum to rounding from a coarse
grid; the result does not depend on the grid; boundary extremes are kept at the end of the
window; a constant row; several rows at once; each point is evaluated once (the end points
shared by both senses' candidates, the value of a candidate that did not move).  The 1-D minimiser finds a known minimum;
the records (:class:`Pair`, :class:`Extrema`) name their fields and join batches.
"""

from __future__ import annotations

import numpy as np
import pytest

from ftvib.forced.extremes import Extrema, Pair, join_extrema, minimise_bracketed, refine

OM = np.array([1.0, 1.7, 2.9])
AMP = np.array([1.0, 0.3, 0.1])


def _f(rows, t):
    return np.sum(AMP[:, None] * np.sin(OM[:, None] * t[None] + rows[None]), axis=0)


def _df(rows, t):
    return np.sum(AMP[:, None] * OM[:, None] * np.cos(OM[:, None] * t[None] + rows[None]), axis=0)


def _dense(rows_n: int, t_end: float):
    tt = np.linspace(0, t_end, 2_000_001)
    return np.array([_f(np.full(tt.size, r), tt) for r in range(rows_n)])


@pytest.mark.parametrize("n", [15, 40, 401])
def test_interior_extremes(n: int) -> None:
    t_end = 9.0
    t = np.tile(np.linspace(0, t_end, n), (2, 1))
    rows = np.arange(2)[:, None] * np.ones_like(t, dtype=int)
    f = _f(rows.ravel(), t.ravel()).reshape(t.shape)
    res = refine(t, f, lambda r, tq: _f(r, tq), lambda r, tq: _df(r, tq))
    dense = _dense(2, t_end)
    # The dense reference has step 4.5e-6: its maximum is within f'' h^2 / 8 ~ 1e-11.
    np.testing.assert_allclose(res.max, dense.max(axis=1), atol=1e-10)
    np.testing.assert_allclose(res.min, dense.min(axis=1), atol=1e-10)
    # At an interior extreme the derivative is zero.
    r = np.arange(2)
    assert np.all(np.abs(_df(r, res.t_max)) < 1e-8)


def test_boundary_extreme_kept() -> None:
    t = np.linspace(0, 1.0, 11)[None]
    f = t**2
    res = refine(t, f, lambda r, tq: tq**2, lambda r, tq: 2 * tq)
    assert res.max[0] == 1.0 and res.t_max[0] == 1.0
    assert res.min[0] == 0.0 and res.t_min[0] == 0.0


def test_constant_row() -> None:
    t = np.linspace(0, 1.0, 7)[None]
    res = refine(t, np.zeros_like(t), lambda r, tq: 0 * tq, lambda r, tq: 0 * tq)
    assert res.max[0] == 0.0 and res.min[0] == 0.0
    # Ties go to the earliest time.
    assert res.t_max[0] == 0.0 and res.t_min[0] == 0.0


def test_minimise_bracketed_finds_a_known_minimum() -> None:
    """The one 1-D minimiser: ``cos`` on [2, 4] has its minimum -1 at pi."""
    x, fx = minimise_bracketed(np.cos, 2.0, 4.0, xatol=1e-10)
    assert abs(x - np.pi) < 1e-8 and fx == pytest.approx(-1.0, abs=1e-15)


def test_pair_and_joined_extrema() -> None:
    """``Pair.of`` names the sense (and refuses any other name); batches join row-wise."""
    pair = Pair(max=3.0, min=-1.0)
    assert pair.of("max") == 3.0 and pair.of("min") == -1.0
    assert list(pair.items()) == [("max", 3.0), ("min", -1.0)]
    with pytest.raises(KeyError):
        pair.of("t_max")
    a = Extrema(np.array([1.0]), np.array([0.1]), np.array([-2.0]), np.array([0.2]))
    b = Extrema(np.array([3.0]), np.array([0.3]), np.array([-1.0]), np.array([0.4]))
    joined = join_extrema([a, b])
    np.testing.assert_array_equal(joined.t_min, [0.2, 0.4])
    np.testing.assert_array_equal(joined.peak(), [2.0, 3.0])


def test_each_point_is_evaluated_once() -> None:
    """The function is evaluated at the candidates once per (row, time) and then only where a
    candidate moved; the extremes are those of the functions (the previous tests)."""
    t = np.tile(np.linspace(0, 30.0, 301), (3, 1))  # every row has 3 local maxima and minima
    rows = np.arange(3)[:, None] * np.ones_like(t, dtype=int)
    f = _f(rows.ravel(), t.ravel()).reshape(t.shape)
    calls: list[tuple[np.ndarray, np.ndarray]] = []

    def value(r: np.ndarray, tq: np.ndarray) -> np.ndarray:
        calls.append((r, tq))
        return _f(r, tq)

    res = refine(t, f, value, lambda r, tq: _df(r, tq))
    first, last = calls
    points = set(zip(first[0].tolist(), first[1].tolist(), strict=True))
    assert len(points) == first[0].size  # no (row, time) twice
    assert {(r, 0.0) for r in range(3)} <= points and {(r, 30.0) for r in range(3)} <= points
    moved = set(zip(last[0].tolist(), last[1].tolist(), strict=True))
    assert not moved & points  # a candidate that did not move is not evaluated again
    assert np.all(np.isin(res.t_max, last[1]) | np.isin(res.t_max, first[1]))
