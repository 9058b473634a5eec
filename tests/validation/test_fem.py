"""Validation of the finite-element/Newmark check (:mod:`ftvib.checks.beam_fe`) against closed forms.

Sources
-------
* Euler-Bernoulli static deflections: Timoshenko & Gere, *Mechanics of Materials*
  (simply supported beam, point load: ``P l^3 / (48 E J)`` at midspan for a midspan load;
  ``P b x (l^2 - b^2 - x^2) / (6 E J l)`` left of an off-centre load).
* Non-uniform torsion of a fork-supported beam under a midspan torque: Timoshenko & Gere,
  *Theory of Elastic Stability*, 2nd ed., 1961, Sec. 5.3 (Vlasov's equation
  ``E CM theta'''' - G Jd theta'' = m_x``); the solution is derived in
  :func:`theta_midspan_torque`.
* Free vibration: paper Eq. (7) for ``w``; for ``(v, theta)`` the sine modes are exact for
  the simply supported uniform beam, so each ``k = n pi / l`` gives the 2 x 2 problem of
  Eqs. (5b, c).
* Moving force on a simply supported beam: Fryba, *Vibration of Solids and Structures under
  Moving Loads*, Noordhoff, 1972, Sec. 1.3, Eq. (1.29) (series solution while the force is on
  the span).  For ``(v, theta)`` the same expansion over the coupled sine modes (the modal
  solution of Eq. 16 with the exact mode shapes of a uniform beam).

The sine series appear only here, as references; :mod:`ftvib.checks.beam_fe` uses none of them.

Coverage: static bending, static non-uniform torsion (warping- and Saint-Venant-dominated),
lateral coupling ``v = -zM theta`` in statics, the lowest vertical and coupled frequencies,
moving load on a plain beam at ``alpha = 0.2`` and ``0.5``, all speeds of the paper's Table 1
against the coupled series, mesh/step convergence, linearity and causality.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg
import scipy.optimize

from ftvib import MovingLoad, paper_beam
from ftvib.checks.beam_fe import fem_extremes, fem_matrices, fem_response, fem_static
from ftvib.model.beam import Beam
from ftvib.model.units import KP

P_PAPER = 1500.0 * KP  # the paper's light load, 1500 kp (Table 1)


# --------------------------------------------------------------------------- references


def theta_midspan_torque(beam: Beam, T: float) -> float:
    """Midspan rotation of a fork-supported beam under a midspan torque ``T``.

    ``E CM theta'''' - G Jd theta'' = T delta(x - l/2)`` with ``theta = theta'' = 0`` at the
    ends.  On ``0 < x < l/2`` the internal torque is ``T/2``:
    ``G Jd theta' - E CM theta''' = T/2``.  With ``k^2 = G Jd / (E CM)``, ``theta = B x +
    C sinh(k x)`` satisfies the end conditions; the torque equation gives ``B = T/(2 G Jd)``
    (the sinh terms cancel because ``E CM k^2 = G Jd``) and symmetry ``theta'(l/2) = 0`` gives
    ``C = -B / (k cosh(k l/2))``.  Hence
    ``theta(l/2) = T / (2 G Jd k) * (k l/2 - tanh(k l/2))``.
    """
    k = math.sqrt(beam.G * beam.Jd / (beam.E * beam.CM))
    a = k * beam.span / 2.0
    return T / (2.0 * beam.G * beam.Jd * k) * (a - math.tanh(a))


def coupled_sine_roots(beam: Beam, n: int) -> np.ndarray:
    """``omega^2`` of the two coupled ``(v, theta)`` modes with ``sin(n pi x / l)``."""
    k = n * math.pi / beam.span
    EJz, E = beam.E * beam.Jz, beam.E
    A = np.array(
        [
            [EJz * k**4, EJz * beam.zM * k**4],
            [EJz * beam.zM * k**4, E * beam.CS * k**4 + beam.G * beam.Jd * k**2],
        ]
    )
    return scipy.linalg.eigh(A, np.diag([beam.m, beam.ThetaM]), eigvals_only=True)


def sine_series_modes(
    beam: Beam, load: MovingLoad, n_terms: int = 400
) -> dict[str, tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
    """Midspan modal terms ``field(t) = sum C (sin(nu t) - r sin(om t))`` while loaded.

    ``w`` is Fryba's Eq. (1.29): ``w(l/2, t) = 2 P l^3 / (pi^4 E Jy) * sum_n sin(n pi/2)
    (sin(n Omega t) - (alpha/n) sin(omega_n t)) / (n^2 (n^2 - alpha^2))`` with
    ``Omega = pi c / l``, ``alpha = Omega / omega_1``, ``omega_n = n^2 omega_1``.  For
    ``(v, theta)``, each ``n`` has two modes ``(a_j, b_j) sin(n pi x/l)`` normalised to
    ``m a^2 + ThetaM b^2 = 1`` (modal mass ``l/2``); the modal force is
    ``e P b_j sin(n Omega t)``, so from rest ``q = F / (omega^2 - (n Omega)^2)
    (sin(n Omega t) - (n Omega / omega) sin(omega t))``.  Terms decay like ``n^-4``; 400 terms
    leave a truncation below 1e-8 relative.
    """
    l, c, P, e = beam.span, load.speed, load.P, load.e
    Omega = math.pi * c / l
    omega1 = (math.pi / l) ** 2 * math.sqrt(beam.E * beam.Jy / beam.m)
    alpha = Omega / omega1
    terms: dict[str, list[tuple[float, float, float, float]]] = {"w": [], "v": [], "theta": []}
    w0 = 2.0 * P * l**3 / (math.pi**4 * beam.E * beam.Jy)
    for n in range(1, n_terms + 1, 2):  # sin(n pi / 2) = 0 for even n
        s = (-1.0) ** ((n - 1) // 2)
        nu = n * Omega
        terms["w"].append((w0 * s / (n * n * (n * n - alpha**2)), nu, alpha / n, n * n * omega1))
        k = n * math.pi / l
        EJz = beam.E * beam.Jz
        A = np.array(
            [
                [EJz * k**4, EJz * beam.zM * k**4],
                [EJz * beam.zM * k**4, beam.E * beam.CS * k**4 + beam.G * beam.Jd * k**2],
            ]
        )
        lam, X = scipy.linalg.eigh(A, np.diag([beam.m, beam.ThetaM]))
        for j in range(2):
            a, b = X[:, j]
            om = math.sqrt(lam[j])
            q0 = (e * P * b / (l / 2.0)) / (om**2 - nu**2) * s
            terms["v"].append((a * q0, nu, nu / om, om))
            terms["theta"].append((b * q0, nu, nu / om, om))
    return {f: tuple(np.array(col) for col in zip(*rows, strict=True)) for f, rows in terms.items()}


def evaluate_modes(modes: tuple[np.ndarray, ...], t: np.ndarray) -> np.ndarray:
    """Sum the modal terms of :func:`sine_series_modes` at times ``t``."""
    C, nu, r, om = modes
    t = np.atleast_1d(np.asarray(t, dtype=float))[:, None]
    return (np.sin(nu * t) - r * np.sin(om * t)) @ C


def sine_series_midspan(
    beam: Beam, load: MovingLoad, t: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Midspan ``w, v, theta`` from the sine-mode expansion (while the load is on)."""
    modes = sine_series_modes(beam, load)
    return tuple(evaluate_modes(modes[f], t) for f in ("w", "v", "theta"))


