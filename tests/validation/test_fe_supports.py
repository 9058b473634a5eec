"""Validation of the finite-element frequencies on any supports (:mod:`ftvib.checks.fe_frequencies`).

Sources
-------
* Euler-Bernoulli beams: Blevins, *Formulas for Natural Frequency and Mode Shape*, Van
  Nostrand Reinhold, 1979, Table 8-1: the first ``beta l`` of the clamped-clamped beam
  4.73004074, the clamped-pinned beam 3.92660231 and the cantilever 1.87510407, roots of
  ``cos(bl) cosh(bl) = 1``, ``tan(bl) = tanh(bl)`` and ``cos(bl) cosh(bl) = -1`` (the same
  table); ``omega = (beta l)^2 / l^2 sqrt(E Jy / m)``.  The vertical block ``w`` of the
  paper's Eq. (5a) is this beam.
* The paper's fork-supported single span: today's closed form (Eqs. 7 and 11,
  :mod:`ftvib.free.frequencies`).
* Continuous beams of equal spans: a mode of two equal spans over a middle fork is
  antisymmetric (each span a fork-fork span) or symmetric (slope and warping zero at the
  pier: each span clamped-fork), so the two-span spectrum is the union of these two single
  spans' spectra (Blevins 1979, Table 8-2, the two-span beam's first frequencies are those of
  the pinned-pinned and clamped-pinned span).

Coverage: the three classical ``beta l`` with the FE convergence rate fitted (Hermite cubics:
frequency errors of order ``h^4``, Strang & Fix 1973, Sec. 6.3); the fork single span against
the closed form, converging at the same rate; the two-span spectrum as the union of its halves
(an exact law of the discretisation, to rounding) and containing the single-span fork
frequencies; ``zM = 0`` decouples lateral bending from torsion for every support kind; the
three-span beam's frequencies rise with clamped ends (Rayleigh's principle); bad options.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.optimize

from ftvib import paper_beam
from ftvib.checks.fe_frequencies import fem_frequencies
from ftvib.free.frequencies import coupled_frequencies, vertical_frequencies
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.model.supports import SUPPORT_KINDS, Supports

#: Blevins 1979, Table 8-1, first mode (printed to 8 significant digits).
BLEVINS_BETA_L = {
    ("clamped", "clamped"): 4.73004074,
    ("clamped", "fork"): 3.92660231,
    ("clamped", "free"): 1.87510407,
}

#: The characteristic equations of Blevins 1979, Table 8-1, and a bracket of the first root.
CHARACTERISTIC = {
    ("clamped", "clamped"): (lambda b: math.cos(b) * math.cosh(b) - 1.0, (4.0, 5.0)),
    ("clamped", "fork"): (lambda b: math.tan(b) - math.tanh(b), (3.5, 4.5)),
    ("clamped", "free"): (lambda b: math.cos(b) * math.cosh(b) + 1.0, (1.0, 2.5)),
}

MESHES = (4, 8, 16, 32)


def beta_l(beam: Beam, omega: np.ndarray) -> np.ndarray:
    """``beta l`` of vertical bending frequencies: ``(omega^2 m / (E Jy))^(1/4) l``."""
    return beam.span * (omega**2 * beam.m / (beam.E * beam.Jy)) ** 0.25


def fitted_order(errors: list[float], meshes: tuple[int, ...] = MESHES) -> float:
    """Slope of ``log(error)`` against ``log(h)`` over ``meshes`` (``h = l / n``)."""
    h = 1.0 / np.array(meshes, dtype=float)
    return float(np.polyfit(np.log(h), np.log(np.abs(errors)), 1)[0])


@pytest.mark.parametrize("ends", list(BLEVINS_BETA_L))
def test_classical_beta_l_and_convergence(ends: tuple[str, str]) -> None:
    beam = paper_beam()
    equation, bracket = CHARACTERISTIC[ends]
    root = scipy.optimize.brentq(equation, *bracket, xtol=1e-15)
    # Blevins prints 8 digits: the root agrees to their rounding.
    assert root == pytest.approx(BLEVINS_BETA_L[ends], abs=5e-9)
    supports = Supports(*ends, spans=(beam.span,))
    got = [
        beta_l(beam, fem_frequencies(beam, supports, n_per_span=n, count=1).vertical)[0]
        for n in MESHES
    ]
    errors = [g / root - 1.0 for g in got]
    assert all(e > 0 for e in errors)  # Rayleigh-Ritz: the FE frequency lies above
    assert all(b < a for a, b in zip(errors, errors[1:], strict=False))
    assert fitted_order(errors) == pytest.approx(4.0, abs=0.3)
    assert errors[-1] < 2e-7  # 32 elements: within 1e-6 of Blevins' printed value
    assert got[-1] == pytest.approx(BLEVINS_BETA_L[ends], abs=1e-6)


def test_fork_single_span_converges_to_the_closed_form() -> None:
    beam = paper_beam()
    vertical = np.array([f.omega for f in vertical_frequencies(beam, 4)])
    coupled = np.array([f.omega for f in coupled_frequencies(beam, 4)])
    errors_v, errors_c = [], []
    for n in MESHES:
        fe = fem_frequencies(beam, n_per_span=n, count=4)
        errors_v.append(fe.vertical / vertical - 1.0)
        errors_c.append(fe.coupled / coupled - 1.0)
    ev, ec = np.array(errors_v), np.array(errors_c)
    assert np.all(ev > 0) and np.all(ec > 0)
    for k in range(4):
        assert fitted_order(list(ev[:, k])) == pytest.approx(4.0, abs=0.3)
        # 4 elements are too coarse for the coupled modes to be in their asymptotic range.
        assert fitted_order(list(ec[1:, k]), MESHES[1:]) == pytest.approx(4.0, abs=0.3)
    # At 32 elements a span the first modes agree to 1e-6 (the h^4 error of mode 1 is 6e-8).
    assert np.all(ev[-1, :2] < 2e-6) and np.all(ec[-1, :2] < 2e-6)


def test_two_spans_are_the_union_of_their_halves() -> None:
    """An exact law of the discretisation: antisymmetric (fork-fork) and symmetric (clamped-fork)."""
    beam = paper_beam()
    half = beam.with_(span=25.0)
    n = 8  # a coarse mesh: the law is exact for every mesh; rounding grows like cond(K) ~ n^4
    both = fem_frequencies(beam, Supports(spans=(25.0, 25.0)), n_per_span=n, count=12)
    fork = fem_frequencies(half, n_per_span=n, count=12)
    clamped = fem_frequencies(
        half, Supports("clamped", "fork", spans=(25.0,)), n_per_span=n, count=12
    )
    for block in ("vertical", "coupled"):
        union = np.sort(np.r_[getattr(fork, block), getattr(clamped, block)])[:12]
        np.testing.assert_allclose(getattr(both, block), union, rtol=1e-9)


def test_two_equal_spans_contain_the_single_span_fork_frequencies() -> None:
    beam = paper_beam()
    half = beam.with_(span=25.0)
    both = fem_frequencies(beam, Supports(spans=(25.0, 25.0)), n_per_span=32, count=12)
    for block, exact in (
        ("vertical", [f.omega for f in vertical_frequencies(half, 3)]),
        ("coupled", [f.omega for f in coupled_frequencies(half, 3)]),
    ):
        fe = getattr(both, block)
        for omega in exact:
            # The FE error of these modes at 32 elements a span is below 1e-5 (previous test).
            assert np.min(np.abs(fe / omega - 1.0)) < 1e-5, (block, omega)


@pytest.mark.parametrize("left", SUPPORT_KINDS)
def test_zero_zM_decouples_lateral_bending(left: str) -> None:
    """With ``zM = 0`` the ``v`` equation is ``E Jz v'''' + m v'' = 0``: the vertical beam with ``Jz``."""
    beam = paper_beam().with_(zM=0.0)
    right = "clamped" if left == "free" else "fork"
    supports = Supports(left, right, spans=(20.0, 30.0))
    fe = fem_frequencies(beam, supports, n_per_span=6, count=20)
    lateral = fe.vertical[:5] * math.sqrt(beam.Jz / beam.Jy)
    for omega in lateral:
        assert np.min(np.abs(fe.coupled / omega - 1.0)) < 1e-9


def test_clamping_raises_every_frequency() -> None:
    """Rayleigh's principle: more constraints, no lower frequency (three spans, 20-30-20 m)."""
    beam = paper_beam().with_(span=70.0)
    spans = (20.0, 30.0, 20.0)
    fork = fem_frequencies(beam, Supports(spans=spans), n_per_span=8, count=10)
    warp = fem_frequencies(
        beam, Supports("fork-warping-fixed", "fork-warping-fixed", spans), n_per_span=8, count=10
    )
    clamped = fem_frequencies(beam, Supports("clamped", "clamped", spans), n_per_span=8, count=10)
    assert np.all(warp.vertical == fork.vertical)  # warping does not touch w
    for block in ("vertical", "coupled"):
        assert np.all(getattr(clamped, block) >= getattr(warp, block))
    assert np.all(warp.coupled >= fork.coupled * (1 - 1e-12))


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"n_per_span": 1}, "n_per_span"),
        ({"n_per_span": 2.0}, "n_per_span"),
        ({"count": 0}, "count"),
        ({"count": 10**6}, "count"),
        ({"supports": Supports(spans=(20.0, 20.0))}, "supports.spans"),
    ],
)
def test_bad_options(kwargs: dict, field: str) -> None:
    with pytest.raises(InputError) as info:
        fem_frequencies(paper_beam(), **kwargs)
    assert info.value.field == field
