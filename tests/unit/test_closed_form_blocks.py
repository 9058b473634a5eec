"""The guarded closed form evaluated in blocks gives the same bits as in one piece.

Coverage: :func:`ftvib.free.closed_form.coupled` and
:func:`~ftvib.free.closed_form.vertical_omega2` on seeded random beams (some outside the
verified envelope, so that the mpmath fallback runs inside blocks), and
:func:`ftvib.free.parametric.ranked_coupled_batch`, with blocks of 7 entries against one
block; the fallback cap counts the fallbacks of all blocks together.
"""

from __future__ import annotations

import numpy as np
import pytest

import ftvib.free.closed_form as cf
import ftvib.free.parametric as par
from ftvib.free.sine_modes import beam_args
from ftvib.model.beam import paper_beam
from ftvib.model.errors import InputError


def _random_args(count: int) -> tuple[np.ndarray, ...]:
    rng = np.random.default_rng(20261216)
    args = list(beam_args(paper_beam()))
    for i in (4, 5, 6, 7, 8, 9):
        args[i] = args[i] * rng.uniform(0.5, 2.0, size=count)
    args[6] = np.where(np.arange(count) % 5 == 0, 1e-40, args[6])  # outside the envelope
    return tuple(np.asarray(a, dtype=float) for a in args)


def test_blocks_give_the_same_bits(monkeypatch: pytest.MonkeyPatch) -> None:
    args = tuple(a[:, None] if np.ndim(a) else a for a in _random_args(40))
    n = np.arange(1, 4, dtype=float)
    whole = cf.coupled(n, args), cf.vertical_omega2(n, args)
    ranked = par.ranked_coupled_batch(_random_args(40), 5)
    monkeypatch.setattr(cf, "BLOCK", 7)
    monkeypatch.setattr(par, "BATCH_BLOCK", 7)
    assert len(cf._blocks((40, 3))) > 1
    blocked = cf.coupled(n, args), cf.vertical_omega2(n, args)
    for a, b in zip([*whole[0], whole[1]], [*blocked[0], blocked[1]], strict=True):
        np.testing.assert_array_equal(a, b)
    for a, b in zip(ranked, par.ranked_coupled_batch(_random_args(40), 5), strict=True):
        np.testing.assert_array_equal(a, b)


def test_fallback_cap_counts_every_block(monkeypatch: pytest.MonkeyPatch) -> None:
    args = tuple(a[:, None] if np.ndim(a) else a for a in _random_args(40))
    monkeypatch.setattr(cf, "BLOCK", 7)
    monkeypatch.setattr(cf, "MAX_FALLBACK", 5)  # 8 entries need the fallback, in 6 blocks
    with pytest.raises(InputError, match="more than 5 evaluations"):
        cf.coupled(np.array([1.0]), args)
