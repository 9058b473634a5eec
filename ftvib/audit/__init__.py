"""Reproducibility audit of the paper: printed inputs, Table 1 and claims.

Five steps, one module each, all evaluated against this project's computation (never the
other way round: nothing is tuned to the paper):

1. :mod:`~ftvib.audit.consistency`: Table 1 against itself (linear in ``P``; ``v``,
   ``theta`` linear in ``e``; ``w`` independent of ``e``), in interval arithmetic on the
   printed digits.
2. :mod:`~ftvib.audit.dependencies`: the inputs each column depends on, from the free
   symbols of the derived expressions, confirmed by perturbation.
3. :mod:`~ftvib.audit.fits`: each column against each single input it depends on, fitted
   by least squares (:mod:`~ftvib.audit.minimise`).
4. :mod:`~ftvib.audit.claims` (and :mod:`~ftvib.audit.claims_response`): the statements
   of Sec. 3.1, 3.2 and the Conclusions with verdicts and evidence, over several ranges
   (:mod:`~ftvib.audit.freqstudy`).
5. :mod:`~ftvib.audit.variants`: Table 1 under other readings of the text.

:func:`run_audit` (:mod:`~ftvib.audit.findings`) runs them all; the responses come from
:mod:`~ftvib.audit.tablemodel`, which wraps :mod:`ftvib.paper.table1`/:mod:`ftvib.forced.response`.
Part of the ``ftvib`` stage: it imports the derivation (for step 2) and the solvers, never
:mod:`ftvib.reports`.
"""

from ftvib.audit.findings import AuditReport, run_audit

__all__ = ["AuditReport", "run_audit"]
