r"""Finite-element check of the moving-load response (paper, Eqs. 5a-c and 16).

An independent second method for the forced vibration of the paper's Sec. 2.3: instead of the
modal expansion (17)-(19) it discretises

.. math::

    E J_y w'''' + m \ddot w &= P\,\delta(x - c t), \\
    E J_z v'''' + E J_z z_M \vartheta'''' + m \ddot v &= 0, \\
    E C_S \vartheta'''' + E J_z z_M v'''' - G J_d \vartheta'' + \Theta_M \ddot\vartheta
        &= e P\,\delta(x - c t)

(Eq. 16, with ``CS = CM + zM**2 Jz``) with Hermite-cubic beam elements for ``w``, ``v`` and
``theta`` (warping included through the ``theta''`` curvature energy, consistent mass; see
:mod:`ftvib.checks.fe_assembly`) and integrates ``M u'' + K u = f(t)`` in time with Newmark's
average-acceleration method (``gamma = 1/2``, ``beta = 1/4``; Newmark, *J. Eng. Mech. Div.
ASCE* 85 (1959) 67-94; Bathe, *Finite Element Procedures*, 1996, Sec. 9.2.4), which is
unconditionally stable and second-order accurate.  The load is a force ``P`` on ``w`` and a
torque ``e P`` on ``theta`` at ``x = c t``, distributed to the dofs of the loaded element with
the Hermite shape functions (the consistent load of a point force), while ``0 <= c t <=
span``; it is zero afterwards.  Supports are forks (Eq. 12): end values of ``w, v, theta``
constrained, slopes free; or any ``[supports]`` (``supports=``, the constrained dofs of
:func:`~ftvib.checks.fe_assembly.support_dofs`, a node on each intermediate fork).

No modal closed form, sine series or Duhamel integral is used here; the only shared inputs
with the closed form are the beam and load data.  The vertical block ``(w, w')`` and the
lateral-torsional block ``(v, v', theta, theta')`` do not couple in ``K`` or ``M``, so they are
integrated separately (this is exact, not an approximation).

Optional Rayleigh damping ``C = a M + b K`` (beyond the paper): the equation becomes ``M u'' + C
u' + K u = f`` and Newmark's scheme takes the damping terms of Bathe 1996, Table 9.3.  Rayleigh
damping is exactly modal (every mode of ``K, M`` gets ``zeta = a / (2 omega) + b omega / 2``,
Chopra 2012, Ch. 11), so it checks the damped closed form of :mod:`ftvib.forced.series`.

Not covered: load mass/vehicle dynamics, second-order (``zM theta E Jy w''''``) terms
of Eq. (2), which the paper's Eqs. (4)-(5) also drop.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ftvib.checks.fe_assembly import (
    DOFS_PER_NODE,
    FIELD_OFFSET,
    assemble,
    constrained_dofs,
    hermite_shape,
    interpolation_rows,
    support_dofs,
)
from ftvib.model.beam import Beam, MovingLoad
from ftvib.model.errors import InputError
from ftvib.model.supports import FIXED, Supports

FIELDS = ("w", "v", "theta")


@dataclass(frozen=True)
class FemResult:
    """Time history of the finite-element moving-load response.

    Attributes
    ----------
    t : numpy.ndarray
        Times in s, ``t[k] = k * dt``, shape ``(n_t,)``.
    x_load : numpy.ndarray
        Load position ``c * t`` in m (beyond ``span`` once the load has left).
    w, v, theta : numpy.ndarray
        Vertical deflection (m), lateral deflection of the centroid (m) and rotation (rad) at
        ``x_out``; shape ``(n_t,)`` for a scalar ``x_out``, ``(n_t, len(x_out))`` otherwise.
    x_out : float or numpy.ndarray
        Output position(s) in m.
    n_elements, steps_per_pass : int
        Mesh and time-step options used (``dt = span / (speed * steps_per_pass)``).
    t_after_exit : float
        Requested free-vibration time after the load leaves (s).
    dt : float
        Time step in s.
    """

    t: np.ndarray
    x_load: np.ndarray
    w: np.ndarray
    v: np.ndarray
    theta: np.ndarray
    x_out: float | np.ndarray
    n_elements: int
    steps_per_pass: int
    t_after_exit: float
    dt: float


def fe_properties(beam: Beam) -> dict[str, float]:
    """Return the rigidities and inertias as the keywords of ``element_matrices``."""
    return {
        "EJy": beam.E * beam.Jy,
        "EJz": beam.E * beam.Jz,
        "ECM": beam.E * beam.CM,
        "GJd": beam.G * beam.Jd,
        "zM": beam.zM,
        "m": beam.m,
        "ThetaM": beam.ThetaM,
    }


def _check_int(value: object, field: str, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise InputError(field, f"must be an integer >= {minimum}")
    return int(value)


def _check_positions(x: object, span: float, field: str) -> np.ndarray:
    arr = np.atleast_1d(np.asarray(x, dtype=float))
    if arr.ndim != 1 or arr.size == 0 or not np.all(np.isfinite(arr)):
        raise InputError(field, "must be a finite position or a 1-D sequence of positions")
    if np.any(arr < 0.0) or np.any(arr > span):
        raise InputError(field, f"must lie in [0, span] = [0, {span:g}] m")
    return arr


def fem_matrices(
    beam: Beam, n_elements: int, supports: Supports | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Stiffness and mass matrices of the supported beam, constrained dofs removed.

    Parameters
    ----------
    beam : Beam
        The beam (SI units).
    n_elements : int
        Number of equal Hermite-cubic elements (``>= 2``).
    supports : Supports, optional
        End supports and spans (:func:`ftvib.checks.fe_assembly.support_dofs`); every
        intermediate fork must fall on a node.  Default: the paper's forks on one span.

    Returns
    -------
    K, M : numpy.ndarray
        Symmetric ``(n_free, n_free)`` matrices, ``n_free = 6 n_elements``: the Hessians of
        the strain and kinetic energies of :mod:`ftvib.checks.fe_assembly` (Eqs. 5a-c).
    free_dofs : numpy.ndarray
        For each row of ``K``, its global dof ``6 * node + c`` (ascending), where the
        component ``c`` is ``0: w, 1: w', 2: v, 3: v', 4: theta, 5: theta'``.
    dof_index : numpy.ndarray
        Integer array of shape ``(n_elements + 1, 6)``: the row of ``K`` holding component
        ``c`` of node ``i``, or ``-1`` if that dof is constrained (the end values of ``w``,
        ``v``, ``theta``).
    """
    n = _check_int(n_elements, "n_elements", 2)
    K, M = assemble(beam.span, n, **fe_properties(beam))
    fixed = constrained_dofs(n) if supports is None else _support_dofs(beam, n, supports)
    free = np.setdiff1d(np.arange(K.shape[0]), fixed)
    dof_index = -np.ones(K.shape[0], dtype=int)
    dof_index[free] = np.arange(free.size)
    return (
        K[np.ix_(free, free)],
        M[np.ix_(free, free)],
        free,
        dof_index.reshape(n + 1, DOFS_PER_NODE),
    )


