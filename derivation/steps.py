"""The derivation as a graph of named steps (Eqs. 5-19, the energies and the equation audit).

Each :class:`Step` names the objects it derives (fields of
:class:`~ftvib.derivation.results.DerivedEquations`, or ``audit``), the function that
derives them and the steps whose objects it uses::

    energy -> motion (5, 16) -> elimination (8-10) -> charpoly (11) -> quadratic (11 at i k)
                             |                     -> boundary (12-13)
                             -> vertical (7), ratio (5b), modal_equations (18)
    energy -> modal_matrices -> coupled (omega_sigma^2, torsion, torque flexibility)
    duhamel (19), duhamel_forms (19, stable) -> damped -> heavy
    motion, elimination, charpoly, boundary, modal_equations, duhamel -> audit

:mod:`ftvib.derivation.results` caches every step in its own entry, keyed by the source of
its build function, of the derivation modules that function calls and of the modules
those import (transitively), the keys
of the steps it uses and the versions; a command derives only the steps whose objects it
reads.  A new derived object is one :class:`Step` in :data:`STEPS` (or one more output of
an existing step) and one field of ``DerivedEquations``; nothing else is registered.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import sympy as sp

from ftvib.derivation import (
    boundary,
    compare_printed,
    damped,
    degenerate,
    elimination,
    energy,
    forced,
    member,
    member_energy,
    modal,
    motion,
    overdamped,
)


@dataclass(frozen=True)
class Step:
    """One cached step of the derivation.

    Attributes
    ----------
    name : str
        The step's name (its cache entry is named after it).
    outputs : tuple of str
        The objects it derives: fields of ``DerivedEquations`` (or ``audit``).
    build : callable
        ``build() -> {output: object}``, the derivation of the outputs (SymPy objects, or
        JSON data for ``audit``).
    after : tuple of str
        The steps whose objects it uses (their keys enter its key; they are derived first).
    """

    name: str
    outputs: tuple[str, ...]
    build: Callable[[], Mapping[str, object]]
    after: tuple[str, ...] = ()


def _energy() -> dict[str, object]:
    return {
        "U": energy.strain_energy_density(),
        "T": energy.kinetic_energy_density(),
        "W": energy.load_work_density(),
    }


def _motion() -> dict[str, object]:
    return {
        "eom5": tuple(motion.equations_of_motion(loaded=False)),
        "eom16": tuple(motion.equations_of_motion(loaded=True)),
    }


def _elimination() -> dict[str, object]:
    return {
        "v8": elimination.v_from_theta(),
        "eq9": elimination.eighth_order_equation(),
        "coeffs10": tuple(elimination.coefficients().values()),
    }


def _charpoly() -> dict[str, object]:
    return {"charpoly11": elimination.characteristic_polynomial()}


def _boundary() -> dict[str, object]:
    left, right = boundary.scaled_columns()
    return {
        "bc12": tuple(boundary.boundary_conditions()),
        "bc_operators": tuple(boundary.operator_symbols()),
        "bc_matrix": sp.ImmutableMatrix(boundary.boundary_matrix()),
        "bc_col_left": sp.ImmutableMatrix(left),
        "bc_col_right": sp.ImmutableMatrix(right),
    }


def _vertical() -> dict[str, object]:
    return {"omega_k2": modal.vertical_frequency_squared()}


def _modal_matrices() -> dict[str, object]:
    K, M = modal.modal_matrices()
    return {"K_n": sp.ImmutableMatrix(K), "M_n": sp.ImmutableMatrix(M)}


def _quadratic() -> dict[str, object]:
    return {"freq_quadratic": tuple(modal.frequency_quadratic().all_coeffs())}


def _coupled() -> dict[str, object]:
    lower, upper = modal.coupled_frequencies_squared()
    return {
        "omega2_lower": lower,
        "omega2_upper": upper,
        "torsion_S": modal.shear_centre_torsion_stiffness(),
        "torque_flex": tuple(modal.torque_flexibility()),
    }


def _ratio() -> dict[str, object]:
    return {"ratio_r": modal.lateral_per_rotation()}


def _modal_equations() -> dict[str, object]:
    return {"modal18": tuple(forced.modal_equations())}


def _duhamel() -> dict[str, object]:
    return {"duhamel": forced.duhamel_integral(), "duhamel_resonant": forced.duhamel_resonant()}


def _duhamel_forms() -> dict[str, object]:
    return {
        "duhamel_stable": forced.duhamel_stable(),
        "duhamel_rate_stable": forced.duhamel_rate_stable(),
        "duhamel_free": forced.duhamel_free(),
        "amp_vertical": forced.vertical_amplitude(),
        "amp_coupled": forced.coupled_amplitude(),
    }


def _damped() -> dict[str, object]:
    return {
        "duhamel_damped_exact": damped.damped_exact(),
        "duhamel_damped": damped.damped_stable(),
        "duhamel_damped_rate": damped.damped_rate_stable(),
        "duhamel_damped_free": damped.damped_free(),
        "duhamel_damped_free_rate": damped.damped_free_rate(),
    }


def _heavy() -> dict[str, object]:
    forced_i, forced_rate = overdamped.heavy_forced()
    free_i, free_rate = overdamped.heavy_free()
    return {
        "duhamel_heavy": forced_i,
        "duhamel_heavy_rate": forced_rate,
        "duhamel_heavy_free": free_i,
        "duhamel_heavy_free_rate": free_rate,
    }


def _member() -> dict[str, object]:
    displacements, forces = member.end_matrices()
    return {"member_A": member.state_matrix(), "member_D": displacements, "member_F": forces}


def _member_energy() -> dict[str, object]:
    return {
        "member_mass": member_energy.mass_operator(),
        "member_strain": member_energy.stiffness_operator(),
    }


def _reduced(problem: str) -> Callable[[], dict[str, object]]:
    """Build the step of one reduced problem of a degenerate section (fork supports)."""

    def build() -> dict[str, object]:
        reduced = degenerate.reduced_problem(problem)
        return {
            f"charpoly_{problem}": reduced.charpoly,
            f"bc_col_{problem}": sp.ImmutableMatrix(reduced.columns()),
        }

    build.__qualname__ = f"_reduced_{problem}"
    return build


#: The reduced problems of the degenerate sections (:mod:`~ftvib.derivation.degenerate`).
REDUCED = ("CM0", "zM0_lateral", "zM0_torsion", "zM0_CM0_torsion")


def latex(obj: object) -> str:
    r"""Return SymPy's LaTeX of a derived object (a tuple: its items joined by ``\\``)."""
    if isinstance(obj, tuple):
        return r" \\ ".join(sp.latex(o) for o in obj)
    return sp.latex(obj)


