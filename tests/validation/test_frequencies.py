"""Closed-form frequencies: limits, bounds, Rayleigh monotonicity, kernels, orthogonality.

Sources: Michaltsos, Sarantithou & Sophianopoulos, J. Sound Vib. 280 (2005) 479-494,
Eqs. (5), (7), (11), (15); Rayleigh's principle (Lord Rayleigh, *The Theory of Sound*,
1877; e.g. L. Meirovitch, *Principles and Techniques of Vibrations*, Prentice Hall, 1997,
Sec. 7.5): each natural frequency is a min-max of the Rayleigh quotient ``U / T``, so it
cannot decrease when the strain energy grows (``Jz`` with ``CM`` fixed, ``CM``, ``Jd``) and
cannot increase when the kinetic energy grows (``m``, ``ThetaM``).

Coverage:

* Eq. (7) against ``n^2 pi^2 sqrt(E Jy / (m l^4))`` written out here.
* ``zM = 0``: the coupled pair is the uncoupled lateral ``E Jz k^4 / m`` and torsional
  ``(E CM k^4 + G Jd k^2) / ThetaM`` frequencies (``k = n pi / l``).
* Bracketing: for each ``n`` the lower coupled frequency is at most, the upper at least,
  both uncoupled ones (eigenvalues of a 2x2 symmetric pencil enclose its diagonal
  Rayleigh quotients), on the three documented beams and on random beams.
* Rayleigh monotonicity for every ``n``, both branches, and for the first three ranked.
* numpy and mpmath kernels agree to ~1e-13 relative.
* Orthogonality (15) of the closed-form modes, same ``n`` and different ``n``; of the
  determinant's null-vector modes; and closed-form vs determinant of the same mode (= 1).
* The mpmath strings of the closed form are stable under a change of working precision.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from sections import plate_girder, u_girder

from ftvib.codegen import kernel
from ftvib.free.determinant.roots import find_roots
from ftvib.free.frequencies import coupled_frequencies, vertical_frequencies
from ftvib.free.orthogonality import orthogonality_matrix, sine_modes
from ftvib.free.parametric import fig3_study, ranked_coupled_batch
from ftvib.free.sine_modes import beam_args, coupled_modes
from ftvib.model.beam import Beam, paper_beam

BEAMS = {"paper_bridge": paper_beam, "plate_girder": plate_girder, "u_girder": u_girder}


def uncoupled(beam: Beam, n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Lateral and torsional frequencies of the decoupled problem (Eq. 5 with zM = 0)."""
    k = n * math.pi / beam.span
    lateral = np.sqrt(beam.E * beam.Jz * k**4 / beam.m)
    torsional = np.sqrt((beam.E * beam.CM * k**4 + beam.G * beam.Jd * k**2) / beam.ThetaM)
    return lateral, torsional


@pytest.mark.parametrize("name", sorted(BEAMS))
def test_vertical_eq7(name: str) -> None:
    beam = BEAMS[name]()
    table = vertical_frequencies(beam, 8)
    for v in table:
        expected = v.n**2 * math.pi**2 * math.sqrt(beam.E * beam.Jy / (beam.m * beam.span**4))
        assert v.omega == pytest.approx(expected, rel=1e-14)  # a few roundings


@pytest.mark.parametrize("name", sorted(BEAMS))
def test_zero_zM_gives_uncoupled(name: str) -> None:
    beam = BEAMS[name]().with_(zM=0.0)
    modes = coupled_modes(beam, 12)
    lateral, torsional = uncoupled(beam, modes.n.astype(float))
    got = np.sort(modes.omega, axis=1)
    ref = np.sort(np.stack([lateral, torsional], axis=1), axis=1)
    np.testing.assert_allclose(got, ref, rtol=1e-13)  # a few roundings in both formulas
    # Branch labels: the lateral mode has no rotation, the torsional none of v.
    is_lat = np.isclose(modes.omega, lateral[:, None], rtol=1e-13)
    np.testing.assert_array_equal(modes.lateral, is_lat)
    assert np.all(np.where(modes.lateral, modes.theta_part, modes.v_part) == 0.0)


