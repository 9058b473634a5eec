r"""Finite-element natural frequencies of the beam on any end supports and spans.

The independent check of the exact frequencies for supports other than the paper's forks:
the Hermite-cubic elements of :mod:`ftvib.checks.fe_assembly` (the energies whose
Euler-Lagrange equations are the paper's Eqs. 5a-c) with the support kinds of
:mod:`ftvib.model.supports` as constrained dofs (:func:`~ftvib.checks.fe_assembly.support_dofs`)
and a node on each intermediate fork of a continuous beam.  The generalised eigenproblem

.. math::

    K \phi = \omega^2 M \phi

splits exactly into the vertical block ``(w, w')`` and the lateral-torsional block
``(v, v', theta, theta')``, which do not couple in ``K`` or ``M``; each is solved by
``scipy.linalg.eigh``.  Hermite cubics with a consistent mass give eigenvalues from above,
with errors of order ``h^4`` (Strang & Fix, *An Analysis of the Finite Element Method*, 1973,
Sec. 6.3: ``h^{2(k+1-m)}`` for degree ``k = 3`` and a problem of order ``2m = 4``).

No sine mode, closed form or transfer matrix is used here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from ftvib.checks.beam_fe import fe_properties
from ftvib.checks.fe_assembly import COMPONENTS, DOFS_PER_NODE, assemble_elements, support_dofs
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.model.supports import FIXED, Supports

#: The components of each independent block of the eigenproblem.
BLOCKS: dict[str, tuple[str, ...]] = {
    "vertical": ("w", "dw"),
    "coupled": ("v", "dv", "theta", "dtheta"),
}

#: Most elements per span accepted.
MAX_ELEMENTS_PER_SPAN = 400


@dataclass(frozen=True)
class FemFrequencies:
    """The lowest finite-element natural frequencies of a supported beam.

    Attributes
    ----------
    vertical, coupled : numpy.ndarray
        Circular frequencies in rad/s, ascending: vertical bending ``w`` and coupled
        lateral-torsional ``(v, theta)``.
    supports : Supports
        The supports and spans of the mesh.
    n_per_span : int
        Equal elements in each span.
    """

    vertical: np.ndarray
    coupled: np.ndarray
    supports: Supports
    n_per_span: int


@dataclass(frozen=True)
class FemModes:
    """The lowest finite-element modes of one block, with unit modal mass (``phi^T M phi = 1``).

    Attributes
    ----------
    omega : numpy.ndarray
        Circular frequencies in rad/s, ascending.
    x : numpy.ndarray
        The node positions in m.
    nodal : numpy.ndarray
        Shape ``(modes, nodes, 6)``: the dof components of :data:`COMPONENTS` at each node
        (zero where the block has none or a support fixes them).
    """

    omega: np.ndarray
    x: np.ndarray
    nodal: np.ndarray


def mesh(supports: Supports, n_per_span: int) -> tuple[tuple[float, ...], tuple[int, ...]]:
    """Element lengths and the nodes of the intermediate forks: ``n_per_span`` equal elements a span."""
    lengths = tuple(length / n_per_span for length in supports.spans for _ in range(n_per_span))
    piers = tuple(n_per_span * i for i in range(1, len(supports.spans)))
    return lengths, piers


def supported_blocks(
    beam: Beam, supports: Supports, n_per_span: int
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Return the constrained stiffness and mass matrices of each block of :data:`BLOCKS`.

    Returns
    -------
    dict
        ``{"vertical": (K, M), "coupled": (K, M)}``, symmetric and, for a held beam, positive
        definite.
    """
    lengths, piers = mesh(supports, n_per_span)
    K, M = assemble_elements(lengths, **fe_properties(beam))
    out = {}
    for name, rows in _block_rows(supports, lengths, piers).items():
        out[name] = (K[np.ix_(rows, rows)], M[np.ix_(rows, rows)])
    return out


