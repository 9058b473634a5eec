r"""The exact dynamic stiffness of a uniform member, from the derived state-space form.

A member of length ``h`` in harmonic free vibration satisfies ``y' = A(omega) y``
(:mod:`ftvib.derivation.member`, from Eqs. 5a-c), so ``y(h) = expm(A h) y(0)``; its end
displacements are ``D y`` and their conjugate forces ``F y`` (the boundary terms of the energy,
:mod:`ftvib.derivation.boundary_terms`).  The nodal forces ``(-F y(0), F y(h))`` against the
nodal displacements ``(D y(0), D y(h))`` give the dynamic stiffness

.. math::

    K(\omega) = \begin{pmatrix} -F \\ F\,e^{A h}\end{pmatrix}
                \begin{pmatrix} D \\ D\,e^{A h}\end{pmatrix}^{-1},

symmetric, with ``K(0)`` the static stiffness (Wittrick & Williams, *Q. J. Mech. Appl. Math.*
24 (1971) 263-284).  ``A``, ``D`` and ``F`` come from the generated kernels ``member_state`` and
``member_ends``; ``expm`` is scipy's (double) or mpmath's (any precision).  The vertical block
``(w, w')`` and the lateral-torsional block ``(v, v', theta, theta')`` are uncoupled and
computed apart (:data:`BLOCKS`).  ``K`` has poles at the member's clamped-clamped frequencies
(where the lower matrix is singular); :mod:`ftvib.free.supports.count` keeps every member
below its first one.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import mpmath
import numpy as np
import scipy.linalg

from ftvib.codegen import kernel

#: Each block: its state components (of the 12 of ``y``) and its end displacements (of the 6).
BLOCKS: dict[str, tuple[tuple[int, ...], tuple[int, ...]]] = {
    "vertical": ((0, 1, 2, 3), (0, 1)),
    "coupled": ((4, 5, 6, 7, 8, 9, 10, 11), (2, 3, 4, 5)),
}

#: The end displacements of each block, named as in :data:`ftvib.model.supports.FIXED`.
BLOCK_DOFS: dict[str, tuple[str, ...]] = {
    "vertical": ("w", "dw"),
    "coupled": ("v", "dv", "theta", "dtheta"),
}


@dataclass(frozen=True)
class MemberModel:
    """The derived matrices of one block for one beam (numpy or mpmath numbers).

    Attributes
    ----------
    block : str
        ``"vertical"`` or ``"coupled"``.
    beam : tuple
        The packed beam arguments of the kernels.
    D, F : numpy.ndarray or mpmath.matrix
        End displacements and end forces over the block's state.
    backend : str
        ``"numpy"`` or ``"mpmath"``.
    """

    block: str
    beam: tuple[Any, ...]
    D: Any
    F: Any
    backend: str

    def state_matrix(self, omega: Any) -> Any:
        """Return the block of ``A(omega)`` (kernel ``member_state``)."""
        states = BLOCKS[self.block][0]
        flat = kernel("member_state", self.backend)(omega, self.beam)
        if self.backend == "numpy":
            return np.asarray(flat, dtype=float).reshape(12, 12)[np.ix_(states, states)]
        return mpmath.matrix([[flat[12 * i + j] for j in states] for i in states])

    def stiffness(self, omega: Any, h: Any) -> Any:
        """Return the member's dynamic stiffness at ``omega`` for length ``h`` (module docstring).

        The order of the rows is the block's end displacements at ``x = 0``, then at ``x = h``.
        """
        A = self.state_matrix(omega)
        if self.backend == "numpy":
            T = scipy.linalg.expm(A * h)
            top = np.vstack([-self.F, self.F @ T])
            bottom = np.vstack([self.D, self.D @ T])
            K = np.linalg.solve(bottom.T, top.T).T
            return 0.5 * (K + K.T)
        T = mpmath.expm(A * h)
        top = _stack(-self.F, self.F * T)
        bottom = _stack(self.D, self.D * T)
        K = top * mpmath.inverse(bottom)
        return (K + K.T) / 2


def _stack(a: Any, b: Any) -> Any:
    rows = [[a[i, j] for j in range(a.cols)] for i in range(a.rows)]
    rows += [[b[i, j] for j in range(b.cols)] for i in range(b.rows)]
    return mpmath.matrix(rows)


def member_model(block: str, beam: tuple[Any, ...], backend: str = "numpy") -> MemberModel:
    """Return the :class:`MemberModel` of ``block`` (``vertical``/``coupled``) for packed ``beam``."""
    states, dofs = BLOCKS[block]
    flat = kernel("member_ends", backend)(beam)
    if backend == "numpy":
        arr = np.asarray(flat, dtype=float)
        D = arr[:72].reshape(6, 12)[np.ix_(dofs, states)]
        F = arr[72:].reshape(6, 12)[np.ix_(dofs, states)]
    else:
        D = mpmath.matrix([[flat[12 * i + j] for j in states] for i in dofs])
        F = mpmath.matrix([[flat[72 + 12 * i + j] for j in states] for i in dofs])
    return MemberModel(block, beam, D, F, backend)