def _check_brackets(beam: Beam) -> None:
    modes = coupled_modes(beam, 20)
    lateral, torsional = uncoupled(beam, modes.n.astype(float))
    lo, hi = np.minimum(lateral, torsional), np.maximum(lateral, torsional)
    # 1e-12 relative: rounding of the two closed forms (the bounds can be tight when the
    # coupling is weak).
    assert np.all(modes.omega[:, 0] <= lo * (1 + 1e-12))
    assert np.all(modes.omega[:, 1] >= hi * (1 - 1e-12))


@pytest.mark.parametrize("name", sorted(BEAMS))
def test_coupled_pair_brackets_uncoupled(name: str) -> None:
    _check_brackets(BEAMS[name]())


positive = st.floats(min_value=0.1, max_value=10.0)


@settings(derandomize=True, max_examples=60, deadline=None)
@given(positive, positive, positive, positive, positive, positive, st.floats(-3.0, 3.0))
def test_brackets_on_random_beams(fz, fd, fc, fm, ft, fl, zM) -> None:
    base = paper_beam()
    beam = base.with_(
        Jz=base.Jz * fz, Jd=base.Jd * fd, CM=base.CM * fc, m=base.m * fm,
        ThetaM=base.ThetaM * ft, span=base.span * fl, zM=zM,
    )  # fmt: skip
    _check_brackets(beam)


STIFFNESS = ("Jz", "CM", "Jd")
MASS = ("m", "ThetaM")


@pytest.mark.parametrize("name", sorted(BEAMS))
@pytest.mark.parametrize("parameter", STIFFNESS + MASS)
def test_rayleigh_monotonicity_every_mode(name: str, parameter: str) -> None:
    beam = BEAMS[name]()
    basic = getattr(beam, parameter)
    values = np.linspace(0.3 * basic, 3.0 * basic, 201)
    args = list(beam_args(beam))
    args[list(beam.as_dict()).index(parameter)] = values[None, :]
    n = np.arange(1, 16, dtype=float)[:, None]
    lower, upper = kernel("omega2_coupled")(n, tuple(args))
    for branch in (lower, upper):
        step = np.diff(branch, axis=1) / branch[:, 1:]
        # Allow a relative decrease (increase) of 1e-13 per step: rounding only.
        if parameter in STIFFNESS:
            assert np.all(step >= -1e-13), parameter
        else:
            assert np.all(step <= 1e-13), parameter


def test_rayleigh_monotonicity_first_three_ranked() -> None:
    study = fig3_study(steps=101)
    for parameter, result in study.items():
        step = np.diff(result.omega, axis=0) / result.omega[1:]
        if parameter in STIFFNESS:
            assert np.all(step >= -1e-13), parameter
        else:
            assert np.all(step <= 1e-13), parameter


def test_ranked_batch_matches_scalar_ranking() -> None:
    beam = paper_beam()
    omega, n, lateral = ranked_coupled_batch(beam_args(beam), 6)
    table = coupled_frequencies(beam, 6)
    np.testing.assert_allclose(omega[0], [c.omega for c in table], rtol=1e-15)
    assert list(n[0]) == [c.n for c in table]
    assert [("lateral" if b else "torsional") for b in lateral[0]] == [c.branch for c in table]


def _random_beams(count: int) -> list[Beam]:
    rng = np.random.default_rng(20050479)
    base = paper_beam()
    out = []
    for _ in range(count):
        f = rng.uniform(0.3, 3.0, size=6)
        out.append(
            base.with_(
                Jz=base.Jz * f[0],
                Jd=base.Jd * f[1],
                CM=base.CM * f[2],
                m=base.m * f[3],
                ThetaM=base.ThetaM * f[4],
                zM=float(rng.uniform(-3, 3)),
            )  # fmt: skip
        )
    return out


