"""Simply supported boundary conditions (12) and the 8x8 determinant of Eqs. (12)-(13).

The fork supports give ``theta = theta'' = 0`` and ``v = v'' = 0`` at ``x = 0`` and
``x = l`` (Eq. 12).  The lateral conditions are written through Eq. (8), so all eight are
conditions on ``thetabar`` alone.  The general solution of Eq. (9) is taken in the complex
exponential form ``thetabar = sum_j k_j exp(rho_j x)`` over the eight roots of Eq. (11);
this is Eq. (13) with the real form of each complex pair left to the numerics (the paper's
printed Eq. (13) gives each complex pair one coefficient only, see the audit).

With optional energy terms (:mod:`~ftvib.derivation.terms`) Eq. (8) does not exist in
general, and each root ``rho_j`` of the extended Eq. (11) carries its own amplitudes
``(vbar, thetabar) = (-L_12, L_11)(rho_j)``, the null vector of the first row of the
operator matrix ``L`` of :func:`~ftvib.derivation.elimination.operator_matrix`
(:func:`model_scaled_columns`).  The fork conditions are Eq. (12) still: the terms add no
second ``x``-derivative to the density (the axial force and rotary inertia hold first
derivatives only), so the forces conjugate to ``v'`` and ``theta'`` (the lateral moment and
the bimoment, :mod:`~ftvib.derivation.boundary_terms`) and their natural conditions
``v'' = theta'' = 0`` are unchanged.
The conditions give ``M k = 0`` with the 8x8 matrix ``M[i, j] = B_i(rho_j) exp(rho_j x_i)``,
where ``B_i`` is the boundary operator of row ``i`` applied to ``exp(rho x)`` divided by
``exp(rho x)`` and ``x_i`` is 0 for rows 1-4 and ``l`` for rows 5-8.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ftvib.derivation.elimination import operator_matrix, v_from_theta
from ftvib.derivation.symbols import l, rho, rhos, thb, x

#: The boundary operators in row order, applied at x = 0 (rows 1-4) and x = l (rows 5-8).
OPERATOR_NAMES = ("theta", "theta''", "v", "v''")


@cache
def boundary_operators() -> list[sp.Expr]:
    """Each operator of Eq. (12) applied to ``thetabar`` (``v`` through Eq. 8)."""
    vexpr = v_from_theta()
    return [thb, sp.diff(thb, x, 2), vexpr, sp.diff(vexpr, x, 2)]


def boundary_conditions() -> list[sp.Eq]:
    """Eq. (12) as eight equations in ``thetabar`` and its derivatives at 0 and l."""
    out = []
    for at in (sp.Integer(0), l):
        for op in boundary_operators():
            out.append(sp.Eq(op.subs(x, at), 0))
    return out


@cache
def operator_symbols() -> list[sp.Expr]:
    """``B_i(rho)``: the operators applied to ``exp(rho x)``, divided by ``exp(rho x)``."""
    ansatz = sp.exp(rho * x)
    return [sp.simplify(op.subs(thb, ansatz).doit() / ansatz) for op in boundary_operators()]


@cache
def boundary_matrix() -> sp.Matrix:
    """Return the 8x8 matrix of the homogeneous system for ``k_1..k_8`` (rows as in Eq. 12).

    Entries are ``B_i(rho_j)`` for the conditions at ``x = 0`` and ``B_i(rho_j)
    exp(rho_j l)`` at ``x = l``, in terms of the symbolic roots ``rho_1..rho_8``.  The
    determinant is not expanded (it is a sum of 8! products of radicals).
    """
    ops = operator_symbols()
    rows = []
    for at_end in (False, True):
        for op in ops:
            rows.append([op.subs(rho, r) * (sp.exp(r * l) if at_end else 1) for r in rhos])
    return sp.Matrix(rows)


def scaled_columns() -> tuple[sp.Matrix, sp.Matrix]:
    """Return the column of root ``rho`` for the bases ``exp(rho x)`` and ``exp(rho (x - l))``.

    The numerics use the first for ``Re rho <= 0`` and the second for ``Re rho > 0``, so
    no entry grows like ``exp(|rho| l)`` (the matrix stays well scaled); both are the same
    column as :func:`boundary_matrix` times a non-zero constant, so the roots in omega of
    the determinant are unchanged.
    """
    ops = operator_symbols()
    left = sp.Matrix([*ops, *(op * sp.exp(rho * l) for op in ops)])
    right = sp.Matrix([*(op * sp.exp(-rho * l) for op in ops), *ops])
    return left, right


@cache
def model_scaled_columns(terms: frozenset[str]) -> sp.Matrix:
    """Return the fork column of one root ``rho`` with the optional ``terms``, and its shape.

    The rows ``theta, theta'', v, v''`` of Eq. (12) at ``x = 0`` then at ``x = l`` in the basis
    ``exp(rho x)``, the same in the basis ``exp(rho (x - l))`` (as :func:`scaled_columns`),
    then ``(thetabar, vbar)`` of the solution (module docstring), stacked: 18 entries.
    """
    L = operator_matrix(frozenset(), terms)
    vbar, thbar = sp.expand(-L[0, 1]), sp.expand(L[0, 0])
    ops = [thbar, rho**2 * thbar, vbar, rho**2 * vbar]
    left = [*ops, *(op * sp.exp(rho * l) for op in ops)]
    right = [*(op * sp.exp(-rho * l) for op in ops), *ops]
    return sp.Matrix([*left, *right, thbar, vbar])
