r"""Orthogonality of the coupled modes, Eq. (15).

.. math::

    m \int_0^l Z_n Z_m \,dx + \Theta_M \int_0^l \Psi_n \Psi_m \,dx = 0
    \quad (n \ne m)

is the orthogonality of the modes in the kinetic energy ``T = 1/2 (m v_t^2 + ThetaM
theta_t^2)``.  The integrals are evaluated by Gauss-Legendre quadrature on any mode with
``v(x)`` (``Z``) and ``theta(x)`` (``Psi``) methods: the closed-form sine modes and the
determinant's null-vector modes (:mod:`ftvib.free.determinant.modes`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ftvib.free.determinant.modes import SineMode
from ftvib.free.sine_modes import coupled_modes
from ftvib.model.beam import Beam

#: Gauss-Legendre nodes on [0, l]: exact for polynomials of degree 2*NODES - 1, far more
#: than enough for products of sin(n pi x / l) with n up to ~30.
NODES = 128


def modal_inner_product(a: Any, b: Any, beam: Beam, nodes: int = NODES) -> float:
    """``m int Z_a Z_b dx + ThetaM int Psi_a Psi_b dx`` (kg m^2/rad^2 per unit amplitude)."""
    t, w = np.polynomial.legendre.leggauss(nodes)
    x = 0.5 * beam.span * (t + 1.0)
    w = 0.5 * beam.span * w
    return float(
        beam.m * np.sum(w * a.v(x) * b.v(x)) + beam.ThetaM * np.sum(w * a.theta(x) * b.theta(x))
    )


def orthogonality_matrix(modes: Sequence[Any], beam: Beam, nodes: int = NODES) -> np.ndarray:
    """Return the modal mass matrix normalised to unit diagonal: ``G_ij / sqrt(G_ii G_jj)``.

    Eq. (15) says the off-diagonal entries vanish; they are of the order of the rounding
    error of the mode shapes.
    """
    G = np.array([[modal_inner_product(a, b, beam, nodes) for b in modes] for a in modes])
    d = np.sqrt(np.diag(G))
    return G / np.outer(d, d)


def sine_modes(beam: Beam, count: int) -> list[SineMode]:
    """Return the ``count`` lowest closed-form coupled modes (ranked over all ``n`` and branches)."""
    modes = coupled_modes(beam, count)
    flat = sorted((modes.omega[i, j], i, j) for i in range(count) for j in range(2))[:count]
    return [
        SineMode(
            n=int(modes.n[i]),
            span=beam.span,
            v_part=float(modes.v_part[i, j]),
            theta_part=float(modes.theta_part[i, j]),
            omega=float(w),
        )
        for w, i, j in flat
    ]
