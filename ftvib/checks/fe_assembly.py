r"""Hermite-cubic finite elements of the thin-walled beam: shape functions and assembly.

The finite-element check of the paper's moving-load response (:mod:`ftvib.checks.beam_fe`) discretises
the energy functionals whose Euler-Lagrange equations are the paper's Eqs. (5a-c) and (16):

.. math::

    U = \tfrac12 \int_0^\ell \big[E J_y w''^2 + E J_z (v'' + z_M \vartheta'')^2
        + E C_M \vartheta''^2 + G J_d \vartheta'^2\big]\,dx, \qquad
    T = \tfrac12 \int_0^\ell \big[m \dot w^2 + m \dot v^2
        + \Theta_M \dot\vartheta^2\big]\,dx .

Varying ``U`` gives ``E Jy w''''``, ``E Jz (v'''' + zM theta'''')`` and
``E CS theta'''' + E Jz zM v'''' - G Jd theta''`` with ``CS = CM + zM**2 Jz``, i.e. the
left-hand sides of Eqs. (5a-c).  Each of ``w``, ``v``, ``theta`` is interpolated with the
same Hermite cubics (value and slope at each node), so an element has 12 dofs and the matrices
below are the standard ones of Euler-Bernoulli beam elements (Przemieniecki, *Theory of Matrix
Structural Analysis*, 1968, Ch. 5 and 11; Cook et al., *Concepts and Applications of Finite
Element Analysis*, 4th ed., 2002, Sec. 2.6, 11.3 and 18.4):

* bending stiffness ``int N''^T N'' dx``  (:func:`bending_stiffness`),
* consistent mass ``int N^T N dx``  (:func:`consistent_mass`),
* "geometric" matrix ``int N'^T N' dx`` of the Saint-Venant term ``G Jd theta'^2``
  (:func:`slope_matrix`).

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

#: The six dof components of a node, in their order inside the node's block of dofs.
COMPONENTS: tuple[str, ...] = ("w", "dw", "v", "dv", "theta", "dtheta")

#: Offset of the value dof of each field inside a node's block (the slope follows it).
FIELD_OFFSET: dict[str, int] = {"w": 0, "v": 2, "theta": 4}

#: Dofs per node.
DOFS_PER_NODE = 6


def hermite_shape(xi: np.ndarray | float, h: float) -> np.ndarray:
    """Hermite cubic shape functions at local coordinates ``xi = (x - x_i) / h``.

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
        ``N3`` (value at node i+1), ``N4`` (slope at node i+1).
    """
    s = np.asarray(xi, dtype=float)
    s2 = s * s
    s3 = s2 * s
    return np.stack(
        [1.0 - 3.0 * s2 + 2.0 * s3, h * (s - 2.0 * s2 + s3), 3.0 * s2 - 2.0 * s3, h * (s3 - s2)],
        axis=-1,
    )


def bending_stiffness(h: float) -> np.ndarray:
    """``int_0^h N''^T N'' dx`` for Hermite cubics (multiply by ``E J`` for bending)."""
    return (
        np.array(
            [
                [12.0, 6.0 * h, -12.0, 6.0 * h],
                [6.0 * h, 4.0 * h * h, -6.0 * h, 2.0 * h * h],
                [-12.0, -6.0 * h, 12.0, -6.0 * h],
                [6.0 * h, 2.0 * h * h, -6.0 * h, 4.0 * h * h],
            ]
        )
        / h**3
    )


def consistent_mass(h: float) -> np.ndarray:
    """``int_0^h N^T N dx`` for Hermite cubics (multiply by ``m`` or ``ThetaM``)."""
    return (h / 420.0) * np.array(
        [
            [156.0, 22.0 * h, 54.0, -13.0 * h],
            [22.0 * h, 4.0 * h * h, 13.0 * h, -3.0 * h * h],
            [54.0, 13.0 * h, 156.0, -22.0 * h],
            [-13.0 * h, -3.0 * h * h, -22.0 * h, 4.0 * h * h],
        ]
    )


def slope_matrix(h: float) -> np.ndarray:
    """``int_0^h N'^T N' dx`` for Hermite cubics (multiply by ``G Jd`` for Saint-Venant torsion)."""
    return np.array(
        [
            [36.0, 3.0 * h, -36.0, 3.0 * h],
            [3.0 * h, 4.0 * h * h, -3.0 * h, -h * h],
            [-36.0, -3.0 * h, 36.0, -3.0 * h],
            [3.0 * h, -h * h, -3.0 * h, 4.0 * h * h],
        ]
    ) / (30.0 * h)


def element_dofs(element: int, field: str) -> np.ndarray:
    """Global dofs ``[value_i, slope_i, value_i+1, slope_i+1]`` of ``field`` on an element."""
    c = FIELD_OFFSET[field]
    i = DOFS_PER_NODE * element + c
    j = DOFS_PER_NODE * (element + 1) + c
    return np.array([i, i + 1, j, j + 1])


def element_matrices(
    h: float, *, EJy: float, EJz: float, ECM: float, GJd: float, zM: float, m: float, ThetaM: float
) -> tuple[np.ndarray, np.ndarray]:
    """Element stiffness and mass matrices (12 x 12) in the local order of :data:`COMPONENTS`.

    The local order is node i (w, w', v, v', theta, theta') then node i+1.  The stiffness is
    the Hessian of the element's share of ``U`` (module docstring), the mass that of ``T``.

    Returns
    -------
    (Ke, Me) : tuple of numpy.ndarray
    """
    kb = bending_stiffness(h)
    kg = slope_matrix(h)
    mm = consistent_mass(h)
    loc = {f: np.array([c, c + 1, c + 6, c + 7]) for f, c in FIELD_OFFSET.items()}
    Ke = np.zeros((12, 12))
    Me = np.zeros((12, 12))

    def add(A: np.ndarray, a: str, b: str, block: np.ndarray) -> None:
        A[np.ix_(loc[a], loc[b])] += block

    add(Ke, "w", "w", EJy * kb)
    add(Ke, "v", "v", EJz * kb)
    add(Ke, "v", "theta", EJz * zM * kb)
    add(Ke, "theta", "v", EJz * zM * kb)
    add(Ke, "theta", "theta", (ECM + EJz * zM * zM) * kb + GJd * kg)
    add(Me, "w", "w", m * mm)
    add(Me, "v", "v", m * mm)
    add(Me, "theta", "theta", ThetaM * mm)
    return Ke, Me


def assemble(span: float, n_elements: int, **properties: float) -> tuple[np.ndarray, np.ndarray]:
    """Assemble the full (unconstrained) stiffness and mass matrices of a uniform mesh.

    Parameters
    ----------
    span : float
        Beam length.
    n_elements : int
        Number of equal elements.
    **properties : float
        ``EJy, EJz, ECM, GJd, zM, m, ThetaM`` passed to :func:`element_matrices`.

    Returns
    -------
    (K, M) : tuple of numpy.ndarray
        Dense ``6 (n_elements + 1)`` square matrices in the global order of the module
        docstring.
    """
    return assemble_elements((span / n_elements,) * n_elements, **properties)


def assemble_elements(
    lengths: Sequence[float], **properties: float
) -> tuple[np.ndarray, np.ndarray]:
    """Assemble the full (unconstrained) matrices of a mesh of elements of the given lengths.

    Node ``i`` sits at ``sum(lengths[:i])``; the dof order is that of the module docstring.
    Element matrices are computed once per distinct length.

    Returns
    -------
    (K, M) : tuple of numpy.ndarray
        Dense ``6 (len(lengths) + 1)`` square matrices.
    """
    n_dof = DOFS_PER_NODE * (len(lengths) + 1)
    K = np.zeros((n_dof, n_dof))
    M = np.zeros((n_dof, n_dof))
    blocks: dict[float, tuple[np.ndarray, np.ndarray]] = {}
    for e, h in enumerate(lengths):
        if h not in blocks:
            blocks[h] = element_matrices(h, **properties)
        Ke, Me = blocks[h]
        sl = slice(DOFS_PER_NODE * e, DOFS_PER_NODE * (e + 2))
        K[sl, sl] += Ke
        M[sl, sl] += Me
    return K, M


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
