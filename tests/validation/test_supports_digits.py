"""Validation of the certified digits and the count on nearly coincident roots (:mod:`ftvib.free.supports`).

Sources
-------
* An independent computation at higher precision: the Illinois method on the mpmath
  determinant of the assembled exact dynamic stiffness (another formulation: pieces of each
  span, mpmath ``expm`` and ``det``; :func:`ftvib.free.supports.roots.refine_stiffness_mp`)
  at 40 digits, and the certified roots themselves at twice the digits.
* Two equal spans over a middle fork (Blevins, *Formulas for Natural Frequency and Mode
  Shape*, 1979, Table 8-2): every mode is antisymmetric (each span a fork-fork span: the
  closed form, Eqs. 7 and 11, :mod:`ftvib.free.frequencies`, in mpmath) or symmetric (slopes
  and warping zero at the pier: each span clamped-fork), so the two-span spectrum is the
  union of the two single spans' spectra, and a symmetric and an antisymmetric coupled root
  may cross as a property varies (symmetry allows the crossing).

Coverage: the 30 digits of 12 coupled roots of a three-span beam equal the 60-digit ones
rounded, and the first ones equal the stiffness-determinant roots at 40 digits; on two equal
spans with ``ThetaM`` tuned so that a symmetric and an antisymmetric coupled root lie
``1e-8`` apart (relative), the count parts them, both are reported in order, each is its
single span's root to 25 digits; the count equals the rank between consecutive roots of a
three-span beam up to the 30th.
"""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
import scipy.optimize

from ftvib import paper_beam
from ftvib.free.frequencies import coupled_frequencies, format_digits
from ftvib.free.sine_modes import beam_args
from ftvib.free.supports.count import count_below, make_mesh
from ftvib.free.supports.member import member_model
from ftvib.free.supports.roots import _refine, certified_frequencies, refine_stiffness_mp
from ftvib.model.beam import Beam
from ftvib.model.supports import Supports

THREE_SPANS = Supports("fork", "fork", spans=(20.0, 30.0, 20.0))

#: The relative gap of the two tuned roots (the issue asks for closer than 1e-6).
GAP = 1e-8


def _three_span_beam() -> Beam:
    return paper_beam().with_(span=70.0)


def test_30_digits_are_the_60_digit_roots_rounded() -> None:
    beam = _three_span_beam()
    d30 = certified_frequencies(beam, THREE_SPANS, "coupled", 12, digits=30)
    d60 = certified_frequencies(beam, THREE_SPANS, "coupled", 12, digits=60)
    with mpmath.workdps(80):
        for a, b in zip(d30, d60, strict=True):
            assert a.rank == b.rank
            assert a.omega_digits == format_digits(mpmath.mpf(b.omega_digits), 30)
            assert a.omega == b.omega  # both the double nearest the root


@pytest.mark.parametrize("block", ["vertical", "coupled"])
def test_digits_agree_with_the_stiffness_determinant_at_40_digits(block: str) -> None:
    beam = _three_span_beam()
    supports = Supports("clamped", "fork", spans=THREE_SPANS.spans)
    got = certified_frequencies(beam, supports, block, 2, digits=30)
    model = member_model(block, beam_args(beam))
    for f in got:
        lo, hi = f.bracket
        mesh = make_mesh(beam, supports, block, hi)
        omega = _refine(model, mesh, f.rank, lo, hi)
        ref = refine_stiffness_mp(beam, mesh, block, omega, lo, hi, 40, 1)
        with mpmath.workdps(60):
            # the reference has 40 digits (+ guard): rounding it to 30 is exact unless the
            # root lies within 1e-40 of a rounding tie, which these do not
            assert f.omega_digits == format_digits(ref, 30), (f.rank, ref)


def _tuned_two_span_beam() -> tuple[Beam, Beam, float]:
    """The paper's section on 2 x 25 m with ``ThetaM`` scaled by ``p``: the symmetric 3rd
    (clamped-fork span) root ``GAP`` above the antisymmetric 4th (fork-fork span) one."""
    base = paper_beam().with_(span=25.0)
    clamped_fork = Supports("clamped", "fork", spans=(25.0,))

    def gap(p: float) -> float:
        half = base.with_(ThetaM=base.ThetaM * p)
        sym = certified_frequencies(half, clamped_fork, "coupled", 3)[2].omega
        anti = coupled_frequencies(half, 4)[3].omega
        return sym / anti - 1.0 - GAP

    # the crossing lies between these factors (sym above anti at 0.5, below at 0.75)
    p = scipy.optimize.brentq(gap, 0.5, 0.75, xtol=1e-15)
    half = base.with_(ThetaM=base.ThetaM * p)
    return half, half.with_(span=50.0), p


def test_count_parts_a_symmetric_and_an_antisymmetric_root_1e8_apart() -> None:
    half, beam, _ = _tuned_two_span_beam()
    two_spans = Supports("fork", "fork", spans=(25.0, 25.0))
    got = certified_frequencies(beam, two_spans, "coupled", 8, digits=30)
    anti = coupled_frequencies(half, 4, digits=30)[3]
    sym = certified_frequencies(half, Supports("clamped", "fork", spans=(25.0,)), "coupled", 3, 30)[
        2
    ]
    assert [f.rank for f in got] == list(range(1, 9))
    low, high = got[5], got[6]  # ranks 6 and 7 of the union: antisymmetric, then symmetric
    assert low.bracket[1] <= high.bracket[0]  # the count parted them
    assert high.omega / low.omega - 1 == pytest.approx(GAP, rel=1e-4)  # tuning to ~1e-12
    with mpmath.workdps(40):
        for f, ref in ((low, anti.omega_digits), (high, sym.omega_digits)):
            assert abs(mpmath.mpf(f.omega_digits) / mpmath.mpf(ref) - 1) < mpmath.mpf("1e-25")
    model = member_model("coupled", beam_args(beam))
    mesh = make_mesh(beam, two_spans, "coupled", 2 * got[7].omega)
    assert count_below(model, mesh, 0.5 * (low.omega + high.omega)) == 6
    assert count_below(model, mesh, low.omega * (1 - GAP / 4)) == 5
    assert count_below(model, mesh, high.omega * (1 + GAP / 4)) == 7


def test_count_is_the_rank_between_the_roots_up_to_the_30th() -> None:
    beam = _three_span_beam()
    supports = Supports("clamped", "fork", spans=THREE_SPANS.spans)
    got = np.array([f.omega for f in certified_frequencies(beam, supports, "coupled", 31)])
    model = member_model("coupled", beam_args(beam))
    mesh = make_mesh(beam, supports, "coupled", got[-1])
    between = 0.5 * (got[:-1] + got[1:])
    assert [count_below(model, mesh, w) for w in between] == list(range(1, 31))