def _support_dofs(beam: Beam, n: int, supports: Supports) -> np.ndarray:
    """Return the constrained dofs of ``supports`` on ``n`` equal elements (piers on nodes)."""
    h = beam.span / n
    piers = []
    for pier in supports.piers:
        node = round(pier / h)
        if abs(node * h - pier) > 1e-9 * beam.span:
            raise InputError("n_elements", f"puts no node on the support at {pier:g} m")
        piers.append(node)
    return support_dofs(n + 1, FIXED[supports.left], FIXED[supports.right], piers)


def fem_static(
    beam: Beam,
    P: float,
    e: float,
    x_load: float,
    x_out: float,
    *,
    n_elements: int = 40,
) -> dict[str, float]:
    """Return the static solution ``K u = f`` for a force ``P`` and torque ``e P`` at ``x_load``.

    Parameters
    ----------
    beam : Beam
        The beam.
    P, e : float
        Force in N and eccentricity in m (torque ``e P`` about the shear centre, Eq. 16c).
    x_load, x_out : float
        Load and output positions in m, in ``[0, span]``.
    n_elements : int, optional
        Number of elements.

    Returns
    -------
    dict
        ``{"w": ..., "v": ..., "theta": ...}`` at ``x_out`` (m, m, rad).
    """
    K, _, free, _ = fem_matrices(beam, n_elements)
    xl = _check_positions(x_load, beam.span, "x_load")
    xo = _check_positions(x_out, beam.span, "x_out")
    if xl.size != 1 or xo.size != 1:
        raise InputError("x_load", "fem_static takes one load and one output position")
    f_full = P * interpolation_rows(beam.span, n_elements, xl, "w")[0]
    f_full += e * P * interpolation_rows(beam.span, n_elements, xl, "theta")[0]
    u = np.linalg.solve(K, f_full[free])
    return {
        name: float(interpolation_rows(beam.span, n_elements, xo, name)[0, free] @ u)
        for name in FIELDS
    }


