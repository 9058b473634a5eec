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

import csv
import io
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

import numpy as np

from ftvib.forced.response import auto_times, batch_extremes, time_grid
from ftvib.forced.series import DEFAULT_MODES, check_modes, modal_series
from ftvib.model.beam import Beam, paper_beam
from ftvib.model.units import KP

#: The printed column of each quantity: which extreme the paper tabulates.
COLUMNS = {"w": "max", "v": "min", "theta": "max"}


@dataclass(frozen=True)
class PrintedRow:
    """One printed row of Table 1 (the paper's units: kp, m, m/s, m, m, rad)."""

    P_kp: float
    e: float
    speed: float
    w: float
    v: float
    theta: float | None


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


@lru_cache(maxsize=1)
def printed_table1() -> tuple[PrintedRow, ...]:
    """Return the 18 printed rows, read from the package data ``data/table1.csv``."""
    text = resources.files("ftvib").joinpath("data/table1.csv").read_text(encoding="utf-8")
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    rows = []
    for rec in csv.DictReader(io.StringIO("\n".join(lines))):
        theta = rec["theta_rad"].strip()
        rows.append(
            PrintedRow(
                P_kp=float(rec["P_kp"]),
                e=float(rec["e_m"]),
                speed=float(rec["speed_m_s"]),
                w=float(rec["w_m"]),
                v=float(rec["v_m"]),
                theta=float(theta) if theta else None,
            )
        )
    return tuple(rows)


def compute_table1(beam: Beam | None = None, modes: int | None = None) -> list[Table1Row]:
    """Recompute the 18 cases of Table 1 at midspan (passage only).

    Parameters
    ----------
    beam : Beam, optional
        Default :func:`ftvib.model.beam.paper_beam`.
    modes : int, optional
        Half-wave numbers; default :data:`ftvib.forced.series.DEFAULT_MODES`.

    Returns
    -------
    list of Table1Row
        In the printed order.
    """
    beam = paper_beam() if beam is None else beam
    N = DEFAULT_MODES if modes is None else check_modes(modes)
    printed = printed_table1()
    P = np.array([r.P_kp * KP for r in printed])
    e = np.array([r.e for r in printed])
    c = np.array([r.speed for r in printed])
    series = modal_series(beam, N, 0.5 * beam.span)
    n_pass = auto_times(series, float(beam.span / c.min()))
    t = time_grid(beam.span, c, n_pass, 0.0)
    ext = batch_extremes(series, P, e, c, t, [N])[N]
    rows = []
    for i, r in enumerate(printed):
        computed, where, paper, dev = {}, {}, {}, {}
        for q, kind in COLUMNS.items():
            computed[q] = float(ext[q].values().of(kind)[i])
            where[q] = float(c[i] * ext[q].time(kind)[i])
            paper[q] = getattr(r, q)
            p = paper[q]
            dev[q] = None if p is None else (computed[q] - p) / abs(p)
        rows.append(
            Table1Row(
                P_kp=r.P_kp,
                e=r.e,
                speed=r.speed,
                computed=computed,
                paper=paper,
                deviation=dev,
                x_load=where,
                modes=N,
            )
        )
    return rows
