"""Every solver on sections with tiny warping (tees) and on channels and U-troughs, against mpmath.

A tee's warping constant is only its secondary (through-thickness) warping, so ``CM <<
zM^2 Jz``: the modal stiffness ``K22 = (l/2) k^2 (E CM k^2 + E Jz zM^2 k^2 + G Jd)`` is
dominated by a term that the coupling ``K12^2 / K11`` cancels exactly.  Forming ``det K =
K11 K22 - K12^2`` in doubles lost up to ``log10(zM^2 Jz / CM)`` digits (measured: 13.2 digits
left for the tee below, 12.0 for the thin tee); :mod:`ftvib.forced.static` now uses the derived
``K^-1 (0, 1) = (-zM, 1) / S`` with ``S = (l/2) k^2 (E CM k^2 + G Jd)`` (kernel
``torque_flex``).  The sections come from :mod:`ftvib.crosssection` (plates in m).  The
references are the generated kernels' mpmath backend at 40-50 digits (:mod:`mpref` for the
moving load), where no cancellation matters.
"""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
import sympy as sp
from mpref import mp_history

from ftvib.codegen import kernel
from ftvib.crosssection import section_input, shapes
from ftvib.derivation.results import equations
from ftvib.forced.error_bound import rounding_bounds
from ftvib.forced.response import moving_load_response
from ftvib.forced.series import modal_series
from ftvib.forced.static import _coefficients, static_response
from ftvib.free.frequencies import coupled_frequencies
from ftvib.free.sine_modes import beam_args, coupled_modes
from ftvib.model.beam import Beam, MovingLoad


def _beam(shape: str, plates: list, span: float = 20.0) -> Beam:
    fields = section_input(shape, plates, density=7850.0).fields()
    return Beam(span=span, E=210e9, G=81e9, **fields)


SECTIONS = {
    # CM / (zM^2 Jz) = 1.1e-2 and 7.2e-4: warping is secondary only.
    "tee": lambda: _beam("T", shapes.tee(0.5, 0.3, 0.02, 0.012)),
    "thin tee": lambda: _beam("T", shapes.tee(1.2, 0.3, 0.004, 0.003)),
    "inverted tee": lambda: _beam("T", shapes.tee(0.5, 0.3, 0.02, 0.012, flange="bottom")),
    "channel": lambda: _beam("channel", shapes.channel(0.52, 1.22, 0.02, 0.016)),
    "U-trough": lambda: _beam("U", shapes.u_trough(1.5, 3.0, 0.03, 0.015, 0.4, 0.03)),
}


def _digits_of(beam: Beam) -> float:
    return float(np.log10(beam.zM**2 * beam.Jz / beam.CM))


def test_tees_have_tiny_warping() -> None:
    # The premise of this file: the tees lose 2 and 3 digits in det K (and the others don't).
    assert _digits_of(SECTIONS["tee"]()) > 1.9
    assert _digits_of(SECTIONS["thin tee"]()) > 3.1


def test_schur_complement_is_derived_exactly() -> None:
    d = equations()
    K = d.K_n
    S = d.torsion_S
    assert sp.simplify(K[0, 0] * S - (K[0, 0] * K[1, 1] - K[0, 1] ** 2)) == 0
    v, theta = d.torque_flex
    # K (v, theta) = (0, 1)
    assert sp.simplify(K[0, 0] * v + K[0, 1] * theta) == 0
    assert sp.simplify(K[0, 1] * v + K[1, 1] * theta - 1) == 0
    assert not S.has(sp.Symbol("J_z"))  # no E Jz zM^2 term left to cancel


@pytest.mark.parametrize("name", SECTIONS)
def test_static_coefficients_to_full_precision(name: str) -> None:
    beam = SECTIONS[name]()
    n = np.arange(1, 2001)
    _, _, v, theta = _coefficients(beam, n.size)  # what static_response sums
    kKM = kernel("modal_KM", "mpmath")
    with mpmath.workdps(50):
        B = [mpmath.mpf(b) for b in beam_args(beam)]
        for i in [*range(0, 2000, 7), 1999]:
            K11, K12, K22, _, _ = kKM(mpmath.mpf(int(n[i])), B)
            det = K11 * K22 - K12**2
            # A product and a quotient of the inputs: a few roundings, 1e-15 (measured 4.8e-16;
            # the old det K route left 5.6e-14 for the tee and 1.1e-12 for the thin tee).
            assert float(theta[i]) == pytest.approx(float(K11 / det), rel=1e-15, abs=0)
            assert float(v[i]) == pytest.approx(float(-K12 / det), rel=1e-15, abs=0)


def _mp_static(beam: Beam, P: float, e: float, a: float, x: float, N: int) -> dict[str, float]:
    """The static sine series (Eq. 18a-b without inertia) from ``K_n`` in 50 digits."""
    kKM, kw = kernel("modal_KM", "mpmath"), kernel("omega_k2", "mpmath")
    with mpmath.workdps(50):
        B = [mpmath.mpf(b) for b in beam_args(beam)]
        span, m = B[0], B[8]
        out = {"w": mpmath.mpf(0), "v": mpmath.mpf(0), "theta": mpmath.mpf(0)}
        for n in range(1, N + 1):
            K11, K12, K22, _, _ = kKM(mpmath.mpf(n), B)
            det = K11 * K22 - K12**2
            k = n * mpmath.pi / span
            s = mpmath.sin(k * a) * mpmath.sin(k * x)
            out["w"] += 2 * P / (m * span) / kw(mpmath.mpf(n), B) * s
            out["v"] += e * P * (-K12 / det) * s
            out["theta"] += e * P * (K11 / det) * s
        return {q: float(val) for q, val in out.items()}


