r"""Hermite-cubic beam elements derived from the energy functional (finite-element check).

The finite-element check (:mod:`ftvib.checks.fe_assembly`) is an independent
*discretisation* of the same functional whose Euler-Lagrange equations give the paper's
Eqs. (5a-c) and (16) -- not of their closed-form solution.  Each field ``f`` of ``w, v,
theta`` is interpolated on an element of length ``h`` by the Hermite cubics of its values
and slopes at the two nodes (Przemieniecki 1968, *Theory of Matrix Structural Analysis*,
Ch. 5; Cook et al. 2002, *Concepts and Applications of Finite Element Analysis*, Sec. 2.6),

.. math::

    f(x) = \sum_{a=1}^{4} N_a(x)\,q^f_a, \quad
    N = \big(1 - 3s^2 + 2s^3,\; h(s - 2s^2 + s^3),\; 3s^2 - 2s^3,\; h(s^3 - s^2)\big),
    \quad s = x / h,

and the densities of :mod:`~ftvib.derivation.energy` (with the optional terms of
:mod:`~ftvib.derivation.terms`) are integrated over the element; the matrices are Hessians
in the 12 nodal dofs ``q`` (node i: ``w, w', v, v', theta, theta'``, then node i+1):

.. math::

    K_e + N K_{g,e} = \frac{\partial^2}{\partial q^2}\int_0^h \mathcal U\,dx, \qquad
    M_e = \frac{\partial^2}{\partial \dot q^2}\int_0^h \mathcal T\,dx,

with ``K_g`` the part proportional to the axial force ``N`` (the geometric stiffness of the
second-order terms, Wagner's included).  For the paper's functional these are the
textbook bending, consistent-mass and ``int N'^T N' dx`` matrices.
"""

from __future__ import annotations

from collections.abc import Iterable
from functools import cache

import sympy as sp

from ftvib.derivation import energy
from ftvib.derivation.symbols import N, theta, v, w, x
from ftvib.derivation.terms import TERMS

#: The element length.
h = sp.Symbol("h", positive=True)

#: Every optional term: the element matrices of the check carry them all, each off at zero data.
EVERY_TERM: tuple[str, ...] = tuple(TERMS)

#: The fields in the order of a node's dofs (each a value then a slope).
FIELDS = (w, v, theta)


def hermite_shapes() -> tuple[sp.Expr, ...]:
    """Return the Hermite cubics ``N_1 .. N_4`` in an element's local ``x`` (module docstring)."""
    s = x / h
    return (
        1 - 3 * s**2 + 2 * s**3,
        h * (s - 2 * s**2 + s**3),
        3 * s**2 - 2 * s**3,
        h * (s**3 - s**2),
    )


def _shape_row(derivative: sp.Derivative) -> list[sp.Expr]:
    """Return the 12 coefficients of the nodal dofs (or rates) in one derivative of a field."""
    field = FIELDS.index(derivative.expr)
    order = sum(count for var, count in derivative.variable_count if var == x)
    row = [sp.S.Zero] * 12
    for a, shape in enumerate(hermite_shapes()):
        row[2 * field + (0, 1, 6, 7)[a]] = sp.diff(shape, x, order)
    return row


def _integral(expr: sp.Expr) -> sp.Expr:
    """``int_0^h expr dx`` of a polynomial in ``x``, term by term."""
    poly = sp.Poly(sp.expand(expr), x)
    return sp.Add(*(c * h ** (k + 1) / (k + 1) for (k,), c in poly.terms()))


def _element_hessian(density: sp.Expr) -> sp.ImmutableMatrix:
    """``d^2/dq^2 int_0^h density dx`` with every field interpolated (module docstring).

    ``density`` is a quadratic form in the derivatives ``D_a`` of the fields; each is
    ``B_a q`` with ``B_a`` the row of :func:`_shape_row`, so the Hessian is
    ``sum_ab (d^2 density / dD_a dD_b) int B_a^T B_b dx``.
    """
    derivatives = sorted(density.atoms(sp.Derivative), key=sp.default_sort_key)
    names = sp.symbols(f"D_0:{len(derivatives)}")
    form = density.xreplace(dict(zip(derivatives, names, strict=True)))
    rows = [sp.Matrix([_shape_row(d)]) for d in derivatives]
    out = sp.zeros(12, 12)
    for a, Da in enumerate(names):
        for b, Db in enumerate(names):
            coefficient = sp.diff(form, Da, Db)
            if coefficient != 0:
                out += coefficient * (rows[a].T * rows[b]).applyfunc(_integral)
    # expanded: the form that the cache's JSON tree gives back (a fresh and a cached run agree)
    return sp.ImmutableMatrix(out.applyfunc(sp.expand))


@cache
def _matrices(terms: frozenset[str]) -> tuple[sp.ImmutableMatrix, ...]:
    K_all = _element_hessian(energy.strain_energy_density(terms))
    K = K_all.subs(N, 0)
    Kg = K_all.applyfunc(lambda e: sp.diff(e, N))
    return K, Kg, _element_hessian(energy.kinetic_energy_density(terms))


def element_matrices(terms: Iterable[str] = ()) -> tuple[sp.ImmutableMatrix, ...]:
    """Return the 12 x 12 element stiffness, geometric stiffness and mass matrices ``(K, Kg, M)``.

    Parameters
    ----------
    terms
        Names of the optional terms of the functional (:data:`ftvib.derivation.terms.TERMS`).

    Returns
    -------
    tuple of sympy.ImmutableMatrix
        ``K`` (the strain energy's Hessian at ``N = 0``), ``Kg`` (its derivative in the
        axial force ``N``) and ``M`` (the kinetic energy's Hessian in the dof rates), in the
        element length :data:`h` and the beam's symbols.
    """
    return _matrices(frozenset(terms))
