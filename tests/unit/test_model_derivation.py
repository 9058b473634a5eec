"""Unit tests of the derivation with optional energy terms (``terms=``, the ``model_*`` steps).

Coverage: with no terms every function returns the paper's objects (the equations of motion
identical, ``srepr`` for ``srepr``, to SymPy's ``euler_equations`` of the paper's density,
whose mixed derivatives are the only thing the own Euler-Lagrange operator adds); with the
terms' data zero the extended characteristic polynomial and modal roots are the paper's
(``simplify(a - b) == 0``); the family of steps and kernels is named canonically, keyed
apart from the paper's steps and not derived by ``ftvib derive``; the rotary inertia's mixed
derivatives reach the equations (SymPy's ``euler_equations`` would drop them); and each term
changes the equations it must (:mod:`ftvib.derivation.changes`).
"""

from __future__ import annotations

import pytest
import sympy as sp
from sympy.calculus.euler import euler_equations

from ftvib.codegen.specs import SPECS, spec
from ftvib.derivation import changes, elimination, modal, motion, results, steps
from ftvib.derivation.cases import TERM_NAMES, model_tag
from ftvib.derivation.energy import lagrangian_density
from ftvib.derivation.symbols import CM, N, P, t, theta, v, varrho, w, x, zG, zM

ALL = frozenset(TERM_NAMES)
OFF = {zG: 0, N: 0, varrho: 0}


@pytest.mark.parametrize("loaded", [False, True])
@pytest.mark.parametrize("zero", [frozenset(), frozenset({CM}), frozenset({zM})])
def test_paper_equations_are_euler_equations(loaded: bool, zero: frozenset) -> None:
    L = lagrangian_density().subs({s: 0 for s in zero})
    if not loaded:
        L = L.subs(P, 0)
    new = motion.equations_of_motion(loaded, zero)
    for eq, got in zip(euler_equations(L, [w, v, theta], [x, t]), new, strict=True):
        expr = sp.expand(-(eq.lhs - eq.rhs))
        load = sum((a for a in sp.Add.make_args(expr) if a.has(sp.DiracDelta)), sp.Integer(0))
        want = sp.Eq(sp.collect(sp.expand(expr - load), [zM]), -load)
        assert sp.srepr(got) == sp.srepr(want)


def test_rotary_inertia_reaches_the_equations() -> None:
    eom = motion.equations_of_motion(loaded=False, terms=frozenset({"rotary_inertia"}))
    assert all(eq.lhs.has(varrho) for eq in eom)
    assert eom[0].lhs.has(sp.Derivative(w, (t, 2), (x, 2)))


def test_defaults_are_the_paper_objects() -> None:
    assert sp.srepr(modal.modal_matrices()) == sp.srepr(modal.modal_matrices(frozenset()))
    assert modal.vertical_frequency_squared() == modal.vertical_frequency_squared(frozenset())


def test_extended_polynomial_with_zero_data_is_eq_11() -> None:
    paper = elimination.characteristic_polynomial()
    for terms in (frozenset(), ALL):
        extended = elimination.model_characteristic_polynomial(terms).subs(OFF)
        assert sp.simplify(extended - paper) == 0
    assert sp.Poly(elimination.model_characteristic_polynomial(ALL), sp.Symbol("rho")).degree() == 8


def test_modal_roots_with_zero_data_are_the_paper_roots() -> None:
    lower, upper = modal.model_frequencies_squared(ALL)
    paper = modal.coupled_frequencies_squared()
    # sum and product of the roots (the roots themselves differ only in the radical's form)
    assert sp.simplify((lower + upper).subs(OFF) - (paper[0] + paper[1])) == 0
    assert sp.simplify((lower * upper).subs(OFF) - paper[0] * paper[1]) == 0


def test_tags_and_kernel_names() -> None:
    assert model_tag({"rotary_inertia", "mass_centre"}) == "mass_centre+rotary_inertia"
    for bad in (set(), {"gravity"}):
        with pytest.raises(KeyError):
            model_tag(bad)
    assert spec("omega_k2@axial_force").args == ("n", "beam_model")
    for name in ("omega_k2@rotary_inertia+mass_centre", "nope@axial_force", "omega_k2@"):
        with pytest.raises(KeyError):
            spec(name)
    assert not any("@" in name for name in SPECS)


def test_model_steps_are_a_family_apart() -> None:
    # motion, modal, forced, charpoly, member
    assert len(steps.MODEL_STEPS) == 5 * (2 ** len(TERM_NAMES) - 1)
    assert not set(steps.MODEL_BY_NAME) & set(steps.BY_NAME)
    keys = results.step_keys()
    assert set(keys) == set(steps.BY_NAME) | set(steps.MODEL_BY_NAME)
    assert len(set(keys.values())) == len(keys)


def test_model_equations_refuses_the_empty_set() -> None:
    with pytest.raises(KeyError):
        results.model_equations(frozenset())


@pytest.mark.parametrize(
    ("term", "changed"),
    [
        ("mass_centre", ("5b", "5c", "M_n", "11")),
        ("axial_force", ("5a", "5b", "5c", "7", "K_n", "11")),
        ("rotary_inertia", ("5a", "5b", "5c", "7", "M_n", "11")),
    ],
)
def test_which_equations_each_term_changes(term: str, changed: tuple[str, ...]) -> None:
    """The mass centre couples only the inertia of v and theta; the axial force only stiffness
    (and Eq. 7 through Euler's term); rotary inertia only the inertia of all three fields."""
    assert changes.changed_equations(term) == changed
