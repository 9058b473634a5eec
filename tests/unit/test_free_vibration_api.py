"""Unit tests of the free-vibration modules: frequencies, determinant, parametric.

Coverage: option validation (``count``, ``digits``, ``method``), digit strings, canonical
order of the characteristic roots, the phase-normalised determinant changing sign at a
root, the phase count, the Fig. 3 ranges and ``hold="CS"``, the sweep's JSON/CSV writers
and that ``import ftvib.free.frequencies`` / ``ftvib.free.determinant`` does not import SymPy.
"""

from __future__ import annotations

import json
import subprocess
import sys

import mpmath
import numpy as np
import pytest

from ftvib.free.determinant.matrix import characteristic_roots, normalised_determinant
from ftvib.free.determinant.roots import phase_count
from ftvib.free.frequencies import coupled_frequencies, format_digits, vertical_frequencies
from ftvib.free.parametric import (
    FIG3_PARAMETERS,
    default_range,
    fig3_study,
    study_to_json,
    sweep,
)
from ftvib.free.sine_modes import beam_args, mp_beam
from ftvib.model.beam import paper_beam
from ftvib.model.errors import InputError
from ftvib.model.units import KP


@pytest.mark.parametrize("count", [0, -1, 1001, 2.0, True, "3"])
def test_bad_count(count: object) -> None:
    with pytest.raises(InputError) as info:
        coupled_frequencies(paper_beam(), count)  # type: ignore[arg-type]
    assert info.value.field == "count"


@pytest.mark.parametrize("digits", [0, 1001, 3.5])
def test_bad_digits(digits: object) -> None:
    with pytest.raises(InputError) as info:
        vertical_frequencies(paper_beam(), 2, digits)  # type: ignore[arg-type]
    assert info.value.field == "digits"


def test_bad_method() -> None:
    with pytest.raises(InputError) as info:
        coupled_frequencies(paper_beam(), 2, method="fem")
    assert info.value.field == "method"


def test_format_digits_keeps_trailing_zeros_and_fixed_notation() -> None:
    with mpmath.workdps(40):
        assert format_digits(mpmath.mpf("6.5"), 5) == "6.5000"
        assert format_digits(mpmath.mpf("3263.8186"), 6) == "3263.82"
        assert format_digits(mpmath.mpf(1) / 3 * mpmath.mpf("1e-4"), 3) == "0.0000333"


def test_characteristic_roots_canonical_order() -> None:
    beam = paper_beam()
    with mpmath.workdps(30):
        rho = characteristic_roots(mpmath.mpf(40), mp_beam(beam))
        s = [r**2 for r in rho[::2]]
        # Physical input: four real, distinct s-roots, two negative and two positive.
        assert all(abs(mpmath.im(v)) < mpmath.mpf("1e-25") * abs(v) for v in s)
        re = [mpmath.re(v) for v in s]
        assert re == sorted(re) and re[0] < re[1] < 0 < re[2] < re[3]
        for a, b in zip(rho[::2], rho[1::2], strict=True):
            assert a == -b  # pairs (-sqrt(s), +sqrt(s))
        assert [mpmath.re(r) for r in rho[:4]] == [0, 0, 0, 0]  # +-i k exactly imaginary
        assert all(mpmath.im(r) > 0 for r in rho[1:4:2])


def test_normalised_determinant_changes_sign_at_root() -> None:
    beam = paper_beam()
    omega1 = coupled_frequencies(beam, 1)[0].omega
    with mpmath.workdps(30):
        B = mp_beam(beam)
        below = normalised_determinant(mpmath.mpf(omega1 * 0.99), B)
        above = normalised_determinant(mpmath.mpf(omega1 * 1.01), B)
    assert below * above < 0


def test_phase_count_counts_closed_form_modes() -> None:
    beam = paper_beam()
    table = coupled_frequencies(beam, 10)
    args = beam_args(beam)
    for c in table:
        assert phase_count(c.omega * (1 - 1e-9), args) == c.rank - 1
        assert phase_count(c.omega * (1 + 1e-9), args) == c.rank


def test_fig3_ranges() -> None:
    beam = paper_beam()
    lo, hi = default_range("m", beam)
    assert (lo, hi) == pytest.approx((2000 * KP, 2740 * KP))
    for p in ("Jz", "Jd", "CM", "ThetaM"):
        assert default_range(p, beam) == pytest.approx(
            (0.5 * getattr(beam, p), 2 * getattr(beam, p))
        )
    study = fig3_study(steps=5)
    assert tuple(study) == FIG3_PARAMETERS
    data = json.loads(study_to_json(study))
    assert data["m"]["rows"][0]["value"] == pytest.approx(2000.0)
    assert len(data["Jz"]["rows"]) == 5 and len(data["Jz"]["rows"][0]["omega"]) == 3


def test_sweep_basic_value_reproduces_ranking() -> None:
    beam = paper_beam()
    result = sweep("Jd", [beam.Jd], beam, count=5)
    table = coupled_frequencies(beam, 5)
    np.testing.assert_allclose(result.omega[0], [c.omega for c in table], rtol=1e-15)


def test_hold_cs_keeps_cs() -> None:
    beam = paper_beam()
    values = np.linspace(1.0, 2.0, 5)
    held = sweep("Jz", values, beam, hold="CS")
    assert held.hold == "CS"
    # At the basic Jz both holds give the same beam.
    a = sweep("Jz", [beam.Jz], beam, hold="CS").omega
    b = sweep("Jz", [beam.Jz], beam, hold="CM").omega
    np.testing.assert_allclose(a, b, rtol=1e-15)
    with pytest.raises(InputError, match="CS/zM"):
        sweep("Jz", [1.0, 3.0], beam, hold="CS")


def test_sweep_csv_has_a_row_per_value() -> None:
    result = sweep("CM", np.linspace(0.5, 1.5, 4), count=2)
    lines = result.to_csv().splitlines()
    assert lines[0] == (
        "CM [m^6],CM_si,omega_sigma_1 [rad/s],n_1,branch_1,omega_sigma_2 [rad/s],n_2,branch_2"
    )
    assert len(lines) == 5


def test_import_does_not_load_sympy() -> None:
    code = (
        "import sys, ftvib.free.frequencies, ftvib.free.determinant, ftvib.free.parametric, "
        "ftvib.free.orthogonality, ftvib.cli.frequencies, ftvib.cli.sweep; "
        "print('sympy' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
