r"""Modal series of the moving-load response at one section: Eqs. (17), (18a-b), (19a-b).

With ``X_n = Psi_n = sin(n pi x / l)`` and ``Z_n = r_n Psi_n`` (Eq. 17), the response at a
section ``x`` to a load ``P`` with eccentricity ``e`` moving at speed ``c`` is

.. math::

    w(x,t) &= P \sum_n a^w_n\, I(\Omega_n, \omega_{kn}, t), \qquad
    a^w_n = \frac{2}{m l \omega_{kn}} X_n(x), \\
    \vartheta(x,t) &= e P \sum_{n,j} a^\vartheta_{nj}\, I(\Omega_n, \omega_{\sigma nj}, t),
    \qquad a^\vartheta_{nj} = \frac{1}{\omega_{\sigma nj} M_{nj}} X_n(x), \\
    v(x,t) &= e P \sum_{n,j} r_{nj}\, a^\vartheta_{nj}\, I(\Omega_n, \omega_{\sigma nj}, t),

with ``Omega_n = n pi c / l``, ``M_nj = (l/2)(m r_nj^2 + ThetaM)`` and ``j`` the two coupled
branches (roots of Eq. 11) of each ``n``.  ``I`` is Duhamel's integral of Eq. (19) while the
load is on the span (``t <= t_e = l / c``) and the free vibration from the state at ``t_e``
afterwards.  The amplitudes are the generated kernels ``amp_vertical`` and ``amp_coupled``
evaluated at unit load, ``I`` and ``dI/dt`` the kernels ``duhamel``, ``duhamel_free``,
``duhamel_rate`` and ``duhamel_free_rate`` (all in :mod:`ftvib.codegen`); nothing is
retyped here.  With modal damping (:class:`ftvib.forced.damping.Damping`) each mode carries its
ratio ``zeta``; modes with ``0 < zeta < 1/2`` use the damped kernels ``duhamel_damped*``
(:mod:`ftvib.derivation.damped`, stable at resonance for light damping), modes with
``zeta >= 1/2`` (heavy, critical and overdamped) the kernels ``duhamel_heavy*``
(:mod:`ftvib.derivation.overdamped`), modes with ``zeta = 0`` the undamped ones, so an
undamped series gives bit-identical results with or without a :class:`Damping`.  For
``zM = 0`` the pure lateral modes have ``r = inf`` and are not loaded
(``r a^theta -> 0``); they are dropped.

With the optional energy terms of ``[model]`` (a :class:`~ftvib.model.terms.ModelTerms` in
force) the modes are still sine modes; ``omega`` and ``r`` are the exact generalised
eigenpairs of ``K_n, M_n`` per ``n`` (:mod:`ftvib.free.model_modes`; the mass is not
diagonal with a mass centre off S) and the amplitudes ``F / (omega phi^T M phi)`` the
derived kernels ``amp_vertical@<tag>``, ``amp_coupled@<tag>``
(:func:`ftvib.derivation.amplitudes.model_amplitudes`).  Without terms in force nothing changes.

Every evaluation is vectorised as (loads x modes x times) arrays.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ftvib.codegen import kernel
from ftvib.derivation.cases import model_tag
from ftvib.forced.damping import Damping
from ftvib.free import model_modes
from ftvib.free.sine_modes import beam_args, coupled_modes, vertical_omegas
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.model.terms import ModelTerms

#: Default number of half-wave numbers ``n = 1..N`` (each gives one vertical and two
#: coupled modes).  The midspan deflections of a point load converge like ``n^-4``; with
#: 32 the static truncation error of ``w`` is about 5e-6 relative, and the change from
#: 16 to 32 (the reported estimate) is below 1e-4 for every case of the paper.
DEFAULT_MODES = 32

#: Shape values below this are exact zeros of ``sin(n pi x / l)`` (nodes of the mode at
#: the section, e.g. even ``n`` at midspan); those modes contribute nothing and are dropped.
_NODE_TOL = 1e-12

#: Modes with at least this damping ratio use the ``duhamel_heavy*`` kernels (steady state
#: plus free response, no small denominator for ``zeta >= 1/2``); lighter ones the
#: ``duhamel_damped*`` kernels, whose divided-difference form loses digits as ``zeta -> 1``.
HEAVY_RATIO = 0.5

#: Largest number of (load x mode x time) elements evaluated in one array operation: the
#: temporaries of a kernel (256 KiB each) stay in the L2 cache.  The chunks do not change a
#: number (every element is computed alone).  Measured in one process on the audit's
#: evaluations: Table 1 of 25 beams 0.81-0.83 s CPU against 1.28 s with 2 000 000, the whole
#: :func:`ftvib.audit.run_audit` 7.8-9.8 s against 9.9-10.6 s.
_CHUNK = 32_768


class Family(enum.Enum):
    """The two families of modes of each half-wave number ``n`` (Eq. 17)."""

    #: The vertical mode, ``omega_kn`` of Eq. (7), weights ``a^w``.
    VERTICAL = "w"
    #: The two coupled lateral-torsional modes, ``omega_sigma`` of Eq. (11), weights
    #: ``a^v``, ``a^theta``.
    COUPLED = "c"


def check_modes(modes: object, field: str = "modes") -> int:
    """Return ``modes`` as an int >= 1 or raise :class:`InputError`."""
    if isinstance(modes, bool) or not isinstance(modes, (int, np.integer)) or modes < 1:
        raise InputError(field, f"must be an integer >= 1 (got {modes!r})")
    return int(modes)


def check_section(beam: Beam, x: float | None, field: str = "x") -> float:
    """Return the section ``x`` (default midspan) or raise if outside ``[0, l]``."""
    if x is None:
        return 0.5 * beam.span
    if isinstance(x, bool) or not isinstance(x, (int, float, np.floating)) or not math.isfinite(x):
        raise InputError(field, "must be a finite position in m")
    if x < 0.0 or x > beam.span:
        raise InputError(field, f"must lie in [0, {beam.span:g}] m (the span)")
    return float(x)


@dataclass(frozen=True)
class ModalSeries:
    """The modal terms of the response at one section, per unit load.

    Attributes
    ----------
    beam : Beam
        The beam.
    n_max : int
        Half-wave numbers ``n = 1..n_max`` were included.
    x : float
        Section in m.
    k_w, omega_w, a_w, n_w : ndarray, shape (Mw,)
        Vertical modes kept: ``n pi / l`` (1/m), ``omega_kn`` (rad/s), ``a^w_n`` (m per N per
        unit of ``I``) and ``n``.
    k_c, omega_c, a_theta, a_v, n_c, branch_c : ndarray, shape (Mc,)
        Coupled modes kept (both branches flattened): wave number, ``omega_sigma``,
        ``a^theta`` (rad per N m), ``r a^theta`` (m per N m), ``n`` and branch column
        (0 lower, 1 upper root).
    zeta_w, zeta_c : ndarray or None
        Damping ratios of the vertical and coupled modes kept (``None``: all zero).
    damping : Damping or None
        The damping the ratios came from (``None``: undamped, the paper's model).
    model : ModelTerms or None
        The optional energy terms in force (``None``: the paper's model).
    """

    beam: Beam
    n_max: int
    x: float
    k_w: np.ndarray
    omega_w: np.ndarray
    a_w: np.ndarray
    n_w: np.ndarray
    k_c: np.ndarray
    omega_c: np.ndarray
    a_theta: np.ndarray
    a_v: np.ndarray
    n_c: np.ndarray
    branch_c: np.ndarray
    zeta_w: np.ndarray | None = None
    zeta_c: np.ndarray | None = None
    damping: Damping | None = None
    model: ModelTerms | None = None

    def modes(self, family: Family) -> tuple[np.ndarray, np.ndarray]:
        """Wave numbers ``k`` (1/m) and frequencies ``omega`` (rad/s) of ``family``'s modes."""
        if Family(family) is Family.VERTICAL:
            return self.k_w, self.omega_w
        return self.k_c, self.omega_c

    def ratios(self, family: Family) -> np.ndarray:
        """Damping ratios of the modes of ``family``, zeros if undamped."""
        z = self.zeta_w if Family(family) is Family.VERTICAL else self.zeta_c
        return np.zeros(self.modes(family)[0].shape) if z is None else z

    def weights(self, n_max: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Weights ``(a_w, a_v, a_theta)`` with the modes of ``n > n_max`` set to zero."""
        keep_w = self.n_w <= n_max
        keep_c = self.n_c <= n_max
        return self.a_w * keep_w, self.a_v * keep_c, self.a_theta * keep_c


def modal_series(
    beam: Beam,
    n_max: int,
    x: float,
    damping: Damping | None = None,
    model: ModelTerms | None = None,
) -> ModalSeries:
    """Build (and cache) the :class:`ModalSeries` of ``beam`` at section ``x``.

    Parameters
    ----------
    beam : Beam
        The beam.
    n_max : int
        Half-wave numbers ``n = 1..n_max``.
    x : float
        Section in m.
    damping : Damping, optional
        Modal damping ratios; ``None`` (or a :class:`Damping` with every ratio 0) is the
        paper's undamped model.
    model : ModelTerms, optional
        The optional energy terms; ``None`` (or no term in force) is the paper's model.

    Raises
    ------
    InputError
        If ``damping`` is not a :class:`Damping` or gives a ratio outside ``[0, MAX_RATIO]``.
    """
    if damping is not None and not isinstance(damping, Damping):
        raise InputError("damping", "must be a ftvib.forced.damping.Damping or None")
    if damping is not None and damping.undamped:
        damping = None
    if model is not None and not model.names:
        model = None
    return _modal_series(beam, n_max, x, damping, model)


@lru_cache(maxsize=64)
def _modal_series(
    beam: Beam, n_max: int, x: float, damping: Damping | None, model: ModelTerms | None
) -> ModalSeries:
    n = np.arange(1, n_max + 1)
    k = n * math.pi / beam.span
    shape = np.sin(k * x)  # X_n(x) = Psi_n(x), Eq. (17)
    on = np.abs(shape) > _NODE_TOL
    if model is None:
        args = beam_args(beam)
        omega_w = vertical_omegas(beam, n_max)
        a_w = np.asarray(kernel("amp_vertical")(omega_w, 1.0, args), dtype=float) * shape
        cm = coupled_modes(beam, n_max)
    else:
        args = model_modes.model_args(beam, model)
        tag = model_tag(model.names)
        omega_w = model_modes.vertical_omegas(beam, model, n_max)
        a_w = kernel(f"amp_vertical@{tag}")(n, omega_w, 1.0, args)
        a_w = np.asarray(a_w, dtype=float) * shape
        cm = model_modes.coupled_modes(beam, model, n_max)
    finite = np.isfinite(cm.r)
    r = np.where(finite, cm.r, 0.0)
    if model is None:
        a_theta = kernel("amp_coupled")(cm.omega, r, 1.0, 1.0, args)
    else:
        a_theta = kernel(f"amp_coupled@{tag}")(n[:, None], cm.omega, r, 1.0, 1.0, args)
    a_theta = np.where(finite, np.asarray(a_theta, dtype=float), 0.0) * shape[:, None]
    a_v = r * a_theta
    keep_c = on[:, None] & finite
    nn = np.broadcast_to(n[:, None], cm.omega.shape)
    branch = np.broadcast_to(np.arange(2)[None, :], cm.omega.shape)
    zeta_w = zeta_c = None
    if damping is not None:
        zeta_w = np.asarray(damping.vertical_ratios(omega_w), dtype=float)[on]
        zeta_c = np.asarray(damping.coupled_ratios(cm.omega), dtype=float)[keep_c]
    return ModalSeries(
        beam=beam,
        n_max=n_max,
        x=x,
        k_w=k[on],
        omega_w=omega_w[on],
        a_w=a_w[on],
        n_w=n[on],
        k_c=np.broadcast_to(k[:, None], cm.omega.shape)[keep_c],
        omega_c=cm.omega[keep_c],
        a_theta=a_theta[keep_c],
        a_v=a_v[keep_c],
        n_c=nn[keep_c],
        branch_c=branch[keep_c],
        zeta_w=zeta_w,
        zeta_c=zeta_c,
        damping=damping,
        model=model,
    )


def _modal_functions(
    k: np.ndarray,
    omega: np.ndarray,
    c: np.ndarray,
    t: np.ndarray,
    t_e: np.ndarray,
    rate: bool,
    zeta: np.ndarray | None = None,
) -> np.ndarray:
    """``I`` (or ``dI/dt``) of every mode: shape (S, M, T) for ``c, t_e`` (S,), ``t`` (S, T).

    Modes with ``zeta > 0`` use the damped kernels, the others the undamped ones.
    """
    if zeta is None or not np.any(zeta > 0):
        return _kernel_values(k, omega, None, c, t, t_e, rate)
    out = np.empty((c.size, k.size, t.shape[1]))
    light = (zeta > 0) & (zeta < HEAVY_RATIO)
    for family, mask in (("", zeta == 0), ("damped", light), ("heavy", zeta >= HEAVY_RATIO)):
        if np.any(mask):
            z = None if family == "" else zeta[mask]
            out[:, mask] = _kernel_values(k[mask], omega[mask], z, c, t, t_e, rate, family)
    return out


def _kernel_values(
    k: np.ndarray,
    omega: np.ndarray,
    zeta: np.ndarray | None,
    c: np.ndarray,
    t: np.ndarray,
    t_e: np.ndarray,
    rate: bool,
    family: str = "damped",
) -> np.ndarray:
    """Passage kernel up to ``t_e``, free-vibration kernel after, undamped or damped.

    ``family`` names the damped kernels: ``"damped"`` (``0 < zeta < 1/2``) or ``"heavy"``.
    ``k`` and ``omega`` are shared by the rows, shape (M,), or one set per row, (S, M).
    """
    if k.ndim == 2:
        Omega, om = k[:, :, None] * c[:, None, None], omega[:, :, None]
    else:
        Omega, om = k[None, :, None] * c[:, None, None], omega[None, :, None]
    tt = t[:, None, :]
    te = t_e[:, None, None]
    on = tt <= te
    name = "duhamel_rate" if rate else "duhamel"
    extra: tuple[np.ndarray, ...] = ()
    if zeta is not None:
        name = name.replace("duhamel", f"duhamel_{family}")
        extra = (zeta[None, :, None],)
    free_name = name.replace("_rate", "") + "_free" + ("_rate" if rate else "")
    if np.all(on):
        return np.asarray(kernel(name)(Omega, om, *extra, tt), dtype=float)
    if not np.any(on):
        return np.asarray(kernel(free_name)(Omega, om, *extra, tt, te), dtype=float)
    passage = kernel(name)(Omega, om, *extra, np.minimum(tt, te))
    free = kernel(free_name)(Omega, om, *extra, np.maximum(tt, te), te)
    return np.where(on, passage, free)


def family_sum(
    series: ModalSeries,
    family: Family,
    a: np.ndarray,
    c: np.ndarray,
    t: np.ndarray,
    *,
    rate: bool = False,
) -> np.ndarray:
    """Weighted modal sums of one family of modes at arbitrary times.

    Parameters
    ----------
    series : ModalSeries
        The modal terms.
    family : Family
        The vertical modes (weights ``a_w``) or the coupled modes (``a_v`` or ``a_theta``).
    a : ndarray, shape (Q, M)
        Weight sets over the family's modes.
    c : ndarray, shape (S,)
        Speeds in m/s.
    t : ndarray, shape (S, T)
        Times in s, per speed; ``t_e = l / c`` separates passage and free vibration.
    rate : bool
        Return ``d/dt`` of the sums instead of the sums.

    Returns
    -------
    ndarray, shape (Q, S, T)
    """
    k, omega = series.modes(family)
    zeta = series.ratios(family)
    used = np.any(a != 0, axis=0)  # modes with zero weight in every set are not evaluated
    k, omega, a, zeta = k[used], omega[used], a[:, used], zeta[used]
    c = np.asarray(c, dtype=float)
    t = np.asarray(t, dtype=float)
    S, T = t.shape
    out = np.zeros((a.shape[0], S, T))
    if k.size == 0:
        return out
    t_e = series.beam.span / c
    t_step = max(1, min(T, _CHUNK // k.size))
    s_step = max(1, _CHUNK // (k.size * t_step))
    for s0 in range(0, S, s_step):
        sl = slice(s0, s0 + s_step)
        for t0 in range(0, T, t_step):
            tl = slice(t0, t0 + t_step)
            modal = _modal_functions(k, omega, c[sl], t[sl, tl], t_e[sl], rate, zeta)
            out[:, sl, tl] = np.einsum("qm,smt->qst", a, modal)
    return out


@dataclass(frozen=True)
class Stacked:
    """The modes of one family used by several undamped series, one row per series.

    Attributes
    ----------
    k, omega, a : ndarray, shape (B, M)
        Wave numbers (1/m), frequencies (rad/s) and weights of the modes with nonzero weight.
    span : ndarray, shape (B,)
        Span of each series' beam (m).
    """

    k: np.ndarray
    omega: np.ndarray
    a: np.ndarray
    span: np.ndarray


def stacked_modes(series: list[ModalSeries], family: Family, a: list[np.ndarray]) -> Stacked:
    """Stack the modes of ``family`` that each series uses (weights ``a``, shape (M,) each).

    Raises
    ------
    ValueError
        If a series is damped or the series use different numbers of modes.
    """
    ks, oms, ws = [], [], []
    for s, aa in zip(series, a, strict=True):
        if s.zeta_w is not None or s.zeta_c is not None:
            raise ValueError("damped series are not stacked")
        k, omega = s.modes(family)
        used = aa != 0  # as family_sum: modes of zero weight are not evaluated
        ks.append(k[used])
        oms.append(omega[used])
        ws.append(aa[used])
    if len({x.size for x in ks}) > 1:
        raise ValueError("series with different numbers of modes are not stacked")
    span = np.array([s.beam.span for s in series])
    return Stacked(np.array(ks), np.array(oms), np.array(ws), span)


def rows_sum(
    stacked: Stacked, of: np.ndarray, c: np.ndarray, t: np.ndarray, *, rate: bool = False
) -> np.ndarray:
    """:func:`family_sum` of rows of several undamped series, at one time per row.

    Row ``r`` equals ``family_sum(series, family, a[None], c[r:r+1], t[r:r+1, None])`` of
    series ``of[r]`` with the same arithmetic (elementwise kernels, the same reduction over
    the modes), so a batch of beams costs one kernel call instead of one per beam.

    Parameters
    ----------
    stacked : Stacked
        :func:`stacked_modes` of the series.
    of : ndarray of int, shape (R,)
        Series of each row.
    c, t : ndarray, shape (R,)
        Speed (m/s) and time (s) of each row.
    rate : bool
        Return ``d/dt`` of the sums.

    Returns
    -------
    ndarray, shape (R,)
    """
    c = np.asarray(c, dtype=float)
    t = np.asarray(t, dtype=float)[:, None]
    out = np.zeros(c.size)
    M = stacked.k.shape[1]
    if M == 0:
        return out
    step = max(1, _CHUNK // M)
    for r0 in range(0, c.size, step):
        sl = slice(r0, r0 + step)
        rows = of[sl]
        te = stacked.span[rows] / c[sl]
        k, omega = stacked.k[rows], stacked.omega[rows]
        modal = _kernel_values(k, omega, None, c[sl], t[sl], te, rate)
        out[sl] = np.einsum("sm,smt->st", stacked.a[rows], modal)[:, 0]
    return out


def evaluate(
    series: ModalSeries,
    c: np.ndarray,
    t: np.ndarray,
    n_max: list[int],
    *,
    rate: bool = False,
) -> np.ndarray:
    """Unit-load histories ``(w, v, theta)`` (or their rates) truncated at several ``n_max``.

    Parameters
    ----------
    series : ModalSeries
        The modal terms.
    c : ndarray, shape (S,)
        Speeds in m/s.
    t : ndarray, shape (S, T)
        Times in s, per speed.
    n_max : list of int
        Truncations, e.g. ``[N, N // 2]``.
    rate : bool
        Return ``d/dt`` instead of the values.

    Returns
    -------
    ndarray, shape (len(n_max), 3, S, T)
        ``w`` per unit ``P`` (m/N), ``v`` and ``theta`` per unit ``e P`` (m/(N m), rad/(N m)).

    Notes
    -----
    The histories are per unit load, so rows of the same speed and times (Table 1's cases of
    one speed and several loads) are evaluated once and copied: every element is computed
    alone, so the numbers are those of evaluating each row.
    """
    c = np.asarray(c, dtype=float)
    t = np.asarray(t, dtype=float)
    first, of = distinct_rows(np.column_stack([c, t]))
    if first.size < c.size:
        return evaluate(series, c[first], t[first], n_max, rate=rate)[:, :, of]
    sets = [series.weights(n) for n in n_max]
    w = family_sum(series, Family.VERTICAL, np.array([s[0] for s in sets]), c, t, rate=rate)
    coupled = np.array([a for s in sets for a in (s[1], s[2])])
    vt = family_sum(series, Family.COUPLED, coupled, c, t, rate=rate)
    Q = len(n_max)
    return np.concatenate([w[:, None], vt.reshape(Q, 2, *vt.shape[1:])], axis=1)


def distinct_rows(rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Group the rows of ``rows`` that have equal bits.

    Parameters
    ----------
    rows : ndarray, shape (S, K)
        E.g. the speed and the times of each row of a batch.

    Returns
    -------
    (first, of)
        ``first`` (G,): index of the first row of each group, increasing; ``of`` (S,): the
        group of each row, so that row ``i`` equals row ``first[of[i]]``.
    """
    rows = np.ascontiguousarray(rows, dtype=float)
    groups: dict[bytes, int] = {}
    of = np.array([groups.setdefault(r.tobytes(), len(groups)) for r in rows], dtype=np.intp)
    first = np.array([int(np.argmax(of == g)) for g in range(len(groups))], dtype=np.intp)
    return first, of
