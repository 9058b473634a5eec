r"""Equations of motion (paper Eqs. 5a-c and 16) from Hamilton's principle.

The Euler-Lagrange equations of the Lagrangian density of :mod:`~ftvib.derivation.energy`
(`sympy.calculus.euler.euler_equations`) give, after changing sign and writing
``C_S = C_M + z_M^2 J_z``,

.. math::

    E J_y w'''' + m\ddot w &= P\,\delta(x - ct),\\
    E J_z v'''' + E J_z z_M \vartheta'''' + m\ddot v &= 0,\\
    E C_S \vartheta'''' + E J_z z_M v'''' - G J_d \vartheta'' + \Theta_M\ddot\vartheta
        &= e P\,\delta(x - ct),

which are Eq. (16); with ``P = 0`` they are the free-vibration equations (5a-c).

With optional terms of :mod:`~ftvib.derivation.terms` (``terms=``) the same variation of
the extended density gives the extended equations.  The rotary inertia's density holds the
mixed derivatives ``w_{xt}``, ... for which the Euler-Lagrange operator is written out here,
:math:`\partial L/\partial q + \sum_D (-1)^{|D|} D\,(\partial L/\partial(Dq))` over every
derivative ``D q`` the density holds (SymPy's ``euler_equations`` drops mixed derivatives);
for the paper's density it is ``euler_equations``' result.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ftvib.derivation.energy import lagrangian_density
from ftvib.derivation.symbols import CM, CS, Jz, P, theta, v, w, zM


def euler_lagrange(density: sp.Expr, field: sp.Expr) -> sp.Expr:
    """Return the Euler-Lagrange expression of ``density`` for ``field`` (module docstring).

    Every derivative of ``field`` in ``density``, mixed ones included, contributes
    ``(-1)^order d^order/d(vars) (dL / d(D field))``.
    """
    derivs = sorted(
        (d for d in density.atoms(sp.Derivative) if d.expr == field), key=sp.default_sort_key
    )
    # each derivative a symbol of its own (SymPy's diff by a mixed Derivative gives 0)
    named = {d: sp.Dummy(f"d{i}") for i, d in enumerate([field, *derivs])}
    back = {s: d for d, s in named.items()}
    flat = density.xreplace(named)
    out = sp.diff(flat, named[field]).xreplace(back)
    for d in derivs:
        out += (-1) ** d.derivative_count * sp.diff(
            sp.diff(flat, named[d]).xreplace(back), *d.variables
        )
    return out


@cache
def equations_of_motion(
    loaded: bool = True,
    zero: frozenset[sp.Symbol] = frozenset(),
    terms: frozenset[str] = frozenset(),
) -> list[sp.Eq]:
    """Return the three equations of motion ``[w, v, theta]`` as ``Eq(operator, load)``.

    Parameters
    ----------
    loaded
        If True, Eq. (16) with the moving load; else Eq. (5) (free vibration).
    zero
        Section parameters set to zero in the energy before the variation (a degenerate
        section, :mod:`~ftvib.derivation.degenerate`); empty for the paper's model.
    terms
        Names of the optional energy terms (:data:`ftvib.derivation.terms.TERMS`); empty
        for the paper's model.

    Returns
    -------
    list of sympy.Eq
        The left sides hold the stiffness and inertia operators (with ``C_M``; use
        :func:`with_CS` for the paper's ``C_S`` form), the right sides the load.
    """
    L = lagrangian_density(sorted(terms)).subs({s: 0 for s in zero})
    if not loaded:
        L = L.subs(P, 0)
    out = []
    for field in (w, v, theta):
        expr = sp.expand(-euler_lagrange(L, field))  # operator - load = 0
        load = sum(
            (term for term in sp.Add.make_args(expr) if term.has(sp.DiracDelta)), sp.Integer(0)
        )
        out.append(sp.Eq(_collect_zM(sp.expand(expr - load)), -load))
    return out


def _collect_zM(expr: sp.Expr) -> sp.Expr:
    """``collect(expr, zM)`` with each derivative as a symbol (``collect`` refuses mixed ones)."""
    named = {
        d: sp.Dummy(f"d{i}")
        for i, d in enumerate(sorted(expr.atoms(sp.Derivative), key=sp.default_sort_key))
    }
    back = {s: d for d, s in named.items()}
    return sp.collect(expr.xreplace(named), [zM]).xreplace(back)


def with_CS(expr: sp.Expr) -> sp.Expr:
    """Rewrite ``C_M`` as ``C_S - z_M^2 J_z`` (the paper's Eq. 4c/5c form)."""
    return sp.expand(expr.subs(CM, CS - zM**2 * Jz))
