r"""Guarded double-precision evaluation of the closed form: Eqs. (7), (11) and the mode vectors.

The generated kernels ``omega_k2``, ``omega2_coupled`` and ``modal_KM`` (:mod:`ftvib.codegen`)
are polynomials and square roots in the beam data, with terms up to ``n^8 E^2 Jz^2``.  Fed SI
numbers of extreme size (a span of 1e80 m, a warping constant of 1e300 m^6), a term can
overflow or underflow doubles, and an underflowed term inside a sum gives a finite but wrong
result (a root off by a factor of 2) without any warning.  This module makes that impossible.

Natural units.  The kernels are evaluated in the units ``length = l``, ``mass = m l`` and
``time = sqrt(m / E)``, in which ``l = E = m = 1`` and the other seven inputs are the
dimensionless groups

.. math::

    G/E,\ J_y/l^4,\ J_z/l^4,\ J_d/l^4,\ C_M/l^6,\ z_M/l,\ \Theta_M/(m l^2),

and ``omega^2 = omega'^2 E / m``, ``Z = Z' l``.  For real beams the groups lie between about
1e-25 and 10, whatever units the input was written in.

Envelope.  Where every positive group lies in ``[ENVELOPE_LOW, ENVELOPE_HIGH]``,
``zM/l``, ``Jd/l^4`` and ``CM/l^6`` are each 0 (a degenerate section) or of size in that
range too, and ``n <= N_SAFE``, the double-precision
results agree with mpmath to 1e-12 relative (frequencies) and the mode vectors are
backward accurate to 1e-12 (``tests/unit/test_numerics_hard.py`` checks this, with the
fallback disabled, on draws that include the corners of the envelope; 3000 draws of the
``thorough`` profile found no failure).  Any other entry, and any entry whose double result is not a
finite normal number, is recomputed elementwise with the kernels' mpmath backend at
:data:`FALLBACK_DPS` digits from the SI values (mpmath has no exponent range problem) and
rounded to double.  A result that is not a normal positive double even then (``omega^2``
outside about ``[2.2e-308, 1.8e308]`` rad^2/s^2) is refused with an
:class:`~ftvib.model.errors.InputError` naming ``beam``: no beam has such frequencies, so the input's
units are wrong.  Nothing here returns NaN or infinity, except ``Z/Psi = +-inf`` for a mode
without rotation (exactly ``zM = 0``).
"""

from __future__ import annotations

from typing import Any

import mpmath
import numpy as np

from ftvib.codegen import kernel
from ftvib.model.errors import InputError

#: Bounds of the dimensionless groups inside which double precision is verified.
ENVELOPE_LOW, ENVELOPE_HIGH = 1e-30, 1e30

#: Largest half-wave number inside the envelope.
N_SAFE = 1e6

#: Working precision (decimal digits) of the mpmath fallback.
FALLBACK_DPS = 30

#: Most entries the mpmath fallback evaluates in one call (it takes ~0.1 ms per entry).
MAX_FALLBACK = 50_000

#: Entries evaluated per block: a temporary of both roots is 32 KiB, far below glibc's
#: mmap and trim thresholds (128 KiB), so the temporaries are reused from the heap (and stay
#: in the L2 cache) instead of being mapped and page-faulted afresh for every block, however
#: large the input arrays are (``benchmarks/bench_bulk.py``: 2^12 entries already
#: page-faults in a fresh process, ~0.3 million minor faults for 10^7 entries).
BLOCK = 1 << 11

_TINY = np.finfo(float).tiny

#: Indices in the packed beam of the groups that may be exactly zero: ``Jd, CM, zM``.
_MAY_BE_ZERO = (5, 6, 7)


def natural_groups(args: tuple[Any, ...]) -> tuple[tuple[np.ndarray, ...], np.ndarray]:
    """Return the packed beam tuple in natural units, and the frequency scale ``E / m``.

    Parameters
    ----------
    args
        Packed beam ``(l, E, G, Jy, Jz, Jd, CM, zM, m, ThetaM)`` in SI (floats or arrays).

    Returns
    -------
    groups : tuple of ndarray
        ``(1, 1, G/E, Jy/l^4, Jz/l^4, Jd/l^4, CM/l^6, zM/l, 1, ThetaM/(m l^2))`` (the ones are
        scalars, the others keep the shapes of ``args``); entries may be 0 or inf for inputs
        of extreme size (those are outside the envelope).
    rate2 : ndarray
        ``E / m`` in 1/s^2 (``omega^2 = omega'^2 E / m``).
    """
    l, E, G, Jy, Jz, Jd, CM, zM, m, ThetaM = (np.asarray(a, dtype=float) for a in args)
    one = np.asarray(1.0)  # 0-d: it broadcasts, and l**k, E*x, x/m in a kernel cost nothing
    with np.errstate(all="ignore"):
        l2 = l * l
        l4 = l2 * l2
        groups = (
            one,
            one,
            G / E,
            Jy / l4,
            Jz / l4,
            Jd / l4,
            CM / l4 / l2,
            zM / l,
            one,
            ThetaM / m / l2,
        )
        rate2 = E / m
    return groups, rate2


