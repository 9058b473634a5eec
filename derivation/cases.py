"""The tables shared by derivation and solvers: reduced problems, support kinds, model terms.

Plain data (no SymPy), so that the determinant route (:mod:`ftvib.free.determinant.problems`)
reads the same table as the derivation (:mod:`ftvib.derivation.degenerate`, which derives
each problem and checks the table: the orders add up to that of the lateral-torsional
system, and a zero ``Jd`` lowers nothing); the support kinds likewise
(:mod:`ftvib.model.supports` and :mod:`ftvib.derivation.boundary_terms`); the names of the
optional energy terms likewise (:mod:`ftvib.derivation.terms`, :mod:`ftvib.model.terms`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from types import MappingProxyType

#: Reduced problem name -> (parameters set to zero, Beam field names; its unknown).
#: ``coupled`` problems are in ``thetabar`` with ``vbar`` from Eq. (8); ``lateral`` in
#: ``vbar`` alone, ``torsion`` in ``thetabar`` alone.
REDUCED: Mapping[str, tuple[frozenset[str], str]] = MappingProxyType(
    {
        "CM0": (frozenset({"CM"}), "coupled"),
        "zM0_lateral": (frozenset({"zM"}), "lateral"),
        "zM0_torsion": (frozenset({"zM"}), "torsion"),
        "zM0_CM0_torsion": (frozenset({"zM", "CM"}), "torsion"),
    }
)

#: Admissible zero sets -> the problems that solve them; ``paper`` is the Eq. (9)-(13)
#: problem.  A zero ``Jd`` lowers no order: its problems are those without it, evaluated at
#: ``Jd = 0``.
CASES: Mapping[frozenset[str], tuple[str, ...]] = MappingProxyType(
    {
        frozenset(): ("paper",),
        frozenset({"Jd"}): ("paper",),
        frozenset({"CM"}): ("CM0",),
        frozenset({"zM"}): ("zM0_lateral", "zM0_torsion"),
        frozenset({"zM", "Jd"}): ("zM0_lateral", "zM0_torsion"),
        frozenset({"zM", "CM"}): ("zM0_lateral", "zM0_CM0_torsion"),
    }
)

#: The section parameters that may be zero (Beam field names).
ZERO_FIELDS = ("CM", "Jd", "zM")


def admissible(zero: frozenset[str]) -> bool:
    """Whether a section with the parameters ``zero`` (Beam field names) set to 0 vibrates.

    ``CM = Jd = 0`` leaves the rotation about the shear centre without stiffness
    (:mod:`ftvib.derivation.degenerate`): not admissible.
    """
    return not {"CM", "Jd"} <= zero


#: The end displacements, in the order of the boundary terms
#: (the conjugate pairs of :mod:`ftvib.derivation.boundary_terms`).
END_DISPLACEMENTS: tuple[str, ...] = ("w", "w'", "v", "v'", "theta", "theta'")

#: Support kind -> its kinematic end displacements; every other pair is natural.  Read by
#: the derivation (:mod:`~ftvib.derivation.boundary_terms`) and by the input and solvers
#: (:mod:`ftvib.model.supports`).
SUPPORT_KINDS: Mapping[str, frozenset[str]] = MappingProxyType(
    {
        # the paper's support: no displacement, no rotation; bending and warping free
        "fork": frozenset({"w", "v", "theta"}),
        # displacements, slopes, rotation and warping (theta') fixed
        "clamped": frozenset(END_DISPLACEMENTS),
        # no kinematic condition
        "free": frozenset(),
        # a fork with warping restrained (theta' = 0)
        "fork-warping-fixed": frozenset({"w", "v", "theta", "theta'"}),
    }
)


#: The names of the optional energy terms beyond the paper's model, in the order messages
#: list them (the keys of :data:`ftvib.derivation.terms.TERMS`, which a test checks).
TERM_NAMES: tuple[str, ...] = ("mass_centre", "axial_force", "rotary_inertia")


def model_tag(terms: Iterable[str]) -> str:
    """Return the name of a non-empty set of term names: joined by ``+`` in :data:`TERM_NAMES` order.

    It names the model's derivation steps and kernels (``omega_k2@mass_centre+axial_force``).

    Raises
    ------
    KeyError
        For an empty set or an unknown name.
    """
    chosen = frozenset(terms)
    if not chosen or not chosen <= set(TERM_NAMES):
        raise KeyError(f"not a non-empty set of term names: {sorted(chosen)}")
    return "+".join(name for name in TERM_NAMES if name in chosen)
