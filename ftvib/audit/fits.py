r"""Single-input least-squares fits of the printed columns (audit step 3).

For each column ``y`` (``w``, ``v``, ``theta``) and each beam input ``p`` it depends on, the
one value of ``p`` (all other inputs at their defaults) that minimises the relative
residual

.. math::

    S(p) = \sum_i \left(\frac{f_i(p) - y_i}{y_i}\right)^2

over the printed entries is found by a grid scan in ``ln p`` over ``[p_0/F, p_0 F]``
(:data:`FIT_FACTOR`) refined by SciPy's bounded Brent method (:mod:`ftvib.audit.minimise`).
Relative residuals weigh the light and the heavy load alike.

Uncertainty from the rounding of the printed digits: each ``y_i`` is known to ``+-h_i``
(half a unit of its last digit).  Linearising the normal equation
``sum_i w_i J_i (f_i - y_i) = 0`` (``J_i = df_i/d ln p``, ``w_i = 1/y_i^2``) gives
``d ln p / d y_i = w_i J_i / sum_j w_j J_j^2``; the reported uncertainty is the worst case
``p sum_i |d ln p / d y_i| h_i`` (every entry at the end of its rounding interval).

A fit *explains* a column when its rms relative residual is at most
:data:`EXPLAIN_FACTOR` times the rounding level of the column (the rms of
``h_i / (sqrt 3 |y_i|)``, what rounding alone leaves for an exact model), and the minimum
lies inside the searched range.  What the fits of a column say together (which input, if
any, explains it) is :mod:`ftvib.audit.explain`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import partial

import numpy as np

from ftvib.audit.cases import BeamModel, evaluate_many
from ftvib.audit.lockstep import Lockstep, run_in_lockstep
from ftvib.audit.minimise import scan_then_refine
from ftvib.model.beam import ASSUMED_FIELDS, BEAM_FIELDS, Beam
from ftvib.model.errors import InputError
from ftvib.model.units import SI_UNITS, registry
from ftvib.paper.printed_table1 import COLUMNS, PrintedTable

#: The searched range is ``[p0 / FIT_FACTOR, p0 * FIT_FACTOR]`` (wide enough for a unit slip
#: of ``g = 9.81``).
FIT_FACTOR = 10.0

#: Grid points of the scan in ``ln p`` (step ``2 ln(FIT_FACTOR) / (GRID - 1)``).
GRID = 33

#: Tolerance of the refinement in ``ln p``.
LOG_TOL = 1e-5

#: Relative step in ``ln p`` of the finite-difference Jacobian.
JACOBIAN_STEP = 1e-4

#: A fit explains a column when its rms residual is at most this times the rounding level.
EXPLAIN_FACTOR = 2.0


@dataclass(frozen=True)
class Fit:
    """One single-input fit of one column.

    Values of the parameter are in the paper's units (:data:`ftvib.model.beam.BEAM_FIELDS`).

    Attributes
    ----------
    column, parameter : str
        The column fitted and the input varied (config name).
    unit : str
        Unit of ``printed``, ``fitted`` and ``uncertainty``.
    assumed : bool
        True if the default is an assumption (E, G: not printed by the paper).
    printed : float
        The printed (or assumed) value.
    fitted : float
        The least-squares value.
    uncertainty : float
        Worst-case effect of the rounding of the printed digits on ``fitted``.
    rms_before, rms_after : float
        Rms relative residual at ``printed`` and at ``fitted``.
    at_bound : bool
        The minimum lies at an end of the searched range.
    explains : bool
        The fit leaves residuals at the rounding level (see module docstring).
    rms_all : dict of str to float
        Rms relative residual of every column at the fitted value (the side effects of the
        change on the other columns).
    """

    column: str
    parameter: str
    unit: str
    assumed: bool
    printed: float
    fitted: float
    uncertainty: float
    rms_before: float
    rms_after: float
    at_bound: bool
    explains: bool
    rms_all: dict[str, float] = field(default_factory=dict)

    @property
    def ratio(self) -> float:
        """``fitted / printed``."""
        return self.fitted / self.printed if self.printed != 0 else math.nan


def paper_unit_factor(name: str) -> float:
    """Factor converting the SI value of beam field ``name`` to the paper's unit."""
    kind, unit, _ = BEAM_FIELDS[name]
    return float(registry().Quantity(1.0, SI_UNITS[kind]).to(unit).magnitude)