def in_envelope(groups: tuple[np.ndarray, ...], n: np.ndarray) -> np.ndarray:
    """Return True where the groups and ``n`` lie inside the verified envelope (broadcast shape)."""
    ok: Any = True  # the groups first: they keep their own (smaller) shapes
    for i, g in enumerate(groups):
        if i in _MAY_BE_ZERO:  # zero or of size inside the envelope (zM / l is signed)
            size = np.abs(g)
            ok = ok & ((size == 0) | ((size >= ENVELOPE_LOW) & (size <= ENVELOPE_HIGH)))
        else:
            ok = ok & (g >= ENVELOPE_LOW) & (g <= ENVELOPE_HIGH)
    return ok & (np.asarray(n, dtype=float) <= N_SAFE)


def _refuse(what: str, value: str) -> InputError:
    return InputError(
        "beam",
        f"{what} = {value} is outside the range of double precision: the input's "
        "magnitudes cannot be those of a beam (check the units)",
    )


def _normal(x: np.ndarray) -> np.ndarray:
    return np.isfinite(x) & (x >= _TINY)


def _aligned(
    n: Any, args: tuple[Any, ...]
) -> tuple[tuple[int, ...], np.ndarray, tuple[np.ndarray, ...]]:
    """Return the broadcast shape and the inputs reshaped to its number of axes.

    The inputs are not broadcast (a size-1 axis stays 1): an expression of the beam
    parameters alone is then evaluated once per parameter set, not once per ``n``.
    """
    arrays = [np.asarray(n, dtype=float), *(np.asarray(a, dtype=float) for a in args)]
    shape = np.broadcast_shapes(*(a.shape for a in arrays))
    n_a, *rest = (a.reshape((1,) * (len(shape) - a.ndim) + a.shape) for a in arrays)
    return shape, n_a, tuple(rest)


def _part(a: np.ndarray, rows: tuple[slice, ...]) -> np.ndarray:
    """Return the entries of aligned array ``a`` in block ``rows`` (size-1 axes kept whole)."""
    return a[tuple(r if a.shape[k] != 1 else slice(None) for k, r in enumerate(rows))]


