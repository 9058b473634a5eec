"""Modal amplitudes of the moving-load response with the optional energy terms: Eqs. (19a-b) extended.

A mode ``q(t) phi sin(k x)`` of the extended functional (:mod:`~ftvib.derivation.terms`)
obeys ``phi^T M phi (qddot + omega^2 q) = F sin(k c t)``: its generalised mass from the
kinetic energy, its generalised force the work of the load (:func:`~ftvib.derivation.energy.load_work_density`,
``P`` on ``w`` and ``e P`` on ``theta``).  So its factor of Duhamel's integral ``I(Omega, omega,
t)`` (:mod:`~ftvib.derivation.forced`) is ``F / (omega phi^T M phi)``, with ``omega`` and
``phi`` the generalised eigenpair of ``K_n, M_n`` (:mod:`~ftvib.derivation.modal`).  Without
terms these are the paper's Eqs. (19a-b).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ftvib.derivation.energy import kinetic_energy_density
from ftvib.derivation.forced import r
from ftvib.derivation.modal import modal_matrices
from ftvib.derivation.span import integrate_terms
from ftvib.derivation.symbols import P, e, k, l, omega, t, theta, v, w, x


@cache
def model_amplitudes(terms: frozenset[str]) -> tuple[sp.Expr, sp.Expr]:
    """Return the factors of ``I`` of the vertical mode and of a coupled mode ``(r, 1)``, in ``k``.

    ``P / (omega M_w)`` with ``M_w`` the modal mass of ``w = sin(k x)`` (``m l / 2``, plus
    ``varrho J_y k^2 l / 2`` with rotary inertia), and ``e P / (omega phi^T M_n phi)`` for
    ``phi = (r, 1)`` with the full mass ``M_n`` of
    :func:`~ftvib.derivation.modal.modal_matrices` (a mass centre off S makes it
    non-diagonal).  Without terms: :func:`~ftvib.derivation.forced.vertical_amplitude` and
    :func:`~ftvib.derivation.forced.coupled_amplitude` (checked in the tests).
    """
    a = sp.Symbol("a", real=True)
    qa = sp.Function("qa")(t)
    nn = sp.Symbol("n", positive=True, integer=True)
    field = {w: qa * sp.sin(nn * sp.pi * x / l), v: 0, theta: 0}
    T = integrate_terms(kinetic_energy_density(sorted(terms)).subs(field).doit(), x, 0, l)
    M_w = sp.diff(sp.expand(T.subs(sp.Derivative(qa, t), a)), a, 2).subs(nn, k * l / sp.pi)
    _, M = modal_matrices(terms)
    phi = sp.Matrix([r, 1])
    M_c = sp.expand((phi.T * M * phi)[0, 0])
    return sp.simplify(P / (omega * M_w)), e * P / (omega * sp.factor_terms(M_c))