def _block_rows(
    supports: Supports, lengths: tuple[float, ...], piers: tuple[int, ...]
) -> dict[str, list[int]]:
    """Return the free global dofs of each block of :data:`BLOCKS`."""
    n_nodes = len(lengths) + 1
    fixed = set(support_dofs(n_nodes, FIXED[supports.left], FIXED[supports.right], piers).tolist())
    out: dict[str, list[int]] = {}
    for name, components in BLOCKS.items():
        comps = [COMPONENTS.index(c) for c in components]
        rows = [
            DOFS_PER_NODE * node + c
            for node in range(n_nodes)
            for c in comps
            if DOFS_PER_NODE * node + c not in fixed
        ]
        out[name] = rows
    return out


def fem_modes(
    beam: Beam, supports: Supports, block: str, *, n_per_span: int = 16, count: int = 10
) -> FemModes:
    """Return the ``count`` lowest finite-element modes of ``block`` (eigenvectors of ``K, M``).

    Each mode is scaled to ``phi^T M phi = 1`` (``scipy.linalg.eigh``'s normalisation), the
    consistent-mass approximation of unit modal mass; its sign is left as ``eigh`` gives it.
    The arguments are checked by :func:`fem_frequencies`.
    """
    fem_frequencies(beam, supports, n_per_span=n_per_span, count=count)
    lengths, piers = mesh(supports, n_per_span)
    K, M = supported_blocks(beam, supports, n_per_span)[block]
    rows = _block_rows(supports, lengths, piers)[block]
    lam, vec = scipy.linalg.eigh(K, M, subset_by_index=[0, count - 1])
    n_nodes = len(lengths) + 1
    full = np.zeros((count, DOFS_PER_NODE * n_nodes))
    full[:, rows] = vec.T
    x = np.concatenate([[0.0], np.cumsum(lengths)])
    return FemModes(
        omega=np.sqrt(np.maximum(lam, 0.0)),
        x=x,
        nodal=full.reshape(count, n_nodes, DOFS_PER_NODE),
    )


def fem_frequencies(
    beam: Beam, supports: Supports | None = None, *, n_per_span: int = 16, count: int = 10
) -> FemFrequencies:
    """Return the ``count`` lowest vertical and coupled frequencies by finite elements.

    Parameters
    ----------
    beam : Beam
        The beam; its span must be the total length of ``supports``.
    supports : Supports, optional
        Default: the paper's forks on the one span ``beam.span``.
    n_per_span : int, optional
        Equal Hermite-cubic elements in each span (``2 .. 400``).
    count : int, optional
        Frequencies of each block (at most the block's free dofs).

    Raises
    ------
    InputError
        For a bad ``n_per_span`` or ``count``, or spans that do not add up to the span.
    """
    supports = supports if supports is not None else Supports(spans=(beam.span,))
    if abs(supports.length - beam.span) > 1e-12 * beam.span:
        raise InputError(
            "supports.spans", f"add up to {supports.length:g} m, not the span {beam.span:g} m"
        )
    if (
        isinstance(n_per_span, bool)
        or not isinstance(n_per_span, int)
        or not 2 <= n_per_span <= MAX_ELEMENTS_PER_SPAN
    ):
        raise InputError("n_per_span", f"must be an integer from 2 to {MAX_ELEMENTS_PER_SPAN}")
    blocks = supported_blocks(beam, supports, n_per_span)
    size = min(K.shape[0] for K, _ in blocks.values())
    if isinstance(count, bool) or not isinstance(count, int) or not 1 <= count <= size:
        raise InputError("count", f"must be an integer from 1 to {size} for this mesh")
    omegas = {}
    for name, (K, M) in blocks.items():
        lam = scipy.linalg.eigh(K, M, eigvals_only=True, subset_by_index=[0, count - 1])
        omegas[name] = np.sqrt(np.maximum(lam, 0.0))
    return FemFrequencies(
        vertical=omegas["vertical"],
        coupled=omegas["coupled"],
        supports=supports,
        n_per_span=n_per_span,
    )
