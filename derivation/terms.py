r"""Optional terms of the energy functional beyond the paper's model, each written once.

The paper's densities (:mod:`~ftvib.derivation.energy`) read the section's points in one
convention: a point at height ``z`` above the centroid S moves laterally by ``v + z theta``
(so the shear centre M by ``v + z_M theta``) and vertically by ``w - y theta``; its axial
displacement is ``-z w' - y (v' + z_M theta') - omega_M theta'`` (``omega_M`` the principal
sectorial coordinate about M, whose strain gives the paper's ``U``).  Each term below is
the energy density that the same displacement field gives when one of the paper's
simplifications is dropped:

``mass_centre`` (kinetic, Vlasov 1961, *Thin-walled elastic beams*, Ch. V §2): the mass
centre G at height ``z_G`` above S.  With ``ThetaM`` still the polar mass moment about S,
:math:`\tfrac12\int\mu[(\dot v + z\dot\vartheta)^2 + (\dot w - y\dot\vartheta)^2]\,dA`
adds the cross term

.. math:: \mathcal{T}_G = m\,z_G\,\dot v\,\dot\vartheta .

``axial_force`` (strain, Timoshenko & Gere 1961, *Theory of elastic stability*, Sec. 5.3,
the second-order work of a constant axial force ``N`` through S, tension positive):
:math:`\tfrac12\int (N/A)[(v' + z\vartheta')^2 + (w' - y\vartheta')^2]\,dA`, with
:math:`\int y\,dA = \int z\,dA = 0`,

.. math:: \mathcal{U}_N = \tfrac12 N\left[w'^2 + v'^2 + \frac{J_y + J_z}{A}\vartheta'^2\right];

its last term is Wagner's.  In the shear-centre deflection ``u = v + z_M theta`` it reads
``N/2 [w'^2 + u'^2 - 2 z_M u' theta' + r_0^2 theta'^2]`` with ``r_0^2 = (J_y + J_z)/A + z_M^2``,
Timoshenko & Gere's form.

``rotary_inertia`` (kinetic, Rayleigh 1877, *The theory of sound*, §186, for bending;
Vlasov 1961, Ch. V, for warping): the kinetic energy of the axial motion of the same
displacement field, with material density ``varrho`` and
:math:`\int y\,\omega_M\,dA = \int z\,\omega_M\,dA = \int yz\,dA = 0`,

.. math:: \mathcal{T}_\varrho = \tfrac12\varrho\left[J_y\dot w'^2
          + J_z(\dot v' + z_M\dot\vartheta')^2 + C_M\dot\vartheta'^2\right].

:data:`TERMS` maps each name to its :class:`Term`; :func:`density` returns the density of a
set of terms, to be added to ``T - U`` of the paper's functional.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from types import MappingProxyType

import sympy as sp

from ftvib.derivation.symbols import CM, A, Jy, Jz, N, m, t, theta, v, varrho, w, x, zG, zM


def _dt(f: sp.Expr) -> sp.Expr:
    return sp.Derivative(f, t)


def _dxt(f: sp.Expr) -> sp.Expr:
    return sp.Derivative(f, x, t)


def _mass_centre() -> sp.Expr:
    return m * zG * _dt(v) * _dt(theta)


def _axial_force() -> sp.Expr:
    dx = lambda f: sp.Derivative(f, x)  # noqa: E731
    return sp.Rational(1, 2) * N * (dx(w) ** 2 + dx(v) ** 2 + (Jy + Jz) / A * dx(theta) ** 2)


def _rotary_inertia() -> sp.Expr:
    return (
        sp.Rational(1, 2)
        * varrho
        * (Jy * _dxt(w) ** 2 + Jz * (_dxt(v) + zM * _dxt(theta)) ** 2 + CM * _dxt(theta) ** 2)
    )


@dataclass(frozen=True)
class Term:
    """One optional term of the functional.

    Attributes
    ----------
    name : str
        Its name (a key of :data:`TERMS`).
    energy : str
        ``"kinetic"`` (added to ``T``) or ``"strain"`` (added to ``U``).
    symbols : tuple of sympy.Symbol
        The data it introduces (beyond the paper's beam parameters).
    build : callable
        Returns its energy density per unit length (module docstring).
    source : str
        Where the term is stated.
    """

    name: str
    energy: str
    symbols: tuple[sp.Symbol, ...]
    build: Callable[[], sp.Expr]
    source: str


#: The optional terms, by name.
TERMS: Mapping[str, Term] = MappingProxyType(
    {
        "mass_centre": Term("mass_centre", "kinetic", (zG,), _mass_centre, "Vlasov 1961, Ch. V"),
        "axial_force": Term(
            "axial_force", "strain", (N, A), _axial_force, "Timoshenko & Gere 1961, Sec. 5.3"
        ),
        "rotary_inertia": Term(
            "rotary_inertia",
            "kinetic",
            (varrho,),
            _rotary_inertia,
            "Rayleigh 1877, Sec. 186; Vlasov 1961, Ch. V",
        ),
    }
)


def check_names(names: Iterable[str]) -> frozenset[str]:
    """Return ``names`` as a frozenset, or raise ``KeyError`` naming an unknown term."""
    out = frozenset(names)
    for name in out:
        if name not in TERMS:
            raise KeyError(name)
    return out


def kinetic_density(names: Iterable[str]) -> sp.Expr:
    """Return the sum of the kinetic densities of the terms ``names`` (0 for none)."""
    chosen = check_names(names)
    return sp.Add(*(TERMS[s].build() for s in sorted(chosen) if TERMS[s].energy == "kinetic"))


def strain_density(names: Iterable[str]) -> sp.Expr:
    """Return the sum of the strain densities of the terms ``names`` (0 for none)."""
    chosen = check_names(names)
    return sp.Add(*(TERMS[s].build() for s in sorted(chosen) if TERMS[s].energy == "strain"))
