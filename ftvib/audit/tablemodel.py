"""The project's own Table 1 model for the audit: the closed-form moving-load response.

Wraps the batch evaluation behind :func:`ftvib.paper.table1.compute_table1` (modal series of
:mod:`ftvib.forced.series`, extremes refined by :func:`ftvib.forced.response.batch_extremes`, Eqs. 17-19)
for arbitrary load cases, so that the audit can perturb ``P``, ``e`` and the speed, and
optionally with a subset of the modes (``select``, used by the model variants) or with the
free vibration after the load has left the span.  The extremes are those Table 1 prints:
max ``w``, min ``v``, max ``theta`` at midspan (:data:`ftvib.paper.table1.COLUMNS`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ftvib.audit.cases import LoadCases, TableModel
from ftvib.audit.context import PositionModel
from ftvib.forced.response import auto_times, batch_extremes_many, time_grid
from ftvib.forced.series import DEFAULT_MODES, ModalSeries, check_modes, modal_series
from ftvib.model.beam import Beam
from ftvib.paper.table1 import COLUMNS

#: ``select(series) -> series`` with some modes removed (see :mod:`ftvib.audit.variants`).
Selection = Callable[["ModalSeries"], "ModalSeries"]


def table_extremes(
    beam: Beam,
    cases: LoadCases,
    *,
    modes: int | None = None,
    select: Selection | None = None,
    t_after_exit: float = 0.0,
) -> dict[str, dict[str, np.ndarray]]:
    """Midspan extremes of every case.

    Parameters
    ----------
    beam : Beam
        The beam.
    cases : LoadCases
        Load cases (SI).
    modes : int, optional
        Half-wave numbers ``n = 1..modes`` (default :data:`ftvib.forced.series.DEFAULT_MODES`).
    select : callable, optional
        Applied to the :class:`ftvib.forced.series.ModalSeries` before evaluation.
    t_after_exit : float
        Also search the free vibration for this long after the load left the span (s).

    Returns
    -------
    dict
        ``{"w"|"v"|"theta": {"value": (S,), "x_load": (S,)}}``: the extreme Table 1 prints
        and the load position (m) at which it occurs.
    """
    return table_extremes_many(
        [beam], cases, modes=modes, select=select, t_after_exit=t_after_exit
    )[0]


def table_extremes_many(
    beams: list[Beam],
    cases: LoadCases,
    *,
    modes: int | None = None,
    select: Selection | None = None,
    t_after_exit: float = 0.0,
) -> list[dict[str, dict[str, np.ndarray]]]:
    """:func:`table_extremes` of several beams, refined in one batch (the same numbers)."""
    N = DEFAULT_MODES if modes is None else check_modes(modes)
    c = np.asarray(cases.speed, dtype=float)
    series, grids = [], []
    for beam in beams:
        s = modal_series(beam, N, 0.5 * beam.span)
        s = select(s) if select is not None else s
        n_pass = auto_times(s, float(beam.span / c.min()))
        series.append(s)
        grids.append(time_grid(beam.span, c, n_pass, t_after_exit))
    n = len(beams)
    exts = batch_extremes_many(series, [cases.P] * n, [cases.e] * n, [c] * n, grids, N)
    return [
        {
            q: {"value": np.asarray(ext[q].values().of(kind)), "x_load": c * ext[q].time(kind)}
            for q, kind in COLUMNS.items()
        }
        for ext in exts
    ]


class ResponseModel:
    """The :data:`~ftvib.audit.cases.TableModel` of :func:`table_extremes`.

    ``model(beam, cases)`` evaluates one beam, ``model.many(beams, cases)`` several in one batch
    (the same numbers).
    """

    def __init__(
        self, modes: int | None = None, select: Selection | None = None, t_after_exit: float = 0.0
    ) -> None:
        self.options = {"modes": modes, "select": select, "t_after_exit": t_after_exit}

    def __call__(self, beam: Beam, cases: LoadCases) -> dict[str, np.ndarray]:
        """Return the extremes of ``beam`` at ``cases``."""
        return self.many([beam], cases)[0]

    def many(self, beams: list[Beam], cases: LoadCases) -> list[dict[str, np.ndarray]]:
        """Return the extremes of each of ``beams`` at ``cases``."""
        exts = table_extremes_many(beams, cases, **self.options)  # type: ignore[arg-type]
        return [{q: d["value"] for q, d in ext.items()} for ext in exts]


def response_model(
    modes: int | None = None, select: Selection | None = None, t_after_exit: float = 0.0
) -> TableModel:
    """Return a :data:`~ftvib.audit.cases.TableModel` from :func:`table_extremes`."""
    return ResponseModel(modes, select, t_after_exit)


def position_model(modes: int | None = None) -> PositionModel:
    """Load positions at the extremes, from :func:`table_extremes`."""

    def positions(beam: Beam, cases: LoadCases) -> dict[str, np.ndarray]:
        return {q: d["x_load"] for q, d in table_extremes(beam, cases, modes=modes).items()}

    return positions
