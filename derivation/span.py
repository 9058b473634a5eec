r"""Definite integrals of the derivation by linearity and known antiderivatives.

The modal projections of Sec. 2 and Eq. (18) and Duhamel's integral (19) integrate sums of
terms that are ``x``-free coefficients times products of sines and cosines of arguments
linear in ``x``: ``sum_j c_j f_j(x)``.  General ``sympy.integrate`` runs its algorithms
(Risch, heurisch, Meijer G) on every term with all its coefficients.  Here

1. each term is split as ``c_j f_j`` (``as_independent``) and the terms are grouped by
   ``f_j``, so that each distinct factor is integrated once (linearity);
2. a factor is brought to a sum of ``sin``/``cos`` of linear arguments by the
   product-to-sum identities (``sympy.simplify.fu.TR8``, repeated to a fixed point), and
   integrated term by term with the known antiderivatives

   .. math::

       \int \cos(a x + b)\,dx = \frac{\sin(a x + b)}{a},\quad
       \int \sin(a x + b)\,dx = -\frac{\cos(a x + b)}{a},\quad \int 1\,dx = x

   (``a`` the non-zero coefficient of ``x``; a zero ``a`` is the generic case excluded, as
   ``Omega != omega`` in Eq. 19);
3. the antiderivative ``F`` is verified by differentiation: ``dF/dx - f`` must reduce to 0
   under the same identities, otherwise (and for any other factor) ``sympy.integrate``
   is used.

The result is ``sum_j c_j [F_j(upper) - F_j(lower)]``: the same integral, exact.
"""

from __future__ import annotations

import sympy as sp
from sympy.simplify.fu import TR8


def to_sum(expr: sp.Expr) -> sp.Expr:
    """``expr`` with every product and power of ``sin``/``cos`` written as a sum (TR8, expanded)."""
    expr = sp.expand(expr)
    while True:
        new = sp.expand(TR8(expr))
        if new == expr:
            return expr
        expr = new


def antiderivative(factor: sp.Expr, x: sp.Symbol) -> sp.Expr | None:
    """Known antiderivative of a product of sines and cosines of linear arguments, verified.

    Returns
    -------
    sympy.Expr or None
        ``F`` with ``dF/dx = factor`` (checked by differentiation), or None if ``factor`` is
        not of that form.
    """
    F = sp.Integer(0)
    for term in sp.Add.make_args(to_sum(factor)):
        coeff, f = term.as_independent(x, as_Add=False)
        if f == 1:
            F += coeff * x
            continue
        if not isinstance(f, (sp.sin, sp.cos)):
            return None
        arg = f.args[0]
        a = sp.diff(arg, x)
        if a == 0 or a.has(x) or not sp.Poly(arg, x).degree() == 1:
            return None
        F += coeff * (sp.sin(arg) / a if isinstance(f, sp.cos) else -sp.cos(arg) / a)
    if to_sum(sp.diff(F, x) - factor) != 0:  # pragma: no cover - the identities are exact
        return None
    return F


def integrate_terms(expr: sp.Expr, x: sp.Symbol, lower: sp.Expr, upper: sp.Expr) -> sp.Expr:
    """Return ``integral of expr dx from lower to upper`` (module docstring).

    Parameters
    ----------
    expr
        The integrand; it is expanded into terms first.
    x
        The variable of integration.
    lower, upper
        The limits.

    Returns
    -------
    sympy.Expr
        ``sum_j c_j * (F_j(upper) - F_j(lower))`` over the distinct ``x``-factors ``f_j`` of
        the terms (``sympy.integrate`` for a factor without a known antiderivative).
    """
    groups: dict[sp.Expr, sp.Expr] = {}
    for term in sp.Add.make_args(sp.expand(expr)):
        coeff, factor = term.as_independent(x, as_Add=False)
        groups[factor] = groups.get(factor, sp.Integer(0)) + coeff
    out = []
    for factor, coeff in groups.items():
        F = antiderivative(factor, x)
        if F is None:
            value = sp.integrate(factor, (x, lower, upper))
        else:
            value = F.subs(x, upper) - F.subs(x, lower)
        out.append(coeff * value)
    return sp.Add(*out)
