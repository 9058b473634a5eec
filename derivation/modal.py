"""Modal solution of the simply supported beam: Eqs. (7), (11) with sin modes, (14), (15).

For the simply supported beam every even derivative of ``sin(k x)``, ``k = n pi / l``,
vanishes at both ends, so ``thetabar = sin(k x)`` satisfies all eight conditions (12), and
Eq. (9) (equivalently Eq. 11 at ``rho = i k``) becomes, for each ``n``, a quadratic in
``omega^2`` with two roots: the coupled lateral-torsional frequencies ``omega_sigma``.  The
lateral mode shape is ``Z_n = r_n Psi_n`` with ``r_n`` from Eq. (5b).  The vertical
frequencies follow from Eq. (5a) as Eq. (7).

With optional energy terms (``terms``, :mod:`~ftvib.derivation.terms`) the sine modes stay
exact on forks: every term keeps each field's equation a combination of even
``x``-derivatives, so ``sin(k x)`` separates.  Per ``n`` the vertical mode gives one
frequency (Eq. 7 with the axial force and rotary inertia) and ``(v, theta)`` the
generalised 2x2 eigenproblem ``K(n) - omega^2 M(n)`` of :func:`modal_matrices`, whose mass
is not diagonal with the mass centre off S or with rotary inertia
(:func:`model_frequencies_squared`).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ftvib.derivation.elimination import characteristic_polynomial
from ftvib.derivation.motion import equations_of_motion
from ftvib.derivation.span import integrate_terms
from ftvib.derivation.symbols import (
    ThetaM,
    k,
    l,
    m,
    n,
    omega,
    rho,
    t,
    w,
    x,
    zM,
)

W2 = sp.Symbol("W2", positive=True)  # omega^2, the unknown of the frequency quadratic


@cache
def vertical_frequency_squared(terms: frozenset[str] = frozenset()) -> sp.Expr:
    """Eq. (7): ``omega_kn^2`` from Eq. (5a) with ``w = sin(n pi x / l) cos(omega t)``.

    With ``terms``, Eq. (5a) of the extended energy (an axial force, rotary inertia).
    """
    eq_a = equations_of_motion(loaded=False, terms=terms)[0]
    expr = (eq_a.lhs - eq_a.rhs).subs(w, sp.sin(n * sp.pi * x / l) * sp.cos(omega * t)).doit()
    sol = sp.solve(sp.simplify(expr / (sp.sin(n * sp.pi * x / l) * sp.cos(omega * t))), omega)
    return sp.simplify(sol[0] ** 2)


@cache
def frequency_quadratic() -> sp.Poly:
    """Eq. (11) at ``rho = i k``, as a polynomial in ``W2 = omega^2`` (``k = n pi / l``)."""
    poly = characteristic_polynomial().subs(rho, sp.I * k)
    poly = sp.expand(poly.subs(omega, sp.sqrt(W2)))
    return sp.Poly(-poly, W2)  # leading coefficient ThetaM m k^0 > 0


@cache
def modal_matrices(terms: frozenset[str] = frozenset()) -> tuple[sp.Matrix, sp.Matrix]:
    """Stiffness and mass of mode ``n`` in ``(v, theta)``, from the energies of Sec. 2.

    ``v = a sin(kx)``, ``theta = b sin(kx)`` in :func:`~ftvib.derivation.energy.strain_energy_density`
    and :func:`~ftvib.derivation.energy.kinetic_energy_density`, integrated over the span:
    ``U = 1/2 q^T K q``, ``T = 1/2 qdot^T M qdot`` with ``q = (a, b)``.  Their
    determinant ``det(K - omega^2 M)`` is Eq. (11) at ``rho = i k`` up to a constant factor.
    With ``terms``, the energies with the optional terms (``M`` then full).
    """
    from ftvib.derivation.energy import kinetic_energy_density, strain_energy_density
    from ftvib.derivation.symbols import theta, v

    a, b = sp.symbols("a b", real=True)
    qa, qb = sp.Function("qa")(t), sp.Function("qb")(t)
    kk = n * sp.pi / l
    # w is uncoupled from (v, theta) (Eq. 5a): its terms have no part in K, M of (a, b).
    field = {v: qa * sp.sin(kk * x), theta: qb * sp.sin(kk * x), w: 0}
    chosen = sorted(terms)
    U = integrate_terms(strain_energy_density(chosen).subs(field).doit(), x, 0, l)
    T = integrate_terms(kinetic_energy_density(chosen).subs(field).doit(), x, 0, l)
    U = sp.expand(U.subs({qa: a, qb: b}))
    T = sp.expand(T.subs({sp.Derivative(qa, t): a, sp.Derivative(qb, t): b}))
    K = sp.hessian(U, (a, b)).subs(n, k * l / sp.pi)
    M = sp.hessian(T, (a, b)).subs(n, k * l / sp.pi)
    return sp.simplify(K), sp.simplify(M)


@cache
def coupled_frequencies_squared() -> tuple[sp.Expr, sp.Expr]:
    """Return the two roots ``omega^2`` of the coupled problem of mode ``n`` (lower first).

    In a numerically stable form built from :func:`modal_matrices` (diagonal mass):
    ``omega^2 = (p + q)/2 -+ sqrt(((p - q)/2)^2 + s^2)`` with ``p = K11/M11``,
    ``q = K22/M22``, ``s^2 = K12^2/(M11 M22)``; the square root is of a sum of squares and
    the lower root is ``(p q - s^2)/upper``, so neither root suffers cancellation.  Their
    sum and product equal those of :func:`frequency_quadratic` (checked in the tests).
    """
    K, M = modal_matrices()
    p = K[0, 0] / M[0, 0]
    q = K[1, 1] / M[1, 1]
    s2 = K[0, 1] ** 2 / (M[0, 0] * M[1, 1])
    upper = (p + q) / 2 + sp.sqrt(((p - q) / 2) ** 2 + s2)
    det_over_mass = sp.factor(sp.expand(p * q - s2))
    return det_over_mass / upper, upper


@cache
def model_frequencies_squared(terms: frozenset[str]) -> tuple[sp.Expr, sp.Expr]:
    """Return the two roots ``omega^2`` of ``det(K - omega^2 M) = 0`` with ``terms`` (lower first).

    For the full symmetric pencil of :func:`modal_matrices`: with ``a = det M``,
    ``b = K11 M22 + K22 M11 - 2 K12 M12`` and ``c = det K`` the roots of
    ``a W^2 - b W + c`` are ``upper = (b + sqrt(b^2 - 4 a c)) / (2 a)`` and
    ``lower = c / (a upper)`` (no cancellation in the lower root).  With the terms' data
    zero they are :func:`coupled_frequencies_squared` (checked in the tests).
    """
    K, M = modal_matrices(terms)
    a = sp.factor(M.det())
    b = sp.factor(sp.expand(K[0, 0] * M[1, 1] + K[1, 1] * M[0, 0] - 2 * K[0, 1] * M[0, 1]))
    c = sp.factor(sp.expand(K.det()))
    upper = (b + sp.sqrt(sp.factor(sp.expand(b**2 - 4 * a * c)))) / (2 * a)
    return c / (a * upper), upper


@cache
def shear_centre_torsion_stiffness() -> sp.Expr:
    """``K22 - K12^2 / K11 = (l/2) k^2 (E CM k^2 + G Jd)``, the Schur complement of :func:`modal_matrices`.

    The torsional stiffness of mode ``n`` about the shear centre: with ``v + zM theta = 0``
    the ``E Jz zM^2 k^4`` part of ``K22`` is exactly cancelled by the coupling.  Derived
    here so that no kernel forms that difference in floating point: for a section with
    ``CM << zM^2 Jz`` (a tee, whose ``CM`` is only secondary warping) it would lose
    ``log10(zM^2 Jz / CM)`` digits.  ``det K = K11`` times this.
    """
    K, _ = modal_matrices()
    return sp.factor(sp.simplify(K[1, 1] - K[0, 1] ** 2 / K[0, 0]))


@cache
def torque_flexibility() -> tuple[sp.Expr, sp.Expr]:
    """``K^-1 (0, 1)``: the ``(v, theta)`` amplitudes of mode ``n`` per unit modal torque.

    ``theta = 1 / S`` and ``v = -(K12 / K11) / S = -zM / S`` with ``S`` of
    :func:`shear_centre_torsion_stiffness` (no cancellation: the shear centre does not move).
    """
    K, _ = modal_matrices()
    S = shear_centre_torsion_stiffness()
    return sp.simplify(-K[0, 1] / K[0, 0]) / S, 1 / S


@cache
def lateral_per_rotation() -> sp.Expr:
    """``r = Z_n / Psi_n`` (m/rad): Eq. (5b) with ``v = r sin(kx)``, ``theta = sin(kx)``."""
    _, eq_b, _ = equations_of_motion(loaded=False)
    r = sp.Symbol("r")
    from ftvib.derivation.symbols import theta, v

    mode = {v: r * sp.sin(k * x) * sp.cos(omega * t), theta: sp.sin(k * x) * sp.cos(omega * t)}
    expr = (eq_b.lhs - eq_b.rhs).subs(mode).doit()
    expr = sp.simplify(expr / (sp.sin(k * x) * sp.cos(omega * t)))
    return sp.simplify(sp.solve(expr, r)[0])


def orthogonality_weight() -> tuple[sp.Expr, sp.Expr]:
    """Eq. (15): the weights ``(m, ThetaM)`` of the lateral and rotational parts."""
    return m, ThetaM


def uncoupled_frequencies_squared() -> tuple[sp.Expr, sp.Expr]:
    """Return the limit ``z_M = 0``: lateral ``E Jz k^4 / m`` and torsional frequencies squared."""
    lower, upper = coupled_frequencies_squared()
    return (
        sp.simplify(lower.subs(zM, 0)),
        sp.simplify(upper.subs(zM, 0)),
    )
