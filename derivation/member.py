r"""A uniform member in harmonic free vibration: the first-order state-space form and its end relations.

With ``w, v, theta`` proportional to ``exp(i omega t)`` the free-vibration equations of motion
(5a-c) of :mod:`~ftvib.derivation.motion` are ordinary differential equations in ``x`` with
constant coefficients.  With the jet of the fields as the state,

.. math::

    y = (w, w', w'', w''', v, v', v'', v''', \vartheta, \vartheta', \vartheta'', \vartheta''')^T,

they are ``y' = A(omega) y``: ``A`` shifts each field's derivatives, and its rows for
``w'''', v'''', theta''''`` solve Eqs. (5a-c) for the fourth derivatives (the ``v, theta``
pair through the 2x2 matrix ``E Jz [[1, zM], [zM, CS/Jz]]``, of determinant ``E^2 Jz CM > 0``).
Its solution over a member of length ``h`` is ``y(h) = expm(A h) y(0)``: all root patterns of the
characteristic polynomial (11) (real pairs, complex pairs, a zero root) at once, with no
case analysis.  ``A`` is block diagonal: the vertical block ``(w, ..., w''')`` and the
lateral-torsional block ``(v, ..., theta''')`` (Eqs. 5a and 5b-c are uncoupled).

The end relations of the member are read off the boundary terms of the energy
(:mod:`~ftvib.derivation.boundary_terms`): the six end displacements
``d = (w, w', v, v', theta, theta')`` are ``D y`` and their conjugate generalised forces
``F_d`` (shear forces, bending moments, torque and bimoment about S) are ``F y``, with ``D`` and
``F`` the 6 x 12 jet matrices (:func:`~ftvib.derivation.boundary_terms.jet_matrix`).  The
member's exact dynamic stiffness follows numerically: ``delta U``'s boundary term
``[F . delta d]_0^h`` makes the nodal forces ``(-F y(0), F y(h))``, so

.. math::

    K(\omega) = \begin{pmatrix} -F \\ F\,e^{A h}\end{pmatrix}
                \begin{pmatrix} D \\ D\,e^{A h}\end{pmatrix}^{-1}

(Wittrick & Williams, *Q. J. Mech. Appl. Math.* 24 (1971) 263-284, for the dynamic stiffness
of a member; Pilkey, *Analysis and design of elastic beams*, 2002, Ch. 4 for the transfer
matrix of a beam).  ``K(0)`` is the static stiffness of the member.

With optional energy terms (``terms=``, :mod:`~ftvib.derivation.terms`) the same steps run
on the extended equations of motion and boundary terms; the harmonic substitution
``d^2/dt^2 -> -omega^2`` then also acts on the mixed derivatives of the rotary inertia, in
the equations and in the end forces (whose kinetic parts make ``F`` depend on ``omega``).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ftvib.derivation.boundary_terms import conjugate_pairs, jet_matrix
from ftvib.derivation.motion import equations_of_motion
from ftvib.derivation.symbols import omega, t, theta, v, w, x

#: The fields in the order of the state vector, each with its jet of derivatives 0..3.
FIELDS = (w, v, theta)

#: Jet order: derivatives 0..3 of each field make the state.
ORDER = 4


def _jet(field: sp.Expr, j: int) -> sp.Expr:
    return sp.diff(field, x, j) if j else field


def _harmonic(expr: sp.Expr) -> sp.Expr:
    """Replace each time derivative of order ``2j`` of a field by ``(-omega^2)^j`` times it."""
    subs = {}
    for d in expr.atoms(sp.Derivative):
        if d.expr in FIELDS and any(var == t for var, _ in d.variable_count):
            nt = sum(c for var, c in d.variable_count if var == t)
            if nt % 2:
                raise ValueError(f"an odd time derivative in harmonic vibration: {d}")
            nx = sum(c for var, c in d.variable_count if var == x)
            subs[d] = (-(omega**2)) ** (nt // 2) * _jet(d.expr, nx)
    return expr.xreplace(subs)


@cache
def fourth_derivatives(terms: frozenset[str] = frozenset()) -> tuple[sp.Expr, ...]:
    """Return ``w'''', v'''', theta''''`` of harmonic free vibration in the jet (Eqs. 5a-c).

    Each is linear in the fields and their ``x``-derivatives up to order 3 (``theta''`` from
    the Saint-Venant term), with ``omega^2`` from the inertia terms.
    """
    names = [[sp.Symbol(f"y_{i}_{j}") for j in range(ORDER + 1)] for i in range(len(FIELDS))]
    # the highest derivatives first, so that w is not replaced inside its derivatives
    jets = [
        (_jet(f, j), names[i][j]) for i, f in enumerate(FIELDS) for j in reversed(range(ORDER + 1))
    ]
    eqs = equations_of_motion(loaded=False, terms=terms)
    lhs = [sp.expand(_harmonic(eq.lhs).subs(jets)) for eq in eqs]
    fourth = [names[i][ORDER] for i in range(len(FIELDS))]
    solution = sp.solve(lhs, fourth, dict=True)[0]
    back = {names[i][j]: _jet(f, j) for i, f in enumerate(FIELDS) for j in range(ORDER)}
    return tuple(sp.factor_terms(sp.simplify(solution[s])).subs(back) for s in fourth)


@cache
def state_matrix(terms: frozenset[str] = frozenset()) -> sp.ImmutableMatrix:
    """Return the 12 x 12 matrix ``A(omega)`` of ``y' = A y`` (module docstring)."""
    rows = jet_matrix(fourth_derivatives(terms))
    size = ORDER * len(FIELDS)
    A = sp.zeros(size, size)
    for i in range(len(FIELDS)):
        for j in range(ORDER - 1):
            A[ORDER * i + j, ORDER * i + j + 1] = 1
        A[ORDER * i + ORDER - 1, :] = rows[i, :]
    return sp.ImmutableMatrix(A)


@cache
def end_matrices(
    terms: frozenset[str] = frozenset(),
) -> tuple[sp.ImmutableMatrix, sp.ImmutableMatrix]:
    """Return ``(D, F)``: the end displacements and their conjugate forces as rows over ``y``.

    In the order of :data:`ftvib.derivation.boundary_terms.END_DISPLACEMENTS`; ``F`` is
    :func:`~ftvib.derivation.boundary_terms.generalised_forces`, read as a jet matrix.
    """
    pairs = conjugate_pairs(terms=terms)
    D = jet_matrix([p.kinematic for p in pairs])
    F = jet_matrix([_harmonic(p.force) for p in pairs])
    return sp.ImmutableMatrix(D), sp.ImmutableMatrix(F)
