"""Dynamic influence lines: the response at a section against the load position (Figs. 4-12).

The paper's Figs. 4-12 plot ``w, v, theta`` at midspan against ``x``; Sec. 3.2 says that in
these plots "x is the position within the span of the load that moves with the lowest
velocity", i.e. every curve of a figure is drawn against the common abscissa
``x = c_min t`` (a faster load has already left the span at ``x = l c_min / c`` and its
curve continues as free vibration).  :func:`influence_lines` gives both readings:
``abscissa="slowest"`` (the paper's) and ``abscissa="own"`` (each load's own position
``x = c t``, the classical influence line, passage only).  :func:`paper_figure_cases` lists
the cases and line styles of each figure caption.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from ftvib.forced.damping import Damping
from ftvib.forced.series import DEFAULT_MODES, check_modes, check_section, evaluate, modal_series
from ftvib.model.beam import Beam, MovingLoad
from ftvib.model.errors import InputError
from ftvib.model.units import KP

#: Matplotlib line styles for the caption's symbols.
LINESTYLES = {
    "solid": "-",
    "long dashes": (0, (10, 4)),
    "dashes": (0, (4, 3)),
    "dash-dot": "-.",
    "dots": (0, (1, 2)),
}


@dataclass(frozen=True)
class Curve:
    """One curve of a figure: the load case and the caption's line style."""

    P_kp: float
    e: float
    speed: float
    style: str  # a key of LINESTYLES
    caption_symbol: str  # the symbol as printed in the caption

    def load(self) -> MovingLoad:
        """Return the load in SI units."""
        return MovingLoad(P=self.P_kp * KP, e=self.e, speed=self.speed)


@dataclass(frozen=True)
class FigureCase:
    """A figure of the paper's Sec. 3.2: what it plots, from its caption."""

    number: int
    caption: str
    responses: tuple[str, ...]
    curves: tuple[Curve, ...]

    def loads(self) -> list[MovingLoad]:
        """Return the loads of the curves, in the caption's order (SI units)."""
        return [c.load() for c in self.curves]


def _speeds(P: float, e: float, speeds: Sequence[float], symbols: Sequence[tuple[str, str]]):
    return tuple(
        Curve(P, e, v, style, sym) for v, (style, sym) in zip(speeds, symbols, strict=True)
    )


def _eccentricities(P: float, speed: float) -> tuple[Curve, ...]:
    """Return the curves of ``e = 1 m`` (continuous) and ``e = 2 m`` (dashed) of Figs. 10, 11."""
    return tuple(Curve(P, e, speed, s, sym) for e, (s, sym) in zip((1.0, 2.0), _TWO, strict=True))


_FIVE = (
    ("solid", "\u2014"),
    ("long dashes", "\u2014 \u2014 \u2014"),
    ("dashes", "- - -"),
    ("dash-dot", "- \u00b7 - \u00b7 -"),
    ("dots", "\u00b7 \u00b7 \u00b7 \u00b7 \u00b7"),
)
_FOUR = (
    ("solid", "\u2014"),
    ("long dashes", "\u2014 \u2014"),
    ("dashes", "- - -"),
    ("dots", "\u00b7\u00b7\u00b7\u00b7\u00b7"),
)
_TWO = (("solid", "continuous line"), ("dashes", "dashed line"))


