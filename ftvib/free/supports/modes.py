r"""Exact mode shapes of a supported beam from the null vectors of its dynamic stiffness.

At a certified natural frequency ``omega_k`` (:mod:`ftvib.free.supports.roots`) the assembled
exact dynamic stiffness ``K(omega_k)`` (:mod:`ftvib.free.supports.count`) is singular; its null
vector (the eigenvector of ``S K S`` whose eigenvalue is nearest zero, ``S = diag(K_ii(0))^-1/2``
balancing forces and moments) holds the end displacements ``d`` of
every piece.  On a piece of length ``h`` starting at ``x_p`` the state ``y`` of
:mod:`ftvib.derivation.member` solves ``y' = A(omega_k) y``, so

.. math::

    y(x_p) = \begin{pmatrix} D \\ D\,e^{A h}\end{pmatrix}^{-1}
             \begin{pmatrix} d(x_p) \\ d(x_p + h)\end{pmatrix}, \qquad
    y(x) = e^{A (x - x_p)}\, y(x_p) = V\,\mathrm{diag}\bigl(e^{\lambda (x - x_p)}\bigr)\,V^{-1} y(x_p),

with ``A = V diag(lambda) V^{-1}`` (numpy's ``eig``; ``A`` has distinct eigenvalues at
``omega > 0`` except at isolated coincidences, where ``V`` is ill-conditioned and the shape is
evaluated by ``scipy.linalg.expm`` instead).  Each field is then a sum of exponentials
``sum_k a_pk exp(lambda_k (x - x_p))`` on each piece, the form the modal load integral of
the moving load uses.  ``w, v, theta`` and their derivatives up to the third are components of
``y``.

Normalisation: unit modal mass ``int y^T M_y y dx = 1`` with the mass operator ``M_y`` derived
from the kinetic energy density (kernel ``member_energy``, :mod:`ftvib.derivation.member_energy`);
the sign makes the first lobe of the leading field positive (``w`` for the vertical block,
``theta`` for the coupled one, or ``v`` for a mode without rotation), as the sine modes of the
fork-supported span.  The integrals are Gauss-Legendre quadratures (:func:`energy_matrices`):
each span, where the modes are analytic, is cut into intervals and each interval gets
:data:`GAUSS_POINTS` nodes.  Two roots that coincide (a double root) share one null space; its
vectors are made mass-orthonormal.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

import numpy as np
import scipy.linalg

from ftvib.codegen import kernel
from ftvib.free.sine_modes import beam_args
from ftvib.free.supports.count import Mesh, assembled, make_mesh
from ftvib.free.supports.member import BLOCK_DOFS, BLOCKS, MemberModel, member_model
from ftvib.free.supports.roots import certified_frequencies
from ftvib.model.beam import Beam
from ftvib.model.supports import Supports

#: Gauss-Legendre nodes per quadrature interval.
GAUSS_POINTS = 24

#: Largest condition number of the eigenvectors ``V`` of ``A`` used for the exponential form.
MAX_CONDITION = 1e8

#: Index in a block's state of each field's value (its derivatives follow it).
FIELD_INDEX: dict[str, dict[str, int]] = {
    "vertical": {"w": 0},
    "coupled": {"v": 0, "theta": 4},
}


@dataclass(frozen=True)
class SupportedMode:
    """One exact mode of a supported beam, with unit modal mass.

    Attributes
    ----------
    rank : int
        Its rank among the block's frequencies (1 = lowest).
    omega : float
        Circular frequency in rad/s.
    block : str
        ``"vertical"`` (``w``) or ``"coupled"`` (``v, theta``).
    edges : numpy.ndarray
        The pieces' ends ``x_0 = 0 < x_1 < ... < x_P = L`` in m.
    lambdas : numpy.ndarray
        The eigenvalues of ``A(omega)`` (1/m, complex), or empty if ``V`` is ill-conditioned.
    modes : numpy.ndarray
        ``V`` (complex, state x exponent); empty with ``lambdas``.
    coeffs : numpy.ndarray
        ``V^{-1} y(x_p)`` per piece (complex, shape ``(P, state)``); empty with ``lambdas``.
    starts : numpy.ndarray
        ``y(x_p)`` per piece (real, shape ``(P, state)``).
    A : numpy.ndarray
        The block of the state matrix at ``omega``.
    """

    rank: int
    omega: float
    block: str
    edges: np.ndarray
    lambdas: np.ndarray
    modes: np.ndarray
    coeffs: np.ndarray
    starts: np.ndarray
    A: np.ndarray

    @property
    def length(self) -> float:
        """The beam's length in m."""
        return float(self.edges[-1])

    def piece(self, x: np.ndarray) -> np.ndarray:
        """Return the index of the piece holding each ``x`` (the last piece holds ``L``)."""
        return np.clip(np.searchsorted(self.edges, x, side="right") - 1, 0, len(self.edges) - 2)

    def state(self, x: np.ndarray | float) -> np.ndarray:
        """Return ``y(x)`` (shape ``(state,) + x.shape``): the fields and derivatives 0..3.

        Raises
        ------
        ValueError
            For an ``x`` outside ``[0, L]``.
        """
        xs = np.asarray(x, dtype=float)
        flat = xs.reshape(-1)
        tol = 1e-12 * self.length
        if flat.size and (flat.min() < -tol or flat.max() > self.length + tol):
            raise ValueError(f"x outside the beam [0, {self.length:g}] m")
        p = self.piece(flat)
        s = flat - self.edges[p]
        if not flat.size:
            y = np.zeros((self.A.shape[0], 0))
        elif self.lambdas.size:
            z = self.coeffs[p] * np.exp(np.outer(s, self.lambdas))
            y = (z @ self.modes.T).real.T
        else:
            y = np.stack(
                [
                    scipy.linalg.expm(self.A * si) @ self.starts[pi]
                    for si, pi in zip(s, p, strict=True)
                ],
                axis=1,
            )
        return y.reshape((y.shape[0],) + xs.shape)

    def derivative(self, x: np.ndarray | float, order: int = 0) -> tuple[np.ndarray, ...]:
        """Return ``(w, v, theta)`` differentiated ``order`` (0..3) times at ``x``.

        A field the block does not hold is zero.
        """
        if order not in range(4):
            raise ValueError("order must be 0, 1, 2 or 3")
        y = self.state(x)
        zero = np.zeros(y.shape[1:])
        index = FIELD_INDEX[self.block]
        return tuple(y[index[f] + order] if f in index else zero for f in ("w", "v", "theta"))

    def shape(self, x: np.ndarray | float) -> tuple[np.ndarray, ...]:
        """Return ``(w, v, theta)`` at ``x`` (m, m, rad per unit modal amplitude)."""
        return self.derivative(x, 0)

    def slope(self, x: np.ndarray | float) -> tuple[np.ndarray, ...]:
        """Return ``(w', v', theta')`` at ``x``."""
        return self.derivative(x, 1)


