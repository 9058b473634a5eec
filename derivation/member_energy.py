r"""The energy densities of a member as quadratic forms over the state of its jet.

With the state ``y = (w, w', w'', w''', v, ..., theta''')`` of :mod:`~ftvib.derivation.member`,
Vlasov's kinetic and strain energy densities of :mod:`~ftvib.derivation.energy` are quadratic
forms: for a motion ``y(x) q(t)``

.. math::

    \mathcal{T} = \tfrac12\,\dot q^2\; y^T M_y\, y, \qquad
    \mathcal{U} = \tfrac12\,q^2\; y^T K_y\, y,

with ``M_y`` (``m`` on ``w`` and ``v``, ``ThetaM`` on ``theta``) and ``K_y`` (``E Jy`` on
``w''``, ``E Jz`` on ``(v'' + zM theta'')^2``, ``E CM`` on ``theta''``, ``G Jd`` on ``theta'``)
the Hessians of the densities over the jet, read off the derivation's expressions by SymPy,
not typed.  The modal mass and stiffness of modes ``y_i, y_j`` are ``int y_i^T M_y y_j dx`` and
``int y_i^T K_y y_j dx``; the modes of a supported beam are orthogonal in both (Rayleigh;
Meirovitch, *Fundamentals of Vibrations*, 2001, Sec. 7.5).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ftvib.derivation.energy import kinetic_energy_density, strain_energy_density
from ftvib.derivation.member import FIELDS, ORDER
from ftvib.derivation.symbols import t, x


def _jet_symbols() -> list[sp.Symbol]:
    return list(sp.symbols(f"y0:{ORDER * len(FIELDS)}"))


def _hessian(density: sp.Expr, subs: list[tuple[sp.Expr, sp.Symbol]]) -> sp.ImmutableMatrix:
    names = _jet_symbols()
    form = sp.expand(density.subs(subs))
    return sp.ImmutableMatrix(sp.hessian(form, names))


@cache
def mass_operator() -> sp.ImmutableMatrix:
    """Return ``M_y``, the 12 x 12 Hessian of the kinetic energy density over the state."""
    names = _jet_symbols()
    subs = [(sp.Derivative(f, t), names[ORDER * i]) for i, f in enumerate(FIELDS)]
    return _hessian(kinetic_energy_density().doit(), subs)


@cache
def stiffness_operator() -> sp.ImmutableMatrix:
    """Return ``K_y``, the 12 x 12 Hessian of the strain energy density over the state."""
    names = _jet_symbols()
    # the highest derivatives first, so that a field is not replaced inside its derivatives
    subs = [
        (sp.diff(f, x, j) if j else f, names[ORDER * i + j])
        for i, f in enumerate(FIELDS)
        for j in reversed(range(ORDER))
    ]
    return _hessian(strain_energy_density().doit(), subs)
