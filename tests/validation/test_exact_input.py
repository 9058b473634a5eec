"""High-precision frequencies from the input as written, checked against an independent
closed form computed from the paper's decimal strings.

Reference: the paper's Eqs. (5b)-(5c) with the sine modes of a simply supported beam,
``v = Z sin(k x)``, ``theta = Psi sin(k x)``, ``k = n pi / l``, give (with
``CS = CM + zM^2 Jz``, the paper's definition after Eq. 8)

    | E Jz k^4 - m w^2      E Jz zM k^4                     | | Z   |
    | E Jz zM k^4           E CS k^4 + G Jd k^2 - ThetaM w^2 | | Psi | = 0,

a quadratic in ``w^2`` for each ``n``; it is typed here from the paper, not taken from
the derivation or its kernels.  The inputs are the decimal strings of the default input
file (``ftvib/data/paper_bridge.toml``; 1 kp = 9.80665 N exactly) in mpmath at 80 digits.

Coverage: the determinant route at 50 digits agrees to 48 (each root is certified to 51
digits and the reference is good to ~75), at 30 digits to 30; the closed-form route at 50
digits to 49; the exact values of the parsed input are the decimal strings times the exact
unit factors; a beam computed in double precision (from a ``[section]`` table) says that
only about 15 digits are true.
"""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

import mpmath
import pytest
from paper_input import PAPER_STRINGS

from ftvib.free.determinant.roots import find_roots
from ftvib.free.frequencies import coupled_frequencies
from ftvib.input.config import load_config


def reference_omegas(count: int, dps: int = 80) -> list[mpmath.mpf]:
    """The ``count`` lowest coupled frequencies from Eqs. (5b)-(5c) with sine modes."""
    with mpmath.workdps(dps):
        b = {k: mpmath.mpf(v) * mpmath.mpf(f) for k, (v, f) in PAPER_STRINGS.items()}
        CS = b["CM"] + b["zM"] ** 2 * b["Jz"]
        out = []
        for n in range(1, count + 1):
            k = n * mpmath.pi / b["span"]
            a11 = b["E"] * b["Jz"] * k**4
            a12 = b["E"] * b["Jz"] * b["zM"] * k**4
            a22 = b["E"] * CS * k**4 + b["G"] * b["Jd"] * k**2
            # m ThetaM w^4 - (m a22 + ThetaM a11) w^2 + a11 a22 - a12^2 = 0
            A, B, C = b["m"] * b["ThetaM"], -(b["m"] * a22 + b["ThetaM"] * a11), a11 * a22 - a12**2
            disc = mpmath.sqrt(B**2 - 4 * A * C)
            out += [mpmath.sqrt((-B - disc) / (2 * A)), mpmath.sqrt((-B + disc) / (2 * A))]
        return sorted(out)[:count]


def _rel(a: object, b: mpmath.mpf) -> mpmath.mpf:
    with mpmath.workdps(80):
        return abs(mpmath.mpf(a) - b) / b


def test_parsed_input_is_exact() -> None:
    beam = load_config(None).beam
    assert beam.all_exact
    for key, (value, factor) in PAPER_STRINGS.items():
        assert beam.exact[key] == Fraction(value) * Fraction(factor), key
    assert beam.exact["E"] == Fraction(205939650000)


@pytest.mark.parametrize("digits,agree", [(50, "1e-48"), (30, "1e-30")])
def test_determinant_digits_are_true_to_the_input(digits: int, agree: str) -> None:
    ref = reference_omegas(10)
    modes = find_roots(load_config(None).beam, 10, digits)
    for mode, r in zip(modes, ref, strict=True):
        assert _rel(mode.omega, r) < mpmath.mpf(agree), mpmath.nstr(_rel(mode.omega, r), 3)


def test_closed_form_digits_are_true_to_the_input() -> None:
    ref = reference_omegas(10)
    for c, r in zip(coupled_frequencies(load_config(None).beam, 10, 50), ref, strict=True):
        assert _rel(c.omega_digits, r) < mpmath.mpf("1e-49")


def test_output_says_how_many_digits_are_true(capsys: pytest.CaptureFixture[str]) -> None:
    from ftvib.cli.main import main

    assert main(["frequencies", "--count", "2", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["digits_true"] == 30
    section = Path(__file__).resolve().parents[2] / "examples" / "plate_girder_section.toml"
    assert main(["frequencies", "--count", "2", "--json", "--config", str(section)]) == 0
    assert json.loads(capsys.readouterr().out)["digits_true"] == 15
