r"""The moving-load response and speed sweep on any supports: superposition of the exact modes.

The same results as :mod:`ftvib.forced.response` and :mod:`ftvib.forced.speed_sweep` for a
beam on ``[supports]``: the modes are the exact ones of :mod:`ftvib.free.supports.modes`
(unit modal mass, not sines), the modal coordinates the closed-form Duhamel integrals of
:mod:`ftvib.forced.modal_load`, the static reference the exact static solution of
:mod:`ftvib.forced.supported_static`.  ``modes = N`` keeps the ``N`` lowest vertical and the
``2 N`` lowest coupled modes (as the sine series has one vertical and two coupled modes per
half-wave number); the truncation estimate is the change from ``N // 2`` to ``N``.  Extremes
are found on the time grid and refined on the analytic functions
(:func:`ftvib.forced.extremes.refine`), with their phase (on the beam / free).  Modal damping
(:class:`ftvib.forced.damping.Damping`) gives each mode its ratio from its frequency.

Resonant speeds: the modal load integral is resonant where a travelling wave of the mode
meets the mode's frequency, ``c lambda_k = i omega_j``; the speed listed for mode ``j`` is
``omega_j / |Im lambda_k|`` of the exponent ``lambda_k`` that carries most of its load field
(for a sine mode ``omega l / (n pi)``, the classical one), with ``n`` null.  The rounding
bound of :mod:`ftvib.forced.error_bound` is specific to the sine series and is not applied.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ftvib.forced.damping import Damping
from ftvib.forced.extremes import Extrema, refine
from ftvib.forced.modal_load import LoadedModes, coordinates, pack, shapes_at
from ftvib.forced.response import (
    GRID_MODES,
    MAX_TIMES,
    MIN_TIMES,
    QUANTITIES,
    SAMPLES_PER_PERIOD,
    Response,
    check_after_exit,
    check_passage,
    passage_extremes,
    passage_times,
    response_from,
    time_grid,
)
from ftvib.forced.series import DEFAULT_MODES, check_modes, check_section
from ftvib.forced.speed_sweep import SpeedSweep, SweepInputs, check_speeds, sweep_from
from ftvib.forced.supported_static import supported_static_extremes
from ftvib.free.supports.modes import SupportedMode, supported_modes
from ftvib.model.beam import Beam, MovingLoad
from ftvib.model.errors import InputError
from ftvib.model.supports import Supports

#: The block of each quantity and the index of its shape in :func:`shapes_at`.
BLOCK_OF: dict[str, tuple[str, int]] = {
    "w": ("vertical", 0),
    "v": ("coupled", 1),
    "theta": ("coupled", 2),
}

#: Coupled modes kept per vertical mode (the sine series has two branches per ``n``).
COUPLED_PER_MODE = 2


@dataclass(frozen=True)
class SupportedSeries:
    """The exact modes of a supported beam packed for the response at one section.

    Attributes
    ----------
    beam, supports : Beam, Supports
        The beam and its supports.
    x : float
        Section in m.
    n_modes : int
        ``N``: vertical modes (and ``2 N`` coupled ones).
    modes : dict
        ``{"vertical": [...], "coupled": [...]}`` of :class:`SupportedMode`.
    loaded : dict
        The same, packed with their damping ratios (:class:`LoadedModes`).
    at : dict
        ``{q: ndarray}``: each mode's ``w``, ``v`` or ``theta`` at ``x``, over its block.
    damping : Damping or None
        The damping the ratios came from.
    """

    beam: Beam
    supports: Supports
    x: float
    n_modes: int
    modes: dict[str, list[SupportedMode]]
    loaded: dict[str, LoadedModes]
    at: dict[str, np.ndarray]
    damping: Damping | None

    def weights(self, n: int) -> dict[str, np.ndarray]:
        """Shapes at ``x`` with the modes beyond ``n`` vertical / ``2 n`` coupled set to zero."""
        out = {}
        for q, (block, _) in BLOCK_OF.items():
            keep = n if block == "vertical" else COUPLED_PER_MODE * n
            a = self.at[q].copy()
            a[keep:] = 0.0
            out[q] = a
        return out

    @property
    def fastest_first(self) -> float:
        """The largest first frequency of the two blocks (rad/s), for the time grid."""
        first = [ms[0].omega for ms in self.modes.values() if ms]
        return float(max(first)) if first else 1.0


def supported_series(
    beam: Beam, supports: Supports, n_modes: int, x: float, damping: Damping | None = None
) -> SupportedSeries:
    """Build (and cache) the :class:`SupportedSeries` of ``beam`` on ``supports`` at ``x``."""
    if damping is not None and not isinstance(damping, Damping):
        raise InputError("damping", "must be a ftvib.forced.damping.Damping or None")
    if damping is not None and damping.undamped:
        damping = None
    return _supported_series(beam, supports, n_modes, x, damping)


@lru_cache(maxsize=8)
def _block_modes(beam: Beam, supports: Supports, count: int, block: str) -> tuple:
    return tuple(supported_modes(beam, supports, count, block))


def _supported_series(
    beam: Beam, supports: Supports, n_modes: int, x: float, damping: Damping | None
) -> SupportedSeries:
    modes = {
        "vertical": list(_block_modes(beam, supports, n_modes, "vertical")),
        "coupled": list(_block_modes(beam, supports, COUPLED_PER_MODE * n_modes, "coupled")),
    }
    return series_from_modes(beam, supports, x, modes, damping)


def series_from_modes(
    beam: Beam,
    supports: Supports,
    x: float,
    modes: dict[str, list[SupportedMode]],
    damping: Damping | None = None,
) -> SupportedSeries:
    """Return the :class:`SupportedSeries` of given modes (``{"vertical": ..., "coupled": ...}``)."""
    loaded = {}
    for block, ms in modes.items():
        omega = np.array([m.omega for m in ms])
        zeta = None
        if damping is not None:
            ratios = damping.vertical_ratios if block == "vertical" else damping.coupled_ratios
            zeta = np.asarray(ratios(omega), dtype=float)
        loaded[block] = pack(ms, zeta)
    at = {q: shapes_at(modes[block], x)[i] for q, (block, i) in BLOCK_OF.items()}
    n = len(modes["vertical"])
    return SupportedSeries(beam, supports, x, n, modes, loaded, at, damping)


def evaluate(
    series: SupportedSeries,
    c: np.ndarray,
    t: np.ndarray,
    truncations: list[int],
    *,
    rate: bool = False,
) -> np.ndarray:
    """Unit-load histories ``(w, v, theta)`` at several truncations: shape (Q, 3, S, T).

    ``w`` per unit ``P`` (m/N), ``v`` and ``theta`` per unit ``e P``, as
    :func:`ftvib.forced.series.evaluate`.
    """
    top = max(truncations)
    keep = {"vertical": top, "coupled": COUPLED_PER_MODE * top}
    q = {b: coordinates(m.head(keep[b]), c, t, rate=rate) for b, m in series.loaded.items()}
    out = np.zeros((len(truncations), 3, *np.shape(t)))
    for i, n in enumerate(truncations):
        w = series.weights(n)
        for j, name in enumerate(QUANTITIES):
            block = BLOCK_OF[name][0]
            out[i, j] = np.einsum("m,smt->st", w[name][: q[block].shape[1]], q[block])
    return out


def _track(series: SupportedSeries, q: str, a: np.ndarray, s: np.ndarray, c: np.ndarray):  # noqa: ANN202
    block = BLOCK_OF[q][0]

    def value(rows: np.ndarray, tq: np.ndarray) -> np.ndarray:
        modal = coordinates(series.loaded[block], c[rows], tq[:, None])
        return s[rows] * np.einsum("m,sm->s", a, modal[:, :, 0])

    def rate(rows: np.ndarray, tq: np.ndarray) -> np.ndarray:
        modal = coordinates(series.loaded[block], c[rows], tq[:, None], rate=True)
        return s[rows] * np.einsum("m,sm->s", a, modal[:, :, 0])

    return value, rate


def batch_extremes(
    series: SupportedSeries,
    P: np.ndarray,
    e: np.ndarray,
    c: np.ndarray,
    t: np.ndarray,
    truncations: list[int],
    grid: np.ndarray | None = None,
) -> dict[int, dict[str, Extrema]]:
    """Refined extremes ``ext[N][q]`` of a batch of loads (:func:`ftvib.forced.response.batch_extremes`).

    Without ``grid`` the candidates are located with the lowest :data:`GRID_MODES` vertical
    (twice as many coupled) modes, as the sine series does; the refinement uses all.
    """
    P, e, c = (np.asarray(a, dtype=float) for a in (P, e, c))
    if grid is None:
        grid = evaluate(series, c, t, [min(n, GRID_MODES) for n in truncations])
    scale = {"w": P, "v": e * P, "theta": e * P}
    out: dict[int, dict[str, Extrema]] = {}
    for i, n in enumerate(truncations):
        weights = series.weights(n)
        out[n] = {}
        for j, q in enumerate(QUANTITIES):
            value, rate = _track(series, q, weights[q], scale[q], c)
            out[n][q] = refine(t, scale[q][:, None] * grid[i, j], value, rate)
    return out


def auto_times(series: SupportedSeries, t_e: float) -> int:
    """Return the samples of the passage: :data:`SAMPLES_PER_PERIOD` per period of the faster first mode."""
    n = math.ceil(SAMPLES_PER_PERIOD * t_e * series.fastest_first / (2 * math.pi)) + 1
    return int(min(max(n, MIN_TIMES), MAX_TIMES))


@dataclass(frozen=True)
class Options:
    """The options of a passage, as the keywords of :func:`ftvib.forced.response.moving_load_response`.

    ``modes = N`` keeps ``N`` vertical and ``2 N`` coupled exact modes; ``x`` defaults to the
    middle of the beam, ``n_times`` to the automatic grid.
    """

    x: float | None = None
    modes: int = DEFAULT_MODES
    n_times: int | None = None
    t_after_exit: float = 0.0
    damping: Damping | None = None


def supported_response(
    beam: Beam, supports: Supports, load: MovingLoad, options: Options | None = None
) -> Response:
    """Return the response ``w, v, theta`` at ``options.x`` to one passage over the supported beam."""
    o = options or Options()
    x, modes, n_times, t_after_exit, damping = o.x, o.modes, o.n_times, o.t_after_exit, o.damping
    N, xs, n_times, t_after = check_passage(beam, load, modes, x, n_times, t_after_exit)
    series = supported_series(beam, supports, N, xs, damping)
    c, t_e, t = passage_times(
        beam.span, load.speed, n_times, t_after, lambda t_e: auto_times(series, t_e)
    )
    truncs = [N, N // 2]
    grid = evaluate(series, c, t, truncs)
    ext = batch_extremes(series, np.array([load.P]), np.array([load.e]), c, t, truncs, grid=grid)
    extremes, estimate, _ = passage_extremes(ext, N, load.speed, t_e)
    found = (extremes, estimate)
    resp = response_from(beam, load, xs, (N, t_after), t[0], grid, found, series.damping)
    return dataclasses.replace(resp, supports=supports)


def _branch(beam: Beam, mode: SupportedMode) -> str:
    """``lateral`` or ``torsional``: where the mode's kinetic energy sits (as the sine modes)."""
    x = np.linspace(0.0, mode.length, 401)
    _, v, theta = mode.shape(x)
    return "lateral" if beam.m * np.sum(v**2) > beam.ThetaM * np.sum(theta**2) else "torsional"


