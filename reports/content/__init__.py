"""The paper-style report's content: one builder per section, assembled into a context.

No equation of the paper is implemented here; the builders call the solver stage and print
the derivation's SymPy objects.  Sections, in the order of the paper:

* :mod:`~ftvib.reports.content.inputs`: the beam and load data (Sec. 3.1, 3.2);
* :mod:`~ftvib.reports.content.derivation`: Eqs. (5)-(19) with their audit status;
* :mod:`~ftvib.reports.content.free`: natural frequencies (Eqs. 7, 11, 12-13), mode shapes;
* :mod:`~ftvib.reports.content.parametric`: the parametric study (Fig. 3);
* :mod:`~ftvib.reports.content.forced`: Table 1, influence lines (Figs. 4-12), speed sweep;
* :mod:`~ftvib.reports.content.check`: closed form against the finite-element integration;
* :mod:`~ftvib.reports.content.audit`: the audit of the printed equations and numbers;
* :mod:`~ftvib.reports.content.conclusions`: the paper's conclusions, each with a verdict;
* :mod:`~ftvib.reports.content.appendix`: reproducibility.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from ftvib.reports.content import appendix
from ftvib.reports.content.base import ReportData, Section

from ftvib.config import Config

#: Builders of the numbered sections, in report order (module path, attribute).
SECTION_BUILDERS: tuple[str, ...] = (
    "inputs",
    "derivation",
    "free",
    "parametric",
    "forced",
    "check",
    "audit",
    "conclusions",
)


@dataclass
class BuiltReport:
    """A report context and what could not be computed in this build."""

    context: dict[str, Any]
    missing: list[str]
    data: ReportData


def _builder(name: str) -> Callable[[ReportData], Section]:
    import importlib

    module = importlib.import_module(f"ftvib.reports.content.{name}")
    return module.build  # type: ignore[no-any-return]


def build_context(
    config: Config,
    progress: Callable[[str], None] | None = None,
    formats: list[str] | None = None,
) -> BuiltReport:
    """Compute everything and return the report context for ``config``.

    Parameters
    ----------
    config
        The validated input (:func:`ftvib.config.load_config`).
    progress
        Called with one line per step.
    formats
        The formats asked for, named in the appendix's rebuild command.
    """
    data = ReportData(config, progress)
    sections: list[Section] = []
    for name in SECTION_BUILDERS:
        sections.append(_builder(name)(data))
    figures = [f for s in sections for f in s.figures]
    missing = sorted({m for s in sections for m in s.missing})
    context = {
        "title": config.title,
        "authors_note": (
            "Computed by ftvib from the derivation of Michaltsos, Sarantithou & "
            'Sophianopoulos, J. Sound Vib. 280 (2005) 479-494 ("the paper"), and checked '
            "against it."
        ),
        "abstract": _abstract(data, sections),
        "sections": [s.as_context() for s in sections],
        "figures": figures,
        "appendix": appendix.build(data, formats),
    }
    return BuiltReport(context=context, missing=missing, data=data)


def _abstract(data: ReportData, sections: list[Section]) -> str:
    summary = data.summary() if hasattr(data, "summary") else []
    text = (
        "This report re-derives the flexural-torsional vibration of a simply supported "
        "thin-walled beam with a monosymmetric open section under an eccentric moving load "
        "symbolically, computes its natural frequencies (closed form and 8 x 8 determinant), "
        "the parametric study of the paper's Fig. 3, the moving-load response of Table 1 and "
        "Figs. 4-12, checks the closed form against a finite-element time integration, and "
        "audits the paper's printed equations, numbers and conclusions."
    )
    return " ".join([text, *summary])
