"""Claims, their outcomes and what the predicates are evaluated with (shared by the claim modules)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ftvib.audit.cases import LoadCases, TableModel
from ftvib.audit.freqstudy import FrequencyStudy
from ftvib.model.beam import Beam
from ftvib.paper.printed_table1 import PrintedTable

#: ``positions(beam, cases) -> {"w", "v", "theta"}``: load position (m) at each extreme.
PositionModel = Callable[[Beam, LoadCases], dict[str, np.ndarray]]


@dataclass(frozen=True)
class Outcome:
    """A predicate's result in one scope.

    Attributes
    ----------
    holds : bool or None
        True, False, or None when it cannot be checked.
    evidence : str
        The computed numbers behind it.
    """

    holds: bool | None
    evidence: str


@dataclass
class ClaimContext:
    """The computation the claims are checked against.

    Attributes
    ----------
    beam : Beam
        The basic beam.
    study : FrequencyStudy
        Frequencies along parameter ranges (Sec. 3.1).
    table : PrintedTable
        The printed Table 1 (its load cases are the paper's).
    model : callable or None
        Table model (:data:`ftvib.audit.cases.TableModel`) for the forced-response claims;
        None if no response computation is available (those claims cannot be checked).
    positions : callable or None
        Load position at each extreme (:data:`PositionModel`), or None.
    reconciled : Beam or None
        The beam with the inputs step 3 changed to reproduce Table 1 (None if none changed).
    """

    beam: Beam
    study: FrequencyStudy
    table: PrintedTable
    model: TableModel | None = None
    positions: PositionModel | None = None
    reconciled: Beam | None = None


@dataclass(frozen=True)
class Claim:
    """One checkable statement of the paper.

    Attributes
    ----------
    key : str
        Short identifier.
    section : str
        ``"3.1"``, ``"3.2"`` or ``"4"`` (Conclusions).
    text : str
        Quoted from the paper.
    parameter : str or None
        The input the statement is about (config name), if one.
    check : callable
        ``check(context, scope) -> Outcome``.
    kind : str
        ``"frequency"`` (scopes: parameter ranges) or ``"response"`` (scopes: load cases).
    """

    key: str
    section: str
    text: str
    parameter: str | None
    check: Callable[[ClaimContext, Any], Outcome]
    kind: str = "frequency"
