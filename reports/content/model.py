"""Report section "The model in force" (the ``[model]`` table): the functional term by term.

No equation of the paper is implemented here.  The section prints the energy functional of
the beam as the derivation holds it -- the paper's strain and kinetic energy densities
(:mod:`ftvib.derivation.energy`) and each optional term in force
(:mod:`ftvib.derivation.terms`, marked as beyond the paper, with its source) --, which
derived equations each term changes (:func:`ftvib.derivation.changes.changed_equations`),
and how much each term changes the results: the first frequencies
(:mod:`ftvib.free.model_modes`) and the midspan extremes of Table 1's 18 cases
(:func:`ftvib.paper.table1.compute_table1` with the model), one term at a time and all
together.  It is shown only with a ``[model]`` table.
"""

from __future__ import annotations

from typing import Any

from ftvib.derivation.cases import TERM_NAMES
from ftvib.free import model_modes, sine_modes
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.model.terms import ModelTerms
from ftvib.paper.table1 import COLUMNS, compute_table1
from ftvib.reports.content.base import ReportData, Section, percent, sci
from ftvib.reports.content.forced import SCALE
from ftvib.reports.content.mathfmt import equation_latex
from ftvib.reports.texttools import plain

#: The section's title.
TITLE = "Beyond the paper: the model in force"

#: Half-wave numbers of the Table 1 cases (each extreme changes by < 1e-4 from 16 to 32).
MODES = 16

#: Each term's data, as the ``[model]`` keys it needs.
_KEYS: dict[str, tuple[str, ...]] = {
    "mass_centre": ("mass_centre",),
    "axial_force": ("axial_force", "area"),
    "rotary_inertia": ("density",),
}


def _alone(model: ModelTerms, term: str) -> ModelTerms:
    """Return the model with only ``term`` in force (its data as given)."""
    return ModelTerms(**{key: getattr(model, key) for key in _KEYS[term]})


def _variants(model: ModelTerms) -> list[tuple[str, ModelTerms | None]]:
    """Return the paper's model, each term in force alone, then all of them (if more than one)."""
    terms = [t for t in TERM_NAMES if t in model.names]
    out: list[tuple[str, ModelTerms | None]] = [("paper", None)]
    out += [(t, _alone(model, t)) for t in terms]
    if len(terms) > 1:
        out.append(("all", model))
    return out


def _frequencies(beam: Beam, model: ModelTerms | None) -> list[float]:
    """``omega`` of the vertical mode 1 and of the two coupled modes of ``n = 1`` (rad/s)."""
    if model is None:
        vertical = sine_modes.vertical_omegas(beam, 1)
        coupled = sine_modes.coupled_modes(beam, 1).omega
    else:
        vertical = model_modes.vertical_omegas(beam, model, 1)
        coupled = model_modes.coupled_modes(beam, model, 1).omega
    return [float(vertical[0]), float(coupled[0, 0]), float(coupled[0, 1])]


def _term_rows(data: ReportData, model: ModelTerms) -> tuple[list[list[Any]], list[Any]]:
    """Rows of the effect table (one per variant) and the Table 1 rows of the full model."""
    beam = data.beam
    base_f = _frequencies(beam, None)
    base_t = compute_table1(beam, MODES)
    rows, full = [], base_t
    for name, variant in _variants(model):
        if variant is None:
            continue
        f = _frequencies(beam, variant)
        t1 = compute_table1(beam, MODES, model=variant)
        row: list[Any] = [plain(name.replace("_", " ") if name != "all" else "all together")]
        row += [percent(a / b - 1, 2) for a, b in zip(f, base_f, strict=True)]
        for q in COLUMNS:
            changes = [r.computed[q] / r0.computed[q] - 1 for r, r0 in zip(t1, base_t, strict=True)]
            row.append(f"{percent(min(changes), 1)} .. {percent(max(changes), 1)}")
        rows.append(row)
        full = t1
    return rows, [base_f, base_t, full]


