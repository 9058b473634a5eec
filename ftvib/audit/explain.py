"""What the single-input fits say about each column (audit step 3, continued).

For one column, the fits (:mod:`ftvib.audit.fits`) are ranked by residual.  A fit that
*explains* the column is then checked against the other two columns: changing an input
changes every column that depends on it, so an input is a *consistent* explanation only
if, at its fitted value, no other column gets worse by more than that column's rounding
level.  Inputs that enter the column only together (``w`` contains ``E`` and ``Jy`` only as
``E Jy``) are *equivalent*: the column cannot tell them apart, the other columns may.

For a printed input that stands out as the one consistent explanation of a column, every
numeral one digit away from the printed one (one digit replaced, or two adjacent digits swapped) that lies within the fitted
value's uncertainty is evaluated: a misprint candidate that explains the column is the
simplest explanation there is.

A uniform factor on the whole column (what a mistaken unit of ``P`` or of a displacement
would give) is reported for comparison: an input that changes frequencies also changes
the dynamic amplification, so it reproduces a uniform factor only approximately.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from decimal import Decimal

import numpy as np

from ftvib.audit.cases import BeamModel
from ftvib.audit.fits import EXPLAIN_FACTOR, Fit, paper_unit_factor, rms_relative, rounding_level
from ftvib.model.beam import Beam
from ftvib.paper.printed_table1 import COLUMNS, PrintedTable

#: A best explanation stands out when the next non-equivalent fit's residual is at least
#: this times larger.
STANDOUT_RATIO = 2.0


@dataclass(frozen=True)
class Misprint:
    """A numeral one digit away from the printed one that explains a column.

    Attributes
    ----------
    parameter : str
        The input.
    printed, candidate : str
        The printed numeral and the candidate.
    rms : dict of str to float
        Rms relative residual of each column with the candidate.
    """

    parameter: str
    printed: str
    candidate: str
    rms: dict[str, float]


@dataclass(frozen=True)
class ColumnVerdict:
    """What the fits say about one column.

    Attributes
    ----------
    column : str
        The column.
    rounding_level : float
        Rms relative residual rounding alone would leave.
    best : Fit or None
        The fit with the smallest residual.
    explaining : list of Fit
        Fits that explain the column, by residual.
    consistent : list of Fit
        Those of ``explaining`` that leave every other column within its rounding level of
        its residual at the defaults.
    equivalent : dict of str to list of str
        Parameter -> the parameters its fit is indistinguishable from in this column.
    stands_out : bool
        One consistent explanation (with its equivalents) and every other fit's residual
        :data:`STANDOUT_RATIO` times larger.
    misprints : list of Misprint
        One-digit misprint candidates of the standing-out input that explain the column.
    uniform_factor, uniform_rms : float
        The uniform scale of the computed column that best fits the printed one, and the
        residual it leaves.
    text : str
        Plain-language verdict.
    """

    column: str
    rounding_level: float
    best: Fit | None
    explaining: list[Fit]
    consistent: list[Fit]
    equivalent: dict[str, list[str]]
    stands_out: bool
    misprints: list[Misprint]
    uniform_factor: float
    uniform_rms: float
    text: str

    @property
    def explained(self) -> bool:
        """Whether some single input explains the column."""
        return bool(self.explaining)


def uniform_factor(f: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """Return the scale ``s`` minimising the relative residual of ``s f``, and that residual."""
    mask = np.isfinite(y) & (y != 0)
    q = f[mask] / y[mask]
    denom = float(np.sum(q**2))
    if denom == 0.0:  # the computed column is zero where the table is not
        return math.nan, rms_relative(f, y)
    s = float(np.sum(q) / denom)
    return s, rms_relative(s * f, y)


def numeral(value: float) -> str:
    """Return the shortest decimal numeral of ``value`` without exponent (``6e-05`` -> ``0.00006``)."""
    return format(Decimal(repr(float(value))).normalize(), "f")


def one_digit_edits(text: str) -> list[str]:
    """Numerals one digit away: one digit replaced, or two adjacent digits swapped."""
    out = set()
    for i, ch in enumerate(text):
        if not ch.isdigit():
            continue
        for d in "0123456789":
            if d != ch:
                out.add(text[:i] + d + text[i + 1 :])
        if i + 1 < len(text) and text[i + 1].isdigit() and text[i + 1] != ch:
            out.add(text[:i] + text[i + 1] + ch + text[i + 2 :])
    valid = [t for t in out if not (len(t) > 1 and t[0] == "0" and t[1] != ".")]
    return sorted(t for t in valid if float(t) > 0)


def _equivalent(a: Fit, b: Fit) -> bool:
    if not (math.isfinite(a.ratio) and math.isfinite(b.ratio)) or a.ratio <= 0 or b.ratio <= 0:
        return False
    return math.isclose(a.rms_after, b.rms_after, rel_tol=1e-3, abs_tol=1e-9) and math.isclose(
        abs(math.log(a.ratio)), abs(math.log(b.ratio)), rel_tol=1e-3
    )


def misprint_candidates(
    fit: Fit, model: BeamModel, beam: Beam, table: PrintedTable
) -> list[Misprint]:
    """One-digit edits of the printed value within the fit's uncertainty that explain it."""
    if fit.assumed or not math.isfinite(fit.uncertainty):
        return []
    printed = numeral(fit.printed)
    half_width = max(fit.uncertainty, 1e-4 * abs(fit.fitted))
    factor = paper_unit_factor(fit.parameter)
    level = EXPLAIN_FACTOR * rounding_level(table, fit.column)
    out = []
    for cand in one_digit_edits(printed):
        if abs(float(cand) - fit.fitted) > half_width:
            continue
        values = model(beam.with_(**{fit.parameter: float(cand) / factor}))
        rms = {c: rms_relative(np.asarray(values[c]), table.values[c]) for c in COLUMNS}
        if rms[fit.column] <= level:
            out.append(Misprint(fit.parameter, printed, cand, rms))
    return out


