r"""Free vibration: separation of time, elimination of v, Eqs. (8), (9), (10), (11).

With ``v = vbar(x) cos(omega t)`` and ``theta = thetabar(x) cos(omega t)`` in Eq. (5b-c),
``(5c) - z_M (5b)`` removes ``vbar''''`` and gives Eq. (8),

.. math::

    \bar v = \frac{1}{m z_M\omega^2}\left(-E C_M\bar\vartheta'''' + G J_d\bar\vartheta''
              + \Theta_M\omega^2\bar\vartheta\right)

(the paper writes ``-E C_S + E J_z z_M^2`` for ``-E C_M``).  Substituting it into (5b) and
multiplying by ``m z_M omega^2`` gives the eighth-order equation (9),
``alpha thetabar^(8) + beta thetabar^(6) + gamma thetabar^(4) + delta thetabar'' +
epsilon thetabar = 0``, with the coefficients (10), and ``thetabar = exp(rho x)`` gives the
characteristic polynomial (11).  Requires ``z_M != 0``: for ``z_M = 0`` lateral bending and
torsion decouple and Eq. (8) does not exist.  Each function takes ``zero``, the section
parameters set to zero in the energy (:mod:`~ftvib.derivation.degenerate`): the same steps
then give the reduced equation, e.g. of order six for ``C_M = 0``.

With optional energy terms (``terms``, :mod:`~ftvib.derivation.terms`) Eq. (8) does not
exist in general (an axial force or rotary inertia puts ``vbar''`` into Eq. 5b, so
``(5c) - z_M (5b)`` no longer isolates ``vbar``).  The characteristic polynomial is then
the determinant of the operator matrix of Eqs. (5b)-(5c) on ``(vbar, thetabar) exp(rho x)``
(:func:`operator_matrix`), scaled so that with the terms' data zero it is Eq. (11) itself;
its order stays eight for every term (the fourth derivatives keep their coefficients).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ftvib.derivation.motion import equations_of_motion
from ftvib.derivation.symbols import omega, rho, t, thb, theta, v, vb, x, zM

#: Names of the coefficients of Eq. (10), highest derivative first.
COEFFICIENT_NAMES = ("alpha", "beta", "gamma", "delta", "epsilon")


@cache
def separated_equations(
    zero: frozenset[sp.Symbol] = frozenset(), terms: frozenset[str] = frozenset()
) -> list[sp.Expr]:
    """Eqs. (5b), (5c) for harmonic motion: expressions in ``vbar(x)``, ``thetabar(x)`` (= 0)."""
    eqs = equations_of_motion(loaded=False, zero=zero, terms=terms)[1:]
    harmonic = {v: vb * sp.cos(omega * t), theta: thb * sp.cos(omega * t)}
    out = []
    for eq in eqs:
        expr = (eq.lhs - eq.rhs).subs(harmonic).doit()
        out.append(sp.expand(sp.simplify(expr / sp.cos(omega * t))))
    return out


@cache
def v_from_theta(zero: frozenset[sp.Symbol] = frozenset()) -> sp.Expr:
    """Eq. (8): the lateral shape function ``vbar`` in terms of ``thetabar`` and derivatives."""
    eq_b, eq_c = separated_equations(zero)
    v4 = sp.Symbol("vbar4")
    v0 = sp.Symbol("vbar0")
    d4 = sp.Derivative(vb, (x, 4))
    lin = [e.subs(d4, v4).subs(vb, v0) for e in (eq_b, eq_c)]
    sol = sp.solve(lin, [v0, v4], dict=True)[0]
    return sp.collect(sp.expand(sol[v0]), [sp.Derivative(thb, (x, q)) for q in (4, 2)] + [thb])


@cache
def eighth_order_equation(zero: frozenset[sp.Symbol] = frozenset()) -> sp.Expr:
    """Eq. (9): the left side of the eighth-order equation in ``thetabar`` (= 0).

    Normalised as in the paper: Eq. (5b) with (8) substituted, times ``m z_M omega^2``.
    """
    eq_b, _ = separated_equations(zero)
    vexpr = v_from_theta(zero)
    d4v = sp.diff(vexpr, x, 4)
    expr = eq_b.subs(sp.Derivative(vb, (x, 4)), d4v).subs(vb, vexpr)
    expr = sp.expand(expr * sp.Symbol("m", positive=True) * zM * omega**2)
    return sp.collect(expr, [sp.Derivative(thb, (x, q)) for q in (8, 6, 4, 2)] + [thb])


@cache
def coefficients() -> dict[str, sp.Expr]:
    """Eq. (10): ``alpha, beta, gamma, delta, epsilon`` of Eq. (9)."""
    expr = eighth_order_equation()
    out = {}
    for name, order in zip(COEFFICIENT_NAMES, (8, 6, 4, 2, 0), strict=True):
        target = sp.Derivative(thb, (x, order)) if order else thb
        out[name] = sp.factor(sp.expand(expr).coeff(target))
    return out


@cache
def operator_matrix(
    zero: frozenset[sp.Symbol] = frozenset(), terms: frozenset[str] = frozenset()
) -> sp.Matrix:
    """Eqs. (5b), (5c) on ``(vbar, thetabar) = (a, b) exp(rho x)``: the 2x2 matrix in ``rho``.

    Row ``i`` holds the coefficients of ``a`` and ``b`` in equation ``i`` divided by
    ``exp(rho x)``.
    """
    a, b = sp.symbols("a b")
    ansatz = sp.exp(rho * x)
    rows = []
    for eq in separated_equations(zero, terms):
        e = sp.expand(eq.subs({vb: a * ansatz, thb: b * ansatz}).doit() / ansatz)
        rows.append([e.coeff(a), e.coeff(b)])
    return sp.Matrix(rows)


@cache
def model_characteristic_polynomial(terms: frozenset[str]) -> sp.Expr:
    """Eq. (11) with the optional ``terms``: ``-det`` :func:`operator_matrix`, a polynomial in ``rho``.

    ``-det`` has the sign and scale of Eq. (11) (``alpha = -E^2 J_z C_M``); with the
    terms' data zero it equals :func:`characteristic_polynomial` (checked in the tests).
    """
    return sp.collect(sp.expand(-operator_matrix(frozenset(), terms).det()), rho)


def model_coefficients(terms: frozenset[str]) -> tuple[sp.Expr, ...]:
    """Return the coefficients of the extended Eq. (11) in ``s = rho^2``, highest first.

    Eq. (10) with the optional ``terms`` (``alpha, beta, gamma, delta, epsilon``) of
    :func:`model_characteristic_polynomial`.
    """
    poly = sp.Poly(model_characteristic_polynomial(terms), rho)
    return tuple(sp.factor(poly.coeff_monomial(rho**j)) for j in range(8, -1, -2))


@cache
def characteristic_polynomial(zero: frozenset[sp.Symbol] = frozenset()) -> sp.Expr:
    """Eq. (11): ``alpha rho^8 + beta rho^6 + gamma rho^4 + delta rho^2 + epsilon``."""
    expr = eighth_order_equation(zero)
    ansatz = sp.exp(rho * x)
    poly = sp.expand(sp.simplify(expr.subs(thb, ansatz).doit() / ansatz))
    return sp.collect(poly, rho)