def continuous_extreme(f, T: float, sign: float) -> float:
    """``max_t sign * f(t)`` over ``[0, T]`` for a scalar series ``f`` (grid + Brent)."""
    grid = np.linspace(0.0, T, 4001)
    y = sign * f(grid)
    k = int(np.argmax(y))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
    res = scipy.optimize.minimize_scalar(
        lambda s: -sign * float(f(np.array([s]))[0]),
        bounds=(lo, hi),
        method="bounded",
        options={"xatol": 1e-12 * T},
    )
    return sign * max(-res.fun, y[k])


def series_extremes(beam: Beam, load: MovingLoad) -> dict[str, float]:
    """Reference ``max w``, ``min v``, ``max theta`` at midspan over the passage."""
    T = beam.span / load.speed
    modes = sine_series_modes(beam, load)
    return {
        f"{kind}_{f}": continuous_extreme(
            lambda t, f=f: evaluate_modes(modes[f], t), T, 1.0 if kind == "max" else -1.0
        )
        for kind, f in (("max", "w"), ("min", "v"), ("max", "theta"))
    }


def block_rows(dof_index: np.ndarray, comps: list[int]) -> np.ndarray:
    rows = np.sort(dof_index[:, comps].ravel())
    return rows[rows >= 0]


def observed_orders(values: list[float]) -> list[float]:
    """``log2`` of successive change ratios of a refinement sequence."""
    d = np.abs(np.diff(values))
    return [math.log2(d[i] / d[i + 1]) for i in range(d.size - 1)]