def rms_relative(f: np.ndarray, y: np.ndarray) -> float:
    """Rms of ``(f - y) / y`` over the finite, nonzero entries of ``y``."""
    mask = np.isfinite(y) & (y != 0)
    return float(np.sqrt(np.mean(((f[mask] - y[mask]) / y[mask]) ** 2)))


def rounding_level(table: PrintedTable, column: str) -> float:
    """Rms relative residual that the rounding alone leaves: rms of ``h / (sqrt(3) |y|)``."""
    y, h = table.values[column], table.half_units[column]
    mask = np.isfinite(y) & (y != 0)
    return float(np.sqrt(np.mean((h[mask] / (math.sqrt(3.0) * np.abs(y[mask]))) ** 2)))


class _Evaluator:
    """Model evaluations of ``beam`` with one parameter changed, memoised by ``ln p``."""

    def __init__(self, model: BeamModel, beam: Beam, parameter: str) -> None:
        self.model, self.beam, self.parameter = model, beam, parameter
        self.p0 = getattr(beam, parameter)
        self.cache: dict[float, dict[str, np.ndarray] | None] = {}
        #: Set while the fits run side by side: missing values are asked of it (in batches).
        self.lockstep: Lockstep | None = None

    def need(self, log_ratios: list[float]) -> None:
        """Have the values at ``log_ratios`` computed, in a batch with the other fits' if in lockstep."""
        if self.lockstep is not None:
            self.lockstep.need([(self, s) for s in log_ratios if s not in self.cache])

    def __call__(self, log_ratio: float) -> dict[str, np.ndarray] | None:
        if log_ratio not in self.cache:
            self.need([log_ratio])
        if log_ratio not in self.cache:  # not in lockstep, or its batch failed
            try:
                beam = self.beam.with_(**{self.parameter: self.p0 * math.exp(log_ratio)})
                out = {k: np.asarray(v, dtype=float) for k, v in self.model(beam).items()}
            except (InputError, FloatingPointError, ZeroDivisionError):
                out = None
            self.cache[log_ratio] = out
        return self.cache[log_ratio]

    def beam_at(self, log_ratio: float) -> Beam | None:
        """Return the beam at ``ln(p / p0) = log_ratio`` (None if it is not a valid beam)."""
        try:
            return self.beam.with_(**{self.parameter: self.p0 * math.exp(log_ratio)})
        except InputError:
            return None


def prefetch(evaluators: list[_Evaluator], log_ratios: np.ndarray) -> None:
    """Evaluate every evaluator at every ``log_ratios`` in one batch of the model.

    The values are those of the evaluators' own calls (the batch evaluates each beam with the
    same arithmetic); if the batch fails, each evaluator evaluates its beams itself.
    """
    prefetch_pairs([(ev, float(s)) for ev in evaluators for s in log_ratios])


def prefetch_pairs(pairs: list[tuple[_Evaluator, float]]) -> None:
    """:func:`prefetch` of ``(evaluator, log_ratio)`` pairs (evaluators of one model)."""
    beams = [(ev, s, ev.beam_at(s)) for ev, s in pairs if s not in ev.cache]
    valid = [(ev, s, b) for ev, s, b in beams if b is not None]
    if not valid:
        return
    try:
        outs = evaluate_many(valid[0][0].model, [b for _, _, b in valid])
    except (InputError, FloatingPointError, ZeroDivisionError):
        return  # evaluated one by one when needed
    for (ev, s, _), out in zip(valid, outs, strict=True):
        ev.cache[s] = {k: np.asarray(v, dtype=float) for k, v in out.items()}


