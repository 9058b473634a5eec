"""The coupled frequencies of a beam whose mass centre lies off the centroid S, beside the paper's.

The paper's model (Eq. 5) puts the mass centre G at S; a deck moves it to a height ``d``
above S, which adds the kinetic cross term ``m d v_t theta_t`` (the term ``mass_centre`` of
:mod:`ftvib.derivation.terms`).  :func:`mass_centre_shift` returns, per ``n``, the coupled
frequencies of the sine modes of the paper's model (:func:`ftvib.free.sine_modes.coupled_modes`)
and of the model with that term in force (:func:`ftvib.free.model_modes.coupled_modes`: the
exact roots of ``det(K_n - omega^2 M_n) = 0`` with the full mass matrix of the derived
energy) -- the model's own frequencies, not an estimate.  Used by ``ftvib section`` and the
report's cross-section section.
"""

from __future__ import annotations

from ftvib.free import model_modes, sine_modes
from ftvib.model.beam import Beam
from ftvib.model.terms import ModelTerms


def mass_centre_shift(
    beam: Beam, offset: float, n_max: int = 3
) -> list[tuple[int, float, float, float, float]]:
    """Return the coupled frequencies of ``n = 1..n_max`` without and with the mass centre at ``offset``.

    Parameters
    ----------
    beam : Beam
        The beam (``ThetaM`` the polar mass moment about S).
    offset : float
        ``d``, the height of the mass centre above S (m), along the axis of ``zM``.
    n_max : int
        Half-wave numbers ``n = 1..n_max``.

    Returns
    -------
    list of (n, omega_low, omega_high, omega_low_d, omega_high_d)
        In rad/s; ``_d`` with the mass centre at ``offset`` (the paper's values for 0).
    """
    paper = sine_modes.coupled_modes(beam, n_max).omega
    model = ModelTerms(mass_centre=offset)
    shifted = model_modes.coupled_modes(beam, model, n_max).omega if model.names else paper
    return [
        (n, float(paper[n - 1, 0]), float(paper[n - 1, 1]), float(shifted[n - 1, 0]),
         float(shifted[n - 1, 1]))
        for n in range(1, n_max + 1)
    ]  # fmt: skip
