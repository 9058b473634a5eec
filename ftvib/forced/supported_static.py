r"""Static response of a beam on any supports to a force ``P`` and torque ``e P`` at ``x = a``.

The reference of the dynamic amplification on supports other than the paper's forks.  The
exact static stiffness ``K(0)`` of each member (:mod:`ftvib.free.supports.member`, the
dynamic stiffness at ``omega = 0``; for bending the Hermite beam element's, exactly) is
assembled on nodes at the supports and at the section ``x``, with the supports' fixed dofs
removed as in :func:`ftvib.free.supports.count.make_mesh`.  By Maxwell-Betti reciprocity
(the static operator is symmetric) the response at ``x`` to a unit load at ``a`` is the
response at ``a`` to the conjugate unit load at ``x``:

* ``w(x; P at a) = P w(a; unit force at x)``,
* ``theta(x; e P at a) = e P theta(a; unit torque at x)``,
* ``v(x; e P at a) = e P theta(a; unit lateral force at x)``,

so three solves ``K(0) d = f`` give the influence lines, and each is evaluated anywhere inside
an element by its state, ``y(s) = expm(A(0) s) y(0)`` with ``y(0)`` from the element's end
displacements, as for the modes (:mod:`ftvib.free.supports.modes`): exact, with no short
element near the load.  The largest response over the load positions is sampled and refined
as :func:`ftvib.forced.static.static_extremes` does.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from ftvib.forced.extremes import minimise_bracketed
from ftvib.free.sine_modes import beam_args
from ftvib.free.supports.member import BLOCK_DOFS, member_model
from ftvib.model.beam import Beam
from ftvib.model.supports import FIXED, Supports

#: Relative distance below which the section is taken at a support (no element shorter).
MERGE = 1e-6

#: Load positions sampled per span for the static extremes.
POSITIONS_PER_SPAN = 201


@dataclass(frozen=True)
class InfluenceLine:
    """A static field of one block along the beam, from its elements' start states."""

    nodes: np.ndarray
    A: np.ndarray
    starts: np.ndarray
    index: int

    def __call__(self, a: float) -> float:
        """Return the field (state component ``index``) at ``a``."""
        return float(self.at(np.array([a]))[0])

    def at(self, a: np.ndarray) -> np.ndarray:
        """Return the field at the positions ``a`` (one batched ``expm``)."""
        e = np.clip(np.searchsorted(self.nodes, a, side="right") - 1, 0, self.nodes.size - 2)
        T = scipy.linalg.expm(self.A[None] * (a - self.nodes[e])[:, None, None])
        return np.einsum("aj,aj->a", T[:, self.index, :], self.starts[e])


def _nodes(supports: Supports, x: float) -> np.ndarray:
    edges = [0.0, *supports.piers, supports.length]
    if min(abs(x - q) for q in edges) > MERGE * supports.length:
        edges.append(x)
    return np.array(sorted(edges))


def _lines(
    beam: Beam, supports: Supports, block: str, x: float, loads: dict[str, tuple[str, str]]
) -> dict[str, InfluenceLine]:
    """Influence lines of ``block``: ``loads[name] = (load, field)``, a unit ``load`` at ``x``."""
    model = member_model(block, beam_args(beam))
    names = BLOCK_DOFS[block]
    per = len(names)
    nodes = _nodes(supports, x)
    n = per * nodes.size
    A = model.state_matrix(0.0)
    K = np.zeros((n, n))
    for e, h in enumerate(np.diff(nodes)):
        K[per * e : per * (e + 2), per * e : per * (e + 2)] += model.stiffness(0.0, float(h))
    fixed = {names.index(c) for c in FIXED[supports.left] if c in names}
    fixed |= {per * (nodes.size - 1) + names.index(c) for c in FIXED[supports.right] if c in names}
    values = [i for i, c in enumerate(names) if c in ("w", "v", "theta")]
    for pier in supports.piers:
        fixed |= {per * int(np.argmin(np.abs(nodes - pier))) + i for i in values}
    free = np.array([d for d in range(n) if d not in fixed])
    at = int(np.argmin(np.abs(nodes - x)))
    states = {"w": 0, "v": 0, "theta": 4}
    out = {}
    for name, (load, field) in loads.items():
        f = np.zeros(n)
        f[per * at + names.index(load)] = 1.0
        d = np.zeros(n)
        d[free] = np.linalg.solve(K[np.ix_(free, free)], f[free])
        starts = []
        for e, h in enumerate(np.diff(nodes)):
            bottom = np.vstack([model.D, model.D @ scipy.linalg.expm(A * h)])
            starts.append(np.linalg.solve(bottom, d[per * e : per * (e + 2)]))
        out[name] = InfluenceLine(nodes, A, np.array(starts), states[field])
    return out


def influence_lines(beam: Beam, supports: Supports, x: float) -> dict[str, InfluenceLine]:
    """Return ``{q: line}``: ``line(a)`` is ``q`` at ``x`` per unit ``P`` (w) or ``e P`` at ``a``."""
    return {
        **_lines(beam, supports, "vertical", x, {"w": ("w", "w")}),
        **_lines(beam, supports, "coupled", x, {"v": ("v", "theta"), "theta": ("theta", "theta")}),
    }


def supported_static(
    beam: Beam, supports: Supports, P: float, e: float, x: float, a: float
) -> dict[str, float]:
    """Return the static ``{"w", "v", "theta"}`` at ``x`` for ``P``, ``e P`` at ``a`` (m, m, rad)."""
    lines = influence_lines(beam, supports, x)
    return {q: (P if q == "w" else e * P) * line(a) for q, line in lines.items()}


def supported_static_extremes(
    beam: Beam, supports: Supports, P: float, e: float, x: float
) -> dict[str, dict[str, float]]:
    """Return ``{q: {"value", "x_load"}}``: the static extreme of largest magnitude over ``a``."""
    lines = influence_lines(beam, supports, x)
    starts = (0.0, *supports.piers)
    grid = np.unique(
        np.concatenate(
            [
                np.linspace(s, s + span, POSITIONS_PER_SPAN)
                for s, span in zip(starts, supports.spans, strict=True)
            ]
        )
    )
    out = {}
    for q, line in lines.items():
        scale = P if q == "w" else e * P
        f = scale * line.at(grid)
        i = int(np.argmax(np.abs(f)))
        sign = 1.0 if f[i] >= 0 else -1.0
        lo, hi = float(grid[max(i - 1, 0)]), float(grid[min(i + 1, grid.size - 1)])

        def downhill(a: float, line: InfluenceLine = line, s: float = sign * scale) -> float:
            return -s * line(a)

        x_best, f_best = minimise_bracketed(downhill, lo, hi, 1e-10 * supports.length)
        if abs(f_best) < abs(f[i]):
            out[q] = {"value": float(f[i]), "x_load": float(grid[i])}
        else:
            out[q] = {"value": -sign * f_best, "x_load": x_best}
    return out