@pytest.mark.parametrize("name", SECTIONS)
def test_static_response_against_mpmath(name: str) -> None:
    beam = SECTIONS[name]()
    N = 300
    got = static_response(beam, 1e5, 0.5, 0.37 * beam.span, x=0.5 * beam.span, n_terms=N)
    ref = _mp_static(beam, 1e5, 0.5, 0.37 * beam.span, 0.5 * beam.span, N)
    for q in ("w", "v", "theta"):
        # A sum of 300 terms of one sign pattern, each correct to a few ulp: 1e-14.
        assert float(got[q]) == pytest.approx(ref[q], rel=1e-14, abs=0), q


@pytest.mark.parametrize("name", SECTIONS)
def test_closed_form_frequencies_and_modes_against_mpmath(name: str) -> None:
    beam = SECTIONS[name]()
    modes = coupled_modes(beam, 40)
    kc, kKM = kernel("omega2_coupled", "mpmath"), kernel("modal_KM", "mpmath")
    with mpmath.workdps(40):
        B = [mpmath.mpf(b) for b in beam_args(beam)]
        for i in (0, 1, 9, 39):
            nn = mpmath.mpf(i + 1)
            K11, K12, K22, M11, M22 = kKM(nn, B)
            for j, w2 in enumerate(kc(nn, B)):
                # 1e-13: the kernels' ~30 roundings (measured 2e-16 relative).
                assert modes.omega[i, j] ** 2 == pytest.approx(float(w2), rel=1e-13, abs=0)
                # The mode vector is a null vector: the residual of both rows, relative to
                # the size of their terms, at rounding level (measured < 3e-16).
                Z, Psi = mpmath.mpf(modes.v_part[i, j]), mpmath.mpf(modes.theta_part[i, j])
                r1 = (K11 - w2 * M11) * Z + K12 * Psi
                r2 = K12 * Z + (K22 - w2 * M22) * Psi
                s1 = (abs(K11) + w2 * M11) * abs(Z) + abs(K12 * Psi)
                s2 = abs(K12 * Z) + (abs(K22) + w2 * M22) * abs(Psi)
                assert abs(r1) <= 1e-14 * s1 and abs(r2) <= 1e-14 * s2


@pytest.mark.parametrize("name", ["tee", "thin tee", "channel", "U-trough"])
def test_determinant_route_agrees_with_the_closed_form(name: str) -> None:
    beam = SECTIONS[name]()
    closed = coupled_frequencies(beam, 4)
    det = coupled_frequencies(beam, 4, 15, "determinant")
    for a, b in zip(closed, det, strict=True):
        # 1e-13: both are double roundings of the same root (measured 1.4e-16).
        assert b.omega == pytest.approx(a.omega, rel=1e-13, abs=0)
        assert (a.n, a.branch) == (b.n, b.branch)


@pytest.mark.parametrize("name", SECTIONS)
@pytest.mark.parametrize("speed", [20.0, 80.0])
def test_moving_load_response_against_mpmath(name: str, speed: float) -> None:
    beam = SECTIONS[name]()
    load = MovingLoad(1e5, 0.5, speed)
    resp = moving_load_response(beam, load, modes=16, t_after_exit=0.5)
    idx = np.linspace(0, resp.t.size - 1, 21).astype(int)
    ref = mp_history(beam, load, resp.x, 16, resp.t[idx].tolist())
    bound = rounding_bounds(modal_series(beam, 16, resp.x), np.array([speed]), resp.t[-1:])
    for q in ("w", "v", "theta"):
        got, want = getattr(resp, q)[idx], np.array(ref[q])
        err = np.max(np.abs(got - want))
        # 1e-12 of the largest value, as tests/unit/test_numerics_hard.py (measured at most
        # 5e-15), and within the a-priori bound of ftvib.forced.error_bound.
        assert err <= 1e-12 * np.max(np.abs(want)), q
        assert err <= bound[q][0] * (load.P if q == "w" else load.e * load.P), q


def _mp_pencil_roots(beam: Beam, d: float, n: int) -> list[float]:
    """Frequencies of Eq. (5) for ``sin(n pi x / l)`` with mass ``[[m, m d], [m d, ThetaM]]``."""
    with mpmath.workdps(50):
        g = {k: mpmath.mpf(v) for k, v in beam.as_dict().items()}
        k = n * mpmath.pi / g["span"]
        K11 = g["E"] * g["Jz"] * k**4
        K12 = K11 * g["zM"]
        K22 = g["E"] * (g["CM"] + g["zM"] ** 2 * g["Jz"]) * k**4 + g["G"] * g["Jd"] * k**2
        m11, m12, m22 = g["m"], g["m"] * d, g["ThetaM"]
        a = m11 * m22 - m12**2
        b = -(K11 * m22 + K22 * m11 - 2 * K12 * m12)
        disc = mpmath.sqrt(b * b - 4 * a * (K11 * K22 - K12**2))
        return [float(mpmath.sqrt((-b + s * disc) / (2 * a))) for s in (-1, 1)]


@pytest.mark.parametrize("name", SECTIONS)
def test_mass_offset_frequency_estimate_against_mpmath(name: str) -> None:
    from ftvib.free.mass_centre import mass_centre_shift

    beam = SECTIONS[name]()
    for d in (0.0, 0.3 * beam.zM):
        for n, lo, hi, lo_d, hi_d in mass_centre_shift(beam, d, 3):
            got = (lo, hi) if d == 0.0 else (lo_d, hi_d)
            # A 2x2 quadratic in a few roundings: 1e-15 (measured 3.1e-16; forming det K in
            # doubles left 6.7e-15 for the thin tee).
            assert list(got) == pytest.approx(_mp_pencil_roots(beam, d, n), rel=1e-15, abs=0)
