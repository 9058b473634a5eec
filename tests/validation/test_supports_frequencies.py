"""Validation of the exact frequencies on any supports (:mod:`ftvib.free.supports`).

Sources
-------
* Blevins, *Formulas for Natural Frequency and Mode Shape*, 1979, Table 8-1: the first two
  ``beta l`` of the clamped-clamped (4.73004074, 7.85320462), clamped-pinned (3.92660231,
  7.06858275) and clamped-free (1.87510407, 4.69409113) beams, roots of ``cos cosh = 1``,
  ``tan = tanh`` and ``cos cosh = -1``; the vertical block is this beam.
* The paper's fork-supported single span: today's closed form (Eqs. 7 and 11,
  :mod:`ftvib.free.frequencies`), in mpmath from the exact input.
* With ``zM = 0`` the lateral equation is ``E Jz v'''' = m omega^2 v`` and the torsional one
  Vlasov's ``E CM theta'''' - G Jd theta'' = ThetaM omega^2 theta``; on forks their sine
  modes give ``(n pi / l)^2 sqrt(E Jz / m)`` and ``(n pi / l) sqrt((E CM (n pi / l)^2 + G Jd)
  / ThetaM)`` (Timoshenko & Gere 1961, Sec. 5.3 for the torsion).
* The finite elements of :mod:`ftvib.checks.fe_frequencies` (Rayleigh-Ritz: each FE frequency
  is an upper bound of the exact one of the same rank, the error falls as ``h^4``).

Coverage: the classical ``beta l`` to 1e-9; fork single span equal to the closed form to 25
digits; ``zM -> 0`` decouples for every support kind; a certified count on two roots
``1e-7`` apart; a three-span beam up to the 30th root against the FE bounds; exact vs FE
agreement for clamped, cantilever, two- and three-span beams with the FE convergence rate.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
import scipy.optimize

from ftvib import paper_beam
from ftvib.checks.fe_frequencies import fem_frequencies
from ftvib.free.frequencies import coupled_frequencies, vertical_frequencies
from ftvib.free.sine_modes import beam_args
from ftvib.free.supports.count import count_below, make_mesh
from ftvib.free.supports.member import member_model
from ftvib.free.supports.roots import certified_frequencies
from ftvib.model.supports import SUPPORT_KINDS, Supports

#: Blevins 1979, Table 8-1: the first two ``beta l`` (printed to 8 or 9 digits).
BLEVINS = {
    ("clamped", "clamped"): ((4.0, 5.0, 4.73004074), (7.5, 8.0, 7.85320462)),
    ("clamped", "fork"): ((3.5, 4.5, 3.92660231), (6.8, 7.3, 7.06858275)),
    ("clamped", "free"): ((1.0, 2.5, 1.87510407), (4.0, 5.0, 4.69409113)),
}
EQUATIONS = {
    ("clamped", "clamped"): lambda b: math.cos(b) * math.cosh(b) - 1.0,
    ("clamped", "fork"): lambda b: math.tan(b) - math.tanh(b),
    ("clamped", "free"): lambda b: math.cos(b) * math.cosh(b) + 1.0,
}


def omegas(result: list) -> np.ndarray:
    return np.array([f.omega for f in result])


@pytest.mark.parametrize("ends", list(BLEVINS))
def test_classical_beta_l(ends: tuple[str, str]) -> None:
    beam = paper_beam()
    got = omegas(certified_frequencies(beam, Supports(*ends, spans=(50.0,)), "vertical", 2))
    beta_l = 50.0 * (got**2 * beam.m / (beam.E * beam.Jy)) ** 0.25
    for k, (a, b, printed) in enumerate(BLEVINS[ends]):
        root = scipy.optimize.brentq(EQUATIONS[ends], a, b, xtol=1e-15)
        assert root == pytest.approx(printed, abs=6e-9)  # Blevins' rounding
        # 1e-9: the double-precision refinement (rtol 1e-15 on omega) and the
        # conditioning of the 2-node dynamic stiffness leave far less.
        assert beta_l[k] == pytest.approx(root, rel=1e-9)


def test_fork_single_span_equals_the_closed_form_to_25_digits() -> None:
    beam = paper_beam()
    supports = Supports(spans=(50.0,))
    exact_v = certified_frequencies(beam, supports, "vertical", 3, digits=30)
    exact_c = certified_frequencies(beam, supports, "coupled", 4, digits=30)
    closed_v = vertical_frequencies(beam, 3, digits=30)
    closed_c = coupled_frequencies(beam, 4, digits=30)
    with mpmath.workdps(40):
        for got, ref in zip([*exact_v, *exact_c], [*closed_v, *closed_c], strict=True):
            a, b = mpmath.mpf(got.omega_digits), mpmath.mpf(ref.omega_digits)
            assert abs(a / b - 1) < mpmath.mpf("1e-25"), (got, ref)


@pytest.mark.parametrize("left", SUPPORT_KINDS)
def test_zero_zM_decouples(left: str) -> None:
    """With ``zM = 0`` the coupled block holds the lateral frequencies of the bending beam with Jz."""
    beam = paper_beam().with_(zM=0.0)
    right = "clamped" if left == "free" else "fork"
    supports = Supports(left, right, spans=(50.0,))
    vertical = omegas(certified_frequencies(beam, supports, "vertical", 3))
    coupled = omegas(certified_frequencies(beam, supports, "coupled", 12))
    for omega in vertical * math.sqrt(beam.Jz / beam.Jy):
        assert np.min(np.abs(coupled / omega - 1)) < 1e-9


def test_count_parts_two_roots_1e7_apart() -> None:
    """zM = 0, forks: ThetaM chosen so that the first torsional root is 1e-7 above the lateral one."""
    base = paper_beam().with_(zM=0.0)
    k = math.pi / base.span
    lateral = k**2 * math.sqrt(base.E * base.Jz / base.m)
    torsion = lateral * (1 + 1e-7)
    beam = base.with_(ThetaM=(base.E * base.CM * k**2 + base.G * base.Jd) * k**2 / torsion**2)
    supports = Supports(spans=(base.span,))
    got = certified_frequencies(beam, supports, "coupled", 3)
    assert [f.rank for f in got] == [1, 2, 3]
    assert got[0].omega == pytest.approx(lateral, rel=1e-12)
    assert got[1].omega == pytest.approx(torsion, rel=1e-12)
    assert got[0].bracket[1] <= got[1].bracket[0]  # the count parted them
    model = member_model("coupled", beam_args(beam))
    mesh = make_mesh(beam, supports, "coupled", 2 * got[2].omega)
    between = 0.5 * (lateral + torsion)
    assert count_below(model, mesh, lateral * (1 - 1e-9)) == 0
    assert count_below(model, mesh, between) == 1
    assert count_below(model, mesh, torsion * (1 + 1e-9)) == 2


def test_three_spans_to_the_30th_root_against_the_fe_bounds() -> None:
    """No root missed or counted twice: each exact root lies just below the FE root of its rank."""
    beam = paper_beam().with_(span=70.0)
    supports = Supports("clamped", "fork", spans=(20.0, 30.0, 20.0))
    exact = omegas(certified_frequencies(beam, supports, "coupled", 30))
    fe = fem_frequencies(beam, supports, n_per_span=48, count=30).coupled
    assert np.all(np.diff(exact) > 0)
    # Rayleigh-Ritz bound; 1e-6 is the FE eigensolver's rounding, eps cond(K), measured up to
    # 1e-6 for the lowest coupled modes at 64-128 elements a span (the exact roots agree with
    # their own mpmath refinement to 1e-12).
    assert np.all(exact <= fe * (1 + 1e-6))
    # 48 elements a span, 30th mode about 10 half-waves a span: FE error below 1e-3;
    # a missed root would shift every later rank by a whole mode spacing (> 2 %).
    assert np.all(fe / exact - 1 < 1e-3)


@pytest.mark.parametrize(
    ("supports", "block"),
    [
        (Supports("clamped", "clamped", spans=(50.0,)), "coupled"),
        (Supports("clamped", "free", spans=(50.0,)), "coupled"),
        (Supports("clamped", "free", spans=(50.0,)), "vertical"),
        (Supports("fork", "fork", spans=(20.0, 30.0)), "coupled"),
        (Supports("clamped", "fork", spans=(20.0, 30.0)), "vertical"),
        (Supports("fork", "fork", spans=(20.0, 30.0, 20.0)), "coupled"),
        (Supports("fork-warping-fixed", "clamped", spans=(15.0, 20.0, 15.0)), "coupled"),
        (Supports("free", "fork", spans=(10.0, 25.0, 15.0)), "vertical"),
    ],
)
def test_exact_and_fe_agree_to_the_fe_convergence(supports: Supports, block: str) -> None:
    beam = paper_beam().with_(span=supports.length)
    exact = omegas(certified_frequencies(beam, supports, block, 4))
    errors = [
        getattr(fem_frequencies(beam, supports, n_per_span=n, count=4), block) / exact - 1
        for n in (8, 16, 32)
    ]
    for e in errors:
        assert np.all(e > -1e-6)  # FE from above, to its eigensolver's rounding (see above)
    # h^4: 16 per halving, for the modes whose FE error at 32 elements is well above the
    # eigensolver's rounding at that mesh (about 1e-8)
    big = errors[2] > 3e-7
    ratio = errors[1][big] / errors[2][big]
    assert big.sum() >= 1 and np.all((ratio > 12) & (ratio < 20))
    assert np.all(errors[2] < 2e-5)