def column_verdicts(
    fits: list[Fit],
    table: PrintedTable,
    baseline: dict[str, np.ndarray],
    model: BeamModel | None = None,
    beam: Beam | None = None,
) -> list[ColumnVerdict]:
    """One :class:`ColumnVerdict` per column (misprints only if ``model`` and ``beam``)."""
    basic = {c: rms_relative(np.asarray(baseline[c]), table.values[c]) for c in COLUMNS}
    level = {c: rounding_level(table, c) for c in COLUMNS}
    out = []
    for column in COLUMNS:
        group = sorted((f for f in fits if f.column == column), key=lambda f: f.rms_after)
        s, s_rms = uniform_factor(np.asarray(baseline[column]), table.values[column])
        explaining = [f for f in group if f.explains]
        consistent = [
            f
            for f in explaining
            if all(
                not math.isfinite(f.rms_all.get(c, math.nan)) or f.rms_all[c] <= basic[c] + level[c]
                for c in COLUMNS
                if c != column
            )
        ]
        equivalent = {
            f.parameter: [g.parameter for g in group if g is not f and _equivalent(f, g)]
            for f in group
        }
        stands_out = False
        if consistent:
            top = consistent[0]
            rivals = [
                g
                for g in group
                if g is not top
                and g.parameter not in equivalent[top.parameter]
                and (g in consistent or not g.explains)
            ]
            stands_out = all(g.rms_after >= STANDOUT_RATIO * top.rms_after for g in rivals)
        misprints = []
        if model is not None and beam is not None and stands_out:
            misprints = misprint_candidates(consistent[0], model, beam, table)
        verdict = ColumnVerdict(
            column, level[column], group[0] if group else None, explaining, consistent,
            equivalent, stands_out, misprints, s, s_rms, "",
        )  # fmt: skip
        out.append(_with_text(verdict, basic))
    return out


def _move(f: Fit) -> str:
    return (
        f"{f.parameter} = {f.fitted:.4g} +- {f.uncertainty:.2g} {f.unit} "
        f"({'assumed' if f.assumed else 'printed'} {f.printed:.4g}, x{f.ratio:.4f})"
    )


def _with_text(v: ColumnVerdict, basic: dict[str, float]) -> ColumnVerdict:
    from dataclasses import replace

    c = v.column
    uniform = f"A uniform factor {v.uniform_factor:.3f} on the computed column would leave {v.uniform_rms:.2%}."
    if v.best is None:
        return replace(v, text=f"{c}: no fits.")
    if not v.explaining:
        text = (
            f"{c}: no single input explains the column (rms {v.best.rms_before:.2%} at the "
            f"defaults, rounding level {v.rounding_level:.2%}); the best, {_move(v.best)}, "
            f"leaves {v.best.rms_after:.2%}. {uniform}"
        )
        return replace(v, text=text)
    parts = [
        f"{c}: {len(v.explaining)} single input(s) explain the column to the rounding level "
        f"({v.rounding_level:.2%}; {v.best.rms_before:.2%} at the defaults): "
        + "; ".join(f"{_move(f)} leaves {f.rms_after:.2%}" for f in v.explaining)
        + "."
    ]
    pairs = sorted(
        {
            tuple(sorted((f.parameter, g)))
            for f in v.explaining
            for g in v.equivalent.get(f.parameter, [])
        }
    )
    if pairs:
        parts.append(
            "Indistinguishable in this column (they enter it only together): "
            + ", ".join(f"{a} and {b}" for a, b in pairs)
            + "."
        )
    inconsistent = [f for f in v.explaining if f not in v.consistent]
    for f in inconsistent:
        worse = ", ".join(
            f"{o} {basic[o]:.2%} -> {f.rms_all[o]:.2%}"
            for o in COLUMNS
            if o != c and f.rms_all.get(o, 0) > basic[o]
        )
        parts.append(f"{f.parameter} at that value spoils the other columns ({worse}).")
    if v.consistent and v.stands_out:
        top = v.consistent[0]
        parts.append(
            f"{top.parameter} is the one input that explains {c} and leaves the other columns "
            f"as they are."
        )
    elif v.consistent:
        parts.append(
            "Consistent with the other columns: "
            + ", ".join(f.parameter for f in v.consistent)
            + " (no single one stands out)."
        )
    else:
        parts.append("None of them is consistent with the other columns.")
    for m in v.misprints:
        parts.append(
            f"{m.parameter} = {m.candidate} (one digit from the printed {m.printed}) gives "
            + ", ".join(f"{o} {m.rms[o]:.2%}" for o in COLUMNS)
            + ": a possible misprint."
        )
    parts.append(uniform)
    return replace(v, text=" ".join(parts))
