r"""Hermite-cubic finite elements of the thin-walled beam: element matrices and assembly.

The finite-element check (:mod:`ftvib.checks.beam_fe`, :mod:`ftvib.checks.fe_frequencies`) is
an independent *discretisation* of the energy functional of :mod:`ftvib.derivation.energy`
-- the functional whose Euler-Lagrange equations are the paper's Eqs. (5a-c) and (16) --,
not of their closed-form solution:

.. math::

    U = \tfrac12 \int_0^\ell \big[E J_y w''^2 + E J_z (v'' + z_M \vartheta'')^2
        + E C_M \vartheta''^2 + G J_d \vartheta'^2\big]\,dx, \qquad
    T = \tfrac12 \int_0^\ell \big[m \dot w^2 + m \dot v^2
        + \Theta_M \dot\vartheta^2\big]\,dx,

with the optional terms of :mod:`ftvib.derivation.terms` in force (a mass centre off S, a
constant axial force with Wagner's term, rotary and warping inertia).  Each of ``w``, ``v``,
``theta`` is interpolated with the same Hermite cubics (value and slope at each node), so an
element has 12 dofs; its stiffness, geometric stiffness and mass matrices are the Hessians of
the element's share of ``U`` and ``T`` in the nodal dofs, derived by SymPy
(:mod:`ftvib.derivation.elements`) and evaluated by the generated kernel ``fe_element``.  For
the paper's functional they are the standard matrices of Euler-Bernoulli beam elements
(Przemieniecki, *Theory of Matrix Structural Analysis*, 1968, Ch. 5 and 11; Cook et al.,
*Concepts and Applications of Finite Element Analysis*, 4th ed., 2002, Sec. 2.6, 11.3 and 18.4).

The terms in force are a :class:`~ftvib.model.terms.ModelTerms` (the ``[model]`` table:
``mass_centre``, ``axial_force`` with ``area``, ``density``); ``None`` is the paper's model.

Dof ordering
------------
Node ``i`` (at ``x = i * span / n_elements``, ``i = 0 .. n_elements``) owns the six global
dofs ``6*i + c`` with component ``c`` in :data:`COMPONENTS`:
``0: w, 1: w', 2: v, 3: v', 4: theta, 5: theta'``.

Other supports (:func:`support_dofs`) fix other dofs of the end nodes: a clamped end also
``w' = v' = theta' = 0`` (``theta'`` is the warping), a fork with warping restrained
``theta' = 0``, a free end none; the natural conditions of the variational problem (zero shear
force, bending moment, torque and bimoment where nothing is fixed) follow by themselves.  A
continuous beam is a mesh with a node on each intermediate fork (:func:`assemble_elements`).

Nothing here uses a modal or sine-series solution.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ftvib.codegen import kernel
from ftvib.free.model_modes import model_args
from ftvib.model.beam import Beam
from ftvib.model.terms import ModelTerms

#: The six dof components of a node, in their order inside the node's block of dofs.
COMPONENTS: tuple[str, ...] = ("w", "dw", "v", "dv", "theta", "dtheta")

#: Offset of the value dof of each field inside a node's block (the slope follows it).
FIELD_OFFSET: dict[str, int] = {"w": 0, "v": 2, "theta": 4}

#: Dofs per node.
DOFS_PER_NODE = 6


def hermite_shape(xi: np.ndarray | float, h: float) -> np.ndarray:
    """Hermite cubic shape functions at local coordinates ``xi = (x - x_i) / h`` (kernel ``fe_shape``).

    Parameters
    ----------
    xi : array_like
        Local coordinate(s) in ``[0, 1]``.
    h : float
        Element length.

    Returns
    -------
    numpy.ndarray
        Shape ``xi.shape + (4,)``: ``N1`` (value at node i), ``N2`` (slope at node i),
        ``N3`` (value at node i+1), ``N4`` (slope at node i+1)
        (:func:`ftvib.derivation.elements.hermite_shapes`).
    """
    s = np.asarray(xi, dtype=float)
    shapes = kernel("fe_shape")(s, h)
    return np.stack([np.broadcast_to(np.asarray(f, dtype=float), s.shape) for f in shapes], axis=-1)


def element_dofs(element: int, field: str) -> np.ndarray:
    """Global dofs ``[value_i, slope_i, value_i+1, slope_i+1]`` of ``field`` on an element."""
    c = FIELD_OFFSET[field]
    i = DOFS_PER_NODE * element + c
    j = DOFS_PER_NODE * (element + 1) + c
    return np.array([i, i + 1, j, j + 1])


def element_matrices(
    h: float, beam: Beam, model: ModelTerms | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Element stiffness, geometric stiffness and mass matrices (12 x 12), local order of :data:`COMPONENTS`.

    The local order is node i (w, w', v, v', theta, theta') then node i+1 (kernel
    ``fe_element``, derived in :mod:`ftvib.derivation.elements`).

    Parameters
    ----------
    h : float
        Element length.
    beam : Beam
        The beam (its span is not used).
    model : ModelTerms, optional
        The optional terms in force (module docstring); default none, the paper's model.

    Returns
    -------
    (Ke, Kge, Me) : tuple of numpy.ndarray
        ``Ke`` the Hessian of the element's ``U`` without the axial force, ``Kge`` its part
        per unit axial force (the stiffness with the axial force ``N`` is ``Ke + N Kge``),
        ``Me`` the Hessian of ``T`` in the dof rates.
    """
    packed = model_args(beam, model if model is not None else ModelTerms())
    out = np.asarray(kernel("fe_element")(h, packed), dtype=float)
    Ke, Kge, Me = out.reshape(3, 12, 12)
    return Ke, Kge, Me


