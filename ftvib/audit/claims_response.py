"""The paper's statements on the forced response (Sec. 3.2, Conclusion 2), as predicates.

A quoted text that the extraction of the paper splits (a figure caption inserted at a page
break) has ``[...]`` at the break.

Scopes (:data:`RESPONSE_SCOPES`): the paper's load cases (Table 1: ``P_z`` = 1500 kp at
20..40 m/s and 50000 kp at 10..25 m/s, ``e`` = 1 and 2 m), the same loads on a 1 m/s
speed grid over the same speed ranges, and the paper's load cases on the *reconciled* beam
(the inputs step 3 changed to reproduce Table 1, e.g. a misprinted ``Jy``), so that a
verdict is also tested against the uncertainty of the printed inputs.  The evidence also says what the printed table
itself shows, where it bears on the statement.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ftvib.audit.cases import LoadCases, TableModel, cases_of
from ftvib.audit.context import Claim, ClaimContext, Outcome
from ftvib.model.beam import Beam
from ftvib.model.units import KP
from ftvib.paper.printed_table1 import COLUMNS, PrintedTable

#: A relative change of at least this is "considerable" (also used for the frequencies).
CONSIDERABLE = 0.05

#: Relative tolerance of the linearity checks (floating point only).
LINEAR_TOL = 1e-9


@dataclass(frozen=True)
class ResponseScope:
    """Load cases a forced-response statement is checked on.

    Attributes
    ----------
    name, description : str
        Identification.
    speed_step : float or None
        None: the paper's speeds; else a grid of this step (m/s) over each load's range.
    reconciled : bool
        Use the beam with the inputs step 3 changed to reach agreement with Table 1
        (:attr:`ftvib.audit.context.ClaimContext.reconciled`) instead of the basic one.
    """

    name: str
    description: str
    speed_step: float | None
    reconciled: bool = False

    def beam(self, ctx: ClaimContext) -> Beam | None:
        """Return the beam of this scope: the basic one, or the reconciled one (None if none)."""
        return ctx.reconciled if self.reconciled else ctx.beam

    def cases(self, table: PrintedTable) -> LoadCases:
        """Return the load cases of this scope."""
        base = cases_of(table)
        if self.speed_step is None:
            return base
        P: list[float] = []
        e: list[float] = []
        c: list[float] = []
        for (p, ecc), speeds in _groups(base).items():
            grid = np.arange(speeds.min(), speeds.max() + 0.5 * self.speed_step, self.speed_step)
            P.extend([p] * grid.size)
            e.extend([ecc] * grid.size)
            c.extend(grid)
        return LoadCases(np.array(P), np.array(e), np.array(c))


RESPONSE_SCOPES: tuple[ResponseScope, ...] = (
    ResponseScope("paper cases", "the 18 load cases of Table 1", None),
    ResponseScope("speed grid", "the same loads every 1 m/s over the same speed ranges", 1.0),
    ResponseScope(
        "reconciled beam",
        "the 18 load cases, beam with the inputs changed to reproduce Table 1 (step 3)",
        None,
        reconciled=True,
    ),
)


def _groups(cases: LoadCases) -> dict[tuple[float, float], np.ndarray]:
    """(P, e) -> the speeds of that load."""
    out: dict[tuple[float, float], list[float]] = {}
    for p, e, c in zip(cases.P, cases.e, cases.speed, strict=True):
        out.setdefault((float(p), float(e)), []).append(float(c))
    return {k: np.array(sorted(v)) for k, v in out.items()}


def _ratio(a: float, b: float) -> float:
    """Return ``a / b`` for magnitudes, 0 for 0/0 and inf for a/0 (a column identically zero)."""
    a, b = float(a), float(b)
    return a / b if b > 0 else (0.0 if a == 0 else math.inf)


def _label(P: float, e: float) -> str:
    return f"P={P / KP:g} kp, e={e:g} m"


def _no_model() -> Outcome:
    return Outcome(None, "no forced-response computation available")


def _no_beam() -> Outcome:
    return Outcome(None, "no reconciled beam (step 3 changed no input)")


def _prepare(
    ctx: ClaimContext, scope: ResponseScope
) -> Outcome | tuple[TableModel, Beam, LoadCases]:
    """Return the table model, the scope's beam and load cases, or why the claim cannot be checked."""
    if ctx.model is None:
        return _no_model()
    beam = scope.beam(ctx)
    if beam is None:
        return _no_beam()
    return ctx.model, beam, scope.cases(ctx.table)


