"""Which derived equations each optional energy term changes (for the audit and the report).

For each term of :mod:`~ftvib.derivation.terms` alone, the objects the paper's model
derives (the free-vibration equations 5a-c, the vertical frequency 7, the modal stiffness
and mass of the sine modes, the characteristic polynomial 10-11) are derived again with the
term by the same functions, and compared with the paper's by ``simplify(a - b) == 0``.
The equation audit (:mod:`~ftvib.derivation.compare_printed`) keeps comparing the printed
equations with the paper's model; this says which of them a term would change.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ftvib.derivation.cases import TERM_NAMES
from ftvib.derivation.elimination import model_characteristic_polynomial
from ftvib.derivation.modal import modal_matrices, vertical_frequency_squared
from ftvib.derivation.motion import equations_of_motion

#: The compared objects, by label (the paper's equation numbers where it has one).
LABELS = ("5a", "5b", "5c", "7", "K_n", "M_n", "11")


def _objects(terms: frozenset[str]) -> dict[str, sp.Expr | sp.Matrix]:
    eom = equations_of_motion(loaded=False, terms=terms)
    K, M = modal_matrices(terms)
    return {
        "5a": eom[0].lhs - eom[0].rhs,
        "5b": eom[1].lhs - eom[1].rhs,
        "5c": eom[2].lhs - eom[2].rhs,
        "7": vertical_frequency_squared(terms),
        "K_n": K,
        "M_n": M,
        "11": model_characteristic_polynomial(terms),
    }


def _differ(a: sp.Expr | sp.Matrix, b: sp.Expr | sp.Matrix) -> bool:
    diff = sp.Matrix(a) - sp.Matrix(b) if isinstance(a, sp.MatrixBase) else sp.Matrix([a - b])
    return any(sp.simplify(sp.expand(e)) != 0 for e in diff)


@cache
def changed_equations(term: str) -> tuple[str, ...]:
    """Return the labels of :data:`LABELS` whose derived object changes with ``term`` alone.

    Raises
    ------
    KeyError
        For a name that is not one of :data:`~ftvib.derivation.cases.TERM_NAMES`.
    """
    if term not in TERM_NAMES:
        raise KeyError(term)
    paper, model = _objects(frozenset()), _objects(frozenset({term}))
    return tuple(label for label in LABELS if _differ(model[label], paper[label]))
