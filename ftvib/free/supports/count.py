r"""The assembled exact dynamic stiffness of a supported beam, and the Wittrick-Williams count.

Wittrick & Williams (*Q. J. Mech. Appl. Math.* 24 (1971) 263-284): the number of natural
frequencies of a structure below a trial frequency ``omega`` is

.. math::

    J(\omega) = J_0(\omega) + s\{K(\omega)\},

where ``s{K}`` is the number of negative eigenvalues of the assembled exact dynamic stiffness
(its Sylvester inertia, here from the ``L D L^T`` factorisation of ``scipy.linalg.ldl``) and
``J_0`` the sum over the members of their natural frequencies below ``omega`` with both ends
clamped.  Each span is cut into equal pieces short enough that ``omega_max`` lies below the
first clamped-clamped frequency of every piece, so ``J_0 = 0`` for every ``omega <=
omega_max`` and ``K`` has no pole there.  The bounds used (:func:`clamped_lower_bound`) are
rigorous: for bending, ``omega_1 = (beta_1 / h)^2 sqrt(E J / m)`` with ``beta_1 = 4.730040...``
(Blevins 1979, Table 8-1; ``4.73`` is used, a lower bound); for the lateral-torsional block,
with ``u = v + zM theta`` (clamped when ``v`` and ``theta`` are), Rayleigh's quotient obeys
``U / T >= min(E Jz / (2 m), E CM / (2 m zM^2 + ThetaM)) (beta_1 / h)^4`` because
``U >= 1/2 int (E Jz u''^2 + E CM theta''^2)`` and ``v^2 <= 2 u^2 + 2 zM^2 theta^2``.

Supports (:mod:`ftvib.model.supports`) remove the fixed end displacements of the end nodes and
``w`` or ``v, theta`` at the intermediate forks; slopes and warping stay shared, i.e.
continuous.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import mpmath
import numpy as np
import scipy.linalg

from ftvib.free.supports.member import BLOCK_DOFS, MemberModel
from ftvib.model.beam import Beam
from ftvib.model.supports import FIXED, Supports

#: A lower bound of the first clamped-clamped ``beta l`` of a uniform beam (4.730040745...).
BETA1_CLAMPED = 4.73

#: Safety factor on the piece length (a piece's first clamped-clamped frequency is at least
#: ``SAFETY**2`` times the highest trial frequency).
SAFETY = 1.1


def clamped_lower_bound(beam: Beam, block: str, h: float) -> float:
    """Return a lower bound of the first clamped-clamped frequency (rad/s) of a piece of length ``h``."""
    if block == "vertical":
        ratio = beam.E * beam.Jy / beam.m
    else:
        ratio = min(
            beam.E * beam.Jz / (2 * beam.m),
            beam.E * beam.CM / (2 * beam.m * beam.zM**2 + beam.ThetaM),
        )
    return (BETA1_CLAMPED / h) ** 2 * math.sqrt(ratio)


@dataclass(frozen=True)
class Mesh:
    """The pieces of a beam valid up to ``omega_max`` for one block.

    Attributes
    ----------
    block : str
        ``"vertical"`` or ``"coupled"``.
    pieces : tuple of int
        Equal pieces in each span.
    omega_max : float
        Highest trial frequency for which ``J_0 = 0`` is guaranteed.
    free : numpy.ndarray
        The unconstrained global dofs (node-major, :data:`BLOCK_DOFS` per node).
    """

    block: str
    supports: Supports
    pieces: tuple[int, ...]
    omega_max: float
    free: np.ndarray

    @property
    def lengths(self) -> tuple[float, ...]:
        """Length of each piece, left to right."""
        return tuple(
            s / n for s, n in zip(self.supports.spans, self.pieces, strict=True) for _ in range(n)
        )


def make_mesh(beam: Beam, supports: Supports, block: str, omega_max: float) -> Mesh:
    """Cut each span into the fewest equal pieces that keep ``J_0 = 0`` up to ``omega_max``."""
    # clamped_lower_bound(h) = c / h^2: the longest admissible piece
    c = clamped_lower_bound(beam, block, 1.0)
    h_max = math.sqrt(c / (SAFETY**2 * max(omega_max, 1e-300)))
    pieces = tuple(max(1, math.ceil(s / h_max)) for s in supports.spans)
    names = BLOCK_DOFS[block]
    per = len(names)
    n_nodes = sum(pieces) + 1
    fixed = {names.index(c) for c in FIXED[supports.left] if c in names}
    fixed |= {per * (n_nodes - 1) + names.index(c) for c in FIXED[supports.right] if c in names}
    values = [i for i, c in enumerate(names) if c in FIXED["fork"]]  # intermediate forks
    node = 0
    for n in pieces[:-1]:
        node += n
        fixed |= {per * node + i for i in values}
    free = np.array([d for d in range(per * n_nodes) if d not in fixed], dtype=int)
    return Mesh(block, supports, pieces, float(omega_max), free)


def assembled(
    model: MemberModel, mesh: Mesh, omega: Any, spans: tuple[Any, ...] | None = None
) -> Any:
    """Return the assembled dynamic stiffness on the free dofs of ``mesh`` at ``omega``.

    ``spans`` (mpmath numbers) replaces the double span lengths of the mesh for the mpmath
    backend, so that its pieces add up to the spans at the working precision.
    """
    per = len(BLOCK_DOFS[mesh.block])
    n = per * (len(mesh.lengths) + 1)
    cache: dict[float, Any] = {}
    if model.backend == "numpy":
        K = np.zeros((n, n))
        for e, h in enumerate(mesh.lengths):
            if h not in cache:
                cache[h] = model.stiffness(omega, h)
            K[per * e : per * (e + 2), per * e : per * (e + 2)] += cache[h]
        return K[np.ix_(mesh.free, mesh.free)]
    Kmp = mpmath.zeros(n, n)
    exact = spans if spans is not None else tuple(mpmath.mpf(s) for s in mesh.supports.spans)
    pieces = [(i, s / p) for i, (s, p) in enumerate(zip(exact, mesh.pieces, strict=True))]
    lengths = [(i, h) for i, h in pieces for _ in range(mesh.pieces[i])]
    for e, (span_index, h) in enumerate(lengths):
        if span_index not in cache:
            cache[span_index] = model.stiffness(omega, h)
        Ke = cache[span_index]
        for i in range(2 * per):
            for j in range(2 * per):
                Kmp[per * e + i, per * e + j] += Ke[i, j]
    idx = [int(d) for d in mesh.free]
    return mpmath.matrix([[Kmp[i, j] for j in idx] for i in idx])


def negative_eigenvalues(K: np.ndarray) -> int:
    """Return ``s{K}``: the negative eigenvalues of symmetric ``K`` by Sylvester's law (``L D L^T``)."""
    _, d, _ = scipy.linalg.ldl(K, lower=True, hermitian=True)
    return int(np.sum(np.linalg.eigvalsh(d) < 0))


def count_below(model: MemberModel, mesh: Mesh, omega: float) -> int:
    """Return ``J(omega)``, the natural frequencies of the block below ``omega`` (module docstring).

    Raises
    ------
    ValueError
        If ``omega`` exceeds the mesh's ``omega_max`` (``J_0`` would not be known to be 0).
    """
    if omega > mesh.omega_max:
        raise ValueError(f"omega {omega} above the mesh's limit {mesh.omega_max}")
    return negative_eigenvalues(assembled(model, mesh, omega))