def _blocks(shape: tuple[int, ...]) -> list[tuple[slice, ...]]:
    """Return index tuples cutting ``shape`` into blocks of about :data:`BLOCK` entries each.

    The cuts are along its longest axis.
    """
    if not shape or int(np.prod(shape)) <= BLOCK:
        return [(slice(None),)]
    axis = int(np.argmax(shape))
    step = max(1, BLOCK * shape[axis] // int(np.prod(shape)))
    head = (slice(None),) * axis
    return [(*head, slice(i, i + step)) for i in range(0, shape[axis], step)]


def _fallback_points(bad: np.ndarray, done: int = 0) -> np.ndarray:
    idx = np.argwhere(bad)
    if done + len(idx) > MAX_FALLBACK:
        raise InputError(
            "beam",
            f"more than {MAX_FALLBACK} evaluations are outside the range where double "
            f"precision is verified (at most {MAX_FALLBACK} are redone in mpmath); check the "
            "units or narrow the range",
        )
    return idx


def vertical_omega2(n: Any, args: tuple[Any, ...]) -> np.ndarray:
    """``omega_kn^2`` (rad^2/s^2) of Eq. (7), guarded (see the module docstring).

    Evaluated in blocks of about :data:`BLOCK` entries (:func:`_blocks`).
    """
    shape, n_a, a = _aligned(n, args)
    out = np.empty(shape)
    done = 0
    for rows in _blocks(shape):
        out[rows], count = _vertical_block(_part(n_a, rows), tuple(_part(x, rows) for x in a), done)
        done += count
    return out


def _vertical_block(
    n_b: np.ndarray, a: tuple[np.ndarray, ...], done: int
) -> tuple[np.ndarray, int]:
    groups, rate2 = natural_groups(a)
    shape = np.broadcast_shapes(n_b.shape, *(x.shape for x in a))
    with np.errstate(all="ignore"):
        w2 = np.asarray(kernel("omega_k2")(n_b, groups), dtype=float) * rate2
    w2 = np.array(np.broadcast_to(w2, shape))
    bad = ~(in_envelope(groups, n_b) & _normal(w2))
    n_b, a = np.broadcast_to(n_b, shape), tuple(np.broadcast_to(x, shape) for x in a)
    points = _fallback_points(bad, done) if np.any(bad) else np.empty((0, n_b.ndim), int)
    if len(points):
        mp_k = kernel("omega_k2", "mpmath")
        with mpmath.workdps(FALLBACK_DPS):
            for idx in map(tuple, points):
                B = [mpmath.mpf(float(x[idx])) for x in a]
                nn = mpmath.mpf(float(n_b[idx]))
                w2[idx] = _to_normal(mp_k(nn, B), f"omega_k^2 (n = {int(nn)})")
    return w2, len(points)


def _to_normal(value: Any, what: str) -> float:
    x = float(value)
    if not (np.isfinite(x) and x >= _TINY):
        raise _refuse(f"{what} [rad^2/s^2]", mpmath.nstr(value, 3))
    return x


def coupled(n: Any, args: tuple[Any, ...]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Both roots of Eq. (11) and their mode vectors, guarded (see the module docstring).

    Parameters
    ----------
    n
        Half-wave numbers (array broadcasting with the beam entries).
    args
        Packed beam tuple in SI (floats or arrays).

    Returns
    -------
    omega2 : ndarray, shape (..., 2)
        ``omega_sigma_n^2`` (rad^2/s^2), lower root then upper root.
    v_part, theta_part : ndarray, shape (..., 2)
        The mode ``(Z_n, Psi_n) = (v_part, theta_part) sin(n pi x / l)`` (m, rad) with
        ``v_part^2 + theta_part^2 = 1``, ``theta_part > 0`` (else ``v_part > 0``); the null
        vector of ``K_n - omega^2 M_n`` from its better-conditioned row
        (:func:`ftvib.free.sine_modes.mode_vectors`).
    """
    shape, n_a, a = _aligned(n, args)
    blocks = _blocks(shape)
    if len(blocks) == 1:
        return _coupled_block(n_a, a, 0)[:3]
    omega2 = np.empty(shape + (2,))
    v_part = np.empty(shape + (2,))
    theta_part = np.empty(shape + (2,))
    done = 0
    for rows in blocks:
        block = _coupled_block(_part(n_a, rows), tuple(_part(x, rows) for x in a), done)
        omega2[rows], v_part[rows], theta_part[rows], count = block
        done += count
    return omega2, v_part, theta_part


def _coupled_block(
    n_b: np.ndarray, a: tuple[np.ndarray, ...], done: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    """:func:`coupled` on one block; also returns the number of mpmath fallbacks.

    ``n_b`` and ``a`` broadcast to the block's shape (they are not broadcast here).
    """
    groups, rate2 = natural_groups(a)
    span = a[0]
    with np.errstate(all="ignore"):
        lower, upper = kernel("omega2_coupled")(n_b, groups)
        w2n = np.stack(np.broadcast_arrays(lower, upper), axis=-1)  # natural units
        Zn, Psi = _null_vector(kernel("modal_KM")(n_b, groups), w2n, np)
        v_part, theta_part = normalise(Zn * span[..., None], Psi, np)
        omega2 = w2n * rate2[..., None]
    full = np.broadcast_shapes(n_b.shape, *(x.shape for x in a)) + (2,)
    omega2, v_part, theta_part = (
        q if q.shape == full else np.array(np.broadcast_to(q, full))
        for q in (omega2, v_part, theta_part)
    )
    bad = ~in_envelope(groups, n_b) | ~np.all(
        _normal(omega2) & np.isfinite(v_part) & np.isfinite(theta_part), axis=-1
    )
    count = 0
    if np.any(bad):
        n_b, a = np.broadcast_to(n_b, bad.shape), tuple(np.broadcast_to(x, bad.shape) for x in a)
        count = _fallback_coupled(n_b, a, bad, omega2, v_part, theta_part, done)
    return omega2, v_part + 0.0, theta_part + 0.0, count


def _null_vector(KM: tuple[Any, ...], w2: Any, lib: Any, j: Any = None) -> tuple[Any, Any]:
    """``(Z, Psi)`` of the mode at ``w2`` (unnormalised): see :func:`null_vector`.

    ``lib`` is ``np`` (arrays whose last axis is the root, lower then upper) or ``mpmath``
    (one root, ``j`` = 0 lower or 1 upper).
    """
    K11, K12, K22, M11, M22 = KM
    if lib is np:
        K11, K12, K22, M11, M22 = (np.asarray(q, dtype=float)[..., None] for q in KM)
        Z, Psi = null_vector(K11, K12, K22, M11, M22, w2)
        zero = (Z == 0) & (Psi == 0)
        if np.any(zero):  # double root with zM = 0: any vector; lower torsional, upper lateral
            root = np.broadcast_to(np.arange(2), Z.shape)
            Z = np.where(zero, (root == 1).astype(float), Z)
            Psi = np.where(zero, (root == 0).astype(float), Psi)
        return Z, Psi
    d1, d2 = K11 - w2 * M11, K22 - w2 * M22
    e1, e2 = abs(K11) + abs(w2 * M11), abs(K22) + abs(w2 * M22)
    Z, Psi = (-K12, d1) if abs(d1) * e2 >= abs(d2) * e1 else (d2, -K12)
    if Z == 0 and Psi == 0:
        return (mpmath.mpf(1), mpmath.mpf(0)) if j == 1 else (mpmath.mpf(0), mpmath.mpf(1))
    return Z, Psi


def null_vector(
    K11: Any, K12: Any, K22: Any, M11: Any, M22: Any, w2: Any, M12: Any = None
) -> tuple[np.ndarray, np.ndarray]:
    """``(Z, Psi)`` spanning the null space of ``K_n - omega^2 M_n`` (arrays broadcast).

    ``M12`` is the off-diagonal of a full mass matrix (the model's optional terms,
    :mod:`ftvib.free.model_modes`); ``None`` for the paper's diagonal one.  With it ``K12``
    below stands for ``K12 - omega^2 M12``.

    Row 1 (Eq. 5b) gives ``(-K12, d1)``, row 2 (Eq. 5c) ``(d2, -K12)`` with
    ``d_i = K_ii - omega^2 M_ii``; in exact arithmetic they are parallel.  Each ``d_i`` is
    a difference of two numbers of size ``e_i = |K_ii| + omega^2 M_ii``, so it is accurate
    to about ``u e_i`` and pure rounding noise when ``omega^2`` is the Rayleigh quotient of
    that coordinate (the lateral root of a weakly coupled section in row 1; the upper root
    of a section whose ``K22`` is dominated by ``zM^2 Jz`` in row 2).  The row whose ``d_i``
    is the more accurate relative to its noise (``|d_i| / e_i`` larger) is used: since
    ``d1 d2 = K12^2`` at a root, the other one is then small and the chosen row is
    accurate.  At ``zM = 0`` it gives exactly ``Psi = 0`` (lateral) or ``Z = 0``.
    """
    if M12 is not None:
        K12 = K12 - w2 * M12
    wM1, wM2 = w2 * M11, w2 * M22
    d1, d2 = K11 - wM1, K22 - wM2
    e1 = np.abs(K11) + np.abs(wM1)
    e2 = np.abs(K22) + np.abs(wM2)
    use1 = np.abs(d1) * e2 >= np.abs(d2) * e1
    return np.where(use1, -K12, d2), np.where(use1, d1, -K12)


def normalise(Z: Any, Psi: Any, lib: Any) -> tuple[Any, Any]:
    """Return the unit vector along ``(Z, Psi)`` with ``Psi > 0`` (else ``Z > 0``)."""
    if lib is np:
        norm = np.hypot(Z, Psi)
        sign = np.sign(Psi)
        zero = Psi == 0
        if np.any(zero):
            sign = np.where(zero, np.sign(Z), sign)
        return sign * Z / norm, sign * Psi / norm
    norm = mpmath.hypot(Z, Psi)
    sign = mpmath.sign(Psi) if Psi != 0 else mpmath.sign(Z)
    return sign * Z / norm, sign * Psi / norm


def _fallback_coupled(
    n_b: np.ndarray,
    a: tuple[np.ndarray, ...],
    bad: np.ndarray,
    omega2: np.ndarray,
    v_part: np.ndarray,
    theta_part: np.ndarray,
    done: int = 0,
) -> int:
    """Recompute the entries marked ``bad`` with the mpmath kernels from the SI values.

    Returns how many (``done``: fallbacks of earlier blocks, for the cap).
    """
    k_w = kernel("omega2_coupled", "mpmath")
    k_km = kernel("modal_KM", "mpmath")
    points = _fallback_points(bad, done)
    with mpmath.workdps(FALLBACK_DPS):
        for idx in map(tuple, points):
            B = [mpmath.mpf(float(x[idx])) for x in a]
            nn = mpmath.mpf(float(n_b[idx]))
            roots = k_w(nn, B)
            KM = k_km(nn, B)
            for j in range(2):
                w2 = roots[j]
                omega2[idx + (j,)] = _to_normal(w2, f"omega_sigma^2 (n = {int(nn)})")
                v, th = normalise(*_null_vector(KM, w2, mpmath, j), mpmath)
                v_part[idx + (j,)], theta_part[idx + (j,)] = float(v), float(th)
    return len(points)
