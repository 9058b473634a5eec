"""Which inputs each printed column depends on (audit step 2).

Symbolically, from the derivation (:func:`ftvib.derivation.results.load`): a column is
built from derived expressions, and it depends on an input exactly when the input's symbol
is free in one of them, after every intermediate symbol is replaced by the expressions it
stands for:

* ``w`` (Eqs. 7, 19a): ``omega_k2`` (``omega_kn^2``), ``amp_vertical`` (``2P/(m l omega)``)
  and ``duhamel`` (``I(Omega, omega, t)``) with ``omega`` the vertical frequency.
* ``v``, ``theta`` (Eqs. 11, 5b, 19b): ``omega2_lower``, ``omega2_upper``, ``ratio_r``
  (``r = Z_n/Psi_n``), ``amp_coupled`` (``e P/(omega M_n)``) and ``duhamel`` with
  ``omega`` the coupled frequency and ``r`` the ratio.

Intermediate symbols: ``Omega`` is the load frequency, the argument of the forcing
``sin(Omega t)`` of Eq. (18) (``modal18``; found there, ``c k``); ``k = n pi / l`` the
wave number of ``sin(n pi x / l)`` (Eq. 17); ``n`` the mode number and ``t`` the time, over
which the extreme is taken during the passage ``0 <= t <= l / c``, are no inputs.

Numerically, each input is perturbed and the model's column compared (a check that the
computation does what the derivation says).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ftvib.audit.cases import LoadCases, TableModel, at_cases, evaluate_many
from ftvib.model.beam import BEAM_FIELDS, Beam
from ftvib.paper.printed_table1 import COLUMNS

#: Inputs in the order reported: the beam (config names), then the load.
INPUTS: tuple[str, ...] = (*BEAM_FIELDS, "P", "e", "speed")

#: Derived expressions each column is built from (names in ``load().expr``).
BUILDING_BLOCKS: dict[str, tuple[str, ...]] = {
    "w": ("omega_k2", "amp_vertical", "duhamel"),
    "v": ("omega2_lower", "omega2_upper", "ratio_r", "amp_coupled", "duhamel"),
    "theta": ("omega2_lower", "omega2_upper", "ratio_r", "amp_coupled", "duhamel"),
}

#: Which derived expressions the symbol ``omega`` stands for, per column.
FREQUENCY_OF: dict[str, tuple[str, ...]] = {
    "w": ("omega_k2",),
    "v": ("omega2_lower", "omega2_upper"),
    "theta": ("omega2_lower", "omega2_upper"),
}

#: Symbols that are no inputs: mode number, time, the time the load leaves the span.
NOT_INPUTS = ("n", "t", "t_e")

#: Relative change of a column above which a perturbed input counts as a dependency.
NUMERIC_THRESHOLD = 1e-7

#: Relative perturbation of each input in the numerical check (an input that is zero is
#: shifted by this much in SI units instead).
PERTURBATION = 0.1


@dataclass(frozen=True)
class Dependencies:
    """Inputs each column depends on.

    Attributes
    ----------
    symbolic : dict of str to list of str
        From the derivation: column -> inputs (config names, in :data:`INPUTS` order).
    numeric : dict of str to list of str or None
        From perturbing the model (None if not checked).
    sources : dict of str to dict of str to list of str
        Column -> input -> the derived expressions whose free symbols brought it in.
    numeric_change : dict of str to dict of str to float or None
        Column -> input -> largest relative change of the column under the perturbation.
    """

    symbolic: dict[str, list[str]]
    numeric: dict[str, list[str]] | None
    sources: dict[str, dict[str, list[str]]]
    numeric_change: dict[str, dict[str, float]] | None

    @property
    def agree(self) -> bool | None:
        """Whether the numerical check confirms the symbolic lists (None if not checked)."""
        return None if self.numeric is None else self.numeric == self.symbolic


def _names() -> dict[str, str]:
    """Return the map: derivation symbol name -> input name."""
    from ftvib.derivation.symbols import BEAM_NAMES, BEAM_SYMBOLS, P, c, e

    out = {str(s): name for s, name in zip(BEAM_SYMBOLS, BEAM_NAMES, strict=True)}
    out.update({str(P): "P", str(e): "e", str(c): "speed"})
    return out


def _load_frequency_symbols(expr: dict) -> set[str]:
    """Free symbols of ``Omega``: the argument of ``sin(Omega t)`` in Eq. (18a), over ``t``."""
    import sympy as sp

    from ftvib.derivation.symbols import t

    rhs = expr["modal18"][0].rhs
    args = [a.args[0] for a in rhs.atoms(sp.sin)]
    if len(args) != 1:
        raise RuntimeError("Eq. (18a) should have exactly one forcing sin(Omega t)")
    return {str(s) for s in sp.simplify(args[0] / t).free_symbols}


def symbolic_dependencies() -> tuple[dict[str, list[str]], dict[str, dict[str, list[str]]]]:
    """Return the inputs of each column from the free symbols of the derived expressions.

    Returns
    -------
    (dict, dict)
        Column -> inputs (in :data:`INPUTS` order), and column -> input -> the derived
        expressions that brought the input in.  Imports SymPy (reads the derivation cache).
    """
    from ftvib.derivation.results import load

    expr = load().expr
    names = _names()
    free = {name: {str(s) for s in expr[name].free_symbols} for name in expr_names()}
    omega_load = _load_frequency_symbols(expr)
    result: dict[str, list[str]] = {}
    sources: dict[str, dict[str, list[str]]] = {}
    for column in COLUMNS:
        meaning = {
            "omega": set().union(*(free[f] for f in FREQUENCY_OF[column])),
            "r": free["ratio_r"],
            "Omega": omega_load,
            "k": {"l"},  # k = n pi / l (Eq. 17)
        }
        found: dict[str, list[str]] = {}
        for block in BUILDING_BLOCKS[column]:
            for sym in _resolve(free[block], meaning):
                if sym in names:
                    found.setdefault(names[sym], []).append(block)
                elif sym not in NOT_INPUTS:
                    raise RuntimeError(f"{block}: symbol {sym!r} is neither an input nor known")
        result[column] = [name for name in INPUTS if name in found]
        sources[column] = {name: found[name] for name in result[column]}
    return result, sources


def expr_names() -> tuple[str, ...]:
    """Every derived expression the symbolic analysis reads."""
    return tuple(sorted({b for blocks in BUILDING_BLOCKS.values() for b in blocks}))


def _resolve(symbols: set[str], meaning: dict[str, set[str]]) -> set[str]:
    """Replace intermediate symbols by what they stand for, until none is left."""
    out: set[str] = set()
    todo = list(symbols)
    seen: set[str] = set()
    while todo:
        s = todo.pop()
        if s in seen:
            continue
        seen.add(s)
        if s in meaning:
            todo.extend(meaning[s])
        else:
            out.add(s)
    return out


def numeric_dependencies(
    model: TableModel, beam: Beam, cases: LoadCases
) -> tuple[dict[str, list[str]], dict[str, dict[str, float]]]:
    """Perturb each input by :data:`PERTURBATION` (relative) and see which columns change.

    Returns
    -------
    (dict, dict)
        Column -> inputs whose perturbation changes the column by more than
        :data:`NUMERIC_THRESHOLD` (relative to the column's largest magnitude), and column
        -> input -> that largest relative change.
    """
    factor = 1.0 + PERTURBATION
    fields = [name for name in INPUTS if name in BEAM_FIELDS]
    # a zero value (zM = 0) cannot be scaled: shift it by PERTURBATION (SI units)
    new = {
        n: getattr(beam, n) * factor if getattr(beam, n) != 0.0 else PERTURBATION for n in fields
    }
    beams = [beam.with_(**{n: new[n]}) for n in fields]
    base, *perturbed = evaluate_many(at_cases(model, cases), [beam, *beams])  # one batch
    outs = dict(zip(fields, perturbed, strict=True))
    change: dict[str, dict[str, float]] = {c: {} for c in COLUMNS}
    for name in INPUTS:
        if name in BEAM_FIELDS:
            out = outs[name]
        else:
            out = model(beam, cases.scaled(**{name: factor}))
        for column in COLUMNS:
            ref = np.max(np.abs(base[column]))
            diff = np.max(np.abs(np.asarray(out[column]) - base[column]))
            change[column][name] = float(diff / ref) if ref > 0 else float(diff > 0)
    result = {
        column: [name for name in INPUTS if change[column][name] > NUMERIC_THRESHOLD]
        for column in COLUMNS
    }
    return result, change


def dependencies(
    model: TableModel | None = None, beam: Beam | None = None, cases: LoadCases | None = None
) -> Dependencies:
    """Symbolic dependencies, confirmed numerically when a model, beam and cases are given."""
    symbolic, sources = symbolic_dependencies()
    numeric = change = None
    if model is not None and beam is not None and cases is not None:
        numeric, change = numeric_dependencies(model, beam, cases)
    return Dependencies(symbolic, numeric, sources, change)