def paper_figure_cases() -> dict[int, FigureCase]:
    """Return the cases of Figs. 4-12 as their captions state them (P in kp, e in m, v in m/s)."""
    light, heavy = (20.0, 25.0, 30.0, 35.0, 40.0), (10.0, 15.0, 20.0, 25.0)
    vt = ("v", "theta")
    figs = [
        FigureCase(
            4,
            "Dynamic influence lines of the beam's midspan deformations w, v, and theta for "
            "P = 1500 kp, e = 1.00 m and five values of the load velocity v",
            ("w", "v", "theta"),
            _speeds(1500.0, 1.0, light, _FIVE),
        ),
        FigureCase(
            5,
            "As in Fig. 4 for e = 2.00 m",
            ("w", "v", "theta"),
            _speeds(1500.0, 2.0, light, _FIVE),
        ),
        FigureCase(
            6,
            "Dynamic influence lines of the beam's midspan deformations v and theta for "
            "P = 1500 kp, v = 20 m/s and e = 1.00 m (continuous line), 2.00 m (dashed line)",
            vt,
            tuple(
                Curve(1500.0, e, 20.0, s, sym) for e, (s, sym) in zip((1.0, 2.0), _TWO, strict=True)
            ),
        ),
        FigureCase(
            7,
            "As in Fig. 6 for v = 40 m/s",
            vt,
            tuple(
                Curve(1500.0, e, 40.0, s, sym) for e, (s, sym) in zip((1.0, 2.0), _TWO, strict=True)
            ),
        ),
        FigureCase(
            8,
            "Dynamic influence lines of the beam's midspan deformations v and theta for "
            "P = 50000 kp, e = 1.00 m and four values of the load velocity v",
            vt,
            _speeds(50000.0, 1.0, heavy, _FOUR),
        ),
        FigureCase(9, "As in Fig. 8 for e = 2.00 m", vt, _speeds(50000.0, 2.0, heavy, _FOUR)),
        FigureCase(
            10,
            "Dynamic influence lines of the beam's midspan deformations v and theta for "
            "P = 50000 kp, v = 10 m/s and e = 1.00 m (continuous line), 2.00 m (dashed line)",
            vt,
            _eccentricities(50000.0, 10.0),
        ),
        FigureCase(
            11,
            "As in Fig. 10 for v = 25 m/s",
            vt,
            _eccentricities(50000.0, 25.0),
        ),
        FigureCase(
            12,
            "Dynamic influence lines of the beam's midspan deformations v and theta for two "
            "values of the moving load (P = 1500 kp: continuous line, P = 50000 kp: dashed "
            "line) with e = 1.00 m and v = 20 m/s",
            vt,
            tuple(
                Curve(P, 1.0, 20.0, s, sym)
                for P, (s, sym) in zip((1500.0, 50000.0), _TWO, strict=True)
            ),
        ),
    ]
    return {f.number: f for f in figs}


def _as_load(case: object) -> MovingLoad:
    if isinstance(case, MovingLoad):
        return case
    if isinstance(case, Curve):
        return case.load()
    try:
        P, e, speed = (float(v) for v in case)  # type: ignore[attr-defined]
    except (TypeError, ValueError):
        raise InputError(
            "cases", "each case must be a MovingLoad or (P [N], e [m], speed [m/s])"
        ) from None
    return MovingLoad(P=P, e=e, speed=speed)


def influence_lines(
    beam: Beam,
    cases: Iterable[object],
    *,
    x: float | None = None,
    modes: int = DEFAULT_MODES,
    n_points: int = 501,
    abscissa: str = "slowest",
    damping: Damping | None = None,
) -> dict:
    """Response at section ``x`` against load position for several loads.

    Parameters
    ----------
    beam : Beam
        The beam.
    cases : iterable
        :class:`MovingLoad`, :class:`Curve` or ``(P [N], e [m], speed [m/s])`` items.
    x : float, optional
        Section in m; default midspan.
    modes : int, optional
        Half-wave numbers.
    n_points : int, optional
        Points along the abscissa ``[0, l]``.
    abscissa : {"slowest", "own"}
        ``"slowest"``: the paper's reading, ``x = c_min t`` for every curve (times up to
        ``l / c_min``; faster loads continue in free vibration); ``"own"``: each load's own
        position ``x = c t`` over its passage.
    damping : Damping, optional
        Modal damping ratios; default undamped (the paper's model).

    Returns
    -------
    dict
        ``{"section": x, "abscissa": abscissa, "x": ndarray (n_points,), "cases": [ {"P",
        "e", "speed", "t", "x_load", "phase", "w", "v", "theta"} ]}`` (SI units; ``P`` in N).
    """
    N = check_modes(modes)
    xs = check_section(beam, x)
    if abscissa not in ("slowest", "own"):
        raise InputError("abscissa", "must be 'slowest' or 'own'")
    if isinstance(n_points, bool) or not isinstance(n_points, (int, np.integer)) or n_points < 2:
        raise InputError("n_points", "must be an integer >= 2")
    loads = [_as_load(c) for c in cases]
    if not loads:
        raise InputError("cases", "at least one load case is needed")
    series = modal_series(beam, N, xs, damping)
    xa = np.linspace(0.0, beam.span, n_points)
    c = np.array([ld.speed for ld in loads])
    ref = c.min() if abscissa == "slowest" else c
    t = np.broadcast_to(xa[None, :] / np.broadcast_to(ref, c.shape)[:, None], (c.size, n_points))
    unit = evaluate(series, c, np.ascontiguousarray(t), [N])[0]
    out_cases = []
    for i, ld in enumerate(loads):
        ti = t[i].copy()
        out_cases.append(
            {
                "P": ld.P,
                "e": ld.e,
                "speed": ld.speed,
                "t": ti,
                "x_load": ld.speed * ti,
                "phase": np.where(ti <= beam.span / ld.speed, "passage", "free"),
                "w": ld.P * unit[0, i],
                "v": ld.e * ld.P * unit[1, i],
                "theta": ld.e * ld.P * unit[2, i],
            }
        )
    return {"section": xs, "abscissa": abscissa, "x": xa, "cases": out_cases}
