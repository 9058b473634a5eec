"""Load cases and the model interface every audit step evaluates.

A *table model* maps a beam and a set of load cases to the three midspan extremes of each
case, ``{"w": max w, "v": min v, "theta": max theta}`` (arrays over the cases, SI units), the
quantities Table 1 prints.  The audit never computes a response itself: it calls such a
model (:func:`ftvib.audit.tablemodel.response_model` for this project's closed form, or a
synthetic one in the tests).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ftvib.model.beam import Beam
from ftvib.model.units import KP
from ftvib.paper.printed_table1 import PrintedTable


@dataclass(frozen=True)
class LoadCases:
    """Load cases: arrays of the same length.

    Attributes
    ----------
    P : ndarray
        Load magnitudes in N.
    e : ndarray
        Eccentricities in m.
    speed : ndarray
        Speeds in m/s.
    """

    P: np.ndarray
    e: np.ndarray
    speed: np.ndarray

    def __len__(self) -> int:
        """Return the number of load cases."""
        return int(np.asarray(self.P).size)

    def scaled(self, **factors: float) -> LoadCases:
        """Return a copy with ``P``, ``e`` or ``speed`` multiplied by the given factors."""
        return LoadCases(
            P=self.P * factors.get("P", 1.0),
            e=self.e * factors.get("e", 1.0),
            speed=self.speed * factors.get("speed", 1.0),
        )


#: ``model(beam, cases) -> {"w": ..., "v": ..., "theta": ...}`` (arrays over the cases).
TableModel = Callable[[Beam, LoadCases], dict[str, np.ndarray]]

#: ``model(beam) -> {"w": ..., "v": ..., "theta": ...}`` for fixed load cases.
BeamModel = Callable[[Beam], dict[str, np.ndarray]]


def cases_of(table: PrintedTable) -> LoadCases:
    """Return the load cases of a printed table (``P`` converted from kp to N)."""
    return LoadCases(P=table.P_kp * KP, e=table.e.copy(), speed=table.speed.copy())


class _AtCases:
    """``beam -> model(beam, cases)``, and ``many(beams)`` if the model evaluates batches."""

    def __init__(self, model: TableModel, cases: LoadCases) -> None:
        self.model, self.cases = model, cases

    def __call__(self, beam: Beam) -> dict[str, np.ndarray]:
        return self.model(beam, self.cases)

    def many(self, beams: list[Beam]) -> list[dict[str, np.ndarray]]:
        batch = getattr(self.model, "many", None)
        if batch is None:
            return [self.model(beam, self.cases) for beam in beams]
        return list(batch(beams, self.cases))


def at_cases(model: TableModel, cases: LoadCases) -> BeamModel:
    """Fix the load cases of a table model: ``beam -> model(beam, cases)``."""
    return _AtCases(model, cases)


def evaluate_many(model: BeamModel, beams: list[Beam]) -> list[dict[str, np.ndarray]]:
    """``[model(b) for b in beams]``, in one batch when the model has a ``many`` method."""
    batch = getattr(model, "many", None)
    if batch is None:
        return [model(beam) for beam in beams]
    return list(batch(beams))
