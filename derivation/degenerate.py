r"""Degenerate sections: the reduced free-vibration problems for ``z_M``, ``C_M`` or ``J_d`` = 0.

Each zero is substituted into the energy (:mod:`~ftvib.derivation.energy`) and everything
is derived again by the code paths of the paper's model: the equations of motion (5) by
:func:`~ftvib.derivation.motion.equations_of_motion`, the elimination of ``v`` (8) and the
equation in ``thetabar`` (9) by :mod:`~ftvib.derivation.elimination`, and the end conditions
from the boundary terms (:mod:`~ftvib.derivation.boundary_terms`).  With ``s = rho^2``:

* ``C_M = 0`` (``z_M != 0``): Eq. (8) becomes ``vbar = (G J_d thetabar'' + Theta_M omega^2
  thetabar) / (m z_M omega^2)`` and Eq. (9) loses its eighth derivative (``alpha = -E^2 J_z
  C_M``): a sixth-order equation, a cubic in ``s``.  The bimoment about S is then ``z_M``
  times the lateral moment, so a fork gives three independent conditions per end
  (``v = theta = 0``, ``M_z = 0``) instead of the four of Eq. (12).
* ``J_d = 0`` (``C_M, z_M != 0``): the order stays eight (``beta = delta = 0``, a
  biquadratic in ``s``); the paper's problem with ``J_d = 0``.
* ``z_M = 0``: Eqs. (5b) and (5c) decouple (Eq. 8 does not exist): lateral bending
  ``E J_z vbar'''' - m omega^2 vbar = 0`` and torsion ``E C_M thetabar'''' - G J_d
  thetabar'' - Theta_M omega^2 thetabar = 0``, each of order four with its own two
  conditions per end; with ``C_M = 0`` as well the torsion is of order two (``G J_d
  thetabar'' + Theta_M omega^2 thetabar = 0``, Saint-Venant torsion) and ``theta = 0`` is its
  only fork condition (the bimoment vanishes identically).
* ``C_M = J_d = 0`` is not admissible, whatever ``z_M``: ``U`` then depends on ``theta``
  only through ``u = v + z_M theta``, so ``v = -z_M theta`` (a rotation about the shear
  centre) has no strain energy for any ``theta(x)``: a mechanism with zero frequencies.

Which zero set has which problems is the plain table of :mod:`~ftvib.derivation.cases`.
The count of independent end conditions must equal half the order of the reduced equation
(:func:`reduced_problem` checks it): a condition is independent when its operator,
reduced modulo the characteristic polynomial (the equation itself), is not a combination of
the others (Timoshenko & Gere 1961, *Theory of elastic stability*, Ch. 5; Vlasov 1961,
*Thin-walled elastic beams*; Pilkey 2002, *Analysis and design of elastic beams*).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from types import MappingProxyType

import sympy as sp

from ftvib.derivation import boundary_terms, elimination
from ftvib.derivation.cases import CASES, REDUCED, admissible
from ftvib.derivation.symbols import CM, Jd, l, rho, thb, theta, v, vb, x, zM

#: The section parameters that may be zero, by the name of the Beam field.
ZERO_PARAMETERS: Mapping[str, sp.Symbol] = MappingProxyType({"CM": CM, "Jd": Jd, "zM": zM})

__all__ = ["CASES", "REDUCED", "ZERO_PARAMETERS", "ReducedProblem", "admissible"]


@dataclass(frozen=True)
class ReducedProblem:
    """A reduced free-vibration problem of a degenerate section (fork supports).

    Attributes
    ----------
    name : str
        Key of :data:`REDUCED` (or ``paper``).
    zero : frozenset of sympy.Symbol
        The parameters set to zero in the energy.
    unknown : sympy.Expr
        The shape function solved for, ``thetabar`` or ``vbar``.
    equation : sympy.Expr
        The reduced equation in ``unknown`` (= 0).
    order : int
        Its order in ``x`` (the degree of the characteristic polynomial in ``rho``).
    charpoly : tuple of sympy.Expr
        Its characteristic polynomial's coefficients in ``s = rho^2``, highest power first
        (``order / 2 + 1`` of them).
    conditions : tuple of sympy.Expr
        The independent conditions of one end (each = 0) in ``unknown``; as many as
        ``order / 2``.
    operators : tuple of sympy.Expr
        The conditions applied to ``exp(rho x)``, divided by ``exp(rho x)``.
    shape : tuple of sympy.Expr
        ``(thetabar, vbar)`` of the solution ``unknown = exp(rho x)``, divided by it.
    """

    name: str
    zero: frozenset[sp.Symbol]
    unknown: sp.Expr
    equation: sp.Expr
    order: int
    charpoly: tuple[sp.Expr, ...]
    conditions: tuple[sp.Expr, ...]
    operators: tuple[sp.Expr, ...]
    shape: tuple[sp.Expr, sp.Expr]

    def columns(self) -> sp.Matrix:
        """Return the boundary-matrix column of one root ``rho`` and the shape, stacked.

        The ``order`` rows at ``x = 0`` then at ``x = l`` in the basis ``exp(rho x)``, the
        same in the basis ``exp(rho (x - l))`` (as :func:`ftvib.derivation.boundary.scaled_columns`),
        then :attr:`shape`.
        """
        ops = self.operators
        left = [*ops, *(op * sp.exp(rho * l) for op in ops)]
        right = [*(op * sp.exp(-rho * l) for op in ops), *ops]
        return sp.Matrix([*left, *right, *self.shape])


def _symbols(zero: frozenset[str]) -> frozenset[sp.Symbol]:
    return frozenset(ZERO_PARAMETERS[name] for name in zero)


def _on_exponential(expr: sp.Expr, unknown: sp.Expr) -> sp.Expr:
    """Apply the linear operator ``expr`` (in ``unknown``) to ``exp(rho x)``, divided by it."""
    subs = {
        d: rho ** sum(n for var, n in d.variable_count if var == x)
        for d in expr.atoms(sp.Derivative)
        if d.expr == unknown
    }
    return sp.expand(expr.xreplace(subs).xreplace({unknown: sp.Integer(1)}))


def _shape_conditions(kind: str, zero: frozenset[sp.Symbol]) -> list[sp.Expr]:
    """Return the end conditions of the lateral and torsional pairs, on the shape functions."""
    conds = boundary_terms.end_conditions(kind, zero)[2:]  # w's pairs are Eq. (7)'s
    return [c.subs({v: vb, theta: thb}) for c in conds]


def _independent(ops: list[sp.Expr], poly: sp.Poly) -> list[int]:
    """Return the indices of the operators independent modulo the polynomial ``poly``."""
    degree = poly.degree()
    rows: list[list[sp.Expr]] = []
    kept: list[int] = []
    for i, op in enumerate(ops):
        r = sp.Poly(op, rho).rem(poly) if op != 0 else sp.Poly(0, rho)
        coeffs = [r.coeff_monomial(rho**j) for j in range(degree)]
        if sp.Matrix([*rows, coeffs]).rank(simplify=True) > len(rows):
            rows.append(coeffs)
            kept.append(i)
    return kept


def _problem_of(name: str) -> tuple[frozenset[str], str]:
    return (frozenset(), "coupled") if name == "paper" else REDUCED[name]


def reduced_problem(name: str, kind: str = "fork") -> ReducedProblem:
    """Derive the reduced problem ``name`` (a key of :data:`REDUCED`, or ``paper``).

    Parameters
    ----------
    name
        The problem.
    kind
        The support kind at both ends (:data:`~ftvib.derivation.boundary_terms.SUPPORT_KINDS`).

    Raises
    ------
    ValueError
        If the independent end conditions are not half the order in number (the support
        kind imposes a condition the reduced energy cannot carry, such as ``theta' = 0``
        without warping stiffness).
    """
    names, part = _problem_of(name)
    return derive(name, names, part, kind)


@cache
def derive(name: str, names: frozenset[str], part: str, kind: str = "fork") -> ReducedProblem:
    """Derive a reduced problem: the parameters ``names`` zero, the ``part`` of :data:`REDUCED`.

    See :func:`reduced_problem`; ``name`` only labels the result.
    """
    zero = _symbols(names)
    conds = _shape_conditions(kind, zero)
    if part == "coupled":
        unknown = thb
        vexpr = elimination.v_from_theta(zero)
        equation = sp.expand(elimination.eighth_order_equation(zero))
        conds = [sp.expand(c.subs(vb, vexpr).doit()) for c in conds]
        shape = (sp.Integer(1), _on_exponential(vexpr, thb))
    else:
        eq_b, eq_c = elimination.separated_equations(zero)
        if eq_b.has(thb) or eq_c.has(vb):
            raise ValueError(f"{name}: Eqs. (5b), (5c) do not decouple")
        unknown, equation = (vb, eq_b) if part == "lateral" else (thb, eq_c)
        conds = [c for c in conds if c.has(unknown)]
        one, nil = sp.Integer(1), sp.Integer(0)
        shape = (nil, one) if part == "lateral" else (one, nil)
    poly = sp.Poly(sp.numer(sp.together(_on_exponential(equation, unknown))), rho)
    order = int(poly.degree())
    if any(poly.coeff_monomial(rho**j) != 0 for j in range(1, order + 1, 2)):
        raise ValueError(f"{name}: the characteristic polynomial is not even in rho")
    ops = [_on_exponential(c, unknown) for c in conds]
    kept = _independent(ops, poly)
    if 2 * len(kept) != order:
        raise ValueError(
            f"{name}: {len(kept)} independent conditions per end of a {kind} support for an "
            f"equation of order {order}"
        )
    charpoly = tuple(sp.factor(poly.coeff_monomial(rho**j)) for j in range(order, -1, -2))
    return ReducedProblem(
        name=name,
        zero=zero,
        unknown=unknown,
        equation=equation,
        order=order,
        charpoly=charpoly,
        conditions=tuple(conds[i] for i in kept),
        operators=tuple(ops[i] for i in kept),
        shape=shape,
    )


def same_problem(problem: str, extra: str) -> bool:
    """Whether setting ``extra`` to zero in the energy of ``problem`` lowers nothing.

    True when the problem derived with ``extra`` zero (its order, characteristic polynomial
    up to a constant factor, and end operators) equals ``problem``'s with ``extra = 0``
    substituted: then :data:`CASES` may solve the zero set with and without ``extra`` by the
    same kernels.
    """
    names, part = _problem_of(problem)
    base = reduced_problem(problem)
    reduced = derive(f"{problem} with {extra} = 0", names | {extra}, part)
    sym = ZERO_PARAMETERS[extra]
    if reduced.order != base.order or len(reduced.operators) != len(base.operators):
        return False
    ratio = sp.simplify(reduced.charpoly[0] / base.charpoly[0].subs(sym, 0))
    pairs = [
        *((a, ratio * b) for a, b in zip(reduced.charpoly, base.charpoly, strict=True)),
        *zip(reduced.operators, base.operators, strict=True),
        *zip(reduced.shape, base.shape, strict=True),
    ]
    return all(sp.simplify(a - b.subs(sym, 0)) == 0 for a, b in pairs)


def system_order(zero: frozenset[str]) -> int:
    """Return the order in ``x`` of the lateral-torsional system (5b)-(5c) with ``zero``.

    The degree in ``rho`` of the determinant of its operator matrix on ``exp(rho x)`` (for
    ``omega != 0``): 8 for the paper's section, 6 for ``C_M = 0``, 4 + 4 for ``z_M = 0``.
    """
    det = sp.expand(elimination.operator_matrix(_symbols(zero)).det())
    return int(sp.Poly(det, rho).degree()) if det != 0 else 0
