"""The paper-style report's content: one builder per section, assembled into a context.

No equation of the paper is implemented here; the builders call the solver stage and print
the derivation's SymPy objects.  Sections, in the order of the paper:

* :mod:`~ftvib.reports.content.inputs`: the beam and load data (Sec. 3.1, 3.2);
* :mod:`~ftvib.reports.content.derivation`: Eqs. (5)-(19) with their audit status;
* :mod:`~ftvib.reports.content.free`: natural frequencies (Eqs. 7, 11, 12-13), mode shapes;
* :mod:`~ftvib.reports.content.parametric`: the parametric study (Fig. 3);
* :mod:`~ftvib.reports.content.forced`: Table 1, influence lines (Figs. 4-12), speed sweep;
* :mod:`~ftvib.reports.content.check`: closed form against the finite-element integration;
* beyond the paper, each only when its table is in the input file:
  :mod:`~ftvib.reports.content.crosssection` (``[section]``),
  :mod:`~ftvib.reports.content.damping` (``[damping]``),
  :mod:`~ftvib.reports.content.convoy` (``[loads]``),
  :mod:`~ftvib.reports.content.vehicle` (``[vehicle]``);
* :mod:`~ftvib.reports.content.audit`: the audit of the printed equations and numbers;
* :mod:`~ftvib.reports.content.conclusions`: the paper's conclusions, each with a verdict;
* :mod:`~ftvib.reports.content.appendix`: reproducibility.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from ftvib.input.config import Config
from ftvib.reports import figcache
from ftvib.reports.content import appendix, store, supports, worker
from ftvib.reports.content.base import ReportData, Section
from ftvib.reports.content.sections import SECTION_BUILDERS, build_section
from ftvib.reports.texttools import Text, concat

#: Sections beyond the paper, built only when the input has the named :class:`Config` field.
OPTIONAL_SECTIONS: dict[str, str] = {
    "crosssection": "section",
    "damping": "damping",
    "convoy": "loads",
    "vehicle": "vehicle",
    "model": "model",
}
#: Number of the report's first figure: the paper's Fig. 3, so Figs. 3-12 keep its numbers.
FIGURE_START = 3
#: Sections built in a second process while the first builds the others and draws figures.
WORKER_SECTIONS: tuple[str, ...] = ("audit", "conclusions")
#: The section after which the worker starts (the derivation it needs is cached by then).
WORKER_AFTER = "derivation"


@dataclass
class BuiltReport:
    """A report context and what could not be computed in this build."""

    context: dict[str, Any]
    data: ReportData
    #: ``"section: error"`` for every section that failed.
    failures: list[str] = field(default_factory=list)


def requested_sections(config: Config) -> tuple[str, ...]:
    """Return the sections of :data:`~ftvib.reports.content.sections.SECTION_BUILDERS` whose tables ``config`` has, in report order."""
    return tuple(
        name
        for name in SECTION_BUILDERS
        if name not in OPTIONAL_SECTIONS or getattr(config, OPTIONAL_SECTIONS[name]) is not None
    )


def active_sections(config: Config) -> tuple[str, ...]:
    """Return the sections of the report of ``config``, in report order.

    Those of :func:`requested_sections`, with the sine-mode sections replaced by the exact
    ones on ``[supports]`` (:func:`ftvib.reports.content.supports.plan`).
    """
    return supports.plan(config, requested_sections(config))


def _figure_formats(formats: list[str] | None) -> list[str]:
    fmts = formats or []
    return (["svg"] if "html" in fmts else []) + (["pdf"] if {"tex", "pdf"} & set(fmts) else [])


def build_context(
    config: Config,
    progress: Callable[[str], None] | None = None,
    formats: list[str] | None = None,
) -> BuiltReport:
    """Compute everything and return the report context for ``config``.

    Sections come from the section cache (:mod:`~ftvib.reports.content.store`) when the
    code and the input are unchanged; otherwise they are built, the audit sections in a
    second process (:mod:`~ftvib.reports.content.worker`) while this one builds the others
    and draws their figures.

    Parameters
    ----------
    config
        The validated input (:func:`ftvib.input.config.load_config`).
    progress
        Called with one line per step.
    formats
        The formats asked for (their figures are drawn while the worker runs).
    """
    say = progress or (lambda _msg: None)
    data = ReportData(config, say, requested_sections(config))
    names = active_sections(config)
    built: dict[str, Section] = {}
    for name in names:
        cached = store.load_section(config, name)
        if cached is not None:
            built[name] = cached
    if built:
        say(f"sections from the cache: {', '.join(n for n in names if n in built)}")
    todo = [n for n in names if n not in built]
    in_worker = [n for n in WORKER_SECTIONS if n in todo]
    job: worker.Worker | None = None

    def start_worker() -> None:
        nonlocal job
        if in_worker and job is None:
            say(f"starting a second process for: {', '.join(in_worker)}")
            job = worker.start(config, in_worker)

    if WORKER_AFTER not in todo:
        start_worker()
    for name in todo:
        if name in in_worker:
            continue
        built[name] = build_section(name, data)
        store.store_section(config, name, built[name])
        if name == WORKER_AFTER:
            start_worker()
    if job is not None:
        figcache.prerender(
            [f for n in names if n in built for f in built[n].figures],
            _figure_formats(formats),
            say,
        )
        say(f"waiting for the second process ({', '.join(in_worker)})")
        results = job.join()
        if results is None:
            say("the second process failed; building its sections here")
        else:
            for name, sec in zip(in_worker, results, strict=True):
                built[name] = sec
    for name in in_worker:
        if name not in built:
            built[name] = build_section(name, data)
        store.store_section(config, name, built[name])
    sections = [built[n] for n in names]
    figures = [f for s in sections for f in s.figures]
    context = {
        "title": config.title,
        "authors_note": (
            "Computed by ftvib from the derivation of Michaltsos, Sarantithou & "
            'Sophianopoulos, J. Sound Vib. 280 (2005) 479-494 ("the paper"), and checked '
            "against it."
        ),
        "abstract": _abstract(sections, config),
        "sections": [s.as_context() for s in sections],
        "figures": figures,
        # The first figure is the paper's Fig. 3 (Figs. 1-2 are its sketches of the beam).
        "figure_start": 1 if supports.applies(config) else FIGURE_START,
        "appendix": appendix.build(data),
    }
    failures = [f"{s.id}: {f}" for s in sections for f in s.failures]
    return BuiltReport(context=context, data=data, failures=failures)


def _abstract(sections: list[Section], config: Config) -> Text:
    text = (
        supports.ABSTRACT
        if supports.applies(config)
        else (
            "This report re-derives symbolically the flexural-torsional vibration of a simply "
            "supported thin-walled beam with a monosymmetric open section under an eccentric "
            "moving load, computes its natural frequencies (closed form and $8 \\times 8$ "
            "determinant), the parametric study of the paper's Fig. 3, the moving-load response "
            "of Table 1 and Figs. 4-12, checks the closed form against a finite-element time "
            "integration, and audits the paper's printed equations, numbers and conclusions."
        )
    )
    lines = [line for s in sections for line in s.summary]
    return concat(text, *(concat(" ", line) for line in lines)) if lines else text