def assemble(
    span: float, n_elements: int, beam: Beam, model: ModelTerms | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Assemble the full (unconstrained) stiffness and mass matrices of a uniform mesh.

    Parameters
    ----------
    span : float
        Beam length.
    n_elements : int
        Number of equal elements.
    beam, model
        As in :func:`element_matrices`.

    Returns
    -------
    (K, M) : tuple of numpy.ndarray
        Dense ``6 (n_elements + 1)`` square matrices in the global order of the module
        docstring; ``K`` includes the axial force's geometric stiffness.
    """
    return assemble_elements((span / n_elements,) * n_elements, beam, model)


def assemble_elements(
    lengths: Sequence[float],
    beam: Beam,
    model: ModelTerms | None = None,
    *,
    geometric: bool = False,
) -> tuple[np.ndarray, np.ndarray]:
    """Assemble the full (unconstrained) matrices of a mesh of elements of the given lengths.

    Node ``i`` sits at ``sum(lengths[:i])``; the dof order is that of the module docstring.
    Element matrices are computed once per distinct length.

    Parameters
    ----------
    lengths : sequence of float
        The element lengths.
    beam, model
        As in :func:`element_matrices`.
    geometric : bool, optional
        Return the geometric stiffness per unit axial force ``Kg`` in place of ``M``
        (buckling: ``K + N Kg`` singular).

    Returns
    -------
    (K, M) or (K, Kg) : tuple of numpy.ndarray
        Dense ``6 (len(lengths) + 1)`` square matrices; ``K`` includes the axial force's
        geometric stiffness ``N Kg`` (none without ``axial_force``).
    """
    n_dof = DOFS_PER_NODE * (len(lengths) + 1)
    axial = (model.axial_force if model is not None else None) or 0.0
    K = np.zeros((n_dof, n_dof))
    B = np.zeros((n_dof, n_dof))
    blocks: dict[float, tuple[np.ndarray, np.ndarray]] = {}
    for e, h in enumerate(lengths):
        if h not in blocks:
            Ke, Kge, Me = element_matrices(h, beam, model)
            blocks[h] = (Ke + axial * Kge if axial else Ke, Kge if geometric else Me)
        Ke, Be = blocks[h]
        sl = slice(DOFS_PER_NODE * e, DOFS_PER_NODE * (e + 2))
        K[sl, sl] += Ke
        B[sl, sl] += Be
    return K, B


def constrained_dofs(n_elements: int) -> np.ndarray:
    """Fork supports: the value dofs of ``w``, ``v``, ``theta`` at both end nodes.

    The slopes stay free, so the natural boundary condition of the variational problem gives
    ``w'' = v'' = theta'' = 0`` at the ends (paper, Eq. 12): simply supported in bending,
    free warping in torsion.
    """
    ends = (0, n_elements)
    return np.array(
        sorted(DOFS_PER_NODE * node + c for node in ends for c in FIELD_OFFSET.values())
    )


def support_dofs(
    n_nodes: int, left: Sequence[str], right: Sequence[str], piers: Sequence[int] = ()
) -> np.ndarray:
    """Return the constrained global dofs of a mesh with given end conditions and intermediate forks.

    Parameters
    ----------
    n_nodes : int
        Number of nodes of the mesh.
    left, right : sequence of str
        The components of :data:`COMPONENTS` fixed at the first and the last node
        (:data:`ftvib.model.supports.FIXED` of the support kind: ``("w", "v", "theta")`` for a
        fork, all six for a clamped end, none for a free end).
    piers : sequence of int
        Nodes of intermediate forks: ``w = v = theta = 0`` there, the slopes and the warping
        ``theta'`` continuous because they are one dof shared by both elements.

    Returns
    -------
    numpy.ndarray
        The constrained dofs, ascending.
    """
    index = {c: i for i, c in enumerate(COMPONENTS)}
    dofs = {index[c] for c in left}
    dofs |= {DOFS_PER_NODE * (n_nodes - 1) + index[c] for c in right}
    dofs |= {DOFS_PER_NODE * node + c for node in piers for c in FIELD_OFFSET.values()}
    return np.array(sorted(dofs), dtype=int)


def interpolation_rows(span: float, n_elements: int, x: np.ndarray, field: str) -> np.ndarray:
    """Rows ``R`` with ``field(x_k) = R[k] @ u`` for a full global dof vector ``u``.

    Parameters
    ----------
    span, n_elements
        The mesh.
    x : numpy.ndarray
        1-D positions in ``[0, span]``.
    field : {"w", "v", "theta"}
        The interpolated field.

    Returns
    -------
    numpy.ndarray
        Shape ``(len(x), 6 (n_elements + 1))``.
    """
    x = np.asarray(x, dtype=float)
    h = span / n_elements
    elem = np.clip(np.floor(x / h).astype(int), 0, n_elements - 1)
    xi = x / h - elem
    N = hermite_shape(xi, h)
    R = np.zeros((x.size, DOFS_PER_NODE * (n_elements + 1)))
    for k in range(x.size):
        R[k, element_dofs(int(elem[k]), field)] = N[k]
    return R