def _newmark(
    K: np.ndarray,
    M: np.ndarray,
    dt: float,
    load_rows: np.ndarray,
    load_values: np.ndarray,
    R: np.ndarray,
    C: np.ndarray | None = None,
) -> np.ndarray:
    """Newmark average acceleration for ``M a + C v + K u = f(t)`` from rest; returns ``R u(t_k)``.

    Parameters
    ----------
    K, M : numpy.ndarray
        ``(n, n)`` symmetric positive definite matrices.
    dt : float
        Time step.
    load_rows : numpy.ndarray
        ``(n_t, 4)`` integer rows carrying the load at step ``k``; the value ``n`` means a
        constrained dof (no contribution).
    load_values : numpy.ndarray
        ``(n_t, 4)`` load components at those rows.
    R : numpy.ndarray
        ``(n_out, n)`` output rows.
    C : numpy.ndarray, optional
        ``(n, n)`` damping matrix (default none).

    Returns
    -------
    numpy.ndarray
        ``(n_t, n_out)`` outputs.

    Notes
    -----
    With ``a0 = 4/dt**2`` and ``a2 = 4/dt`` (Bathe 1996, Table 9.3): ``(K + a0 M) u_{k+1} =
    f_{k+1} + M (a0 u_k + a2 v_k + a_k)``, ``a_{k+1} = a0 (u_{k+1} - u_k) - a2 v_k - a_k``,
    ``v_{k+1} = v_k + dt/2 (a_k + a_{k+1})``.  With damping, ``a1 = 2/dt`` adds ``a1 C`` to the
    effective stiffness and ``C (a1 u_k + v_k)`` to the right side (``a4 = 1``, ``a5 = 0``
    for ``gamma = 1/2, beta = 1/4``).  The effective stiffness is inverted once.
    """
    n = K.shape[0]
    a0 = 4.0 / dt**2
    a1 = 2.0 / dt
    a2 = 4.0 / dt
    Keff = K + a0 * M if C is None else K + a0 * M + a1 * C
    Kinv = np.linalg.inv(Keff)
    Kinv_ext = np.hstack([Kinv, np.zeros((n, 1))])
    S = Kinv @ M
    SC = None if C is None else Kinv @ C
    n_t = load_rows.shape[0]
    out = np.empty((n_t, R.shape[0]))
    f0 = np.zeros(n + 1)
    np.add.at(f0, load_rows[0], load_values[0])
    u = np.zeros(n)
    vel = np.zeros(n)
    acc = np.linalg.solve(M, f0[:n])  # initial equilibrium with u = v = 0
    out[0] = R @ u
    for k in range(1, n_t):
        u_new = S @ (a0 * u + a2 * vel + acc) + Kinv_ext[:, load_rows[k]] @ load_values[k]
        if SC is not None:
            u_new += SC @ (a1 * u + vel)
        acc_new = a0 * (u_new - u) - a2 * vel - acc
        vel = vel + 0.5 * dt * (acc + acc_new)
        u, acc = u_new, acc_new
        out[k] = R @ u
    return out


