"""Determinant route vs closed form: the coupled frequencies of Eqs. (9)-(13) vs Eq. (11).

Source: Michaltsos, Sarantithou & Sophianopoulos, J. Sound Vib. 280 (2005) 479-494,
Sec. 2.2.  The paper finds ``omega_sigma`` as the roots of the 8x8 boundary-condition
determinant (Eqs. 12-13); for the simply supported beam the exact modes are
``sin(n pi x / l)`` and Eq. (11) at ``rho = i n pi / l`` gives them in closed form.  The two
routes share only the derivation of Eqs. (8)-(11), so their agreement checks the
determinant assembly, the root finding and the closed form against each other.

Beams: the paper's bridge (Sec. 3.1, :func:`ftvib.model.beam.paper_beam`) and two sections
whose properties are computed from their dimensions in :mod:`sections` (a monosymmetric
plate girder, Trahair 1993; a channel used as a U-girder, AISC Design Guide 9).

Coverage: first 10 coupled frequencies at 30 digits (all three beams), the same ranking,
``n`` and branch; mode shapes from the null vector vs the sine modes; the acceptance test
rejecting a degenerate null vector; ``zM = 0`` by the decoupled problems; weak coupling ``zM -> 0`` tends to
the uncoupled frequencies as ``zM^2``.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from sections import plate_girder, u_girder

from ftvib.free.determinant.matrix import characteristic_roots, normalised_determinant
from ftvib.free.determinant.modes import accept, energy_branch, null_mode
from ftvib.free.determinant.roots import find_roots
from ftvib.free.frequencies import coupled_frequencies
from ftvib.free.sine_modes import mp_beam
from ftvib.model.beam import paper_beam

BEAMS = {"paper_bridge": paper_beam, "plate_girder": plate_girder, "u_girder": u_girder}

DIGITS = 30


@pytest.fixture(scope="module", params=sorted(BEAMS))
def solved(request: pytest.FixtureRequest):
    """(beam, determinant modes at 30 digits, closed form at 45 digits) for one beam."""
    beam = BEAMS[request.param]()
    modes = find_roots(beam, 10, DIGITS)
    closed = coupled_frequencies(beam, 10, digits=45)
    return beam, modes, closed


def test_first_ten_agree_to_30_digits(solved) -> None:
    beam, modes, closed = solved
    with mpmath.workdps(60):
        for mode, ref in zip(modes, closed, strict=True):
            rel = abs(mode.omega - mpmath.mpf(ref.omega_digits)) / mpmath.mpf(ref.omega_digits)
            # Each determinant root is certified to 31 significant digits (sign change
            # across omega (1 -+ 1e-31)); the closed form is good to ~45 digits.  So a
            # relative difference above 1e-30 is a real disagreement.
            assert rel < mpmath.mpf("1e-30"), (ref.rank, mpmath.nstr(rel, 5))


def test_ranking_n_and_branch_agree(solved) -> None:
    beam, modes, closed = solved
    assert [m.n for m in modes] == [c.n for c in closed]
    assert [energy_branch(m, beam)[0] for m in modes] == [c.branch for c in closed]


def test_lateral_per_rotation_agrees(solved) -> None:
    beam, modes, closed = solved
    for mode, ref in zip(modes, closed, strict=True):
        # Z/Psi from quadrature of the null-vector shape (double precision) vs the closed
        # form: both are double-precision results of O(1) conditioning.
        assert energy_branch(mode, beam)[1] == pytest.approx(ref.lateral_per_rotation, rel=1e-10)


def test_null_vector_mode_is_the_sine_mode(solved) -> None:
    beam, modes, _ = solved
    x = np.linspace(0.0, beam.span, 101)
    for mode in modes:
        shape = np.sin(mode.n * math.pi * x / beam.span)
        theta = mode.theta(x)
        # thetabar is scaled to max 1 at one of 65 sample points, so compare up to sign and
        # scale; the exponentials of the scaled basis are O(1), so 1e-12 absolute holds.
        scale = theta[np.argmax(np.abs(shape))] / shape[np.argmax(np.abs(shape))]
        assert np.max(np.abs(theta - scale * shape)) < 1e-12


def test_accepted_modes_pass_the_documented_test(solved) -> None:
    _, modes, _ = solved
    for mode in modes:
        assert accept(mode)
        assert mode.shape_ratio > 0.1  # a sine: about 0.5-1 (see ftvib.free.determinant.modes)


def test_degenerate_null_vector_is_rejected() -> None:
    """Two equal characteristic roots give two equal columns: det = 0 with thetabar = 0."""
    beam = paper_beam()
    with mpmath.workdps(40):
        B = mp_beam(beam)
        omega = mpmath.mpf(20)  # not an eigenvalue
        rho = characteristic_roots(omega, B)
        assert abs(normalised_determinant(omega, B)) > mpmath.mpf("1e-6")
        degenerate = [rho[0], rho[0], *rho[2:]]
        mode = null_mode(omega, B, rho=degenerate)
        assert mode.sigma_min < mpmath.mpf("1e-30")  # the matrix is singular ...
        assert mode.shape_ratio < mpmath.mpf("1e-30")  # ... but the shape vanishes
        assert not accept(mode)
        assert not accept(null_mode(omega, B))  # and a non-root fails criterion 1


def test_zero_zM_gives_the_decoupled_problems() -> None:
    """zM = 0: the lateral and torsional problems (tests/validation/test_degenerate_sections.py)."""
    beam = paper_beam().with_(zM=0.0)
    closed = coupled_frequencies(beam, 3)
    det = find_roots(beam, 3, 20)
    for a, b in zip(closed, det, strict=True):
        assert float(b.omega) == pytest.approx(a.omega, rel=1e-14)  # both double roundings
        assert (a.n, a.branch) == (b.n, energy_branch(b, beam)[0])


def test_weak_coupling_tends_to_uncoupled_as_zM_squared() -> None:
    """zM -> 0: lateral E Jz k^4 / m and torsional (E CM k^4 + G Jd k^2) / ThetaM (Eq. 5)."""
    base = plate_girder()
    k = math.pi / base.span
    lateral = math.sqrt(base.E * base.Jz * k**4 / base.m)
    torsional = math.sqrt((base.E * base.CM * k**4 + base.G * base.Jd * k**2) / base.ThetaM)
    errors = []
    for zM in (1e-3, 1e-4):
        beam = base.with_(zM=zM)
        modes = [m for m in find_roots(beam, 4, 20) if m.n == 1]
        low, high = sorted(float(m.omega) for m in modes)
        ref_low, ref_high = sorted((lateral, torsional))
        errors.append((abs(low / ref_low - 1), abs(high / ref_high - 1)))
    for e1, e2 in zip(errors[0], errors[1], strict=True):
        assert e1 < 1e-4
        # Second-order perturbation: the shift scales as zM^2, so a 10x smaller zM gives a
        # 100x smaller shift (80-125: the O(zM^4) term and rounding of ~1e-16 are tiny).
        assert 80 < e1 / e2 < 125


@pytest.mark.parametrize("omega", ["0.5", "7", "41.2364193510352184406876911303324", "3000"])
def test_polished_roots_are_mpmaths_polyroots(omega: str) -> None:
    """Eq. (11)'s quartic in s: numpy's double-precision roots polished by Newton equal
    mpmath.polyroots at the working precision (40 digits; agreement to 1e-38 relative,
    the last two digits left to rounding), including at a root of the determinant."""
    from ftvib.codegen import kernel
    from ftvib.free.determinant.matrix import _polished_roots

    with mpmath.workdps(40):
        B = mp_beam(paper_beam())
        coeffs = kernel("charpoly", "mpmath")(mpmath.mpf(omega), B)
        polished = _polished_roots(coeffs)
        assert polished is not None
        ref = mpmath.polyroots(coeffs, maxsteps=200, extraprec=mpmath.mp.prec)
        key = lambda z: (mpmath.re(z), mpmath.im(z))  # noqa: E731
        for a, b in zip(
            sorted(map(mpmath.mpc, polished), key=key), sorted(ref, key=key), strict=True
        ):
            assert abs(a - b) <= mpmath.mpf("1e-38") * abs(b)


def test_polished_roots_decline_what_double_cannot_start() -> None:
    """Coefficients beyond double range, or a double root: None (polyroots is used)."""
    from ftvib.free.determinant.matrix import _polished_roots

    with mpmath.workdps(40):
        assert _polished_roots([mpmath.mpf("1e400"), 1, 1, 1, 1]) is None
        assert _polished_roots([1, -2, 1]) is None  # (s - 1)^2