# --------------------------------------------------------------------------- statics


@pytest.mark.parametrize("n_elements", [2, 10, 40])
def test_static_midspan_deflection_equals_pl3_over_48EJ(n_elements: int) -> None:
    """Timoshenko & Gere: ``w(l/2) = P l^3 / (48 E Jy)`` for a midspan point load."""
    beam = paper_beam()
    r = fem_static(beam, P_PAPER, 0.0, beam.span / 2, beam.span / 2, n_elements=n_elements)
    exact = P_PAPER * beam.span**3 / (48.0 * beam.E * beam.Jy)
    # Hermite cubics reproduce the piecewise-cubic exact solution of a point load at a node
    # exactly; 1e-10 is the round-off of a dense solve with condition number ~1e8.
    assert r["w"] == pytest.approx(exact, rel=1e-10)


def test_static_off_node_load_and_output_are_exact() -> None:
    """Timoshenko & Gere: ``w(x) = P b x (l^2 - b^2 - x^2) / (6 E J l)`` for ``x <= a``.

    The load at ``a = 31.5 m`` and the output at ``x = 12.3 m`` are both between nodes of a
    10-element mesh.  The consistent load makes nodal values and slopes exact for
    Euler-Bernoulli elements, and the exact solution is cubic inside each unloaded element,
    so the Hermite interpolation is exact there too.
    """
    beam = paper_beam()
    l, a, x = beam.span, 31.5, 12.3
    b = l - a
    exact = P_PAPER * b * x * (l**2 - b**2 - x**2) / (6.0 * beam.E * beam.Jy * l)
    r = fem_static(beam, P_PAPER, 0.0, a, x, n_elements=10)
    # exact up to round-off (see the midspan test)
    assert r["w"] == pytest.approx(exact, rel=1e-10)


@pytest.mark.parametrize("Jd", [6e-5, 0.05])
def test_static_midspan_torque_fork_supported(Jd: float) -> None:
    """Vlasov torsion (Timoshenko & Gere 1961, Sec. 5.3); ``v = -zM theta`` (no lateral load).

    ``Jd = 6e-5`` is the paper's value (``k l/2 = 0.13``, warping-dominated); ``Jd = 0.05``
    gives ``k l/2 = 3.7`` so that the Saint-Venant term matters.
    """
    beam = paper_beam().with_(Jd=Jd)
    e = 1.0
    r = fem_static(beam, P_PAPER, e, beam.span / 2, beam.span / 2, n_elements=40)
    exact = theta_midspan_torque(beam, e * P_PAPER)
    # The sinh part of the exact solution is not cubic, so the FE error is O(h^4):
    # observed 7e-12 (paper) and 3e-7 (Jd = 0.05) relative at 40 elements; 2e-6 is the
    # bound with margin.
    assert r["theta"] == pytest.approx(exact, rel=2e-6)
    # The shear-centre displacement v + zM theta obeys E Jz u'''' = 0 with u = u'' = 0 at the
    # ends, so u = 0; in the FE model this holds to round-off (same interpolation for v, theta).
    assert r["v"] == pytest.approx(-beam.zM * r["theta"], rel=1e-9)
    # w does not see the torque
    assert r["w"] == pytest.approx(P_PAPER * beam.span**3 / (48 * beam.E * beam.Jy), rel=1e-10)


def test_static_torsion_converges_at_fourth_order() -> None:
    """Vlasov torsion, ``k l/2 = 3.7``: the error falls ~16x per mesh halving (Hermite cubics)."""
    beam = paper_beam().with_(Jd=0.05)
    exact = theta_midspan_torque(beam, P_PAPER)
    errors = [
        abs(fem_static(beam, P_PAPER, 1.0, 25.0, 25.0, n_elements=n)["theta"] - exact)
        for n in (4, 8, 16)
    ]
    orders = [math.log2(errors[i] / errors[i + 1]) for i in range(2)]
    # O(h^4) expected; observed 3.7 and 3.9.  3.5 tolerates the pre-asymptotic first ratio.
    assert min(orders) > 3.5, f"observed orders {orders}, errors {errors}"


# --------------------------------------------------------------------------- free vibration


def _lowest_eigenvalues(beam: Beam, n_elements: int, comps: list[int], count: int):
    K, M, _, dof_index = fem_matrices(beam, n_elements)
    rows = block_rows(dof_index, comps)
    lam = scipy.linalg.eigh(K[np.ix_(rows, rows)], M[np.ix_(rows, rows)], eigvals_only=True)
    return lam[:count]