def fem_response(
    beam: Beam,
    load: MovingLoad,
    *,
    x_out: float | np.ndarray | None = None,
    n_elements: int = 40,
    steps_per_pass: int = 2000,
    t_after_exit: float = 0.0,
    rayleigh: tuple[float, float] | None = None,
    supports: Supports | None = None,
) -> FemResult:
    """Finite-element/Newmark response to a moving eccentric force (Eq. 16).

    Parameters
    ----------
    beam : Beam
        The beam.
    load : MovingLoad
        Force ``P`` (N), eccentricity ``e`` (m) and speed ``c`` (m/s).
    x_out : float or array_like, optional
        Output position(s) in m; default midspan.  Values between nodes are interpolated with
        the Hermite shape functions.
    n_elements : int, optional
        Number of equal elements (``>= 2``).
    steps_per_pass : int, optional
        Time steps while the load crosses the span; ``dt = span / (c * steps_per_pass)``.
    t_after_exit : float, optional
        Free-vibration time after the load has left, in s (rounded up to whole steps).
    rayleigh : (float, float), optional
        Rayleigh coefficients ``(a, b)`` (1/s, s) of ``C = a M + b K``
        (:attr:`ftvib.forced.damping.Damping.coefficients`); default undamped.
    supports : Supports, optional
        End supports and spans (:func:`fem_matrices`); default the paper's forks.

    Returns
    -------
    FemResult
    """
    if rayleigh is not None:
        ra, rb = (float(v) for v in rayleigh)
        if not (math.isfinite(ra) and math.isfinite(rb) and ra >= 0 and rb >= 0):
            raise InputError("rayleigh", "must be two finite coefficients a, b >= 0")
    n = _check_int(n_elements, "n_elements", 2)
    steps = _check_int(steps_per_pass, "steps_per_pass", 1)
    if not math.isfinite(t_after_exit) or t_after_exit < 0.0:
        raise InputError("t_after_exit", "must be a finite time >= 0")
    span = beam.span
    scalar_out = x_out is None or np.ndim(x_out) == 0
    xo = _check_positions(0.5 * span if x_out is None else x_out, span, "x_out")

    K, M, free, dof_index = fem_matrices(beam, n, supports)
    h = span / n
    dt = span / (load.speed * steps)
    n_extra = math.ceil(t_after_exit / dt - 1e-9) if t_after_exit > 0.0 else 0
    t = np.arange(steps + n_extra + 1) * dt
    x_load = load.speed * t
    on = np.arange(t.size) <= steps  # the load is on the span for 0 <= c t <= span
    elem = np.clip(np.floor(np.minimum(x_load, span) / h).astype(int), 0, n - 1)
    xi = np.minimum(x_load, span) / h - elem
    shape = hermite_shape(xi, h) * on[:, None]

    blocks = {"w": ("w",), "vtheta": ("v", "theta")}
    amplitude = {"w": load.P, "theta": load.e * load.P}
    results: dict[str, np.ndarray] = {}
    for block_fields in blocks.values():
        comps = [FIELD_OFFSET[f] + s for f in block_fields for s in (0, 1)]
        rows = np.sort(dof_index[:, comps].ravel())
        rows = rows[rows >= 0]
        nb = rows.size
        to_block = -np.ones(free.size + 1, dtype=int)
        to_block[rows] = np.arange(nb)
        to_block[-1] = nb  # constrained dof -> zero column
        loaded = block_fields[0] if block_fields == ("w",) else "theta"
        c = FIELD_OFFSET[loaded]
        node_i = dof_index[elem][:, [c, c + 1]]
        node_j = dof_index[elem + 1][:, [c, c + 1]]
        load_rows = to_block[np.hstack([node_i, node_j])]  # -1 (constrained) maps to nb
        load_values = amplitude[loaded] * shape
        R = np.vstack([interpolation_rows(span, n, xo, f)[:, free][:, rows] for f in block_fields])
        Kb, Mb = K[np.ix_(rows, rows)], M[np.ix_(rows, rows)]
        Cb = None if rayleigh is None else ra * Mb + rb * Kb
        out = _newmark(Kb, Mb, dt, load_rows, load_values, R, Cb)
        for i, f in enumerate(block_fields):
            results[f] = out[:, i * xo.size : (i + 1) * xo.size]

    def shaped(a: np.ndarray) -> np.ndarray:
        return a[:, 0].copy() if scalar_out else a

    return FemResult(
        t=t,
        x_load=x_load,
        w=shaped(results["w"]),
        v=shaped(results["v"]),
        theta=shaped(results["theta"]),
        x_out=float(xo[0]) if scalar_out else xo,
        n_elements=n,
        steps_per_pass=steps,
        t_after_exit=float(t_after_exit),
        dt=dt,
    )


def fem_extremes(
    beam: Beam,
    load: MovingLoad,
    n_elements: int,
    steps_per_pass: int,
    *,
    x_out: float | None = None,
) -> dict[str, float]:
    """Extremes of the midspan (or ``x_out``) response while the load is on the span.

    The paper's Table 1 columns: ``max w``, ``min v`` (the lateral deflection is negative
    for ``e zM > 0``) and ``max theta``.  Used by the convergence studies.

    Parameters
    ----------
    beam, load
        As in :func:`fem_response`.
    n_elements, steps_per_pass : int
        Mesh and time-step resolution.
    x_out : float, optional
        Output position; default midspan.

    Returns
    -------
    dict
        ``{"max_w": ..., "min_v": ..., "max_theta": ...}`` over ``0 <= c t <= span``.
    """
    if x_out is not None and np.ndim(x_out) != 0:
        raise InputError("x_out", "fem_extremes takes one output position")
    res = fem_response(
        beam, load, x_out=x_out, n_elements=n_elements, steps_per_pass=steps_per_pass
    )
    return {
        "max_w": float(np.max(res.w)),
        "min_v": float(np.min(res.v)),
        "max_theta": float(np.max(res.theta)),
    }
