r"""Sine modes of the beam on forks with the optional energy terms of ``[model]``.

With the terms of :mod:`ftvib.derivation.terms` (a mass centre off S, a constant axial
force with Wagner's term, rotary and warping inertia) ``sin(n pi x / l)`` still satisfies
the fork conditions and separates every equation of motion
(:mod:`ftvib.derivation.modal`), so per ``n``

* the vertical mode has ``omega_kn^2`` of Eq. (7) with the terms (kernel ``omega_k2@<tag>``),
* the coupled modes are the two roots of ``det(K_n - omega^2 M_n) = 0``, the generalised
  eigenproblem with the full (non-diagonal) mass matrix (kernels ``omega2_coupled@<tag>`` and
  ``modal_KM@<tag>``, :mod:`ftvib.codegen.specs`), exact, not an estimate.

A mode is ``lateral`` when its kinetic energy sits mostly in the lateral motion of S
(``M11 Z^2 > M22 Psi^2``), as :mod:`ftvib.free.sine_modes` does with the paper's diagonal
mass.  All values come from the generated kernels; nothing here is retyped.  The double
results are checked to be finite and positive (an input outside double precision, or a
compression beyond buckling, is refused naming ``beam`` or ``model.axial_force``), without
the natural-unit envelope of :mod:`ftvib.free.closed_form`, which covers the paper's model.
"""

from __future__ import annotations

from typing import Any

import mpmath
import numpy as np

from ftvib.codegen import kernel
from ftvib.derivation.cases import model_tag
from ftvib.free.closed_form import normalise, null_vector
from ftvib.free.sine_modes import CoupledModes, beam_args, mp_beam
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.model.terms import MODEL_FIELDS, ModelTerms


def model_args(beam: Beam, model: ModelTerms) -> tuple[float, ...]:
    """Return the packed ``beam_model`` tuple of the model kernels: the beam, then ``model.args()``."""
    return (*beam_args(beam), *model.args())


def mp_model_args(beam: Beam, model: ModelTerms) -> tuple[Any, ...]:
    """Return :func:`model_args` as mpmath numbers at the working precision.

    A value with an exact input (:attr:`ModelTerms.exact`) is that value rounded to the
    working precision; any other is its double's exact binary value (as
    :func:`ftvib.free.sine_modes.mp_beam`).
    """
    data = []
    for key, value in zip(MODEL_FIELDS, model.args(), strict=True):
        exact = model.exact.get(key)
        data.append(
            mpmath.mpf(value) if exact is None else mpmath.mpf(exact.numerator) / exact.denominator
        )
    return (*mp_beam(beam), *data)


def _checked(values: np.ndarray, what: str) -> np.ndarray:
    if not np.all(np.isfinite(values) & (values > 0)):
        field = "model.axial_force" if np.all(np.isfinite(values)) else "beam"
        raise InputError(
            field,
            f"{what}: omega^2 is not a positive finite double (a compression beyond "
            "buckling, or magnitudes outside double precision)",
        )
    return values


def vertical_omegas(beam: Beam, model: ModelTerms, n_max: int) -> np.ndarray:
    """``omega_kn`` (rad/s) for ``n = 1..n_max`` with the terms (Eq. 7 extended)."""
    n = np.arange(1, n_max + 1)
    w2 = np.asarray(kernel(f"omega_k2@{model_tag(model.names)}")(n, model_args(beam, model)))
    return np.sqrt(_checked(w2 * np.ones(n.shape), "vertical modes"))


def vertical_omega_mp(beam: Beam, model: ModelTerms, n: int) -> Any:
    """``omega_kn`` of mode ``n`` in mpmath at the working precision."""
    k = kernel(f"omega_k2@{model_tag(model.names)}", "mpmath")
    return mpmath.sqrt(k(n, mp_model_args(beam, model)))


def coupled_omega2_mp(beam: Beam, model: ModelTerms, n: int) -> tuple[Any, Any]:
    """Both roots ``omega^2`` of mode ``n`` in mpmath at the working precision."""
    k = kernel(f"omega2_coupled@{model_tag(model.names)}", "mpmath")
    lower, upper = k(n, mp_model_args(beam, model))
    return lower, upper


def coupled_modes(beam: Beam, model: ModelTerms, n_max: int) -> CoupledModes:
    """Return the coupled modes for ``n = 1..n_max`` with the terms (both roots per ``n``)."""
    tag = model_tag(model.names)
    args = model_args(beam, model)
    n = np.arange(1, n_max + 1)
    lower, upper = kernel(f"omega2_coupled@{tag}")(n, args)
    omega2 = _checked(np.stack(np.broadcast_arrays(lower, upper), axis=-1), "coupled modes")
    K11, K12, K22, M11, M12, M22 = (
        np.asarray(q, dtype=float)[..., None] * np.ones((n_max, 1))
        for q in kernel(f"modal_KM@{tag}")(n, args)
    )
    Z, Psi = null_vector(K11, K12, K22, M11, M22, omega2, M12)
    v_part, theta_part = normalise(Z, Psi, np)
    r = np.where(theta_part != 0, v_part / np.where(theta_part != 0, theta_part, 1.0), np.inf)
    lateral = M11 * v_part**2 > M22 * theta_part**2
    return CoupledModes(
        n=n, omega=np.sqrt(omega2), r=r + 0.0, lateral=lateral, v_part=v_part, theta_part=theta_part
    )
