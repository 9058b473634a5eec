r"""Internal consistency of a printed table of midspan extremes (audit step 1).

The theory fixes how the entries of Table 1 relate: the modal amplitudes of Eqs. (19a-b)
are proportional to ``P_z`` (``w``) and to ``e P_z`` (``v`` and ``theta``), and nothing else
in the response depends on the load's magnitude or eccentricity.  So at one speed

.. math::

    w(P, e, c) = P\,u_w(c), \qquad v(P, e, c) = e P\,u_v(c), \qquad
    \vartheta(P, e, c) = e P\,u_\vartheta(c),

``w`` is independent of ``e`` and ``v``, ``theta`` are linear in ``e``.  Each printed entry
``y`` stands for a true value in ``[y - h, y + h]`` (``h`` half a unit of its last printed
digit), hence for an interval of the unknown ``u(c)``.  Two entries of one column at one
speed are *related*; the relation holds when their intervals of ``u`` overlap (interval
arithmetic, so no rounding is mistaken for an error).

When a relation fails, the entry to blame is decided by majority: an entry is blamed when it
breaks more than half of the relations it takes part in while each entry it disagrees with
breaks at most half of theirs.  A pair that fails with neither side blamed is undecidable
(e.g. a group of only two entries); both entries are listed, each with the value the other
implies.  A blamed entry's implied value is the one the remaining entries of its group
agree on (the intersection of their intervals).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import combinations

import numpy as np

from ftvib.paper.printed_table1 import COLUMNS, PrintedTable


@dataclass(frozen=True)
class Relation:
    """One checked relation between two entries of one column at one speed.

    Attributes
    ----------
    column : str
        ``"w"``, ``"v"`` or ``"theta"``.
    rows : tuple of int
        The two row indices.
    ratio : float
        The ratio the theory requires, ``y[rows[1]] / y[rows[0]]``.
    holds : bool
        Whether the two rounding intervals are compatible with the ratio.
    """

    column: str
    rows: tuple[int, int]
    ratio: float
    holds: bool


@dataclass(frozen=True)
class Violation:
    """An entry that breaks the laws, with the value the other entries imply.

    Attributes
    ----------
    row : int
        Row index in the table.
    column : str
        ``"w"``, ``"v"`` or ``"theta"``.
    printed : float
        The printed value.
    implied : float
        The value the other entries imply (centre of ``implied_range``).
    implied_range : tuple of float
        The implied interval, from the rounding of the other entries.
    decided : bool
        True if the majority rule blames this entry; False if undecidable.
    note : str
        Plain-language explanation.
    """

    row: int
    column: str
    printed: float
    implied: float
    implied_range: tuple[float, float]
    decided: bool
    note: str


@dataclass(frozen=True)
class MissingEntry:
    """An entry missing from (or illegible in) the table, and what the laws imply for it.

    Attributes
    ----------
    row : int
        Row index.
    column : str
        Column.
    implied : float or None
        The implied value (None if no printed entry of the column shares its speed).
    implied_range : tuple of float or None
        The implied interval.
    note : str
        Plain-language explanation.
    """

    row: int
    column: str
    implied: float | None
    implied_range: tuple[float, float] | None
    note: str


@dataclass(frozen=True)
class ConsistencyResult:
    """All relations checked, the entries that break them and the missing entries."""

    relations: list[Relation]
    violations: list[Violation]
    missing: list[MissingEntry] = field(default_factory=list)

    @property
    def n_failed(self) -> int:
        """Number of relations that fail."""
        return sum(not r.holds for r in self.relations)


def load_scale(table: PrintedTable, column: str) -> np.ndarray:
    """Return the factor each entry is proportional to: ``P`` for ``w``, ``e P`` for ``v``, ``theta``."""
    return table.P_kp * (1.0 if column == "w" else table.e)


def _u_interval(table: PrintedTable, column: str, i: int) -> tuple[float, float]:
    a = load_scale(table, column)[i]
    y, h = table.values[column][i], table.half_units[column][i]
    lo, hi = (y - h) / a, (y + h) / a
    return (min(lo, hi), max(lo, hi))


def _overlap(a: tuple[float, float], b: tuple[float, float]) -> bool:
    # A relative slack of 1e-12 absorbs the floating-point error of the division by a.
    slack = 1e-12 * max(abs(a[0]), abs(a[1]), abs(b[0]), abs(b[1]))
    return a[0] <= b[1] + slack and b[0] <= a[1] + slack


def _groups(table: PrintedTable, column: str) -> list[list[int]]:
    """Row indices of the printed entries of ``column``, grouped by speed."""
    present = table.present(column)
    out: dict[float, list[int]] = {}
    for i in range(len(table)):
        if present[i]:
            out.setdefault(float(table.speed[i]), []).append(i)
    return [rows for rows in out.values() if len(rows) > 1]


def _transposition_hint(printed: float, lo: float, hi: float, half: float) -> str:
    """Say so if a value in ``[lo, hi]`` rounded like ``printed`` has the same digits."""
    decimals = max(0, round(-np.log10(2.0 * half)))
    step = 2.0 * half
    fmt = f"{{:.{decimals}f}}"
    target = fmt.format(abs(printed)).replace(".", "").lstrip("0")
    k0, k1 = int(np.floor(min(lo, hi) / step)), int(np.ceil(max(lo, hi) / step))
    for k in range(k0, k1 + 1):
        candidate = k * step
        if not (min(lo, hi) - half <= candidate <= max(lo, hi) + half):
            continue
        digits = fmt.format(abs(candidate)).replace(".", "").lstrip("0")
        if digits != target and sorted(digits) == sorted(target):
            return f"; the digits look transposed ({fmt.format(candidate)} printed as {fmt.format(printed)})"
    return ""


def _describe(table: PrintedTable, i: int) -> str:
    r = table.row(i)
    return f"P={r['P']:g} kp, e={r['e']:g} m, v={r['speed']:g} m/s"


def check_consistency(table: PrintedTable) -> ConsistencyResult:
    """Check every printed entry against the others under the laws of the module docstring.

    Parameters
    ----------
    table : PrintedTable
        The printed table (missing entries are skipped).

    Returns
    -------
    ConsistencyResult
        Every relation checked and every entry that breaks them (blamed or undecidable).
    """
    relations: list[Relation] = []
    violations: list[Violation] = []
    for column in COLUMNS:
        scale = load_scale(table, column)
        for rows in _groups(table, column):
            u = {i: _u_interval(table, column, i) for i in rows}
            rels = [
                Relation(column, (i, j), float(scale[j] / scale[i]), _overlap(u[i], u[j]))
                for i, j in combinations(rows, 2)
            ]
            relations.extend(rels)
            violations.extend(_blame(table, column, rows, u, rels))
    return ConsistencyResult(relations, violations, _implied_missing(table, violations))


def _implied_missing(table: PrintedTable, violations: list[Violation]) -> list[MissingEntry]:
    """Return what the printed (and not blamed) entries at the same speed imply for a missing one."""
    blamed = {(v.row, v.column) for v in violations if v.decided}
    out = []
    for column in COLUMNS:
        present = table.present(column)
        scale = load_scale(table, column)
        for i in np.flatnonzero(~present):
            others = [
                j
                for j in np.flatnonzero(present)
                if table.speed[j] == table.speed[i] and (j, column) not in blamed
            ]
            where = _describe(table, int(i))
            if not others:
                out.append(
                    MissingEntry(
                        int(i),
                        column,
                        None,
                        None,
                        f"{column} at {where}: missing, and no printed entry shares its speed",
                    )
                )
                continue
            u = [_u_interval(table, column, int(j)) for j in others]
            lo, hi = max(a for a, _ in u), min(b for _, b in u)
            ilo, ihi = sorted((float(lo * scale[i]), float(hi * scale[i])))
            note = (
                f"{column} at {where} is missing (illegible in the source); the laws and the "
                f"{len(others)} printed entr{'y' if len(others) == 1 else 'ies'} at the same "
                f"speed imply {0.5 * (ilo + ihi):.5f} (interval [{ilo:.6g}, {ihi:.6g}])"
            )
            out.append(MissingEntry(int(i), column, 0.5 * (ilo + ihi), (ilo, ihi), note))
    return out


def _blame(
    table: PrintedTable,
    column: str,
    rows: list[int],
    u: dict[int, tuple[float, float]],
    rels: list[Relation],
) -> list[Violation]:
    """Apply the majority rule to one group (one column, one speed)."""
    failed = [r for r in rels if not r.holds]
    if not failed:
        return []
    total = {i: sum(i in r.rows for r in rels) for i in rows}
    bad = {i: sum(i in r.rows for r in failed) for i in rows}
    partners = {i: [j for r in failed if i in r.rows for j in r.rows if j != i] for i in rows}
    blamed = {
        i
        for i in rows
        if 2 * bad[i] > total[i] and all(2 * bad[j] <= total[j] for j in partners[i])
    }
    scale = load_scale(table, column)
    y, half = table.values[column], table.half_units[column]
    out: list[Violation] = []
    for i in rows:
        if i in blamed:
            others = [j for j in rows if j not in blamed]
            lo = max(u[j][0] for j in others)
            hi = min(u[j][1] for j in others)
            if lo > hi:  # the others disagree among themselves too: no single implied value
                lo = hi = float("nan")
            ilo, ihi = sorted((float(lo * scale[i]), float(hi * scale[i])))
            note = (
                f"{column} at {_describe(table, i)} breaks {bad[i]} of its {total[i]} relations "
                f"(same speed, {'linear in P, independent of e' if column == 'w' else 'linear in e P'}); "
                f"the other {len(others)} entries agree on [{ilo:.6g}, {ihi:.6g}]"
            )
            note += _transposition_hint(y[i], ilo, ihi, half[i])
            out.append(Violation(i, column, float(y[i]), 0.5 * (ilo + ihi), (ilo, ihi), True, note))
        elif bad[i] and not any(j in blamed for j in partners[i]):
            j = partners[i][0]
            ilo, ihi = sorted((float(u[j][0] * scale[i]), float(u[j][1] * scale[i])))
            note = (
                f"{column} at {_describe(table, i)} and at {_describe(table, j)} disagree "
                f"(ratio {scale[i] / scale[j]:g} required); undecidable which is wrong: "
                f"no majority among the {total[i]} relation(s) of each"
            )
            out.append(
                Violation(i, column, float(y[i]), 0.5 * (ilo + ihi), (ilo, ihi), False, note)
            )
    return out


def without_blamed(table: PrintedTable, result: ConsistencyResult) -> PrintedTable:
    """Return the table with every entry the majority rule blames set to missing (NaN).

    The fits and the model variants use this table: an entry the table itself contradicts
    would otherwise pull every fit towards a transcription error.
    """
    out = table
    for v in result.violations:
        if v.decided:
            col = out.values[v.column].copy()
            col[v.row] = np.nan
            out = out.with_values(v.column, col)
    return out
