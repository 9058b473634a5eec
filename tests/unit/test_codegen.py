"""Unit tests of the generated kernels and their cache (ftvib.codegen).

Coverage: numpy and mpmath backends give the same numbers; kernels are readable source with
their argument order; a warm cache imports kernels without SymPy; a corrupt cached file is
detected and regenerated; unknown names and backends are refused; the derivation hands
the specs a typed, complete and frozen DerivedEquations.
"""

from __future__ import annotations

import os
import subprocess
import sys

import mpmath
import numpy as np
import pytest

from ftvib.codegen import kernel, kernel_path
from ftvib.codegen.specs import SPECS
from ftvib.free.sine_modes import beam_args
from ftvib.model.beam import paper_beam

BEAM = beam_args(paper_beam())


def test_numpy_and_mpmath_agree_on_frequencies() -> None:
    n = np.arange(1, 11)
    lo, up = kernel("omega2_coupled")(n, BEAM)
    mp = kernel("omega2_coupled", "mpmath")
    with mpmath.workdps(30):
        for i, nn in enumerate(n):
            mlo, mup = mp(int(nn), [mpmath.mpf(b) for b in BEAM])
            # 1e-13: a handful of float roundings in the ~20 operations of the kernel.
            assert float(mlo) == pytest.approx(lo[i], rel=1e-13)
            assert float(mup) == pytest.approx(up[i], rel=1e-13)


def test_numpy_and_mpmath_agree_on_duhamel() -> None:
    Om, om, t = 3.1, 6.3, np.linspace(0.0, 2.5, 7)
    f = kernel("duhamel")(Om, om, t)
    g = kernel("duhamel", "mpmath")
    with mpmath.workdps(30):
        ref = [float(g(mpmath.mpf(Om), mpmath.mpf(om), mpmath.mpf(float(tt)))) for tt in t]
    np.testing.assert_allclose(f, ref, rtol=1e-13, atol=1e-15)


@pytest.mark.parametrize("detune", [0.0, 1e-14, 1e-10, 1e-6, 1e-3])
def test_duhamel_accurate_near_resonance(detune: float) -> None:
    """Stable form keeps its digits as Omega -> omega, where the textbook form
    (Omega sin wt - w sin Omega t)/(Omega^2 - w^2) loses them all (0/0).

    Reference: the textbook form at 60 digits (its cancellation is harmless there).
    """
    om = 6.3
    Om = om * (1 + detune)
    t = np.linspace(0.1, 8.0, 25)
    got = kernel("duhamel")(Om, om, t)
    with mpmath.workdps(60):
        W, O = mpmath.mpf(om), mpmath.mpf(Om)
        ref = []
        for tt in t:
            T = mpmath.mpf(float(tt))
            if O == W:
                ref.append(float((mpmath.sin(W * T) - W * T * mpmath.cos(W * T)) / (2 * W)))
            else:
                ref.append(float((O * mpmath.sin(W * T) - W * mpmath.sin(O * T)) / (O**2 - W**2)))
    # 1e-12 absolute on values of order 1: a few ulps times the t-growth of the secular term.
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12)


def test_generated_source_states_argument_order() -> None:
    kernel("omega_k2")
    text = kernel_path("omega_k2").read_text()
    assert "Arguments, in order: n, beam" in text
    assert "import sympy" not in text


def test_warm_cache_does_not_import_sympy() -> None:
    kernel("omega2_coupled")  # make sure it is cached
    code = (
        "import sys; from ftvib.codegen import kernel; from ftvib.model.beam import paper_beam;"
        "from ftvib.free.sine_modes import beam_args; kernel('omega2_coupled')(1, beam_args(paper_beam()));"
        "print('sympy' in sys.modules)"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=os.environ, check=True
    )
    assert out.stdout.strip() == "False"


def test_corrupt_kernel_is_regenerated(capfd: pytest.CaptureFixture[str]) -> None:
    path = kernel_path("amp_vertical")
    kernel("amp_vertical")
    path.write_text("this is not python")
    kernel.cache_clear()
    f = kernel("amp_vertical")
    assert "corrupt" in capfd.readouterr().err
    assert f(2.0, 3.0, BEAM) == pytest.approx(2 * 3.0 / (BEAM[8] * BEAM[0] * 2.0))


def test_unknown_kernel_and_backend() -> None:
    with pytest.raises(KeyError):
        kernel("nope")
    with pytest.raises(ValueError):
        kernel("omega_k2", "fortran")


def test_every_spec_generates() -> None:
    for name in SPECS:
        assert callable(kernel(name))


def test_hand_off_is_typed_and_complete() -> None:
    """The derivation hands codegen one DerivedEquations: a field for every output of the
    steps (each derived by one step), no more, and immutable (a spec cannot change what
    another spec reads)."""
    import dataclasses

    from ftvib.derivation import results

    outputs = [o for s in results.STEPS for o in s.outputs if o not in results.PLAIN]
    assert sorted(outputs) == sorted(results.NAMES) and len(set(outputs)) == len(outputs)
    eq = results.equations()
    assert isinstance(eq, results.DerivedEquations)
    assert set(results.load().expr) == {f.name for f in dataclasses.fields(eq)}
    with pytest.raises(dataclasses.FrozenInstanceError):
        eq.omega_k2 = 0  # type: ignore[misc]


def test_specs_read_named_fields() -> None:
    """Each spec builds from DerivedEquations by attribute: a stand-in without a field the
    spec needs fails with AttributeError (no string-keyed lookup left to fall back on)."""
    from ftvib.derivation.results import equations

    eq = equations()
    for spec in SPECS.values():
        scalar_args, outputs = spec.build(eq)
        packed = ("beam", "beam_model")  # the packed beam (and model data) arguments
        assert len(scalar_args) == len([a for a in spec.args if a not in packed]), spec.name
        assert outputs, spec.name
    with pytest.raises(AttributeError):
        SPECS["omega_k2"].build(object())  # type: ignore[arg-type]
