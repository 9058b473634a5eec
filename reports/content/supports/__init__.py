"""The report of a beam with ``[supports]`` other than the paper's forks on one span.

No equation is implemented here.  The paper's report rests on the sine modes of the
fork-supported single span; on other supports some of its sections have no counterpart and
are omitted (:data:`OMITTED`, each with the reason the report prints), and five sections
take the place of the free-vibration tables and the check:

* :mod:`~ftvib.reports.content.supports.conditions`: the support conditions of each end and
  pier, kinematic and natural, printed from the boundary terms of the energy;
* :mod:`~ftvib.reports.content.supports.exact`: the exact dynamic stiffness, its structure,
  the Wittrick-Williams count and the certified frequency table;
* :mod:`~ftvib.reports.content.supports.fecheck`: the exact frequencies against finite
  elements, with the mesh convergence;
* :mod:`~ftvib.reports.content.supports.modes`: the exact mode shapes, their orthogonality
  and their values at the point of interest (``[report] at``);
* :mod:`~ftvib.reports.content.supports.moving`: influence lines, passages and a speed sweep
  at the point of interest on the exact modes, checked by a finite-element integration.

:func:`applies` says whether a config gets this report; :func:`plan` selects its sections
among those of :data:`~ftvib.reports.content.sections.SECTION_BUILDERS`.
"""

from __future__ import annotations

from collections.abc import Sequence

from ftvib.input.config import Config

#: The sections that exist only on ``[supports]``, in report order.
SECTIONS: tuple[str, ...] = ("supports", "exact", "fecheck", "modes", "moving")

#: Sections of the paper's report left out on other supports -> the reason printed.
OMITTED: dict[str, str] = {
    "free": "the closed form (Eq. 11) and the $8 \\times 8$ determinant (Eqs. 12-13) are "
    "those of fork supports on one span",
    "parametric": "the parametric study (Fig. 3) is of the paper's fork-supported beam",
    "forced": "Table 1 and Figs. 4-12 are the paper's sine-mode solution (Eqs. 17-19) of the "
    "fork-supported span",
    "check": "its finite-element time integration is compared with that sine-mode solution",
    "damping": "the modal damping section uses the sine modes",
    "convoy": "the convoy section superposes the sine-mode solution",
    "vehicle": "the vehicle section integrates the vehicle with the sine modes",
    "audit": "the audit compares the sine-mode results with the paper's printed numbers",
    "conclusions": "the paper's conclusions are about its fork-supported beam",
    "model": "the terms of [model] enter the sine-mode solution of forks on one span; the "
    "exact modes of other supports, and so every section of this report, use the paper's "
    "functional",
}

#: The report's abstract on ``[supports]`` (the sections add their findings).
ABSTRACT = (
    "This report computes the flexural-torsional free vibration of a thin-walled beam with "
    "a monosymmetric open section on the end supports and spans of its input, beyond the "
    "paper's fork-supported single span: the support conditions, kinematic and natural, "
    "from the boundary terms of the energy; the exact dynamic stiffness of the derived "
    "equations of motion; natural frequencies whose ranks are certified by the "
    "Wittrick-Williams count; the exact modes; the response to a moving eccentric load on "
    "them; and independent finite-element checks of the frequencies, modes and response."
)


def applies(config: Config) -> bool:
    """Whether ``config`` has ``[supports]`` other than the paper's (forks on one span)."""
    return config.supports is not None and not config.supports.is_paper


def plan(config: Config, names: Sequence[str]) -> tuple[str, ...]:
    """Return the sections of ``names`` (in their order) that the report of ``config`` has.

    Without :func:`applies`: every name but :data:`SECTIONS` (the paper's report, unchanged);
    with it: every name but :data:`OMITTED`.
    """
    if not applies(config):
        return tuple(n for n in names if n not in SECTIONS)
    return tuple(n for n in names if n not in OMITTED)


def omitted(config: Config, names: Sequence[str]) -> list[tuple[str, str]]:
    """Return ``(name, reason)`` of the sections of ``names`` that :func:`plan` leaves out."""
    kept = set(plan(config, names))
    return [(n, OMITTED[n]) for n in names if n not in kept and n in OMITTED]