@cache
def energy_operators(beam: tuple[float, ...], block: str) -> tuple[np.ndarray, np.ndarray]:
    """Return the block's mass and stiffness operators ``M_y``, ``K_y`` (kernel ``member_energy``)."""
    states = BLOCKS[block][0]
    flat = np.asarray(kernel("member_energy", "numpy")(beam), dtype=float)
    M = flat[:144].reshape(12, 12)[np.ix_(states, states)]
    K = flat[144:].reshape(12, 12)[np.ix_(states, states)]
    return M, K


def quadrature(supports: Supports, intervals: int) -> tuple[np.ndarray, np.ndarray]:
    """Return Gauss-Legendre nodes and weights over the beam: each span in ``intervals`` parts.

    The modes are analytic inside each span (their third derivatives jump at the piers), so
    the rule converges geometrically with :data:`GAUSS_POINTS` nodes per part.
    """
    xi, wi = np.polynomial.legendre.leggauss(GAUSS_POINTS)
    nodes, weights = [], []
    start = 0.0
    for span in supports.spans:
        h = span / intervals
        for i in range(intervals):
            a = start + i * h
            nodes.append(a + 0.5 * h * (xi + 1.0))
            weights.append(0.5 * h * wi)
        start += span
    return np.concatenate(nodes), np.concatenate(weights)


def _intervals(modes: list[SupportedMode], supports: Supports) -> int:
    """Quadrature parts per span: twice the pieces of the finest mode's longest span."""
    pieces = max(len(m.edges) - 1 for m in modes)
    return max(2, 2 * math.ceil(pieces / len(supports.spans)))