def resonant_speeds(series: SupportedSeries, c_max: float) -> list[dict]:
    """Speeds ``omega_j / |Im lambda_k|`` of each mode's dominant wave (module docstring).

    The first mode of each block is always listed; the others if ``c <= c_max``.
    """
    out = []
    for block, ms in series.modes.items():
        loaded = series.loaded[block]
        for j, m in enumerate(ms):
            weight = np.sum(np.abs(loaded.b[j]), axis=0)  # per exponent
            k = np.abs(np.imag(loaded.lam[j]))
            weight = np.where(k > 0, weight, 0.0)
            if not np.any(weight > 0):
                continue
            c = float(m.omega / k[int(np.argmax(weight))])
            name = "vertical" if block == "vertical" else f"coupled ({_branch(series.beam, m)})"
            if j == 0 or c <= c_max:
                out.append({"mode": name, "n": None, "omega": float(m.omega), "speed": c})
    return sorted(out, key=lambda d: d["speed"])


def supported_speed_sweep(
    beam: Beam,
    supports: Supports,
    load: tuple[float, float],
    speeds: np.ndarray,
    options: Options | None = None,
) -> SpeedSweep:
    """Return the extremes and amplification over ``speeds`` of ``load = (P, e)`` on ``supports``.

    As :func:`ftvib.forced.speed_sweep.speed_sweep`, with the exact modes.
    """
    o = options or Options()
    P, e = load
    N = check_modes(o.modes)
    xs = check_section(beam, o.x)
    t_after = check_after_exit(o.t_after_exit)
    n_times = o.n_times
    c_all = check_speeds(speeds)
    series = supported_series(beam, supports, N, xs, o.damping)

    def extremes_at(c: np.ndarray) -> dict[str, Extrema]:
        n_pass = n_times or auto_times(series, float(beam.span / c.min()))
        t = time_grid(beam.span, c, n_pass, t_after)
        return batch_extremes(series, np.full(c.size, P), np.full(c.size, e), c, t, [N])[N]

    sweep = sweep_from(
        c_all,
        extremes_at,
        supported_static_extremes(beam, supports, P, e, xs),
        resonant_speeds(series, float(c_all.max())),
        SweepInputs(float(P), float(e), xs, N, t_after, series.damping),
    )
    return dataclasses.replace(sweep, supports=supports)
