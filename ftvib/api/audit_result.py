"""The notebook API's audit record: :class:`AuditResult`, with ``to_dict()``, HTML and a figure.

``to_dict()`` is the ``ftvib audit --json`` document, built by the audit's own
:meth:`ftvib.audit.findings.AuditReport.to_json` and passed through
:func:`ftvib.cli.options.json_data`, so it equals ``json.loads`` of the command's output.  The
HTML shows the five parts of the audit (:mod:`ftvib.audit`) as tables; :meth:`AuditResult.plot`
draws Table 1 against this project's computation at the printed inputs and at the
reconciled ones.  No equation is implemented here.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from ftvib.api import tables
from ftvib.cli.options import json_data
from ftvib.paper.printed_table1 import COLUMNS

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from ftvib.audit.findings import AuditReport

#: The unit of each column of Table 1.
COLUMN_UNITS = {"w": "m", "v": "m", "theta": "rad"}


@dataclass(frozen=True)
class AuditResult:
    """The reproducibility audit of the paper, as ``ftvib audit`` runs it.

    Attributes
    ----------
    source : str
        Where the beam came from.
    report : AuditReport
        The audit's record (:class:`ftvib.audit.findings.AuditReport`): consistency of Table 1,
        dependencies, single-input fits with their verdicts and the reconciliation, claims,
        model variants.
    computed, reconciled : dict of str to ndarray
        This project's midspan extremes at Table 1's load cases (SI units, the columns
        ``w``, ``v``, ``theta``), with the printed inputs and with the reconciliation's
        changed inputs (e.g. the misprint ``Jy``).
    """

    source: str
    report: AuditReport
    computed: dict[str, np.ndarray] = field(compare=False, repr=False)
    reconciled: dict[str, np.ndarray] = field(compare=False, repr=False)

    def to_dict(self) -> dict[str, Any]:
        """Return the content of ``ftvib audit --json``.

        Returns
        -------
        dict
            ``consistency``, ``dependencies``, ``fits``, ``claims``, ``variants``.
        """
        return json_data(self.report.to_json())

    def summary(self) -> list[str]:
        """Return the findings in plain words (:meth:`~ftvib.audit.findings.AuditReport.summary`).

        Returns
        -------
        list of str
            One sentence or two per finding.
        """
        return self.report.summary()

    def _repr_html_(self) -> str:
        """Return the findings and the five parts of the audit as HTML tables."""
        r = self.report
        t = r.table

        def case(i: int) -> str:
            row = t.row(i)
            return f"P={row['P']:g} kp, e={row['e']:g} m, {row['speed']:g} m/s"

        consistency = tables.table(
            f"1. Table 1 against itself: {len(r.consistency.relations) - r.consistency.n_failed} "
            f"of {len(r.consistency.relations)} relations hold - {self.source}",
            ["entry", "column", "printed", "implied", "note"],
            [
                (case(v.row), v.column, v.printed, v.implied, v.note)
                for v in r.consistency.violations
            ]
            + [(case(m.row), m.column, "-", m.implied, m.note) for m in r.consistency.missing],
        )
        dependencies = tables.table(
            "2. Inputs each column depends on (free symbols of the derived expressions)",
            ["column", "inputs"],
            [(c, ", ".join(r.dependencies.symbolic[c])) for c in COLUMNS],
        )
        fits = tables.table(
            "3. Single-input fits (paper's units; +- the effect of the printed digits' rounding)",
            ["column", "input", "printed", "fitted", "+-", "rms before", "rms after", "explains"],
            [
                (
                    f.column,
                    f.parameter,
                    f.printed,
                    f.fitted,
                    f.uncertainty,
                    f"{f.rms_before:.2%}",
                    f"{f.rms_after:.2%}",
                    ("yes" if f.explains else "no") + (" (assumed input)" if f.assumed else ""),
                )
                for f in r.fits
            ],
        )
        rec = r.reconciliation
        reconciliation = tables.table(
            "3. Reconciliation: the inputs changed to reach agreement",
            ["input", "printed", "used", "unit", "why", "for column"],
            [
                (a.parameter, a.printed, a.adjusted, a.unit, a.reason, a.column)
                for a in rec.adjustments
            ],
        )
        claims = tables.table(
            "4. The paper's statements",
            ["section", "statement", "verdict"],
            [(c.claim.section, c.claim.text, c.verdict) for c in r.claims],
        )
        variants = tables.table(
            "5. Table 1 under other readings of the text (rms relative deviation)",
            ["reading", *COLUMNS],
            [(v.name, *(_percent(v.rms.get(c)) for c in COLUMNS)) for v in r.variants],
        )
        return tables.block(
            tables.notes(self.summary()),
            consistency,
            dependencies,
            fits,
            reconciliation,
            claims,
            variants,
        )

    def plot(self) -> Figure:
        """Draw each column of Table 1: computed over printed, at the printed and reconciled inputs.

        Returns
        -------
        matplotlib.figure.Figure
            The figure (one axes per column); the entries step 1 blames are circled.
        """
        import matplotlib.pyplot as plt

        r = self.report
        fig, axes = plt.subplots(1, 3, figsize=(9.6, 3.6), layout="constrained", sharey=True)
        rows = np.arange(1, len(r.table) + 1)
        changed = ", ".join(f"{a.parameter} = {a.adjusted:g}" for a in r.reconciliation.adjustments)
        for ax, c in zip(axes, COLUMNS, strict=True):
            printed = r.table.values[c]
            ax.axhline(1.0, color="0.6", lw=0.8)
            ax.plot(rows, self.computed[c] / printed, "o", ms=4, label="printed inputs")
            if changed:
                ax.plot(rows, self.reconciled[c] / printed, "x", ms=5, label=changed)
            blamed = [v.row for v in r.consistency.violations if v.column == c and v.decided]
            if blamed:
                ratio = self.computed[c][blamed] / printed[blamed]
                ax.plot(
                    np.add(blamed, 1), ratio, "o", ms=11, mfc="none", color="C3", label="blamed"
                )
                ax.legend(fontsize="small")
            ax.set_title(f"{c} [{COLUMN_UNITS[c]}]", fontsize="medium")
            ax.set_xlabel("row of Table 1")
        axes[0].set_ylabel("computed / printed")
        axes[0].legend(fontsize="small")
        fig.suptitle(f"Table 1 against the computation ({self.source})", fontsize="medium")
        return fig


def _percent(value: float | None) -> str:
    return "-" if value is None or not np.isfinite(value) else f"{value:.2%}"