def test_blocks_do_not_couple() -> None:
    """Eq. (5): ``w`` is independent of ``(v, theta)`` in both stiffness and mass."""
    K, M, _, dof_index = fem_matrices(paper_beam(), 6)
    iw, ivt = block_rows(dof_index, [0, 1]), block_rows(dof_index, [2, 3, 4, 5])
    assert not np.any(K[np.ix_(iw, ivt)]) and not np.any(M[np.ix_(iw, ivt)])


def test_vertical_frequencies_converge_to_eq7() -> None:
    """Paper Eq. (7): ``omega_kn^2 = n^4 pi^4 E Jy / (m l^4)``."""
    beam = paper_beam()
    exact = np.array(
        [n**4 * math.pi**4 * beam.E * beam.Jy / (beam.m * beam.span**4) for n in (1, 2, 3, 4)]
    )
    err = {
        ne: np.abs(_lowest_eigenvalues(beam, ne, [0, 1], 4) / exact - 1.0) for ne in (10, 20, 40)
    }
    # Consistent-mass Hermite cubics: eigenvalue error O(h^4); observed 5e-8 .. 1.3e-5
    # at 40 elements for modes 1..4, so 3e-5 holds with margin.
    assert np.all(err[40] < 3e-5), err[40]
    orders = np.log2(err[10] / err[20])
    assert np.all(orders > 3.8), f"observed orders {orders}"  # h^4: ratio 16


def test_coupled_frequencies_converge_to_sine_mode_roots() -> None:
    """Eqs. (5b, c) with ``sin(n pi x/l)``: roots of the 2 x 2 determinant, sorted."""
    beam = paper_beam()
    exact = np.sort(np.concatenate([coupled_sine_roots(beam, n) for n in range(1, 12)]))[:6]
    fe = {ne: _lowest_eigenvalues(beam, ne, [2, 3, 4, 5], 6) for ne in (10, 20, 40)}
    err = {ne: np.abs(fe[ne] / exact - 1.0) for ne in fe}
    # Same O(h^4) argument; observed <= 1.35e-5 at 40 elements.
    assert np.all(err[40] < 3e-5), err[40]
    orders = np.log2(err[10] / err[20])
    assert np.all(orders > 3.8), f"observed orders {orders}"


# --------------------------------------------------------------------------- moving load


def _plain_beam_load(alpha: float) -> tuple[Beam, MovingLoad]:
    """Paper's bridge without the offset (zM = 0), speed set by ``alpha = c pi/(omega_1 l)``."""
    beam = paper_beam().with_(zM=0.0)
    omega1 = (math.pi / beam.span) ** 2 * math.sqrt(beam.E * beam.Jy / beam.m)
    return beam, MovingLoad(P_PAPER, 0.0, alpha * omega1 * beam.span / math.pi)


@pytest.mark.parametrize("alpha", [0.2, 0.5])
def test_moving_force_plain_beam_matches_fryba(alpha: float) -> None:
    """Fryba (1972) Eq. (1.29): maximum and the whole history at midspan during the passage."""
    beam, load = _plain_beam_load(alpha)
    ref = series_extremes(beam, load)["max_w"]
    res = fem_response(beam, load)  # defaults: 40 elements, 2000 steps
    series_w = sine_series_midspan(beam, load, res.t)[0]
    # The issue asks for 1 % on the extremes.  Observed at the defaults: 4.2e-5 (alpha 0.2)
    # and 1.2e-6 (alpha 0.5) on the maximum, 1.1e-4 and 2.5e-5 on the history; 1e-3 is ten
    # times tighter than required and still leaves margin.
    assert float(np.max(res.w)) == pytest.approx(ref, rel=1e-3)
    assert np.max(np.abs(res.w - series_w)) < 1e-3 * np.max(np.abs(series_w))
    assert not np.any(res.v) and not np.any(res.theta)  # zM = 0 and e = 0


