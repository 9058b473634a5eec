"""Unit tests of the derivation on demand (:mod:`ftvib.derivation.steps`, ``results``).

Coverage: a cold ``ftvib frequencies`` (fresh cache folder, its own process) derives and
stores only the steps its kernels read, ``ftvib derive`` all of them; the graph is well
formed (each object derived by one step, dependencies declared before use, and the modules
a step's key hashes include everything its module imports); a step's key changes with its
own source and a dependency's, not with an unrelated step's; the hand-off derives nothing
until a field is read; the span integrals agree with quadrature.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp

from ftvib.derivation import results, span
from ftvib.derivation.steps import BY_NAME, MODEL_BY_NAME, MODEL_STEPS, PRODUCER, STEPS
from ftvib.derivation.symbols import Omega, k, l, omega, t, tau, x

#: Steps the frequency kernels (omega_k2, omega2_coupled, modal_KM) read, with the steps
#: these use: Eq. (7) from the equations of motion, Eq. (11) at i k from the modal matrices.
FREQUENCY_STEPS = {"energy", "motion", "vertical", "modal_matrices", "coupled"}
#: Steps a frequency table must not run: Duhamel, damped, heavy forms and the audit.
NOT_FOR_FREQUENCIES = {"duhamel", "duhamel_forms", "damped", "heavy", "audit", "modal_equations"}


def _steps_in(cache: Path) -> set[str]:
    folder = cache / "derivation"
    return {p.name.rsplit("-", 1)[0] for p in folder.glob("*.json")} if folder.is_dir() else set()


def _ftvib(args: list[str], cache: Path) -> None:
    env = dict(os.environ, FTVIB_CACHE_DIR=str(cache))
    subprocess.run([sys.executable, "-m", "ftvib", *args], env=env, check=True, capture_output=True)


def test_cold_frequencies_derive_only_what_their_kernels_read(tmp_path: Path) -> None:
    """Cold ``ftvib frequencies``: the derivation entries created are the frequency steps,
    none of the Duhamel, damped or audit steps; ``ftvib derive`` then adds every step."""
    cache = tmp_path / "cache"
    _ftvib(["frequencies", "--count", "3"], cache)
    made = _steps_in(cache)
    assert made == FREQUENCY_STEPS
    assert not made & NOT_FOR_FREQUENCIES
    _ftvib(["derive", "--json"], cache)
    assert _steps_in(cache) == set(BY_NAME)


def test_every_object_has_one_step_and_dependencies_come_first() -> None:
    seen: set[str] = set()
    for step in STEPS:
        assert set(step.after) <= seen, step.name  # declared before, so no cycle
        seen.add(step.name)
    outputs = [o for s in STEPS for o in s.outputs]
    assert len(outputs) == len(set(outputs))
    assert set(outputs) - results.PLAIN == set(results.NAMES)


def _closure(step_name: str) -> set[str]:
    step = BY_NAME[step_name] if step_name in BY_NAME else MODEL_BY_NAME[step_name]
    out = set(results.source_modules(step))
    for dep in step.after:
        out |= _closure(dep)
    return out


@pytest.mark.parametrize("step", [s.name for s in STEPS])
def test_key_hashes_every_module_the_step_depends_on(step: str) -> None:
    """The modules a step calls are found from its build function, and every derivation
    module they import is hashed too (so no source the step runs is left out)."""
    modules = results.source_modules(BY_NAME[step])
    assert results.called_modules(BY_NAME[step]) <= set(modules)
    for name in modules:
        path = Path(results.__file__).with_name(f"{name}.py")
        assert results._imports(path) <= set(modules), (step, name)


def _keys_with(changed: str) -> dict[str, str]:
    def source(module: str) -> bytes:
        text = Path(results.__file__).with_name(f"{module}.py").read_bytes()
        return text + b"\n# changed\n" if module == changed else text

    return results.compute_keys(source)


def _dependants(module: str) -> set[str]:
    """Steps (the paper's and the model family) that hash ``module`` themselves or through a
    step they use."""
    return {s.name for s in (*STEPS, *MODEL_STEPS) if module in _closure(s.name)}


@pytest.mark.parametrize(
    ("module", "expected"),
    [
        ("overdamped", {"heavy"}),
        ("damped", {"damped", "heavy"}),
        ("paper_equations", {"audit"}),
        ("boundary", {"boundary", "audit"}),
        ("modal", {"vertical", "modal_matrices", "quadratic", "coupled", "ratio"}),
    ],
)
def test_key_changes_with_its_own_source_and_a_dependency_not_an_unrelated_one(
    module: str, expected: set[str]
) -> None:
    """Changing one module's source changes the keys of exactly the steps that depend on it
    (directly, or through a step they use); every other key stays.  ``expected`` lists the
    paper's steps; the model family's steps that use the module change too."""
    before = results.step_keys()
    after = _keys_with(module)
    changed = {name for name in before if before[name] != after[name]}
    assert changed == _dependants(module)
    assert changed - set(MODEL_BY_NAME) == expected


def test_a_changed_dependency_key_changes_the_dependant() -> None:
    """A step's key includes its dependencies' keys: a change to the energy (Sec. 2) reaches
    every step after it, down to the audit."""
    before, after = results.step_keys(), _keys_with("energy")
    downstream = _dependants("energy")
    assert {"motion", "coupled", "audit", "heavy", *MODEL_BY_NAME} <= downstream
    assert {n for n in before if before[n] != after[n]} == downstream


def test_hand_off_derives_nothing_until_read(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """``equations()`` and ``load()`` build nothing; reading ``omega_k2`` runs its step and
    the steps it uses, and nothing else."""
    monkeypatch.setenv("FTVIB_CACHE_DIR", str(tmp_path))
    ran: list[str] = []
    real = results._read_or_derive

    def spy(name: str, progress: object) -> dict[str, object]:
        ran.append(name)
        return real(name, progress)  # type: ignore[arg-type]

    monkeypatch.setattr(results, "_read_or_derive", spy)
    eq = results.equations()
    derived = results.load()
    assert ran == [] and _steps_in(tmp_path) == set()
    assert eq.omega_k2 == derived.expr["omega_k2"]
    assert set(ran) == {"vertical", "motion", "energy"} == _steps_in(tmp_path)
    assert PRODUCER["omega_k2"].name == "vertical"


@pytest.mark.parametrize(
    ("integrand", "var", "lower", "upper"),
    [
        (sp.sin(k * x) ** 2 * sp.Symbol("a") + sp.cos(k * x) ** 2, x, 0, l),
        (sp.sin(k * x) ** 4 - 3 * sp.sin(k * x) * sp.cos(2 * k * x), x, 0, l),
        (sp.sin(Omega * tau) * sp.sin(omega * (t - tau)), tau, 0, t),
        (x**2 * sp.sin(k * x), x, 0, l),  # no known antiderivative here: sympy.integrate
    ],
    ids=["sin2-cos2", "powers-products", "duhamel", "fallback"],
)
def test_span_integral_agrees_with_quadrature(
    integrand: sp.Expr, var: sp.Symbol, lower: sp.Expr, upper: sp.Expr
) -> None:
    """Linearity plus the verified antiderivatives give the definite integral: compared with
    mpmath's quadrature at generic (non-resonant) arguments to 25 digits (the quadrature is
    good to about 30 at 30-digit working precision)."""
    ours = span.integrate_terms(integrand, var, lower, upper)
    at = {k: sp.Rational(7, 3), l: sp.Rational(5, 2), Omega: 3, omega: 2, t: sp.Rational(1, 3)}
    at[sp.Symbol("a")] = sp.Rational(2, 7)
    limits = (var, sp.sympify(lower).subs(at), sp.sympify(upper).subs(at))
    ref = sp.Integral(integrand.subs(at), limits).evalf(30)
    assert not ours.has(sp.Integral)
    assert abs(sp.N(ours.subs(at), 30) - ref) < 1e-25 * max(1, abs(ref))


def test_antiderivative_is_checked_by_differentiation() -> None:
    """The antiderivative returned differentiates back to the integrand."""
    f = sp.sin(k * x) ** 3 * sp.cos(k * x)
    F = span.antiderivative(f, x)
    assert F is not None and span.to_sum(sp.diff(F, x) - f) == 0
    assert span.antiderivative(x * sp.sin(x), x) is None
