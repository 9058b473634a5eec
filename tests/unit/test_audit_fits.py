"""Unit tests of the single-input fits (:mod:`ftvib.audit.fits`, :mod:`ftvib.audit.minimise`).

Coverage: the scan and refinement find the global one of two known minima; on a synthetic
moving-force model (quasi-static deflection times the dynamic factor ``1 / (1 - alpha^2)``,
regression-free: the model is defined here) a table computed with ``m`` changed by 30 % and rounded like
Table 1 leads the fit of ``w`` to ``m`` and its true value, explained to the rounding level
and standing out; a uniformly scaled table is explained by no frequency-changing input;
inputs the synthetic ``w`` contains only as ``E Jy`` are reported as equivalent and told
apart by the other columns; a one-digit misprint of a printed input is found.  The fits run side by side
(:mod:`ftvib.audit.lockstep`) end exactly where each ends alone (tolerance zero: running the
searches side by side must not change a number of the audit) in far fewer batches of the
model than the refinements have evaluations; a search that raises is reported without
stalling the others, and so is a batch that fails.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from ftvib.audit.cases import LoadCases, at_cases, cases_of
from ftvib.audit.explain import column_verdicts, numeral, one_digit_edits
from ftvib.audit.fits import fit_columns, fit_parameter
from ftvib.audit.lockstep import Lockstep, run_in_lockstep
from ftvib.audit.minimise import scan_then_refine
from ftvib.model.beam import Beam, paper_beam
from ftvib.model.units import KP
from ftvib.paper.printed_table1 import COLUMNS, PrintedTable, load_table1


def synthetic(beam: Beam, cases: LoadCases) -> dict[str, np.ndarray]:
    """Midspan static deflection times the moving-force dynamic factor (first mode only)."""
    l = beam.span
    omega1 = (math.pi / l) ** 2 * math.sqrt(beam.E * beam.Jy / beam.m)
    alpha = math.pi * cases.speed / (l * omega1)
    w = cases.P * l**3 / (48 * beam.E * beam.Jy) / (1 - alpha**2)
    k_t = beam.G * beam.Jd + beam.E * beam.CM * (math.pi / l) ** 2
    theta = cases.e * cases.P * l / (4 * k_t)
    return {"w": w, "v": -theta * beam.zM, "theta": theta}


def rounded_table(beam: Beam) -> PrintedTable:
    t = load_table1()
    out = synthetic(beam, cases_of(t))
    for col in COLUMNS:
        step = 2.0 * t.half_units[col]
        t = t.with_values(col, np.round(out[col] / step) * step)
    return t


def test_scan_then_refine_finds_the_global_minimum() -> None:
    """The scan picks the deeper of two minima (x = 0.3, not -1.2); the refinement then
    finds it to its tolerance; a minimum at the end of the grid is flagged."""

    def f(s: float) -> float:
        return min((s - 0.3) ** 2 + 1.0, 2.0 * (s + 1.2) ** 2 + 1.5)

    grid = np.linspace(-2.0, 2.0, 17)
    x, fx, at_bound = scan_then_refine(np.array([f(s) for s in grid]), grid, f, tol=1e-8)
    assert x == pytest.approx(0.3, abs=1e-7) and fx == pytest.approx(1.0)
    assert not at_bound
    g = np.linspace(0.5, 2.0, 7)
    assert scan_then_refine(np.array([f(s) for s in g]), g, f)[2]


def test_fit_recovers_changed_mass() -> None:
    beam = paper_beam()
    true_m = 1.3 * beam.m
    table = rounded_table(beam.with_(m=true_m))
    model = at_cases(synthetic, cases_of(table))
    deps = {"w": ["span", "E", "Jy", "m"], "v": [], "theta": []}
    fits = fit_columns(model, beam, table, deps)
    best = fits[0]
    assert best.column == "w" and best.parameter == "m"
    # Fitted value in kp s^2/m^2: the true value within the rounding uncertainty (plus the
    # golden-section tolerance 1e-5 in ln m).
    assert abs(best.fitted - true_m / KP) <= best.uncertainty + 1e-4 * best.fitted
    assert best.uncertainty < 0.05 * best.fitted
    verdict = column_verdicts(fits, table, model(beam))[0]
    assert verdict.explained and verdict.stands_out
    assert verdict.consistent[0].parameter == "m"
    assert "m is the one input that explains w" in verdict.text


def test_uniform_scale_is_not_explained_by_frequency_parameter() -> None:
    beam = paper_beam()
    table = rounded_table(beam)
    table = table.with_values("w", np.round(1.3 * table.values["w"], 5))
    model = at_cases(synthetic, cases_of(table))
    fit = fit_parameter(model, beam, table, "m", ("w",))[0]
    # m changes only the dynamic factor, never a uniform 1.3: the residual stays far above
    # the rounding level (about 0.3 % for this table).
    assert fit.rms_after > 0.02 and not fit.explains
    verdict = column_verdicts([fit], table, model(beam))[0]
    assert verdict.uniform_factor == pytest.approx(1.3, rel=1e-2)
    assert "no single input explains" in verdict.text


def test_product_inputs_are_equivalent() -> None:
    beam = paper_beam()
    table = rounded_table(beam.with_(E=0.8 * beam.E))
    model = at_cases(synthetic, cases_of(table))
    fits = fit_columns(model, beam, table, {"w": ["E", "Jy"], "v": [], "theta": []})
    verdict = column_verdicts(fits, table, model(beam))[0]
    assert verdict.best.ratio == pytest.approx(0.8, rel=1e-3)
    assert verdict.equivalent == {"E": ["Jy"], "Jy": ["E"]}
    assert verdict.explained


def test_other_columns_tell_equivalent_inputs_apart() -> None:
    # The synthetic v and theta contain E (through E CM) but not Jy: a table with Jy
    # changed is explained in w by E and Jy alike, but E spoils v and theta.
    beam = paper_beam()
    table = rounded_table(beam.with_(Jy=0.8 * beam.Jy))
    model = at_cases(synthetic, cases_of(table))
    fits = fit_columns(model, beam, table, {"w": ["E", "Jy"], "v": [], "theta": []})
    verdict = column_verdicts(fits, table, model(beam), model, beam)[0]
    assert {f.parameter for f in verdict.explaining} == {"E", "Jy"}
    assert [f.parameter for f in verdict.consistent] == ["Jy"]
    assert verdict.stands_out
    assert "E at that value spoils the other columns" in verdict.text


def test_misprint_candidate_found() -> None:
    # Jy printed 0.277, table computed with 0.227 (one digit replaced).
    beam = paper_beam()
    table = rounded_table(beam.with_(Jy=0.227))
    model = at_cases(synthetic, cases_of(table))
    fits = fit_columns(model, beam, table, {"w": ["Jy"], "v": [], "theta": []})
    verdict = column_verdicts(fits, table, model(beam), model, beam)[0]
    assert [(m.printed, m.candidate) for m in verdict.misprints] == [("0.277", "0.227")]


def test_one_digit_edits() -> None:
    assert numeral(6e-05) == "0.00006" and numeral(1476.6) == "1476.6" and numeral(50.0) == "50"
    edits = one_digit_edits("0.277")
    assert "0.227" in edits and "0.727" in edits and "0.772" not in edits
    assert "2.077" not in edits  # swapping across the decimal point is not a digit swap
    assert all(len(e) == 5 for e in edits)


class Counting:
    """The synthetic table model, counting single evaluations and batches."""

    def __init__(self) -> None:
        self.singles = 0
        self.batches = 0

    def __call__(self, beam: Beam, cases: LoadCases) -> dict[str, np.ndarray]:
        self.singles += 1
        return synthetic(beam, cases)

    def many(self, beams: list[Beam], cases: LoadCases) -> list[dict[str, np.ndarray]]:
        self.batches += 1
        return [synthetic(b, cases) for b in beams]


DEPENDENCIES = {"w": ["m", "E", "Jy", "span"], "v": ["zM", "Jd", "CM"], "theta": ["Jd", "G"]}


def test_fits_side_by_side_equal_the_fits_alone_exactly() -> None:
    beam = paper_beam()
    table = rounded_table(beam.with_(m=beam.m * 1.3, Jd=beam.Jd * 0.8))
    together = Counting()
    fits = fit_columns(at_cases(together, cases_of(table)), beam, table, DEPENDENCIES)
    alone = Counting()
    model = at_cases(alone, cases_of(table))
    expected = [
        fit_parameter(model, beam, table, p, (c,))[0] for c in COLUMNS for p in DEPENDENCIES[c]
    ]
    key = lambda f: (f.column, f.parameter)  # noqa: E731
    assert sorted(fits, key=key) == sorted(expected, key=key)
    # Alone, every evaluation off the grid is one call; side by side, the refinements' are
    # gathered: one batch for the grid, then far fewer batches than evaluations.
    assert together.singles == 0
    assert 1 < together.batches < alone.singles / 4


def test_a_failing_search_is_raised_and_does_not_stall_the_others() -> None:
    done: list[int] = []

    def evaluate(keys: list[int]) -> None:
        done.extend(keys)

    lockstep = Lockstep(evaluate, 3)

    def search(i: int) -> int:
        for step in range(3):
            lockstep.need([10 * i + step])
            if i == 1 and step == 1:
                raise ValueError("search 1")
        return i

    with pytest.raises(ValueError, match="search 1"):
        run_in_lockstep([lambda i=i: search(i) for i in range(3)], lockstep)
    assert sorted(done) == [0, 1, 2, 10, 11, 20, 21, 22]


def test_a_failing_batch_is_raised() -> None:
    def evaluate(keys: list[int]) -> None:
        raise FloatingPointError("batch")

    lockstep = Lockstep(evaluate, 2)
    with pytest.raises(FloatingPointError, match="batch"):
        run_in_lockstep([lambda: lockstep.need([1]), lambda: lockstep.need([2])], lockstep)