@pytest.mark.parametrize("name", ["omega_k2", "omega2_coupled", "charpoly", "bc_column"])
def test_numpy_and_mpmath_kernels_agree(name: str) -> None:
    knp, kmp = kernel(name), kernel(name, "mpmath")
    rng = np.random.default_rng(7)
    for beam in _random_beams(8):
        args = beam_args(beam)
        B = tuple(mpmath.mpf(a) for a in args)
        if name in ("omega_k2", "omega2_coupled"):
            inputs = [(n,) for n in (1, 2, 5, 17)]
        elif name == "charpoly":
            inputs = [(w,) for w in rng.uniform(0.5, 500.0, size=4)]
        else:
            inputs = [
                (complex(re, im), w)
                for re, im, w in zip(
                    rng.uniform(-0.3, 0.3, 4),
                    rng.uniform(-0.3, 0.3, 4),
                    rng.uniform(1, 300, 4),
                    strict=True,
                )
            ]
        for inp in inputs:
            got = np.atleast_1d(np.asarray(knp(*inp, args), dtype=complex))
            with mpmath.workdps(30):
                ref = kernel_values(kmp(*[mpmath.mpmathify(v) for v in inp], B))
            scale = np.max(np.abs(ref))
            # ~1e-13 relative: the numpy kernels round at every operation (<= a few
            # hundred operations of O(1) conditioning); measured worst ~1e-15.  For the
            # column the scale is the largest entry (the entries span many magnitudes).
            tol = 1e-13 * (scale if name == "bc_column" else np.abs(ref))
            assert np.all(np.abs(got - ref) <= tol), (name, inp)


def kernel_values(out: object) -> np.ndarray:
    values = out if isinstance(out, tuple) else (out,)
    return np.array([complex(v) for v in values])


@pytest.mark.parametrize("name", sorted(BEAMS))
def test_orthogonality_closed_form(name: str) -> None:
    beam = BEAMS[name]()
    modes = sine_modes(beam, 12)
    assert any(a.n == b.n for i, a in enumerate(modes) for b in modes[i + 1 :])  # same n
    G = orthogonality_matrix(modes, beam)
    # Eq. (15): off-diagonal terms vanish; Gauss-Legendre with 128 nodes is exact to
    # rounding for these sines, so 1e-13 of the diagonal.
    assert np.max(np.abs(G - np.eye(len(modes)))) < 1e-13


@pytest.mark.parametrize("name", ["paper_bridge", "u_girder"])
def test_orthogonality_determinant_modes(name: str) -> None:
    beam = BEAMS[name]()
    det_modes = find_roots(beam, 6, 20)
    cf_modes = sine_modes(beam, 6)
    assert any(a.n == b.n for i, a in enumerate(det_modes) for b in det_modes[i + 1 :])
    G = orthogonality_matrix(det_modes + cf_modes, beam)
    k = len(det_modes)
    # Same tolerance as above: the null-vector shapes are evaluated in double precision.
    assert np.max(np.abs(G[:k, :k] - np.eye(k))) < 1e-13
    # Determinant mode i is closed-form mode i: normalised inner product +-1.
    assert np.max(np.abs(np.abs(np.diag(G[:k, k:])) - 1.0)) < 1e-13


def test_mpmath_digits_are_stable() -> None:
    beam = paper_beam()
    short = coupled_frequencies(beam, 10, digits=30)
    long = coupled_frequencies(beam, 10, digits=60)
    for a, b in zip(short, long, strict=True):
        with mpmath.workdps(80):
            rel = abs(mpmath.mpf(a.omega_digits) / mpmath.mpf(b.omega_digits) - 1)
        assert rel <= mpmath.mpf("5e-30")  # rounding to 30 significant digits
        assert len(a.omega_digits.replace(".", "").lstrip("0")) == 30
        assert a.omega == float(mpmath.mpf(b.omega_digits))  # double nearest to the value
