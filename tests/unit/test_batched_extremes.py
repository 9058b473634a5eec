"""The batched refinement of several beams gives exactly the per-beam extremes.

:func:`ftvib.forced.response.batch_extremes_many` joins the candidates of several beams into
one refinement (:func:`ftvib.forced.series.rows_sum`); every candidate is refined
elementwise, so the result must equal :func:`ftvib.forced.response.batch_extremes` of each
beam alone bit for bit (tolerance zero: the audit's output must not change).  Checked on
the paper's beam with inputs scaled as the audit's fit grid does (spans, masses and
stiffnesses changed together in one batch, so the rows have different modes and grids), at
Table 1's load cases, and on a free-vibration window; and on beams whose series cannot be
stacked (different numbers of modes), which fall back to one beam at a time.
"""

from __future__ import annotations

import numpy as np
import pytest

from ftvib.audit.cases import at_cases, cases_of, evaluate_many
from ftvib.audit.tablemodel import response_model
from ftvib.forced.response import auto_times, batch_extremes, batch_extremes_many, time_grid
from ftvib.forced.series import distinct_rows, evaluate, modal_series
from ftvib.model.beam import paper_beam
from ftvib.paper.printed_table1 import load_table1


def _beams() -> list:
    beam = paper_beam()
    return [
        beam,
        beam.with_(span=beam.span * 0.6),
        beam.with_(m=beam.m * 3.1, Jz=beam.Jz * 0.2, Jd=beam.Jd * 5.0),
        beam.with_(zM=beam.zM * 2.0, ThetaM=beam.ThetaM * 0.4),
    ]


@pytest.mark.parametrize("t_after_exit", [0.0, 0.05])
def test_batched_extremes_equal_per_beam_ones_exactly(t_after_exit: float) -> None:
    cases = cases_of(load_table1())
    c = np.asarray(cases.speed, dtype=float)
    N = 32
    series, grids = [], []
    for beam in _beams():
        s = modal_series(beam, N, 0.5 * beam.span)
        series.append(s)
        grids.append(time_grid(beam.span, c, auto_times(s, beam.span / c.min()), t_after_exit))
    n = len(series)
    joined = batch_extremes_many(series, [cases.P] * n, [cases.e] * n, [c] * n, grids, N)
    for s, t, got in zip(series, grids, joined, strict=True):
        alone = batch_extremes(s, cases.P, cases.e, c, t, [N])[N]
        for q, ext in alone.items():
            for f in ("max", "t_max", "min", "t_min"):
                np.testing.assert_array_equal(getattr(got[q], f), getattr(ext, f))


def test_the_batched_model_equals_the_scalar_model_exactly() -> None:
    cases = cases_of(load_table1())
    model = at_cases(response_model(), cases)
    beams = _beams()
    for got, beam in zip(evaluate_many(model, beams), beams, strict=True):
        alone = model(beam)
        for q in ("w", "v", "theta"):
            np.testing.assert_array_equal(got[q], alone[q])


def test_series_that_cannot_be_stacked_are_refined_one_by_one() -> None:
    cases = cases_of(load_table1())
    c = np.asarray(cases.speed, dtype=float)
    beam = paper_beam()
    flat = beam.with_(zM=0.0)  # its pure lateral modes are not loaded: fewer coupled modes
    series = [modal_series(b, 8, 0.5 * b.span) for b in (beam, flat)]
    grids = [time_grid(s.beam.span, c, auto_times(s, s.beam.span / c.min()), 0.0) for s in series]
    got = batch_extremes_many(series, [cases.P] * 2, [cases.e] * 2, [c] * 2, grids, 8)
    for s, t, g in zip(series, grids, got, strict=True):
        alone = batch_extremes(s, cases.P, cases.e, c, t, [8])[8]
        for q in ("w", "theta"):
            np.testing.assert_array_equal(g[q].max, alone[q].max)


def test_rows_of_one_speed_are_evaluated_once_with_the_same_numbers() -> None:
    """Table 1's cases repeat speeds: :func:`ftvib.forced.series.evaluate` computes each
    distinct row once (:func:`ftvib.forced.series.distinct_rows`) and gives exactly the
    histories of each row evaluated alone."""
    cases = cases_of(load_table1())
    c = np.asarray(cases.speed, dtype=float)
    s = modal_series(paper_beam(), 32, 25.0)
    t = time_grid(50.0, c, auto_times(s, 50.0 / c.min()), 0.05)
    first, of = distinct_rows(np.column_stack([c, t]))
    assert first.size == np.unique(c).size < c.size
    assert np.all(np.diff(first) > 0) and np.array_equal(of[first], np.arange(first.size))
    np.testing.assert_array_equal(t, t[first][of])
    got = evaluate(s, c, t, [32, 8])
    for i in range(c.size):
        np.testing.assert_array_equal(
            got[:, :, i], evaluate(s, c[i : i + 1], t[i : i + 1], [32, 8])[:, :, 0]
        )