def _audit() -> dict[str, object]:
    return {
        "audit": [
            {
                "label": a.label,
                "title": a.title,
                "latex": latex(a.derived),
                "expression": str(a.derived),
                "status": a.status,
                "note": a.note,
            }
            for a in compare_printed.audit_equations()
        ]
    }


#: The steps, each after the steps it uses.
STEPS: tuple[Step, ...] = (
    Step("energy", ("U", "T", "W"), _energy),
    Step("motion", ("eom5", "eom16"), _motion, ("energy",)),
    Step("elimination", ("v8", "eq9", "coeffs10"), _elimination, ("motion",)),
    Step("charpoly", ("charpoly11",), _charpoly, ("elimination",)),
    Step(
        "boundary",
        ("bc12", "bc_operators", "bc_matrix", "bc_col_left", "bc_col_right"),
        _boundary,
        ("elimination",),
    ),
    Step("vertical", ("omega_k2",), _vertical, ("motion",)),
    Step("modal_matrices", ("K_n", "M_n"), _modal_matrices, ("energy",)),
    Step("quadratic", ("freq_quadratic",), _quadratic, ("charpoly",)),
    Step(
        "coupled",
        ("omega2_lower", "omega2_upper", "torsion_S", "torque_flex"),
        _coupled,
        ("modal_matrices",),
    ),
    Step("ratio", ("ratio_r",), _ratio, ("motion",)),
    Step("modal_equations", ("modal18",), _modal_equations, ("motion",)),
    Step("duhamel", ("duhamel", "duhamel_resonant"), _duhamel),
    Step(
        "duhamel_forms",
        ("duhamel_stable", "duhamel_rate_stable", "duhamel_free", "amp_vertical", "amp_coupled"),
        _duhamel_forms,
    ),
    Step(
        "damped",
        (
            "duhamel_damped_exact",
            "duhamel_damped",
            "duhamel_damped_rate",
            "duhamel_damped_free",
            "duhamel_damped_free_rate",
        ),
        _damped,
        ("duhamel_forms",),
    ),
    Step(
        "heavy",
        ("duhamel_heavy", "duhamel_heavy_rate", "duhamel_heavy_free", "duhamel_heavy_free_rate"),
        _heavy,
        ("damped",),
    ),
    Step("member", ("member_A", "member_D", "member_F"), _member, ("motion",)),
    Step("member_energy", ("member_mass", "member_strain"), _member_energy, ("energy",)),
    *(
        Step(f"reduced_{p}", (f"charpoly_{p}", f"bc_col_{p}"), _reduced(p), ("energy",))
        for p in REDUCED
    ),
    Step(
        "audit",
        ("audit",),
        _audit,
        ("motion", "elimination", "charpoly", "boundary", "modal_equations", "duhamel"),
    ),
)

#: Step name -> step.
BY_NAME: dict[str, Step] = {s.name: s for s in STEPS}
#: Output name -> the step that derives it.
PRODUCER: dict[str, Step] = {out: s for s in STEPS for out in s.outputs}