def energy_matrices(
    beam: Beam, supports: Supports, modes: list[SupportedMode], intervals: int | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Return the modal mass and stiffness matrices ``int y_i^T M_y y_j`` and ``int y_i^T K_y y_j``.

    For exact modes with unit modal mass they are the identity and ``diag(omega^2)`` up to the
    quadrature's error (module docstring).  All ``modes`` must be of one block.
    """
    if not modes:
        return np.zeros((0, 0)), np.zeros((0, 0))
    block = modes[0].block
    M_y, K_y = energy_operators(beam_args(beam), block)
    x, wq = quadrature(supports, intervals or _intervals(modes, supports))
    Y = np.stack([m.state(x) for m in modes])  # (modes, state, points)
    mass = np.einsum("isq,st,jtq,q->ij", Y, M_y, Y, wq)
    stiffness = np.einsum("isq,st,jtq,q->ij", Y, K_y, Y, wq)
    return 0.5 * (mass + mass.T), 0.5 * (stiffness + stiffness.T)


def _null_space(model: MemberModel, mesh: Mesh, omega: float, size: int) -> np.ndarray:
    """Return ``size`` null vectors of ``K(omega)`` on the free dofs (columns, unscaled)."""
    K = assembled(model, mesh, omega)
    # the static diagonal: at omega a diagonal entry may itself be near zero
    diag = np.abs(np.diag(assembled(model, mesh, 0.0)))
    scale = 1.0 / np.sqrt(np.where(diag > 0, diag, 1.0))
    lam, vec = np.linalg.eigh(K * scale[:, None] * scale[None, :])
    order = np.argsort(np.abs(lam))[:size]
    return vec[:, order] * scale[:, None]


def _piece_starts(model: MemberModel, mesh: Mesh, A: np.ndarray, nodal: np.ndarray) -> np.ndarray:
    """Return ``y(x_p)`` of each piece from the nodal displacements (module docstring)."""
    per = len(BLOCK_DOFS[mesh.block])
    out = []
    for e, h in enumerate(mesh.lengths):
        T = scipy.linalg.expm(A * h)
        bottom = np.vstack([model.D, model.D @ T])
        out.append(np.linalg.solve(bottom, nodal[per * e : per * (e + 2)]))
    return np.array(out)


def _make_mode(
    rank: int, omega: float, mesh: Mesh, A: np.ndarray, starts: np.ndarray
) -> SupportedMode:
    edges = np.concatenate([[0.0], np.cumsum(mesh.lengths)])
    edges[-1] = mesh.supports.length
    lam, V = np.linalg.eig(A)
    if np.linalg.cond(V) > MAX_CONDITION:
        lam, V, coeffs = np.zeros(0, complex), np.zeros((0, 0), complex), np.zeros((0, 0), complex)
    else:
        coeffs = np.linalg.solve(V, starts.T.astype(complex)).T
    return SupportedMode(rank, omega, mesh.block, edges, lam, V, coeffs, starts, A)


def _scaled(mode: SupportedMode, factor: float) -> SupportedMode:
    coeffs = mode.coeffs * factor if mode.coeffs.size else mode.coeffs
    return SupportedMode(
        mode.rank,
        mode.omega,
        mode.block,
        mode.edges,
        mode.lambdas,
        mode.modes,
        coeffs,
        mode.starts * factor,
        mode.A,
    )


def _leading_sign(beam: Beam, mode: SupportedMode) -> float:
    """Return +-1: the first lobe of the leading field (module docstring) made positive."""
    x = np.linspace(0.0, mode.length, 2001)
    w, v, theta = mode.shape(x)
    if mode.block == "vertical":
        f = w
    elif math.sqrt(beam.ThetaM) * np.max(np.abs(theta)) > 1e-6 * math.sqrt(beam.m) * np.max(
        np.abs(v)
    ):
        f = theta
    else:
        f = v
    first = np.argmax(np.abs(f) >= 0.5 * np.max(np.abs(f)))
    return 1.0 if f[first] >= 0 else -1.0


def supported_modes(beam: Beam, supports: Supports, count: int, block: str) -> list[SupportedMode]:
    """Return the ``count`` lowest exact modes of ``block`` on ``supports``, unit modal mass.

    The arguments are those of :func:`~ftvib.free.supports.roots.certified_frequencies`,
    whose certified roots the modes belong to, in the same order.
    """
    model = member_model(block, beam_args(beam))
    freqs = certified_frequencies(beam, supports, block, count)
    out: list[SupportedMode] = []
    i = 0
    while i < len(freqs):
        # a multiple root: the frequencies of one certified interval share a null space
        group = [f for f in freqs[i:] if f.bracket == freqs[i].bracket]
        omega = group[0].omega
        mesh = make_mesh(beam, supports, block, group[0].bracket[1])
        A = model.state_matrix(omega)
        vectors = _null_space(model, mesh, omega, len(group))
        per = len(BLOCK_DOFS[block])
        raw = []
        for k, f in enumerate(group):
            nodal = np.zeros(per * (len(mesh.lengths) + 1))
            nodal[mesh.free] = vectors[:, k]
            raw.append(_make_mode(f.rank, f.omega, mesh, A, _piece_starts(model, mesh, A, nodal)))
        mass, _ = energy_matrices(beam, supports, raw)
        # mass-orthonormal: raw L^-T with mass = L L^T (a single mode: divide by sqrt(mass))
        L = np.linalg.cholesky(mass)
        T = np.linalg.inv(L).T
        for k, f in enumerate(group):
            starts = sum(T[j, k] * raw[j].starts for j in range(len(group)))
            mode = _make_mode(f.rank, f.omega, mesh, A, np.asarray(starts))
            out.append(_scaled(mode, _leading_sign(beam, mode)))
        i += len(group)
    return out
