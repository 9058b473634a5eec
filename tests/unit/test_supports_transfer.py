"""Unit tests of the transfer-matrix determinant and the certified root (:mod:`ftvib.free.supports.transfer`).

Coverage: :func:`certified_root` returns the correctly rounded digits of a known root
(``sqrt 2``, checked against mpmath at twice the digits), refuses an interval without a sign
change and a root exactly on a rounding tie (where no bracket can certify the rounding);
the determinant's balls at two precisions overlap (each contains the exact value), it is
nonzero at ``omega = 0`` for every admissible support pair (no rigid-body mode) and changes
sign across every certified frequency of a beam with intermediate supports; a root it cannot
certify falls back to the mpmath stiffness determinant, with the same digits.
"""

from __future__ import annotations

import mpmath
import pytest
from flint import arb, ctx

from ftvib import paper_beam
from ftvib.free.frequencies import format_digits
from ftvib.free.sine_modes import exact_beam
from ftvib.free.supports import roots
from ftvib.free.supports.roots import certified_frequencies
from ftvib.free.supports.transfer import UncertifiedRootError, certified_root, determinant
from ftvib.model.supports import Supports


@pytest.mark.parametrize("digits", [5, 30, 60])
def test_certified_root_of_a_known_function(digits: int) -> None:
    value, text = certified_root(lambda w: w * w - 2, 1.0, 2.0, digits)
    with mpmath.workdps(2 * digits):
        assert text == format_digits(mpmath.sqrt(2), digits)
        assert abs(value - mpmath.sqrt(2)) < mpmath.mpf(10) ** (-digits)


def test_no_sign_change_is_refused() -> None:
    with pytest.raises(UncertifiedRootError):
        certified_root(lambda w: w * w + 1, 0.0, 2.0, 10)


def test_a_root_on_a_rounding_tie_is_refused() -> None:
    # 1.25 to 2 digits: 1.2 from below, 1.3 from above; the sign at 1.25 is exactly 0
    with pytest.raises(UncertifiedRootError):
        certified_root(lambda w: w - arb("1.25"), 1.0, 2.0, 2)


@pytest.mark.parametrize("block", ["vertical", "coupled"])
def test_balls_at_two_precisions_overlap(block: str) -> None:
    beam = paper_beam().with_(span=70.0)
    delta = determinant(exact_beam(beam), Supports("clamped", "free", (20.0, 30.0, 20.0)), block)
    values = []
    for prec in (200, 400):
        with ctx.workprec(prec):
            values.append(delta(arb(137.5)))
    assert values[0].overlaps(values[1]) and values[1].rad() < values[0].rad()


@pytest.mark.parametrize(
    ("left", "right"),
    [("fork", "fork"), ("clamped", "free"), ("free", "clamped"), ("fork-warping-fixed", "fork")],
)
def test_no_zero_at_rest(left: str, right: str) -> None:
    beam = paper_beam()
    for block in ("vertical", "coupled"):
        delta = determinant(exact_beam(beam), Supports(left, right, (50.0,)), block)
        with ctx.workprec(200):
            value = delta(arb(0))
        assert value > 0 or value < 0


def test_sign_changes_across_each_frequency_of_three_spans() -> None:
    beam = paper_beam().with_(span=70.0)
    supports = Supports("fork-warping-fixed", "clamped", (20.0, 30.0, 20.0))
    delta = determinant(exact_beam(beam), supports, "coupled")
    for f in certified_frequencies(beam, supports, "coupled", 8, digits=20):
        with mpmath.workdps(40):  # 20 true digits: 1e-15 either side brackets the root
            w = mpmath.mpf(f.omega_digits)
            ends = [mpmath.nstr(w * (1 + s * mpmath.mpf("1e-15")), 35) for s in (-1, 1)]
        with ctx.workprec(300):
            below, above = (delta(arb(e)) for e in ends)
        assert (below > 0 and above < 0) or (below < 0 and above > 0), f


def test_an_uncertified_root_falls_back_to_the_stiffness_determinant(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    beam = paper_beam()
    supports = Supports("clamped", "fork", (50.0,))
    certified = certified_frequencies(beam, supports, "coupled", 2, digits=25)

    def refuse(*args: object) -> None:
        raise UncertifiedRootError("refused by the test")

    monkeypatch.setattr(roots, "certified_root", refuse)
    fallback = certified_frequencies(beam, supports, "coupled", 2, digits=25)
    assert [f.omega_digits for f in fallback] == [f.omega_digits for f in certified]