def _functional(sec: Section, data: ReportData, model: ModelTerms) -> None:
    """Add the densities of the functional in force, the paper's first, each term marked."""
    from ftvib.derivation import energy, terms

    paper = (
        (energy.strain_energy_density(), "strain energy per unit length, U (Vlasov)"),
        (energy.kinetic_energy_density(), "kinetic energy per unit length, T (ThetaM about S)"),
    )
    for density, what in paper:
        sec.add(
            "equation",
            latex=equation_latex(density),
            label=None,
            status=None,
            note=f"The paper's {what}.",
        )
    for name in TERM_NAMES:
        if name not in model.names:
            continue
        term = terms.TERMS[name]
        part = "T" if term.energy == "kinetic" else "U"
        sec.add(
            "equation",
            latex=equation_latex(term.build()),
            label=None,
            status="beyond the paper",
            note=f"{name.replace('_', ' ')}: added to {part} ({term.source}).",
        )


def _changed_rows(model: ModelTerms) -> list[list[Any]]:
    """One row per term in force: the derived equations it changes."""
    from ftvib.derivation.changes import changed_equations

    return [
        [plain(t.replace("_", " ")), plain(", ".join(changed_equations(t)) or "none")]
        for t in TERM_NAMES
        if t in model.names
    ]


def _table1_rows(paper: list[Any], full: list[Any]) -> list[list[Any]]:
    rows = []
    for r0, r1 in zip(paper, full, strict=True):
        row: list[Any] = [sci(r0.P_kp), sci(r0.e), sci(r0.speed)]
        for q in COLUMNS:
            a, b = r0.computed[q], r1.computed[q]
            row += [a * SCALE[q][0], b * SCALE[q][0], percent(b / a - 1 if a else None, 2)]
        rows.append(row)
    return rows


def build(data: ReportData) -> Section:
    """Build the model section (only called when ``[model]`` has a term in force)."""
    sec = Section("model", TITLE)
    model: ModelTerms = data.config.model
    if not model.names:
        sec.para("The input's [model] table switches on no term: this is the paper's model.")
        return sec
    given = ", ".join(t.replace("_", " ") for t in TERM_NAMES if t in model.names)
    sec.para(
        "The input's [model] table adds terms to the paper's energy functional: "
        f"{given}.  Each is an energy density written once in the derivation, and the equations "
        "of motion, the frequencies and the modal solution are derived again from the extended "
        "functional by the same code.  This section computes with the model in force; the "
        "other sections of this report follow the paper's model.  The functional in force, "
        "per unit length (the terms beyond the paper marked):"
    )
    _functional(sec, data, model)
    try:
        changed = data.step("equations changed by each term", lambda: _changed_rows(model))
        rows, (_, paper, full) = data.step(
            "frequencies and Table 1 with each term", lambda: _term_rows(data, model)
        )
    except InputError as exc:
        return sec.not_applied("model", exc.field, exc.problem)
    sec.add(
        "table",
        caption="The derived equations each term changes (derived again with the term alone "
        "and compared with the paper's model by simplification; labels are the paper's "
        "equation numbers, K_n and M_n the modal stiffness and mass of the sine modes).",
        columns=["term", "changes"],
        rows=changed,
        align=["l", "l"],
    )
    columns = [
        "term",
        "$\\omega_{k1}$",
        "$\\omega_{\\sigma 1}$ lower",
        "$\\omega_{\\sigma 1}$ upper",
    ]
    columns += [f"{h} (Table 1)" for h in ("max $w$", "min $v$", "max $\\vartheta$")]
    sec.add(
        "table",
        caption="How much each term changes the results, one term at a time and all together: "
        "the first vertical and the two coupled frequencies of n = 1, and the range of the "
        f"changes of the midspan extremes over Table 1's 18 cases (n = 1..{MODES}), each "
        "relative to the paper's model.",
        columns=columns,
        rows=rows,
        align=["l", "r", "r", "r", "r", "r", "r"],
        size="small",
    )
    cols = ["$P_z$ (kp)", "$e$ (m)", "$c$ (m/s)"]
    for q, head in (("w", "max $w$"), ("v", "min $v$"), ("theta", "max $\\vartheta$")):
        cols += [f"{head} ({SCALE[q][1]})", "model", "change"]
    sec.add(
        "table",
        caption="Table 1's cases (midspan extremes during the passage): the paper's model and "
        f"the model in force; n = 1..{MODES}.",
        columns=cols,
        rows=_table1_rows(paper, full),
        digits=4,
        size="footnotesize",
    )
    sec.summary.append(f"The model in force adds {given} to the paper's functional.")
    return sec
