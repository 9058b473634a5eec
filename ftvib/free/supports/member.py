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
``member_ends``; ``expm`` is scipy's (double) or mpmath's (any precision).  The backend
``arb`` gives ``A``, ``D`` and ``F`` as ball matrices of python-flint (Arb: every entry an
interval that contains the exact value), evaluated by the mpmath kernels, which are rational
in their arguments and so take Arb balls as they take mpmath numbers;
:mod:`ftvib.free.supports.transfer` builds the frequency determinant from them.  The vertical block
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
from flint import arb_mat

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
    D, F : numpy.ndarray, mpmath.matrix or flint.arb_mat
        End displacements and end forces over the block's state.
    backend : str
        ``"numpy"``, ``"mpmath"`` or ``"arb"`` (the mpmath kernels on Arb balls).
    """

    block: str
    beam: tuple[Any, ...]
    D: Any
    F: Any
    backend: str

    def state_matrix(self, omega: Any) -> Any:
        """Return the block of ``A(omega)`` (kernel ``member_state``)."""
        states = BLOCKS[self.block][0]
        backend = "numpy" if self.backend == "numpy" else "mpmath"
        flat = kernel("member_state", backend)(omega, self.beam)
        if self.backend == "numpy":
            return np.asarray(flat, dtype=float).reshape(12, 12)[np.ix_(states, states)]
        return _matrix(self.backend, _entries(flat, 0, states, states))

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


def _entries(
    flat: Any, offset: int, rows: tuple[int, ...], cols: tuple[int, ...]
) -> list[list[Any]]:
    """Return the ``rows x cols`` entries of the row-major 12-column matrix at ``flat[offset:]``."""
    return [[flat[offset + 12 * i + j] for j in cols] for i in rows]


def _matrix(backend: str, rows: list[list[Any]]) -> Any:
    """Return an mpmath matrix, or an Arb ball matrix for ``backend == "arb"``."""
    return arb_mat(rows) if backend == "arb" else mpmath.matrix(rows)


def _stack(a: Any, b: Any) -> Any:
    rows = [[a[i, j] for j in range(a.cols)] for i in range(a.rows)]
    rows += [[b[i, j] for j in range(b.cols)] for i in range(b.rows)]
    return mpmath.matrix(rows)


def member_model(block: str, beam: tuple[Any, ...], backend: str = "numpy") -> MemberModel:
    """Return the :class:`MemberModel` of ``block`` (``vertical``/``coupled``) for packed ``beam``.

    ``backend`` is ``"numpy"``, ``"mpmath"`` or ``"arb"`` (``beam`` of Arb balls, at the
    working precision of python-flint's ``ctx``).
    """
    states, dofs = BLOCKS[block]
    flat = kernel("member_ends", "numpy" if backend == "numpy" else "mpmath")(beam)
    if backend == "numpy":
        arr = np.asarray(flat, dtype=float)
        D = arr[:72].reshape(6, 12)[np.ix_(dofs, states)]
        F = arr[72:].reshape(6, 12)[np.ix_(dofs, states)]
    else:
        D = _matrix(backend, _entries(flat, 0, dofs, states))
        F = _matrix(backend, _entries(flat, 72, dofs, states))
    return MemberModel(block, beam, D, F, backend)