@pytest.mark.parametrize("alpha", [0.2, 0.5])
def test_moving_force_error_decreases_with_refinement(alpha: float) -> None:
    """Fryba (1972) Eq. (1.29): error of ``max w`` at (n, steps) = (2, 100) ... (16, 800).

    Observed errors: 5.4e-3, 1.4e-3, 3.4e-4, 5.9e-5 (alpha 0.2) and 3.6e-3, 7.0e-4, 4.5e-5,
    7e-8 (alpha 0.5).  Below ~1e-5 the error is set by Newmark's period error in the (many,
    undamped) high modes the moving load excites and no longer falls monotonically, so the
    study stops at (16, 800).
    """
    beam, load = _plain_beam_load(alpha)
    ref = series_extremes(beam, load)["max_w"]
    levels = [(2, 100), (4, 200), (8, 400), (16, 800)]
    errors = [abs(fem_extremes(beam, load, n, s)["max_w"] / ref - 1.0) for n, s in levels]
    assert all(errors[i + 1] < errors[i] for i in range(len(errors) - 1)), errors
    assert errors[0] < 1e-2  # already within 1 % on the coarsest level (observed 5e-3)


@pytest.mark.parametrize("speed", [10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0])
def test_paper_cases_match_coupled_sine_series(speed: float) -> None:
    """All speeds of Table 1 (P = 1500 kp, e = 1 m; other P, e follow by linearity).

    Reference: the modal solution of Eq. (16) over the exact (sine) modes of the uniform
    fork-supported beam, evaluated as a continuous-time extreme.  Values are not the paper's
    printed ones (see the audit); this is FE versus series.
    """
    beam = paper_beam()
    load = MovingLoad(P_PAPER, 1.0, speed)
    ref = series_extremes(beam, load)
    fe = fem_extremes(beam, load, 40, 2000)
    for key in ref:
        # Required: 1 %.  Observed <= 1.1e-4 at (40, 2000); 1e-3 is tighter than required.
        assert fe[key] == pytest.approx(ref[key], rel=1e-3), (key, fe[key], ref[key])


def test_paper_case_mesh_and_step_convergence() -> None:
    """paper_beam, P = 1500 kp, e = 1 m, c = 20 m/s: refinement changes shrink.

    Levels (10, 500), (20, 1000), (40, 2000).  Observed orders (log2 of the change ratio):
    2.9 (w), 1.0 (v), 1.3 (theta).  Finer levels change the extremes by < 1e-4 relative and
    the changes stop shrinking regularly (high-mode Newmark period error, see the Fryba study).
    """
    beam = paper_beam()
    load = MovingLoad(P_PAPER, 1.0, 20.0)
    levels = [(10, 500), (20, 1000), (40, 2000)]
    results = [fem_extremes(beam, load, n, s) for n, s in levels]
    for key in results[0]:
        values = [r[key] for r in results]
        orders = observed_orders(values)
        assert orders[0] > 0.5, f"{key}: values {values}, observed order {orders}"
        # and the finest change is already far below the 1 % target
        assert abs(values[-1] - values[-2]) < 1e-3 * abs(values[-1]), (key, values)


# --------------------------------------------------------------------------- structure


def test_linear_in_P_and_e_and_w_independent_of_e() -> None:
    """Eq. (16) is linear: responses scale with ``P`` (w, v, theta) and ``e`` (v, theta)."""
    beam = paper_beam()
    kw = {"n_elements": 8, "steps_per_pass": 300}
    base = fem_response(beam, MovingLoad(P_PAPER, 1.0, 25.0), **kw)
    twice_P = fem_response(beam, MovingLoad(2 * P_PAPER, 1.0, 25.0), **kw)
    e_minus3 = fem_response(beam, MovingLoad(P_PAPER, -3.0, 25.0), **kw)
    for name in ("w", "v", "theta"):
        # a linear solve with the same matrices: exact up to round-off
        np.testing.assert_allclose(getattr(twice_P, name), 2 * getattr(base, name), rtol=1e-12)
    np.testing.assert_array_equal(e_minus3.w, base.w)  # same computation, bitwise
    scale = np.max(np.abs(base.v))
    np.testing.assert_allclose(e_minus3.v, -3 * base.v, rtol=1e-10, atol=1e-13 * scale)


def test_free_vibration_after_exit_is_causal() -> None:
    """Continuing after the load leaves does not change the passage, and the beam vibrates."""
    beam = paper_beam()
    load = MovingLoad(P_PAPER, 1.0, 20.0)
    kw = {"n_elements": 8, "steps_per_pass": 400}
    on = fem_response(beam, load, **kw)
    more = fem_response(beam, load, t_after_exit=1.0, **kw)
    assert more.t.size == on.t.size + 160  # 1 s at dt = 2.5 s / 400
    np.testing.assert_array_equal(more.w[: on.t.size], on.w)
    assert np.max(np.abs(more.w[on.t.size :])) > 0.1 * np.max(np.abs(on.w))