Check = Callable[[ClaimContext, TableModel, Beam, LoadCases], Outcome]


def _on_model(check: Check) -> Callable[[ClaimContext, ResponseScope], Outcome]:
    """Return the claim ``check(ctx, model, beam, cases)`` on the scope, or why it cannot be checked."""

    @functools.wraps(check)
    def claim(ctx: ClaimContext, scope: ResponseScope) -> Outcome:
        ready = _prepare(ctx, scope)
        if isinstance(ready, Outcome):
            return ready
        return check(ctx, *ready)

    return claim


@_on_model
def _linear_in_P(ctx: ClaimContext, model: TableModel, beam: Beam, cases: LoadCases) -> Outcome:
    base, double = model(beam, cases), model(beam, cases.scaled(P=2.0))
    dev = {
        c: _ratio(np.max(np.abs(double[c] - 2.0 * base[c])), np.max(np.abs(2.0 * base[c])))
        for c in COLUMNS
    }
    nonzero = all(np.max(np.abs(base[c])) > 0 for c in COLUMNS)
    holds = nonzero and all(d < LINEAR_TOL for d in dev.values())
    text = "doubling P changes w, v, theta by a factor 2 to within " + ", ".join(
        f"{c} {d:.1e}" for c, d in dev.items()
    )
    return Outcome(holds, text + " (relative); all three are nonzero" * nonzero)


@_on_model
def _e_coupled_only(ctx: ClaimContext, model: TableModel, beam: Beam, cases: LoadCases) -> Outcome:
    base, double = model(beam, cases), model(beam, cases.scaled(e=2.0))
    rel = {c: _ratio(np.max(np.abs(double[c] - base[c])), np.max(np.abs(base[c]))) for c in COLUMNS}
    holds = rel["w"] < LINEAR_TOL and rel["v"] > CONSIDERABLE and rel["theta"] > CONSIDERABLE
    text = "doubling e changes " + ", ".join(f"{c} by {r:.3g} (relative)" for c, r in rel.items())
    return Outcome(holds, text)


def _printed_decreases(table: PrintedTable) -> list[str]:
    """Where the printed table's magnitudes certainly fall as the speed rises."""
    out = []
    for (P, e), _ in _groups(cases_of(table)).items():
        rows = [i for i in range(len(table)) if table.P_kp[i] * KP == P and table.e[i] == e]
        rows.sort(key=lambda i: table.speed[i])
        for col in COLUMNS:
            y, h = np.abs(table.values[col]), table.half_units[col]
            for i, j in zip(rows, rows[1:], strict=False):
                if np.isfinite(y[i]) and np.isfinite(y[j]) and y[j] + h[j] < y[i] - h[i]:
                    out.append(
                        f"{col} at {_label(P, e)}: {table.values[col][i]:g} at "
                        f"{table.speed[i]:g} m/s, {table.values[col][j]:g} at {table.speed[j]:g} m/s"
                    )
    return out


@_on_model
def _speed_increases(ctx: ClaimContext, model: TableModel, beam: Beam, cases: LoadCases) -> Outcome:
    out = model(beam, cases)
    falls = []
    for (P, e), _ in _groups(cases).items():
        idx = np.flatnonzero((cases.P == P) & (cases.e == e))
        idx = idx[np.argsort(cases.speed[idx])]
        for col in COLUMNS:
            mag = np.abs(out[col][idx])
            down = np.flatnonzero(np.diff(mag) <= 0)
            if down.size:
                k = down[0]
                falls.append(
                    f"{col} at {_label(P, e)} falls from {mag[k]:.4g} at "
                    f"{cases.speed[idx][k]:g} m/s to {mag[k + 1]:.4g} at "
                    f"{cases.speed[idx][k + 1]:g} m/s"
                    + (f" ({down.size} falls in all)" if down.size > 1 else "")
                )
    text = "; ".join(falls) if falls else "every |w|, |v|, |theta| rises with the speed"
    printed = _printed_decreases(ctx.table)
    if printed:
        text += "; the printed table itself falls: " + "; ".join(printed)
    return Outcome(not falls, text)


