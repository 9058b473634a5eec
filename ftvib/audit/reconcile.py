"""Which inputs to change, and by how much, to reach agreement with Table 1 (from step 3).

For every column whose fits single out one input that explains it and leaves the other
columns as they are (:attr:`ftvib.audit.explain.ColumnVerdict.stands_out`), that input is
changed: to the one-digit misprint candidate that explains the column if there is one (a
numeral beats a fitted real number), else to the fitted value.  Two columns asking for
different values of one input change nothing (the conflict is reported).  The table is
then recomputed once with all changes together.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ftvib.audit.cases import BeamModel
from ftvib.audit.explain import ColumnVerdict
from ftvib.audit.fits import paper_unit_factor, rms_relative
from ftvib.model.beam import BEAM_FIELDS, Beam
from ftvib.paper.printed_table1 import COLUMNS, PrintedTable


@dataclass(frozen=True)
class Adjustment:
    """One changed input.

    Attributes
    ----------
    parameter : str
        Config name.
    unit : str
        The paper's unit of ``printed`` and ``adjusted``.
    printed, adjusted : float
        The printed (or assumed) value and the value used.
    column : str
        The column whose fits called for it.
    reason : str
        ``"misprint"`` (a one-digit edit of the printed numeral) or ``"fit"``.
    """

    parameter: str
    unit: str
    printed: float
    adjusted: float
    column: str
    reason: str


@dataclass(frozen=True)
class Reconciliation:
    """The adjusted beam and how well it reproduces the table.

    Attributes
    ----------
    adjustments : list of Adjustment
        The changes (empty if no column singles out an input).
    conflicts : list of str
        Inputs two columns want at different values (not changed).
    beam : Beam
        The beam with the changes.
    rms_before, rms_after : dict of str to float
        Rms relative deviation of each column at the defaults and with the changes.
    """

    adjustments: list[Adjustment]
    conflicts: list[str]
    beam: Beam
    rms_before: dict[str, float]
    rms_after: dict[str, float]

    def text(self) -> str:
        """One plain-language sentence."""
        if not self.adjustments:
            return "Reconciliation: no single input stands out in any column; nothing changed."
        changes = "; ".join(
            f"{a.parameter} {a.printed:.6g} -> {a.adjusted:.6g} {a.unit} "
            f"({'one-digit misprint' if a.reason == 'misprint' else 'fitted'}, for {a.column})"
            for a in self.adjustments
        )
        rms = ", ".join(f"{c} {self.rms_before[c]:.2%} -> {self.rms_after[c]:.2%}" for c in COLUMNS)
        extra = f" Conflicting, not changed: {', '.join(self.conflicts)}." if self.conflicts else ""
        return f"Reconciliation with Table 1: {changes}. Rms relative deviation: {rms}.{extra}"


def reconcile(
    verdicts: list[ColumnVerdict], model: BeamModel, beam: Beam, table: PrintedTable
) -> Reconciliation:
    """Apply the inputs the fits single out (see the module docstring) and recompute."""
    wanted: dict[str, list[Adjustment]] = {}
    for v in verdicts:
        if not (v.stands_out and v.consistent):
            continue
        top = v.consistent[0]
        own = [m for m in v.misprints if m.parameter == top.parameter]
        if own:
            best = min(own, key=lambda m: m.rms[v.column])
            value, reason = float(best.candidate), "misprint"
        else:
            value, reason = top.fitted, "fit"
        adj = Adjustment(top.parameter, top.unit, top.printed, value, v.column, reason)
        wanted.setdefault(top.parameter, []).append(adj)
    adjustments, conflicts = [], []
    for parameter, adjs in wanted.items():
        values = {round(a.adjusted, 12) for a in adjs}
        if len(values) == 1:
            adjustments.append(adjs[0])
        else:
            conflicts.append(parameter)
    changes = {a.parameter: a.adjusted / paper_unit_factor(a.parameter) for a in adjustments}
    adjusted = beam.with_(**changes) if changes else beam
    before, after = model(beam), model(adjusted) if changes else model(beam)

    def rms(out: dict[str, np.ndarray]) -> dict[str, float]:
        return {c: rms_relative(np.asarray(out[c]), table.values[c]) for c in COLUMNS}

    adjustments.sort(key=lambda a: list(BEAM_FIELDS).index(a.parameter))
    return Reconciliation(adjustments, conflicts, adjusted, rms(before), rms(after))
