"""A reference evaluation of the moving-load modal series (Eqs. 17-19) in mpmath.

Everything -- frequencies (Eqs. 7 and 11), mode ratios ``r = Z/Psi`` (null vector of
``K_n - omega^2 M_n``), amplitudes (19a-b) and Duhamel integrals (19) -- comes from the
generated kernels' ``mpmath`` backend at ``dps`` decimal digits, so the reference has no
cancellation, overflow or underflow at the precision of doubles.  It is the same series as
:mod:`ftvib.forced.series` (same truncation ``N``, same modes dropped for ``zM = 0``), so any
difference from the double-precision history is rounding error of the latter.
"""

from __future__ import annotations

from collections.abc import Sequence

import mpmath

from ftvib.codegen import kernel
from ftvib.free.sine_modes import beam_args
from ftvib.model.beam import Beam, MovingLoad


def mp_history(
    beam: Beam, load: MovingLoad, x: float, N: int, times: Sequence[float], dps: int = 40
) -> dict[str, list[float]]:
    """``w, v, theta`` at section ``x`` and the given times (s), as floats."""
    kv, kc, kKM = (kernel(k, "mpmath") for k in ("omega_k2", "omega2_coupled", "modal_KM"))
    kaw, kac = kernel("amp_vertical", "mpmath"), kernel("amp_coupled", "mpmath")
    kI, kF = kernel("duhamel", "mpmath"), kernel("duhamel_free", "mpmath")
    out: dict[str, list[float]] = {"w": [], "v": [], "theta": []}
    with mpmath.workdps(dps):
        B = [mpmath.mpf(b) for b in beam_args(beam)]
        span, c, X = B[0], mpmath.mpf(load.speed), mpmath.mpf(x)
        P, e = mpmath.mpf(load.P), mpmath.mpf(load.e)
        t_e = span / c
        vertical, coupled = [], []
        for n in range(1, N + 1):
            k = n * mpmath.pi / span
            shape, Om = mpmath.sin(k * X), k * c
            wk = mpmath.sqrt(kv(n, B))
            vertical.append((shape * kaw(wk, 1, B), Om, wk))
            K11, K12, K22, M11, M22 = kKM(n, B)
            for w2 in kc(n, B):
                row1 = (-K12, K11 - w2 * M11)
                row2 = (K22 - w2 * M22, -K12)
                Z, Psi = row1 if mpmath.hypot(*row1) >= mpmath.hypot(*row2) else row2
                if Psi == 0:
                    continue  # pure lateral mode (zM = 0): not loaded by the torque
                r, om = Z / Psi, mpmath.sqrt(w2)
                a = shape * kac(om, r, 1, 1, B)
                coupled.append((a, r * a, Om, om))
        for tt in times:
            T = mpmath.mpf(tt)
            if T <= t_e:
                duhamel = lambda Om, om, T=T: kI(Om, om, T)  # noqa: E731
            else:
                duhamel = lambda Om, om, T=T: kF(Om, om, T, t_e)  # noqa: E731
            out["w"].append(float(P * mpmath.fsum(a * duhamel(Om, om) for a, Om, om in vertical)))
            Ic = [duhamel(Om, om) for _, _, Om, om in coupled]
            theta = mpmath.fsum(a * i for (a, _, _, _), i in zip(coupled, Ic, strict=True))
            v = mpmath.fsum(av * i for (_, av, _, _), i in zip(coupled, Ic, strict=True))
            out["theta"].append(float(e * P * theta))
            out["v"].append(float(e * P * v))
    return out


def damped_kernel_pairs(
    family: str, Om: float, om: float, zeta: float, t: float, t_e: float
) -> list[tuple[str, float, float]]:
    """``(name, double, 30 digits)`` of the four ``duhamel_<family>*`` kernels at one point.

    ``family`` is ``"damped"`` or ``"heavy"``; the free-vibration kernels are evaluated at
    ``t_e + t`` (``t`` after the load left at ``t_e``).
    """
    out = []
    for suffix, free in (("", False), ("_rate", False), ("_free", True), ("_free_rate", True)):
        name = f"duhamel_{family}{suffix}"
        args = (Om, om, zeta, t_e + t, t_e) if free else (Om, om, zeta, t)
        with mpmath.workdps(30):
            ref = float(kernel(name, "mpmath")(*(mpmath.mpf(float(v)) for v in args)))
        out.append((name, float(kernel(name)(*args)), ref))
    return out