def _positions_differ(ctx: ClaimContext, scope: ResponseScope) -> Outcome:
    if ctx.model is None or ctx.positions is None:
        return Outcome(None, "no computation of the load position at the extremes available")
    beam = scope.beam(ctx)
    if beam is None:
        return _no_beam()
    cases = scope.cases(ctx.table)
    pos = ctx.positions(beam, cases)
    parts, same = [], 0
    for (P, e), _ in _groups(cases).items():
        idx = np.flatnonzero((cases.P == P) & (cases.e == e))
        for col in COLUMNS:
            x = pos[col][idx]
            if np.unique(np.round(x, 2)).size < x.size:
                same += 1
            parts.append(f"{col} at {_label(P, e)}: x = {np.min(x):.2f}..{np.max(x):.2f} m")
    text = "load position at the extreme: " + "; ".join(parts[:6]) + ("; ..." * (len(parts) > 6))
    return Outcome(same == 0, text)


@_on_model
def _worst_case(ctx: ClaimContext, model: TableModel, beam: Beam, cases: LoadCases) -> Outcome:
    out = model(beam, cases)
    heavy, large = float(np.max(cases.P)), float(np.max(cases.e))
    speeds = cases.speed[cases.P == heavy]
    parts, holds = [], True
    for col in COLUMNS:
        mag = np.abs(out[col])
        top = np.flatnonzero(mag >= mag.max() * (1.0 - 1e-12))
        ok = any(
            cases.P[i] == heavy
            and (cases.e[i] == large or col == "w")
            and speeds.min() < cases.speed[i] < speeds.max()
            for i in top
        )
        i = top[-1]
        holds &= ok
        parts.append(
            f"max |{col}| = {mag[i]:.4g} at {_label(cases.P[i], cases.e[i])}, "
            f"{cases.speed[i]:g} m/s"
        )
    text = (
        "; ".join(parts)
        + f" (moderate: strictly inside the heavy load's speeds {speeds.min():g}..{speeds.max():g} m/s)"
    )
    return Outcome(holds, text)


@_on_model
def _speed_considerable(
    ctx: ClaimContext, model: TableModel, beam: Beam, cases: LoadCases
) -> Outcome:
    out = model(beam, cases)
    parts, holds = [], True
    for (P, e), _ in _groups(cases).items():
        idx = cases.P == P
        idx &= cases.e == e
        spans = {
            c: _ratio(np.max(np.abs(out[c][idx])), np.min(np.abs(out[c][idx]))) - 1 for c in COLUMNS
        }
        holds &= all(s >= CONSIDERABLE for s in spans.values())
        parts.append(
            f"{_label(P, e)}: max/min - 1 = " + ", ".join(f"{c} {s:.1%}" for c, s in spans.items())
        )
    return Outcome(holds, "; ".join(parts) + f" (considerable: at least {CONSIDERABLE:.0%})")


def _claim(key: str, section: str, text: str, parameter: str | None, check) -> Claim:  # noqa: ANN001
    return Claim(key, section, text, parameter, check, kind="response")


#: The forced-response statements, in the paper's order.
RESPONSE_CLAIMS: tuple[Claim, ...] = (
    _claim(
        "P-linear",
        "3.2",
        "the increase of P_z affects both rotation and flexural deflections, since the "
        "corresponding time functions (amplitudes), as given in relations (19) are "
        "proportional to the loading",
        "P",
        _linear_in_P,
    ),
    _claim(
        "e-coupled-only",
        "3.2",
        "This is not the case for the eccentricity $e,$ the variation of which affects only "
        "the [...] coupled vibrations, i.e out-of-plane flexural and rotation, since its "
        "value appears only in $\\Phi_n(t)$, as given in Eq. (19b)",
        "e",
        _e_coupled_only,
    ),
    _claim(
        "speed-increase",
        "3.2",
        "the increase of the load's velocity results in an increase of all deformations",
        "speed",
        _speed_increases,
    ),
    _claim(
        "max-positions",
        "3.2",
        "their maximum values occur for different load positions, depending on the "
        "specific value of v .",
        "speed",
        _positions_differ,
    ),
    _claim(
        "worst-case",
        "3.2",
        "the worst combination of the parameters involved, associated with the absolute "
        "maximum deformations, is the one of a heavy load traversing the beam with moderate "
        "velocity and large eccentricity",
        None,
        _worst_case,
    ),
    _claim(
        "conclusion-2-speed",
        "4",
        "The velocity of the moving load also has a considerable effect on the dynamic "
        "deflections and rotations",
        "speed",
        _speed_considerable,
    ),
)
