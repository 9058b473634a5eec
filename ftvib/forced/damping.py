"""Modal damping ratios for the damped Duhamel solutions (beyond the paper).

Each mode of the series of Eq. (17) gets a viscous damping ratio ``zeta`` (fraction of
critical damping); the modal equations (18) become ``q'' + 2 zeta omega q' + omega^2 q =
f(t)`` and the closed form of Eq. (19) its damped counterpart
(:mod:`ftvib.derivation.damped`).  Interface fixed for the other modules (convoys, the
sprung-mass vehicle): a :class:`Damping` gives one ratio per mode through
:meth:`Damping.vertical_ratios` and :meth:`Damping.coupled_ratios`.

The ``[damping]`` table (read by :func:`ftvib.input.damping.parse_damping`)::

    [damping]
    ratio = "2 %"            # every mode not given otherwise (a number 0.02 or "2 %")
    # or, instead of ratio, Rayleigh damping through two (frequency, ratio) pairs:
    # rayleigh = [{frequency = "0.5 Hz", ratio = 0.02}, {frequency = "5 Hz", ratio = 0.03}]
    vertical = [0.01, 0.015]  # optional: vertical modes n = 1, 2, ...
    coupled = ["1 %"]         # optional: coupled modes in ascending frequency

Precedence: a per-mode entry, then Rayleigh, then ``ratio`` (default 0).  Rayleigh damping
``C = a M + b K`` gives ``zeta(omega) = a / (2 omega) + b omega / 2`` (Chopra, *Dynamics of
Structures*, Ch. 11 "Damping in Structures", Part B (the chapter checked in the 2nd ed.,
2001; section and equation numbers not checked against the 4th ed.); Clough & Penzien,
*Dynamics of Structures*, 2nd ed., 1993, on proportional damping matrices (equation number
not checked); the same
formula and its two-frequency fit are in the Oasys GSA theory manual, "Rayleigh damping");
``a`` and ``b`` follow from the two pairs.  Frequencies
are ``"<number> Hz"`` (cyclic) or ``"<number> rad/s"`` (circular).

*Coupled modes in ascending frequency*: the ``k``-th entry of ``coupled`` is the ratio of
the ``k``-th lowest of the frequencies passed to :meth:`Damping.coupled_ratios` (the
``(N, 2)`` array of :func:`ftvib.free.sine_modes.coupled_modes`, over ``n = 1..N`` and both branches;
ties in the order of ``n`` then branch).  The closed forms cover under-, critically and
overdamped modes (:mod:`ftvib.derivation.overdamped`): every ratio must be 0 or in
``[MIN_RATIO, MAX_RATIO]``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ftvib.model.errors import InputError

#: Smallest non-zero ratio accepted (below it the stable form's ``(zeta omega)^2`` could
#: underflow at exact resonance; such a ratio changes nothing a double can resolve).
MIN_RATIO = 1e-12

#: Largest ratio accepted.  A ratio of a million is far beyond any structural damping (the
#: mode then creeps with ``exp(-omega t / (2 zeta))``); larger values are taken as typos.
MAX_RATIO = 1e6


def check_ratio(value: float, field: str) -> float:
    """``value`` if it is 0 or in ``[MIN_RATIO, MAX_RATIO]``, else :class:`InputError`."""
    if not math.isfinite(value) or not (value == 0.0 or MIN_RATIO <= value <= MAX_RATIO):
        raise InputError(
            field,
            f"must be 0 or in [{MIN_RATIO:g}, {MAX_RATIO:g}] (a fraction of critical "
            f"damping: 0.02 is 2 %), got {value!r}",
        )
    return float(value)


def rayleigh_coefficients(
    pair_1: tuple[float, float], pair_2: tuple[float, float]
) -> tuple[float, float]:
    """Mass and stiffness coefficients ``(a, b)`` of ``C = a M + b K`` (Chopra Ch. 11, Part B).

    Parameters
    ----------
    pair_1, pair_2 : (float, float)
        ``(omega_i, zeta_i)``: circular frequency in rad/s and the ratio wanted there.

    Returns
    -------
    (float, float)
        ``a`` in 1/s and ``b`` in s, so that ``zeta(omega) = a / (2 omega) + b omega / 2``.
    """
    (w1, z1), (w2, z2) = pair_1, pair_2
    den = w2**2 - w1**2
    a = 2.0 * w1 * w2 * (z1 * w2 - z2 * w1) / den
    b = 2.0 * (z2 * w2 - z1 * w1) / den
    return a, b


@dataclass(frozen=True)
class Damping:
    """Modal damping ratios (fractions of critical damping).

    Attributes
    ----------
    ratio : float
        The ratio of every mode not given otherwise (ignored where ``rayleigh`` is set).
    rayleigh : ((float, float), (float, float)) or None
        Two ``(omega [rad/s], zeta)`` pairs defining Rayleigh damping.
    vertical : tuple of float
        Ratios of the vertical modes ``n = 1, 2, ...``.
    coupled : tuple of float
        Ratios of the coupled modes in ascending frequency (module docstring).
    """

    ratio: float = 0.0
    rayleigh: tuple[tuple[float, float], tuple[float, float]] | None = None
    vertical: tuple[float, ...] = ()
    coupled: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        """Check the ratios and the Rayleigh pairs (:class:`InputError` naming the field)."""
        check_ratio(self.ratio, "damping.ratio")
        for fam in ("vertical", "coupled"):
            for i, z in enumerate(getattr(self, fam), 1):
                check_ratio(z, f"damping.{fam}[{i}]")
        if self.rayleigh is not None:
            (w1, z1), (w2, z2) = self.rayleigh
            for i, (w, z) in enumerate(self.rayleigh, 1):
                if not (math.isfinite(w) and w > 0):
                    raise InputError(f"damping.rayleigh[{i}].frequency", "must be positive")
                check_ratio(z, f"damping.rayleigh[{i}].ratio")
            if w1 == w2:
                raise InputError("damping.rayleigh", "the two frequencies must differ")
            a, b = rayleigh_coefficients(self.rayleigh[0], self.rayleigh[1])
            if a < 0 or b < 0:
                raise InputError(
                    "damping.rayleigh",
                    f"the pairs give a negative {'mass' if a < 0 else 'stiffness'} coefficient "
                    f"(a = {a:.4g} 1/s, b = {b:.4g} s): the ratio would be negative at some "
                    "frequencies; choose ratios closer together",
                )

    @property
    def coefficients(self) -> tuple[float, float] | None:
        """Rayleigh ``(a, b)`` (1/s, s), or ``None`` without Rayleigh damping."""
        if self.rayleigh is None:
            return None
        return rayleigh_coefficients(self.rayleigh[0], self.rayleigh[1])

    @property
    def undamped(self) -> bool:
        """True when every mode has ratio 0 (the paper's model)."""
        return (
            self.rayleigh is None
            and self.ratio == 0.0
            and not any(self.vertical)
            and not any(self.coupled)
        )

    def _common(self, omega: np.ndarray) -> np.ndarray:
        omega = np.asarray(omega, dtype=float)
        coef = self.coefficients
        if coef is None:
            return np.full(omega.shape, self.ratio)
        a, b = coef
        with np.errstate(divide="ignore"):
            zeta = a / (2.0 * omega) + b * omega / 2.0
        bad = ~((zeta >= 0) & (zeta <= MAX_RATIO))
        if np.any(bad):
            w = float(omega[bad].flat[0])
            raise InputError(
                "damping.rayleigh",
                f"gives the ratio {float(zeta[bad].flat[0]):.4g} at {w:.4g} rad/s "
                f"({w / (2 * math.pi):.4g} Hz), outside [0, {MAX_RATIO:g}]: use fewer modes "
                "or per-mode ratios",
            )
        return zeta

    def vertical_ratios(self, omega_w: np.ndarray) -> np.ndarray:
        """Ratios of the vertical modes ``n = 1..N`` (``omega_w`` in rad/s, in order of n)."""
        out = self._common(omega_w).copy()
        k = min(len(self.vertical), out.size)
        out.flat[:k] = self.vertical[:k]
        return out

    def coupled_ratios(self, omega_c: np.ndarray) -> np.ndarray:
        """Ratios of the coupled modes, ``omega_c`` of shape (N, 2) as in ``coupled_modes``."""
        out = self._common(omega_c).copy()
        if self.coupled:
            order = np.argsort(np.asarray(omega_c, dtype=float).ravel(), kind="stable")
            k = min(len(self.coupled), order.size)
            flat = out.ravel()
            flat[order[:k]] = self.coupled[:k]
            out = flat.reshape(out.shape)
        return out

    def as_dict(self) -> dict:
        """JSON description (frequencies in rad/s)."""
        out: dict = {"ratio": self.ratio}
        if self.rayleigh is not None:
            a, b = rayleigh_coefficients(self.rayleigh[0], self.rayleigh[1])
            out["rayleigh"] = {
                "pairs": [{"omega": w, "ratio": z} for w, z in self.rayleigh],
                "a": a,
                "b": b,
            }
        if self.vertical:
            out["vertical"] = list(self.vertical)
        if self.coupled:
            out["coupled"] = list(self.coupled)
        return out


def describe(damping: Damping | None) -> str:
    """One line for the text output: ``undamped`` or the ratios used."""
    if damping is None or damping.undamped:
        return "undamped"
    parts = []
    if damping.rayleigh is not None:
        (w1, z1), (w2, z2) = damping.rayleigh
        parts.append(f"Rayleigh damping {z1:.4g} at {w1:.4g} rad/s and {z2:.4g} at {w2:.4g} rad/s")
    else:
        parts.append(f"damping ratio {damping.ratio:.4g}")
    if damping.vertical:
        parts.append(f"vertical modes n = 1..{len(damping.vertical)} given")
    if damping.coupled:
        parts.append(f"lowest {len(damping.coupled)} coupled modes given")
    return ", ".join(parts)
