"""The report's section builders, by name, in report order, and the guard around each.

Each section is a module of :mod:`ftvib.reports.content` with ``TITLE`` and
``build(data) -> Section``; they are imported here by plain imports, so that the import
graph (and ``lint-imports``) sees every solver module the report uses.  No equation of the
paper is implemented here.
"""

from __future__ import annotations

import traceback
from pathlib import Path
from types import ModuleType

from ftvib.reports.content import (
    audit,
    check,
    conclusions,
    convoy,
    crosssection,
    damping,
    derivation,
    forced,
    free,
    inputs,
    model,
    parametric,
    vehicle,
)
from ftvib.reports.content.base import ReportData, Section
from ftvib.reports.content.supports import conditions, exact, fecheck, modes, moving
from ftvib.reports.texttools import plain

#: The numbered sections in report order: name -> module with ``TITLE`` and ``build(data)``.
MODULES: dict[str, ModuleType] = {
    "inputs": inputs,
    "derivation": derivation,
    "supports": conditions,
    "exact": exact,
    "fecheck": fecheck,
    "modes": modes,
    "moving": moving,
    "free": free,
    "parametric": parametric,
    "forced": forced,
    "check": check,
    "crosssection": crosssection,
    "damping": damping,
    "convoy": convoy,
    "vehicle": vehicle,
    "model": model,
    "audit": audit,
    "conclusions": conclusions,
}

#: The section names in report order.
SECTION_BUILDERS: tuple[str, ...] = tuple(MODULES)


def build_section(name: str, data: ReportData) -> Section:
    """Build section ``name`` of :data:`MODULES` for ``data``.

    An exception in a solver (a bug, or an input it cannot handle) does not stop the
    report: the section then says what failed and where (:attr:`Section.failures`), and
    ``ftvib report`` exits with status 1 after writing it.
    """
    module = MODULES[name]
    try:
        return module.build(data)  # type: ignore[no-any-return]
    except Exception as exc:  # noqa: BLE001 - reported in the section and by the command
        return failed_section(name, getattr(module, "TITLE", name), exc)


def failed_section(name: str, title: str, exc: BaseException) -> Section:
    """Return a section that says it could not be computed, naming the error and its origin."""
    where = traceback.extract_tb(exc.__traceback__)[-1] if exc.__traceback__ else None
    origin = f" ({Path(where.filename).name}, line {where.lineno})" if where else ""
    text = f"{type(exc).__name__}: {exc}{origin}"
    sec = Section(name, title)
    sec.failures.append(text)
    sec.para(
        [
            "This section could not be computed for this input: ",
            plain(text),
            ".  The rest of the report is unaffected; please report this error.",
        ]
    )
    return sec
