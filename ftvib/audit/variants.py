"""Table 1 under other readings of the paper's text (audit step 5).

Where the text admits more than one reading, Table 1 is recomputed under each and compared
with the printed values (rms relative deviation per column).  A reading is expressed only
by changing inputs or selecting modes, never by retyping a formula:

* ``ThetaM``: the equations (5c), (16c) are written for the centroid S (``v`` is the
  lateral deflection of S, no inertial coupling), so the ``ThetaM`` they need is the polar
  mass moment about S.  Read as printed about S (basic); printed about the shear centre M,
  so about S it is ``ThetaM - m zM^2`` (by the parallel-axis theorem; negative for the
  paper's numbers, 1476.6 - 2512 x 1.376^2 < 0, so not a possible reading); printed about
  S while the equations were used with the moment about M, ``ThetaM + m zM^2``.
* the sign of ``zM`` (+1.376 m or -1.376 m: which side of S the shear centre lies on).
* units of ``m`` and ``ThetaM``: printed "kp m/s^2" and "kp/m" in Sec. 3.1; read as
  kp s^2/m^2 and kp s^2 (basic) or as kg/m and kg m.
* which modes enter the superposition (17): all ``n`` (basic, 32 half-waves), ``n = 1``,
  ``n = 1..3``, odd ``n`` only; both roots of Eq. (11) (basic), only the lower or only the
  upper root, only the lateral-dominant or only the torsion-dominant modes.
* which extreme: during the passage (basic, as the influence lines) or also in the free
  vibration after the load has left.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from ftvib.audit.cases import TableModel, cases_of
from ftvib.audit.fits import rms_relative
from ftvib.audit.tablemodel import response_model
from ftvib.forced.series import ModalSeries
from ftvib.free.sine_modes import coupled_modes
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError
from ftvib.model.units import KP
from ftvib.paper.printed_table1 import COLUMNS, PrintedTable


@dataclass(frozen=True)
class Variant:
    """One reading of the text.

    Attributes
    ----------
    name : str
        Short name.
    description : str
        The reading.
    beam : callable or None
        ``beam(basic) -> Beam`` (changed inputs), or raises :class:`InputError` if the
        reading gives an impossible beam.
    model : callable or None
        ``model() -> TableModel`` (mode selection, extremes); default the basic model.
    """

    name: str
    description: str
    beam: Callable[[Beam], Beam] | None = None
    model: Callable[[], TableModel] | None = None


@dataclass(frozen=True)
class VariantResult:
    """Table 1 under one reading.

    Attributes
    ----------
    name, description : str
        The reading.
    rms : dict of str to float or None
        Column -> rms relative deviation from the printed values (None if not computable).
    computable : bool
        False if the reading gives an impossible beam.
    note : str
        Why not computable, or what else is worth knowing.
    values : dict of str to ndarray or None
        The recomputed columns.
    """

    name: str
    description: str
    rms: dict[str, float | None]
    computable: bool
    note: str
    values: dict[str, np.ndarray] | None


def _theta_about_m(b: Beam) -> Beam:
    about_s = b.ThetaM - b.m * b.zM**2
    if about_s <= 0:
        raise InputError(
            "beam.ThetaM",
            f"read as the moment about M, the moment about S is ThetaM - m zM^2 = "
            f"{b.ThetaM / KP:.1f} - {b.m / KP:.0f} x {b.zM:.3f}^2 = {about_s / KP:.1f} kp s^2 < 0",
        )
    return b.with_(ThetaM=about_s)


def _keep(series: ModalSeries, keep_w: np.ndarray | None, keep_c: np.ndarray | None) -> ModalSeries:
    """Return a copy of a :class:`ftvib.forced.series.ModalSeries` with only some modes kept."""
    changes: dict[str, Any] = {}
    if keep_w is not None:
        for name in ("k_w", "omega_w", "a_w", "n_w", "zeta_w"):
            if getattr(series, name) is not None:
                changes[name] = getattr(series, name)[keep_w]
    if keep_c is not None:
        for name in ("k_c", "omega_c", "a_theta", "a_v", "n_c", "branch_c", "zeta_c"):
            if getattr(series, name) is not None:
                changes[name] = getattr(series, name)[keep_c]
    return replace(series, **changes)


def _lateral_flags(series: ModalSeries) -> np.ndarray:
    """Lateral-dominant flag of each coupled mode kept in ``series``."""
    modes = coupled_modes(series.beam, series.n_max)
    return modes.lateral[series.n_c - 1, series.branch_c]


def _select_model(select: Callable[[ModalSeries], ModalSeries]) -> Callable[[], TableModel]:
    def make() -> TableModel:

        return response_model(select=select)

    return make


def _modes_model(modes: int) -> Callable[[], TableModel]:
    def make() -> TableModel:

        return response_model(modes=modes)

    return make


def _free_model() -> TableModel:

    return response_model(t_after_exit=FREE_TIME)


#: Free vibration searched after the load left, in s (about 2 periods of omega_1, 1 s each).
FREE_TIME = 2.0

#: The readings, the basic one first.
VARIANTS: tuple[Variant, ...] = (
    Variant("basic reading", "ThetaM about S, zM = +1.376 m, m in kp s^2/m^2, all modes, passage"),
    Variant(
        "ThetaM printed about M",
        "the printed ThetaM is the polar moment about the shear centre M; about S it is "
        "ThetaM - m zM^2",
        beam=_theta_about_m,
    ),
    Variant(
        "ThetaM + m zM^2 (moment about M used)",
        "the printed ThetaM is about S but the equations were evaluated with the moment about M",
        beam=lambda b: b.with_(ThetaM=b.ThetaM + b.m * b.zM**2),
    ),
    Variant("zM sign reversed", "zM = -1.376 m", beam=lambda b: b.with_(zM=-b.zM)),
    Variant(
        "m, ThetaM in kg/m, kg m",
        "the printed 2512 and 1476.6 read as SI masses (kg/m, kg m^2/m)",
        beam=lambda b: b.with_(m=b.m / KP, ThetaM=b.ThetaM / KP),
    ),
    Variant("n = 1 only", "one half-wave per family", model=_modes_model(1)),
    Variant("n = 1..3", "three half-waves per family", model=_modes_model(3)),
    Variant(
        "odd n only",
        "only odd half-waves (even ones have a node at midspan anyway)",
        model=_select_model(lambda s: _keep(s, s.n_w % 2 == 1, s.n_c % 2 == 1)),
    ),
    Variant(
        "lower root of Eq. (11) only",
        "only the lower coupled frequency of each n",
        model=_select_model(lambda s: _keep(s, None, s.branch_c == 0)),
    ),
    Variant(
        "upper root of Eq. (11) only",
        "only the upper coupled frequency of each n",
        model=_select_model(lambda s: _keep(s, None, s.branch_c == 1)),
    ),
    Variant(
        "lateral-dominant coupled modes only",
        "only the coupled modes with more kinetic energy in v than in theta",
        model=_select_model(lambda s: _keep(s, None, _lateral_flags(s))),
    ),
    Variant(
        "torsion-dominant coupled modes only",
        "only the coupled modes with more kinetic energy in theta than in v",
        model=_select_model(lambda s: _keep(s, None, ~_lateral_flags(s))),
    ),
    Variant(
        "extremes including free vibration",
        f"extremes over the passage and {FREE_TIME:g} s of free vibration after it",
        model=_free_model,
    ),
)


def compute_variant(
    variant: Variant, beam: Beam, table: PrintedTable, basic: TableModel | None = None
) -> VariantResult:
    """Recompute Table 1 under one reading and compare it with the printed values."""
    cases = cases_of(table)
    try:
        b = beam if variant.beam is None else variant.beam(beam)
    except InputError as exc:
        none = dict.fromkeys(COLUMNS)
        return VariantResult(variant.name, variant.description, none, False, str(exc), None)
    model = variant.model() if variant.model is not None else basic or response_model()
    values = {c: np.asarray(v, dtype=float) for c, v in model(b, cases).items()}
    rms = {}
    for c in COLUMNS:
        r = rms_relative(values[c], table.values[c])
        rms[c] = r if math.isfinite(r) else None
    note = ""
    if np.all(values["v"] == 0) and np.all(values["theta"] == 0):
        note = "no coupled mode is loaded at midspan under this reading"
    return VariantResult(variant.name, variant.description, rms, True, note, values)


def compute_variants(
    beam: Beam, table: PrintedTable, variants: tuple[Variant, ...] = VARIANTS
) -> list[VariantResult]:
    """Every reading of :data:`VARIANTS` (the basic one first)."""
    return [compute_variant(v, beam, table) for v in variants]


def best_variants(results: list[VariantResult]) -> dict[str, VariantResult]:
    """Column -> the computable reading with the smallest deviation."""
    out = {}
    for c in COLUMNS:
        ok = [(rms, r) for r in results if (rms := r.rms.get(c)) is not None]
        if ok:
            out[c] = min(ok, key=lambda pair: pair[0])[1]
    return out
