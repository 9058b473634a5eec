r"""Vlasov energy functionals of the thin-walled beam and the work of the moving load.

These are the starting point of the derivation; the paper states the resulting equations
(1)-(5) and (16) without the functionals.  With ``v`` the lateral deflection of the
centroid S and ``theta`` the rotation, the lateral displacement of the shear centre M is
``v + zM theta`` (the paper's Eq. 3a read with the shear-centre displacement ``v_S``), and
Vlasov's strain energy per unit length is

.. math::

    \mathcal{U} = \tfrac12\left[E J_y w''^2 + E J_z (v'' + z_M\vartheta'')^2
                  + E C_M \vartheta''^2 + G J_d \vartheta'^2\right],

the kinetic energy per unit length (translation of S, rotary inertia ``ThetaM`` about S)

.. math::

    \mathcal{T} = \tfrac12\left[m \dot w^2 + m \dot v^2 + \Theta_M \dot\vartheta^2\right],

and the moving load ``P`` at ``x = c t`` with eccentricity ``e`` does the work density

.. math::

    \mathcal{W} = P\,\delta(x - ct)\,w + e P\,\delta(x - ct)\,\vartheta .

Not covered in the paper's model: shear deformation, rotary inertia of bending, second-order
(prebuckling) effects, damping.  The optional terms of :mod:`~ftvib.derivation.terms` (a mass
centre off S, a constant axial force with Wagner's term, rotary and warping inertia) enter
each density through its ``terms`` argument; with none, the densities are the paper's.
"""

from __future__ import annotations

from collections.abc import Iterable

import sympy as sp

from ftvib.derivation import terms as optional
from ftvib.derivation.symbols import CM, E, G, Jd, Jy, Jz, P, ThetaM, c, e, m, t, theta, v, w, x, zM


def strain_energy_density(terms: Iterable[str] = ()) -> sp.Expr:
    """Vlasov strain energy per unit length, U (bending about both axes, warping, torsion).

    Parameters
    ----------
    terms
        Names of optional strain terms (:data:`ftvib.derivation.terms.TERMS`) to add.
    """
    d2 = lambda f: sp.Derivative(f, (x, 2))  # noqa: E731
    return optional.strain_density(terms) + sp.Rational(1, 2) * (
        E * Jy * d2(w) ** 2
        + E * Jz * (d2(v) + zM * d2(theta)) ** 2
        + E * CM * d2(theta) ** 2
        + G * Jd * sp.Derivative(theta, x) ** 2
    )


def kinetic_energy_density(terms: Iterable[str] = ()) -> sp.Expr:
    """Kinetic energy per unit length, T (translation of S and rotary inertia ThetaM).

    Parameters
    ----------
    terms
        Names of optional kinetic terms (:data:`ftvib.derivation.terms.TERMS`) to add.
    """
    dt = lambda f: sp.Derivative(f, t)  # noqa: E731
    return optional.kinetic_density(terms) + sp.Rational(1, 2) * (
        m * dt(w) ** 2 + m * dt(v) ** 2 + ThetaM * dt(theta) ** 2
    )


def load_work_density() -> sp.Expr:
    """Work density of the eccentric moving load P at x = c t (a force and a torque e P)."""
    delta = sp.DiracDelta(x - c * t)
    return P * delta * w + e * P * delta * theta


def lagrangian_density(terms: Iterable[str] = ()) -> sp.Expr:
    """Hamilton's principle integrand, T - U + W, with the optional ``terms`` in T and U."""
    chosen = tuple(terms)
    return kinetic_energy_density(chosen) - strain_energy_density(chosen) + load_work_density()
