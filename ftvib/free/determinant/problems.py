"""Which boundary-value problems the determinant route solves for a beam: degenerate sections.

The paper's section (``zM, CM, Jd != 0``) is one problem in ``thetabar``: Eq. (11), an
eighth-order characteristic polynomial, and the 8x8 matrix of Eqs. (12)-(13) (kernels
``charpoly``, ``bc_column``).  A section with ``zM``, ``CM`` or ``Jd`` zero has the reduced
problems derived in :mod:`ftvib.derivation.degenerate` (kernels ``charpoly_<name>`` and
``bc_column_<name>``, :mod:`ftvib.codegen.specs`): ``CM = 0`` one problem of order six;
``zM = 0`` a lateral and a torsional problem of order four each (the torsional one of order
two when ``CM = 0`` as well); ``Jd = 0`` the problems without it, at ``Jd = 0``.
:data:`ftvib.derivation.cases.CASES` (plain data, no SymPy) says which zero set takes which
problems; ``CM = Jd = 0`` is refused by :class:`~ftvib.model.beam.Beam` (no torsional
stiffness).

With the optional energy terms of ``[model]`` the lateral-torsional problem is one problem
of order eight in ``(vbar, thetabar)``: the extended Eq. (11) and the fork column of each
root with its own amplitudes (kernels ``charpoly@<tag>``, ``bc_column@<tag>``;
:func:`ftvib.derivation.boundary.model_scaled_columns`), :func:`model_problem`; it needs
``zM``, ``CM`` and ``Jd`` non-zero (the degenerate sections keep the paper's model).

A problem of order ``2N`` has ``2N`` characteristic roots ``rho``, ``N`` conditions per end
and a ``2N x 2N`` boundary matrix; its column kernel returns the ``2N`` rows in the basis
``exp(rho x)``, the ``2N`` in ``exp(rho (x - l))`` and (reduced problems only) the shape
``(thetabar, vbar)`` of the solution ``exp(rho x)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

from ftvib.codegen import kernel
from ftvib.derivation.cases import CASES, ZERO_FIELDS, model_tag
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.model.terms import ModelTerms


@dataclass(frozen=True)
class Problem:
    """One boundary-value problem of the determinant route.

    Attributes
    ----------
    name : str
        ``paper`` or the name of a reduced problem.
    size : int
        ``N``: the order is ``2N``, the matrix ``2N x 2N``, the polynomial in ``s = rho^2``
        of degree ``N``.
    charpoly, column : str
        Names of its kernels.
    theta_entry, v_entry : int or None
        Index of ``thetabar`` and ``vbar`` per unit ``exp(rho x)`` in the column kernel's
        output (``None`` for ``thetabar``: the unknown itself).
    """

    name: str
    size: int
    charpoly: str
    column: str
    theta_entry: int | None
    v_entry: int


#: The paper's problem: ``vbar`` of Eq. (8) is row 3 of Eq. (12).
PAPER = Problem("paper", 4, "charpoly", "bc_column", None, 2)


@cache
def problem(name: str) -> Problem:
    """Return the :class:`Problem` called ``name``; its size from its polynomial's degree."""
    if name == "paper":
        return PAPER
    one = (1.0,) * 10  # any beam: the kernel's output length is the degree plus one
    size = len(kernel(f"charpoly_{name}")(1.0, one)) - 1
    return Problem(name, size, f"charpoly_{name}", f"bc_column_{name}", 4 * size, 4 * size + 1)


def zero_set(beam: Beam) -> frozenset[str]:
    """Return the names of the section parameters of ``beam`` that are exactly zero."""
    return frozenset(name for name in ZERO_FIELDS if getattr(beam, name) == 0.0)


def model_problem(terms: frozenset[str]) -> Problem:
    """Return the problem of the model with the optional ``terms`` (module docstring)."""
    tag = model_tag(terms)
    return Problem(f"model@{tag}", 4, f"charpoly@{tag}", f"bc_column@{tag}", 16, 17)


def problems_for(beam: Beam, model: ModelTerms | None = None) -> tuple[Problem, ...]:
    """Return the problems whose frequencies together are the beam's coupled frequencies.

    Raises
    ------
    InputError
        Naming ``model``: terms in force for a section with ``zM``, ``CM`` or ``Jd`` zero.
    """
    if model is not None and model.names:
        if zero_set(beam):
            zeros = ", ".join(f"{name} = 0" for name in sorted(zero_set(beam)))
            raise InputError(
                "model",
                f"the determinant with [model] terms needs zM, CM and Jd non-zero (got {zeros}); "
                "use --method closed-form",
            )
        return (model_problem(model.names),)
    return tuple(problem(name) for name in CASES[zero_set(beam)])


def describe(beam: Beam, model: ModelTerms | None = None) -> str:
    """Return how the determinant route solves ``beam``, for the output's headings."""
    if model is not None and model.names:
        problems_for(beam, model)  # refuses a degenerate section
        return "roots of the 8x8 determinant of the extended Eq. (11), fork conditions (12)"
    problems = problems_for(beam)
    if problems == (PAPER,):
        return "roots of the 8x8 determinant, Eqs. (12)-(13)"
    sizes = " and ".join(f"{2 * p.size}x{2 * p.size}" for p in problems)
    plural = "s" if len(problems) > 1 else ""
    zeros = ", ".join(f"{name} = 0" for name in sorted(zero_set(beam)))
    return f"roots of the {sizes} determinant{plural} of the reduced problem{plural} for {zeros}"
