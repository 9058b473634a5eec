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
"""

from __future__ import annotations

from functools import cache

import sympy as sp
from sympy.calculus.euler import euler_equations

from ftvib.derivation.energy import lagrangian_density
from ftvib.derivation.symbols import CM, CS, Jz, P, t, theta, v, w, x, zM


@cache
def equations_of_motion(
    loaded: bool = True, zero: frozenset[sp.Symbol] = frozenset()
) -> list[sp.Eq]:
    """Return the three equations of motion ``[w, v, theta]`` as ``Eq(operator, load)``.

    Parameters
    ----------
    loaded
        If True, Eq. (16) with the moving load; else Eq. (5) (free vibration).
    zero
        Section parameters set to zero in the energy before the variation (a degenerate
        section, :mod:`~ftvib.derivation.degenerate`); empty for the paper's model.

    Returns
    -------
    list of sympy.Eq
        The left sides hold the stiffness and inertia operators (with ``C_M``; use
        :func:`with_CS` for the paper's ``C_S`` form), the right sides the load.
    """
    L = lagrangian_density().subs({s: 0 for s in zero})
    if not loaded:
        L = L.subs(P, 0)
    eqs = euler_equations(L, [w, v, theta], [x, t])
    out = []
    for eq in eqs:
        expr = sp.expand(-(eq.lhs - eq.rhs))  # operator - load = 0
        load = sum(
            (term for term in sp.Add.make_args(expr) if term.has(sp.DiracDelta)), sp.Integer(0)
        )
        out.append(sp.Eq(sp.collect(sp.expand(expr - load), [zM]), -load))
    return out


def with_CS(expr: sp.Expr) -> sp.Expr:
    """Rewrite ``C_M`` as ``C_S - z_M^2 J_z`` (the paper's Eq. 4c/5c form)."""
    return sp.expand(expr.subs(CM, CS - zM**2 * Jz))
