"""Table 1 of the paper: maximum midspan deformations for the 18 load cases, recomputed.

The printed table (package data ``ftvib/data/table1.csv``) lists, for ``P_z = 1500 kp`` at
20-40 m/s and ``P_z = 50000 kp`` at 10-25 m/s with ``e = 1`` and ``2 m``, the maximum of
``w(l/2, t)``, the extreme (negative) ``v(l/2, t)`` and the maximum ``theta(l/2, t)`` while
the load crosses the span.  :func:`compute_table1` recomputes every case with the modal
closed form of :mod:`ftvib.forced.response` (Eqs. 17-19; passage only, as the paper's influence
lines run over the span) and puts the printed values and the relative deviations
``(computed - paper) / |paper|`` beside them.  Nothing is fitted: the beam is the given one
(default :func:`ftvib.model.beam.paper_beam`, with the assumed E and G).  All 18 cases are one
vectorised batch.

Always undamped, like the paper: Table 1 is a reproduction, so it takes no ``damping`` (and
``ftvib table1`` ignores an input's ``[damping]`` table).  The damped extremes of these cases
come from :func:`ftvib.forced.response.moving_load_response` with ``damping=`` (and the report's
damping section).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ftvib.forced.response import auto_times, batch_extremes, time_grid
from ftvib.forced.series import DEFAULT_MODES, check_modes, modal_series
from ftvib.model.beam import Beam, paper_beam
from ftvib.model.terms import ModelTerms
from ftvib.model.units import KP
from ftvib.paper.printed_table1 import PrintedTable, load_table1

#: The printed column of each quantity: which extreme the paper tabulates.
COLUMNS = {"w": "max", "v": "min", "theta": "max"}


@dataclass(frozen=True)
class Table1Row:
    """A load case of Table 1: computed beside printed.

    Attributes
    ----------
    P_kp, e, speed : float
        Load in kp, eccentricity in m, speed in m/s.
    computed : dict
        ``{"w": max w, "v": min v, "theta": max theta}`` at midspan (m, m, rad).
    paper : dict
        The printed values (``theta`` is ``None`` where the print is illegible).
    printed : dict
        The same, exactly as printed (decimal strings, ``None`` where illegible).
    deviation : dict
        ``(computed - paper) / |paper|``, ``None`` where there is no printed value.
    x_load : dict
        Load position (m) at which each computed extreme occurs.
    modes : int
        Half-wave numbers used.
    """

    P_kp: float
    e: float
    speed: float
    computed: dict[str, float]
    paper: dict[str, float | None]
    printed: dict[str, str | None]
    deviation: dict[str, float | None]
    x_load: dict[str, float]
    modes: int

    def as_json(self) -> dict:
        """Return the row as in ``ftvib table1 --json``."""
        return {
            "P": self.P_kp,
            "e": self.e,
            "speed": self.speed,
            "computed": dict(self.computed),
            "paper": dict(self.paper),
            "deviation": dict(self.deviation),
        }


def printed_table1() -> PrintedTable:
    """Return the printed Table 1 (the one reader, :func:`~ftvib.paper.printed_table1.load_table1`)."""
    return load_table1()


def compute_table1(
    beam: Beam | None = None, modes: int | None = None, model: ModelTerms | None = None
) -> list[Table1Row]:
    """Recompute the 18 cases of Table 1 at midspan (passage only).

    Parameters
    ----------
    beam : Beam, optional
        Default :func:`ftvib.model.beam.paper_beam`.
    modes : int, optional
        Half-wave numbers; default :data:`ftvib.forced.series.DEFAULT_MODES`.
    model : ModelTerms, optional
        The optional energy terms of ``[model]``; default the paper's model.

    Returns
    -------
    list of Table1Row
        In the printed order.
    """
    beam = paper_beam() if beam is None else beam
    N = DEFAULT_MODES if modes is None else check_modes(modes)
    printed = printed_table1()
    P = printed.P_kp * KP
    e = np.asarray(printed.e, dtype=float)
    c = np.asarray(printed.speed, dtype=float)
    series = modal_series(beam, N, 0.5 * beam.span, model=model)
    n_pass = auto_times(series, float(beam.span / c.min()))
    t = time_grid(beam.span, c, n_pass, 0.0)
    ext = batch_extremes(series, P, e, c, t, [N])[N]
    rows = []
    for i in range(len(printed)):
        computed, where, paper, text, dev = {}, {}, {}, {}, {}
        for q, kind in COLUMNS.items():
            computed[q] = float(ext[q].values().of(kind)[i])
            where[q] = float(c[i] * ext[q].time(kind)[i])
            shown = printed.present(q)[i]
            paper[q] = float(printed.values[q][i]) if shown else None
            text[q] = printed.texts[q][i] if shown else None
            p = paper[q]
            dev[q] = None if p is None else (computed[q] - p) / abs(p)
        rows.append(
            Table1Row(
                P_kp=float(printed.P_kp[i]),
                e=float(printed.e[i]),
                speed=float(printed.speed[i]),
                computed=computed,
                paper=paper,
                printed=text,
                deviation=dev,
                x_load=where,
                modes=N,
            )
        )
    return rows
