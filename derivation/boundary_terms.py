r"""Boundary terms of the first variation of the action, and the support kinds they define.

For a density :math:`L(q, q', q'')` of a field :math:`q(x, t)`, integrating the variation
by parts gives the Euler-Lagrange term and, at the ends,

.. math::

    \delta \int_0^l L\,dx = \int_0^l \mathrm{EL}(L)\,\delta q\,dx
        + \Bigl[\bigl(L_{q'} - (L_{q''})'\bigr)\,\delta q + L_{q''}\,\delta q'\Bigr]_0^l .

:func:`end_terms` computes the two end coefficients by SymPy.  A density holding mixed
derivatives ``q_{xt}`` (the rotary inertia of :mod:`~ftvib.derivation.terms`, ``terms=``) adds
``-d/dt (L_{q_{xt}})`` to the coefficient of ``delta q`` (its boundary term in ``x``,
``L_{q_{xt}} delta q_t``, integrated by parts in ``t``): the end forces then have kinetic
parts, such as ``varrho J_y w_{xtt}`` in the vertical shear force.  Applied to the paper's
Lagrangian density ``T - U + W`` of :mod:`~ftvib.derivation.energy` (only ``U`` holds
``x``-derivatives, so its kinetic energy and the load contribute nothing), the action's
boundary term is
``-[sum F_d delta d]_0^l`` over the six end displacements ``d`` = ``w, w', v, v', theta,
theta'``; :func:`generalised_forces` returns the ``F_d``.  With ``u = v + z_M theta`` the
lateral deflection of the shear centre M they are

.. math::

    F_w &= -E J_y w''' = Q_z,  &  F_{w'} &= E J_y w'' = -M_y,\\
    F_v &= -E J_z u''' = Q_y,  &  F_{v'} &= E J_z u'' = -M_z,\\
    F_\vartheta &= G J_d\vartheta' - E C_M\vartheta''' + z_M Q_y = M_x + z_M Q_y,  &
    F_{\vartheta'} &= E C_M\vartheta'' + z_M E J_z u'' = -(B + z_M M_z),

in Vlasov's sign conventions (Vlasov 1961, *Thin-walled elastic beams*, 2nd ed.):
bending moments ``M_y = -E J_y w''``, ``M_z = -E J_z u''``, shear forces ``Q = M'``,
the bimoment ``B = -E C_M theta''`` and the torque about M, ``M_x = G J_d theta' + B'``
(Saint-Venant part ``G J_d theta'``, warping part ``-E C_M theta'''``).  Because ``v`` and
``theta`` are measured at the centroid S, the forces conjugate to ``theta`` and ``theta'``
are the torque and bimoment referred to S: they carry the lateral shear and moment times
the lever arm ``z_M`` (Timoshenko & Gere 1961, *Theory of elastic stability*, Ch. 5;
Pilkey 2002, *Analysis and design of elastic beams*, Ch. 1 for the boundary conditions).

A support is a choice per conjugate pair: kinematic (the displacement vanishes) or
natural (its force vanishes).  :data:`SUPPORT_KINDS` lists the kinematic members of each
kind; :func:`end_conditions` returns the six conditions of one end.  The fork support
(``w = v = theta = 0``, bending rotations and warping free) gives ``w'' = 0`` and, for
``C_M != 0``, the same conditions as the paper's Eq. (12), ``theta'' = v'' = 0`` (the test
suite checks that both sets span the same space).  Parameters may be set to zero in the
energy before the variation (``zero=``, the degenerate sections); a force that then vanishes
identically, or that repeats another, is not an independent condition.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import cache
from types import MappingProxyType

import sympy as sp

from ftvib.derivation.cases import END_DISPLACEMENTS as END_DISPLACEMENTS  # re-exported
from ftvib.derivation.cases import SUPPORT_KINDS
from ftvib.derivation.energy import lagrangian_density
from ftvib.derivation.symbols import t, theta, v, w, x

#: Name of the generalised end force conjugate to each end displacement (see module doc).
FORCE_NAMES: Mapping[str, str] = MappingProxyType(
    {
        "w": "vertical shear force Q_z",
        "w'": "bending moment -M_y",
        "v": "lateral shear force Q_y",
        "v'": "lateral bending moment -M_z",
        "theta": "torque about S, M_x + z_M Q_y (Saint-Venant and warping)",
        "theta'": "bimoment about S, -(B + z_M M_z)",
    }
)

_FIELDS = {"w": w, "v": v, "theta": theta}


@dataclass(frozen=True)
class ConjugatePair:
    """An end displacement and the generalised end force conjugate to it.

    Attributes
    ----------
    displacement : str
        Its name, one of :data:`END_DISPLACEMENTS`.
    field : sympy.Expr
        The displacement field ``w``, ``v`` or ``theta`` (a function of ``x, t``).
    order : int
        0 for the field, 1 for its slope ``d/dx``.
    force_name : str
        The name of the force (:data:`FORCE_NAMES`).
    force : sympy.Expr
        The force ``F_d`` in the fields and their ``x``-derivatives.
    """

    displacement: str
    field: sp.Expr
    order: int
    force_name: str
    force: sp.Expr

    @property
    def kinematic(self) -> sp.Expr:
        """The end displacement itself, the expression of the kinematic condition."""
        return sp.diff(self.field, x, self.order) if self.order else self.field


def end_terms(density: sp.Expr, field: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """Return the end coefficients of ``delta q`` and ``delta q'`` in ``delta int density dx``.

    Parameters
    ----------
    density
        A density in ``field`` and its first and second ``x``-derivatives (higher ones are
        refused).
    field
        The varied field ``q(x, t)``.

    Returns
    -------
    tuple of sympy.Expr
        ``(L_q' - d/dx L_q'', L_q'')``: the bracket at ``x = 0`` and ``x = l`` is
        ``[first delta q + second delta q']``.

    Raises
    ------
    ValueError
        If ``density`` holds a third or higher ``x``-derivative of ``field``.
    """
    derivs = sorted(
        (d for d in density.atoms(sp.Derivative) if d.expr == field), key=sp.default_sort_key
    )
    counts = {d: (_count(d, x), _count(d, t)) for d in derivs}
    if any(nx > 2 or (nx == 2 and nt) for nx, nt in counts.values()):
        raise ValueError("end_terms: only densities of order <= 2 in x (<= 1 with t) are supported")
    # each derivative a symbol of its own (SymPy's diff by a mixed Derivative gives 0)
    named = {d: sp.Dummy(f"d{i}") for i, d in enumerate(derivs)}
    back = {s: d for d, s in named.items()}
    flat = density.xreplace(named)

    def partial(d: sp.Expr) -> sp.Expr:
        return sp.diff(flat, named[d]).xreplace(back) if d in named else sp.Integer(0)

    d1, d2 = sp.Derivative(field, x), sp.Derivative(field, (x, 2))
    L1, L2 = partial(d1), partial(d2)
    for d, (nx, nt) in counts.items():
        if nx == 1 and nt:  # L_{q_x t..t} delta q_{t..t}: by parts in t
            L1 += (-1) ** nt * sp.diff(partial(d), (t, nt))
    return sp.expand(L1 - sp.diff(L2, x)), sp.expand(L2)


def _count(d: sp.Derivative, var: sp.Symbol) -> int:
    return sum(n for v, n in d.variable_count if v == var)


def _energy(zero: Iterable[sp.Symbol], terms: frozenset[str] = frozenset()) -> sp.Expr:
    """Return the Lagrangian density (with ``terms``) with the parameters in ``zero`` set to 0."""
    return lagrangian_density(sorted(terms)).subs({s: 0 for s in zero})


@cache
def _pairs(
    zero: frozenset[sp.Symbol], terms: frozenset[str] = frozenset()
) -> tuple[ConjugatePair, ...]:
    L = _energy(zero, terms)
    out = []
    for name, field in _FIELDS.items():
        F0, F1 = end_terms(L, field)
        for order, F in ((0, F0), (1, F1)):
            disp = name + "'" * order
            # the action's boundary term is -[F delta d]: F is the force of delta U
            out.append(ConjugatePair(disp, field, order, FORCE_NAMES[disp], sp.expand(-F)))
    return tuple(out)


def conjugate_pairs(
    zero: Iterable[sp.Symbol] = (), terms: frozenset[str] = frozenset()
) -> tuple[ConjugatePair, ...]:
    """Return the six conjugate pairs, in the order of :data:`END_DISPLACEMENTS`.

    Parameters
    ----------
    zero
        Section parameters (``CM``, ``Jd``, ``zM`` of :mod:`~ftvib.derivation.symbols`)
        set to zero in the energy before the variation: a degenerate section.
    terms
        Names of the optional energy terms (:data:`ftvib.derivation.terms.TERMS`).

    Returns
    -------
    tuple of ConjugatePair
        Each end displacement with its generalised force from the boundary terms (with
        rotary inertia, time derivatives of the fields too).
    """
    return _pairs(frozenset(zero), frozenset(terms))


def generalised_forces(zero: Iterable[sp.Symbol] = ()) -> dict[str, sp.Expr]:
    """Return end displacement name -> conjugate generalised force ``F_d`` (module doc)."""
    return {p.displacement: p.force for p in conjugate_pairs(zero)}


def end_conditions(kind: str, zero: Iterable[sp.Symbol] = ()) -> tuple[sp.Expr, ...]:
    """Return the six conditions (each ``= 0``) of one end with a support of ``kind``.

    Parameters
    ----------
    kind
        A key of :data:`SUPPORT_KINDS`.
    zero
        Parameters set to zero in the energy (see :func:`conjugate_pairs`).

    Returns
    -------
    tuple of sympy.Expr
        Per conjugate pair, in the order of :data:`END_DISPLACEMENTS`, the displacement
        (kinematic) or its force (natural), in the fields and their ``x``-derivatives, to
        be evaluated at the end.  A natural condition may be identically zero (a force that
        the degenerate energy does not have) or repeat another.

    Raises
    ------
    KeyError
        For a kind that is not in :data:`SUPPORT_KINDS`.
    """
    kinematic = SUPPORT_KINDS[kind]
    return tuple(
        p.kinematic if p.displacement in kinematic else p.force for p in conjugate_pairs(zero)
    )


def jet_matrix(conditions: Iterable[sp.Expr]) -> sp.Matrix:
    """Return the coefficients of linear end conditions in the jet of the fields.

    Parameters
    ----------
    conditions
        Expressions linear in ``w, v, theta`` and their ``x``-derivatives up to order 3.

    Returns
    -------
    sympy.Matrix
        One row per condition, one column per jet variable ``d^j q / dx^j`` (``q`` in
        ``w, v, theta``, ``j = 0..3``): the values of a field and its derivatives at one
        point are independent, so the rank of this matrix is the number of independent
        conditions.
    """
    jet = [sp.diff(f, x, j) if j else f for f in _FIELDS.values() for j in range(4)]
    names = sp.symbols(f"jet0:{len(jet)}")
    # replace the highest derivatives first, so that w is not replaced inside w''
    subs = list(zip(reversed(jet), reversed(names), strict=True))
    rows = [sp.expand(c.subs(subs)) for c in conditions]
    return sp.Matrix([[r.coeff(s) for s in names] for r in rows])


def independent_end_conditions(kind: str, zero: Iterable[sp.Symbol] = ()) -> tuple[sp.Expr, ...]:
    """Return the independent conditions of :func:`end_conditions`, in the same order.

    A condition is dropped when it vanishes identically or lies in the span of the ones
    before it (its row of :func:`jet_matrix` does not raise the rank): with ``C_M = 0`` the
    bimoment about S is ``z_M`` times the lateral moment, so a fork has three conditions
    on ``v, theta`` instead of four.
    """
    kept: list[sp.Expr] = []
    for cond in end_conditions(kind, zero):
        if jet_matrix([*kept, cond]).rank(simplify=True) > len(kept):
            kept.append(cond)
    return tuple(kept)