def fit_parameter(
    model: BeamModel,
    beam: Beam,
    table: PrintedTable,
    parameter: str,
    columns: tuple[str, ...] = COLUMNS,
    evaluator: _Evaluator | None = None,
) -> list[Fit]:
    """Fit one beam input to each of ``columns`` (one evaluation grid shared by all).

    Parameters
    ----------
    model : callable
        ``model(beam) -> {"w", "v", "theta"}`` at the table's load cases (SI units).
    beam : Beam
        The defaults.
    table : PrintedTable
        The printed values.
    parameter : str
        Beam field to vary.
    columns : tuple of str
        Columns to fit.
    evaluator : optional
        The memoised evaluations of ``model`` for ``parameter`` (e.g. prefetched).

    Returns
    -------
    list of Fit
    """
    ev = _Evaluator(model, beam, parameter) if evaluator is None else evaluator
    grid = log_grid()
    factor = paper_unit_factor(parameter)
    fits = []
    for column in columns:
        y = table.values[column]

        def objective(s: float, column: str = column, y: np.ndarray = y) -> float:
            out = ev(s)
            return float("nan") if out is None else rms_relative(out[column], y) ** 2

        sampled = np.array([objective(s) for s in grid])
        s_best, s_value, at_bound = scan_then_refine(sampled, grid, objective, tol=LOG_TOL)
        p_fit = ev.p0 * math.exp(s_best)
        unc = _uncertainty(ev, s_best, column, table) * p_fit
        at_fit = ev(s_best)
        rms_all = {
            c: rms_relative(at_fit[c], table.values[c]) if at_fit is not None else float("nan")
            for c in COLUMNS
        }
        fits.append(
            Fit(
                column=column,
                parameter=parameter,
                unit=BEAM_FIELDS[parameter][1],
                assumed=parameter in ASSUMED_FIELDS,
                printed=ev.p0 * factor,
                fitted=p_fit * factor,
                uncertainty=unc * factor,
                rms_before=math.sqrt(objective(0.0)),
                rms_after=math.sqrt(s_value),
                at_bound=at_bound,
                explains=(not at_bound)
                and math.sqrt(s_value) <= EXPLAIN_FACTOR * rounding_level(table, column),
                rms_all=rms_all,
            )
        )
    return fits


def log_grid() -> np.ndarray:
    """Return the scanned values of ``ln(p / p0)``."""
    return np.linspace(-math.log(FIT_FACTOR), math.log(FIT_FACTOR), GRID)


def _uncertainty(ev: _Evaluator, s: float, column: str, table: PrintedTable) -> float:
    """Worst-case ``|d ln p|`` from +-half a unit in every printed entry (linearised)."""
    ev.need([s + JACOBIAN_STEP, s - JACOBIAN_STEP])
    up, down = ev(s + JACOBIAN_STEP), ev(s - JACOBIAN_STEP)
    if up is None or down is None:
        return float("nan")
    J = (up[column] - down[column]) / (2.0 * JACOBIAN_STEP)
    y, h = table.values[column], table.half_units[column]
    mask = np.isfinite(y) & (y != 0)
    w = 1.0 / y[mask] ** 2
    denom = float(np.sum(w * J[mask] ** 2))
    if denom == 0.0:
        return float("inf")
    return float(np.sum(np.abs(w * J[mask]) * h[mask]) / denom)


def fit_columns(
    model: BeamModel,
    beam: Beam,
    table: PrintedTable,
    dependencies: dict[str, list[str]],
) -> list[Fit]:
    """Every single-input fit: each column against each beam input it depends on.

    Inputs whose default is zero (a zero ``zM``) are not fitted: the search is in ``ln p``.

    Returns
    -------
    list of Fit
        Grouped by column (in table order), each group ranked by residual after the fit.
    """
    # A parameter whose default is zero (zM = 0) has no scale to fit in ln p.
    parameters = [
        p
        for p in BEAM_FIELDS
        if any(p in dependencies[c] for c in COLUMNS) and getattr(beam, p) != 0.0
    ]
    evaluators = [_Evaluator(model, beam, p) for p in parameters]
    prefetch(evaluators, np.append(log_grid(), 0.0))  # every grid scan in one batch
    # Each fit's refinement is sequential; the fits run side by side, so that the beams
    # their refinements ask for at the same step are evaluated in one batch.
    searches = [
        partial(fit_parameter, model, beam, table, parameter, (column,), ev)
        for parameter, ev in zip(parameters, evaluators, strict=True)
        for column in COLUMNS
        if parameter in dependencies[column]
    ]
    lockstep = Lockstep(prefetch_pairs, len(searches))
    for ev in evaluators:
        ev.lockstep = lockstep
    try:
        fits = [f for one in run_in_lockstep(searches, lockstep) for f in one]
    finally:
        for ev in evaluators:
            ev.lockstep = None
    return rank(fits)


def rank(fits: list[Fit]) -> list[Fit]:
    """Fits grouped by column (table order), each group by residual after the fit."""
    return sorted(fits, key=lambda f: (COLUMNS.index(f.column), f.rms_after))
